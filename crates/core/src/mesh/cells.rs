//! The samples of a surface run, bucketed in a sparse 3D grid.
//!
//! A surface fills a vanishing share of its bounding box's cells, so the cells live in an
//! open-addressing hash table rather than a dense array. The cell side is twice the largest
//! distance a conflict can span, so a query ball meets at most two cells per axis (eight in
//! all). Cell coordinates wrap at 2^21 per axis when packed into a key: two far-apart cells
//! may then share a bucket, which costs distance tests but never correctness, since every
//! conflict is decided by the distance itself.

/// No sample: the end of a cell's list.
const NONE: u32 = u32::MAX;
/// An unused slot of the table.
const EMPTY: u64 = u64::MAX;
const AXIS_MASK: u64 = (1 << 21) - 1;

/// The samples, in the order they were placed, and the grid over them.
#[derive(Debug)]
pub(super) struct Cells {
    origin: [f64; 3],
    /// One over the cell side.
    inv: f64,
    keys: Vec<u64>,
    heads: Vec<u32>,
    used: usize,
    /// The samples.
    pub(super) points: Vec<[f64; 3]>,
    /// Each sample's own radius (a field's value there); empty for one radius.
    pub(super) radii: Vec<f64>,
    /// The next sample of the same cell.
    next: Vec<u32>,
}

impl Cells {
    /// An empty grid of cells of side `side` from `origin`, sized for about `expected` samples.
    pub(super) fn new(origin: [f64; 3], side: f64, expected: usize) -> Self {
        let slots = (expected / 2).max(64).next_power_of_two();
        Self {
            origin,
            inv: 1.0 / side,
            keys: vec![EMPTY; slots],
            heads: vec![NONE; slots],
            used: 0,
            points: Vec::with_capacity(expected),
            radii: Vec::new(),
            next: Vec::with_capacity(expected),
        }
    }

    /// The number of samples.
    pub(super) fn len(&self) -> usize {
        self.points.len()
    }

    /// `p` in cell units.
    #[inline]
    fn coords(&self, p: &[f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|a| (p[a] - self.origin[a]) * self.inv)
    }

    #[inline]
    fn key(c: [i64; 3]) -> u64 {
        (c[0] as u64 & AXIS_MASK)
            | (c[1] as u64 & AXIS_MASK) << 21
            | (c[2] as u64 & AXIS_MASK) << 42
    }

    /// The slot holding `key`, or the empty slot where it would go.
    #[inline]
    fn slot(&self, key: u64) -> usize {
        let mask = self.keys.len() - 1;
        let mut z = key ^ (key >> 29);
        z = z.wrapping_mul(0xBF58_476D_1CE4_E5B9);
        let mut i = (z >> 32) as usize & mask;
        while self.keys[i] != key && self.keys[i] != EMPTY {
            i = (i + 1) & mask;
        }
        i
    }

    /// Adds a sample (with its radius when the run has a field).
    pub(super) fn insert(&mut self, p: [f64; 3], radius: Option<f64>) {
        if 2 * (self.used + 1) > self.keys.len() {
            self.grow();
        }
        let c = self.coords(&p).map(floor);
        let key = Self::key(c);
        let i = self.slot(key);
        if self.keys[i] == EMPTY {
            self.keys[i] = key;
            self.used += 1;
        }
        let id = self.points.len() as u32;
        self.next.push(self.heads[i]);
        self.heads[i] = id;
        self.points.push(p);
        if let Some(r) = radius {
            self.radii.push(r);
        }
    }

    fn grow(&mut self) {
        let slots = self.keys.len() * 2;
        let keys = std::mem::replace(&mut self.keys, vec![EMPTY; slots]);
        let heads = std::mem::replace(&mut self.heads, vec![NONE; slots]);
        for (key, head) in keys.into_iter().zip(heads) {
            if key != EMPTY {
                let i = self.slot(key);
                self.keys[i] = key;
                self.heads[i] = head;
            }
        }
    }

    /// Whether `hit(index, squared distance)` holds for a sample within `reach` of `p`; samples
    /// farther than `reach` may be offered too.
    #[inline]
    pub(super) fn any_near(
        &self,
        p: &[f64; 3],
        reach: f64,
        mut hit: impl FnMut(usize, f64) -> bool,
    ) -> bool {
        let t = self.coords(p);
        // The margin covers the rounding of `coords` (cell coordinates stay below 2^30).
        let w = reach * self.inv + 1e-6;
        let lo = t.map(|x| floor(x - w));
        let hi = t.map(|x| floor(x + w));
        // The dart's own cell first: it holds the likeliest blocker.
        let own = t.map(floor);
        if self.walk(own, p, &mut hit) {
            return true;
        }
        for cz in lo[2]..=hi[2] {
            for cy in lo[1]..=hi[1] {
                for cx in lo[0]..=hi[0] {
                    let c = [cx, cy, cz];
                    if c != own && self.walk(c, p, &mut hit) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Offers `hit` every sample of cell `c`.
    #[inline]
    fn walk(&self, c: [i64; 3], p: &[f64; 3], hit: &mut impl FnMut(usize, f64) -> bool) -> bool {
        let mut s = self.heads[self.slot(Self::key(c))];
        while s != NONE {
            let q = &self.points[s as usize];
            let d = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
            if hit(s as usize, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) {
                return true;
            }
            s = self.next[s as usize];
        }
        false
    }
}

/// `x.floor() as i64` without the library call (no SSE4.1 rounding instruction is assumed):
/// the truncation, one less for negative non-integers. Cell coordinates stay below 2^30.
#[inline]
fn floor(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

#[cfg(test)]
mod tests {
    use super::*;
    use poisson_geom::rng::Rng;

    #[test]
    fn the_grid_finds_every_sample_within_reach() {
        let mut rng = Rng::new(5);
        let mut cells = Cells::new([0.0; 3], 0.2, 4);
        let pts: Vec<[f64; 3]> = (0..3000)
            .map(|_| [rng.next_f64(), rng.next_f64(), rng.next_f64()])
            .collect();
        for p in &pts {
            cells.insert(*p, None);
        }
        for _ in 0..500 {
            let p = [rng.next_f64(), rng.next_f64(), rng.next_f64()];
            let mut found = Vec::new();
            cells.any_near(&p, 0.1, |i, d2| {
                if d2 < 0.01 {
                    found.push(i);
                }
                false
            });
            found.sort_unstable();
            let brute: Vec<usize> = (0..pts.len())
                .filter(|&i| {
                    let q = pts[i];
                    let d = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
                    d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 0.01
                })
                .collect();
            assert_eq!(found, brute);
        }
    }
}
