//! `demo`: the seed report's four pictures, with counts and times.

use crate::common::{open_gpu, render_options, save_png, timed};
use crate::flags::DemoArgs;
use crate::flags::names::OUT;
use crate::flags::user_error;
use anyhow::{Context, Result};
use poisson_core::{Params, ShapeKind, Spacing};
use poisson_gpu::{PointRenderer, View, project};
use std::time::Instant;

/// The seed paper's four pictures: (file, shape, radius). On the unit square, Bridson at
/// r = 0.00707 gives about 12.5k samples and its inscribed circle about 9.8k; r = 0.005
/// gives about 24.9k and 19.6k (the report's 9832, 12480, 19607, 24900).
pub const DEMO: [(&str, ShapeKind, f64); 4] = [
    ("circle-9.8k.png", ShapeKind::Ball, 0.007_07),
    ("rectangle-12.5k.png", ShapeKind::Box, 0.007_07),
    ("circle-19.6k.png", ShapeKind::Ball, 0.005),
    ("rectangle-24.9k.png", ShapeKind::Box, 0.005),
];

/// Makes the four pictures.
///
/// # Errors
/// An unwritable directory, no adapter.
pub fn run(a: &DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("{OUT} {:?}: cannot create the directory", a.out))?;
    let gpu = open_gpu(a.draw.adapter.as_deref())?;
    for (name, shape, radius) in DEMO {
        let mut params = Params::new(2, Spacing::Radius(radius));
        params = params.with_shape(shape);
        params = params.with_seed(a.seed);
        let (set, secs) = timed(&params)?;
        let points = project(&set, (0, 1)).map_err(|e| user_error(&e))?;
        let view = View::fit([0.0, 0.0], [1.0, 1.0], a.draw.size.0, a.draw.size.1, 0.02);
        let t = Instant::now();
        // The pipelines are cached in `gpu`: from the second picture on this times drawing.
        let img = PointRenderer::render(&gpu, &points, &view, &render_options(&a.draw, radius))
            .map_err(|e| user_error(&e))?;
        let path = std::path::Path::new(&a.out).join(name);
        let path = path.to_string_lossy();
        save_png(OUT, &path, &img)?;
        let shape = if shape == ShapeKind::Ball {
            "circle"
        } else {
            "rectangle"
        };
        println!(
            "{shape}: {} samples, generation {secs:.4} s, drawing {:.3} s -> {path}",
            set.len(),
            t.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
