//! JSON point files: `{"dim": D, "points": [[..], ..]}` (with the run's [`Provenance`] as
//! keys beside them) or a bare array of points.

use super::Provenance;
use poisson_core::PointSet;
use poisson_core::{Error, Result};

/// Reads a JSON point set, and its provenance keys if it has any.
pub(super) fn read(bytes: &[u8]) -> Result<(PointSet, Option<Provenance>)> {
    let v: serde_json::Value =
        serde_json::from_slice(bytes).map_err(|e| Error::Parse(format!("JSON: {e}")))?;
    let points = match &v {
        serde_json::Value::Array(_) => &v,
        serde_json::Value::Object(o) => o
            .get("points")
            .ok_or_else(|| Error::Parse("JSON: missing field \"points\"".into()))?,
        _ => return Err(Error::Parse("JSON: expected an object or an array".into())),
    };
    let rows = points
        .as_array()
        .ok_or_else(|| Error::Parse("JSON: \"points\" must be an array".into()))?;
    let mut dim = 0;
    let mut coords = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let row = row
            .as_array()
            .ok_or_else(|| Error::Parse(format!("JSON: points[{i}] must be an array")))?;
        if dim == 0 {
            dim = row.len();
        }
        if row.len() != dim || dim == 0 {
            return Err(Error::Parse(format!(
                "JSON: points[{i}] has {} values, expected {dim}",
                row.len()
            )));
        }
        for x in row {
            let x = x
                .as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| Error::Parse(format!("JSON: points[{i}] holds a non-number")))?;
            coords.push(x);
        }
    }
    if let Some(d) = v.get("dim").and_then(serde_json::Value::as_u64)
        && dim != 0
        && d as usize != dim
    {
        return Err(Error::Parse(format!(
            "JSON: \"dim\" is {d} but points have {dim} values"
        )));
    }
    if dim == 0 {
        return Err(Error::Parse("JSON file has no points".into()));
    }
    Ok((PointSet::new(dim, coords)?, Provenance::from_json(&v)))
}
