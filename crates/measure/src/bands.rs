//! The measures of a .npy file larger than memory: the file is read once to split its points
//! into bands along the first axis (each with a halo of its neighbours' points near its
//! edges, in spill files beside the input), then each band is measured on its own and the
//! parts add up to the whole. Count, minimum distance, close pairs, rho and the coverage are
//! the in-memory values exactly (the coverage probes are the same sequence, each owned by
//! one band); the 2D covering radius is exact where it is at most the halo (in a box).

use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Write};
use std::path::{Path, PathBuf};

use crate::cover::covering_radius_2d;
use crate::metrics::{count_close_pairs, coverage_counts, min_distance, rho};
use crate::stats::{Stats, check_dim, check_domain, stats};
use poisson_core::{Aabb, Error, Params, Result, Shape, ShapeKind};
use poisson_io::{Format, NpyLayout, npy_layout, npy_value, read_npy_head};

/// Bytes a point costs while its band is measured, besides its coordinates: the grids of the
/// pair and coverage passes and, in 2D, the covering radius's triangulation (measured on
/// a 2D set of 15M points in 21 bands: about 190 bytes a point at the peak).
const OVERHEAD_PER_POINT: u64 = 200;

/// Rows read or written at a time.
const CHUNK_ROWS: usize = 1 << 14;

/// At most this many bands (two spill files each stay open while the file is split).
const MAX_BANDS: usize = 400;

/// The result of [`stats_npy_file`]: the measures, and how the file was walked.
#[derive(Debug, Clone, PartialEq)]
pub struct BandWalk {
    /// The measures, as [`stats`] gives them for the whole set.
    pub stats: Stats,
    /// Bands the file was measured in (1: it was read whole).
    pub bands: usize,
    /// The width of each band's halo (0 when read whole).
    pub halo: f64,
}

/// Measures the .npy file at `path` like [`stats`], in bands along the first axis when
/// the set would not fit `params.resources.memory_budget` (each band then holds about that much),
/// reading the file twice and writing a copy of it in spill files beside it, removed at the
/// end. A set that fits is read whole.
///
/// In bands, the covering radius is measured for a box only (`None` for a ball or polygon,
/// and where it exceeds the halo, which is then shown by `maximal` being `false`); periodic
/// axes, radius fields and per-axis radii are not supported there.
///
/// # Errors
/// An unreadable or malformed file, the errors of [`stats`], and
/// [`Error::Parameter`] naming `periodic`, `density` or `radius` for what bands cannot
/// measure.
pub fn stats_npy_file(path: &Path, params: &Params, probes: usize) -> Result<BandWalk> {
    let file_err = |e: std::io::Error| Error::Parse(format!("{}: {e}", path.display()));
    let mut f = File::open(path).map_err(file_err)?;
    let head = read_npy_head(&mut f).map_err(file_err)?;
    let layout = npy_layout(&head)?;
    let dim = layout.cols;
    let Some((edges, mut halo)) = band_edges(params, layout.rows, dim) else {
        let bytes = std::fs::read(path).map_err(file_err)?;
        let set = poisson_io::read(&bytes, Some(Format::Npy))?;
        return Ok(BandWalk {
            stats: stats(&set, params, probes)?,
            bands: 1,
            halo: 0.0,
        });
    };
    check(params, dim)?;
    if layout.fortran {
        return Err(Error::Parameter {
            name: "file",
            message: format!(
                "{} is column-major (fortran_order): a file larger than the memory budget \
                 must be row-major to be measured in bands",
                path.display()
            ),
        });
    }
    let bands = edges.len() - 1;
    loop {
        let spill = Spill::split(path, &layout, &edges, halo)?;
        let mut parts = Vec::with_capacity(bands);
        for b in 0..bands {
            let (own, left, right) = spill.load(b)?;
            parts.push(measure_band(
                own, &left, &right, dim, params, &edges, b, probes,
            )?);
        }
        let walk = merge_bands(&parts, params, dim, layout.rows, halo);
        match wider_halo(walk.min_distance, halo, &edges) {
            Some(wider) => halo = wider,
            None => {
                return Ok(BandWalk {
                    stats: walk,
                    bands,
                    halo,
                });
            }
        }
    }
}

/// What bands cannot measure.
fn check(params: &Params, dim: usize) -> Result<()> {
    let refuse = |name: &'static str, what: &str| {
        Err(Error::Parameter {
            name,
            message: format!(
                "cannot be measured in bands yet ({what}; a file that needs more than the \
                 memory budget is measured in bands): raise the memory budget to read it whole"
            ),
        })
    };
    check_dim(params, dim)?;
    if !params.periodic_axes().is_empty() {
        return refuse("periodic", "a periodic set");
    }
    if params.density().is_some() {
        return refuse("density", "a set made with a radius field");
    }
    if !params.axis_radii().is_empty() {
        return refuse("radius", "per-axis radii");
    }
    crate::stats::measured_radius(params)?;
    check_domain(params)
}

/// Splits made by this process: each gets its own spill directory, so two walks of one file
/// at once (two threads) do not share one.
static SPLITS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The spill files of one split: per band its own points, and its halo (each point tagged
/// left or right of the band), removed on drop.
struct Spill {
    dir: PathBuf,
    dim: usize,
}

impl Spill {
    fn split(path: &Path, layout: &NpyLayout, edges: &[f64], halo: f64) -> Result<Self> {
        let name = path
            .file_name()
            .map_or_else(|| "points".into(), |n| n.to_string_lossy().into_owned());
        let dir = path.parent().unwrap_or(Path::new(".")).join(format!(
            ".{name}.bands-{}-{}",
            std::process::id(),
            SPLITS.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
        ));
        let shown = dir.display().to_string();
        let io_err = |e: std::io::Error| Error::Parse(format!("{shown}: {e}"));
        std::fs::create_dir_all(&dir).map_err(io_err)?;
        let spill = Spill {
            dir,
            dim: layout.cols,
        };
        let bands = edges.len() - 1;
        let open = |kind: &str, b: usize| -> Result<BufWriter<File>> {
            let f = File::create(spill.file(kind, b)).map_err(io_err)?;
            Ok(BufWriter::with_capacity(1 << 14, f))
        };
        let mut own = (0..bands)
            .map(|b| open("own", b))
            .collect::<Result<Vec<_>>>()?;
        let mut near = (0..bands)
            .map(|b| open("halo", b))
            .collect::<Result<Vec<_>>>()?;
        let file_err = |e: std::io::Error| Error::Parse(format!("{}: {e}", path.display()));
        let mut r = BufReader::with_capacity(1 << 20, File::open(path).map_err(file_err)?);
        let mut skip = vec![0u8; layout.start];
        r.read_exact(&mut skip).map_err(file_err)?;
        let (dim, size) = (layout.cols, layout.size);
        let mut buf = vec![0u8; CHUNK_ROWS * dim * size];
        let mut row = 0usize;
        let mut p = vec![0.0f64; dim];
        let write = |w: &mut BufWriter<File>, tag: Option<f64>, p: &[f64]| {
            if let Some(t) = tag {
                w.write_all(&t.to_le_bytes())?;
            }
            p.iter().try_for_each(|x| w.write_all(&x.to_le_bytes()))
        };
        while row < layout.rows {
            let rows = CHUNK_ROWS.min(layout.rows - row);
            let chunk = &mut buf[..rows * dim * size];
            r.read_exact(chunk).map_err(|e| {
                Error::Parse(format!(
                    ".npy: expected {} data bytes for shape ({}, {dim}): {e}",
                    layout.rows * dim * size,
                    layout.rows
                ))
            })?;
            for (i, v) in chunk.chunks_exact(dim * size).enumerate() {
                for (a, x) in p.iter_mut().enumerate() {
                    *x = npy_value(&v[a * size..(a + 1) * size]);
                    if !x.is_finite() {
                        return Err(Error::Parse(format!(
                            ".npy: row {} holds a non-finite value",
                            row + i
                        )));
                    }
                }
                let b = band_of(edges, p[0]);
                write(&mut own[b], None, &p).map_err(io_err)?;
                if b > 0 && p[0] < edges[b] + halo {
                    write(&mut near[b - 1], Some(1.0), &p).map_err(io_err)?;
                }
                if b + 1 < bands && p[0] >= edges[b + 1] - halo {
                    write(&mut near[b + 1], Some(-1.0), &p).map_err(io_err)?;
                }
            }
            row += rows;
        }
        for w in own.iter_mut().chain(near.iter_mut()) {
            w.flush().map_err(io_err)?;
        }
        Ok(spill)
    }

    fn file(&self, kind: &str, band: usize) -> PathBuf {
        self.dir.join(format!("{kind}-{band}"))
    }

    /// A band's own points, and its halo's points left and right of it.
    fn load(&self, band: usize) -> Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
        let read = |kind: &str| -> Result<Vec<f64>> {
            let path = self.file(kind, band);
            let bytes = std::fs::read(&path)
                .map_err(|e| Error::Parse(format!("{}: {e}", path.display())))?;
            Ok(bytes
                .chunks_exact(8)
                .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
                .collect())
        };
        let own = read("own")?;
        let tagged = read("halo")?;
        let (mut left, mut right) = (Vec::new(), Vec::new());
        for row in tagged.chunks_exact(self.dim + 1) {
            if row[0] < 0.0 { &mut left } else { &mut right }.extend_from_slice(&row[1..]);
        }
        Ok((own, left, right))
    }
}

impl Drop for Spill {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// The band of first coordinate `x`: `edges[b] <= x < edges[b + 1]`, the outer bands open.
#[must_use]
pub fn band_of(edges: &[f64], x: f64) -> usize {
    let bands = edges.len() - 1;
    edges[1..bands].partition_point(|&e| e <= x)
}

/// How [`stats_npy_file`] cuts a set of `rows` points of `dim` coordinates along the first
/// axis for `params` (its memory budget and bounds): the band edges and the first halo, 2r;
/// `None` when the set fits the budget and is read whole (measured by [`stats`]).
#[must_use]
pub fn band_edges(params: &Params, rows: usize, dim: usize) -> Option<(Vec<f64>, f64)> {
    let bytes_per_point = 8 * dim as u64 + OVERHEAD_PER_POINT;
    let need = (rows as u64).saturating_mul(bytes_per_point);
    let budget = params.resources().memory_budget.max(1);
    let wanted = need.div_ceil(budget).max(1);
    if wanted <= 1 || rows < 2 {
        return None;
    }
    let bounds = params.bounds();
    let (lo, hi) = bounds.first().copied().unwrap_or((0.0, 1.0));
    // A count's parameters name no radius: they are refused whole, by `stats`.
    let halo = 2.0 * params.radius()?;
    // Each band at least a halo wide, so a halo holds points of the next band only.
    let most = ((hi - lo) / halo).floor().max(1.0) as usize;
    let bands = usize::try_from(wanted)
        .unwrap_or(usize::MAX)
        .min(MAX_BANDS)
        .min(most);
    let edges = (0..=bands)
        .map(|b| lo + (hi - lo) * b as f64 / bands as f64)
        .collect();
    Some((edges, halo))
}

/// One band's share of the measures ([`measure_band`]); [`merge_bands`] adds them up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandPart {
    /// Pairs closer than r whose left point is in the band.
    pub pairs: u64,
    /// The smallest distance over the band and its right halo.
    pub min_distance: Option<f64>,
    /// Coverage probes in the domain owned by the band.
    pub inside: usize,
    /// Of those, the ones farther than r from every point.
    pub far: usize,
    /// The band slab's covering radius (2D boxes), else `None`.
    pub cover: Option<f64>,
}

/// Measures band `b` of `edges` from its own points and the points of its halo left and
/// right of it (flat, `dim` a point, each in the set's order), as [`stats_npy_file`] does
/// with each band it splits off: the parts of every band, merged by [`merge_bands`], are
/// that function's measures.
///
/// # Errors
/// What bands cannot measure ([`Error::Parameter`] naming `periodic`, `density` or
/// `radius`), and the covering radius's errors.
#[allow(
    clippy::too_many_arguments,
    reason = "a band and its two halos, each named"
)]
pub fn measure_band(
    own: Vec<f64>,
    left: &[f64],
    right: &[f64],
    dim: usize,
    params: &Params,
    edges: &[f64],
    b: usize,
    probes: usize,
) -> Result<BandPart> {
    check(params, dim)?;
    let bounds = params.bounds();
    let r = crate::stats::measured_radius(params)?;
    let mut ahead = own;
    ahead.extend_from_slice(right);
    // A pair is counted in the band of its left point: its own pairs and those reaching
    // right, less the right halo's own (the next band's).
    let pairs = count_close_pairs(&ahead, dim, r, None) - count_close_pairs(right, dim, r, None);
    let min_distance = min_distance(&ahead, dim, None);
    let mut all = ahead;
    all.extend_from_slice(left);
    let owned = |p: &[f64]| band_of(edges, p[0]) == b;
    let (inside, far) = coverage_counts(
        &all,
        dim,
        r,
        &bounds,
        false,
        &|p| params.contains(p),
        &owned,
        probes,
        0x5eed,
    );
    let cover = if dim == 2 && params.shape_kind() == ShapeKind::Box {
        let slab = Aabb::new([edges[b], bounds[1].0], [edges[b + 1], bounds[1].1]);
        Some(covering_radius_2d(&all, &Shape::Box(slab), [false; 2])?)
    } else {
        None
    };
    Ok(BandPart {
        pairs,
        min_distance,
        inside,
        far,
        cover,
    })
}

/// The measures of a set of `count` points of `dim` coordinates from the parts of all its
/// bands ([`measure_band`]) measured with `halo`: what [`stats_npy_file`] reports. Where
/// the minimum distance exceeds the halo (and a band's width), it measures again with a
/// halo of that distance times (1 + 1e-9): see [`wider_halo`].
#[must_use]
pub fn merge_bands(
    parts: &[BandPart],
    params: &Params,
    dim: usize,
    count: usize,
    halo: f64,
) -> Stats {
    // Each part was measured by `measure_band`, which refuses parameters without a radius.
    let r = params.radius().unwrap_or_default();
    let (mut pairs, mut min_d, mut inside, mut far) = (0u64, None::<f64>, 0usize, 0usize);
    let box_2d = dim == 2 && params.shape_kind() == ShapeKind::Box;
    let mut cover = Some(0.0f64);
    for part in parts {
        pairs += part.pairs;
        if let Some(m) = part.min_distance {
            min_d = Some(min_d.map_or(m, |d: f64| d.min(m)));
        }
        inside += part.inside;
        far += part.far;
        if box_2d {
            cover = match (cover, part.cover) {
                (Some(m), Some(c)) => Some(m.max(c)),
                _ => None,
            };
        }
    }
    let u = if inside == 0 {
        0.0
    } else {
        far as f64 / inside as f64
    };
    // The band's covering radius is exact when at most the halo; beyond, only that it is
    // over the halo is known (and so over r: not maximal).
    let maximal = box_2d.then(|| cover.is_some_and(|c| c <= r));
    let covering_radius = cover.filter(|&c| box_2d && c <= halo && c.is_finite());
    Stats {
        count,
        dim,
        min_distance: min_d,
        pairs_closer_than_radius: pairs,
        rho: rho(r, count, params.volume(), dim),
        uncovered_fraction: u,
        uncovered_std_error: if inside == 0 {
            0.0
        } else {
            (u * (1.0 - u) / inside as f64).sqrt()
        },
        probes: inside,
        covering_radius,
        maximal,
        density: None,
    }
}

/// The halo to measure again with, when the merged minimum distance `m` of bands `edges`
/// measured with `halo` exceeds it while under a band's width (every pair closer than the
/// halo was seen; a sparser set needs a wider one, once); `None` when the measures stand.
#[must_use]
pub fn wider_halo(min_distance: Option<f64>, halo: f64, edges: &[f64]) -> Option<f64> {
    let bands = edges.len().saturating_sub(1).max(1);
    let width = (edges[edges.len() - 1] - edges[0]) / bands as f64;
    match min_distance {
        Some(m) if m > halo && m < width => Some(m * (1.0 + 1e-9)),
        _ => None,
    }
}
