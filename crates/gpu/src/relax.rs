//! The driver of `shaders/gbn.wgsl`: Gaussian blue-noise relaxation ([`poisson_relax`]) on a
//! device, four dispatches an iteration (count, scan, scatter, step), giving the positions of
//! its CPU twin [`poisson_relax::gbn::gbn_step`] word for word and the same energies.

use crate::context::{Gpu, adapter_summary};
use crate::error::{GpuError, Result};
use crate::shaders;
use poisson_relax::{Bounds, GPU_MAX_DIM, Plan, Relax, Relaxed};

/// Threads in a workgroup of the per-point passes, as in the shader.
const GROUP: u64 = 64;
/// Workgroups along x before a dispatch uses y.
const ROW: u64 = 32_768;
/// Iterations between two reads of the energies (the progress callback's cadence).
const BATCH: usize = 8;

/// The four pipelines, built once per device.
struct Pipelines {
    count: wgpu::ComputePipeline,
    scan: wgpu::ComputePipeline,
    scatter: wgpu::ComputePipeline,
    step: wgpu::ComputePipeline,
}

/// The bindings each entry point reads (its layout is derived from the shader, so a bind
/// group names exactly these).
const COUNT: &[u32] = &[0, 2, 4, 5, 10];
const SCAN: &[u32] = &[0, 5, 6];
const SCATTER: &[u32] = &[0, 4, 6, 7, 10];
const STEP: &[u32] = &[0, 1, 2, 3, 6, 7, 8, 9, 11];

/// Loop iterations one invocation of `gbn_step` is given a dispatch: a quarter of lavapipe's
/// loop limiter (65,535 an invocation, past which Mesa leaves the loops silently).
const LOOP_BUDGET: f64 = 16_384.0;

/// The dispatches a step is split into, each over every `parts`-th (cell, wall mask) pair
/// around a point: the most loop iterations one invocation may make (the cells around it
/// times the masks of the walls it can be near, the mean points a cell, about `3 dim + 8`
/// iterations a neighbour and mask) within [`LOOP_BUDGET`].
fn parts(plan: &Plan) -> u32 {
    let dim = plan.dim();
    let around: u32 = (0..dim)
        .map(|k| plan.cells(k).min(2 * plan.span() + 1))
        .product();
    // Per walled axis, one wall near or both (an axis under two reaches wide).
    let walls: u32 = (0..dim)
        .filter(|&k| !plan.periodic(k))
        .map(|k| {
            if plan.axis_len(k) < 2 * plan.grid_reach() {
                2
            } else {
                1
            }
        })
        .sum();
    let units = u64::from(around) << walls;
    let per_cell = (plan.len() as f64 / plan.cell_count() as f64).max(1.0);
    let loops = units as f64 * per_cell * (3 * dim + 8) as f64;
    ((loops / LOOP_BUDGET).ceil() as u64).clamp(1, units) as u32
}

/// Checks that `plan` fits `gpu`: its dimension and its buffers; errors name `device`.
///
/// # Errors
/// [`GpuError::Parameter`] naming `device`.
pub fn check_limits(gpu: &Gpu, plan: &Plan) -> Result<()> {
    if plan.dim() > GPU_MAX_DIM {
        return Err(GpuError::parameter_error(
            "device",
            format!(
                "gpu: relaxes 1 to {GPU_MAX_DIM} axes, got {}; use the CPU",
                plan.dim()
            ),
        ));
    }
    let bytes = (plan.len() * (2 * plan.dim() + 1)).max(plan.cell_count() + 1) as u64 * 4;
    gpu.check_buffer(bytes, |limit, name| {
        format!(
            "gpu: the relaxation needs a buffer of {bytes} bytes and adapter {} allows {limit} \
             ({name}); use the CPU",
            adapter_summary(&gpu.info)
        )
    })?;
    let groups = (plan.len() as u64).div_ceil(GROUP);
    let max = u64::from(gpu.limits.max_compute_workgroups_per_dimension);
    if groups.clamp(1, ROW) > max || groups.div_ceil(ROW) > max {
        return Err(GpuError::parameter_error(
            "device",
            format!(
                "gpu: {} points need {groups} workgroups and adapter {} allows {max} a dimension",
                plan.len(),
                adapter_summary(&gpu.info)
            ),
        ));
    }
    Ok(())
}

/// `iterations` steps of `shaders/gbn.wgsl` over `pos` on `gpu`, calling `progress` with each
/// finished iteration and its energy (read back every few iterations); returns the energy
/// before each iteration and after the last, as [`poisson_relax::iterate`] does, and leaves
/// its positions in `pos`.
///
/// # Errors
/// [`check_limits`], and the device's validation or readback errors.
pub fn iterate(
    gpu: &Gpu,
    plan: &Plan,
    pos: &mut Vec<i32>,
    iterations: usize,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Vec<f64>> {
    if plan.is_empty() {
        (1..=iterations).for_each(|it| progress(it, 0.0));
        return Ok(vec![0.0; iterations + 1]);
    }
    check_limits(gpu, plan)?;
    let device = &gpu.device;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let pipes = gpu.cached(|g| {
        let make = |entry| shaders::compute(&g.device, "gbn.wgsl", shaders::GBN, entry);
        Pipelines {
            count: make("gbn_count"),
            scan: make("gbn_scan"),
            scatter: make("gbn_scatter"),
            step: make("gbn_step"),
        }
    });
    let n = plan.len();
    let parts = parts(plan);
    let (buffers, iters) = make_buffers(gpu, plan, pos, parts);
    let groups = bind_groups(gpu, &pipes, &buffers);
    let wide = (n as u64).div_ceil(GROUP);
    let size = (wide.min(ROW) as u32, wide.div_ceil(ROW) as u32);
    let energy_back = gpu.readback_buffer("gbn energy readback", buffers[8].size());
    let mut energy = Vec::with_capacity(iterations + 1);
    let mut done = 0;
    while done <= iterations {
        // A batch of iterations (the last batch ends with the energy-only step).
        let end = (done + BATCH).min(iterations + 1);
        let mut enc =
            device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("gbn") });
        // This batch's (iteration in the batch, part, parts, 0) words, 16 bytes apart, and its
        // energy words cleared: both are a batch long, whatever the iterations.
        let words: Vec<u32> = (0..(end - done) as u32)
            .flat_map(|b| (0..parts).flat_map(move |p| [b, p, parts, 0]))
            .collect();
        gpu.queue
            .write_buffer(&iters, 0, bytemuck::cast_slice(&words));
        enc.clear_buffer(&buffers[8], 0, None);
        for it in done..end {
            let g = &groups[it % 2];
            enc.clear_buffer(&buffers[5], 0, None);
            // One pass a dispatch: each reads what the one before wrote.
            let mut run = |k: usize, pipe: &wgpu::ComputePipeline, (x, y): (u32, u32)| {
                let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
                    label: Some("gbn"),
                    timestamp_writes: None,
                });
                pass.set_pipeline(pipe);
                pass.set_bind_group(0, &g[k], &[]);
                pass.dispatch_workgroups(x, y, 1);
            };
            run(0, &pipes.count, size);
            run(1, &pipes.scan, (1, 1));
            run(2, &pipes.scatter, size);
            for part in 0..parts {
                let at = 16 * ((it - done) as u64 * u64::from(parts) + u64::from(part));
                enc.copy_buffer_to_buffer(&iters, at, &buffers[9], 0, 16);
                let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
                    label: Some("gbn step"),
                    timestamp_writes: None,
                });
                pass.set_pipeline(&pipes.step);
                pass.set_bind_group(0, &g[3], &[]);
                pass.dispatch_workgroups(size.0, size.1, 1);
            }
        }
        enc.copy_buffer_to_buffer(&buffers[8], 0, &energy_back, 0, buffers[8].size());
        gpu.queue.submit([enc.finish()]);
        let words: Vec<u32> = bytemuck::cast_slice(&gpu.read_buffer(&energy_back)?).to_vec();
        for it in done..end {
            let b = it - done;
            let sum = u64::from(words[2 * b]) | (u64::from(words[2 * b + 1]) << 32);
            let e = plan.energy(sum);
            energy.push(e);
            if it < iterations {
                progress(it + 1, e);
            }
        }
        done = end;
    }
    // After `iterations` steps the positions are in the buffer the next step would read.
    let out = &buffers[2 + iterations % 2];
    let back = gpu.readback_buffer("gbn positions readback", out.size());
    let mut enc = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("gbn readback"),
    });
    enc.copy_buffer_to_buffer(out, 0, &back, 0, out.size());
    gpu.queue.submit([enc.finish()]);
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Validation(e.to_string()));
    }
    *pos = bytemuck::cast_slice(&gpu.read_buffer(&back)?).to_vec();
    Ok(energy)
}

/// The run's buffers by binding (see the shader) and the iteration numbers to copy from.
fn make_buffers(
    gpu: &Gpu,
    plan: &Plan,
    pos: &[i32],
    parts: u32,
) -> ([wgpu::Buffer; 12], wgpu::Buffer) {
    use wgpu::util::DeviceExt;
    let device = &gpu.device;
    let init = |label, contents: &[u8], usage| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents,
            usage,
        })
    };
    let storage = wgpu::BufferUsages::STORAGE;
    let copy = wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST;
    let n = plan.len();
    let cells = plan.cell_count();
    let buffers = [
        init(
            "gbn params",
            bytemuck::cast_slice(&plan.words()),
            wgpu::BufferUsages::UNIFORM,
        ),
        init("gbn table", bytemuck::cast_slice(plan.table()), storage),
        init("gbn positions a", bytemuck::cast_slice(pos), storage | copy),
        init("gbn positions b", bytemuck::cast_slice(pos), storage | copy),
        init("gbn cells", bytemuck::cast_slice(&vec![0u32; n]), storage),
        init(
            "gbn counts",
            bytemuck::cast_slice(&vec![0u32; cells]),
            storage | copy,
        ),
        init(
            "gbn starts",
            bytemuck::cast_slice(&vec![0u32; cells + 1]),
            storage,
        ),
        init("gbn order", bytemuck::cast_slice(&vec![0u32; n]), storage),
        init(
            "gbn energy",
            bytemuck::cast_slice(&[0u32; 2 * BATCH]),
            storage | copy,
        ),
        init("gbn iteration", &[0; 16], storage | copy),
        init("gbn ranks", bytemuck::cast_slice(&vec![0u32; n]), storage),
        init(
            "gbn sums",
            bytemuck::cast_slice(&vec![0u32; n * (2 * plan.dim() + 1)]),
            storage,
        ),
    ];
    let iters = init(
        "gbn iterations",
        bytemuck::cast_slice(&vec![0u32; 4 * BATCH * parts as usize]),
        copy,
    );
    (buffers, iters)
}

/// Bind groups of the four pipelines for the two parities (parity 1 swaps the positions in
/// and out).
fn bind_groups(
    gpu: &Gpu,
    pipes: &Pipelines,
    buffers: &[wgpu::Buffer; 12],
) -> Vec<[wgpu::BindGroup; 4]> {
    let device = &gpu.device;
    // Bind groups for the two parities: parity 1 swaps the positions in and out.
    let bind = |pipe: &wgpu::ComputePipeline, used: &[u32], parity: usize| {
        let entries: Vec<wgpu::BindGroupEntry<'_>> = used
            .iter()
            .map(|&b| {
                let at = match (b, parity) {
                    (2, 1) => 3,
                    (3, 1) => 2,
                    (b, _) => b as usize,
                };
                wgpu::BindGroupEntry {
                    binding: b,
                    resource: buffers[at].as_entire_binding(),
                }
            })
            .collect();
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("gbn"),
            layout: &pipe.get_bind_group_layout(0),
            entries: &entries,
        })
    };
    (0..2)
        .map(|parity| {
            [
                bind(&pipes.count, COUNT, parity),
                bind(&pipes.scan, SCAN, parity),
                bind(&pipes.scatter, SCATTER, parity),
                bind(&pipes.step, STEP, parity),
            ]
        })
        .collect()
}

/// Relaxes `points` (flat, `bounds.dim()` coordinates a point) in place on `gpu`: the same
/// checks, lattice and spacing guarantee as [`poisson_relax::relax`], the iterations by
/// [`iterate`], so the same bytes.
///
/// # Errors
/// [`GpuError::Input`] for what [`poisson_relax::relax_with`] refuses; the device's errors.
pub fn relax(
    gpu: &Gpu,
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Relaxed> {
    let mut failed = None;
    let done = poisson_relax::relax_with(
        points,
        bounds,
        options,
        progress,
        &mut |plan, pos, its, progress| {
            iterate(gpu, plan, pos, its, progress).map_err(|e| {
                let message = e.to_string();
                failed = Some(e);
                poisson_core::Error::parameter_error("device", message)
            })
        },
    );
    match failed {
        Some(e) => Err(e),
        None => done.map_err(GpuError::from),
    }
}

#[cfg(test)]
mod tests {
    use poisson_relax::plan::{DIFF_BITS, ENERGY_SHIFT, FINE_BITS, MOVE_SHIFT};

    /// The shader's scales are the plan's (no GPU needed).
    #[test]
    fn the_shader_uses_the_plans_scales() {
        for line in [
            format!("const DIFF_LIMIT: i32 = {};", 1 << DIFF_BITS),
            format!("const ENERGY_SHIFT: u32 = {ENERGY_SHIFT}u;"),
            format!("const MOVE_SHIFT: u32 = {MOVE_SHIFT}u;"),
            format!("const FINE_BITS: u32 = {FINE_BITS}u;"),
        ] {
            assert!(
                crate::shaders::GBN.contains(&line),
                "gbn.wgsl lacks {line:?}"
            );
        }
    }
}
