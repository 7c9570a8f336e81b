//! `view` (and no subcommand): the viewer, with start values that override the saved ones.

use crate::common::check_radius;
use crate::flags::ViewArgs;
use crate::flags::names::{K, SHAPE};
use anyhow::{Result, anyhow, bail};

/// Opens the viewer.
///
/// # Errors
/// Bad start values, or no display.
pub fn run(a: Option<&ViewArgs>) -> Result<()> {
    use poisson_viewer::{Settings, ShapeChoice};
    let start = match a {
        Some(a) if a.reset || a.radius.is_some() || a.k.is_some() || a.shape.is_some() => {
            let mut s = Settings::default();
            if let Some(r) = a.radius {
                check_radius(r)?;
                s.radius = r;
            }
            if let Some(k) = a.k {
                if k == 0 {
                    bail!("{K} must be at least 1, got 0");
                }
                s.k = k;
            }
            if let Some(shape) = &a.shape {
                s.shape = match shape.as_str() {
                    "rectangle" | "box" => ShapeChoice::Rectangle,
                    "circle" | "ball" => ShapeChoice::Circle,
                    m if poisson_viewer::mask::BUILTIN.iter().any(|(n, _)| *n == m) => {
                        ShapeChoice::Mask(m.into())
                    }
                    other => {
                        bail!("{SHAPE} must be rectangle, circle, star or ring, got {other:?}")
                    }
                };
            }
            Some(s)
        }
        _ => None,
    };
    poisson_viewer::run(start).map_err(|e| {
        anyhow!("the viewer could not start: {e} (it needs a display; for headless use try `poisson-lab render`)")
    })
}
