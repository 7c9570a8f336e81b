//! SVG for 2D sets: one circle a sample, ready for a pen plotter or a vector editor.

use crate::error::{Error, Result};
use crate::params::Params;
use crate::pointset::PointSet;
use std::io::Write;

/// Writes a 2D `set` as SVG: one `<circle>` per sample, in sample order, of radius
/// `dot_scale` times the sample's own radius ([`Params::radius_at`]: the field's, or the
/// uniform radius), which each circle also carries in `data-r`. 0.5 gives each sample's disk;
/// disks of half the minimum distance never overlap. The bounds of `params` map to a canvas
/// 1000 units on its longer side, y up as in the data (row 0 of a density picture on top),
/// black circles on a white rectangle: ready for a pen plotter or a vector editor.
///
/// # Errors
/// [`Error::DimensionMismatch`] for a set that is not 2D, [`Error::Parameter`]
/// (`dot_scale`) for a scale that is not finite and positive; the writer's errors as
/// [`Error::Parse`].
pub fn write_svg(set: &PointSet, params: &Params, dot_scale: f64, w: &mut dyn Write) -> Result<()> {
    if set.dim != 2 {
        return Err(Error::DimensionMismatch {
            what: "an SVG set",
            expected: 2,
            got: set.dim,
        });
    }
    if !(dot_scale.is_finite() && dot_scale > 0.0) {
        return Err(Error::parameter_error(
            "dot_scale",
            format!("must be a finite number > 0, got {dot_scale}"),
        ));
    }
    let b = params.bounds();
    if b.len() != 2 {
        return Err(Error::DimensionMismatch {
            what: "bounds",
            expected: 2,
            got: b.len(),
        });
    }
    let (ex, ey) = (b[0].1 - b[0].0, b[1].1 - b[1].0);
    let scale = 1000.0 / ex.max(ey);
    let (width, height) = (ex * scale, ey * scale);
    let io = |e: std::io::Error| Error::Parse(format!("cannot write the SVG: {e}"));
    let mut out = std::io::BufWriter::new(w);
    writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.3}\" height=\"{height:.3}\" \
         viewBox=\"0 0 {width:.3} {height:.3}\">"
    )
    .map_err(io)?;
    writeln!(
        out,
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g fill=\"black\">"
    )
    .map_err(io)?;
    for p in set.iter() {
        let r = params.radius_at(p).unwrap_or(params.radius);
        writeln!(
            out,
            "<circle cx=\"{:.4}\" cy=\"{:.4}\" r=\"{:.4}\" data-r=\"{r:e}\"/>",
            (p[0] - b[0].0) * scale,
            (b[1].1 - p[1]) * scale,
            r * dot_scale * scale
        )
        .map_err(io)?;
    }
    writeln!(out, "</g>\n</svg>").map_err(io)?;
    out.flush().map_err(io)?;
    Ok(())
}
