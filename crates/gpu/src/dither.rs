//! The driver of the `dither` shader (`shaders/dither.wgsl`): a picture dithered with a
//! tiled blue-noise mask on the GPU, the same bytes as its CPU twin `poisson_noise::dither`.

use crate::context::Gpu;
use crate::error::{GpuError, Result};
use crate::shaders;
use poisson_noise::{Grey, Thresholds, check_dither};

/// Pads `bytes` to whole 32-bit words.
fn words(mut bytes: Vec<u8>) -> Vec<u8> {
    bytes.resize(bytes.len().div_ceil(4).max(1) * 4, 0);
    bytes
}

/// `image` dithered to `levels` grey levels with `mask` tiled over it, on `gpu`.
///
/// # Errors
/// As [`poisson_noise::check_dither`] ([`GpuError::Parameter`] naming `mask`, `picture` or
/// `levels`), and the device's validation or readback errors.
pub fn dither(gpu: &Gpu, image: &Grey, mask: &Thresholds, levels: u32) -> Result<Vec<u8>> {
    use wgpu::util::DeviceExt;
    check_dither(image, mask, levels).map_err(|e| GpuError::Parameter {
        name: e.parameter().unwrap_or("mask"),
        message: e.to_string(),
    })?;
    let device = &gpu.device;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    struct DitherPipeline(wgpu::ComputePipeline);
    let pipeline = gpu.cached(|g| {
        DitherPipeline(shaders::compute(
            &g.device,
            "dither.wgsl",
            shaders::DITHER,
            "dither",
        ))
    });
    let pipeline = &pipeline.0;
    let n = image.values.len();
    let params: [u32; 8] = [
        image.width as u32,
        image.height as u32,
        mask.width as u32,
        mask.height as u32,
        levels,
        0,
        0,
        0,
    ];
    let buffer = |label, contents: &[u8], usage| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents,
            usage,
        })
    };
    let pbuf = buffer(
        "dither params",
        bytemuck::cast_slice(&params),
        wgpu::BufferUsages::UNIFORM,
    );
    let img = buffer(
        "dither image",
        &words(image.values.clone()),
        wgpu::BufferUsages::STORAGE,
    );
    let thresholds: Vec<u8> = mask.values.iter().flat_map(|t| t.to_le_bytes()).collect();
    let mbuf = buffer(
        "dither mask",
        &words(thresholds),
        wgpu::BufferUsages::STORAGE,
    );
    let out_len = (n.div_ceil(4).max(1) * 4) as u64;
    let out = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("dithered"),
        size: out_len,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = gpu.readback_buffer("dithered readback", out_len);
    let bind = gpu.bind_buffers("dither", pipeline, &[&pbuf, &img, &mbuf, &out]);
    let groups = (n.div_ceil(4) as u32).div_ceil(64);
    let (gx, gy) = (groups.min(32_768), groups.div_ceil(32_768));
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("dither"),
    });
    {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("dither"),
            timestamp_writes: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(gx, gy, 1);
    }
    encoder.copy_buffer_to_buffer(&out, 0, &readback, 0, out_len);
    gpu.queue.submit([encoder.finish()]);
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Validation(e.to_string()));
    }
    let mut bytes = gpu.read_buffer(&readback)?;
    bytes.truncate(n);
    Ok(bytes)
}
