//! The point renderer: instanced anti-aliased disks (and a background-grid overlay) into any
//! target, offscreen with readback to an image, or inside another render pass (the viewer).

use crate::{Gpu, GpuError, Result, shaders};
use bytemuck::{Pod, Zeroable};
use image::RgbaImage;
use poisson_core::PointSet;

/// How samples are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    /// Small dots of a fixed pixel size.
    #[default]
    Dots,
    /// Disks of radius r/2: they touch but never overlap, which shows the packing.
    Disks,
}

impl core::str::FromStr for Style {
    type Err = GpuError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "dots" => Ok(Self::Dots),
            "disks" => Ok(Self::Disks),
            _ => Err(GpuError::parameter_error(
                "style",
                format!("must be dots or disks, got {s:?}"),
            )),
        }
    }
}

/// Colour scheme: the seed paper's `make draw` (light on dark) and `make draw-white`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Theme {
    /// Light samples on a dark background.
    #[default]
    Dark,
    /// Dark samples on white.
    Light,
}

impl core::str::FromStr for Theme {
    type Err = GpuError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "dark" => Ok(Self::Dark),
            "light" => Ok(Self::Light),
            _ => Err(GpuError::parameter_error(
                "theme",
                format!("must be dark or light, got {s:?}"),
            )),
        }
    }
}

/// sRGB bytes to linear floats (the target is an sRGB format, so blending is linear).
fn linear(rgb: [u8; 3], a: f32) -> [f32; 4] {
    let f = |c: u8| {
        let c = f32::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    [f(rgb[0]), f(rgb[1]), f(rgb[2]), a]
}

impl Theme {
    /// Background, sample, late-sample (by order) and grid colours, as sRGB bytes.
    #[must_use]
    pub fn palette(self) -> [[u8; 3]; 4] {
        match self {
            Self::Dark => [[16, 20, 24], [240, 230, 200], [90, 170, 255], [60, 70, 80]],
            Self::Light => [
                [255, 255, 255],
                [20, 20, 20],
                [200, 50, 40],
                [205, 205, 205],
            ],
        }
    }
}

/// The window of the domain that maps onto the image (y up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Lower-left corner in domain units.
    pub min: [f64; 2],
    /// Upper-right corner in domain units.
    pub max: [f64; 2],
}

impl View {
    /// The smallest window around `min..max` with the image's aspect ratio, centred, with
    /// a small margin.
    #[must_use]
    pub fn fit(min: [f64; 2], max: [f64; 2], width: u32, height: u32, margin: f64) -> Self {
        let (w, h) = (
            (max[0] - min[0]) * (1.0 + 2.0 * margin),
            (max[1] - min[1]) * (1.0 + 2.0 * margin),
        );
        let aspect = f64::from(width) / f64::from(height.max(1));
        let (w, h) = if w / h > aspect {
            (w, w / aspect)
        } else {
            (h * aspect, h)
        };
        let c = [0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1])];
        Self {
            min: [c[0] - 0.5 * w, c[1] - 0.5 * h],
            max: [c[0] + 0.5 * w, c[1] + 0.5 * h],
        }
    }

    /// Pixels per domain unit along x for an image `width` wide.
    #[must_use]
    pub fn scale(&self, width: u32) -> f64 {
        f64::from(width) / (self.max[0] - self.min[0])
    }
}

/// What to draw and how.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Dots or disks.
    pub style: Style,
    /// Colours.
    pub theme: Theme,
    /// The sampling radius (disks are r/2).
    pub radius: f64,
    /// Dot radius in pixels for [`Style::Dots`].
    pub dot_px: f32,
    /// Draw the background grid with this cell size (domain units) from `grid_origin`.
    pub grid: Option<f64>,
    /// Where grid line 0 lies (domain units).
    pub grid_origin: [f64; 2],
    /// Colour samples by insertion order.
    pub by_order: bool,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 1024,
            height: 1024,
            style: Style::Dots,
            theme: Theme::Dark,
            radius: 0.01,
            dot_px: 1.6,
            grid: None,
            grid_origin: [0.0, 0.0],
            by_order: false,
        }
    }
}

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
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("points"),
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
            label: Some("points"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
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
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("points"),
            layout: &self.layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            }],
        });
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

/// Copies an RGBA8 texture to the host, stripping the 256-byte row padding.
fn read_texture(
    gpu: &Gpu,
    mut encoder: wgpu::CommandEncoder,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
) -> Result<RgbaImage> {
    let row = width * 4;
    let padded =
        row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(padded) * u64::from(height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    gpu.queue.submit([encoder.finish()]);
    let data = gpu.read_buffer(&buffer)?;
    let mut pixels = Vec::with_capacity((row * height) as usize);
    for y in 0..height as usize {
        let start = y * padded as usize;
        pixels.extend_from_slice(&data[start..start + row as usize]);
    }
    RgbaImage::from_raw(width, height, pixels)
        .ok_or_else(|| GpuError::Readback("bad image size".into()))
}
