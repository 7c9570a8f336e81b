//! The multi-class sampler: candidates drawn from a hash of their place, chosen greedily by
//! priority, so that a sample's fate depends only on what lies near it.
//!
//! The box is cut into cells of side `h = r_min s_min / sqrt(d)` (`r_min` the matrix's
//! smallest entry, `s_min` the field's least scale), so a cell holds at most one sample. Each
//! round gives every empty cell `per_cell` candidates. A candidate's position in its cell,
//! its class (by the classes' weights) and its priority come from SplitMix64 hashes of
//! `(seed, round, cell, slot)` alone (Steele, Lea and Flood, "Fast splittable pseudorandom
//! number generators", OOPSLA 2014). The round's candidates are taken in priority order:
//! sparser classes first (Wei's priority groups, classes of one radius together), then by
//! the hash. A candidate is kept unless a sample already kept lies nearer than `r_ij`
//! scaled by the larger of the two scales (the bigger-disks rule); the test is the same f64
//! arithmetic for every pair, so the set is exact.
//!
//! Locality: a candidate is decided by the samples of earlier rounds within its reach and by
//! the candidates of its round that conflict with it and come before it. An edit (a field
//! changed in a region) changes only candidates joined to the region by such chains, which
//! end within a few radii (each link of a round's chain has a higher priority than the last,
//! so a chain of length `L` needs `L` candidates in decreasing order among conflicting
//! neighbours: its chance falls as `1/L!`).

use super::decide::{self, Shared};
use super::grid::{Block, Grid, PlacedCells, Tiles, tile_side};
use super::matrix::RMatrix;
use super::options::{MAX_CLASSES, Scatter, Scattered};
use poisson_geom::error::{Error, Result};

/// Scatters the classes of `opts` over the box `bounds` (one `(min, max)` an axis).
///
/// # Errors
/// [`Error::Parameter`] naming `bounds` (no axis, not finite, min >= max), `weights` (not
/// one a class, negative, all 0), `field` (its least scale not in `(0, 1]`), `classes` (more
/// than [`MAX_CLASSES`], or radii so small against the box that the grid would pass
/// [`MAX_CELLS`](super::MAX_CELLS)).
pub fn scatter(bounds: &[(f64, f64)], opts: &Scatter) -> Result<Scattered> {
    let dim = bounds.len();
    check_bounds(bounds)?;
    let m = &opts.matrix;
    let n = m.classes();
    if n > MAX_CLASSES {
        return Err(Error::parameter_error(
            "classes",
            format!("must be at most {MAX_CLASSES}, got {n}"),
        ));
    }
    let weights = class_weights(dim, opts)?;
    let s_min = match &opts.field {
        Some((_, s)) if !(s.is_finite() && *s > 0.0 && *s <= 1.0) => {
            return Err(Error::parameter_error(
                "field",
                format!("its least scale must be in (0, 1], got {s}"),
            ));
        }
        Some((_, s)) => *s,
        None => 1.0,
    };
    let h = m.min() * s_min / (dim as f64).sqrt();
    // A block reaches no farther than the box: its cells an axis at most the box's.
    let widest = bounds
        .iter()
        .map(|&(a, b)| ((b - a) / h).ceil())
        .fold(1.0, f64::max);
    let reach_of = |c: usize| (m.reach(c) / h).min(widest);
    let reach = (0..n)
        .map(|c| reach_of(c).ceil() as usize)
        .max()
        .unwrap_or(1);
    let window = opts.window.as_deref();
    if window.is_some_and(|w| w.len() != dim) {
        return Err(Error::parameter_error(
            "window",
            format!("needs one (min, max) an axis ({dim}), got {window:?}"),
        ));
    }
    let wrap = wrapped_axes(bounds, opts)?;
    let any_wrap = wrap.iter().any(|&w| w);
    // By a seam the blocks reach sqrt(dim) cells more (the seam's last cell may be short),
    // and the tiles are at least as wide.
    let wide_of = |c: usize| reach_of(c) + (dim as f64).sqrt();
    let tile_reach = if any_wrap {
        (0..n)
            .map(|c| wide_of(c).ceil() as usize)
            .max()
            .unwrap_or(1)
    } else {
        reach
    };
    let grid = Grid::new(
        bounds,
        h,
        m.min() * s_min,
        window,
        tile_side(tile_reach),
        &wrap,
    )?;
    let blocks: Vec<Block> = (0..n)
        .map(|c| Block::new(dim, reach_of(c), &grid.counts))
        .collect();
    let wide: Vec<Block> = if any_wrap {
        (0..n)
            .map(|c| Block::new(dim, wide_of(c), &grid.counts))
            .collect()
    } else {
        Vec::new()
    };
    let group = groups(m);
    // The least radius from each class to any: the cells within it of a sample are dead.
    let nearest: Vec<f64> = (0..n)
        .map(|c| (0..n).map(|j| m.get(c, j)).fold(f64::INFINITY, f64::min))
        .collect();
    let tiles = Tiles::new(&grid, tile_reach);
    let whole = grid.whole();
    let (first, placed) = placed(&grid, opts, s_min)?;
    let shared = Shared {
        grid,
        opts,
        weights,
        group,
        nearest,
        blocks,
        wide,
        s_min,
        whole,
        first,
        placed,
    };
    let threads = crate::parallel::resolve(opts.threads);
    Ok(decide::run(&shared, &tiles, threads))
}

/// At least one axis, each a finite `(min, max)` with `min < max`.
fn check_bounds(bounds: &[(f64, f64)]) -> Result<()> {
    if bounds.is_empty()
        || bounds
            .iter()
            .any(|&(a, b)| !(a.is_finite() && b.is_finite() && a < b))
    {
        return Err(Error::parameter_error(
            "bounds",
            format!("need one finite (min, max) with min < max an axis, got {bounds:?}"),
        ));
    }
    Ok(())
}

/// The points placed before the run (`opts.initial`), each checked (its class one of the
/// matrix's, inside the box, the whole box's grid) and given its scale, and their cells.
fn placed(grid: &Grid, opts: &Scatter, s_min: f64) -> Result<(Scattered, PlacedCells)> {
    let dim = grid.dim;
    let mut first = decide::empty(dim);
    let Some(init) = &opts.initial else {
        return Ok((first, PlacedCells(Vec::new())));
    };
    let bad = |why: String| Err(Error::parameter_error("initial", why));
    if init.set.dim != dim || init.class.len() != init.set.len() {
        return bad(format!(
            "needs {dim} coordinates and one class a point, got {} coordinates, {} points \
             and {} classes",
            init.set.dim,
            init.set.len(),
            init.class.len()
        ));
    }
    if !grid.whole() {
        return bad("points already placed are not supported in a window".into());
    }
    let mut cells = Vec::with_capacity(init.class.len());
    for (i, (p, &class)) in init.set.iter().zip(&init.class).enumerate() {
        if class as usize >= opts.matrix.classes() {
            return bad(format!(
                "point {i} is of class {class}, but there are {} classes",
                opts.matrix.classes()
            ));
        }
        let mut c = 0usize;
        for k in (0..dim).rev() {
            if !(p[k] >= grid.lo[k] && p[k] < grid.hi[k]) {
                return bad(format!("point {i}, {p:?}, lies outside the bounds"));
            }
            let at = (((p[k] - grid.lo[k]) / grid.h) as usize).min(grid.counts[k] - 1);
            c = c * grid.counts[k] + at;
        }
        let s = opts
            .field
            .as_ref()
            .map_or(1.0, |(f, _)| f(p, class as usize).clamp(s_min, 1.0));
        first.set.coords.extend_from_slice(p);
        first.class.push(class);
        first.scale.push(s);
        cells.push((c, i as u32));
    }
    cells.sort_unstable();
    Ok((first, PlacedCells(cells)))
}

/// Which axes wrap (`opts.periodic`), each checked: on the box, not with a window, and
/// more than twice as wide as every radius (one image of a sample at most within a radius).
fn wrapped_axes(bounds: &[(f64, f64)], opts: &Scatter) -> Result<Vec<bool>> {
    let dim = bounds.len();
    let mut wrap = vec![false; dim];
    if opts.periodic.is_empty() {
        return Ok(wrap);
    }
    if opts.window.is_some() {
        return Err(Error::parameter_error(
            "periodic",
            "a window of a periodic run is not supported",
        ));
    }
    let widest = (0..opts.matrix.classes())
        .map(|c| opts.matrix.reach(c))
        .fold(0.0, f64::max);
    for &k in &opts.periodic {
        let Some(&(a, b)) = bounds.get(k) else {
            return Err(Error::parameter_error(
                "periodic",
                format!("axis {k} is past the {dim} axes"),
            ));
        };
        if !(2.0 * widest < b - a) {
            return Err(Error::parameter_error(
                "periodic",
                format!(
                    "axis {k} is {} wide, which must exceed twice the largest radius between \
                     classes ({widest})",
                    b - a
                ),
            ));
        }
        wrap[k] = true;
    }
    Ok(wrap)
}

/// Wei's priority groups: the sparser classes first, one radius one group.
fn groups(m: &RMatrix) -> Vec<u64> {
    let n = m.classes();
    let mut by_radius: Vec<usize> = (0..n).collect();
    by_radius.sort_by(|&a, &b| m.get(b, b).total_cmp(&m.get(a, a)).then(a.cmp(&b)));
    let mut group = vec![0u64; n];
    for w in 1..n {
        let (prev, this) = (by_radius[w - 1], by_radius[w]);
        group[this] = group[prev] + u64::from(m.get(this, this) != m.get(prev, prev));
    }
    group
}

/// The classes' shares of the candidates, summing to 1.
fn class_weights(dim: usize, opts: &Scatter) -> Result<Vec<f64>> {
    let m = &opts.matrix;
    let n = m.classes();
    let w: Vec<f64> = match &opts.weights {
        Some(w) if w.len() != n => {
            return Err(Error::parameter_error(
                "weights",
                format!("need one a class ({n}), got {}", w.len()),
            ));
        }
        Some(w) => w.clone(),
        None => (0..n)
            .map(|c| libm::pow(m.get(c, c), -(dim as f64)))
            .collect(),
    };
    let total: f64 = w.iter().sum();
    if w.iter().any(|&x| !(x.is_finite() && x >= 0.0)) || !(total > 0.0) {
        return Err(Error::parameter_error(
            "weights",
            format!("must be finite, >= 0 and not all 0, got {w:?}"),
        ));
    }
    Ok(w.iter().map(|x| x / total).collect())
}
