//! CSV point files: a header line `x0,x1,...`, then one point a line (commas, semicolons
//! or white space between values; `#` starts a comment line, and `# poisson-lab ...` is the
//! run's [`Provenance`]).

use super::Provenance;
use poisson_core::PointSet;
use poisson_core::{Error, Result};

/// Reads a CSV point set, and its provenance line if it has one.
pub(super) fn read(bytes: &[u8]) -> Result<(PointSet, Option<Provenance>)> {
    let text =
        core::str::from_utf8(bytes).map_err(|e| Error::Parse(format!("CSV is not UTF-8: {e}")))?;
    let mut dim = 0usize;
    let mut coords = Vec::new();
    let mut about = None;
    for (no, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.starts_with('#') && about.is_none() {
            about = Provenance::from_csv_line(line)?;
        }
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .collect();
        let values: core::result::Result<Vec<f64>, _> =
            fields.iter().map(|f| f.parse::<f64>()).collect();
        let Ok(values) = values else {
            if dim == 0 && coords.is_empty() {
                // A header line.
                continue;
            }
            return Err(Error::Parse(format!(
                "CSV line {}: expected numbers, got {line:?}",
                no + 1
            )));
        };
        if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
            return Err(Error::Parse(format!(
                "CSV line {}: coordinates must be finite, got {bad}",
                no + 1
            )));
        }
        if dim == 0 {
            dim = values.len();
        } else if values.len() != dim {
            return Err(Error::Parse(format!(
                "CSV line {}: expected {dim} values, got {}",
                no + 1,
                values.len()
            )));
        }
        coords.extend(values);
    }
    if dim == 0 {
        return Err(Error::Parse("CSV file has no points".into()));
    }
    Ok((PointSet::new(dim, coords)?, about))
}
