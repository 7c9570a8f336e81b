//! The canvas: the wgpu point renderer inside egui through a paint callback, with a painter
//! fallback where no wgpu render state exists (UI tests).

use poisson_gpu::{PointRenderer, render::Instance, render::PointBuffers, render::Uniforms};
use std::sync::Arc;

/// Renderer and cached buffers, kept in egui-wgpu's callback resources.
pub struct CanvasResources {
    renderer: PointRenderer,
    buffers: Option<(u64, PointBuffers)>,
}

impl CanvasResources {
    /// Builds the pipelines for egui's target format.
    pub fn install(rs: &egui_wgpu::RenderState) {
        let renderer = PointRenderer::new(&rs.device, rs.target_format, 1);
        rs.renderer.write().callback_resources.insert(Self {
            renderer,
            buffers: None,
        });
    }
}

/// One frame's drawing: the set (by id), its instances and the uniforms.
pub struct CanvasCallback {
    /// Identifies the instance data; buffers are rebuilt only when it changes.
    pub id: u64,
    /// Instances laid out over the domain.
    pub instances: Arc<Vec<Instance>>,
    /// Uniforms including pan and zoom.
    pub uniforms: Uniforms,
    /// Draw the grid.
    pub grid: bool,
}

impl egui_wgpu::CallbackTrait for CanvasCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(res) = resources.get_mut::<CanvasResources>() {
            let key = self.id * 2 + u64::from(self.grid);
            let fresh = match &res.buffers {
                Some((k, b)) if *k == key => {
                    !res.renderer.update(queue, b, &self.uniforms, self.grid)
                }
                _ => true,
            };
            if fresh {
                res.buffers = Some((
                    key,
                    res.renderer
                        .buffers(device, &self.uniforms, &self.instances, self.grid),
                ));
            }
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(res) = resources.get::<CanvasResources>()
            && let Some((_, bufs)) = &res.buffers
        {
            res.renderer.draw(pass, bufs);
        }
    }
}
