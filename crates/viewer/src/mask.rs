//! Image masks as sampling domains: dark, opaque pixels are inside.

use crate::error::ViewerError;
use poisson_core::field::REC709;
use poisson_core::{Aabb, Domain};

/// Largest mask side accepted, in pixels.
pub const MAX_MASK_SIDE: u32 = 8192;

/// The masks shipped in `assets/masks/`.
pub const BUILTIN: [(&str, &[u8]); 2] = [
    ("star", include_bytes!("../../../assets/masks/star.png")),
    ("ring", include_bytes!("../../../assets/masks/ring.png")),
];

/// A bitmap over the unit square (row 0 at the top, y up in domain units).
#[derive(Debug, Clone, PartialEq)]
pub struct Mask {
    width: u32,
    height: u32,
    inside: Vec<bool>,
    fraction: f64,
}

impl Mask {
    /// Decodes a PNG (or any format `image` reads).
    ///
    /// # Errors
    /// [`ViewerError::MaskFormat`] and [`ViewerError::MaskImage`] for a file that does not
    /// decode, [`ViewerError::MaskSize`] past [`MAX_MASK_SIDE`], [`ViewerError::MaskEmpty`]
    /// with no inside pixel.
    pub fn decode(bytes: &[u8]) -> Result<Self, ViewerError> {
        let reader = image::ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(ViewerError::MaskFormat)?;
        let (w, h) = reader.into_dimensions().map_err(ViewerError::MaskImage)?;
        if w == 0 || h == 0 || w > MAX_MASK_SIDE || h > MAX_MASK_SIDE {
            return Err(ViewerError::MaskSize {
                max: MAX_MASK_SIDE,
                width: w,
                height: h,
            });
        }
        let img = image::load_from_memory(bytes)
            .map_err(ViewerError::MaskImage)?
            .to_rgba8();
        let inside: Vec<bool> = img
            .pixels()
            .map(|p| {
                // The core's weights in f32, as this threshold always ran (the same f32 values
                // as the literals it had: a test holds that).
                let [r, g, b] = REC709.map(|w| w as f32);
                let l = r * f32::from(p[0]) + g * f32::from(p[1]) + b * f32::from(p[2]);
                p[3] >= 128 && l < 128.0
            })
            .collect();
        let count = inside.iter().filter(|&&b| b).count();
        if count == 0 {
            return Err(ViewerError::MaskEmpty);
        }
        Ok(Self {
            width: w,
            height: h,
            fraction: count as f64 / inside.len() as f64,
            inside,
        })
    }

    /// The built-in mask of that name.
    #[must_use]
    pub fn builtin(name: &str) -> Option<Self> {
        BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .and_then(|(_, b)| Self::decode(b).ok())
    }

    /// Size in pixels.
    #[must_use]
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }
}

impl Domain<2> for Mask {
    fn contains(&self, p: &[f64; 2]) -> bool {
        if !(p[0] >= 0.0 && p[0] < 1.0 && p[1] >= 0.0 && p[1] < 1.0) {
            return false;
        }
        let x = ((p[0] * f64::from(self.width)) as u32).min(self.width - 1);
        let y = (((1.0 - p[1]) * f64::from(self.height)) as u32).min(self.height - 1);
        self.inside[(y * self.width + x) as usize]
    }

    fn bounds(&self) -> Aabb<2> {
        Aabb::UNIT
    }

    fn volume(&self) -> Option<f64> {
        Some(self.fraction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(img: &image::RgbaImage) -> Vec<u8> {
        let mut buf = std::io::Cursor::new(Vec::new());
        img.write_to(&mut buf, image::ImageFormat::Png)
            .expect("encode");
        buf.into_inner()
    }

    #[test]
    fn builtin_masks_decode() {
        for (name, _) in BUILTIN {
            let m = Mask::builtin(name).expect(name);
            assert!(
                m.fraction > 0.1 && m.fraction < 0.9,
                "{name} {}",
                m.fraction
            );
        }
    }

    #[test]
    fn empty_full_and_malformed() {
        let white = image::RgbaImage::from_pixel(8, 8, image::Rgba([255; 4]));
        assert!(
            Mask::decode(&png(&white))
                .unwrap_err()
                .to_string()
                .contains("no dark pixels")
        );
        let black = image::RgbaImage::from_pixel(8, 8, image::Rgba([0, 0, 0, 255]));
        let m = Mask::decode(&png(&black)).expect("full mask");
        assert_eq!(m.volume(), Some(1.0));
        assert!(m.contains(&[0.999_999, 0.0]));
        assert!(Mask::decode(b"not an image").is_err());
        assert!(Mask::decode(&[0x89, b'P', b'N', b'G']).is_err());
    }

    #[test]
    fn the_cores_weights_are_the_f32_values_the_threshold_always_used() {
        #[allow(clippy::excessive_precision, reason = "the literals the mask had")]
        let had = [0.2126_f32, 0.7152_f32, 0.0722_f32];
        assert_eq!(REC709.map(|w| w as f32), had);
    }
}
