//! # poisson-plot: the pictures drawn without a GPU (labelled charts, PNG, SVG circles)
//!
//! What every picture the product writes without a GPU shares: [`chart`], the one labelled
//! chart module (axes with numbers, legends, log scales; the font is parsed once), and
//! [`png`], PNG encoding to any writer or to bytes, and [`svg`], circles for pen plotters, and [`page`], plots on a page in mm, in layers. A leaf crate: the accuracy study, the
//! tracer's study, the CLI and the viewer draw through it, and it depends on none of them.

pub mod chart;
pub mod page;
pub mod png;
pub mod svg;
