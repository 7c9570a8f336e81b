//! The renderer: the scene packed for the GPU, the CPU twin of `shaders/trace.wgsl`, and the
//! compute pipeline. Both read the same sample vectors and do the same f32 arithmetic.
//!
//! Direct lighting only: a primary ray (pixel area, lens, time) finds the nearest sphere or
//! plane; the hit point is lit by the area light (one point on it per sample, with a shadow
//! ray) or by the sun, plus a little sky light.

use crate::gpu_layout::Packed;
use crate::vec3::{add, cross, dot, hadamard, mul, normalize, sub};
use poisson_gpu::{Gpu, GpuError, shaders};

/// Floats of one packed vec4.
pub type V4 = [f32; 4];

const EPS: f32 = 1e-3;

/// Nearest hit: distance, normal, albedo.
fn hit(sc: &Packed, o: [f32; 3], d: [f32; 3], time: f32) -> Option<(f32, [f32; 3], [f32; 3])> {
    let mut best: Option<(f32, [f32; 3], [f32; 3])> = None;
    for s in &sc.spheres {
        let c = add(s.center, mul(s.velocity, time));
        let r = s.radius;
        let oc = sub(o, c);
        let b = dot(oc, d);
        let cc = dot(oc, oc) - r * r;
        let disc = b * b - cc;
        if disc < 0.0 {
            continue;
        }
        let sq = disc.sqrt();
        let mut t = -b - sq;
        if t < EPS {
            t = -b + sq;
        }
        if t >= EPS && best.is_none_or(|b| t < b.0) {
            let p = add(o, mul(d, t));
            best = Some((t, mul(sub(p, c), 1.0 / r), s.albedo));
        }
    }
    for pl in &sc.planes {
        let n = pl.normal;
        let denom = dot(n, d);
        if denom.abs() < 1e-6 {
            continue;
        }
        let t = (pl.offset - dot(n, o)) / denom;
        if t >= EPS && best.is_none_or(|b| t < b.0) {
            let mut albedo = pl.albedo;
            let checker = pl.checker;
            if checker > 0.0 {
                let p = add(o, mul(d, t));
                let k = (p[0] / checker).floor() + (p[2] / checker).floor();
                if k - 2.0 * (k * 0.5).floor() > 0.5 {
                    albedo = mul(albedo, 0.35);
                }
            }
            best = Some((t, n, albedo));
        }
    }
    best
}

/// The colour seen along one sample vector `s` through pixel (x, y).
#[must_use]
pub fn shade(sc: &Packed, x: u32, y: u32, width: u32, height: u32, s: &[f32]) -> [f32; 3] {
    let h = &sc.header;
    let origin = h.origin;
    let tan = h.tan_half;
    let fwd = h.forward;
    let aperture = h.aperture;
    let right = h.right;
    let focus = h.focus;
    let up = h.up;
    let aspect = h.aspect;
    let (lens, time_dim, light_dim) = (h.lens_dim, h.time_dim, h.light_dim);
    let sx = ((x as f32 + s[0]) / width as f32) * 2.0 - 1.0;
    let sy = 1.0 - ((y as f32 + s[1]) / height as f32) * 2.0;
    let mut d = normalize(add(
        fwd,
        add(mul(right, sx * tan * aspect), mul(up, sy * tan)),
    ));
    let mut o = origin;
    if lens >= 0 {
        let li = lens as usize;
        let r = aperture * s[li].sqrt();
        let th = 6.283_185_5 * s[li + 1];
        let fp = add(origin, mul(d, focus / dot(d, fwd)));
        o = add(origin, add(mul(right, r * th.cos()), mul(up, r * th.sin())));
        d = normalize(sub(fp, o));
    }
    let time = if time_dim >= 0 {
        s[time_dim as usize]
    } else {
        0.0
    };
    let sky = h.sky;
    let Some((t, mut n, albedo)) = hit(sc, o, d, time) else {
        return sky;
    };
    if dot(n, d) > 0.0 {
        n = mul(n, -1.0);
    }
    let p = add(o, mul(d, t));
    let from = add(p, mul(n, EPS));
    let mut col = hadamard(albedo, mul(sky, 0.3));
    if h.has_light != 0 {
        let (lu, lv) = (h.light_u, h.light_v);
        let (a, b) = if light_dim >= 0 {
            let i = light_dim as usize;
            (s[i], s[i + 1])
        } else {
            (0.5, 0.5)
        };
        let q = add(h.light_corner, add(mul(lu, a), mul(lv, b)));
        let wi = sub(q, from);
        let dist2 = dot(wi, wi);
        let dist = dist2.sqrt();
        let w = mul(wi, 1.0 / dist);
        let cos_s = dot(n, w);
        let ln = cross(lu, lv);
        let area = dot(ln, ln).sqrt();
        let cos_l = (dot(ln, w) / area).abs();
        if cos_s > 0.0 && hit(sc, from, w, time).is_none_or(|h| h.0 > dist - EPS) {
            let g = cos_s * cos_l * area / (core::f32::consts::PI * dist2);
            col = add(col, mul(hadamard(albedo, h.emission), g));
        }
    } else if h.has_sun != 0 {
        let sun = h.sun_dir;
        let cos_s = dot(n, sun);
        if cos_s > 0.0 && hit(sc, from, sun, time).is_none() {
            col = add(col, mul(hadamard(albedo, h.sun_color), cos_s));
        }
    }
    col
}

/// The shape of a render: image size and sample vectors per pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Samples per pixel.
    pub spp: usize,
    /// Values per sample vector (the scene's sample dimension).
    pub dim: usize,
}

/// Renders on the CPU: `samples` holds `spp * dim` values per pixel, row-major pixels.
/// Returns linear RGBA (alpha 1) per pixel.
#[must_use]
pub fn render_cpu(sc: &Packed, samples: &[f32], frame: Frame) -> Vec<V4> {
    let Frame {
        width,
        height,
        spp,
        dim,
    } = frame;
    let mut out = vec![[0.0; 4]; (width * height) as usize];
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let rows_per = (height as usize).div_ceil(threads).max(1);
    std::thread::scope(|scope| {
        for (chunk_idx, chunk) in out.chunks_mut(rows_per * width as usize).enumerate() {
            scope.spawn(move || {
                for (i, px) in chunk.iter_mut().enumerate() {
                    let idx = chunk_idx * rows_per * width as usize + i;
                    let (x, y) = ((idx % width as usize) as u32, (idx / width as usize) as u32);
                    let mut acc = [0.0f32; 3];
                    for k in 0..spp {
                        let base = (idx * spp + k) * dim;
                        acc = add(
                            acc,
                            shade(sc, x, y, width, height, &samples[base..base + dim]),
                        );
                    }
                    let m = mul(acc, 1.0 / spp as f32);
                    *px = [m[0], m[1], m[2], 1.0];
                }
            });
        }
    });
    out
}

/// The most sample data one dispatch binds (lavapipe and most GPUs allow 128 MiB).
const MAX_BINDING: usize = 120 << 20;

/// The scene's storage buffers: its header, spheres and planes. A storage binding cannot be
/// empty: a scene without spheres or planes binds one zeroed element, which the header's
/// counts leave unread.
fn scene_buffers(device: &wgpu::Device, sc: &Packed) -> [wgpu::Buffer; 3] {
    use bytemuck::Zeroable;
    use wgpu::util::DeviceExt;
    let storage = |label, contents: &[u8]| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents,
            usage: wgpu::BufferUsages::STORAGE,
        })
    };
    let zero_sphere = [crate::gpu_layout::Sphere::zeroed()];
    let zero_plane = [crate::gpu_layout::Plane::zeroed()];
    let spheres = if sc.spheres.is_empty() {
        &zero_sphere[..]
    } else {
        &sc.spheres
    };
    let planes = if sc.planes.is_empty() {
        &zero_plane[..]
    } else {
        &sc.planes
    };
    [
        storage("scene header", bytemuck::bytes_of(&sc.header)),
        storage("scene spheres", bytemuck::cast_slice(spheres)),
        storage("scene planes", bytemuck::cast_slice(planes)),
    ]
}

/// Renders on the GPU with `shaders/trace.wgsl`, in bands of rows so each band's samples fit
/// one storage binding.
///
/// # Errors
/// [`GpuError::Parameter`] naming `spp` when one row of samples is too large to bind,
/// validation and readback errors.
pub fn render_gpu(
    gpu: &Gpu,
    sc: &Packed,
    samples: &[f32],
    frame: Frame,
) -> Result<Vec<V4>, GpuError> {
    use wgpu::util::DeviceExt;
    let Frame {
        width,
        height,
        spp,
        dim,
    } = frame;
    let row_bytes = width as usize * spp * dim * 4;
    if row_bytes > MAX_BINDING {
        return Err(GpuError::parameter_error(
            "spp",
            format!(
                "{spp}: one row of samples needs {row_bytes} bytes, over {MAX_BINDING}: lower spp or the width"
            ),
        ));
    }
    let device = &gpu.device;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    // Built once per device: the trace study renders many frames.
    struct Tracer(wgpu::ComputePipeline);
    let pipeline = gpu.cached(|g| {
        Tracer(shaders::compute(
            &g.device,
            "trace.wgsl",
            shaders::TRACE,
            "trace",
        ))
    });
    let pipeline = &pipeline.0;
    let [header_buf, sphere_buf, plane_buf] = scene_buffers(device, sc);
    let rows_per_band = (MAX_BINDING / row_bytes).clamp(1, height as usize) as u32;
    let mut out: Vec<V4> = Vec::with_capacity((width * height) as usize);
    let mut y0 = 0u32;
    while y0 < height {
        let rows = rows_per_band.min(height - y0);
        let pixels = (width * rows) as usize;
        let first = (y0 * width) as usize * spp * dim;
        let band = &samples[first..first + pixels * spp * dim];
        let params: [u32; 8] = [width, height, spp as u32, dim as u32, y0, rows, 0, 0];
        let pbuf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("trace params"),
            contents: bytemuck::cast_slice(&params),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let sbuf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("trace samples"),
            contents: bytemuck::cast_slice(band),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let size = (pixels * 16) as u64;
        let obuf = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("trace out"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = gpu.readback_buffer("trace readback", size);
        let bind = gpu.bind_buffers(
            "trace",
            pipeline,
            &[&pbuf, &header_buf, &sphere_buf, &plane_buf, &sbuf, &obuf],
        );
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("trace"),
        });
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("trace"),
                timestamp_writes: None,
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups(width.div_ceil(8), rows.div_ceil(8), 1);
        }
        encoder.copy_buffer_to_buffer(&obuf, 0, &readback, 0, size);
        gpu.queue.submit([encoder.finish()]);
        let bytes = gpu.read_buffer(&readback)?;
        out.extend_from_slice(bytemuck::cast_slice::<u8, V4>(&bytes));
        y0 += rows;
    }
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Validation(e.to_string()));
    }
    Ok(out)
}

/// Linear RGBA to an 8-bit sRGB-ish image (gamma 2.2, clamped).
#[must_use]
pub fn to_image(pixels: &[V4], width: u32, height: u32) -> image::RgbaImage {
    let mut img = image::RgbaImage::new(width, height);
    for (i, p) in pixels.iter().enumerate() {
        let c = |v: f32| (v.clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0).round() as u8;
        img.put_pixel(
            (i % width as usize) as u32,
            (i / width as usize) as u32,
            image::Rgba([c(p[0]), c(p[1]), c(p[2]), 255]),
        );
    }
    img
}
