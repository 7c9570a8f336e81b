//! The declarations: every subcommand's flags (clap derive) and the value parsers clap calls.

use super::density::DensityArgs;
use super::device::DeviceArgs;
use super::gbn::RelaxArgs;
use super::noise::{DitherArgs, NoiseArgs};
use super::values::{Periodic, Radii, parse_periodic, parse_radii};
use anyhow::anyhow;
use clap::{Args, Parser, Subcommand};
use poisson_core::ShapeKind;
use poisson_io::Format;

/// Blue-noise point sets in any dimension: generate, stats, stipple, relax, render, spectrum,
/// noise, dither, bench, bench-gpu, sweep, trace, trace-study, demo; none opens the viewer.
#[derive(Debug, Parser)]
#[command(name = "poisson-lab", version, long_about = None)]
pub struct Cli {
    /// The subcommand; none opens the viewer.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Open the interactive viewer (also what no subcommand does).
    View(ViewArgs),
    /// Generate a Poisson-disk set and write it as CSV, JSON, .npy, SVG circles or (on a
    /// mesh) PLY.
    Generate(GenerateArgs),
    /// Measure a point file: count, minimum distance, close pairs, rho, coverage.
    Stats(StatsArgs),
    /// Time generation in process: median of several runs after a warm-up.
    Bench(BenchArgs),
    /// Render a set (generated or read) to PNG on the GPU, with its spectrum.
    Render(RenderArgs),
    /// Reproduce the seed paper's four pictures (circle and rectangle at two densities).
    Demo(DemoArgs),
    /// Time the GPU layer: the spectrum on the GPU against its CPU twin over N and the
    /// frequency range, and points-to-PNG for a large set. Prints a markdown table.
    BenchGpu(BenchGpuArgs),
    /// What accuracy costs in time: k, algorithm and dimension against density, coverage and
    /// integration error. Writes sweep.csv, integration.csv, PNG plots and summary.md.
    Sweep(SweepArgs),
    /// Ray-trace a scene on the GPU with N-dimensional Poisson-disk samples; `--explain`
    /// prints the effects the scene calls for and its sample dimension.
    Trace(TraceArgs),
    /// RMSE of each sampler against a high-spp reference, over spp and wall time, for every
    /// shipped scene. Writes trace.csv, two PNG plots and summary.md.
    TraceStudy(TraceStudyArgs),
    /// The spectrum of a point file or of generated sets, as PSA measures it: radial power
    /// (white noise = 1), anisotropy, effective Nyquist frequency and oscillation. Bounded
    /// domains are analysed in Hann-windowed square crops inside them.
    Spectrum(SpectrumArgs),
    /// Make a blue-noise mask (void-and-cluster or spatiotemporal), toroidal, as PNG, EXR or
    /// .npy.
    Noise(NoiseArgs),
    /// Dither a picture with a blue-noise mask (tiled over it).
    Dither(DitherArgs),
    /// Relax a point file to Gaussian blue noise (nearly stealthy: almost no power at low
    /// frequencies), optionally keeping a minimum distance; writes the relaxed set.
    Relax(RelaxArgs),
    /// Stipple a picture: exactly N dots whose ink follows its tone (capacity-constrained
    /// relaxation), as points or SVG for a pen plotter.
    Stipple(super::StippleArgs),
}

/// `spectrum`.
#[derive(Debug, Args)]
pub struct SpectrumArgs {
    /// A CSV, JSON or .npy point file; without it, sets are generated from the options below.
    pub file: Option<String>,
    /// The run (for a file: --radius sets the frequency range, --bounds, --shape and
    /// --periodic describe its domain, default 0:1 per axis).
    #[command(flatten)]
    pub sample: SampleArgs,
    /// Independent generated sets averaged (seeds seed, seed+1, ...).
    #[arg(long, default_value_t = 1)]
    pub sets: usize,
    /// Frequencies per axis of each analysed square (even, 2 to 4096; default: enough to
    /// reach 2/r cycles per unit length, at most 512).
    #[arg(long)]
    pub frequencies: Option<usize>,
    /// The two axes to analyse for d > 2.
    #[arg(long, default_value = "0,1", value_parser = parse_axes)]
    pub axes: (usize, usize),
    /// Use the CPU twin instead of the GPU.
    #[arg(long)]
    pub cpu: bool,
    /// Write spectrum.png, radial.png and radial.csv into this directory (created if missing).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print exactly one JSON object: n, sets, frequencies, radial, anisotropy_db,
    /// effective_nyquist, oscillation (and squares, side, windowed, radius).
    #[arg(long)]
    pub json: bool,
    /// Use the first adapter whose name contains NAME.
    #[arg(long)]
    pub adapter: Option<String>,
    /// A mask (PNG, a folder of PNG slices, or .npy) in place of a point set: the spectrum of
    /// its thresholded patterns, and for a 3D mask the temporal spectrum of each pixel.
    #[arg(long)]
    pub mask: Option<String>,
    /// The mask's threshold levels, comma-separated shares in (0, 1).
    #[arg(long, default_value = "0.05,0.25,0.5")]
    pub levels: String,
    /// A multi-class set (a file with a class column, or --classes): the spectrum of class I
    /// alone; `I,J` adds the cross spectrum of the two (Re F_I conj F_J / sqrt(N_I N_J)),
    /// from the spectra of I, J and their union.
    #[arg(long, value_name = "I[,J]")]
    pub class: Option<String>,
}

/// `trace-study`.
#[derive(Debug, Args)]
pub struct TraceStudyArgs {
    /// Output directory (created if missing).
    #[arg(long, default_value = "trace-study-out")]
    pub out: std::path::PathBuf,
    /// A few seconds: 32x24, spp 1, 4, 16, a 128-spp reference, one seed (the full study: 96x72,
    /// spp 1 to 256, an 8192-spp reference, three seeds).
    #[arg(long)]
    pub quick: bool,
}

/// `trace`.
#[derive(Debug, Args)]
pub struct TraceArgs {
    /// A shipped scene (pinhole, focus, motion, everything) or a .ron scene file.
    pub scene: String,
    /// Samples per pixel.
    #[arg(long, default_value_t = 16)]
    pub spp: usize,
    /// Sampler: poisson, padded, random, stratified or sobol.
    #[arg(long, default_value = "poisson")]
    pub sampler: String,
    /// Image size.
    #[arg(long, default_value = "320x240", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Output PNG.
    #[arg(long, default_value = "trace.png")]
    pub out: String,
    /// Seed of the samples.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print the scene's effects and sample dimension instead of rendering.
    #[arg(long)]
    pub explain: bool,
    /// With --explain: exactly one JSON object, {"effects": [...], "sample_dim": N}.
    #[arg(long)]
    pub json: bool,
    /// Render with the CPU twin instead of the GPU.
    #[arg(long)]
    pub cpu: bool,
    /// Use the first adapter whose name contains NAME.
    #[arg(long)]
    pub adapter: Option<String>,
}

/// `sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Output directory (created if missing).
    #[arg(long, default_value = "sweep-out")]
    pub out: std::path::PathBuf,
    /// The one-minute version: k in {1, 4, 30}, 2 seeds, fewer probes and integration sets.
    #[arg(long)]
    pub quick: bool,
    /// Dimensions (comma-separated, 1 to 6; default 2,3,4).
    #[arg(long)]
    pub dims: Option<String>,
    /// Algorithms (comma-separated; default all: bridson,surface,dart,maximal).
    #[arg(long)]
    pub algorithms: Option<String>,
    /// Values of k (comma-separated; default 1,2,4,8,15,30,60,120, quick 1,4,30).
    #[arg(long)]
    pub ks: Option<String>,
    /// Seeds per point (default 3, quick 2).
    #[arg(long)]
    pub seeds: Option<usize>,
    /// The first seed: the sweep is reproducible from it.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Threads per generation (0: every core); the sets do not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Iteration counts of the relaxation study (Gaussian blue noise from Bridson's k = 30
    /// set, keeping its radius), comma-separated; default 10,30,100,300 (10,30,100 quick).
    #[arg(long)]
    pub iterations: Option<String>,
}

/// `view`: start values that override the saved settings.
#[derive(Debug, Args)]
pub struct ViewArgs {
    /// Start with this radius.
    #[arg(long, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Start with this k.
    #[arg(long)]
    pub k: Option<usize>,
    /// Start with this shape: rectangle, circle, or a built-in mask (star, ring).
    #[arg(long)]
    pub shape: Option<String>,
    /// Start from the defaults instead of the saved settings.
    #[arg(long)]
    pub reset: bool,
}

/// `bench-gpu`.
#[derive(Debug, Args)]
pub struct BenchGpuArgs {
    /// Point counts for the spectrum (comma-separated).
    #[arg(long, default_value = "1000,4000,16000")]
    pub points: String,
    /// Frequencies per axis (comma-separated, even).
    #[arg(long, default_value = "64,128,256")]
    pub frequencies: String,
    /// Timed runs per case (median reported) after a warm-up.
    #[arg(long, default_value_t = 3)]
    pub reps: usize,
    /// Samples for the points-to-PNG timing (0 skips it).
    #[arg(long, default_value_t = 1_000_000)]
    pub render_points: usize,
    /// Image size for the points-to-PNG timing.
    #[arg(long, default_value = "2048x2048", value_parser = parse_size)]
    pub render_size: (u32, u32),
    /// Use the first adapter whose name contains NAME.
    #[arg(long)]
    pub adapter: Option<String>,
    /// Sample counts for the phases generation timing, 2D (comma-separated; empty skips it).
    #[arg(long, default_value = "100000,1000000")]
    pub phases: String,
}

/// Parses `WxH`.
///
/// # Errors
/// A message naming `--size`.
pub fn parse_size(s: &str) -> anyhow::Result<(u32, u32)> {
    let bad = || anyhow!("--size must be WxH with whole numbers of pixels >= 1, got {s:?}");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if w == 0 || h == 0 {
        return Err(bad());
    }
    Ok((w, h))
}

fn parse_axes(s: &str) -> anyhow::Result<(usize, usize)> {
    let bad = || anyhow!("--axes must be I,J (two axis numbers), got {s:?}");
    let (i, j) = s.split_once(',').ok_or_else(bad)?;
    Ok((
        i.trim().parse().map_err(|_| bad())?,
        j.trim().parse().map_err(|_| bad())?,
    ))
}

/// Options shared by the commands that draw.
#[derive(Debug, Clone, Args)]
pub struct DrawArgs {
    /// Image size in pixels, WxH.
    #[arg(long, default_value = "1024x1024", value_parser = parse_size)]
    pub size: (u32, u32),
    /// dots, or disks of radius r/2 (they show the packing).
    #[arg(long, default_value = "dots", value_parser = |s: &str| s.parse::<poisson_gpu::Style>())]
    pub style: poisson_gpu::Style,
    /// dark (light samples on dark) or light (dark samples on white).
    #[arg(long, default_value = "dark", value_parser = |s: &str| s.parse::<poisson_gpu::Theme>())]
    pub theme: poisson_gpu::Theme,
    /// Use the first adapter whose name contains NAME (WGPU_BACKEND also applies).
    #[arg(long)]
    pub adapter: Option<String>,
}

/// `render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The run (ignored with --input, except --radius and --bounds).
    #[command(flatten)]
    pub sample: SampleArgs,
    /// Draw this point file instead of generating a set.
    #[arg(long)]
    pub input: Option<String>,
    /// Draw the set on this mesh (OBJ, PLY, STL), shaded, in 3D: generated on its surface,
    /// or --input read.
    #[arg(long)]
    pub mesh: Option<String>,
    /// Drawing options.
    #[command(flatten)]
    pub draw: DrawArgs,
    /// The two axes to project on for d > 2.
    #[arg(long, default_value = "0,1", value_parser = parse_axes)]
    pub axes: (usize, usize),
    /// Overlay Bridson's background grid (cell r / sqrt(d)).
    #[arg(long)]
    pub grid: bool,
    /// Colour samples by insertion order.
    #[arg(long)]
    pub order: bool,
    /// Output PNG.
    #[arg(long)]
    pub out: String,
    /// Also write the periodogram as a log-scaled PNG.
    #[arg(long)]
    pub spectrum: Option<String>,
    /// Also write the radial mean power as a plot PNG.
    #[arg(long)]
    pub radial: Option<String>,
    /// Independent sets averaged in the spectrum (seeds seed, seed+1, ...).
    #[arg(long, default_value_t = 1)]
    pub sets: usize,
    /// Frequencies per axis in the spectrum (even).
    #[arg(long, default_value_t = 256)]
    pub frequencies: usize,
    /// Compute the spectrum with the CPU twin instead of the GPU.
    #[arg(long)]
    pub cpu_spectrum: bool,
}

/// `demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Directory for the four PNGs (created if missing).
    #[arg(long)]
    pub out: String,
    /// Drawing options.
    #[command(flatten)]
    pub draw: DrawArgs,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

/// Options that define a sampling run.
#[derive(Debug, Clone, Args)]
pub struct SampleArgs {
    /// Dimension (1..=12).
    #[arg(long, default_value_t = 2)]
    pub dim: usize,
    /// Minimum distance between samples (or --count, or --density); one value per axis, comma-separated (`0.01,0.04`), makes the exclusion
    /// region an axis-aligned ellipsoid.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_radii, conflicts_with = "density")]
    pub radius: Option<Radii>,
    /// Exactly this many samples (the initial points included), in place of --radius: the
    /// radius is searched and the surplus removed by weighted sample elimination. With
    /// --density the field's shape is kept and its scale searched. The default algorithm is
    /// then the surface variant.
    #[arg(long, conflicts_with = "radius", allow_negative_numbers = true)]
    pub count: Option<i64>,
    /// The output's order and the points already placed.
    #[command(flatten)]
    pub start: StartArgs,
    /// Candidates per active sample (default 30); with --mesh, darts per sample placed
    /// (default 10).
    #[arg(long)]
    pub k: Option<usize>,
    /// Random seed: the same seed gives the same points everywhere.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Domain shape: the box of the bounds, the ball inscribed in them, or polygon (2D, with
    /// --polygon).
    #[arg(long, default_value = "box", value_parser = parse_shape)]
    pub shape: ShapeKind,
    /// A GeoJSON Polygon or MultiPolygon (bare, a Feature or a FeatureCollection), holes
    /// honoured: the domain of --shape polygon (implied by this flag).
    #[arg(long)]
    pub polygon: Option<String>,
    /// Bounds, one MIN:MAX per axis, comma-separated (one pair applies to every axis), such
    /// as -2:3,0:1.
    #[arg(long, allow_hyphen_values = true)]
    pub bounds: Option<String>,
    /// Make every axis periodic (toroidal; boxes only), or with axis numbers those axes
    /// alone, comma-separated from 0 (`--periodic 0,2`: x and z wrap, y does not).
    #[arg(long, num_args = 0..=1, default_missing_value = "all", value_name = "AXES",
          value_parser = parse_periodic)]
    pub periodic: Option<Periodic>,
    /// Candidate scheme: bridson, surface, dart, maximal (Bridson, then every gap filled;
    /// up to 4D), phases (exact and maximal by phase groups on an integer lattice, the
    /// GPU's algorithm; boxes in 1 to 3D), or gbn (generate: the default set relaxed to
    /// Gaussian blue noise, --iterations and --keep-radius; boxes). Default bridson; surface
    /// with --count.
    #[arg(long, value_parser = super::gbn::parse_method)]
    pub algorithm: Option<super::gbn::Method>,
    /// Memory budget for one run, in MiB.
    #[arg(long, default_value_t = poisson_core::limits::DEFAULT_MEMORY_BUDGET >> 20)]
    pub memory_mib: u64,
    /// Threads (0: every core). The set does not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Expected samples per tile of a tiled run (a parameter of the set, like the seed).
    #[arg(long, default_value_t = poisson_core::limits::DEFAULT_TILE_SAMPLES)]
    pub tile_size: usize,
    /// Variable density (in place of --radius).
    #[command(flatten)]
    pub field: DensityArgs,
    /// Several classes at once (in place of --radius).
    #[command(flatten)]
    pub classes: super::classes::ClassArgs,
}

/// The output's order and the points already placed (`generate`'s and the sampling commands').
#[derive(Debug, Clone, Args)]
pub struct StartArgs {
    /// Order the output so that every prefix is well spread (the first quarter is itself a
    /// Poisson-disk set at about twice the radius).
    #[arg(long)]
    pub progressive: bool,
    /// Points already placed (CSV, JSON or .npy): first in the output, unchanged, and kept at
    /// the radius from every new sample.
    #[arg(long)]
    pub initial: Option<String>,
}

fn parse_shape(s: &str) -> anyhow::Result<ShapeKind> {
    s.parse().map_err(|e: poisson_core::Error| anyhow!("{e}"))
}

/// What `generate` writes: a point file, or SVG circles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutFormat {
    /// CSV, JSON or .npy.
    Points(Format),
    /// One `<circle>` per sample (2D).
    Svg,
    /// A binary PLY point cloud (with --mesh).
    Ply,
}

impl OutFormat {
    /// The format for an output path's extension.
    #[must_use]
    pub fn from_path(path: &str) -> Option<Self> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".svg") {
            return Some(Self::Svg);
        }
        if lower.ends_with(".ply") {
            return Some(Self::Ply);
        }
        Format::from_path(path).map(Self::Points)
    }
}

pub(super) fn parse_out_format(s: &str) -> anyhow::Result<OutFormat> {
    match s {
        "svg" => return Ok(OutFormat::Svg),
        "ply" => return Ok(OutFormat::Ply),
        _ => {}
    }
    s.parse()
        .map(OutFormat::Points)
        .map_err(|_| anyhow!("--format must be csv, json, npy, svg or ply, got {s:?}"))
}

/// The mesh flags of `generate`.
#[derive(Debug, Args)]
pub struct MeshArgs {
    /// A triangle mesh (OBJ, PLY, STL, glTF or GLB): sample its surface, no two samples
    /// closer than the radius in 3D (so both sides of a thin fold keep it). --radius, --count,
    /// --density (gradient over the mesh's bounds, curvature, or a picture through its UVs)
    /// or --face-weights set the spacing, --k the darts per sample, --algorithm dart (the
    /// default) or maximal (every gap filled: no point of the surface farther than r from a
    /// sample); --bounds, --shape, --polygon, --periodic and --progressive do not apply.
    #[arg(long)]
    pub mesh: Option<String>,
    /// With --mesh: a weight per triangle (numbers separated by spaces, commas or lines, in
    /// the file's triangle order): a face's share of the samples follows its weight times its
    /// area, --radius on the heaviest faces, none on faces of weight 0.
    #[arg(long, requires = "mesh", value_name = "FILE")]
    pub face_weights: Option<String>,
    /// With --mesh: also write each sample's triangle and barycentric coordinates (CSV
    /// columns x0,x1,x2,face,u,v, a .npy of shape (N, 6), JSON "faces" and "barycentric",
    /// PLY properties face, u, v).
    #[arg(long, requires = "mesh")]
    pub with_faces: bool,
}

/// `generate`.
#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// The run.
    #[command(flatten)]
    pub sample: SampleArgs,
    /// Where the set is made.
    #[command(flatten)]
    pub device: DeviceArgs,
    /// The surface of a mesh in place of a box, ball or polygon.
    #[command(flatten)]
    pub surface: MeshArgs,
    /// With --algorithm gbn: the relaxation.
    #[command(flatten)]
    pub relaxed: super::gbn::GbnArgs,
    /// Output format: csv, json, npy, svg (one circle per sample, 2D) or ply (with --mesh;
    /// default: from the --out extension, else csv).
    #[arg(long, value_parser = parse_out_format)]
    pub format: Option<OutFormat>,
    /// Output file (stdout when absent). Written to a temporary file, then renamed.
    #[arg(long)]
    pub out: Option<String>,
    /// SVG circles are this many times each sample's radius (0.5: its disk, which never
    /// overlaps another).
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub dot_scale: f64,
    /// The output's order and a plotter's page.
    #[command(flatten)]
    pub plot: super::PlotArgs,
}

/// `stats`.
#[derive(Debug, Args)]
pub struct StatsArgs {
    /// A CSV, JSON or .npy point file (any tool's).
    pub file: String,
    /// The radius to test against (or --density with --rmin and --rmax; default: the radius
    /// the file says); one per axis, comma-separated, measures every distance with each
    /// coordinate divided by its radius.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_radii, conflicts_with = "density")]
    pub radius: Option<Radii>,
    /// The radius field the set was made with: pairs are tested against the larger radius.
    #[command(flatten)]
    pub field: DensityArgs,
    /// Domain bounds for rho and coverage, as in `generate`; default: the bounds the file
    /// says (`generate` writes them into CSV and JSON), else 0:1 per axis when every point
    /// lies in it, else the points' bounding box (with a warning).
    #[arg(long, allow_hyphen_values = true)]
    pub bounds: Option<String>,
    /// Domain shape for rho and coverage (default: the file's, else box).
    #[arg(long, value_parser = parse_shape)]
    pub shape: Option<ShapeKind>,
    /// The polygon of --shape polygon (GeoJSON), as in `generate`.
    #[arg(long)]
    pub polygon: Option<String>,
    /// Measure distances on the torus of the bounds.
    #[arg(long)]
    pub periodic: bool,
    /// The mesh (OBJ, PLY, STL) the set lies on: rho on its area, the gap over its surface.
    #[arg(long)]
    pub mesh: Option<String>,
    /// Random probes for the coverage estimate.
    #[arg(long, default_value_t = 1_000_000)]
    pub probes: usize,
    /// Memory for the measurement, in MiB: a .npy file that needs more is walked in bands
    /// along the first axis (spill files beside it), with the same results.
    #[arg(long, default_value_t = poisson_core::limits::DEFAULT_MEMORY_BUDGET >> 20)]
    pub memory_mib: u64,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Only the pen-up length of FILE's order (each point to the next, what a plotter
    /// travels between dots) and of the tour `generate --order tour` gives the same points.
    #[arg(long, conflicts_with_all = ["radius", "mask", "mesh"])]
    pub tour: bool,
    /// FILE is a blue-noise mask (PNG, a folder of PNG slices or .npy): its value histogram,
    /// whether its values are an exact permutation, the low band at 5%, 25% and 50%, and for
    /// a 3D mask the temporal low band.
    #[arg(long)]
    pub mask: bool,
    /// FILE is a multi-class set (its last column, or CSV's `class` column, the class):
    /// each class's count and the least distance between every two classes; with radii
    /// (as `generate --classes`, and --class-rule) every r_ij is checked.
    #[arg(long, num_args = 0..=1, default_missing_value = "", value_name = "R0,R1,...",
          conflicts_with_all = ["mask", "tour", "mesh", "radius"])]
    pub classes: Option<String>,
    /// With --classes R0,...: the rule or the matrix file of the radii between classes.
    #[arg(long, default_value = "optimal", requires = "classes")]
    pub class_rule: String,
}

/// `bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// The run.
    #[command(flatten)]
    pub sample: SampleArgs,
    /// Where the set is made.
    #[command(flatten)]
    pub device: DeviceArgs,
    /// Timed runs after one warm-up.
    #[arg(long, default_value_t = 5)]
    pub reps: usize,
    /// Print exactly one JSON object: samples, median_s, samples_per_s, rho.
    #[arg(long)]
    pub json: bool,
}
