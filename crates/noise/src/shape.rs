//! The extent of a mask and its flat indexing.

use crate::error::{NoiseError, Result};

/// The extent of a mask: 1 to 3 axes (x, then y, then depth or time).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    len: [usize; 3],
    axes: usize,
}

impl Shape {
    /// A shape from its axis lengths.
    ///
    /// # Errors
    /// [`NoiseError::Size`] for no axes, more than three or an axis of 0;
    /// [`NoiseError::TooLarge`] beyond [`MAX_PIXELS`](super::MAX_PIXELS).
    pub fn new(len: &[usize]) -> Result<Self> {
        let size = len
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("x");
        if len.is_empty() || len.len() > 3 || len.contains(&0) {
            return Err(NoiseError::Size(if size.is_empty() {
                "no axes".into()
            } else {
                size
            }));
        }
        let pixels: u128 = len.iter().map(|&l| l as u128).product();
        if pixels > super::MAX_PIXELS as u128 {
            return Err(NoiseError::TooLarge {
                size,
                pixels,
                max: super::MAX_PIXELS,
            });
        }
        let mut l = [1; 3];
        l[..len.len()].copy_from_slice(len);
        Ok(Self {
            len: l,
            axes: len.len(),
        })
    }

    /// The number of axes (1 to 3).
    #[must_use]
    pub fn axes(&self) -> usize {
        self.axes
    }

    /// The length of axis `a` (1 past the last axis).
    #[must_use]
    pub fn len(&self, a: usize) -> usize {
        self.len[a]
    }

    /// The axis lengths.
    #[must_use]
    pub fn dims(&self) -> &[usize] {
        &self.len[..self.axes]
    }

    /// The number of pixels.
    #[must_use]
    pub fn pixels(&self) -> usize {
        self.len.iter().product()
    }

    /// The flat index of coordinates (x fastest).
    #[must_use]
    pub fn index(&self, c: [usize; 3]) -> usize {
        c[0] + self.len[0] * (c[1] + self.len[1] * c[2])
    }

    /// The coordinates of a flat index.
    #[must_use]
    pub fn coords(&self, i: usize) -> [usize; 3] {
        let (w, h) = (self.len[0], self.len[1]);
        [i % w, (i / w) % h, i / (w * h)]
    }
}

impl std::fmt::Display for Shape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let parts: Vec<String> = self.dims().iter().map(ToString::to_string).collect();
        f.write_str(&parts.join("x"))
    }
}
