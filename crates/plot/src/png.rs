//! PNG out, written once: encoding to any [`Write`] or to bytes. Files are written through
//! `poisson_io::write_atomic` by the callers (a temporary file beside the target, then a
//! rename, so a failed run leaves no partial file); this crate stays a leaf.

use image::codecs::png::PngEncoder;
use image::{ImageBuffer, ImageEncoder, PixelWithColorType};
use std::io::Write;

/// Encodes an 8-bit image (grey, RGB or RGBA) as PNG into `out`.
///
/// # Errors
/// The encoder's or the writer's error.
pub fn encode<P>(img: &ImageBuffer<P, Vec<u8>>, out: impl Write) -> image::ImageResult<()>
where
    P: PixelWithColorType<Subpixel = u8>,
{
    PngEncoder::new(out).write_image(img.as_raw(), img.width(), img.height(), P::COLOR_TYPE)
}

/// [`encode`] as the fill of an atomic file write, with encoding errors as I/O errors:
/// `poisson_io::write_atomic(path, png::fill(&img))` is the one way a PNG file is
/// written without a partial file on failure.
pub fn fill<P>(
    img: &ImageBuffer<P, Vec<u8>>,
) -> impl FnOnce(&mut dyn Write) -> std::io::Result<()> + '_
where
    P: PixelWithColorType<Subpixel = u8>,
{
    move |w| encode(img, w).map_err(std::io::Error::other)
}

/// The PNG bytes of an image.
///
/// # Errors
/// As [`encode`].
pub fn to_bytes<P>(img: &ImageBuffer<P, Vec<u8>>) -> image::ImageResult<Vec<u8>>
where
    P: PixelWithColorType<Subpixel = u8>,
{
    let mut buf = Vec::new();
    encode(img, &mut buf)?;
    Ok(buf)
}

/// Encodes an image of any pixel type the `image` crate holds (16-bit grey and colour
/// among them, for masks) as PNG into `out`.
///
/// # Errors
/// The encoder's or the writer's error.
pub fn encode_any(img: &image::DynamicImage, out: impl Write) -> image::ImageResult<()> {
    img.write_with_encoder(PngEncoder::new(out))
}

/// The OpenEXR bytes of 32-bit float pixels, 3 (RGB) or 4 (RGBA) values a pixel: masks as
/// thresholds in [0, 1) or vectors' components.
///
/// # Errors
/// The encoder's error, or values that do not fill `width * height * channels`.
pub fn exr_bytes(
    width: u32,
    height: u32,
    channels: usize,
    values: &[f32],
) -> image::ImageResult<Vec<u8>> {
    use image::codecs::openexr::OpenExrEncoder;
    let bytes: &[u8] = bytemuck::cast_slice(values);
    let color = if channels == 4 {
        image::ExtendedColorType::Rgba32F
    } else {
        image::ExtendedColorType::Rgb32F
    };
    let mut out = std::io::Cursor::new(Vec::new());
    OpenExrEncoder::new(&mut out).write_image(bytes, width, height, color)?;
    Ok(out.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_writes_the_encoded_bytes() {
        let rgb = image::RgbImage::from_fn(3, 2, |x, y| image::Rgb([x as u8, y as u8, 200]));
        let mut out = Vec::new();
        fill(&rgb)(&mut out).unwrap();
        assert_eq!(out, to_bytes(&rgb).unwrap());
    }

    #[test]
    fn exr_round_trips_floats() {
        let values: Vec<f32> = (0..4 * 3 * 3).map(|i| i as f32 / 36.0).collect();
        let bytes = exr_bytes(4, 3, 3, &values).unwrap();
        let back = image::load_from_memory(&bytes).unwrap().to_rgb32f();
        assert_eq!(back.as_raw(), &values);
    }

    #[test]
    fn sixteen_bit_grey_round_trips() {
        let g = image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::from_fn(4, 3, |x, y| {
            image::Luma([(x * 3000 + y * 17) as u16])
        });
        let mut out = Vec::new();
        encode_any(&image::DynamicImage::ImageLuma16(g.clone()), &mut out).unwrap();
        assert_eq!(image::load_from_memory(&out).unwrap().to_luma16(), g);
    }

    #[test]
    fn round_trips_rgb_and_rgba() {
        let rgb = image::RgbImage::from_fn(5, 3, |x, y| image::Rgb([x as u8 * 40, y as u8, 7]));
        let back = image::load_from_memory(&to_bytes(&rgb).unwrap()).unwrap();
        assert_eq!(back.to_rgb8(), rgb);
        let rgba = image::RgbaImage::from_fn(2, 4, |x, y| image::Rgba([1, x as u8, y as u8, 9]));
        let back = image::load_from_memory(&to_bytes(&rgba).unwrap()).unwrap();
        assert_eq!(back.to_rgba8(), rgba);
    }
}
