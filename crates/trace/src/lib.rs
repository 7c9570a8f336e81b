//! # poisson-trace: a GPU ray tracer whose scenes ask only for the dimensions they need
//!
//! A small distribution ray tracer on the GPU (a WGSL compute shader, `shaders/trace.wgsl`,
//! with a CPU twin for tests), fed by N-dimensional Poisson-disk samples. A scene's content
//! decides its effects and with them the sample dimension: 2 for the pixel area, 2 more for
//! the lens when the camera has an aperture, 1 more for time when something moves, 2 more for
//! an area light. Disabled effects cost nothing: the pinhole scene draws 2-dimensional
//! samples and the shader never reads a lens or time value for it.

pub mod gpu_layout;
pub mod render;
pub mod sampling;
pub mod scene;
pub mod study;
mod vec3;

pub use gpu_layout::{Packed, pack};
pub use render::{Frame, render_cpu, render_gpu, to_image};
pub use sampling::{SamplerKind, samples};
pub use scene::{Effect, Layout, Scene, SceneError, load};
