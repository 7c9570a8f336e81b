//! # poisson-viewer: the interactive egui/eframe viewer on wgpu
//!
//! The interactive viewer: sliders for radius, k, shape and algorithm; generation off the UI
//! thread, cancelled when a control moves; the wgpu point renderer inside egui with pan and
//! zoom; sets on a mesh and 3D sets in an orbiting 3D view; live statistics, the spectrum, an accuracy-versus-time plot, animated growth, a photo
//! stippled live with its pen's tour, and export of screenshots, PNGs and point files. The app is a library so tests drive it.

mod app;
mod background;
mod canvas;
pub mod error;
mod generated;
pub mod mask;
mod panels;
pub mod settings;
pub mod surface;
pub mod worker;

pub use app::ViewerApp;
pub use error::ViewerError;
pub use panels::scatter::ScatterPanel;
pub use panels::stipple::StipplePanel;
pub use settings::{DensityChoice, Settings, ShapeChoice};

/// Opens the viewer window and runs until it closes; `start` replaces the saved settings.
///
/// # Errors
/// When no window or GPU context can be created.
pub fn run(start: Option<Settings>) -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("poisson-lab")
            .with_inner_size([1280.0, 800.0])
            .with_drag_and_drop(true),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "poisson-lab",
        options,
        Box::new(move |cc| Ok(Box::new(ViewerApp::new(cc, start)))),
    )
}
