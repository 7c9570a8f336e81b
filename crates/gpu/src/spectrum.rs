//! The periodogram on the GPU: the `periodogram` entry point of `shaders/spectrum.wgsl`, whose
//! CPU twin is [`poisson_measure::spectrum::periodogram`]. [`analyse`] runs PSA's analysis
//! (`poisson_measure::psa`) on a GPU when one is given.

use crate::context::Gpu;
use crate::error::{GpuError, Result};
use crate::shaders;
use poisson_measure::psa::{Analysis, Request};
use poisson_measure::spectrum::{Cpu, Periodogram, Spectrum, Weighted, check_inputs};

/// The same periodogram on the GPU.
///
/// # Errors
/// [`GpuError::Input`] for a bad size or no sets, [`GpuError::Readback`].
pub fn periodogram_gpu(gpu: &Gpu, sets: &[Vec<[u32; 2]>], size: usize) -> Result<Spectrum> {
    let sets: Vec<Weighted> = sets.iter().map(|s| Weighted::unit(s.clone())).collect();
    periodogram_weighted_gpu(gpu, &sets, size)
}

/// [`poisson_measure::spectrum::periodogram_weighted`] on the GPU.
///
/// # Errors
/// As [`periodogram_gpu`].
pub fn periodogram_weighted_gpu(gpu: &Gpu, sets: &[Weighted], size: usize) -> Result<Spectrum> {
    use wgpu::util::DeviceExt;
    let norms = check_inputs(sets, size)?;
    let device = &gpu.device;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    // Built once per device, so repeated spectra time the work, not shader compilation.
    struct PeriodogramPipeline(wgpu::ComputePipeline);
    let pipeline = gpu.cached(|g| {
        PeriodogramPipeline(shaders::compute(
            &g.device,
            "spectrum.wgsl",
            shaders::SPECTRUM,
            "periodogram",
        ))
    });
    let pipeline = &pipeline.0;
    let cells = (size * size) as u64;
    let power = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("power"),
        size: cells * 4,
        usage: wgpu::BufferUsages::STORAGE
            | wgpu::BufferUsages::COPY_SRC
            | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let readback = gpu.readback_buffer("power readback", cells * 4);
    let groups = (cells as u32).div_ceil(64);
    let (gx, gy) = (groups.min(32_768), groups.div_ceil(32_768));
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("spectrum"),
    });
    encoder.clear_buffer(&power, 0, None);
    let m = norms.iter().filter(|&&n| n > 0.0).count();
    // Keep the buffers alive until the submit.
    let mut keep = Vec::new();
    for (set, &norm) in sets.iter().zip(&norms).filter(|(_, n)| **n > 0.0) {
        let params: [u32; 4] = [
            size as u32,
            set.points.len() as u32,
            ((1.0 / (norm * m as f64)) as f32).to_bits(),
            0,
        ];
        let pbuf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("spectrum params"),
            contents: bytemuck::cast_slice(&params),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let points = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("spectrum points"),
            contents: bytemuck::cast_slice(set.points.as_slice()),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let weights = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("spectrum weights"),
            contents: bytemuck::cast_slice(set.weights.as_slice()),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let bind = gpu.bind_buffers("spectrum", pipeline, &[&pbuf, &points, &power, &weights]);
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("periodogram"),
                timestamp_writes: None,
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups(gx, gy, 1);
        }
        keep.push((pbuf, points, weights, bind));
    }
    encoder.copy_buffer_to_buffer(&power, 0, &readback, 0, cells * 4);
    gpu.queue.submit([encoder.finish()]);
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Validation(e.to_string()));
    }
    let bytes = gpu.read_buffer(&readback)?;
    drop(keep);
    let power = bytemuck::cast_slice::<u8, f32>(&bytes)
        .iter()
        .map(|&p| f64::from(p))
        .collect();
    Ok(Spectrum { size, power })
}

impl Periodogram for Gpu {
    type Error = GpuError;

    fn periodogram_weighted(&self, sets: &[Weighted], size: usize) -> Result<Spectrum> {
        periodogram_weighted_gpu(self, sets, size)
    }
}

/// PSA's analysis ([`poisson_measure::psa::analyse`]) on `gpu` when given, else with the CPU
/// twin; the numbers agree to float precision either way.
///
/// # Errors
/// As [`poisson_measure::psa::analyse`], and the GPU's own.
pub fn analyse(sets: &[Vec<[f64; 2]>], request: &Request, gpu: Option<&Gpu>) -> Result<Analysis> {
    match gpu {
        Some(g) => poisson_measure::psa::analyse(sets, request, g),
        None => Ok(poisson_measure::psa::analyse(sets, request, &Cpu)?),
    }
}
