//! Pictures: a density picture's file decoded into its luminance ([`read_picture`]), the
//! value `poisson-core`'s picture field maps to a radius.
//!
//! Formats (the `image` crate's decoders): PNG (1 to 16 bits, grey, palette, RGB, alpha),
//! JPEG (baseline and progressive), TIFF, WebP (lossy and lossless), BMP, and OpenEXR. Each
//! pixel's value `v` in `[0, 1]`:
//! - grey: the stored value over its maximum (`g / 255`, `g / 65535`: a 16-bit picture keeps
//!   its 65,536 levels);
//! - colour: the Rec. 709 weights ([`REC709`]) on the stored values as they are, at the
//!   stored depth (no transfer function is undone, as every stippler and ditherer does);
//! - alpha: composited over white paper, `v a + (1 - a)`: a transparent pixel is blank;
//! - EXR (float, linear light): the Rec. 709 luminance of the linear values, clamped to
//!   `[0, 1]`, then encoded by the sRGB transfer function (IEC 61966-2-1), so an EXR and
//!   the sRGB PNG made from it give the same tone (within the PNG's rounding).

use poisson_core::field::{Luma, REC709};
use poisson_core::{Error, Result};

/// The largest side of a picture [`read_picture`] accepts, in pixels.
pub const MAX_PICTURE_SIDE: u32 = 16384;

/// Decodes a picture file (any format of the module's list) into the luminance a picture
/// field maps to a radius, as the module's list says.
///
/// # Errors
/// [`Error::Parameter`] (`image`) for bytes that are not a picture of a known format, a
/// truncated or corrupt file, a picture of 0 pixels or a side over [`MAX_PICTURE_SIDE`].
pub fn read_picture(bytes: &[u8]) -> Result<Luma> {
    let bad = |e: image::ImageError| {
        Error::parameter_error("image", format!("cannot be decoded as a picture: {e}"))
    };
    // The size first: a small file can claim a huge picture.
    let reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| bad(image::ImageError::IoError(e)))?;
    if reader.format().is_none() {
        return Err(Error::parameter_error(
            "image",
            "cannot be decoded as a picture: not PNG, JPEG, TIFF, WebP, BMP or OpenEXR",
        ));
    }
    let (w, h) = reader.into_dimensions().map_err(bad)?;
    if w == 0 || h == 0 || w > MAX_PICTURE_SIDE || h > MAX_PICTURE_SIDE {
        return Err(Error::parameter_error(
            "image",
            format!(
                "must be between 1x1 and {MAX_PICTURE_SIDE}x{MAX_PICTURE_SIDE} pixels, got \
                 {w}x{h}"
            ),
        ));
    }
    let img = image::load_from_memory(bytes).map_err(bad)?;
    luma_of(&img)
}

/// The luminance of a decoded picture, as the module's list says.
fn luma_of(img: &image::DynamicImage) -> Result<Luma> {
    use image::DynamicImage as D;
    let (w, h) = (img.width() as usize, img.height() as usize);
    let values: Vec<f64> = match img {
        D::ImageLuma8(g) => return Luma::from_grey8(w, h, g.as_raw()),
        D::ImageLuma16(g) => g.as_raw().iter().map(|&v| f64::from(v) / 65535.0).collect(),
        D::ImageLumaA8(g) => grey_alpha(g.as_raw(), 255.0),
        D::ImageLumaA16(g) => grey_alpha(g.as_raw(), 65535.0),
        D::ImageRgb8(c) => return Luma::from_rgb8(w, h, c.as_raw()),
        D::ImageRgba8(c) => colour_alpha(c.as_raw(), 255.0),
        D::ImageRgb16(c) => c
            .as_raw()
            .chunks_exact(3)
            .map(|p| weighted(p, 65535.0))
            .collect(),
        D::ImageRgba16(c) => colour_alpha(c.as_raw(), 65535.0),
        D::ImageRgb32F(c) => c.as_raw().chunks_exact(3).map(linear).collect(),
        D::ImageRgba32F(c) => c
            .as_raw()
            .chunks_exact(4)
            .map(|p| over_white(linear(&p[..3]), f64::from(p[3])))
            .collect(),
        other => return Luma::from_rgb8(w, h, other.to_rgb8().as_raw()),
    };
    Luma::new(w, h, values)
}

/// Rec. 709 of stored values `p` (three) at depth `max`, in `[0, 1]`; a grey one's value
/// exactly.
fn weighted<T: Copy + Into<f64>>(p: &[T], max: f64) -> f64 {
    let [r, g, b] = REC709;
    let [x, y, z]: [f64; 3] = [p[0].into(), p[1].into(), p[2].into()];
    // A grey pixel is its value exactly, as the same picture stored as grey gives it.
    let v = if x == y && y == z {
        x
    } else {
        r * x + g * y + b * z
    };
    (v / max).clamp(0.0, 1.0)
}

/// `v` with alpha `a` over white paper.
fn over_white(v: f64, a: f64) -> f64 {
    let a = a.clamp(0.0, 1.0);
    (v * a + (1.0 - a)).clamp(0.0, 1.0)
}

fn grey_alpha<T: Copy + Into<f64>>(raw: &[T], max: f64) -> Vec<f64> {
    raw.chunks_exact(2)
        .map(|p| over_white(p[0].into() / max, p[1].into() / max))
        .collect()
}

fn colour_alpha<T: Copy + Into<f64>>(raw: &[T], max: f64) -> Vec<f64> {
    raw.chunks_exact(4)
        .map(|p| over_white(weighted(&p[..3], max), p[3].into() / max))
        .collect()
}

/// Linear-light RGB floats: Rec. 709 luminance, clamped, sRGB-encoded (IEC 61966-2-1:
/// `12.92 L` up to 0.0031308, else `1.055 L^(1/2.4) - 0.055`). NaN reads as 0.
fn linear(p: &[f32]) -> f64 {
    let l = weighted(p, 1.0);
    let l = if l.is_nan() { 0.0 } else { l };
    if l <= 0.003_130_8 {
        12.92 * l
    } else if l >= 1.0 {
        1.0
    } else {
        (1.055 * l.powf(1.0 / 2.4) - 0.055).clamp(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::read_picture;
    use image::{DynamicImage, ImageFormat};

    fn encode(img: &DynamicImage, format: ImageFormat) -> Vec<u8> {
        let mut out = Vec::new();
        img.write_to(&mut std::io::Cursor::new(&mut out), format)
            .unwrap();
        out
    }

    /// A 37 x 23 colour picture with every channel varying.
    fn colour() -> image::RgbImage {
        image::RgbImage::from_fn(37, 23, |x, y| {
            image::Rgb([(x * 7) as u8, (y * 11) as u8, ((x * y) % 256) as u8])
        })
    }

    #[test]
    fn pictures_decode_from_png() {
        let img = image::GrayImage::from_raw(2, 1, vec![0, 255]).unwrap();
        let png = encode(&img.into(), ImageFormat::Png);
        let l = read_picture(&png).unwrap();
        assert_eq!(
            (l.width(), l.height(), l.pixel(0, 0), l.pixel(1, 0)),
            (2, 1, 0.0, 1.0)
        );
        let e = read_picture(b"not a picture").unwrap_err();
        assert_eq!(e.parameter(), Some("image"));
        assert!(e.to_string().contains("not PNG, JPEG"), "{e}");
        assert!(read_picture(&png[..png.len() / 2]).is_err());
    }

    #[test]
    fn every_lossless_format_gives_the_png_values() {
        let rgb = DynamicImage::from(colour());
        let grey = DynamicImage::from(rgb.to_luma8());
        for img in [&rgb, &grey] {
            let png = read_picture(&encode(img, ImageFormat::Png)).unwrap();
            for format in [ImageFormat::Tiff, ImageFormat::Bmp, ImageFormat::WebP] {
                // WebP is lossless RGB(A) in the image crate's encoder.
                let img = if format == ImageFormat::WebP {
                    DynamicImage::from(img.to_rgb8())
                } else {
                    img.clone()
                };
                let got = read_picture(&encode(&img, format)).unwrap();
                assert!(got == png, "{format:?} differs from PNG");
            }
        }
    }

    #[test]
    fn sixteen_bits_keep_their_depth_and_alpha_is_paper() {
        let g16 =
            image::ImageBuffer::<image::Luma<u16>, _>::from_raw(3, 1, vec![0, 1, 65535]).unwrap();
        let l = read_picture(&encode(&g16.into(), ImageFormat::Png)).unwrap();
        assert_eq!(l.pixel(1, 0), 1.0 / 65535.0);
        let c16 = image::ImageBuffer::<image::Rgb<u16>, _>::from_raw(1, 1, vec![1, 1, 1]).unwrap();
        let l = read_picture(&encode(&c16.into(), ImageFormat::Png)).unwrap();
        assert!((l.pixel(0, 0) - 1.0 / 65535.0).abs() < 1e-12);
        // Black at alpha 0 is white paper; at alpha 255, black.
        let rgba = image::RgbaImage::from_raw(2, 1, vec![0, 0, 0, 0, 0, 0, 0, 255]).unwrap();
        let l = read_picture(&encode(&rgba.into(), ImageFormat::Png)).unwrap();
        assert_eq!((l.pixel(0, 0), l.pixel(1, 0)), (1.0, 0.0));
    }

    #[test]
    fn exr_floats_are_linear_light_encoded_to_srgb() {
        let f = image::Rgb32FImage::from_raw(
            3,
            1,
            vec![0.0; 3]
                .into_iter()
                .chain([0.214_041_14; 3])
                .chain([4.0; 3])
                .collect(),
        )
        .unwrap();
        let l = read_picture(&encode(&f.into(), ImageFormat::OpenExr)).unwrap();
        // sRGB 0.5 is linear 0.21404114; above 1 is white.
        assert_eq!(l.pixel(0, 0), 0.0);
        assert!((l.pixel(1, 0) - 0.5).abs() < 1e-6, "{}", l.pixel(1, 0));
        assert_eq!(l.pixel(2, 0), 1.0);
    }

    #[test]
    fn a_jpeg_decodes_near_its_source_and_a_truncated_one_is_refused() {
        let grey = DynamicImage::from(DynamicImage::from(colour()).to_luma8());
        let mut jpeg = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpeg, 95)
            .encode_image(&grey)
            .unwrap();
        let got = read_picture(&jpeg).unwrap();
        let want = read_picture(&encode(&grey, ImageFormat::Png)).unwrap();
        let worst = (0..23)
            .flat_map(|y| (0..37).map(move |x| (x, y)))
            .map(|(x, y)| (got.pixel(x, y) - want.pixel(x, y)).abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.1, "{worst}");
        let e = read_picture(&jpeg[..jpeg.len() / 2]).unwrap_err();
        assert_eq!(e.parameter(), Some("image"), "{e}");
    }

    #[test]
    fn a_picture_of_no_pixels_is_refused() {
        // A BMP header claiming 0 x 0.
        let img = image::GrayImage::new(1, 1);
        let mut bmp = encode(&img.into(), ImageFormat::Bmp);
        bmp[18..26].fill(0);
        let e = read_picture(&bmp).unwrap_err();
        assert_eq!(e.parameter(), Some("image"), "{e}");
    }
}
