//! The canvas: the wgpu point renderer inside egui through a paint callback, with a painter
//! fallback where no wgpu render state exists; pan and zoom.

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

/// Pan and zoom of the canvas, and the instances of the set on it.
#[derive(Debug)]
pub struct Canvas {
    /// Zoom factor (1 shows the whole domain).
    pub zoom: f32,
    /// The point of the square view at the centre of the canvas, 0..1 each way.
    pub center: [f32; 2],
    /// Instances of the current set, laid out over the domain.
    pub instances: Arc<Vec<Instance>>,
}

impl Default for Canvas {
    fn default() -> Self {
        Self {
            zoom: 1.0,
            center: [0.5, 0.5],
            instances: Arc::new(Vec::new()),
        }
    }
}

/// What one frame of the canvas draws.
pub struct Frame<'a> {
    /// Identifies the set (its buffers are rebuilt only when it changes).
    pub id: u64,
    /// The drawing options (their radius is the set's; disks or dots by their style).
    pub options: poisson_gpu::RenderOptions,
    /// Dimension of the set (the grid's cell is r / sqrt(d)).
    pub dim: usize,
    /// Show the grid once its cells are large enough.
    pub grid: bool,
    /// Whether the wgpu renderer runs (else the painter fallback draws `points`).
    pub wgpu: bool,
    /// The set's 2D projection, for the painter fallback.
    pub points: &'a [[f64; 2]],
    /// The growth animation, drawn instead of the set while it runs.
    pub growth: &'a crate::panels::growth::GrowthPanel,
    /// Rings drawn as outlines over the set (a polygon's), in domain coordinates.
    pub outline: &'a [Vec<[f64; 2]>],
}

impl Canvas {
    /// Back to the whole domain.
    pub fn reset(&mut self) {
        self.zoom = 1.0;
        self.center = [0.5, 0.5];
    }

    /// Handles pan and zoom, then draws the frame; true when the set itself was drawn (not
    /// the growth).
    pub fn show(&mut self, ui: &mut egui::Ui, f: &Frame<'_>) -> bool {
        let rect = ui.available_rect_before_wrap();
        let resp = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let side = rect.width().min(rect.height()).max(1.0);
        if resp.dragged() {
            let d = resp.drag_delta();
            self.center[0] -= d.x / (side * self.zoom);
            self.center[1] -= d.y / (side * self.zoom);
        }
        if resp.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.zoom = (self.zoom * (scroll * 0.003).exp()).clamp(0.2, 2000.0);
            }
        }
        let [bg, ..] = f.options.theme.palette();
        ui.painter()
            .rect_filled(rect, 0.0, egui::Color32::from_rgb(bg[0], bg[1], bg[2]));
        // Domain position (0..1 of the square view) to screen.
        let view = poisson_gpu::View::fit([0.0, 0.0], [1.0, 1.0], 1, 1, 0.02);
        let (zoom, center) = (self.zoom, self.center);
        let to_screen = |p: [f64; 2]| {
            let c = [
                ((p[0] - view.min[0]) / (view.max[0] - view.min[0])) as f32,
                ((view.max[1] - p[1]) / (view.max[1] - view.min[1])) as f32,
            ];
            egui::pos2(
                rect.center().x + (c[0] - center[0]) * side * zoom,
                rect.center().y + (c[1] - center[1]) * side * zoom,
            )
        };
        let scale = side * self.zoom / (view.max[0] - view.min[0]) as f32;
        if f.growth.active() {
            f.growth.paint(
                &ui.painter_at(rect),
                rect,
                to_screen,
                scale,
                f.options.radius,
            );
            return false;
        }
        let ppp = ui.ctx().pixels_per_point();
        let mut opts = f.options.clone();
        let cell = f.options.radius / (f.dim as f64).sqrt();
        if f.grid && cell as f32 * scale >= 6.0 {
            opts.grid = Some(cell);
        }
        if f.wgpu {
            // Dots keep their size in points on high-DPI screens (disks ignore dot_px).
            opts.dot_px = 1.6 * ppp;
            let uniforms = Uniforms::canvas(
                &opts,
                &view,
                rect.width() * ppp,
                rect.height() * ppp,
                [rect.min.x * ppp, rect.min.y * ppp],
                self.zoom,
                self.center,
            );
            let cb = CanvasCallback {
                id: f.id,
                instances: self.instances.clone(),
                uniforms,
                grid: opts.grid.is_some(),
            };
            ui.painter_at(rect)
                .add(egui_wgpu::Callback::new_paint_callback(rect, cb));
        } else {
            // Painter fallback, where no wgpu render state exists.
            let painter = ui.painter_at(rect);
            let [_, fg, ..] = opts.theme.palette();
            let color = egui::Color32::from_rgb(fg[0], fg[1], fg[2]);
            let radius = if f.options.style == poisson_gpu::Style::Disks {
                (0.5 * f.options.radius) as f32 * scale
            } else {
                1.6
            };
            for p in f.points {
                painter.circle_filled(to_screen(*p), radius, color);
            }
        }
        let [_, _, accent, ..] = opts.theme.palette();
        let stroke = egui::Stroke::new(
            1.5,
            egui::Color32::from_rgb(accent[0], accent[1], accent[2]),
        );
        let painter = ui.painter_at(rect);
        for ring in f.outline {
            painter.add(egui::Shape::closed_line(
                ring.iter().map(|p| to_screen(*p)).collect(),
                stroke,
            ));
        }
        true
    }
}
