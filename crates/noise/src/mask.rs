//! A mask: every pixel's rank, an exact permutation, and its quantised forms.

use crate::dither::Thresholds;
use crate::error::{NoiseError, Result};
use crate::shape::Shape;

/// A mask: every pixel's rank, a permutation of `0..n`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mask {
    shape: Shape,
    ranks: Vec<u32>,
}

impl Mask {
    /// A mask from ranks that are a permutation of `0..shape.pixels()`.
    ///
    /// # Errors
    /// [`NoiseError::Mismatch`] when the ranks are not such a permutation.
    pub fn from_ranks(shape: Shape, ranks: Vec<u32>) -> Result<Self> {
        let n = shape.pixels();
        let mut seen = vec![false; n];
        let bad = |detail: String| NoiseError::Mismatch {
            what: "mask",
            detail,
        };
        if ranks.len() != n {
            return Err(bad(format!("{} ranks for {shape} pixels", ranks.len())));
        }
        for &r in &ranks {
            let slot = seen
                .get_mut(r as usize)
                .ok_or_else(|| bad(format!("rank {r} >= {n}")))?;
            if *slot {
                return Err(bad(format!("rank {r} appears twice")));
            }
            *slot = true;
        }
        Ok(Self { shape, ranks })
    }

    /// The shape.
    #[must_use]
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// Every pixel's rank, x fastest.
    #[must_use]
    pub fn ranks(&self) -> &[u32] {
        &self.ranks
    }

    /// Every pixel's threshold in [0, 1): rank / n.
    #[must_use]
    pub fn unit(&self) -> Vec<f32> {
        let n = self.ranks.len() as f64;
        self.ranks
            .iter()
            .map(|&r| (f64::from(r) / n) as f32)
            .collect()
    }

    /// Ranks quantised to `bits` (1 to 16): floor(rank * 2^bits / n). When n <= 2^bits the
    /// values are still distinct; otherwise each value is taken by n / 2^bits pixels.
    #[must_use]
    pub fn quantised(&self, bits: u32) -> Vec<u16> {
        let n = self.ranks.len() as u64;
        self.ranks
            .iter()
            .map(|&r| ((u64::from(r) << bits) / n) as u16)
            .collect()
    }
}

impl Mask {
    /// The thresholds of a 2D mask for [`dither`](crate::dither), 16 bits each:
    /// floor(rank * 65536 / n), exact ranks for masks of up to 65,536 pixels.
    ///
    /// # Errors
    /// [`NoiseError::Mismatch`] for a mask that is not 2D.
    pub fn thresholds(&self) -> Result<Thresholds> {
        let s = self.shape();
        if s.axes() != 2 {
            return Err(NoiseError::Mismatch {
                what: "mask",
                detail: format!("must be 2D to dither a picture, got {s}"),
            });
        }
        Ok(Thresholds {
            width: s.len(0),
            height: s.len(1),
            values: self.quantised(16),
        })
    }
}
