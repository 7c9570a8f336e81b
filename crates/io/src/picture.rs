//! Pictures: a density picture's file decoded into its luminance ([`read_picture`]), the
//! value `poisson-core`'s picture field maps to a radius.

use poisson_core::field::Luma;
use poisson_core::{Error, Result};

/// The largest side of a picture [`read_picture`] accepts, in pixels.
pub const MAX_PICTURE_SIDE: u32 = 16384;

/// Decodes a picture file (PNG, the formats of the `image` crate's defaults) into the
/// luminance a picture field maps to a radius: 8- and 16-bit grey as they are, colour
/// through [`Luma::from_rgb8`]'s Rec. 709 weights; alpha is ignored.
///
/// # Errors
/// [`Error::Parameter`] (`image`) for bytes that are not a picture, and as
/// [`Luma::new`].
pub fn read_picture(bytes: &[u8]) -> Result<Luma> {
    use image::DynamicImage;
    let bad = |e: image::ImageError| {
        Error::parameter_error("image", format!("cannot be decoded as a picture: {e}"))
    };
    // The size first: a small file can claim a huge picture.
    let (w, h) = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| bad(image::ImageError::IoError(e)))?
        .into_dimensions()
        .map_err(bad)?;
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
    let (w, h) = (img.width() as usize, img.height() as usize);
    match img {
        DynamicImage::ImageLuma8(g) => Luma::from_grey8(w, h, g.as_raw()),
        DynamicImage::ImageLuma16(g) => Luma::new(
            w,
            h,
            g.as_raw().iter().map(|&v| f64::from(v) / 65535.0).collect(),
        ),
        DynamicImage::ImageLumaA8(g) => {
            let grey: Vec<u8> = g.as_raw().chunks_exact(2).map(|p| p[0]).collect();
            Luma::from_grey8(w, h, &grey)
        }
        other => Luma::from_rgb8(w, h, other.to_rgb8().as_raw()),
    }
}

#[cfg(test)]
mod tests {
    use super::read_picture;

    #[test]
    fn pictures_decode_from_png() {
        let mut png = Vec::new();
        let img = image::GrayImage::from_raw(2, 1, vec![0, 255]).unwrap();
        img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .unwrap();
        let l = read_picture(&png).unwrap();
        assert_eq!(
            (l.width(), l.height(), l.pixel(0, 0), l.pixel(1, 0)),
            (2, 1, 0.0, 1.0)
        );
        let e = read_picture(b"not a picture").unwrap_err();
        assert_eq!(e.parameter(), Some("image"));
        assert!(read_picture(&png[..png.len() / 2]).is_err());
    }
}
