//! `trace`: ray-trace a scene with N-dimensional samples, or explain what it asks for.

use crate::common::{check_out_dir, open_gpu, save_png};
use crate::flags::TraceArgs;
use crate::flags::names::{OUT, SAMPLER, SIZE, SPP};
use crate::flags::user_error;
use anyhow::{Result, anyhow, bail};
use std::time::Instant;

/// The most sample values one `trace` run may hold in memory (about 1 GiB of f32).
const MAX_TRACE_VALUES: usize = 1 << 28;

/// Traces a scene, or explains it.
///
/// # Errors
/// Bad options, an unknown scene, no adapter, an unwritable output.
pub fn run(a: &TraceArgs) -> Result<()> {
    let scene = poisson_trace::load(&a.scene).map_err(|e| anyhow!("{e}"))?;
    let layout = scene.layout();
    if a.explain {
        let effects: Vec<&str> = scene.effects().iter().map(|e| e.name()).collect();
        if a.json {
            println!(
                "{}",
                serde_json::json!({"effects": effects, "sample_dim": layout.dim})
            );
        } else {
            println!("effects: {}", effects.join(", "));
            println!("sample_dim: {}", layout.dim);
        }
        return Ok(());
    }
    let kind: poisson_trace::SamplerKind = a.sampler.parse().map_err(|e| user_error(&e))?;
    if a.spp == 0 || a.spp > 4096 {
        bail!("{SPP} must be between 1 and 4096, got {}", a.spp);
    }
    let (w, h) = a.size;
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        bail!("{SIZE} must be between 1x1 and 8192x8192, got {w}x{h}");
    }
    let values = (w as usize) * (h as usize) * a.spp * layout.dim;
    if values > MAX_TRACE_VALUES {
        bail!(
            "{SPP} {} at {SIZE} {w}x{h} needs {values} sample values in {}D, over {MAX_TRACE_VALUES}: lower one of them",
            a.spp,
            layout.dim
        );
    }
    check_out_dir(OUT, &a.out)?;
    let t = Instant::now();
    let samples = poisson_trace::samples(kind, (w * h) as usize, a.spp, layout.dim, a.seed)
        .map_err(|e| anyhow!("{SAMPLER} {}: {e}", a.sampler))?;
    let t_samples = t.elapsed().as_secs_f64();
    let packed = poisson_trace::pack(&scene, w, h);
    let frame = poisson_trace::Frame {
        width: w,
        height: h,
        spp: a.spp,
        dim: layout.dim,
    };
    let t = Instant::now();
    let pixels = if a.cpu {
        poisson_trace::render_cpu(&packed, &samples, frame)
    } else {
        let gpu = open_gpu(a.adapter.as_deref())?;
        poisson_trace::render_gpu(&gpu, &packed, &samples, frame).map_err(|e| user_error(&e))?
    };
    let t_render = t.elapsed().as_secs_f64();
    save_png(OUT, &a.out, &poisson_trace::to_image(&pixels, w, h))?;
    eprintln!(
        "traced {} ({}D samples, {}) at {w}x{h}, {} spp: samples {t_samples:.3} s, render {t_render:.3} s ({}) -> {}",
        a.scene,
        layout.dim,
        a.sampler,
        a.spp,
        if a.cpu { "CPU twin" } else { "GPU" },
        a.out
    );
    Ok(())
}
