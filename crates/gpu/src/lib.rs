//! # poisson-gpu: wgpu rendering and readback, and the compute shaders' drivers
//!
//! The wgpu layer of poisson-lab: adapter selection with a software fallback (Mesa's
//! lavapipe), an instanced anti-aliased point renderer with offscreen readback and PNG
//! export, and the periodogram of a point set as a compute shader whose CPU twin, of the same
//! name, lives in `poisson-measure` with the rest of PSA's analysis. Everything runs headless;
//! the viewer uses the same renderer inside egui.

mod context;
pub mod dither;
mod error;
pub mod noise;
pub mod phases;
pub mod relax;
pub mod render;
pub mod shaders;
pub mod spectrum;

pub use context::{Gpu, adapter_summary};
pub use error::{GpuError, Result};
pub use render::{PointRenderer, RenderOptions, Style, Theme, View, project};
