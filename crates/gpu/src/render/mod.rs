//! The point renderer: instanced anti-aliased disks (and a background-grid overlay) into any
//! target, offscreen with readback to an image, or inside another render pass (the viewer).

use crate::context::Gpu;
use crate::error::{GpuError, Result};
use crate::shaders;
use bytemuck::{Pod, Zeroable};
use image::RgbaImage;
use poisson_core::PointSet;

mod readback;
mod style;
pub mod surface;
use readback::read_texture;
use style::linear;
pub use style::{RenderOptions, Style, Theme, View};

/// The uniform block of `points.wgsl`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct Uniforms {
    size: [f32; 2],
    radius_px: f32,
    by_order: u32,
    fg: [f32; 4],
    fg_late: [f32; 4],
    grid_color: [f32; 4],
    grid_cell: [f32; 2],
    grid_origin: [f32; 2],
    xform: [f32; 4],
}

impl Uniforms {
    /// Whether `count` samples of a unit-square view are drawn as single pixels: at least
    /// [`DOTS_FROM`] of them, under 2 pixels apart on average at this zoom, so their disks
    /// would overlap into one another anyway (zoomed in, they are disks again).
    #[must_use]
    pub fn dots(&self, count: usize) -> bool {
        let area = f64::from(self.size[0] * self.xform[0] * self.size[1] * self.xform[1]).abs();
        count >= DOTS_FROM as usize && area / (count as f64) < 4.0
    }

    /// The uniforms for `opts` seen through `view`, drawn at `width x height` pixels.
    #[must_use]
    pub fn new(opts: &RenderOptions, view: &View, width: u32, height: u32) -> Self {
        let [_, fg, late, grid] = opts.theme.palette();
        let scale = view.scale(width);
        let radius_px = match opts.style {
            Style::Dots => opts.dot_px,
            Style::Disks => (0.5 * opts.radius * scale) as f32,
        };
        let cell = opts.grid.unwrap_or(1.0) * scale;
        let origin = [
            (opts.grid_origin[0] - view.min[0]) * scale,
            (view.max[1] - opts.grid_origin[1]) * scale,
        ];
        Self {
            size: [width as f32, height as f32],
            radius_px: radius_px.max(0.5),
            by_order: u32::from(opts.by_order),
            fg: linear(fg, 1.0),
            fg_late: linear(late, 1.0),
            grid_color: linear(grid, 1.0),
            grid_cell: [cell as f32, cell as f32],
            grid_origin: [origin[0] as f32, origin[1] as f32],
            xform: [1.0, 1.0, 0.0, 0.0],
        }
    }

    /// Uniforms for an on-screen canvas of `w x h` physical pixels whose top-left corner is
    /// at `origin_px` in the framebuffer: instances laid out over the square `view` are
    /// zoomed by `zoom` around `center` (in the view's 0..1 units), fitted to the shorter side.
    #[must_use]
    pub fn canvas(
        opts: &RenderOptions,
        view: &View,
        w: f32,
        h: f32,
        origin_px: [f32; 2],
        zoom: f32,
        center: [f32; 2],
    ) -> Self {
        let side = w.min(h).max(1.0);
        let virt = (side * zoom).clamp(1.0, 1.0e9) as u32;
        let mut u = Self::new(opts, view, virt, virt);
        let (sx, sy) = (zoom * side / w.max(1.0), zoom * side / h.max(1.0));
        let (ox, oy) = (0.5 - center[0] * sx, 0.5 - center[1] * sy);
        u.size = [w, h];
        u.xform = [sx, sy, ox, oy];
        u.grid_origin = [
            u.grid_origin[0] + ox * w + origin_px[0],
            u.grid_origin[1] + oy * h + origin_px[1],
        ];
        u
    }

    /// Pans and zooms instances laid out for another view: `scale` and `offset` act on
    /// their 0..1 centres (see `points.wgsl`).
    #[must_use]
    pub fn with_transform(mut self, scale: [f32; 2], offset: [f32; 2]) -> Self {
        self.xform = [scale[0], scale[1], offset[0], offset[1]];
        self
    }
}

/// One disk: centre in `0..1` of the target (y down), its order `t` in `0..1`, and its
/// size as a multiple of the uniform radius (1 unless the set has a radius field).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct Instance {
    center: [f32; 2],
    t: f32,
    scale: f32,
}

/// The bind group layout of one uniform buffer at binding 0, seen by both stages, and the
/// pipeline layout over it: what every render pipeline here binds.
fn uniform_layout(
    device: &wgpu::Device,
    label: &str,
) -> (wgpu::BindGroupLayout, wgpu::PipelineLayout) {
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        }],
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    (layout, pipeline_layout)
}

/// The bind group of `uniform` for a layout made by [`uniform_layout`].
fn uniform_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    label: &str,
    uniform: &wgpu::Buffer,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: uniform.as_entire_binding(),
        }],
    })
}

/// Projects a set onto two of its axes.
///
/// # Errors
/// [`GpuError::Parameter`] (`axes`) when an axis is out of range or the two are equal.
pub fn project(set: &PointSet, axes: (usize, usize)) -> Result<Vec<[f64; 2]>> {
    let (i, j) = axes;
    if set.dim == 1 {
        // A 1D set is drawn on a line.
        return Ok(set.iter().map(|p| [p[0], 0.5]).collect());
    }
    if i >= set.dim || j >= set.dim || i == j {
        return Err(GpuError::parameter_error(
            "axes",
            format!("must be two different axes below {}, got {i},{j}", set.dim),
        ));
    }
    Ok(set.iter().map(|p| [p[i], p[j]]).collect())
}

/// GPU buffers for one drawing: uniforms, bind group and instances.
#[derive(Debug)]
pub struct PointBuffers {
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    instances: wgpu::Buffer,
    count: u32,
    grid: bool,
    /// Draw single pixels (see [`Uniforms::dots`]); set again by [`PointRenderer::update`].
    dots: std::sync::atomic::AtomicBool,
}

/// From this many samples on, disks under a pixel across are drawn as single pixels (a point
/// list): on a software rasteriser a million disks' quads took 1.1 s of a frame.
pub const DOTS_FROM: u32 = 200_000;

/// Pipelines for disks and the grid, for one target format and sample count.
#[derive(Debug)]
pub struct PointRenderer {
    points: wgpu::RenderPipeline,
    dots: wgpu::RenderPipeline,
    grid: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

impl PointRenderer {
    /// Pipelines drawing into `format` at `samples` samples per pixel.
    #[must_use]
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Self {
        let module = shaders::module(device, "points.wgsl", shaders::POINTS);
        let (layout, pipeline_layout) = uniform_layout(device, "points");
        let blend = Some(wgpu::ColorTargetState {
            format,
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            write_mask: wgpu::ColorWrites::ALL,
        });
        let multisample = wgpu::MultisampleState {
            count: samples,
            mask: !0,
            alpha_to_coverage_enabled: false,
        };
        let make = |label, vs, fs, buffers: &[Option<wgpu::VertexBufferLayout<'_>>], topology| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some(vs),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology,
                    ..wgpu::PrimitiveState::default()
                },
                depth_stencil: None,
                multisample,
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(fs),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: std::slice::from_ref(&blend),
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let instance_layout = wgpu::VertexBufferLayout {
            array_stride: core::mem::size_of::<Instance>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32, 2 => Float32],
        };
        let dot_layout = wgpu::VertexBufferLayout {
            step_mode: wgpu::VertexStepMode::Vertex,
            ..instance_layout.clone()
        };
        Self {
            points: make(
                "points",
                "vs_points",
                "fs_points",
                &[Some(instance_layout)],
                wgpu::PrimitiveTopology::TriangleStrip,
            ),
            dots: make(
                "dots",
                "vs_dots",
                "fs_dots",
                &[Some(dot_layout)],
                wgpu::PrimitiveTopology::PointList,
            ),
            grid: make(
                "grid",
                "vs_grid",
                "fs_grid",
                &[],
                wgpu::PrimitiveTopology::TriangleList,
            ),
            layout,
        }
    }

    /// Instances for `points` seen through `view`.
    #[must_use]
    pub fn instances(points: &[[f64; 2]], view: &View) -> Vec<Instance> {
        Self::instances_scaled(points, &[], view)
    }

    /// Instances for `points` seen through `view`, point `i` drawn `scales[i]` times the
    /// uniform size (1 where `scales` is shorter): a set under a radius field passes
    /// `r(p) / radius`, so disks of [`Style::Disks`] are `r(p) / 2`.
    #[must_use]
    pub fn instances_scaled(points: &[[f64; 2]], scales: &[f32], view: &View) -> Vec<Instance> {
        let (w, h) = (view.max[0] - view.min[0], view.max[1] - view.min[1]);
        let n = points.len().max(2) as f32 - 1.0;
        points
            .iter()
            .enumerate()
            .map(|(i, p)| Instance {
                center: [
                    ((p[0] - view.min[0]) / w) as f32,
                    ((view.max[1] - p[1]) / h) as f32,
                ],
                t: i as f32 / n,
                scale: scales.get(i).copied().unwrap_or(1.0),
            })
            .collect()
    }

    /// Uploads one drawing's data.
    #[must_use]
    pub fn buffers(
        &self,
        device: &wgpu::Device,
        uniforms: &Uniforms,
        instances: &[Instance],
        grid: bool,
    ) -> PointBuffers {
        use wgpu::util::DeviceExt;
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("points uniforms"),
            contents: bytemuck::bytes_of(uniforms),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let bind_group = uniform_bind_group(device, &self.layout, "points", &uniform);
        // A zero-sized vertex buffer is not allowed: keep one dummy instance.
        let dummy = [Instance {
            center: [0.0; 2],
            t: 0.0,
            scale: 1.0,
        }];
        let data: &[Instance] = if instances.is_empty() {
            &dummy
        } else {
            instances
        };
        let instances_buf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("points instances"),
            contents: bytemuck::cast_slice(data),
            usage: wgpu::BufferUsages::VERTEX,
        });
        PointBuffers {
            uniform,
            bind_group,
            instances: instances_buf,
            count: instances.len() as u32,
            grid,
            dots: uniforms.dots(instances.len()).into(),
        }
    }

    /// Rewrites the uniforms of existing buffers (pan, zoom, style).
    pub fn update(
        &self,
        queue: &wgpu::Queue,
        bufs: &PointBuffers,
        uniforms: &Uniforms,
        grid: bool,
    ) -> bool {
        queue.write_buffer(&bufs.uniform, 0, bytemuck::bytes_of(uniforms));
        bufs.dots.store(
            uniforms.dots(bufs.count as usize),
            std::sync::atomic::Ordering::Relaxed,
        );
        grid == bufs.grid
    }

    /// Records the drawing into a pass whose target matches this renderer.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, bufs: &PointBuffers) {
        pass.set_bind_group(0, &bufs.bind_group, &[]);
        if bufs.grid {
            pass.set_pipeline(&self.grid);
            pass.draw(0..3, 0..1);
        }
        if bufs.count > 0 {
            pass.set_vertex_buffer(0, bufs.instances.slice(..));
            if bufs.dots.load(std::sync::atomic::Ordering::Relaxed) {
                pass.set_pipeline(&self.dots);
                pass.draw(0..bufs.count, 0..1);
            } else {
                pass.set_pipeline(&self.points);
                pass.draw(0..4, 0..bufs.count);
            }
        }
    }

    /// Renders `points` offscreen and reads the image back.
    ///
    /// # Errors
    /// [`GpuError::InvalidSize`] and [`GpuError::Readback`].
    pub fn render(
        gpu: &Gpu,
        points: &[[f64; 2]],
        view: &View,
        opts: &RenderOptions,
    ) -> Result<RgbaImage> {
        Self::render_scaled(gpu, points, &[], view, opts)
    }

    /// [`PointRenderer::render`] with a size per point ([`PointRenderer::instances_scaled`]).
    ///
    /// # Errors
    /// As [`PointRenderer::render`].
    pub fn render_scaled(
        gpu: &Gpu,
        points: &[[f64; 2]],
        scales: &[f32],
        view: &View,
        opts: &RenderOptions,
    ) -> Result<RgbaImage> {
        let (width, height) = (opts.width, opts.height);
        let max = gpu.limits.max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(GpuError::InvalidSize { width, height, max });
        }
        let format = wgpu::TextureFormat::Rgba8UnormSrgb;
        let samples = if gpu.msaa4 { 4 } else { 1 };
        let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
        // Built once per device: a second render times the drawing, not the pipelines.
        struct Offscreen(PointRenderer);
        let renderer = gpu.cached(|g| Offscreen(Self::new(&g.device, format, samples)));
        let renderer = &renderer.0;
        let device = &gpu.device;
        let extent = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let target = |samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some("target"),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let resolved = target(
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let msaa = (samples > 1).then(|| target(samples, wgpu::TextureUsages::RENDER_ATTACHMENT));
        let resolved_view = resolved.create_view(&wgpu::TextureViewDescriptor::default());
        let msaa_view = msaa
            .as_ref()
            .map(|t| t.create_view(&wgpu::TextureViewDescriptor::default()));
        let uniforms = Uniforms::new(opts, view, width, height);
        let bufs = renderer.buffers(
            device,
            &uniforms,
            &Self::instances_scaled(points, scales, view),
            opts.grid.is_some(),
        );
        let bg = linear(opts.theme.palette()[0], 1.0);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("render"),
        });
        {
            let (view_tex, resolve) = match &msaa_view {
                Some(m) => (m, Some(&resolved_view)),
                None => (&resolved_view, None),
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("points"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: view_tex,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: f64::from(bg[0]),
                            g: f64::from(bg[1]),
                            b: f64::from(bg[2]),
                            a: 1.0,
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            renderer.draw(&mut pass, &bufs);
        }
        let image = read_texture(gpu, encoder, &resolved, width, height);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(GpuError::Validation(e.to_string()));
        }
        image
    }
}
