//! `generate --classes`: a multi-class set, written with its class column (CSV, JSON, .npy,
//! PLY) or as SVG with a group a class, and a summary line a class on stderr.

use crate::common::write_atomic;
use crate::device::run_error;
use crate::flags::names::{CLASS, CLASSES, DEVICE, DOT_SCALE, FORMAT, OUT};
use crate::flags::{GenerateArgs, OutFormat, SetOrder};
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::classes::RMatrix;
use poisson_core::{Params, PointSet};
use poisson_run::{ClassSet, Device, Run};
use std::io::Write;

/// Makes and writes the multi-class set of `params`.
///
/// # Errors
/// Bad parameters, an unwritable output.
pub fn generate(a: &GenerateArgs, params: &Params, format: OutFormat) -> Result<()> {
    if crate::device::device(&a.device).is_gpu() {
        bail!("{CLASSES}: a multi-class set is made on the CPU, not with {DEVICE} gpu");
    }
    if a.plot.order != SetOrder::Generated {
        bail!("{CLASSES}: the samples are written in the order they were kept");
    }
    let run = Run::new(params, &Device::Cpu).map_err(|e| run_error(&e))?;
    let made = run.generate(&mut |_| {}, None).map_err(|e| run_error(&e))?;
    let Some(classes) = &made.classes else {
        bail!("{CLASSES}: the run made no classes");
    };
    let set = &made.set;
    let write = |w: &mut dyn Write| -> Result<()> {
        match format {
            OutFormat::Points(f) => poisson_io::write_classed(set, &classes.class, f, w)?,
            OutFormat::Ply => poisson_io::write_classed_ply(set, &classes.class, w)?,
            OutFormat::Svg => svg(a, params, classes, set, w)?,
        }
        Ok(())
    };
    if format == OutFormat::Ply && !(set.dim == 2 || set.dim == 3) {
        bail!("{FORMAT} ply writes 2D or 3D sets, got {}D", set.dim);
    }
    if format == OutFormat::Svg && set.dim != 2 {
        bail!("{FORMAT} svg writes 2D sets, got {}D", set.dim);
    }
    match &a.out {
        Some(out) => write_atomic(OUT, out, write)?,
        None => write(&mut std::io::stdout().lock()).context("writing to stdout")?,
    }
    eprintln!(
        "generated {} samples in {:.4} s ({:.0} samples/s), {} classes: {}",
        set.len(),
        made.secs,
        set.len() as f64 / made.secs.max(1e-12),
        classes.matrix.classes(),
        per_class(&classes.class, &classes.matrix)
    );
    Ok(())
}

/// `class i: n at r_ii` for every class.
pub(crate) fn per_class(class: &[u32], m: &RMatrix) -> String {
    let mut counts = vec![0usize; m.classes()];
    for &c in class {
        if let Some(n) = counts.get_mut(c as usize) {
            *n += 1;
        }
    }
    counts
        .iter()
        .enumerate()
        .map(|(i, n)| format!("class {i}: {n} at r {}", m.get(i, i)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The set's circles, a group a class, each at its class's own radius (times its scale).
fn svg(
    a: &GenerateArgs,
    params: &Params,
    classes: &ClassSet,
    set: &poisson_core::PointSet,
    w: &mut dyn Write,
) -> Result<()> {
    if !(a.dot_scale.is_finite() && a.dot_scale > 0.0) {
        return Err(anyhow!(
            "{DOT_SCALE} must be a finite number > 0, got {}",
            a.dot_scale
        ));
    }
    let m = &classes.matrix;
    let circles: Vec<[f64; 3]> = set
        .iter()
        .zip(&classes.class)
        .zip(&classes.scale)
        .map(|((p, &c), &s)| [p[0], p[1], m.get(c as usize, c as usize) * s])
        .collect();
    let b = params.bounds();
    poisson_plot::svg::write_class_circles(
        &circles,
        &classes.class,
        m.classes(),
        [b[0], b[1]],
        a.dot_scale,
        w,
    )?;
    Ok(())
}

/// `stats FILE --classes [R0,R1,...]`: counts, the least distance between every two classes,
/// and with radii the pairs nearer than their `r_ij`.
///
/// # Errors
/// An unreadable file, one without a class column, bad radii or rule.
pub fn stats(a: &crate::flags::StatsArgs, radii: &str) -> Result<()> {
    let bytes = std::fs::read(&a.file).with_context(|| format!("cannot read {:?}", a.file))?;
    let format = poisson_io::Format::from_path(&a.file);
    let (set, class) =
        poisson_io::read_classed(&bytes, format).map_err(|e| anyhow!("{:?}: {e}", a.file))?;
    let (set, class) = match class {
        Some(c) => (set, c),
        None => poisson_io::split_class_column(&set)
            .map_err(|e| anyhow!("{:?}: {CLASSES}: {e}", a.file))?,
    };
    let matrix = if radii.is_empty() {
        None
    } else {
        let args = crate::flags::ClassArgs {
            classes: Some(radii.to_string()),
            class_rule: a.class_rule.clone(),
            class_density: None,
            class_density_min: 0.5,
            class_count: None,
            stable: false,
        };
        let classes = args.classes(set.dim)?.unwrap_or_else(|| unreachable!());
        Some(
            classes
                .matrix(set.dim, &vec![1.0; classes.len()])
                .map_err(|e| crate::flags::user_error(&e))?,
        )
    };
    if let (Some(m), Some(&c)) = (&matrix, class.iter().max())
        && c as usize >= m.classes()
    {
        bail!(
            "{CLASSES}: {:?} holds class {c}, but {} radii were given",
            a.file,
            m.classes()
        );
    }
    // --periodic: distances on the torus of the bounds.
    let torus = match (&a.bounds, a.periodic) {
        (_, false) => None,
        (Some(b), true) => Some(crate::flags::parse_bounds(b, set.dim)?),
        (None, true) => Some(vec![(0.0, 1.0); set.dim]),
    };
    let st = poisson_measure::class_stats(&set, &class, matrix.as_ref(), None, torus.as_deref());
    let v = st.to_json(set.dim, matrix.as_ref());
    if a.json {
        println!("{v}");
        return Ok(());
    }
    let n = st.classes;
    let pairs = v["pairs"].as_array().cloned().unwrap_or_default();
    let total = v["violations"].as_u64();
    println!("count: {}", set.len());
    println!("dim: {}", set.dim);
    println!("classes: {n}");
    for (i, c) in st.counts.iter().enumerate() {
        println!("class {i}: {c} samples");
    }
    for p in &pairs {
        let d = p["min_distance"]
            .as_f64()
            .map_or(format!("over {}", st.window), |d| d.to_string());
        let check = match (p["radius"].as_f64(), p["violations"].as_u64()) {
            (Some(r), Some(v)) => format!(" (r_ij {r}: {v} pairs nearer)"),
            _ => String::new(),
        };
        println!("min_distance {}-{}: {d}{check}", p["i"], p["j"]);
    }
    if let Some(t) = total {
        println!("violations: {t}");
    }
    Ok(())
}

/// The classes of `spectrum --class I[,J]`.
///
/// # Errors
/// Not one or two whole numbers.
pub fn parse_pick(spec: &str) -> Result<Vec<u32>> {
    let pick: Vec<u32> = spec
        .split(',')
        .map(|x| x.trim().parse::<u32>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| anyhow!("{CLASS} must be I or I,J (class numbers from 0), got {spec:?}"))?;
    match pick.as_slice() {
        [_] => Ok(pick),
        [i, j] if i != j => Ok(pick),
        _ => bail!("{CLASS} must be I or I,J (two different classes), got {spec:?}"),
    }
}

/// The samples of `set` whose class is in `pick`.
///
/// # Errors
/// None of them.
pub fn only(set: &PointSet, class: &[u32], pick: &[u32]) -> Result<PointSet> {
    let coords: Vec<f64> = set
        .iter()
        .zip(class)
        .filter(|(_, c)| pick.contains(c))
        .flat_map(|(p, _)| p.iter().copied())
        .collect();
    if coords.is_empty() {
        bail!("{CLASS}: the set has no sample of class {pick:?}");
    }
    Ok(PointSet::new(set.dim, coords)?)
}

/// The multi-class set of `params`, each sample's class, each class's own radius, and the
/// least radius of the matrix.
///
/// # Errors
/// The run's errors.
pub fn made(params: &Params) -> Result<(PointSet, Vec<u32>, Vec<f64>, f64)> {
    let run = Run::new(params, &Device::Cpu).map_err(|e| run_error(&e))?;
    let out = run.generate(&mut |_| {}, None).map_err(|e| run_error(&e))?;
    let Some(c) = out.classes else {
        bail!("{CLASSES}: the run made no classes");
    };
    let radii = (0..c.matrix.classes())
        .map(|i| c.matrix.get(i, i))
        .collect();
    Ok((out.set, c.class, radii, c.matrix.min()))
}

/// The radial cross spectrum of classes I and J, `Re(F_I conj F_J) / sqrt(N_I N_J)`, from
/// the spectra of I, J and their union `U` on the same frequencies: `|F_U|^2 = |F_I|^2 +
/// |F_J|^2 + 2 Re(F_I conj F_J)`, each periodogram `|F|^2 / N`.
#[must_use]
pub fn cross_radial(
    i: &poisson_measure::psa::Analysis,
    j: &poisson_measure::psa::Analysis,
    union: &poisson_measure::psa::Analysis,
) -> Vec<f64> {
    let (ni, nj) = (i.n as f64, j.n as f64);
    i.radial
        .iter()
        .zip(&j.radial)
        .zip(&union.radial)
        .map(|((pi, pj), pu)| (pu * (ni + nj) - pi * ni - pj * nj) / (2.0 * (ni * nj).sqrt()))
        .collect()
}
