//! `stats`: count, exact minimum distance, close pairs, rho, coverage and (2D) the exact
//! covering radius of any point file.

use crate::common::{check_radius, fmt_min_distance, fmt_opt};
use crate::flags::names::MEMORY_MIB;
use crate::flags::user_error;
use crate::flags::{Radii, StatsArgs};
use anyhow::{Context, Result, anyhow};
use poisson_io as io;
use std::path::Path;

/// The dimension of a .npy file, from its header.
fn npy_dim(file: &str) -> Result<usize> {
    let head = std::fs::File::open(file)
        .and_then(|mut f| io::read_npy_head(&mut f))
        .with_context(|| format!("cannot read {file:?}"))?;
    io::npy_dim(&head).map_err(|e| anyhow!("{file:?}: {e}"))
}

/// A point file's read error; an SVG (what `generate --out x.svg` writes) is named as not a
/// point file, with the formats that are.
fn point_file(file: &str, e: poisson_core::Error) -> anyhow::Error {
    if file.to_ascii_lowercase().ends_with(".svg") {
        return anyhow!(
            "{file:?}: an SVG is a picture of a set, not a point file; stats reads CSV, JSON \
             or .npy (generate --out set.csv, or --format csv)"
        );
    }
    anyhow!("{file:?}: {e}")
}

/// Measures a point file.
///
/// # Errors
/// Bad parameters, an unreadable file.
pub fn run(a: &StatsArgs) -> Result<()> {
    if a.mask {
        return super::mask_file::stats(&a.file, a.json);
    }
    if let Some(mesh) = &a.mesh {
        return super::mesh::stats(a, mesh);
    }
    if a.tour {
        return tour(a);
    }
    if let Some(radii) = &a.classes {
        return super::classes::stats(a, radii);
    }
    let axis_radii = a.radius.as_ref().map(Radii::per_axis).unwrap_or_default();
    if let Some(r) = &a.radius
        && axis_radii.is_empty()
    {
        check_radius(r.smallest())?;
    }
    let format = io::Format::from_path(&a.file);
    let (set, dim, said, bbox) = if format == Some(io::Format::Npy) {
        // Only the header and one pass for the bounding box: a file larger than memory is
        // walked in bands below.
        let bbox =
            io::npy_bounding_box(Path::new(&a.file)).map_err(|e| anyhow!("{:?}: {e}", a.file))?;
        (None, npy_dim(&a.file)?, None, bbox)
    } else {
        let bytes = std::fs::read(&a.file).with_context(|| format!("cannot read {:?}", a.file))?;
        let (set, said) = io::read_described(&bytes, format).map_err(|e| point_file(&a.file, e))?;
        let dim = set.dim;
        let bbox = (!set.is_empty()).then(|| set.bounding_box());
        (Some(set), dim, said, bbox)
    };
    let params = crate::flags::stats_params(a, dim, said.as_ref(), bbox.as_deref())?;
    let (st, halo) = match &set {
        Some(set) => (
            poisson_measure::stats(set, &params, a.probes).map_err(|e| user_error(&e))?,
            None,
        ),
        None => {
            let walk = poisson_measure::stats_npy_file(Path::new(&a.file), &params, a.probes)
                .map_err(|e| match e {
                    poisson_core::Error::Parse(m) => anyhow!("{:?}: {m}", a.file),
                    e => user_error(&e),
                })?;
            if walk.bands > 1 {
                eprintln!(
                    "measured in {} bands along x (halo {}), about {MEMORY_MIB} {} each",
                    walk.bands, walk.halo, a.memory_mib
                );
            }
            (walk.stats, (walk.bands > 1).then_some(walk.halo))
        }
    };
    if a.json {
        let v = st.to_json();
        println!("{v}");
    } else {
        println!("count: {}", st.count);
        println!("dim: {}", st.dim);
        println!("min_distance: {}", fmt_min_distance(st.min_distance));
        println!("pairs_closer_than_radius: {}", st.pairs_closer_than_radius);
        println!("rho: {}", fmt_opt(st.rho));
        println!(
            "uncovered_fraction: {:.6} (+/- {:.6}, {} probes)",
            st.uncovered_fraction, st.uncovered_std_error, st.probes
        );
        if let Some(f) = &st.density {
            println!(
                "radius_at_samples: {} to {}",
                f.radius_range.0, f.radius_range.1
            );
            println!(
                "density_fidelity: max relative error {:.4}, rms {:.4} over {} of {}^{} cells",
                f.max_relative_error, f.rms_relative_error, f.cells_used, f.cells, st.dim
            );
        }
        if let Some(maximal) = st.maximal {
            let verdict = if maximal { "maximal" } else { "not maximal" };
            match (st.covering_radius, halo) {
                (None, Some(h)) => println!("covering_radius: over {h} ({verdict}, 2D)"),
                (c, _) => println!(
                    "covering_radius: {} ({verdict}: exact, 2D)",
                    c.unwrap_or(f64::INFINITY)
                ),
            }
        }
    }
    Ok(())
}

/// `stats --tour`: the pen-up length of the file's order and of our tour through it.
fn tour(a: &StatsArgs) -> Result<()> {
    let bytes = std::fs::read(&a.file).with_context(|| format!("cannot read {:?}", a.file))?;
    let set = if a.file.to_ascii_lowercase().ends_with(".ply") {
        io::read_ply_points(&bytes).map_err(|e| anyhow!("{:?}: {e}", a.file))?
    } else {
        io::read(&bytes, io::Format::from_path(&a.file))
            .map_err(|e| anyhow!("{:?}: {e}", a.file))?
    };
    let stored: Vec<usize> = (0..set.len()).collect();
    let length = |order: &[usize]| poisson_core::tour::path_length(&set.coords, set.dim, order);
    let t = std::time::Instant::now();
    let toured = super::plot::tour_order(&set.coords, set.dim, 0)?;
    eprintln!(
        "toured {} points in {:.3} s",
        set.len(),
        t.elapsed().as_secs_f64()
    );
    let (here, best) = (length(&stored), length(&toured));
    if a.json {
        println!(
            "{}",
            serde_json::json!({
                "count": set.len(),
                "dim": set.dim,
                "pen_up_length": here,
                "tour_pen_up_length": best,
            })
        );
    } else {
        println!("count: {}", set.len());
        println!("dim: {}", set.dim);
        println!("pen_up_length: {here} (the file's order)");
        println!("tour_pen_up_length: {best} (generate --order tour)");
    }
    Ok(())
}
