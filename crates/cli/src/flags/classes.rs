//! Several classes at once: `--classes R0,R1,... [--class-rule uniform|geometric|optimal|
//! FILE.csv] [--class-density IMG,...] [--class-count N0,N1,...]`, declared and converted.

use super::density::picture_file;
use super::names::{INITIAL, message};
use anyhow::{Result, anyhow};
use clap::Args;
use poisson_core::classes::{ClassRule, Classes, Cross, RMatrix};
use poisson_core::field::{Density, DensitySource, RadiusMap};
use std::sync::Arc;

/// The multi-class flags, shared by the commands that sample.
#[derive(Debug, Clone, Args)]
pub struct ClassArgs {
    /// Several classes at once (Wei's multi-class blue noise): each class's own radius,
    /// comma-separated; every pair of samples keeps the radius of its two classes. In place
    /// of --radius, --count and --density; the output gains a `class` column.
    #[arg(long, value_name = "R0,R1,...")]
    pub classes: Option<String>,
    /// The radii between classes: uniform (all at the union's radius), geometric (the mean
    /// of the two), optimal (Wei's: each class blue, and each prefix of the classes from the
    /// sparsest), or a CSV file of the whole symmetric matrix (its diagonal the radii of
    /// --classes).
    #[arg(long, default_value = "optimal", requires = "classes")]
    pub class_rule: String,
    /// A density per class, comma-separated: a picture (dark is dense), `gradient[:AXIS]`, or
    /// `-` for none; a class's radii are scaled from --class-density-min (black) to 1 (white).
    #[arg(
        long,
        value_name = "IMG,...",
        requires = "classes",
        allow_hyphen_values = true
    )]
    pub class_density: Option<String>,
    /// The scale of a class's radii where its density picture is black, in (0, 1].
    #[arg(long, default_value_t = 0.5, requires = "class_density")]
    pub class_density_min: f64,
    /// Exactly this many samples of each class, comma-separated: the radii are searched
    /// (their ratios and the rule kept), those of --classes being the first guess.
    #[arg(long, value_name = "N0,N1,...", requires = "classes")]
    pub class_count: Option<String>,
    /// A locally stable set of one class: a sample's existence depends only on the input
    /// within a few radii of it, so an edit of --density, --polygon or --bounds changes the
    /// set only near the edit. Takes --radius, --density and --count; slower than the
    /// default algorithm, and exact.
    #[arg(long, conflicts_with_all = ["classes", "algorithm", "progressive"])]
    pub stable: bool,
}

impl ClassArgs {
    /// The classes these flags ask for in `dim` dimensions, `None` without --classes.
    ///
    /// # Errors
    /// Bad lists, a bad rule or matrix file, a count or density list of another length,
    /// each naming its flag.
    pub fn classes(&self, dim: usize) -> Result<Option<Classes>> {
        let Some(list) = &self.classes else {
            return Ok(None);
        };
        let radii = numbers("--classes", list)?;
        let cross = match ClassRule::ALL.iter().find(|(n, _)| *n == self.class_rule) {
            Some((_, rule)) => Cross::Rule(*rule),
            None => Cross::Matrix(matrix_file(&self.class_rule)?),
        };
        let mut classes = Classes::new(radii, cross).map_err(|e| anyhow!(message(&e)))?;
        if let Some(counts) = &self.class_count {
            let counts = numbers("--class-count", counts)?
                .into_iter()
                .map(|n| {
                    if n >= 1.0 && n.fract() == 0.0 && n < 1e12 {
                        Ok(n as usize)
                    } else {
                        Err(anyhow!(
                            "--class-count: each count must be a whole number >= 1, got {n}"
                        ))
                    }
                })
                .collect::<Result<Vec<_>>>()?;
            classes = classes
                .with_counts(counts)
                .map_err(|e| anyhow!(message(&e)))?;
        }
        if let Some(spec) = &self.class_density {
            let s = self.class_density_min;
            if !(s > 0.0 && s <= 1.0) {
                return Err(anyhow!("--class-density-min must be in (0, 1], got {s}"));
            }
            let densities = spec
                .split(',')
                .map(|one| density(one.trim(), dim, s))
                .collect::<Result<Vec<_>>>()?;
            classes = classes
                .with_densities(densities)
                .map_err(|e| anyhow!(message(&e)))?;
        }
        Ok(Some(classes))
    }
}

/// Comma-separated numbers for `flag`.
fn numbers(flag: &str, list: &str) -> Result<Vec<f64>> {
    list.split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| anyhow!("{flag}: {x:?} is not a number (in {list:?})"))
        })
        .collect()
}

/// One class's density: `-` none, `gradient[:AXIS]`, or a picture.
fn density(spec: &str, dim: usize, s_min: f64) -> Result<Option<Density>> {
    let map = RadiusMap::new(s_min, 1.0);
    if spec == "-" || spec.is_empty() {
        return Ok(None);
    }
    let source = if let Some(rest) = spec.strip_prefix("gradient") {
        let axis = match rest.strip_prefix(':') {
            None if rest.is_empty() => 0,
            Some(a) => a
                .parse::<usize>()
                .ok()
                .filter(|&a| a < dim)
                .ok_or_else(|| {
                    anyhow!("--class-density {spec:?}: the gradient axis must be below --dim {dim}")
                })?,
            None => return Err(anyhow!("--class-density {spec:?}: write gradient[:AXIS]")),
        };
        DensitySource::Gradient { axis }
    } else {
        if dim != 2 {
            return Err(anyhow!(
                "--class-density {spec:?}: a picture sets a density in 2D only, got --dim {dim}"
            ));
        }
        DensitySource::Image(Arc::new(picture_file("--class-density", spec)?))
    };
    Ok(Some(Density { source, map }))
}

/// The matrix of `--class-rule FILE.csv`: one row a line, entries separated by commas or
/// white space; blank lines and `#` comments skipped.
fn matrix_file(path: &str) -> Result<RMatrix> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        anyhow!(
            "--class-rule {path:?}: not uniform, geometric or optimal, and not a readable \
             matrix file: {e}"
        )
    })?;
    let mut rows = Vec::new();
    for (no, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let row = line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .map(|f| {
                f.parse::<f64>().map_err(|_| {
                    anyhow!(
                        "--class-rule {path:?}: line {}: {f:?} is not a number",
                        no + 1
                    )
                })
            })
            .collect::<Result<Vec<f64>>>()?;
        rows.push(row);
    }
    RMatrix::from_rows(&rows).map_err(|e| {
        let msg = e.to_string();
        anyhow!(
            "--class-rule {path:?}: {}",
            msg.trim_start_matches("classes")
                .trim_start_matches([':', ' '])
        )
    })
}

/// The points of `--initial FILE` with `--classes`: the file's class column (CSV, JSON, or a
/// `.npy` whose last column it is) gives each point's class.
///
/// # Errors
/// An unreadable file, or one without a class column, naming `--initial`.
pub fn read_placed(file: &str) -> Result<poisson_core::classes::Placed> {
    let bytes = std::fs::read(file).map_err(|e| anyhow!("{INITIAL} {file:?}: cannot read: {e}"))?;
    let format = poisson_io::Format::from_path(file);
    let (set, class) =
        poisson_io::read_classed(&bytes, format).map_err(|e| anyhow!("{INITIAL} {file:?}: {e}"))?;
    let (set, class) = match class {
        Some(c) => (set, c),
        None => poisson_io::split_class_column(&set).map_err(|e| {
            anyhow!("{INITIAL} {file:?}: with --classes each point needs its class: {e}")
        })?,
    };
    Ok(poisson_core::classes::Placed { set, class })
}
