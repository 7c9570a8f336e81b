//! Mask files: written by `noise` (PNG, a folder of PNG slices, or .npy of exact ranks) and
//! read back by `dither` and `spectrum --mask`.

use crate::common::write_atomic;
use anyhow::{Context, Result, anyhow, bail};
use image::DynamicImage;
use poisson_noise::Mask;
use std::path::Path;

/// A mask as read from a file: its size (x fastest) and each pixel's value, of `scale`
/// possible values (2^bits for a PNG, the pixel count for ranks).
pub struct MaskFile {
    /// Axis lengths, x first.
    pub dims: Vec<usize>,
    /// Each pixel's value (channel 0), x fastest.
    pub values: Vec<u32>,
    /// How many values there can be: thresholds are (value + 1/2) / scale.
    pub scale: f64,
}

fn grey_image(flag: &str, path: &Path) -> Result<(usize, usize, Vec<u32>, f64)> {
    let img =
        image::open(path).map_err(|e| anyhow!("{flag} {}: not a picture: {e}", path.display()))?;
    let (w, h) = (img.width() as usize, img.height() as usize);
    Ok(match img {
        DynamicImage::ImageLuma16(_)
        | DynamicImage::ImageLumaA16(_)
        | DynamicImage::ImageRgb16(_)
        | DynamicImage::ImageRgba16(_) => {
            let g = img.to_luma16();
            (
                w,
                h,
                g.as_raw().iter().map(|&v| u32::from(v)).collect(),
                65536.0,
            )
        }
        other => {
            // Channel 0 of 8-bit masks (every channel of `noise --channels` is its own mask).
            let rgba = other.to_rgba8();
            (
                w,
                h,
                rgba.as_raw()
                    .chunks_exact(4)
                    .map(|p| u32::from(p[0]))
                    .collect(),
                256.0,
            )
        }
    })
}

/// Reads a mask from `path`: a .npy of ranks, a PNG, or a folder of PNG slices.
///
/// # Errors
/// A message naming `flag` and the file.
pub fn read(flag: &str, path: &str) -> Result<MaskFile> {
    let p = Path::new(path);
    if p.is_dir() {
        let mut slices: Vec<_> = std::fs::read_dir(p)
            .with_context(|| format!("{flag} {path:?}: cannot list"))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|f| f.extension().is_some_and(|x| x.eq_ignore_ascii_case("png")))
            .collect();
        slices.sort();
        if slices.is_empty() {
            bail!("{flag} {path:?}: a folder of mask slices must hold PNG files, found none");
        }
        let (mut dims, mut values, mut scale) = (Vec::new(), Vec::new(), 0.0);
        for s in &slices {
            let (w, h, v, sc) = grey_image(flag, s)?;
            if dims.is_empty() {
                dims = vec![w, h];
                scale = sc;
            } else if dims != [w, h] || sc != scale {
                bail!(
                    "{flag} {path:?}: slice {} is {w}x{h}, the first is {}x{}",
                    s.display(),
                    dims[0],
                    dims[1]
                );
            }
            values.extend(v);
        }
        dims.push(slices.len());
        return Ok(MaskFile {
            dims,
            values,
            scale,
        });
    }
    let bytes = std::fs::read(p).with_context(|| format!("{flag} {path:?}: cannot read"))?;
    if path.to_ascii_lowercase().ends_with(".npy") {
        let (shape, values) =
            poisson_io::read_mask_npy(&bytes).map_err(|e| anyhow!("{flag} {path:?}: {e}"))?;
        let dims: Vec<usize> = shape.iter().rev().copied().collect();
        let scale = values.iter().max().map_or(1.0, |&m| f64::from(m) + 1.0);
        return Ok(MaskFile {
            dims,
            values,
            scale,
        });
    }
    let (w, h, values, scale) = grey_image(flag, p)?;
    let dims = if h == 1 { vec![w] } else { vec![w, h] };
    Ok(MaskFile {
        dims,
        values,
        scale,
    })
}

/// One 2D image of channel masks (interleaved), 8 or 16 bits.
fn image_of(w: usize, h: usize, channels: &[Vec<u16>], bits: u32, offset: usize) -> DynamicImage {
    use image::{ImageBuffer, Pixel};
    // The buffer of `data`, interleaved and sized for w x h pixels by construction.
    fn raw<P: Pixel>(
        w: usize,
        h: usize,
        data: Vec<P::Subpixel>,
    ) -> ImageBuffer<P, Vec<P::Subpixel>> {
        ImageBuffer::from_raw(w as u32, h as u32, data).expect("sized")
    }
    let inter16: Vec<u16> = (0..w * h)
        .flat_map(|i| channels.iter().map(move |c| c[offset + i]))
        .collect();
    if bits == 16 {
        return match channels.len() {
            1 => DynamicImage::ImageLuma16(raw(w, h, inter16)),
            2 => DynamicImage::ImageLumaA16(raw(w, h, inter16)),
            3 => DynamicImage::ImageRgb16(raw(w, h, inter16)),
            _ => DynamicImage::ImageRgba16(raw(w, h, inter16)),
        };
    }
    let inter8: Vec<u8> = inter16.iter().map(|&v| v as u8).collect();
    match channels.len() {
        1 => DynamicImage::ImageLuma8(raw(w, h, inter8)),
        2 => DynamicImage::ImageLumaA8(raw(w, h, inter8)),
        3 => DynamicImage::ImageRgb8(raw(w, h, inter8)),
        _ => DynamicImage::ImageRgba8(raw(w, h, inter8)),
    }
}

fn save(flag: &str, path: &str, img: &DynamicImage) -> Result<()> {
    write_atomic(flag, path, |w| {
        poisson_plot::png::encode_any(img, w)
            .with_context(|| format!("{flag} {path:?}: PNG encoding failed"))
    })
}

/// Checks, before any work, that a mask of `axes` axes can be written to `out`.
///
/// # Errors
/// As [`write`]'s checks: an unknown extension, a 3D mask to one PNG, a folder for a 1D or
/// 2D mask, a missing directory.
pub fn check_out(flag: &str, out: &str, axes: usize) -> Result<()> {
    let lower = out.to_ascii_lowercase();
    if lower.ends_with(".npy") || ((lower.ends_with(".png") || lower.ends_with(".exr")) && axes < 3)
    {
        return crate::common::check_out_dir(flag, out);
    }
    if lower.ends_with(".png") {
        bail!(
            "{flag} {out:?}: a 3D mask is written as a folder of PNG slices (a path without .png) or as .npy"
        );
    }
    if Path::new(out).extension().is_some() {
        bail!(
            "{flag} {out:?}: write .png, .exr or .npy (1D and 2D), .npy or a folder of PNG slices (3D); not {}",
            Path::new(out)
                .extension()
                .map_or(String::new(), |e| format!(".{}", e.to_string_lossy()))
        );
    }
    if axes != 3 {
        bail!(
            "{flag} {out:?}: a folder of slices is for 3D masks; write a 1D or 2D mask as .png or .npy"
        );
    }
    Ok(())
}

/// Writes `masks` (one a channel) to `out`: .npy (exact ranks), .png (1D or 2D) or, for 3D,
/// a folder of PNG slices `slice-000.png`, ...
///
/// # Errors
/// A message naming `flag`: an unknown extension, a 3D mask to one PNG, a write failure.
pub fn write(flag: &str, out: &str, masks: &[Mask], bits: u32) -> Result<Vec<String>> {
    let shape = masks[0].shape();
    let npy = || {
        let mut np: Vec<usize> = shape.dims().iter().rev().copied().collect();
        if masks.len() > 1 {
            np.push(masks.len());
        }
        let data: Vec<u32> = (0..shape.pixels())
            .flat_map(|i| masks.iter().map(move |m| m.ranks()[i]))
            .collect();
        poisson_io::mask_npy(&np, &data)
    };
    let planes = || masks.iter().map(|m| m.quantised(bits)).collect();
    let floats = || masks.iter().map(Mask::unit).collect();
    write_planes(
        flag,
        out,
        shape,
        Encoders {
            npy,
            planes,
            floats,
        },
        bits,
    )
}

/// Writes a unit-vector mask to `out`: .npy (float32, the components on the last axis), or
/// PNG (one a slice in a folder for 3D) with each component c as (c + 1) / 2 in red, green
/// (and blue for 3D vectors; blue 0 for 2D ones).
///
/// # Errors
/// As [`write`].
pub fn write_vectors(
    flag: &str,
    out: &str,
    mask: &poisson_noise::VectorMask,
    bits: u32,
) -> Result<Vec<String>> {
    let shape = mask.shape();
    let dim = mask.dim();
    let npy = || {
        let mut np: Vec<usize> = shape.dims().iter().rev().copied().collect();
        np.push(dim);
        poisson_io::float_npy(&np, mask.values())
    };
    let planes = || {
        let top = f64::from((1u32 << bits) - 1);
        (0..3)
            .map(|c| {
                (0..shape.pixels())
                    .map(|i| {
                        if c < dim {
                            ((f64::from(mask.values()[i * dim + c]) + 1.0) / 2.0 * top).round()
                                as u16
                        } else {
                            0
                        }
                    })
                    .collect()
            })
            .collect()
    };
    let floats = || {
        (0..dim)
            .map(|c| mask.values().iter().skip(c).step_by(dim).copied().collect())
            .collect()
    };
    write_planes(
        flag,
        out,
        shape,
        Encoders {
            npy,
            planes,
            floats,
        },
        bits,
    )
}

/// The three encodings of a mask: .npy bytes, PNG planes of 8 or 16 bits, EXR float planes.
struct Encoders<N, P, F> {
    npy: N,
    planes: P,
    floats: F,
}

fn write_planes<N, P, F>(
    flag: &str,
    out: &str,
    shape: poisson_noise::Shape,
    enc: Encoders<N, P, F>,
    bits: u32,
) -> Result<Vec<String>>
where
    N: FnOnce() -> Vec<u8>,
    P: FnOnce() -> Vec<Vec<u16>>,
    F: FnOnce() -> Vec<Vec<f32>>,
{
    let Encoders {
        npy,
        planes,
        floats,
    } = enc;
    let lower = out.to_ascii_lowercase();
    if lower.ends_with(".npy") {
        let bytes = npy();
        write_atomic(flag, out, |w| w.write_all(&bytes).map_err(Into::into))?;
        return Ok(vec![out.to_string()]);
    }
    if lower.ends_with(".exr") {
        check_out(flag, out, shape.axes())?;
        let planes = floats();
        // One plane fills R, G and B; two fill R and G (B 0); three RGB; four RGBA.
        let channels = if planes.len() == 4 { 4 } else { 3 };
        let values: Vec<f32> = (0..shape.pixels())
            .flat_map(|i| {
                let planes = &planes;
                (0..channels).map(move |c| match planes.len() {
                    1 => planes[0][i],
                    2 if c == 2 => 0.0,
                    _ => planes[c][i],
                })
            })
            .collect();
        let bytes = poisson_plot::png::exr_bytes(
            shape.len(0) as u32,
            shape.len(1) as u32,
            channels,
            &values,
        )
        .with_context(|| format!("{flag} {out:?}: EXR encoding failed"))?;
        write_atomic(flag, out, |w| w.write_all(&bytes).map_err(Into::into))?;
        return Ok(vec![out.to_string()]);
    }
    let q = planes();
    let (w, h) = (shape.len(0), shape.len(1));
    check_out(flag, out, shape.axes())?;
    if lower.ends_with(".png") {
        save(flag, out, &image_of(w, h, &q, bits, 0))?;
        return Ok(vec![out.to_string()]);
    }
    std::fs::create_dir_all(out)
        .with_context(|| format!("{flag} {out:?}: cannot create the folder"))?;
    let mut files = Vec::new();
    for z in 0..shape.len(2) {
        let f = Path::new(out)
            .join(format!("slice-{z:03}.png"))
            .to_string_lossy()
            .into_owned();
        save(flag, &f, &image_of(w, h, &q, bits, z * w * h))?;
        files.push(f);
    }
    Ok(files)
}

/// `spectrum --mask`: each level's low-band energy (white noise 1) and radial profile, and
/// for a 3D mask each pixel's temporal spectrum, as text or one JSON object.
///
/// # Errors
/// An unreadable mask or a bad level list, naming its flag.
pub fn spectrum(a: &crate::flags::SpectrumArgs, path: &str) -> Result<()> {
    use crate::flags::names::{LEVELS, MASK};
    use poisson_measure::mask::{mask_levels, temporal};
    let levels: Vec<f64> = crate::common::list(LEVELS, &a.levels)?;
    let m = read(MASK, path)?;
    let ranks = poisson_measure::mask::ranks_of(&m.values);
    let spectra = mask_levels(&m.dims, &ranks, &levels)
        .map_err(|e| anyhow!("{}", crate::flags::message(&e)))?;
    let time = if m.dims.len() == 3 {
        Some(temporal(&m.dims, &ranks).map_err(|e| anyhow!("{}", crate::flags::message(&e)))?)
    } else {
        None
    };
    if a.json {
        let levels: Vec<serde_json::Value> = spectra
            .iter()
            .map(|s| serde_json::json!({"level": s.level, "ones": s.ones, "low_band": s.low_band, "radial": s.radial}))
            .collect();
        let mut doc = serde_json::json!({"mask": path, "size": m.dims, "pixels": m.values.len(), "levels": levels});
        if let Some(t) = &time {
            doc["temporal"] = serde_json::json!({"low_band": t.low_band, "worst_pixel": t.worst_pixel, "power": t.power});
        }
        println!("{doc}");
        return Ok(());
    }
    let dims: Vec<String> = m.dims.iter().map(ToString::to_string).collect();
    println!(
        "mask {path}: {} ({} pixels); low band = mean power below 0.35 of the principal frequency (white noise 1)",
        dims.join("x"),
        m.values.len()
    );
    for s in &spectra {
        println!(
            "  level {:>5.1}%: {:>8} pixels, low band {:.4}",
            s.level * 100.0,
            s.ones,
            s.low_band
        );
    }
    if let Some(t) = time {
        println!(
            "  temporal (each pixel over the last axis): low band {:.4}, worst pixel {:.4}",
            t.low_band, t.worst_pixel
        );
    }
    Ok(())
}

/// `stats FILE --mask`: the value histogram (flat when every value is held by the same number
/// of pixels), whether the values are an exact permutation of 0..n, and the level and
/// temporal low bands of [`spectrum`].
///
/// # Errors
/// An unreadable mask.
pub fn stats(path: &str, json: bool) -> Result<()> {
    use crate::flags::names::MASK;
    use poisson_measure::mask::{mask_levels, ranks_of, temporal};
    let m = read(MASK, path)?;
    let mut counts = std::collections::BTreeMap::new();
    for &v in &m.values {
        *counts.entry(v).or_insert(0usize) += 1;
    }
    let (lo, hi) = (
        counts.values().min().copied().unwrap_or(0),
        counts.values().max().copied().unwrap_or(0),
    );
    let n = m.values.len();
    let permutation = counts.len() == n
        && counts
            .keys()
            .next_back()
            .is_some_and(|&k| k as usize == n - 1);
    let ranks = ranks_of(&m.values);
    let message = |e: poisson_core::Error| anyhow!("{}", crate::flags::message(&e));
    let bands: Vec<f64> = mask_levels(&m.dims, &ranks, &[0.05, 0.25, 0.5])
        .map_err(message)?
        .iter()
        .map(|s| s.low_band)
        .collect();
    let time = if m.dims.len() == 3 {
        Some(temporal(&m.dims, &ranks).map_err(message)?.low_band)
    } else {
        None
    };
    if json {
        let mut doc = serde_json::json!({
            "mask": path, "size": m.dims, "pixels": n, "values": counts.len(),
            "histogram_min": lo, "histogram_max": hi, "flat": lo == hi, "permutation": permutation,
            "low_band_5": bands[0], "low_band_25": bands[1], "low_band_50": bands[2],
        });
        if let Some(t) = time {
            doc["temporal_low_band"] = serde_json::json!(t);
        }
        println!("{doc}");
        return Ok(());
    }
    let dims: Vec<String> = m.dims.iter().map(ToString::to_string).collect();
    println!(
        "mask {path}: {} ({n} pixels), {} distinct values",
        dims.join("x"),
        counts.len()
    );
    println!(
        "  histogram: {lo} to {hi} pixels a value ({}){}",
        if lo == hi { "flat" } else { "not flat" },
        if permutation {
            "; an exact permutation of 0..n"
        } else {
            ""
        }
    );
    println!(
        "  low band (white noise 1): 5% {:.4}, 25% {:.4}, 50% {:.4}",
        bands[0], bands[1], bands[2]
    );
    if let Some(t) = time {
        println!("  temporal low band: {t:.4}");
    }
    Ok(())
}
