//! The samples of a picture's darkness and the dots' Voronoi cells over them.

use poisson_geom::error::{Error, Result};
use poisson_geom::field::Luma;

/// The darkness on a grid of samples over the bounds: each pixel cut into
/// `supersample x supersample`, read bilinearly.
pub(super) struct Samples {
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) supersample: usize,
    /// A sample's width and height.
    pub(super) step: [f64; 2],
    origin: [f64; 2],
    /// Row by row from the top.
    pub(super) darkness: Vec<f32>,
    /// The indices of the samples with darkness > 0.
    pub(super) dark: Vec<u32>,
    pub(super) total: f64,
}

impl Samples {
    pub(super) fn new(
        luma: &Luma,
        bounds: [(f64, f64); 2],
        count: usize,
        gamma: f64,
    ) -> Result<Self> {
        let (w, h) = (luma.width(), luma.height());
        // Samples are counted where the picture is dark: a silhouette on white needs finer
        // ones than a photograph to give each dot as many.
        let dark_pixels = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .filter(|&(x, y)| tone(luma.pixel(x, y), gamma) > 0.0)
            .count()
            .max(1);
        let wanted = (super::SAMPLES_PER_DOT * count) as f64 / dark_pixels as f64;
        let supersample = (wanted.sqrt().ceil() as usize).clamp(1, 16);
        let (width, height) = (w * supersample, h * supersample);
        let [(x0, x1), (y0, y1)] = bounds;
        let step = [(x1 - x0) / width as f64, (y1 - y0) / height as f64];
        let mut darkness = Vec::with_capacity(width * height);
        for j in 0..height {
            let v = 1.0 - (j as f64 + 0.5) / height as f64;
            for i in 0..width {
                let u = (i as f64 + 0.5) / width as f64;
                darkness.push(tone(luma.sample(u, v), gamma) as f32);
            }
        }
        let dark: Vec<u32> = (0..darkness.len() as u32)
            .filter(|&k| darkness[k as usize] > 0.0)
            .collect();
        let total: f64 = darkness.iter().map(|&d| f64::from(d)).sum();
        if dark.is_empty() {
            return Err(Error::parameter_error(
                "image",
                "has no dark pixel: a white picture takes no stipples",
            ));
        }
        Ok(Self {
            width,
            height,
            supersample,
            step,
            origin: [x0, y1],
            darkness,
            dark,
            total,
        })
    }

    /// The dark samples.
    pub(super) fn len(&self) -> usize {
        self.dark.len()
    }

    /// The centre of sample `(i, j)` (row `j` from the top).
    pub(super) fn position(&self, i: usize, j: usize) -> [f64; 2] {
        [
            self.origin[0] + (i as f64 + 0.5) * self.step[0],
            self.origin[1] - (j as f64 + 0.5) * self.step[1],
        ]
    }

    /// The last dark sample in row order.
    pub(super) fn last_dark(&self) -> (usize, usize) {
        let k = *self.dark.last().unwrap_or(&0) as usize;
        (k % self.width, k / self.width)
    }

    /// The darkness `1 - v` at `p` (before `gamma`), read as the samples are.
    pub(super) fn darkness_at(&self, luma: &Luma, bounds: [(f64, f64); 2], p: &[f64]) -> f64 {
        let [(x0, x1), (y0, y1)] = bounds;
        let value = luma.sample((p[0] - x0) / (x1 - x0), (p[1] - y0) / (y1 - y0));
        tone(value, 1.0)
    }
}

/// `(1 - v)^gamma`, in [0, 1].
fn tone(v: f64, gamma: f64) -> f64 {
    let d = (1.0 - v).clamp(0.0, 1.0);
    if gamma == 1.0 || d == 0.0 {
        d
    } else {
        libm::pow(d, gamma)
    }
}

/// Each dot's cell: its darkness, centroid sums and samples.
pub(super) struct Cells {
    mass: Vec<f64>,
    /// The centroid's weights' sum (`d^exponent`).
    pull: Vec<f64>,
    /// Each dot's move toward its heavier neighbours (see [`Diagram::balance`]).
    push: Vec<[f64; 2]>,
    sx: Vec<f64>,
    sy: Vec<f64>,
    n: Vec<u32>,
}

impl Cells {
    /// Standard deviation over mean of the cells' darkness.
    pub(super) fn deviation(&self) -> f64 {
        let n = self.mass.len() as f64;
        let mean = self.mass.iter().sum::<f64>() / n;
        let var = self
            .mass
            .iter()
            .map(|m| (m - mean) * (m - mean))
            .sum::<f64>()
            / n;
        var.sqrt() / mean
    }
}

/// The grid the dots' Voronoi cells are found in, and how the dots move.
pub(super) struct Diagram {
    /// Grid cell side, and cells across and down.
    pub(super) h: f64,
    pub(super) gx: usize,
    pub(super) gy: usize,
    pub(super) lo: [f64; 2],
    hi: [f64; 2],
    /// The darkness a dot is due.
    share: f64,
    sample_area: f64,
    /// The centroids weigh the darkness to this power: 1 for Lloyd's (whose cells then hold
    /// shares that grow as the square root of the darkness), 2 for even shares.
    pub(super) exponent: u32,
    /// The balancing moves' strength (0: none).
    pub(super) balance: f64,
}

impl Diagram {
    pub(super) fn new(samples: &Samples, count: usize, bounds: [(f64, f64); 2]) -> Self {
        let [(x0, x1), (y0, y1)] = bounds;
        let area = (x1 - x0) * (y1 - y0);
        let sample_area = samples.step[0] * samples.step[1];
        let dark_area = samples.len() as f64 * sample_area;
        // About one dot a cell where the picture is dark.
        let h = (dark_area / count as f64).sqrt().max(area.sqrt() * 1e-6);
        let gx = (((x1 - x0) / h).ceil() as usize).clamp(1, 8192);
        let gy = (((y1 - y0) / h).ceil() as usize).clamp(1, 8192);
        Self {
            h: ((x1 - x0) / gx as f64).max((y1 - y0) / gy as f64),
            gx,
            gy,
            lo: [x0, y0],
            hi: [x1, y1],
            share: samples.total / count as f64,
            sample_area,
            exponent: 1,
            balance: 0.0,
        }
    }

    /// The grid cell of `(x, y)`, clamped to the grid.
    pub(super) fn cell(&self, x: f64, y: f64) -> (usize, usize) {
        let c = |v: f64, lo: f64, n: usize| (((v - lo) / self.h).max(0.0) as usize).min(n - 1);
        (c(x, self.lo[0], self.gx), c(y, self.lo[1], self.gy))
    }

    /// The cells of the dots, each dark sample's owner given (`full`, row by row, as
    /// `nearest::Grid::owners` finds them), summed in sample order.
    pub(super) fn assign(&self, samples: &Samples, dots: &[f64], full: &[u32]) -> Cells {
        let count = dots.len() / 2;
        let mut cells = Cells {
            mass: vec![0.0; count],
            pull: vec![0.0; count],
            push: vec![[0.0; 2]; count],
            sx: vec![0.0; count],
            sy: vec![0.0; count],
            n: vec![0; count],
        };
        for &k in &samples.dark {
            let k = k as usize;
            let o = full[k];
            let d = f64::from(samples.darkness[k]);
            let [x, y] = samples.position(k % samples.width, k / samples.width);
            let o = o as usize;
            cells.mass[o] += d;
            let e = if self.exponent == 2 { d * d } else { d };
            cells.pull[o] += e;
            cells.sx[o] += e * x;
            cells.sy[o] += e * y;
            cells.n[o] += 1;
        }
        if self.balance > 0.0 {
            self.balance(samples, dots, full, &mut cells);
        }
        cells
    }

    /// The balancing moves: along every boundary between two cells (adjacent samples of two
    /// owners), each dot moves toward the other by `balance (m_j - m_i) / M` of its cell's
    /// size, spread over its boundary. A light cell's heavier neighbours come nearer and its
    /// lighter ones move off, so the boundary shifts toward the heavier cell and the shares
    /// even out (both moves shift the shared bisector the same way).
    fn balance(&self, samples: &Samples, dots: &[f64], full: &[u32], cells: &mut Cells) {
        let count = cells.mass.len();
        let mut sum = vec![[0.0f64; 2]; count];
        let mut edges = vec![0u32; count];
        let mut edge = |a: u32, b: u32, sum: &mut Vec<[f64; 2]>| {
            if a == b || a == u32::MAX || b == u32::MAX {
                return;
            }
            let (a, b) = (a as usize, b as usize);
            let (dx, dy) = (dots[2 * b] - dots[2 * a], dots[2 * b + 1] - dots[2 * a + 1]);
            let len = (dx * dx + dy * dy).sqrt();
            if len == 0.0 {
                return;
            }
            let t = (cells.mass[b] - cells.mass[a]) / self.share / len;
            sum[a][0] += t * dx;
            sum[a][1] += t * dy;
            sum[b][0] -= t * dx;
            sum[b][1] -= t * dy;
            edges[a] += 1;
            edges[b] += 1;
        };
        let w = samples.width;
        for j in 0..samples.height {
            for i in 0..w {
                let a = full[j * w + i];
                if i + 1 < w {
                    edge(a, full[j * w + i + 1], &mut sum);
                }
                if j + 1 < samples.height {
                    edge(a, full[(j + 1) * w + i], &mut sum);
                }
            }
        }
        for i in 0..count {
            if edges[i] > 0 {
                let size = (f64::from(cells.n[i]) * self.sample_area).sqrt();
                let k = self.balance * size / f64::from(edges[i]);
                cells.push[i] = [k * sum[i][0], k * sum[i][1]];
            }
        }
    }

    /// Each dot to its cell's centroid (under `d^exponent`), plus its balancing move, kept
    /// in the bounds.
    pub(super) fn step(&self, cells: &Cells, dots: &mut [f64]) {
        for (i, p) in dots.chunks_exact_mut(2).enumerate() {
            if cells.pull[i] > 0.0 {
                let x = cells.sx[i] / cells.pull[i] + cells.push[i][0];
                let y = cells.sy[i] / cells.pull[i] + cells.push[i][1];
                p[0] = x.clamp(self.lo[0], self.hi[0]);
                p[1] = y.clamp(self.lo[1], self.hi[1]);
            }
        }
    }
}
