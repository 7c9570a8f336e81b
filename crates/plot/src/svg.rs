//! SVG circles for 2D sets: one `<circle>` a sample, ready for a pen plotter or a vector
//! editor.

use std::io::Write;

/// Writes `circles` (centre x, y and radius, in the data's units) as SVG, in their order: each
/// drawn at `dot_scale` times its radius, which it also carries in `data-r`. `bounds` (x, then
/// y) map to a canvas 1000 units on its longer side, y up as in the data, black circles on a
/// white rectangle. 0.5 gives each sample's disk of half the minimum distance, and such disks
/// never overlap.
///
/// # Errors
/// [`std::io::ErrorKind::InvalidInput`] naming `dot_scale` for a scale that is not finite and
/// positive, and the writer's errors.
pub fn write_circles(
    circles: impl IntoIterator<Item = [f64; 3]>,
    bounds: [(f64, f64); 2],
    dot_scale: f64,
    w: &mut dyn Write,
) -> std::io::Result<()> {
    let canvas = Canvas::new(bounds, dot_scale)?;
    let mut out = std::io::BufWriter::new(w);
    canvas.open(&mut out)?;
    writeln!(out, "<g fill=\"black\">")?;
    for c in circles {
        canvas.circle(&mut out, c)?;
    }
    writeln!(out, "</g>\n</svg>")?;
    out.flush()
}

/// A colour a class, cycling (Tableau's ten, which stay apart for most colour vision).
pub const CLASS_COLOURS: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// Writes a multi-class set's `circles` as [`write_circles`] does, one group a class
/// (`<g id="class{i}" fill=...>`, colours from [`CLASS_COLOURS`]), each class's circles in
/// their order; `class[k]` is circle `k`'s class, below `classes`.
///
/// # Errors
/// [`std::io::ErrorKind::InvalidInput`] naming `dot_scale` (not finite and > 0) or `class`
/// (not one a circle, or one past `classes`), and the writer's errors.
pub fn write_class_circles(
    circles: &[[f64; 3]],
    class: &[u32],
    classes: usize,
    bounds: [(f64, f64); 2],
    dot_scale: f64,
    w: &mut dyn Write,
) -> std::io::Result<()> {
    let canvas = Canvas::new(bounds, dot_scale)?;
    if class.len() != circles.len() || class.iter().any(|&c| c as usize >= classes) {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "class: need one class below {classes} a circle ({}), got {}",
                circles.len(),
                class.len()
            ),
        ));
    }
    let mut out = std::io::BufWriter::new(w);
    canvas.open(&mut out)?;
    for c in 0..classes {
        let colour = CLASS_COLOURS[c % CLASS_COLOURS.len()];
        writeln!(out, "<g id=\"class{c}\" fill=\"{colour}\">")?;
        for (&circle, _) in circles.iter().zip(class).filter(|(_, k)| **k as usize == c) {
            canvas.circle(&mut out, circle)?;
        }
        writeln!(out, "</g>")?;
    }
    writeln!(out, "</svg>")?;
    out.flush()
}

/// The canvas both writers draw on: `bounds` (x, then y) mapped to 1000 units on the longer
/// side, y up, circles at `dot_scale` times their radius.
struct Canvas {
    x0: f64,
    y1: f64,
    scale: f64,
    width: f64,
    height: f64,
    dot_scale: f64,
}

impl Canvas {
    /// The canvas of `bounds`; `dot_scale` must be finite and > 0.
    fn new(bounds: [(f64, f64); 2], dot_scale: f64) -> std::io::Result<Self> {
        if !(dot_scale.is_finite() && dot_scale > 0.0) {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                format!("dot_scale must be a finite number > 0, got {dot_scale}"),
            ));
        }
        let [(x0, x1), (y0, y1)] = bounds;
        let (ex, ey) = (x1 - x0, y1 - y0);
        let scale = 1000.0 / ex.max(ey);
        Ok(Self {
            x0,
            y1,
            scale,
            width: ex * scale,
            height: ey * scale,
            dot_scale,
        })
    }

    /// The `<svg>` element and the white background.
    fn open(&self, out: &mut impl Write) -> std::io::Result<()> {
        let (width, height) = (self.width, self.height);
        writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.3}\" height=\"{height:.3}\" \
             viewBox=\"0 0 {width:.3} {height:.3}\">"
        )?;
        writeln!(out, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>")
    }

    /// One circle, which carries its radius in `data-r`.
    fn circle(&self, out: &mut impl Write, [x, y, r]: [f64; 3]) -> std::io::Result<()> {
        writeln!(
            out,
            "<circle cx=\"{:.4}\" cy=\"{:.4}\" r=\"{:.4}\" data-r=\"{r:e}\"/>",
            (x - self.x0) * self.scale,
            (self.y1 - y) * self.scale,
            r * self.dot_scale * self.scale
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circles_map_to_the_canvas_with_y_up() {
        let mut out = Vec::new();
        let circles = [[0.25, 0.75, 0.1], [1.0, 0.0, 0.2]];
        write_circles(circles, [(0.0, 1.0), (0.0, 0.5)], 0.5, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(
            text.contains("width=\"1000.000\" height=\"500.000\""),
            "{text}"
        );
        // y up: 0.75 is 250 units above the top of a 0.5-tall box, in canvas units.
        assert!(
            text.contains(
                "<circle cx=\"250.0000\" cy=\"-250.0000\" r=\"50.0000\" data-r=\"1e-1\"/>"
            ),
            "{text}"
        );
        assert!(
            text.contains(
                "<circle cx=\"1000.0000\" cy=\"500.0000\" r=\"100.0000\" data-r=\"2e-1\"/>"
            ),
            "{text}"
        );
        assert_eq!(text.matches("<circle").count(), 2);
    }

    #[test]
    fn a_bad_dot_scale_names_it() {
        for s in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = write_circles([], [(0.0, 1.0); 2], s, &mut Vec::new()).unwrap_err();
            assert_eq!(e.kind(), std::io::ErrorKind::InvalidInput);
            assert!(e.to_string().starts_with("dot_scale"), "{e}");
        }
    }

    #[test]
    fn a_group_a_class() {
        let circles = [[0.1, 0.1, 0.05], [0.5, 0.5, 0.02], [0.9, 0.2, 0.05]];
        let mut buf = Vec::new();
        write_class_circles(&circles, &[0, 1, 0], 2, [(0.0, 1.0); 2], 0.5, &mut buf).unwrap();
        let svg = String::from_utf8(buf).unwrap();
        let class0 = svg.split("<g id=\"class0\"").nth(1).unwrap();
        let class0 = class0.split("</g>").next().unwrap();
        assert_eq!(class0.matches("<circle").count(), 2);
        assert!(svg.contains("<g id=\"class1\" fill=\"#ff7f0e\">"));
        let mut buf = Vec::new();
        assert!(
            write_class_circles(&circles, &[0, 2, 0], 2, [(0.0, 1.0); 2], 0.5, &mut buf).is_err()
        );
    }
}
