//! The driver of `shaders/phases.wgsl`: the phases sampler ([`poisson_core::phases`]) on a
//! device, one dispatch per step of the plan, writing the same grid as its CPU twin
//! [`PhasePlan::run`], word for word.

use crate::context::{Gpu, adapter_summary};
use crate::error::{GpuError, Result};
use crate::shaders;
use poisson_core::phases::{EMPTY, Grid, PhasePlan, SETTLE, Step};

/// Bytes between two steps' parameters in the uniform buffer (wgpu's largest
/// `min_uniform_buffer_offset_alignment`).
const STRIDE: u64 = 256;
/// Threads in a workgroup, as in the shader.
const GROUP: u64 = 64;
/// Workgroups along x before a dispatch uses y.
const ROW: u64 = 32_768;

/// The 32 words of one step's `Params` (see the shader).
fn params(plan: &PhasePlan, step: &Step) -> [u32; 32] {
    let l = &plan.lattice;
    let v = |a: [u32; 3], w: u32| [a[0], a[1], a[2], w];
    let rows = [
        v(l.cells, l.dim as u32),
        v(l.extent, 0),
        v(l.base, l.levels),
        v(l.rem, 0),
        v(step.span, step.pass),
        v(step.colour, 0),
        v(l.periodic.map(u32::from), 0),
        [l.conflict, l.cover, plan.keys[0], plan.keys[1]],
    ];
    let mut out = [0; 32];
    for (i, r) in rows.iter().enumerate() {
        out[i * 4..i * 4 + 4].copy_from_slice(r);
    }
    out
}

/// Checks that the grid of `plan` fits `gpu`'s limits: the error names `device`, the adapter
/// and the limit.
///
/// # Errors
/// [`GpuError::Parameter`] naming `device`.
pub fn check_limits(gpu: &Gpu, plan: &PhasePlan) -> Result<()> {
    // The grid, or the searches' places (3 words a cell), the larger buffer.
    let bytes = (plan.cell_count() * plan.lattice.dim.max(3) * 4) as u64;
    gpu.check_buffer(bytes, |limit, name| {
        format!(
            "gpu: the phases grid needs {bytes} bytes ({} cells) and adapter {} allows \
             {limit} ({name}); use a larger radius or the CPU",
            plan.cell_count(),
            adapter_summary(&gpu.info)
        )
    })?;
    let widest = plan
        .steps()
        .iter()
        .map(Step::len)
        .max()
        .unwrap_or(0)
        .div_ceil(GROUP);
    let max = u64::from(gpu.limits.max_compute_workgroups_per_dimension);
    if widest.clamp(1, ROW) > max || widest.div_ceil(ROW) > max {
        return Err(GpuError::parameter_error(
            "device",
            format!(
                "gpu: a step needs {widest} workgroups and adapter {} allows {max} a dimension \
                 (max_compute_workgroups_per_dimension)",
                adapter_summary(&gpu.info)
            ),
        ));
    }
    Ok(())
}

/// A bind group entry of a whole buffer.
fn whole(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding,
        resource: buffer.as_entire_binding(),
    }
}

/// Dispatches of a settling step between two reads of the lanes still searching.
const ROUNDS: usize = 4;

/// The buffers of a run.
struct Buffers {
    /// Every step's parameters, [`STRIDE`] bytes apart.
    steps: wgpu::Buffer,
    /// The grid.
    grid: wgpu::Buffer,
    /// The settling searches' places.
    state: wgpu::Buffer,
    /// The lanes still searching.
    searching: wgpu::Buffer,
    /// The open cells' bits.
    open: wgpu::Buffer,
    /// The grid's readback.
    grid_back: wgpu::Buffer,
    /// The open bits' readback.
    open_back: wgpu::Buffer,
    /// The searching count's readback.
    searching_back: wgpu::Buffer,
}

impl Buffers {
    fn new(gpu: &Gpu, plan: &PhasePlan, steps: &[Step]) -> Self {
        use wgpu::util::DeviceExt;
        let device = &gpu.device;
        let mut uniforms = vec![0u8; steps.len().max(1) * STRIDE as usize];
        for (k, step) in steps.iter().enumerate() {
            let at = k * STRIDE as usize;
            uniforms[at..at + 128].copy_from_slice(bytemuck::cast_slice(&params(plan, step)));
        }
        let init = |label, contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage,
            })
        };
        let words = plan.cell_count() * plan.lattice.dim;
        let bits = plan.cell_count().div_ceil(32);
        let storage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC;
        Self {
            steps: init("phases steps", &uniforms, wgpu::BufferUsages::UNIFORM),
            grid: init(
                "phases grid",
                bytemuck::cast_slice(&vec![EMPTY; words]),
                storage,
            ),
            state: init(
                "phases searches",
                bytemuck::cast_slice(&vec![0u32; plan.cell_count() * 3]),
                wgpu::BufferUsages::STORAGE,
            ),
            searching: init(
                "phases searching",
                &[0; 4],
                storage | wgpu::BufferUsages::COPY_DST,
            ),
            open: init(
                "phases open cells",
                bytemuck::cast_slice(&vec![0u32; bits]),
                storage,
            ),
            grid_back: gpu.readback_buffer("phases grid readback", (words * 4) as u64),
            open_back: gpu.readback_buffer("phases open readback", (bits * 4) as u64),
            searching_back: gpu.readback_buffer("phases searching readback", 4),
        }
    }

    /// A bind group for each step.
    fn binds(&self, gpu: &Gpu, pipeline: &wgpu::ComputePipeline, n: usize) -> Vec<wgpu::BindGroup> {
        let layout = pipeline.get_bind_group_layout(0);
        (0..n as u64)
            .map(|k| {
                gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("phases step"),
                    layout: &layout,
                    entries: &[
                        wgpu::BindGroupEntry {
                            binding: 0,
                            resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                                buffer: &self.steps,
                                offset: k * STRIDE,
                                size: wgpu::BufferSize::new(128),
                            }),
                        },
                        whole(1, &self.grid),
                        whole(2, &self.state),
                        whole(3, &self.searching),
                        whole(4, &self.open),
                    ],
                })
            })
            .collect()
    }
}

/// What a run on the device gave.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Run {
    /// The grid, the same as [`PhasePlan::run`]'s: the device's words and open cells, and the
    /// host's finish over them.
    pub grid: Grid,
    /// Dispatches made: one per dart step, and each settling step's rounds.
    pub dispatches: usize,
}

/// The phases set of `plan` made on `gpu`: runs it ([`run`]) and writes the points from the
/// grid, the same set as `--algorithm phases` on the CPU, byte for byte. The front ends that
/// run once (the viewer, Python) call this; the ones that count dispatches call [`run`].
///
/// # Errors
/// As [`run`].
pub fn generate(gpu: &Gpu, plan: &PhasePlan) -> Result<poisson_core::PointSet> {
    let run = run(gpu, plan)?;
    Ok(plan.set(&run.grid))
}

/// Runs `plan` on `gpu`, then [`PhasePlan::finish`] on the host over the few cells the
/// lattice left open: the same grid as [`PhasePlan::run`].
///
/// # Errors
/// [`check_limits`], and the device's validation or readback errors.
pub fn run(gpu: &Gpu, plan: &PhasePlan) -> Result<Run> {
    check_limits(gpu, plan)?;
    let device = &gpu.device;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    struct PhasesPipeline(wgpu::ComputePipeline);
    let pipeline = gpu.cached(|g| {
        PhasesPipeline(shaders::compute(
            &g.device,
            "phases.wgsl",
            shaders::PHASES,
            "step",
        ))
    });
    let pipeline = &pipeline.0;
    let steps: Vec<Step> = plan.steps().into_iter().filter(|s| !s.is_empty()).collect();
    let b = Buffers::new(gpu, plan, &steps);
    let binds = b.binds(gpu, pipeline, steps.len());
    let encoder = || {
        device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("phases"),
        })
    };
    let dispatch = |encoder: &mut wgpu::CommandEncoder, step: &Step, bind| {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("phases"),
            timestamp_writes: None,
        });
        pass.set_pipeline(pipeline);
        let groups = step.len().div_ceil(GROUP);
        pass.set_bind_group(0, bind, &[]);
        pass.dispatch_workgroups(groups.min(ROW) as u32, groups.div_ceil(ROW) as u32, 1);
    };
    let mut enc = encoder();
    let mut dispatches = 0;
    for (step, bind) in steps.iter().zip(&binds) {
        if step.pass != SETTLE {
            dispatch(&mut enc, step, bind);
            dispatches += 1;
            continue;
        }
        // A settling step: dispatched until no lane is left searching.
        loop {
            dispatches += ROUNDS;
            for _ in 0..ROUNDS {
                enc.clear_buffer(&b.searching, 0, None);
                dispatch(&mut enc, step, bind);
            }
            enc.copy_buffer_to_buffer(&b.searching, 0, &b.searching_back, 0, 4);
            gpu.queue
                .submit([std::mem::replace(&mut enc, encoder()).finish()]);
            let left: u32 = bytemuck::pod_read_unaligned(&gpu.read_buffer(&b.searching_back)?);
            if left == 0 {
                break;
            }
        }
    }
    let size = b.grid_back.size();
    enc.copy_buffer_to_buffer(&b.grid, 0, &b.grid_back, 0, size);
    let size = b.open_back.size();
    enc.copy_buffer_to_buffer(&b.open, 0, &b.open_back, 0, size);
    gpu.queue.submit([enc.finish()]);
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Validation(e.to_string()));
    }
    let words = bytemuck::cast_slice(&gpu.read_buffer(&b.grid_back)?).to_vec();
    let open = bytemuck::cast_slice(&gpu.read_buffer(&b.open_back)?).to_vec();
    Ok(Run {
        grid: plan.finish(words, open, 0),
        dispatches,
    })
}
