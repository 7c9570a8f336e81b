//! The viewer's settings: one struct, persisted by eframe between runs.

use serde::{Deserialize, Serialize};

/// The domain shape.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShapeChoice {
    /// The box of the bounds.
    Rectangle,
    /// The inscribed ball.
    Circle,
    /// A built-in mask by name.
    Mask(String),
    /// A mask image loaded from a file.
    MaskFile(String),
}

/// Everything a user sets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Minimum distance.
    pub radius: f64,
    /// Candidates per active sample.
    pub k: usize,
    /// Shape.
    pub shape: ShapeChoice,
    /// Algorithm name (bridson, surface, dart, maximal).
    pub algorithm: String,
    /// Seed.
    pub seed: u64,
    /// Periodic boundaries (rectangle only).
    pub periodic: bool,
    /// Dimension.
    pub dim: usize,
    /// Axes projected for d > 2.
    pub axes: (usize, usize),
    /// Draw disks of radius r/2 instead of dots.
    pub disks: bool,
    /// Light theme.
    pub light: bool,
    /// Colour by insertion order.
    pub by_order: bool,
    /// Show the background grid when zoomed in.
    pub grid: bool,
    /// Export directory.
    pub export_dir: String,
    /// Export PNG size.
    pub export_size: (u32, u32),
    /// Animation steps per frame.
    pub speed: usize,
}

impl Default for Settings {
    /// The seed paper's setup: a circle, r = 0.01, k = 30.
    fn default() -> Self {
        Self {
            radius: 0.01,
            k: 30,
            shape: ShapeChoice::Circle,
            algorithm: "bridson".into(),
            seed: 0,
            periodic: false,
            dim: 2,
            axes: (0, 1),
            disks: false,
            light: false,
            by_order: false,
            grid: true,
            export_dir: ".".into(),
            export_size: (2048, 2048),
            speed: 20,
        }
    }
}

impl Settings {
    /// The part of the settings that defines the point set (a change starts a new run).
    #[must_use]
    pub fn run_key(&self) -> String {
        format!(
            "{}|{}|{:?}|{}|{}|{}|{}",
            self.radius, self.k, self.shape, self.algorithm, self.seed, self.periodic, self.dim
        )
    }
}
