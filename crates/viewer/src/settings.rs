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
    /// A GeoJSON polygon: `outline` (built in) or a file, fitted to the unit square.
    Polygon(String),
    /// The surface of a triangle mesh: `bunny` (built in) or an OBJ, PLY, STL, glTF or GLB file; the
    /// set is 3D and drawn in the 3D view.
    Mesh(String),
}

/// Where the radius comes from.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum DensityChoice {
    /// One radius everywhere (the radius slider).
    None,
    /// A ramp from r_min on the left to r_max on the right.
    Gradient,
    /// A built-in picture by name (`assets/images/`).
    Image(String),
    /// A picture loaded from a file (typed, or dropped on the window). On a mesh it follows
    /// the mesh's UVs.
    ImageFile(String),
    /// The mean curvature of a mesh: dense where the surface bends most (meshes only).
    Curvature,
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
    /// Variable density.
    pub density: DensityChoice,
    /// The radius where the density's value is 0 (black).
    pub r_min: f64,
    /// The radius where it is 1 (white).
    pub r_max: f64,
    /// The exponent on the value.
    pub gamma: f64,
    /// Light is dense.
    pub invert: bool,
    /// A point file whose points come first and are kept (typed, or dropped on the window).
    pub initial: Option<String>,
    /// Draw 3D sets in the 3D view (orbit, zoom) rather than projected on two axes; sets on
    /// a mesh always are.
    pub view3d: bool,
    /// Generate on the GPU: the phases algorithm on the window's own device, the same set as
    /// phases on the CPU, byte for byte.
    pub gpu: bool,
}

impl Default for Settings {
    /// The seed paper's setup: a circle, r = 0.01, k = 30.
    fn default() -> Self {
        Self {
            radius: 0.01,
            k: poisson_core::limits::DEFAULT_K,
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
            density: DensityChoice::None,
            r_min: 0.003,
            r_max: 0.02,
            gamma: poisson_core::limits::DEFAULT_GAMMA,
            invert: false,
            initial: None,
            view3d: false,
            gpu: false,
        }
    }
}

impl Settings {
    /// The part of the settings that defines the point set (a change starts a new run).
    #[must_use]
    pub fn run_key(&self) -> String {
        let density = match self.density {
            DensityChoice::None => String::new(),
            _ => format!(
                "{:?}|{}|{}|{}|{}",
                self.density, self.r_min, self.r_max, self.gamma, self.invert
            ),
        };
        format!(
            "{}|{}|{:?}|{}|{}|{}|{}|{density}|{:?}|{}",
            self.radius,
            self.k,
            self.shape,
            self.algorithm,
            self.seed,
            self.periodic,
            self.dim,
            self.initial,
            self.gpu
        )
    }
}
