//! `stipple`'s arguments.

use super::defs::OutFormat;
use super::plot::PlotArgs;
use clap::{Args, ValueEnum};

/// How stipples are relaxed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum StippleMethod {
    /// Capacity-constrained: Lloyd's centroids under the squared darkness, with moves along
    /// the cells' boundaries that even out every dot's share of the darkness.
    #[default]
    Capacity,
    /// Weighted Voronoi stippling (Secord 2002): Lloyd's centroids alone, the classic.
    Lloyd,
    /// No relaxation: the start alone (the darkness walked along a Hilbert curve, a dot
    /// every equal share).
    Curve,
}

/// `stipple`.
#[derive(Debug, Args)]
pub struct StippleArgs {
    /// The picture: PNG, JPEG, TIFF, WebP, BMP or OpenEXR (docs/pictures.md); dark is ink.
    pub image: String,
    /// Stipples, exactly.
    #[arg(long, allow_negative_numbers = true)]
    pub count: i64,
    /// The relaxation.
    #[arg(long, value_enum, default_value_t = StippleMethod::Capacity)]
    pub method: StippleMethod,
    /// Iterations of the relaxation.
    #[arg(long, default_value_t = poisson_relax::stipple::DEFAULT_ITERATIONS)]
    pub iterations: usize,
    /// The exponent on the darkness (1 - luminance): above 1 lightens the mid-tones.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub gamma: f64,
    /// Dot diameters MIN:MAX by tone (MIN on the lightest, MAX on the darkest): mm on the
    /// --page, else units of the SVG's 1000-unit canvas. Default: the pen width on a page,
    /// else 0.6 of the mean spacing.
    #[arg(long)]
    pub dot_size: Option<String>,
    /// Bounds MIN:MAX,MIN:MAX the picture is stretched over (default: its aspect, the
    /// longer side 0:1).
    #[arg(long, allow_hyphen_values = true)]
    pub bounds: Option<String>,
    /// Output format: csv, json, npy or svg (default: from the --out extension, else csv).
    #[arg(long, value_parser = super::defs::parse_out_format)]
    pub format: Option<OutFormat>,
    /// Output file (stdout when absent). Written to a temporary file, then renamed.
    #[arg(long)]
    pub out: Option<String>,
    /// Threads (0: every core). The stipples do not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// The output's order and a plotter's page.
    #[command(flatten)]
    pub plot: PlotArgs,
}
