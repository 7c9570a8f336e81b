//! Small labelled charts rasterised on the CPU: scatter and line series on linear or
//! logarithmic axes, tick labels, a title and a legend. Text uses the Ubuntu Light face that
//! egui ships (`epaint_default_fonts`), so no system font is needed.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use image::{Rgb, RgbImage};

/// Colours for series, in order.
pub const PALETTE: [[u8; 3]; 8] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [148, 103, 189],
    [255, 127, 14],
    [23, 190, 207],
    [140, 86, 75],
    [127, 127, 127],
];

/// The grey of series drawn apart ([`Chart::add_apart`]).
pub const APART: [u8; 3] = [150, 150, 150];

/// How an axis maps values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Linear.
    Linear,
    /// Base-10 logarithmic (non-positive values are left out).
    Log,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// Points joined by lines, in the order given.
    Line,
    /// Points only.
    Dots,
    /// Points joined by lines, with a dot on each.
    LineDots,
    /// A dashed line (for fits and references).
    Dashed,
}

/// One data series.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// RGB colour.
    pub color: [u8; 3],
    /// How it is drawn.
    pub mark: Mark,
    /// A note beside each point (a k, an iteration count), in the points' order; empty for
    /// none.
    pub notes: Vec<String>,
}

/// A chart: axes, series and labels.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title above the plot area.
    pub title: String,
    /// X-axis label.
    pub x_label: String,
    /// Y-axis label.
    pub y_label: String,
    /// X scale.
    pub x_scale: Scale,
    /// Y scale.
    pub y_scale: Scale,
    /// The series.
    pub series: Vec<Series>,
}

struct Axis {
    scale: Scale,
    lo: f64,
    hi: f64,
}

impl Axis {
    fn fit(scale: Scale, values: impl Iterator<Item = f64>) -> Self {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values {
            let t = match scale {
                Scale::Linear => v,
                Scale::Log if v > 0.0 => v.log10(),
                Scale::Log => continue,
            };
            if t.is_finite() {
                lo = lo.min(t);
                hi = hi.max(t);
            }
        }
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        if hi - lo < 1e-12 {
            let pad = if lo.abs() > 0.0 { lo.abs() * 0.1 } else { 0.5 };
            (lo, hi) = (lo - pad, hi + pad);
        }
        match scale {
            Scale::Log => {
                let pad = 0.06 * (hi - lo).max(0.5);
                Self {
                    scale,
                    lo: lo - pad,
                    hi: hi + pad,
                }
            }
            Scale::Linear => {
                let pad = 0.06 * (hi - lo);
                Self {
                    scale,
                    lo: lo - pad,
                    hi: hi + pad,
                }
            }
        }
    }

    /// Position in 0..1, or None for values the axis cannot show.
    fn unit(&self, v: f64) -> Option<f64> {
        let t = match self.scale {
            Scale::Linear => v,
            Scale::Log if v > 0.0 => v.log10(),
            Scale::Log => return None,
        };
        t.is_finite().then(|| (t - self.lo) / (self.hi - self.lo))
    }

    /// Tick values and labels.
    fn ticks(&self) -> Vec<(f64, String)> {
        match self.scale {
            Scale::Log => {
                let (a, b) = (self.lo.floor() as i32, self.hi.ceil() as i32);
                let span = self.hi - self.lo;
                let mantissas: &[f64] = if span < 2.5 { &[1.0, 2.0, 5.0] } else { &[1.0] };
                let step = ((b - a) / 7 + 1).max(1);
                let mut out = Vec::new();
                for e in (a..=b).step_by(step as usize) {
                    for &m in mantissas {
                        let v = m * 10f64.powi(e);
                        let t = v.log10();
                        if t >= self.lo && t <= self.hi {
                            out.push((v, format!("{m}e{e}")));
                        }
                    }
                }
                out
            }
            Scale::Linear => {
                let span = self.hi - self.lo;
                let raw = span / 5.0;
                let mag = 10f64.powf(raw.log10().floor());
                let step = [1.0, 2.0, 5.0, 10.0]
                    .iter()
                    .map(|m| m * mag)
                    .find(|s| *s >= raw)
                    .unwrap_or(10.0 * mag);
                let mut v = (self.lo / step).ceil() * step;
                let mut out = Vec::new();
                while v <= self.hi + 1e-12 * span {
                    let digits = (-(step.log10().floor()) as i32).max(0) as usize;
                    out.push((v, format!("{v:.digits$}")));
                    v += step;
                }
                out
            }
        }
    }
}

/// The chart face, parsed once (Ubuntu Light, as egui ships it).
fn font() -> Option<&'static FontRef<'static>> {
    static FONT: std::sync::OnceLock<Option<FontRef<'static>>> = std::sync::OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(epaint_default_fonts::UBUNTU_LIGHT).ok())
        .as_ref()
}

/// Draws text with its top-left corner at (x, y); returns its width in pixels.
fn text(img: &mut RgbImage, x: f64, y: f64, size: f32, s: &str, color: [u8; 3]) -> f64 {
    let Some(font) = font() else {
        return 0.0;
    };
    let scaled = font.as_scaled(PxScale::from(size));
    let mut caret = x as f32;
    let base = y as f32 + scaled.ascent();
    for ch in s.chars() {
        let id = scaled.glyph_id(ch);
        let glyph = id.with_scale_and_position(size, ab_glyph::point(caret, base));
        caret += scaled.h_advance(id);
        if let Some(outline) = font.outline_glyph(glyph) {
            let bb = outline.px_bounds();
            outline.draw(|gx, gy, cov| {
                let px = bb.min.x as i64 + i64::from(gx);
                let py = bb.min.y as i64 + i64::from(gy);
                blend(img, px, py, color, f64::from(cov));
            });
        }
    }
    f64::from(caret) - x
}

fn text_width(size: f32, s: &str) -> f64 {
    let Some(font) = font() else {
        return 0.0;
    };
    let scaled = font.as_scaled(PxScale::from(size));
    s.chars()
        .map(|c| f64::from(scaled.h_advance(scaled.glyph_id(c))))
        .sum()
}

fn blend(img: &mut RgbImage, x: i64, y: i64, c: [u8; 3], a: f64) {
    if x < 0 || y < 0 || x >= i64::from(img.width()) || y >= i64::from(img.height()) {
        return;
    }
    let p = img.get_pixel_mut(x as u32, y as u32);
    let a = a.clamp(0.0, 1.0);
    for i in 0..3 {
        p.0[i] = (f64::from(p.0[i]) * (1.0 - a) + f64::from(c[i]) * a).round() as u8;
    }
}

fn line(img: &mut RgbImage, a: (f64, f64), b: (f64, f64), c: [u8; 3], width: f64, dash: bool) {
    let len = (b.0 - a.0).hypot(b.1 - a.1);
    let steps = (len * 2.0).ceil().max(1.0) as usize;
    let half = width * 0.5;
    for s in 0..=steps {
        let t = s as f64 / steps as f64;
        if dash && ((t * len / 6.0) as usize).is_multiple_of(2) {
            continue;
        }
        let (x, y) = (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
        let r = half.ceil() as i64 + 1;
        for dy in -r..=r {
            for dx in -r..=r {
                let (px, py) = (x.floor() as i64 + dx, y.floor() as i64 + dy);
                let d = (px as f64 + 0.5 - x).hypot(py as f64 + 0.5 - y);
                let cov = (half + 0.5 - d).clamp(0.0, 1.0);
                if cov > 0.0 {
                    let p = img.get_pixel(
                        px.clamp(0, i64::from(img.width()) - 1) as u32,
                        py.clamp(0, i64::from(img.height()) - 1) as u32,
                    );
                    // Only darken toward the colour: overlapping steps do not stack.
                    let target = blend_value(p.0, c, cov);
                    if target != p.0 {
                        blend(img, px, py, c, cov);
                    }
                }
            }
        }
    }
}

fn blend_value(p: [u8; 3], c: [u8; 3], a: f64) -> [u8; 3] {
    core::array::from_fn(|i| (f64::from(p[i]) * (1.0 - a) + f64::from(c[i]) * a).round() as u8)
}

fn dot(img: &mut RgbImage, x: f64, y: f64, radius: f64, c: [u8; 3]) {
    let r = radius.ceil() as i64 + 1;
    for dy in -r..=r {
        for dx in -r..=r {
            let (px, py) = (x.floor() as i64 + dx, y.floor() as i64 + dy);
            let d = (px as f64 + 0.5 - x).hypot(py as f64 + 0.5 - y);
            blend(img, px, py, c, radius + 0.5 - d);
        }
    }
}

impl Chart {
    /// A chart with no series yet.
    #[must_use]
    pub fn new(title: &str, x_label: &str, y_label: &str, x_scale: Scale, y_scale: Scale) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_scale,
            y_scale,
            series: Vec::new(),
        }
    }

    /// Adds a series in the next palette colour.
    pub fn add(&mut self, label: impl Into<String>, points: Vec<(f64, f64)>, mark: Mark) {
        let color = PALETTE[self.series.len() % PALETTE.len()];
        self.series.push(Series {
            label: label.into(),
            points,
            color,
            mark,
            notes: Vec::new(),
        });
    }

    /// Adds a series with a note beside each point (`notes[i]` beside `points[i]`).
    pub fn add_noted(
        &mut self,
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        notes: Vec<String>,
        mark: Mark,
    ) {
        self.add(label, points, mark);
        if let Some(s) = self.series.last_mut() {
            s.notes = notes;
        }
    }

    /// Adds a series in grey dots, apart from the others (runs that tell nothing of the
    /// trade-off, such as a growth that stopped after a few samples), each noted.
    pub fn add_apart(
        &mut self,
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        notes: Vec<String>,
    ) {
        self.series.push(Series {
            label: label.into(),
            points,
            color: APART,
            mark: Mark::Dots,
            notes,
        });
    }

    /// Draws the chart into the rectangle `(x, y, w, h)` of `img`.
    pub fn draw(&self, img: &mut RgbImage, rect: (u32, u32, u32, u32)) {
        let (x0, y0, w, h) = (
            f64::from(rect.0),
            f64::from(rect.1),
            f64::from(rect.2),
            f64::from(rect.3),
        );
        let all = || self.series.iter().flat_map(|s| s.points.iter());
        let xa = Axis::fit(self.x_scale, all().map(|p| p.0));
        let ya = Axis::fit(self.y_scale, all().map(|p| p.1));
        // The legend sits right of the plot area, so it never hides data.
        let legend_w = self
            .series
            .iter()
            .map(|s| text_width(12.0, &s.label))
            .fold(0.0, f64::max)
            + 40.0;
        let (left, right, top, bottom) = (
            x0 + 70.0,
            x0 + w - 16.0 - legend_w,
            y0 + 52.0,
            y0 + h - 46.0,
        );
        let grey = [225, 225, 225];
        let ink = [40, 40, 40];
        text(img, left, y0 + 8.0, 17.0, &self.title, ink);
        let px = |v: f64| xa.unit(v).map(|u| left + u * (right - left));
        let py = |v: f64| ya.unit(v).map(|u| bottom - u * (bottom - top));
        for (v, label) in xa.ticks() {
            if let Some(x) = px(v) {
                line(img, (x, top), (x, bottom), grey, 1.0, false);
                let tw = text_width(12.0, &label);
                text(img, x - tw / 2.0, bottom + 4.0, 12.0, &label, ink);
            }
        }
        for (v, label) in ya.ticks() {
            if let Some(y) = py(v) {
                line(img, (left, y), (right, y), grey, 1.0, false);
                let tw = text_width(12.0, &label);
                text(img, left - tw - 6.0, y - 7.0, 12.0, &label, ink);
            }
        }
        line(img, (left, bottom), (right, bottom), ink, 1.5, false);
        line(img, (left, top), (left, bottom), ink, 1.5, false);
        let tw = text_width(13.0, &self.x_label);
        text(
            img,
            (left + right) / 2.0 - tw / 2.0,
            bottom + 22.0,
            13.0,
            &self.x_label,
            ink,
        );
        text(img, x0 + 8.0, y0 + 30.0, 13.0, &self.y_label, ink);
        for s in &self.series {
            // Notes first, so that no line or dot is hidden under them.
            for (&(x, y), note) in s.points.iter().zip(&s.notes) {
                if let (Some(x), Some(y)) = (px(x), py(y)) {
                    text(img, x + 5.0, y - 15.0, 11.0, note, s.color);
                }
            }
        }
        for s in &self.series {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter_map(|&(x, y)| Some((px(x)?, py(y)?)))
                .collect();
            if matches!(s.mark, Mark::Line | Mark::LineDots | Mark::Dashed) {
                for w in pts.windows(2) {
                    line(img, w[0], w[1], s.color, 2.0, s.mark == Mark::Dashed);
                }
            }
            if matches!(s.mark, Mark::Dots | Mark::LineDots) {
                for &(x, y) in &pts {
                    dot(img, x, y, 3.0, s.color);
                }
            }
        }
        // Legend, right of the plot, one line per series.
        let (lx, mut ly) = (right + 14.0, top);
        for s in &self.series {
            if s.mark == Mark::Dots {
                dot(img, lx + 10.0, ly + 7.0, 3.0, s.color);
            } else {
                line(
                    img,
                    (lx, ly + 7.0),
                    (lx + 20.0, ly + 7.0),
                    s.color,
                    2.0,
                    s.mark == Mark::Dashed,
                );
            }
            text(img, lx + 26.0, ly, 12.0, &s.label, ink);
            ly += 16.0;
        }
    }

    /// Renders the chart alone at `width` x `height`.
    #[must_use]
    pub fn render(&self, width: u32, height: u32) -> RgbImage {
        let mut img = RgbImage::from_pixel(width, height, Rgb([255, 255, 255]));
        self.draw(&mut img, (0, 0, width, height));
        img
    }
}

/// Lays charts out in a grid of `cols` columns, each `w` x `h`.
#[must_use]
pub fn grid(charts: &[Chart], cols: u32, w: u32, h: u32) -> RgbImage {
    let cols = cols.max(1);
    let rows = (charts.len() as u32).div_ceil(cols).max(1);
    let mut img = RgbImage::from_pixel(cols * w, rows * h, Rgb([255, 255, 255]));
    for (i, c) in charts.iter().enumerate() {
        let (cx, cy) = (i as u32 % cols, i as u32 / cols);
        c.draw(&mut img, (cx * w, cy * h, w, h));
    }
    img
}

/// Least-squares slope and intercept of log10(y) against log10(x) (positive values only).
#[must_use]
pub fn log_log_fit(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (x.log10(), y.log10()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| {
        let slope = sxy / sxx;
        (slope, my - slope * mx)
    })
}

/// A spectrum's radial power against frequency in units of 1/r (`frequencies` in cycles per
/// unit length, multiplied by `radius`), with the white-noise level 1 and the effective
/// Nyquist frequency as dashed references.
#[must_use]
pub fn spectrum_chart(
    frequencies: &[f64],
    radial: &[f64],
    effective_nyquist: f64,
    radius: f64,
    title: &str,
) -> Chart {
    let mut c = Chart::new(
        title,
        "frequency (cycles per r)",
        "radial mean power (white noise = 1)",
        Scale::Linear,
        Scale::Linear,
    );
    let pts: Vec<(f64, f64)> = frequencies
        .iter()
        .zip(radial)
        .map(|(f, p)| (f * radius, *p))
        .collect();
    let first = pts.first().map_or(0.0, |p| p.0);
    let last = pts.last().map_or(1.0, |p| p.0);
    c.add("radial mean power", pts, Mark::Line);
    c.add("white noise", vec![(first, 1.0), (last, 1.0)], Mark::Dashed);
    let nu = effective_nyquist * radius;
    c.add(
        "effective Nyquist",
        vec![(nu, 0.0), (nu, 1.0)],
        Mark::Dashed,
    );
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn notes_and_runs_apart_are_drawn() {
        let pts = vec![(1.0, 1.0), (10.0, 2.0), (100.0, 3.0)];
        let mut plain = Chart::new("t", "x", "y", Scale::Log, Scale::Linear);
        plain.add("a", pts.clone(), Mark::LineDots);
        let mut noted = plain.clone();
        noted.series[0].notes = vec!["k=1".into(), "k=4".into(), "k=30".into()];
        assert_ne!(
            plain.render(400, 300),
            noted.render(400, 300),
            "the notes are drawn"
        );
        let mut apart = plain.clone();
        apart.add_apart(
            "degenerate",
            vec![(2.0, 0.1)],
            vec!["k=1: 38 samples".into()],
        );
        let img = apart.render(400, 300);
        assert!(
            img.pixels().any(|p| p.0 == APART),
            "the run apart is drawn in its grey"
        );
        assert_eq!(apart.series[1].mark, Mark::Dots, "never joined by a line");
    }
}
