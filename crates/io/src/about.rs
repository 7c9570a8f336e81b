//! What a point file says of the run that made it: the radius, the bounds, the shape, the
//! seed and the periodic axes. CSV holds them on a `#` line under the header (`#
//! poisson-lab radius=0.01 bounds=0:1,0:1 shape=box seed=1 periodic=none`), which every CSV
//! reader that skips `#` lines passes over, and which leaves the header first for those
//! that key on it (`skiprows=1`); JSON holds them as keys beside `points`. `.npy` has no
//! room for them.

use poisson_core::{Error, Result};

/// The prefix of the CSV line that holds a [`Provenance`].
pub const CSV_PROVENANCE: &str = "# poisson-lab ";

/// The run a set came from, as far as it decides the domain the set is measured in. Each
/// part is `None` when the run had none to say (a radius field has no one radius).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Provenance {
    /// The radius, or one radius per axis.
    pub radius: Option<Vec<f64>>,
    /// The domain's bounds, `(min, max)` per axis.
    pub bounds: Option<Vec<(f64, f64)>>,
    /// The shape's name: `box`, `ball` or `polygon`.
    pub shape: Option<String>,
    /// The polygon's file as it was given, for shape `polygon`.
    pub polygon: Option<String>,
    /// The seed.
    pub seed: Option<u64>,
    /// The periodic axes (empty: none).
    pub periodic: Option<Vec<usize>>,
}

fn list(v: &[f64]) -> String {
    v.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
}

impl Provenance {
    /// The CSV line (without its newline): `# poisson-lab key=value ...`, in a fixed order,
    /// each number in the shortest form that reads back to the same `f64`.
    #[must_use]
    pub fn csv_line(&self) -> String {
        let mut parts = Vec::new();
        if let Some(r) = &self.radius {
            parts.push(format!("radius={}", list(r)));
        }
        if let Some(b) = &self.bounds {
            let b: Vec<String> = b.iter().map(|(lo, hi)| format!("{lo}:{hi}")).collect();
            parts.push(format!("bounds={}", b.join(",")));
        }
        if let Some(s) = &self.shape {
            parts.push(format!("shape={s}"));
        }
        if let Some(p) = self
            .polygon
            .as_ref()
            .filter(|p| !p.contains(char::is_whitespace))
        {
            parts.push(format!("polygon={p}"));
        }
        if let Some(s) = self.seed {
            parts.push(format!("seed={s}"));
        }
        if let Some(p) = &self.periodic {
            let axes: Vec<String> = p.iter().map(usize::to_string).collect();
            let axes = if axes.is_empty() {
                "none".into()
            } else {
                axes.join(",")
            };
            parts.push(format!("periodic={axes}"));
        }
        format!("{CSV_PROVENANCE}{}", parts.join(" "))
    }

    /// The JSON keys (each followed by a comma), to go before `"points"`.
    #[must_use]
    pub fn json_keys(&self) -> String {
        let mut out = String::new();
        if let Some(r) = &self.radius {
            let r: Vec<String> = r.iter().map(|x| format!("{x:?}")).collect();
            if r.len() == 1 {
                out += &format!("\"radius\":{},", r[0]);
            } else {
                out += &format!("\"radius\":[{}],", r.join(","));
            }
        }
        if let Some(b) = &self.bounds {
            let b: Vec<String> = b
                .iter()
                .map(|(lo, hi)| format!("[{lo:?},{hi:?}]"))
                .collect();
            out += &format!("\"bounds\":[{}],", b.join(","));
        }
        if let Some(s) = &self.shape {
            out += &format!("\"shape\":{},", serde_json::Value::from(s.as_str()));
        }
        if let Some(p) = &self.polygon {
            out += &format!("\"polygon\":{},", serde_json::Value::from(p.as_str()));
        }
        if let Some(s) = self.seed {
            out += &format!("\"seed\":{s},");
        }
        if let Some(p) = &self.periodic {
            let axes: Vec<String> = p.iter().map(usize::to_string).collect();
            out += &format!("\"periodic\":[{}],", axes.join(","));
        }
        out
    }

    /// Reads the line [`csv_line`](Self::csv_line) writes; `None` for any other line.
    ///
    /// # Errors
    /// [`Error::Parse`] for a provenance line whose values do not read back.
    pub fn from_csv_line(line: &str) -> Result<Option<Self>> {
        let Some(rest) = line.trim().strip_prefix(CSV_PROVENANCE.trim_end()) else {
            return Ok(None);
        };
        let bad = |key: &str, v: &str| Error::Parse(format!("CSV's provenance line: {key}={v}"));
        let num = |key: &str, v: &str| v.trim().parse::<f64>().map_err(|_| bad(key, v));
        let mut out = Self::default();
        for part in rest.split_whitespace() {
            let Some((key, v)) = part.split_once('=') else {
                continue;
            };
            match key {
                "radius" => {
                    let r: Result<Vec<f64>> = v.split(',').map(|x| num(key, x)).collect();
                    out.radius = Some(r?);
                }
                "bounds" => {
                    let mut b = Vec::new();
                    for axis in v.split(',') {
                        let (lo, hi) = axis.split_once(':').ok_or_else(|| bad(key, v))?;
                        b.push((num(key, lo)?, num(key, hi)?));
                    }
                    out.bounds = Some(b);
                }
                "shape" => out.shape = Some(v.to_string()),
                "polygon" => out.polygon = Some(v.to_string()),
                "seed" => out.seed = Some(v.parse().map_err(|_| bad(key, v))?),
                "periodic" if v == "none" => out.periodic = Some(Vec::new()),
                "periodic" => {
                    let axes: core::result::Result<Vec<usize>, _> =
                        v.split(',').map(str::parse).collect();
                    out.periodic = Some(axes.map_err(|_| bad(key, v))?);
                }
                _ => {}
            }
        }
        Ok(Some(out))
    }

    /// Reads the keys [`json_keys`](Self::json_keys) writes from a JSON object; `None` when
    /// it holds none of them.
    #[must_use]
    pub fn from_json(v: &serde_json::Value) -> Option<Self> {
        let o = v.as_object()?;
        let f = |x: &serde_json::Value| x.as_f64();
        let radius = o.get("radius").and_then(|r| match r {
            serde_json::Value::Array(a) => a.iter().map(f).collect(),
            r => f(r).map(|x| vec![x]),
        });
        let bounds = o.get("bounds").and_then(|b| {
            b.as_array()?
                .iter()
                .map(|axis| {
                    let a = axis.as_array()?;
                    Some((f(a.first()?)?, f(a.get(1)?)?))
                })
                .collect()
        });
        let text = |k: &str| o.get(k).and_then(|s| s.as_str()).map(str::to_string);
        let periodic = o.get("periodic").and_then(|p| {
            p.as_array()?
                .iter()
                .map(|x| x.as_u64().and_then(|a| usize::try_from(a).ok()))
                .collect()
        });
        let out = Self {
            radius,
            bounds,
            shape: text("shape"),
            polygon: text("polygon"),
            seed: o.get("seed").and_then(serde_json::Value::as_u64),
            periodic,
        };
        (out != Self::default()).then_some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn about() -> Provenance {
        Provenance {
            radius: Some(vec![0.1 + 0.2]),
            bounds: Some(vec![(-1.5, 1.0 / 3.0), (0.0, 1e9)]),
            shape: Some("polygon".into()),
            polygon: Some("assets/polygons/outline.geojson".into()),
            seed: Some(u64::MAX),
            periodic: Some(vec![0, 1]),
        }
    }

    #[test]
    fn a_provenance_reads_back_exactly_from_csv_and_json() {
        let a = about();
        assert_eq!(
            Provenance::from_csv_line(&a.csv_line()).unwrap(),
            Some(a.clone())
        );
        let json = format!("{{{}\"points\":[]}}", a.json_keys());
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(Provenance::from_json(&v), Some(a));
        let axes = Provenance {
            radius: Some(vec![0.01, 0.04]),
            periodic: Some(vec![]),
            ..Provenance::default()
        };
        assert_eq!(
            axes.csv_line(),
            "# poisson-lab radius=0.01,0.04 periodic=none"
        );
        assert_eq!(
            Provenance::from_csv_line(&axes.csv_line()).unwrap(),
            Some(axes)
        );
    }

    #[test]
    fn other_lines_are_not_a_provenance_and_bad_values_are_named() {
        assert_eq!(Provenance::from_csv_line("# a comment").unwrap(), None);
        assert_eq!(Provenance::from_csv_line("x0,x1").unwrap(), None);
        let e = Provenance::from_csv_line("# poisson-lab radius=abc").unwrap_err();
        assert!(e.to_string().contains("radius=abc"), "{e}");
        let v: serde_json::Value = serde_json::from_str("{\"dim\":2,\"points\":[]}").unwrap();
        assert_eq!(Provenance::from_json(&v), None);
    }
}
