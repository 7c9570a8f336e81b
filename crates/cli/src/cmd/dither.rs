//! `dither`: a picture dithered with a blue-noise mask, tiled over it.

use super::mask_file;
use crate::common::save_png;
use crate::flags::names::{MASK, OUT};
use crate::flags::{DitherArgs, user_error};
use anyhow::{Context, Result, anyhow, bail};
use poisson_noise::{Grey, Thresholds, dither};

/// Runs `dither`.
///
/// # Errors
/// An unreadable picture or mask, a mask that is not 2D or is larger than the picture, a bad
/// level count, a failed write; no file is left on failure.
pub fn run(a: &DitherArgs) -> Result<()> {
    crate::common::check_out_dir(OUT, &a.out)?;
    let bytes = std::fs::read(&a.image).with_context(|| format!("cannot read {:?}", a.image))?;
    let luma = poisson_io::read_picture(&bytes).map_err(|e| anyhow!("IMAGE {:?}: {e}", a.image))?;
    let (w, h) = (luma.width(), luma.height());
    let values = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| (luma.pixel(x, y).clamp(0.0, 1.0) * 255.0).round() as u8)
        .collect();
    let image = Grey {
        width: w,
        height: h,
        values,
    };
    let m = mask_file::read(MASK, &a.mask)?;
    if m.dims.len() != 2 {
        bail!(
            "{MASK} {:?}: must be a 2D mask to dither a picture, got {} axes",
            a.mask,
            m.dims.len()
        );
    }
    // Each value's threshold at its middle, in 16 bits: a 16-bit PNG as it is, an 8-bit one
    // at 256 v + 128, ranks of n pixels at (r + 1/2) 65536 / n.
    let mask = Thresholds {
        width: m.dims[0],
        height: m.dims[1],
        values: m
            .values
            .iter()
            .map(|&v| {
                ((f64::from(v) + 0.5) * 65536.0 / m.scale)
                    .floor()
                    .min(65535.0) as u16
            })
            .collect(),
    };
    let out = if a.gpu {
        let gpu = crate::common::open_gpu(a.adapter.as_deref())?;
        poisson_gpu::dither::dither(&gpu, &image, &mask, a.levels).map_err(|e| user_error(&e))?
    } else {
        dither(&image, &mask, a.levels).map_err(|e| user_error(&e))?
    };
    let img = image::GrayImage::from_raw(w as u32, h as u32, out)
        .context("the dithered picture has its size")?;
    save_png(OUT, &a.out, &img)?;
    println!(
        "{}x{} dithered to {} levels with a {}x{} mask -> {}",
        w, h, a.levels, mask.width, mask.height, a.out
    );
    Ok(())
}
