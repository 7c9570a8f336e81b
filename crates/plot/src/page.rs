//! SVG for pen plotters: dots on a page in millimetres, in layers, drawn as a circle of the
//! pen, a short stroke or a zero-length path, in the order given (a tour's order saves pen-up
//! travel). One `<g>` a layer, with an `inkscape:label` (vpype and Inkscape read each
//! top-level group as a layer).

use std::io::Write;

/// A page: its size and the margin kept blank on each side, in millimetres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Page {
    /// Width, mm.
    pub width: f64,
    /// Height, mm.
    pub height: f64,
    /// Margin on each side, mm.
    pub margin: f64,
}

/// The named page sizes (ISO 216 A and B series, ANSI), portrait, in mm.
pub const PAGES: &[(&str, f64, f64)] = &[
    ("a0", 841.0, 1189.0),
    ("a1", 594.0, 841.0),
    ("a2", 420.0, 594.0),
    ("a3", 297.0, 420.0),
    ("a4", 210.0, 297.0),
    ("a5", 148.0, 210.0),
    ("a6", 105.0, 148.0),
    ("b4", 250.0, 353.0),
    ("b5", 176.0, 250.0),
    ("letter", 215.9, 279.4),
    ("legal", 215.9, 355.6),
    ("tabloid", 279.4, 431.8),
];

impl Page {
    /// A page by name (`a4`, `letter`, ... of [`PAGES`], with `-landscape` or `l` appended
    /// for landscape: `a4-landscape`, `a4l`) or size (`WxHmm`, `210x297mm`, also `cm` and
    /// `in`), with `margin` mm on each side.
    ///
    /// # Errors
    /// [`PageError`] naming `page` for an unknown name or a bad size, `margin` for a margin
    /// that is negative, not finite, or leaves no room on the page.
    pub fn parse(spec: &str, margin: f64) -> Result<Self, PageError> {
        let page = |message: String| PageError {
            parameter: "page",
            message,
        };
        let margin_error = |message: String| PageError {
            parameter: "margin",
            message,
        };
        let lower = spec.trim().to_ascii_lowercase();
        let (name, landscape) = match lower.strip_suffix("-landscape").or_else(|| {
            lower
                .strip_suffix('l')
                .filter(|n| PAGES.iter().any(|p| p.0 == *n))
        }) {
            Some(n) => (n.to_string(), true),
            None => (lower.clone(), false),
        };
        let (w, h) = match PAGES.iter().find(|p| p.0 == name) {
            Some(&(_, w, h)) => (w, h),
            None => size(&lower).ok_or_else(|| {
                let names: Vec<&str> = PAGES.iter().map(|p| p.0).collect();
                page(format!(
                    "page must be one of {} (-landscape for landscape) or WxHmm (WxHcm, \
                     WxHin), got {spec:?}",
                    names.join(", ")
                ))
            })?,
        };
        let (width, height) = if landscape { (h, w) } else { (w, h) };
        if !(margin.is_finite() && margin >= 0.0) {
            return Err(margin_error(format!(
                "margin must be a finite number of mm >= 0, got {margin}"
            )));
        }
        if 2.0 * margin >= width.min(height) {
            return Err(margin_error(format!(
                "margin of {margin} mm leaves no room on a page of {width} x {height} mm \
                 (at most {} mm)",
                width.min(height) / 2.0
            )));
        }
        Ok(Self {
            width,
            height,
            margin,
        })
    }
}

/// A page or margin that cannot be: the parameter and what is wrong (the message starts
/// with the parameter's name).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PageError {
    /// `page` or `margin`.
    pub parameter: &'static str,
    /// What is wrong, beginning with the parameter's name.
    pub message: String,
}

impl std::fmt::Display for PageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for PageError {}

/// `WxH` with a unit (`mm`, `cm`, `in`), positive and finite, in mm.
fn size(spec: &str) -> Option<(f64, f64)> {
    let (num, unit) = [("mm", 1.0), ("cm", 10.0), ("in", 25.4)]
        .iter()
        .find_map(|&(u, f)| spec.strip_suffix(u).map(|n| (n, f)))?;
    let (w, h) = num.split_once('x')?;
    let (w, h) = (w.trim().parse::<f64>().ok()?, h.trim().parse::<f64>().ok()?);
    (w.is_finite() && h.is_finite() && w > 0.0 && h > 0.0).then_some((w * unit, h * unit))
}

/// How a dot is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DotStyle {
    /// A circle of the dot's radius, stroked by the pen (a dot no wider than the pen is a
    /// point).
    #[default]
    Circle,
    /// A horizontal stroke as long as the dot is wide.
    Line,
    /// A zero-length path (a polyline of one point twice): the pen goes down and up.
    Point,
}

/// One dot: centre and radius in the data's units, and its layer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dot {
    /// Centre.
    pub x: f64,
    /// Centre.
    pub y: f64,
    /// Radius (the data's units).
    pub r: f64,
    /// Index into the layer names.
    pub layer: usize,
}

/// What a plot needs besides its dots.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// The page.
    pub page: Page,
    /// The dots' style.
    pub style: DotStyle,
    /// The pen's width, mm.
    pub pen: f64,
    /// The layers' labels, in drawing order; empty layers are left out.
    pub layers: Vec<String>,
}

/// Dots of `circles` (centre and radius, in the data's units) in `layers` bands of equal
/// width over their `keys` (`what` they are: radius, tone), with the bands' labels.
#[must_use]
pub fn banded(
    circles: &[[f64; 3]],
    keys: &[f64],
    layers: usize,
    what: &str,
) -> (Vec<Dot>, Vec<String>) {
    let (lo, hi) = keys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &k| {
            (lo.min(k), hi.max(k))
        });
    let layers = layers.max(1);
    let width = (hi - lo) / layers as f64;
    let band = |r: f64| {
        if width > 0.0 {
            (((r - lo) / width) as usize).min(layers - 1)
        } else {
            0
        }
    };
    let dots = circles
        .iter()
        .zip(keys)
        .map(|(&[x, y, r], &k)| Dot {
            x,
            y,
            r,
            layer: band(k),
        })
        .collect();
    let labels = (0..layers)
        .map(|b| {
            if layers == 1 {
                "dots".to_string()
            } else {
                let (a, z) = (lo + width * b as f64, lo + width * (b + 1) as f64);
                format!("{} {what} {a:.4}-{z:.4}", b + 1)
            }
        })
        .collect();
    (dots, labels)
}

/// The millimetres of the data's `bounds` (x, then y) fitted, centred and with y up, in the
/// page's margins: `(scale, x offset, y offset)` with `page_x = off_x + scale (x - x0)` and
/// `page_y = off_y - scale (y - y0)`.
#[must_use]
pub fn fit(page: &Page, bounds: [(f64, f64); 2]) -> (f64, f64, f64) {
    let [(x0, x1), (y0, y1)] = bounds;
    let (ex, ey) = (
        (x1 - x0).max(f64::MIN_POSITIVE),
        (y1 - y0).max(f64::MIN_POSITIVE),
    );
    let (room_w, room_h) = (
        page.width - 2.0 * page.margin,
        page.height - 2.0 * page.margin,
    );
    let scale = (room_w / ex).min(room_h / ey);
    let off_x = page.margin + (room_w - scale * ex) / 2.0;
    let off_y = page.margin + (room_h - scale * ey) / 2.0 + scale * ey;
    (scale, off_x, off_y)
}

/// Writes the dots on the page, one group a layer, each layer's dots in the order given.
///
/// # Errors
/// [`std::io::ErrorKind::InvalidInput`] naming `pen` for a width that is not finite and
/// positive, `layer` for a dot whose layer has no label; the writer's errors.
pub fn write_plot(
    dots: &[Dot],
    bounds: [(f64, f64); 2],
    plot: &Plot,
    w: &mut dyn Write,
) -> std::io::Result<()> {
    let invalid = |m: String| std::io::Error::new(std::io::ErrorKind::InvalidInput, m);
    if !(plot.pen.is_finite() && plot.pen > 0.0) {
        return Err(invalid(format!(
            "pen must be a finite width > 0 mm, got {}",
            plot.pen
        )));
    }
    if let Some(d) = dots.iter().find(|d| d.layer >= plot.layers.len()) {
        return Err(invalid(format!(
            "layer {} has no label (there are {})",
            d.layer,
            plot.layers.len()
        )));
    }
    let (scale, ox, oy) = fit(&plot.page, bounds);
    let (x0, y0) = (bounds[0].0, bounds[1].0);
    let mut out = std::io::BufWriter::new(w);
    let (pw, ph) = (plot.page.width, plot.page.height);
    writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" \
         xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" \
         width=\"{pw}mm\" height=\"{ph}mm\" viewBox=\"0 0 {pw} {ph}\">"
    )?;
    for (layer, label) in plot.layers.iter().enumerate() {
        if !dots.iter().any(|d| d.layer == layer) {
            continue;
        }
        writeln!(
            out,
            "<g id=\"layer{}\" inkscape:groupmode=\"layer\" inkscape:label=\"{}\" fill=\"none\" \
             stroke=\"black\" stroke-width=\"{}\" stroke-linecap=\"round\">",
            layer + 1,
            escape(label),
            plot.pen
        )?;
        for d in dots.iter().filter(|d| d.layer == layer) {
            let (x, y) = (ox + scale * (d.x - x0), oy - scale * (d.y - y0));
            let r = scale * d.r;
            match plot.style {
                DotStyle::Circle if r > plot.pen / 2.0 => {
                    // The stroke's middle at r - pen / 2, so the ink reaches r.
                    writeln!(
                        out,
                        "<circle cx=\"{x:.3}\" cy=\"{y:.3}\" r=\"{:.3}\"/>",
                        r - plot.pen / 2.0
                    )?;
                }
                DotStyle::Line => {
                    let half = (r - plot.pen / 2.0).max(0.0);
                    writeln!(
                        out,
                        "<path d=\"M{:.3},{y:.3}h{:.3}\"/>",
                        x - half,
                        2.0 * half
                    )?;
                }
                // A zero-length polyline: vpype keeps it (it drops a zero-length path), and a
                // round cap draws it as a dot.
                _ => writeln!(out, "<polyline points=\"{x:.3},{y:.3} {x:.3},{y:.3}\"/>")?,
            }
        }
        writeln!(out, "</g>")?;
    }
    writeln!(out, "</svg>")?;
    out.flush()
}

/// `s` with XML's five special characters escaped.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pages_parse_by_name_size_and_orientation() {
        assert_eq!(
            Page::parse("A4", 10.0).unwrap(),
            Page {
                width: 210.0,
                height: 297.0,
                margin: 10.0
            }
        );
        let l = Page::parse("a3-landscape", 0.0).unwrap();
        assert_eq!((l.width, l.height), (420.0, 297.0));
        assert_eq!(Page::parse("a4l", 5.0).unwrap().width, 297.0);
        let c = Page::parse("20x15cm", 1.0).unwrap();
        assert_eq!((c.width, c.height), (200.0, 150.0));
        assert!((Page::parse("8.5x11in", 1.0).unwrap().width - 215.9).abs() < 1e-9);
        for bad in ["b7", "x", "0x10mm", "10x-1mm", "10x10"] {
            assert!(
                Page::parse(bad, 1.0)
                    .unwrap_err()
                    .message
                    .starts_with("page"),
                "{bad}"
            );
        }
        assert!(
            Page::parse("a4", 105.0)
                .unwrap_err()
                .message
                .starts_with("margin")
        );
        assert!(
            Page::parse("a4", -1.0)
                .unwrap_err()
                .message
                .starts_with("margin")
        );
        assert!(
            Page::parse("a4", f64::NAN)
                .unwrap_err()
                .message
                .starts_with("margin")
        );
    }

    #[test]
    fn the_set_is_fitted_centred_in_the_margins_with_y_up() {
        let page = Page::parse("a4", 10.0).unwrap();
        // A square set on a portrait page: 190 mm wide, centred vertically.
        let (s, ox, oy) = fit(&page, [(0.0, 1.0), (0.0, 1.0)]);
        assert_eq!((s, ox), (190.0, 10.0));
        assert!((oy - (10.0 + 43.5 + 190.0)).abs() < 1e-12, "{oy}");
        let dots = [
            Dot {
                x: 0.0,
                y: 0.0,
                r: 0.01,
                layer: 0,
            },
            Dot {
                x: 1.0,
                y: 1.0,
                r: 0.0001,
                layer: 1,
            },
        ];
        let plot = Plot {
            page,
            style: DotStyle::Circle,
            pen: 0.5,
            layers: vec!["dark".into(), "light & airy".into(), "empty".into()],
        };
        let mut out = Vec::new();
        write_plot(&dots, [(0.0, 1.0), (0.0, 1.0)], &plot, &mut out).unwrap();
        let svg = String::from_utf8(out).unwrap();
        assert!(
            svg.contains("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""),
            "{svg}"
        );
        assert!(
            svg.contains("<circle cx=\"10.000\" cy=\"243.500\" r=\"1.650\"/>"),
            "{svg}"
        );
        // A dot narrower than the pen is a point; the empty layer is left out.
        assert!(
            svg.contains("<polyline points=\"200.000,53.500 200.000,53.500\"/>"),
            "{svg}"
        );
        assert!(svg.contains("inkscape:label=\"light &amp; airy\""), "{svg}");
        assert!(!svg.contains("empty"), "{svg}");
        let bad = Plot {
            pen: 0.0,
            ..plot.clone()
        };
        assert!(write_plot(&dots, [(0.0, 1.0), (0.0, 1.0)], &bad, &mut Vec::new()).is_err());
        let lines = Plot {
            style: DotStyle::Line,
            ..plot
        };
        let mut out = Vec::new();
        write_plot(&dots, [(0.0, 1.0), (0.0, 1.0)], &lines, &mut out).unwrap();
        assert!(
            String::from_utf8(out)
                .unwrap()
                .contains("<path d=\"M8.350,243.500h3.300\"/>")
        );
    }
}
