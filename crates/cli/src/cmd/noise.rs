//! `noise`: a blue-noise mask (void-and-cluster or spatiotemporal) written as PNG, a folder of
//! PNG slices or .npy.

use super::mask_file;
use crate::flags::Device;
use crate::flags::names::{BITS, CHANNELS, DEVICE, KIND, OUT, SIZE, VALUES};
use crate::flags::{NoiseArgs, user_error};
use anyhow::{Result, anyhow, bail};
use poisson_noise::{Kind, Settings, generate_channels};
use std::time::Instant;

/// Parses `W`, `WxH` or `WxHxD`.
fn parse_size(s: &str) -> Result<Vec<usize>> {
    let dims: Option<Vec<usize>> = s.split(['x', 'X']).map(|p| p.trim().parse().ok()).collect();
    match dims {
        Some(d) if (1..=3).contains(&d.len()) => Ok(d),
        _ => bail!("{SIZE} must be W, WxH or WxHxDEPTH in whole pixels, got {s:?}"),
    }
}

/// The settings the flags describe.
///
/// # Errors
/// A bad size, kind, sigma, channel count or bit depth, naming its flag.
pub fn settings(a: &NoiseArgs) -> Result<Settings> {
    let kind = match a.kind.as_str() {
        "void-cluster" => Kind::VoidCluster,
        "stbn" => Kind::Stbn,
        other => bail!("{KIND} must be void-cluster or stbn, got {other:?}"),
    };
    if !(1..=4).contains(&a.channels) {
        bail!("{CHANNELS} must be 1 to 4, got {}", a.channels);
    }
    if a.bits != 8 && a.bits != 16 {
        bail!("{BITS} must be 8 or 16, got {}", a.bits);
    }
    let e = |e: poisson_noise::NoiseError| user_error(&e);
    let mut s = Settings::new(&parse_size(&a.size)?, kind)
        .map_err(e)?
        .with_sigma(a.sigma)
        .map_err(e)?;
    if kind == Kind::Stbn {
        s = s.with_time_sigma(a.time_sigma).map_err(e)?;
    }
    Ok(s.with_seed(a.seed))
}

/// Runs `noise`.
///
/// # Errors
/// Bad flags or a failed write; no file is left on failure.
pub fn run(a: &NoiseArgs) -> Result<()> {
    let s = settings(a)?;
    mask_file::check_out(OUT, &a.out, s.shape().axes())?;
    let threads = if a.threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        a.threads
    };
    let vector = match a.values.as_str() {
        "scalar" => None,
        "unit2" => Some(2),
        "unit3" => Some(3),
        other => bail!("{VALUES} must be scalar, unit2 or unit3, got {other:?}"),
    };
    if let Some(dim) = vector {
        if a.device.device == Device::Gpu {
            bail!(
                "{DEVICE} gpu makes scalar masks ({VALUES} scalar); {VALUES} {} runs on the CPU",
                a.values
            );
        }
        if a.channels != 1 {
            bail!(
                "{CHANNELS}: a unit-vector mask ({VALUES} {}) has its components as channels; give 1, got {}",
                a.values,
                a.channels
            );
        }
        let t = Instant::now();
        let mask =
            poisson_noise::generate_vectors(&s, dim, a.sweeps).map_err(|e| user_error(&e))?;
        let secs = t.elapsed().as_secs_f64();
        let files = mask_file::write_vectors(OUT, &a.out, &mask, a.bits)?;
        println!(
            "{} {} mask of unit vectors in {dim}D, {} swap trials a pixel, in {secs:.3} s -> {}",
            s.shape(),
            s.kind().name(),
            a.sweeps,
            files[0]
        );
        return Ok(());
    }
    let (masks, secs, on) =
        if a.device.device == Device::Gpu {
            let gpu = crate::device::open(a.device.adapter.as_deref())?;
            let t = Instant::now();
            // A limit names `--device` itself; the device's own failures are prefixed with it.
            let (masks, counts) = poisson_gpu::noise::generate_channels(&gpu, &s, a.channels)
                .map_err(|e| match e.parameter() {
                    Some(_) => user_error(&e),
                    None => anyhow!("{DEVICE} gpu: {}", crate::flags::message(&e)),
                })?;
            let on = format!(
                "the GPU ({}, {} dispatches)",
                poisson_gpu::adapter_summary(&gpu.info),
                counts.dispatches
            );
            (masks, t.elapsed().as_secs_f64(), on)
        } else {
            let t = Instant::now();
            let masks = generate_channels(&s, a.channels, threads).map_err(|e| user_error(&e))?;
            (
                masks,
                t.elapsed().as_secs_f64(),
                format!("{threads} thread(s)"),
            )
        };
    let files = mask_file::write(OUT, &a.out, &masks, a.bits)?;
    println!(
        "{} {} mask, {} channel(s), {} ranks each in {secs:.3} s on {on} -> {}{}",
        s.shape(),
        s.kind().name(),
        masks.len(),
        s.shape().pixels(),
        files[0],
        if files.len() > 1 {
            format!(" (+{} slices)", files.len() - 1)
        } else {
            String::new()
        }
    );
    Ok(())
}
