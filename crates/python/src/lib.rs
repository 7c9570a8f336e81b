//! `poisson_lab._core`: the Rust side of the Python package. The Python layer
//! (`python/poisson_lab`) gives these functions their keyword signatures and defaults, checks
//! the types of its arguments and builds the scipy and sigpy drop-ins on them.
//!
//! Every function releases the GIL while it works, raises `ValueError` with the library's
//! message for bad input, and stops a long run on Ctrl-C (`KeyboardInterrupt`) through the
//! core's cancellation flag. Arrays come back built from the sampler's own buffer, without a
//! per-element copy; measures come back as dicts built here, not JSON text.

use pyo3::prelude::*;

mod bridge;
mod classes;
mod engine;
mod measures;
mod mesh;
mod mri;
mod noise;
mod plot;
mod relax;
mod sample;
mod tiles;

/// The extension module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(sample::generate, m)?)?;
    m.add_function(wrap_pyfunction!(classes::scatter, m)?)?;
    m.add_function(wrap_pyfunction!(classes::class_stats, m)?)?;
    m.add_function(wrap_pyfunction!(measures::stats, m)?)?;
    m.add_function(wrap_pyfunction!(measures::spectrum, m)?)?;
    m.add_function(wrap_pyfunction!(measures::stats_band_edges, m)?)?;
    m.add_function(wrap_pyfunction!(measures::stats_band, m)?)?;
    m.add_function(wrap_pyfunction!(measures::stats_merge, m)?)?;
    m.add_function(wrap_pyfunction!(mesh::sample_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(mesh::read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(mesh::mesh_stats, m)?)?;
    m.add_function(wrap_pyfunction!(noise::blue_noise, m)?)?;
    m.add_function(wrap_pyfunction!(noise::blue_noise_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(noise::mask_spectrum, m)?)?;
    m.add_class::<engine::Engine>()?;
    m.add_function(wrap_pyfunction!(tiles::tile_graph, m)?)?;
    m.add_class::<tiles::TileGraph>()?;
    m.add_function(wrap_pyfunction!(tiles::npy_header, m)?)?;
    m.add_function(wrap_pyfunction!(sample::rec709, m)?)?;
    m.add_function(wrap_pyfunction!(sample::read_picture, m)?)?;
    m.add_function(wrap_pyfunction!(relax::relax, m)?)?;
    m.add_function(wrap_pyfunction!(plot::stipple, m)?)?;
    m.add_function(wrap_pyfunction!(plot::tour, m)?)?;
    m.add_function(wrap_pyfunction!(plot::pen_up_length, m)?)?;
    m.add_function(wrap_pyfunction!(relax::relax_field, m)?)?;
    m.add_function(wrap_pyfunction!(mri::pixel_mask, m)?)?;
    m.add("MAX_DIM", poisson_core::limits::MAX_DIM)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The defaults the Python signatures show, from the core (written there once).
    m.add("DEFAULT_K", poisson_core::limits::DEFAULT_K)?;
    m.add("DEFAULT_GAMMA", poisson_core::limits::DEFAULT_GAMMA)?;
    m.add("REC709", poisson_core::field::REC709)?;
    m.add(
        "DEFAULT_DARTS_PER_SAMPLE",
        poisson_core::limits::DEFAULT_DARTS_PER_SAMPLE,
    )?;
    Ok(())
}
