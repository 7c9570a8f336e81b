//! The driver of `shaders/noise.wgsl`: void-and-cluster masks made on the device, the whole
//! loop (relaxation, removal, growth) in the shader, one workgroup a lane and two lanes a
//! mask. The CPU twin is [`poisson_noise::generate`]: both start from one
//! [`poisson_noise::Plan`] and find the exact extreme at every step, so the ranks are equal,
//! bit for bit.

use crate::context::{Gpu, adapter_summary};
use crate::error::{GpuError, Result};
use crate::shaders;
use poisson_noise::{Mask, Plan, Settings};

/// The most steps a lane makes in one dispatch (a dispatch stays well under a device's
/// watchdog); fewer where [`LOOP_BUDGET`] says so.
pub const STEPS: u32 = 512;
/// Loop iterations one invocation may make in a dispatch. Mesa 22.3's lavapipe keeps one
/// loop limiter an invocation (`LP_MAX_TGSI_LOOP_ITERATIONS`, 65,535) and, in this shader,
/// silently left its loops once they had run that many iterations in all: a tile's refresh
/// was skipped and a pixel picked twice until the steps a dispatch were bounded by this.
/// (A single barrier-free loop of 190,104 iterations, the spectrum shader's, was not cut,
/// so the limit does not bite every shader alike; this bound is what was measured to hold.)
pub const LOOP_BUDGET: usize = 50_000;

/// Steps a lane makes in one dispatch: as many as keep the shader's loop iterations (a
/// relaxation swap's, the costliest step, counted from the plan) within [`LOOP_BUDGET`].
fn steps_per_dispatch(plan: &Plan) -> u32 {
    let g = GROUP as usize;
    let (side, count) = plan.tiles();
    let tile_px: usize = side.iter().product();
    let tiles: usize = count.iter().product();
    // Tiles a refresh visits: per box, per axis, at most span / side + 2 (and the count).
    let touched: usize = plan
        .reach()
        .iter()
        .map(|r| {
            (0..3)
                .map(|a| {
                    let span = (r.hi[a] - r.lo[a]) as usize + 1;
                    (span / side[a] + 2).min(count[a])
                })
                .product::<usize>()
        })
        .sum();
    let toggle = plan.taps().len().div_ceil(g);
    let top = tiles.div_ceil(g);
    let refresh = 2 * touched + 2 * touched * tile_px.div_ceil(g);
    let swap = 2 * (top + toggle + refresh) + 1;
    (LOOP_BUDGET / swap).clamp(1, STEPS as usize) as u32
}
/// Dispatches of the relaxation between two reads of the lanes' state.
const ROUNDS: usize = 4;
/// Workgroups along x before a dispatch uses y, as in the shader.
const ROW: u32 = 32_768;
/// Threads in a workgroup, as in the shader.
const GROUP: u32 = 64;

/// The lanes' modes, as in the shader.
const RELAX: u32 = 0;
const SHRINK: u32 = 1;
const GROW: u32 = 2;
const DONE: u32 = 3;

/// What a run on the device gave besides the masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    /// Dispatches of the `run` entry point.
    pub dispatches: usize,
    /// The relaxation's swaps, summed over the masks.
    pub swaps: u64,
}

/// The words of the shader's `Params`.
fn params(plan: &Plan, lanes: u32, steps: u32) -> Result<[u32; 36]> {
    let shape = plan.shape();
    let len: [u32; 3] = std::array::from_fn(|a| shape.len(a) as u32);
    let (side, count) = plan.tiles();
    let side = side.map(|s| s as u32);
    let count = count.map(|c| c as u32);
    let reach = plan.reach();
    if reach.is_empty() || reach.len() > 2 {
        return Err(GpuError::parameter_error(
            "kind",
            format!(
                "gpu: a kernel of {} reach boxes (1 or 2 allowed)",
                reach.len()
            ),
        ));
    }
    let mut w = [0u32; 36];
    let rows: [[u32; 4]; 5] = [
        [len[0], len[1], len[2], shape.pixels() as u32],
        [side[0], side[1], side[2], side.iter().product()],
        [count[0], count[1], count[2], count.iter().product()],
        [plan.taps().len() as u32, reach.len() as u32, steps, lanes],
        [
            u32::try_from(plan.most_swaps()).unwrap_or(u32::MAX),
            0,
            0,
            0,
        ],
    ];
    for (k, r) in rows.iter().enumerate() {
        w[k * 4..k * 4 + 4].copy_from_slice(r);
    }
    for (b, r) in reach.iter().enumerate() {
        let lo = [r.lo[0], r.lo[1], r.lo[2], 0].map(|v| v as u32);
        let hi = [r.hi[0], r.hi[1], r.hi[2], 0].map(|v| v as u32);
        w[20 + b * 4..24 + b * 4].copy_from_slice(&lo);
        w[28 + b * 4..32 + b * 4].copy_from_slice(&hi);
    }
    Ok(w)
}

/// Checks that `masks` masks of `settings` fit `gpu`: energies in 32 bits and every buffer
/// within the adapter's limits. The error names `device`, the adapter and the limit.
/// [`generate_channels`] makes the same check.
///
/// # Errors
/// [`GpuError::Parameter`] naming `device`.
pub fn check_limits(gpu: &Gpu, settings: &Settings, masks: usize) -> Result<()> {
    check_plan(gpu, &Plan::new(settings), masks)
}

/// [`check_limits`] for `masks` masks of `plan`'s shape and kernel.
fn check_plan(gpu: &Gpu, plan: &Plan, masks: usize) -> Result<()> {
    let most = plan.most_energy();
    if most > u64::from(u32::MAX) {
        return Err(GpuError::parameter_error(
            "device",
            format!(
                "gpu: energies reach {most}, beyond the shader's 32 bits; use a smaller sigma \
                 or the CPU"
            ),
        ));
    }
    let taps = plan.taps().len();
    if taps > LOOP_BUDGET {
        return Err(GpuError::parameter_error(
            "device",
            format!(
                "gpu: the kernel has {taps} taps and the shader gathers at most {LOOP_BUDGET} \
                 in one loop (lavapipe ends longer loops); use a smaller sigma or the CPU"
            ),
        ));
    }
    let pixels = plan.shape().pixels() as u64;
    let bytes = pixels * 4 * 2 * masks as u64;
    gpu.check_buffer(bytes, |limit, name| {
        format!(
            "gpu: {masks} mask(s) of {} need buffers of {bytes} bytes and adapter {} allows \
             {limit} ({name}); use a smaller size or the CPU",
            plan.shape(),
            adapter_summary(&gpu.info)
        )
    })?;
    let tiles = plan.tiles().1.iter().product::<usize>() as u32;
    let max = gpu.limits.max_compute_workgroups_per_dimension;
    let lanes = 2 * masks as u32;
    if tiles.min(ROW) > max
        || lanes > max
        || gpu.limits.max_compute_invocations_per_workgroup < GROUP
    {
        return Err(GpuError::parameter_error(
            "device",
            format!(
                "gpu: the mask needs {} workgroups of {GROUP} a dimension and adapter {} \
                 allows {max} of {} (max_compute_workgroups_per_dimension, \
                 max_compute_invocations_per_workgroup)",
                tiles.min(ROW).max(lanes),
                adapter_summary(&gpu.info),
                gpu.limits.max_compute_invocations_per_workgroup
            ),
        ));
    }
    Ok(())
}

/// The four entry points and their shared layout.
struct Pipelines {
    energy_init: wgpu::ComputePipeline,
    tiles_init: wgpu::ComputePipeline,
    fork: wgpu::ComputePipeline,
    run: wgpu::ComputePipeline,
}

impl Pipelines {
    fn new(gpu: &Gpu) -> Self {
        let device = &gpu.device;
        let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let storage = |read_only| wgpu::BufferBindingType::Storage { read_only };
        let mut entries = vec![entry(0, wgpu::BufferBindingType::Uniform)];
        entries.extend((1..8).map(|b| entry(b, storage(b < 3))));
        let group = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("noise"),
            entries: &entries,
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("noise"),
            bind_group_layouts: &[Some(&group)],
            immediate_size: 0,
        });
        let module = shaders::module(device, "noise.wgsl", shaders::NOISE);
        let pipeline = |entry: &str| {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: Some(&layout),
                module: &module,
                entry_point: Some(entry),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                cache: None,
            })
        };
        Self {
            energy_init: pipeline("energy_init"),
            tiles_init: pipeline("tiles_init"),
            fork: pipeline("fork"),
            run: pipeline("run"),
        }
    }
}

/// A storage buffer filled with `words`.
fn words(gpu: &Gpu, label: &str, words: &[u32], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    use wgpu::util::DeviceExt;
    gpu.device
        .create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(words),
            usage,
        })
}

/// One dispatch of `pipeline` in its own pass.
fn dispatch(
    enc: &mut wgpu::CommandEncoder,
    pipeline: &wgpu::ComputePipeline,
    bind: &wgpu::BindGroup,
    groups: [u32; 3],
) {
    let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
        label: Some("noise"),
        timestamp_writes: None,
    });
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, bind, &[]);
    pass.dispatch_workgroups(groups[0], groups[1], groups[2]);
}

/// The mask `settings` describes, made on `gpu`: the same ranks as
/// [`poisson_noise::generate`].
///
/// # Errors
/// As [`generate_channels`].
pub fn generate(gpu: &Gpu, settings: &Settings) -> Result<Mask> {
    let (mut masks, _) = generate_channels(gpu, settings, 1)?;
    Ok(masks.remove(0))
}

/// The buffers of a run: every lane's pattern, energies, tile minima, picks and state.
struct Buffers {
    params: wgpu::Buffer,
    taps: wgpu::Buffer,
    perm: wgpu::Buffer,
    energy: wgpu::Buffer,
    on: wgpu::Buffer,
    tmin: wgpu::Buffer,
    picked: wgpu::Buffer,
    state: wgpu::Buffer,
    state_back: wgpu::Buffer,
    /// Pixels a mask, tiles a mask, lanes, and steps a lane makes in a dispatch.
    n: usize,
    tiles: usize,
    lanes: usize,
    steps: usize,
}

impl Buffers {
    fn new(gpu: &Gpu, plans: &[Plan]) -> Result<Self> {
        let plan = &plans[0];
        let n = plan.shape().pixels();
        let lanes = 2 * plans.len();
        let taps: Vec<u32> = plan
            .taps()
            .iter()
            .flat_map(|t| {
                let [x, y, z] = t.offset.map(|d| d as u32);
                [x, y, z, t.weight as u32]
            })
            .collect();
        let mut perm = Vec::with_capacity(2 * n * plans.len());
        let mut on = vec![0u32; n * lanes];
        let mut modes = vec![[DONE, 0, 0, 0]; lanes];
        for (m, p) in plans.iter().enumerate() {
            perm.extend_from_slice(p.priorities());
            perm.extend_from_slice(p.order());
            for &i in p.prototype() {
                on[2 * m * n + i as usize] = 1;
            }
            modes[2 * m][0] = RELAX;
        }
        let tiles = plan.tiles().1.iter().product::<usize>();
        let storage = wgpu::BufferUsages::STORAGE;
        let rw = storage | wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST;
        let steps = steps_per_dispatch(plan);
        let p = params(plan, lanes as u32, steps)?;
        Ok(Self {
            params: words(gpu, "noise params", &p, wgpu::BufferUsages::UNIFORM),
            taps: words(gpu, "noise taps", &taps, storage),
            perm: words(gpu, "noise priorities", &perm, storage),
            energy: words(gpu, "noise energy", &vec![0; n * lanes], rw),
            on: words(gpu, "noise pattern", &on, rw),
            tmin: words(gpu, "noise tile minima", &vec![0; tiles * 4 * lanes], rw),
            picked: words(gpu, "noise picked", &vec![0; n * lanes], rw),
            state: words(gpu, "noise state", bytemuck::cast_slice(&modes), rw),
            state_back: gpu.readback_buffer("noise state readback", (lanes * 16) as u64),
            n,
            tiles,
            lanes,
            steps: steps as usize,
        })
    }

    fn bind(&self, gpu: &Gpu, pipes: &Pipelines) -> wgpu::BindGroup {
        gpu.bind_buffers(
            "noise",
            &pipes.run,
            &[
                &self.params,
                &self.taps,
                &self.perm,
                &self.energy,
                &self.on,
                &self.tmin,
                &self.picked,
                &self.state,
            ],
        )
    }

    /// Submits `enc` with a copy of the lanes' state, and reads the state back.
    fn read_state(&self, gpu: &Gpu, mut enc: wgpu::CommandEncoder) -> Result<Vec<[u32; 4]>> {
        let size = (self.lanes * 16) as u64;
        enc.copy_buffer_to_buffer(&self.state, 0, &self.state_back, 0, size);
        gpu.queue.submit([enc.finish()]);
        Ok(bytemuck::pod_collect_to_vec(
            &gpu.read_buffer(&self.state_back)?,
        ))
    }

    /// Every lane's picks.
    fn read_picked(&self, gpu: &Gpu, mut enc: wgpu::CommandEncoder) -> Result<Vec<u32>> {
        let size = (self.n * self.lanes * 4) as u64;
        let back = gpu.readback_buffer("noise picked readback", size);
        enc.copy_buffer_to_buffer(&self.picked, 0, &back, 0, size);
        gpu.queue.submit([enc.finish()]);
        Ok(bytemuck::pod_collect_to_vec(&gpu.read_buffer(&back)?))
    }
}

/// A grid of workgroups for `count` of them: rows of [`ROW`].
fn rows(count: usize, z: usize) -> [u32; 3] {
    let g = count as u32;
    [g.min(ROW), g.div_ceil(ROW), z as u32]
}

/// The `run` dispatches of a drive, counted, and the bound past which a run has failed.
struct Runs<'a> {
    gpu: &'a Gpu,
    b: &'a Buffers,
    run: &'a wgpu::ComputePipeline,
    bind: &'a wgpu::BindGroup,
    dispatches: usize,
    most: usize,
}

impl Runs<'_> {
    fn encoder(&self) -> wgpu::CommandEncoder {
        self.gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("noise"),
            })
    }

    /// Dispatches `run` in batches (`first`, then `then` at a time) after what `enc` holds,
    /// reading the lanes' state back after each batch, until every lane is done; returns the
    /// state and a fresh encoder.
    fn until_done(
        &mut self,
        mut enc: wgpu::CommandEncoder,
        first: usize,
        then: usize,
    ) -> Result<(Vec<[u32; 4]>, wgpu::CommandEncoder)> {
        let mut batch = first;
        loop {
            // A run that does not end within `most` dispatches has failed on the device (a
            // lost device reads back zeros).
            if self.dispatches > self.most {
                return Err(GpuError::Readback(format!(
                    "the device's void-and-cluster did not end in {} dispatches",
                    self.dispatches
                )));
            }
            for _ in 0..batch {
                dispatch(&mut enc, self.run, self.bind, [self.b.lanes as u32, 1, 1]);
            }
            self.dispatches += batch;
            let s = self.b.read_state(self.gpu, enc)?;
            enc = self.encoder();
            if s.iter().all(|l| l[0] == DONE) {
                return Ok((s, enc));
            }
            batch = then;
        }
    }
}

/// Runs the plans' loops on the device: initial energies and minima, the relaxation (read
/// back every few dispatches until every mask has settled), the fork, then removal and
/// growth side by side. Returns the picks and the counts.
fn drive(gpu: &Gpu, plans: &[Plan], b: &Buffers) -> Result<(Vec<u32>, Counts)> {
    let pipes = gpu.cached(Pipelines::new);
    let bind = b.bind(gpu, &pipes);
    let (n, steps) = (b.n, b.steps);
    // The relaxation makes at most `most_swaps` swaps, the other phases one pixel a step.
    let most = plans[0].most_swaps().div_ceil(steps) + n.div_ceil(steps) + 2 * ROUNDS;
    let mut runs = Runs {
        gpu,
        b,
        run: &pipes.run,
        bind: &bind,
        dispatches: 0,
        most,
    };
    let mut enc = runs.encoder();
    let per = |count: usize| count.div_ceil(GROUP as usize);
    dispatch(
        &mut enc,
        &pipes.energy_init,
        &bind,
        rows(per(n * b.lanes), 1),
    );
    dispatch(&mut enc, &pipes.tiles_init, &bind, rows(b.tiles, b.lanes));
    let (relaxed, mut enc) = runs.until_done(enc, ROUNDS, ROUNDS)?;
    let swaps = relaxed.iter().step_by(2).map(|l| u64::from(l[2])).sum();
    dispatch(&mut enc, &pipes.fork, &bind, rows(per(n * plans.len()), 1));
    let modes: Vec<[u32; 4]> = (0..b.lanes)
        .map(|l| [if l % 2 == 0 { SHRINK } else { GROW }, 0, 0, 0])
        .collect();
    gpu.queue
        .write_buffer(&b.state, 0, bytemuck::cast_slice(&modes));
    let ones = plans.iter().map(|p| p.prototype().len()).max().unwrap_or(0);
    // Each lane picks at most max(ones, n - ones) pixels, then one step finds its side empty.
    let left = (ones.max(n - ones) + 1).div_ceil(steps);
    runs.most *= 2;
    let (_, enc) = runs.until_done(enc, left, 1)?;
    let counts = Counts {
        dispatches: runs.dispatches,
        swaps,
    };
    Ok((b.read_picked(gpu, enc)?, counts))
}

/// `channels` masks (seeds `seed`, `seed + 1`, ...) made side by side on `gpu`, two
/// workgroups a mask: the same masks as [`poisson_noise::generate_channels`], and the
/// dispatches it took.
///
/// # Errors
/// As [`check_limits`], and the device's validation or readback errors.
pub fn generate_channels(
    gpu: &Gpu,
    settings: &Settings,
    channels: usize,
) -> Result<(Vec<Mask>, Counts)> {
    let channels = channels.max(1);
    let plans: Vec<Plan> = (0..channels)
        .map(|c| Plan::new(&settings.with_seed(settings.seed().wrapping_add(c as u64))))
        .collect();
    check_plan(gpu, &plans[0], channels)?;
    let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
    let run = Buffers::new(gpu, &plans).and_then(|b| drive(gpu, &plans, &b).map(|r| (r, b.n)));
    // A validation error explains a failed run best (a loop that never ended, say).
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Validation(e.to_string()));
    }
    let ((all, counts), n) = run?;
    let masks = plans
        .iter()
        .enumerate()
        .map(|(m, p)| {
            let ones = p.prototype().len();
            let removed = &all[2 * m * n..2 * m * n + ones];
            let added = &all[(2 * m + 1) * n..(2 * m + 1) * n + (n - ones)];
            p.ranks(removed, added)
                .map_err(|e| GpuError::Readback(format!("the device's ranks: {e}")))
        })
        .collect::<Result<Vec<Mask>>>()?;
    Ok((masks, counts))
}
