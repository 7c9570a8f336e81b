//! `spectrum`: PSA's measures of a point file or of generated sets, as text or JSON, with
//! the picture, a labelled radial chart and a CSV.

use crate::common::{check_radius, open_gpu, save_png, timed_achieved, write_atomic};
use crate::flags::names::{AXES, CLASS, CLASSES, OUT, PERIODIC, SETS};
use crate::flags::user_error;
use crate::flags::{SpectrumArgs, parse_bounds};
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::{PointSet, ShapeKind};
use poisson_gpu::spectrum::analyse;
use poisson_io as io;
use poisson_measure::psa::{Analysis, Domain, Request};
use std::fmt::Write as _;
use std::time::Instant;

/// What is analysed: the 2D projections of the sets, their domain, the radius if known.
struct Inputs {
    sets: Vec<Vec<[f64; 2]>>,
    domain: Domain,
    radius: Option<f64>,
}

/// A set, its classes if it has them, and its classes' own radii if it was made here.
type LoadedSet = (PointSet, Option<Vec<u32>>, Option<Vec<f64>>);

/// The sets as read or made, before a class is picked: each set with its classes (a
/// multi-class set) and its classes' own radii (one made here), the dimension, the bounds and
/// the radius of a one-class run or `--radius`.
struct Loaded {
    sets: Vec<LoadedSet>,
    dim: usize,
    bounds: Vec<(f64, f64)>,
    radius: Option<f64>,
}

/// The sets of `a`, read or made once (`classes`: `--class` was given, so a file's last
/// column is its class when its header does not say).
fn load(a: &SpectrumArgs, classes: bool) -> Result<Loaded> {
    if a.sets == 0 {
        bail!("{SETS} must be at least 1, got 0");
    }
    match &a.file {
        Some(file) => {
            let bytes = std::fs::read(file).with_context(|| format!("cannot read {file:?}"))?;
            let (set, class) = io::read_classed(&bytes, io::Format::from_path(file))
                .map_err(|e| anyhow!("{file:?}: {e}"))?;
            let (set, class) = match class {
                Some(c) => (set, Some(c)),
                None if classes => {
                    let (set, c) = io::split_class_column(&set)
                        .map_err(|e| anyhow!("{file:?}: {CLASS}: {e}"))?;
                    (set, Some(c))
                }
                None => (set, None),
            };
            let dim = set.dim;
            let bounds = match &a.sample.bounds {
                Some(b) => parse_bounds(b, dim)?,
                None => vec![(0.0, 1.0); dim],
            };
            let radius = a.sample.radius.as_ref().map(crate::flags::Radii::smallest);
            if let Some(r) = radius {
                check_radius(r)?;
            }
            Ok(Loaded {
                sets: vec![(set, class, None)],
                dim,
                bounds,
                radius,
            })
        }
        None => {
            let params = crate::flags::sample_params(&a.sample)?;
            if classes && params.classes().is_none() {
                bail!("{CLASS} needs a multi-class set: a file with a class column, or {CLASSES}");
            }
            let mut sets = Vec::with_capacity(a.sets);
            // Under --count, the frequency range follows the radius the search achieved
            // (the smallest over the sets), not the placeholder.
            let mut radius = f64::INFINITY;
            for m in 0..a.sets {
                let mut p = params.clone();
                p = p.with_seed(params.seed().wrapping_add(m as u64));
                if params.classes().is_some() {
                    let (set, class, radii, least) = super::classes::made(&p)?;
                    radius = radius.min(least);
                    sets.push((set, Some(class), Some(radii)));
                    continue;
                }
                let (set, achieved, _) = timed_achieved(&p)?;
                radius = radius.min(achieved.radius().unwrap_or(f64::INFINITY));
                sets.push((set, None, None));
            }
            Ok(Loaded {
                sets,
                dim: params.dim(),
                bounds: params.bounds(),
                radius: Some(radius),
            })
        }
    }
}

/// The sets to analyse, their domain and radius; with `pick`, the samples of those classes
/// alone (a made set's radius then the least of those classes').
fn inputs(a: &SpectrumArgs, loaded: &Loaded, pick: Option<&[u32]>) -> Result<Inputs> {
    let (dim, bounds) = (loaded.dim, &loaded.bounds);
    let mut sets = Vec::with_capacity(loaded.sets.len());
    let mut picked_radius = f64::INFINITY;
    for (set, class, radii) in &loaded.sets {
        match (pick, class) {
            (Some(pick), Some(class)) => {
                sets.push(super::classes::only(set, class, pick)?);
                if let Some(radii) = radii {
                    let r = pick
                        .iter()
                        .filter_map(|&i| radii.get(i as usize))
                        .fold(f64::INFINITY, |r, &x| r.min(x));
                    picked_radius = picked_radius.min(r);
                }
            }
            _ => sets.push(set.clone()),
        }
    }
    let radius = match (pick, loaded.sets.first()) {
        (Some(_), Some((_, _, Some(_)))) => Some(picked_radius),
        _ => loaded.radius,
    };
    let (i, j) = if dim == 1 { (0, 0) } else { a.axes };
    if dim > 1 && (i >= dim || j >= dim || i == j) {
        bail!("{AXES} must be two different axes below {dim}, got {i},{j}");
    }
    let periodic = crate::flags::Periodic::on_plane(a.sample.periodic.as_ref(), i, j)?;
    if periodic && a.sample.shape != ShapeKind::Box {
        bail!("{PERIODIC}: periodic boundaries need a box domain");
    }
    let domain = Domain {
        bounds: [bounds[i], if dim == 1 { (0.0, 1.0) } else { bounds[j] }],
        disk: a.sample.shape == ShapeKind::Ball,
        periodic,
    };
    let projected = sets
        .iter()
        .map(|s| poisson_gpu::project(s, a.axes).map_err(|e| user_error(&e)))
        .collect::<Result<_>>()?;
    Ok(Inputs {
        sets: projected,
        domain,
        radius,
    })
}

/// `frequency,radial,anisotropy_db` per bin.
fn csv(an: &Analysis) -> String {
    let mut s = String::from("frequency,radial,anisotropy_db\n");
    for ((f, p), d) in an.frequencies.iter().zip(&an.radial).zip(&an.anisotropy_db) {
        let _ = writeln!(s, "{f},{p},{d}");
    }
    s
}

/// Analyses and reports.
///
/// # Errors
/// Bad input, no adapter (without `--cpu`), unwritable outputs.
pub fn run(a: &SpectrumArgs) -> Result<()> {
    if let Some(mask) = &a.mask {
        return super::mask_file::spectrum(a, mask);
    }
    let picked = match &a.class {
        None => None,
        Some(spec) => Some(super::classes::parse_pick(spec)?),
    };
    let loaded = load(a, picked.is_some())?;
    let Inputs {
        sets,
        domain,
        radius,
    } = inputs(a, &loaded, picked.as_ref().map(|p| &p[..1]))?;
    if let Some(k) = a.frequencies {
        poisson_measure::spectrum::check_size(k).map_err(|e| user_error(&e))?;
    }
    let gpu = if a.cpu {
        None
    } else {
        Some(open_gpu(a.adapter.as_deref())?)
    };
    let request = Request {
        domain,
        radius,
        frequencies: a.frequencies,
    };
    let t = Instant::now();
    let an = analyse(&sets, &request, gpu.as_ref()).map_err(|e| user_error(&e))?;
    let cross = cross(a, &loaded, picked.as_deref(), &an, request, gpu.as_ref())?;
    let secs = t.elapsed().as_secs_f64();
    // The unit of the chart: the radius given, else the one the analysis estimated.
    let r = an.radius;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("{OUT} {}: cannot create the directory", dir.display()))?;
        let path = |name: &str| dir.join(name).to_string_lossy().into_owned();
        save_png(OUT, &path("spectrum.png"), &an.image())?;
        let title = format!(
            "radial power: {} points, {} set(s), {} square(s){}",
            an.n,
            an.sets,
            an.squares,
            if an.windowed { ", Hann-windowed" } else { "" }
        );
        let chart = poisson_plot::chart::spectrum_chart(
            &an.frequencies,
            &an.radial,
            an.effective_nyquist,
            r,
            &title,
        );
        save_png(OUT, &path("radial.png"), &chart.render(720, 400))?;
        write_atomic(OUT, &path("radial.csv"), |w| {
            Ok(w.write_all(csv(&an).as_bytes())?)
        })?;
        if let Some(c) = &cross {
            let mut text = String::from("frequency,cross\n");
            for (f, x) in an.frequencies.iter().zip(c) {
                let _ = writeln!(text, "{f},{x}");
            }
            write_atomic(OUT, &path("cross.csv"), |w| {
                Ok(w.write_all(text.as_bytes())?)
            })?;
        }
    }
    let device = gpu.as_ref().map_or_else(
        || "CPU twin".to_string(),
        |g| poisson_gpu::adapter_summary(&g.info),
    );
    let cross_low = cross.as_ref().map(|c| {
        let (lo, hi) = (0.03 / r, 0.3 / r);
        let v: Vec<f64> = an
            .frequencies
            .iter()
            .zip(c)
            .filter(|(f, _)| **f >= lo && **f <= hi)
            .map(|(_, x)| *x)
            .collect();
        v.iter().sum::<f64>() / v.len().max(1) as f64
    });
    if a.json {
        let mut v = an.to_json();
        if let (Some(c), Some(o)) = (&cross, v.as_object_mut()) {
            o.insert("cross_radial".into(), serde_json::json!(c));
            o.insert("cross_low_band".into(), serde_json::json!(cross_low));
        }
        println!("{v}");
    } else {
        print_text(&an, cross_low);
    }
    eprintln!(
        "spectrum of {} set(s) in {secs:.3} s on the {device}",
        an.sets
    );
    Ok(())
}

/// The text report of `an` (and the cross low band of `spectrum --class I,J`).
fn print_text(an: &Analysis, cross_low: Option<f64>) {
    let r = an.radius;
    println!("n: {}", an.n);
    println!("sets: {}", an.sets);
    println!(
        "squares: {} of side {:.6}{}",
        an.squares,
        an.side,
        if an.windowed {
            " (Hann-windowed crops inside the domain)"
        } else {
            " (the whole periodic box)"
        }
    );
    println!(
        "frequencies: {}x{} per square, up to {:.1} cycles per unit length ({:.2}/r)",
        an.spectrum.size,
        an.spectrum.size,
        an.frequencies.last().copied().unwrap_or(0.0),
        an.frequencies.last().copied().unwrap_or(0.0) * r
    );
    println!(
        "effective_nyquist: {:.3} cycles per unit length ({:.3}/r)",
        an.effective_nyquist,
        an.effective_nyquist * r
    );
    println!("oscillation: {:.4}", an.oscillation);
    println!(
        "low band (0.03/r to 0.3/r): {:.4}",
        an.band_mean(0.03 / r, 0.3 / r)
    );
    if let Some(x) = cross_low {
        println!("cross low band (0.03/r to 0.3/r): {x:.4} (0: uncorrelated classes)");
    }
}

/// `spectrum --class I,J`: the radial cross spectrum of the two classes, on the frequencies of
/// class I's analysis `an`; `None` for one class.
fn cross(
    a: &SpectrumArgs,
    loaded: &Loaded,
    picked: Option<&[u32]>,
    an: &Analysis,
    request: Request,
    gpu: Option<&poisson_gpu::Gpu>,
) -> Result<Option<Vec<f64>>> {
    let Some(&[i, j]) = picked else {
        return Ok(None);
    };
    let request = Request {
        frequencies: Some(an.spectrum.size),
        radius: Some(an.radius),
        ..request
    };
    let of = |pick: &[u32]| -> Result<Analysis> {
        let sets = inputs(a, loaded, Some(pick))?.sets;
        analyse(&sets, &request, gpu).map_err(|e| user_error(&e))
    };
    let (aj, union) = (of(&[j])?, of(&[i, j])?);
    Ok(Some(super::classes::cross_radial(an, &aj, &union)))
}
