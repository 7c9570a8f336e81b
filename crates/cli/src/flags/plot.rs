//! How a set is laid out for a pen plotter: the output's order (`--order tour`) and SVG's
//! page, dots and layers (`--page`, `--margin`, `--dot-style`, `--pen-width`, `--layers`).

use anyhow::{Result, anyhow};
use clap::{Args, ValueEnum};
use poisson_plot::page::{DotStyle, Page};

/// The order points are written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum SetOrder {
    /// As the run made them (with --progressive, every prefix well spread).
    #[default]
    Generated,
    /// A short pen path: each point to the next, what a plotter travels with the pen up
    /// (a Hilbert curve improved by 2-opt, Or-opt and kicks; deterministic). With layers,
    /// one tour a layer.
    Tour,
}

/// `--dot-style`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum DotStyleArg {
    /// A circle of the dot's size, stroked by the pen (a point when narrower than the pen).
    #[default]
    Circle,
    /// A short horizontal stroke as wide as the dot.
    Line,
    /// A zero-length path: pen down, pen up.
    Point,
}

/// The output's order and a plotter's page.
#[derive(Debug, Clone, Args)]
pub struct PlotArgs {
    /// The order of the output (every format).
    #[arg(long, value_enum, default_value_t = SetOrder::Generated)]
    pub order: SetOrder,
    /// SVG on a page for a pen plotter, sizes in mm: a4, a3, a5, letter, legal, tabloid,
    /// ... (-landscape for landscape) or WxHmm (also cm, in); the set's bounds are fitted in
    /// the margins, centred. Without it, SVG is the set's bounds at 1000 units, filled
    /// circles.
    #[arg(long)]
    pub page: Option<String>,
    /// The blank margin on each side of the --page, in mm.
    #[arg(
        long,
        default_value_t = 10.0,
        allow_negative_numbers = true,
        requires = "page"
    )]
    pub margin: f64,
    /// How a dot is drawn on the --page.
    #[arg(long, value_enum, default_value_t = DotStyleArg::Circle, requires = "page")]
    pub dot_style: DotStyleArg,
    /// The pen's width in mm (every dot's stroke) on the --page.
    #[arg(
        long,
        default_value_t = 0.3,
        allow_negative_numbers = true,
        requires = "page"
    )]
    pub pen_width: f64,
    /// Layers on the --page: the dots split into this many bands of size (a radius field's
    /// radius, a stipple's tone), one group with an inkscape:label each, the smallest dots
    /// first; the tour runs within each layer.
    #[arg(long, default_value_t = 1, requires = "page")]
    pub layers: usize,
}

impl PlotArgs {
    /// The page, when `--page` is given.
    ///
    /// # Errors
    /// An unknown page, a bad margin or pen width, no layers.
    pub fn page(&self) -> Result<Option<Page>> {
        let Some(spec) = &self.page else {
            return Ok(None);
        };
        let page = Page::parse(spec, self.margin).map_err(|e| {
            let flag = if e.parameter == "margin" {
                "--margin"
            } else {
                "--page"
            };
            anyhow!(
                "{flag}{}",
                e.message.strip_prefix(e.parameter).unwrap_or(&e.message)
            )
        })?;
        if !(self.pen_width.is_finite() && self.pen_width > 0.0) {
            return Err(anyhow!(
                "--pen-width must be a finite width > 0 mm, got {}",
                self.pen_width
            ));
        }
        if self.layers == 0 || self.layers > 256 {
            return Err(anyhow!("--layers must be 1 to 256, got {}", self.layers));
        }
        Ok(Some(page))
    }

    /// The dot style.
    #[must_use]
    pub fn style(&self) -> DotStyle {
        match self.dot_style {
            DotStyleArg::Circle => DotStyle::Circle,
            DotStyleArg::Line => DotStyle::Line,
            DotStyleArg::Point => DotStyle::Point,
        }
    }
}
