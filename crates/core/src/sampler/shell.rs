//! Candidate generation: shell offsets drawn ahead in batches, and random directions.

use poisson_geom::rng::Rng;

/// Up to this dimension shell offsets come from rejection in the cube, drawn ahead in a
/// buffer (acceptance 0.29 in 4D, 0.16 in 5D); above it from a direction and the inverse CDF.
pub(super) const MAX_SHELL_DIM: usize = 4;
/// Draws per refill of the shell buffer.
const SHELL_BATCH: usize = 64;
/// Candidates tested together against a parent's gathered neighbours.
pub(super) const GROUP: usize = 8;

/// Shell offsets (d <= [`MAX_SHELL_DIM`]) drawn ahead in batches of [`SHELL_BATCH`] draws.
///
/// The offsets come from their own generator (seeded by the first draw of the main one), so
/// the stream of offsets a run sees does not depend on when the buffer is refilled.
pub(super) struct ShellBuffer<const N: usize> {
    /// `buf[pos..len]` are drawn and not yet used.
    buf: Vec<[f64; N]>,
    pos: usize,
    len: usize,
    rng: Rng,
    /// The inner radius of the shell, r.
    r: f64,
}

impl<const N: usize> ShellBuffer<N> {
    /// An empty buffer for the shell r..2r, drawing from `rng`.
    pub(super) fn new(r: f64, rng: Rng) -> Self {
        Self {
            buf: Vec::new(),
            pos: 0,
            len: 0,
            rng,
            r,
        }
    }

    /// An offset uniform over the volume of the shell r <= |v| < 2r: from the buffer up to
    /// [`MAX_SHELL_DIM`], else from a direction and radius drawn from `rng`.
    pub(super) fn offset(&mut self, rng: &mut Rng) -> [f64; N] {
        if N <= MAX_SHELL_DIM {
            return self.next();
        }
        // Radius by the inverse CDF of the shell's volume: F(t) = (t^N - r^N) / ((2r)^N - r^N).
        let d = direction::<N>(rng);
        let u = rng.next_f64();
        let n = N as f64;
        let t = self.r * libm::pow(1.0 + u * (libm::pow(2.0, n) - 1.0), 1.0 / n);
        d.map(|x| x * t)
    }

    /// The next offset.
    #[inline]
    pub(super) fn next(&mut self) -> [f64; N] {
        if self.pos == self.len {
            self.refill();
        }
        let v = self.buf[self.pos];
        self.pos += 1;
        v
    }

    /// The next `m` (at most [`GROUP`]) offsets, without using them up: [`Self::consume`]
    /// says how many were used.
    #[inline]
    pub(super) fn peek(&mut self, m: usize) -> &[[f64; N]] {
        if self.len - self.pos < m {
            self.refill();
        }
        &self.buf[self.pos..self.pos + m]
    }

    /// Marks `n` peeked offsets as used.
    #[inline]
    pub(super) fn consume(&mut self, n: usize) {
        self.pos += n;
    }

    /// Refills the buffer: `SHELL_BATCH` draws from the cube [-2r, 2r)^d, of which those in
    /// the shell are kept in draw order (3 pi / 16 of them in 2D, about 59%; 0.29 in 4D). Each
    /// coordinate takes 32 bits of a 64-bit draw (the offset is resolved to 4r / 2^32, far
    /// below anything the distance test sees). The loop has no data-dependent branch: a
    /// rejection test per draw is a coin flip that the CPU would mispredict 4 times in 10.
    /// Offsets not yet used move to the front.
    #[cold]
    fn refill(&mut self) {
        let r = self.r;
        let (lo2, hi2) = (r * r, 4.0 * r * r);
        let scale = 4.0 * r / 4_294_967_296.0;
        if self.buf.len() < SHELL_BATCH + GROUP {
            self.buf = vec![[0.0; N]; SHELL_BATCH + GROUP];
        }
        self.buf.copy_within(self.pos..self.len, 0);
        let mut n = self.len - self.pos;
        for _ in 0..SHELL_BATCH {
            let mut words = [0u64; MAX_SHELL_DIM.div_ceil(2)];
            for w in &mut words[..N.div_ceil(2)] {
                *w = self.rng.next_u64();
            }
            let v: [f64; N] = core::array::from_fn(|i| {
                let half = (words[i / 2] >> (32 * (i % 2))) as u32;
                f64::from(half) * scale - 2.0 * r
            });
            let n2: f64 = v.iter().map(|x| x * x).sum();
            self.buf[n] = v;
            n += usize::from((n2 >= lo2) & (n2 < hi2));
        }
        self.pos = 0;
        self.len = n;
    }
}

/// A uniform random unit vector: rejection from the cube up to 4D, Gaussian beyond.
pub(super) fn direction<const N: usize>(rng: &mut Rng) -> [f64; N] {
    loop {
        let v: [f64; N] = if N <= 4 {
            core::array::from_fn(|_| 2.0 * rng.next_f64() - 1.0)
        } else {
            core::array::from_fn(|_| rng.normal())
        };
        let n2: f64 = v.iter().map(|x| x * x).sum();
        if (N > 4 || n2 <= 1.0) && n2 > 1e-12 {
            let inv = 1.0 / n2.sqrt();
            return v.map(|x| x * inv);
        }
    }
}
