//! GeoJSON polygons through the georust project's parser: a Polygon or MultiPolygon, bare,
//! in a Feature or in a FeatureCollection.

use poisson_core::{Error, Polygon, Result};

/// Reads GeoJSON text: a Polygon or MultiPolygon geometry, a Feature holding one, or a
/// FeatureCollection of them (every polygon of every feature).
///
/// # Errors
/// [`Error::Parameter`] (`polygon`): malformed JSON or GeoJSON, another geometry type, and
/// [`Polygon::new`]'s.
pub fn read_geojson(text: &str) -> Result<Polygon> {
    use geojson::{GeoJson, Geometry, GeometryValue};
    let bad = |m: String| Error::parameter_error("polygon", m);
    let gj: GeoJson = text
        .parse()
        .map_err(|e| bad(format!("is not valid GeoJSON: {e}")))?;
    let mut geoms: Vec<Geometry> = Vec::new();
    match gj {
        GeoJson::Geometry(g) => geoms.push(g),
        GeoJson::Feature(f) => geoms.extend(f.geometry),
        GeoJson::FeatureCollection(c) => {
            geoms.extend(c.features.into_iter().filter_map(|f| f.geometry));
        }
    }
    let ring = |r: &Vec<geojson::Position>| -> Result<Vec<[f64; 2]>> {
        r.iter()
            .map(|p| match p.as_slice() {
                [x, y, ..] => Ok([*x, *y]),
                _ => Err(bad("has a position with fewer than two coordinates".into())),
            })
            .collect()
    };
    let mut parts = Vec::new();
    for g in &geoms {
        match &g.value {
            GeometryValue::Polygon { coordinates } => {
                parts.push(coordinates.iter().map(ring).collect::<Result<_>>()?);
            }
            GeometryValue::MultiPolygon { coordinates } => {
                for poly in coordinates {
                    parts.push(poly.iter().map(ring).collect::<Result<_>>()?);
                }
            }
            other => {
                return Err(bad(format!(
                    "holds a {}; only Polygon and MultiPolygon are areas",
                    other.type_name()
                )));
            }
        }
    }
    Polygon::new(parts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn malformed_geojson_is_named_and_parts_are_kept() {
        for text in [
            "",
            "{",
            r#"{"type":"Point","coordinates":[0,0]}"#,
            r#"{"type":"Polygon","coordinates":[[[0,0],[1,0]]]}"#,
            r#"{"type":"FeatureCollection","features":[]}"#,
        ] {
            let e = read_geojson(text).unwrap_err();
            assert_eq!(e.parameter(), Some("polygon"), "{text}: {e}");
        }
        let ok = read_geojson(
            r#"{"type":"Feature","properties":{},"geometry":{"type":"MultiPolygon","coordinates":[[[[0,0],[1,0],[1,1],[0,0]]],[[[2,0],[3,0],[3,1],[2,0]]]]}}"#,
        )
        .expect("two parts");
        assert_eq!(ok.parts().len(), 2);
        assert_eq!(ok.interior_points().len(), 2);
    }
}
