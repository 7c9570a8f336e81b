//! The surface renderer: a triangle mesh shaded, and 3D samples as depth-shaded dots on it,
//! seen through an orbiting camera (`surface.wgsl`). Offscreen with readback to an image
//! (`render --mesh`), or into any colour target with its own depth buffer (the viewer's 3D
//! view).

use super::readback::read_texture;
use super::style::{Theme, linear};
use crate::context::Gpu;
use crate::error::{GpuError, Result};
use crate::shaders;
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use image::RgbaImage;

/// The depth buffer's format.
pub const DEPTH: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// An orbiting camera: it looks at `target` from `distance` away, turned `yaw` about the
/// vertical (z) axis and raised `pitch` above the horizontal, both in radians. Positions are
/// drawn relative to `origin` (in f64), so a mesh far from zero keeps its f32 precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// What is subtracted from every position before it becomes f32.
    pub origin: [f64; 3],
    /// The point looked at, relative to `origin`.
    pub target: [f32; 3],
    /// The radius of a ball around `target` that holds the scene.
    pub radius: f32,
    /// From the target to the eye.
    pub distance: f32,
    /// Turn about the z axis.
    pub yaw: f32,
    /// Height above the horizontal plane, within about +-89 degrees.
    pub pitch: f32,
}

impl Camera {
    /// A camera that sees all of the box `min..max` from the front-right, a little above.
    #[must_use]
    pub fn fit(min: [f64; 3], max: [f64; 3]) -> Self {
        let half = [0, 1, 2].map(|a| (0.5 * (max[a] - min[a])) as f32);
        let radius = Vec3::from(half).length().max(1e-12);
        Self {
            origin: [0, 1, 2].map(|a| 0.5 * (min[a] + max[a])),
            target: [0.0; 3],
            radius,
            distance: 2.8 * radius,
            yaw: -0.6,
            pitch: 0.45,
        }
    }

    /// The eye's position.
    #[must_use]
    pub fn eye(&self) -> [f32; 3] {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let dir = Vec3::new(cp * cy, cp * sy, sp);
        (Vec3::from(self.target) + dir * self.distance).into()
    }

    /// Turns the camera by `dyaw` and `dpitch` radians (the pitch kept short of the poles).
    pub fn orbit(&mut self, dyaw: f32, dpitch: f32) {
        self.yaw += dyaw;
        self.pitch = (self.pitch + dpitch).clamp(-1.55, 1.55);
    }

    /// Moves the eye closer (`factor < 1`) or farther, kept between 0.05 and 50 scene radii.
    pub fn zoom(&mut self, factor: f32) {
        self.distance = (self.distance * factor).clamp(0.05 * self.radius, 50.0 * self.radius);
    }

    /// The eye distances of the scene's nearest and farthest points.
    fn depth_range(&self) -> (f32, f32) {
        let near = (self.distance - self.radius).max(0.0);
        (near, self.distance + self.radius)
    }

    /// The projection times the view, for a target of this aspect ratio (width / height).
    #[must_use]
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let (near, far) = self.depth_range();
        let near = near.max(self.radius * 1e-3);
        let view = Mat4::look_at_rh(self.eye().into(), self.target.into(), Vec3::Z);
        let proj = Mat4::perspective_rh(0.7, aspect.max(1e-6), near * 0.9, far * 1.1);
        proj * view
    }
}

/// How a surface is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceOptions {
    /// Output width in pixels.
    pub width: u32,
    /// Output height in pixels.
    pub height: u32,
    /// Background and dot colours.
    pub theme: Theme,
    /// Dot radius in pixels.
    pub dot_px: f32,
}

/// The uniform block of `surface.wgsl`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct SurfaceUniforms {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    light: [f32; 4],
    surface: [f32; 4],
    near: [f32; 4],
    far: [f32; 4],
    size_depth: [f32; 4],
}

impl SurfaceUniforms {
    /// The uniforms for `camera` and `opts` at `width x height` pixels.
    #[must_use]
    pub fn new(camera: &Camera, opts: &SurfaceOptions) -> Self {
        let (w, h) = (opts.width.max(1) as f32, opts.height.max(1) as f32);
        let eye = camera.eye();
        let (near, far) = camera.depth_range();
        let [_, fg, late, _] = opts.theme.palette();
        let surface = match opts.theme {
            Theme::Dark => [120, 128, 140],
            Theme::Light => [200, 196, 188],
        };
        // The key light from above the eye's left shoulder.
        let (sy, cy) = (camera.yaw + 0.8).sin_cos();
        Self {
            view_proj: camera.view_proj(w / h).to_cols_array_2d(),
            eye: [eye[0], eye[1], eye[2], opts.dot_px.max(0.5)],
            light: [cy, sy, 1.2, 0.0],
            surface: linear(surface, 1.0),
            near: linear(fg, 1.0),
            far: linear(late, 1.0),
            size_depth: [w, h, near, far],
        }
    }
}

/// A mesh's triangles as flat-shaded vertices (position, normal) and the dots' centres,
/// uploaded.
#[derive(Debug)]
pub struct SurfaceBuffers {
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    triangles: wgpu::Buffer,
    vertices: u32,
    dots: wgpu::Buffer,
    count: u32,
}

/// One vertex of a flat-shaded triangle.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct Vertex {
    pos: [f32; 3],
    normal: [f32; 3],
}

/// The mesh and dots pipelines, for one colour format (with [`DEPTH`]).
#[derive(Debug)]
pub struct SurfaceRenderer {
    mesh: wgpu::RenderPipeline,
    dots: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

impl SurfaceRenderer {
    /// Pipelines drawing into `format`, with a [`DEPTH`] depth buffer, one sample a pixel.
    #[must_use]
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = shaders::module(device, "surface.wgsl", shaders::SURFACE);
        let (layout, pipeline_layout) = super::uniform_layout(device, "surface");
        let target = Some(wgpu::ColorTargetState {
            format,
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            write_mask: wgpu::ColorWrites::ALL,
        });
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
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(fs),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: std::slice::from_ref(&target),
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let vertex_layout = wgpu::VertexBufferLayout {
            array_stride: core::mem::size_of::<Vertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
        };
        let dot_layout = wgpu::VertexBufferLayout {
            array_stride: 12,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3],
        };
        Self {
            mesh: make(
                "surface mesh",
                "vs_mesh",
                "fs_mesh",
                &[Some(vertex_layout)],
                wgpu::PrimitiveTopology::TriangleList,
            ),
            dots: make(
                "surface dots",
                "vs_dots",
                "fs_dots",
                &[Some(dot_layout)],
                wgpu::PrimitiveTopology::TriangleStrip,
            ),
            layout,
        }
    }

    /// Uploads a mesh (`triangles` index `vertices`; none for dots alone) and dots, each
    /// position less `origin` ([`Camera::origin`]).
    #[must_use]
    pub fn buffers(
        &self,
        device: &wgpu::Device,
        uniforms: &SurfaceUniforms,
        origin: [f64; 3],
        (vertices, triangles): (&[[f64; 3]], &[[u32; 3]]),
        dots: &[[f64; 3]],
    ) -> SurfaceBuffers {
        use wgpu::util::DeviceExt;
        let shift = |p: &[f64; 3]| [0, 1, 2].map(|a| (p[a] - origin[a]) as f32);
        let flat = flat_shaded(vertices, triangles, &shift);
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("surface uniforms"),
            contents: bytemuck::bytes_of(uniforms),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let bind_group = super::uniform_bind_group(device, &self.layout, "surface", &uniform);
        // A zero-sized vertex buffer is not allowed: keep one dummy element.
        let zero = Vertex::zeroed();
        let tri_data: &[Vertex] = if flat.is_empty() {
            std::slice::from_ref(&zero)
        } else {
            &flat
        };
        let mut centres: Vec<[f32; 3]> = dots.iter().map(shift).collect();
        let count = centres.len() as u32;
        if centres.is_empty() {
            centres.push([0.0; 3]);
        }
        SurfaceBuffers {
            uniform,
            bind_group,
            triangles: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("surface triangles"),
                contents: bytemuck::cast_slice(tri_data),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            vertices: flat.len() as u32,
            dots: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("surface dots"),
                contents: bytemuck::cast_slice(&centres),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            count,
        }
    }

    /// Rewrites the uniforms of existing buffers (the camera moved).
    pub fn update(&self, queue: &wgpu::Queue, bufs: &SurfaceBuffers, uniforms: &SurfaceUniforms) {
        queue.write_buffer(&bufs.uniform, 0, bytemuck::bytes_of(uniforms));
    }

    /// Draws the mesh, then the dots, into a pass with a [`DEPTH`] attachment.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, bufs: &SurfaceBuffers) {
        pass.set_bind_group(0, &bufs.bind_group, &[]);
        if bufs.vertices > 0 {
            pass.set_pipeline(&self.mesh);
            pass.set_vertex_buffer(0, bufs.triangles.slice(..));
            pass.draw(0..bufs.vertices, 0..1);
        }
        if bufs.count > 0 {
            pass.set_pipeline(&self.dots);
            pass.set_vertex_buffer(0, bufs.dots.slice(..));
            pass.draw(0..4, 0..bufs.count);
        }
    }

    /// Records a pass that clears `color` and `depth` to the theme's background and draws.
    pub fn pass(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        color: &wgpu::TextureView,
        depth: &wgpu::TextureView,
        theme: Theme,
        bufs: &SurfaceBuffers,
    ) {
        let bg = linear(theme.palette()[0], 1.0);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("surface"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                depth_slice: None,
                resolve_target: None,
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
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        self.draw(&mut pass, bufs);
    }

    /// Renders a mesh and dots offscreen and reads the image back.
    ///
    /// # Errors
    /// [`GpuError::InvalidSize`] for a zero or oversized image, [`GpuError::Validation`].
    pub fn render(
        gpu: &Gpu,
        vertices: &[[f64; 3]],
        triangles: &[[u32; 3]],
        dots: &[[f64; 3]],
        camera: &Camera,
        opts: &SurfaceOptions,
    ) -> Result<RgbaImage> {
        let (width, height) = (opts.width, opts.height);
        let max = gpu.limits.max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(GpuError::InvalidSize { width, height, max });
        }
        let format = wgpu::TextureFormat::Rgba8UnormSrgb;
        let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
        struct Offscreen(SurfaceRenderer);
        let renderer = gpu.cached(|g| Offscreen(Self::new(&g.device, format)));
        let renderer = &renderer.0;
        let (color, depth) = targets(&gpu.device, width, height, format);
        let bufs = renderer.buffers(
            &gpu.device,
            &SurfaceUniforms::new(camera, opts),
            camera.origin,
            (vertices, triangles),
            dots,
        );
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("surface"),
            });
        renderer.pass(
            &mut encoder,
            &color.create_view(&wgpu::TextureViewDescriptor::default()),
            &depth.create_view(&wgpu::TextureViewDescriptor::default()),
            opts.theme,
            &bufs,
        );
        let image = read_texture(gpu, encoder, &color, width, height);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(GpuError::Validation(e.to_string()));
        }
        image
    }
}

/// A colour texture (render target, copy source, sampled) and a [`DEPTH`] texture.
#[must_use]
pub fn targets(
    device: &wgpu::Device,
    width: u32,
    height: u32,
    format: wgpu::TextureFormat,
) -> (wgpu::Texture, wgpu::Texture) {
    let extent = wgpu::Extent3d {
        width,
        height,
        depth_or_array_layers: 1,
    };
    let make = |label, format, usage| {
        device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
    };
    (
        make(
            "surface colour",
            format,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::TEXTURE_BINDING,
        ),
        make(
            "surface depth",
            DEPTH,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        ),
    )
}

/// Three vertices per triangle, each with the triangle's unit normal (zero-area ones dropped).
fn flat_shaded(
    vertices: &[[f64; 3]],
    triangles: &[[u32; 3]],
    shift: &dyn Fn(&[f64; 3]) -> [f32; 3],
) -> Vec<Vertex> {
    let mut out = Vec::with_capacity(3 * triangles.len());
    for t in triangles {
        let Some(p) = t
            .iter()
            .map(|&i| vertices.get(i as usize).map(|v| Vec3::from(shift(v))))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        if !(n.length_squared() > 0.0) {
            continue;
        }
        let normal = n.normalize().into();
        out.extend(p.iter().map(|q| Vertex {
            pos: (*q).into(),
            normal,
        }));
    }
    out
}
