//! `render` and `demo`: sets to PNG through the GPU layer.

use crate::args::{BenchGpuArgs, DemoArgs, DrawArgs, RenderArgs, TraceArgs, parse_bounds};
use crate::commands::{check_out_dir, timed};
use crate::output::write_atomic;
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::{Params, PointSet, ShapeKind, io};
use poisson_gpu::spectrum::{periodogram, periodogram_gpu, to_fixed};
use poisson_gpu::{Gpu, PointRenderer, RenderOptions, View, plot, project};
use std::time::Instant;

/// Opens the device, naming `--adapter` in the error when it was given.
fn open_gpu(adapter: Option<&str>) -> Result<Gpu> {
    Gpu::new(adapter).map_err(|e| match adapter {
        Some(a) => anyhow!("--adapter {a:?}: {e}"),
        None => anyhow!(e),
    })
}

fn save_png(flag: &str, path: &str, img: &image::RgbaImage) -> Result<()> {
    write_atomic(path, |w| {
        let mut buf = std::io::Cursor::new(Vec::new());
        img.write_to(&mut buf, image::ImageFormat::Png)
            .with_context(|| format!("{flag} {path:?}: PNG encoding failed"))?;
        w.write_all(buf.get_ref())?;
        Ok(())
    })
}

fn options(d: &DrawArgs, radius: f64) -> RenderOptions {
    RenderOptions {
        width: d.size.0,
        height: d.size.1,
        style: d.style,
        theme: d.theme,
        radius,
        ..RenderOptions::default()
    }
}

/// `render`.
///
/// # Errors
/// Bad options, unreadable input, unwritable outputs, no adapter.
pub fn render(a: &RenderArgs) -> Result<()> {
    for (flag, path) in [
        ("--out", Some(&a.out)),
        ("--spectrum", a.spectrum.as_ref()),
        ("--radial", a.radial.as_ref()),
    ] {
        if let Some(p) = path {
            check_out_dir(flag, p)?;
        }
    }
    if a.sets == 0 {
        bail!("--sets must be at least 1, got 0");
    }
    let wants_spectrum = a.spectrum.is_some() || a.radial.is_some();
    if wants_spectrum {
        poisson_gpu::spectrum::check_size(a.frequencies).map_err(|e| anyhow!(e))?;
    }
    let gpu = open_gpu(a.draw.adapter.as_deref())?;
    let (set, bounds, radius, params) = match &a.input {
        Some(file) => {
            let bytes =
                std::fs::read(file).with_context(|| format!("--input {file:?}: cannot read"))?;
            let set = io::read(&bytes, io::Format::from_path(file))
                .map_err(|e| anyhow!("--input {file:?}: {e}"))?;
            let bounds = match &a.sample.bounds {
                Some(b) => parse_bounds(b, set.dim).map_err(|e| anyhow!(e))?,
                None => bounding_box(&set),
            };
            let radius = match a.sample.radius {
                Some(r) if r.is_finite() && r > 0.0 => r,
                Some(r) => bail!("--radius must be a finite number > 0, got {r}"),
                None => poisson_core::min_distance(&set.coords, set.dim, None).unwrap_or(0.01),
            };
            (set, bounds, radius, None)
        }
        None => {
            let params = a.sample.params().map_err(|e| anyhow!(e))?;
            let (i, j) = a.axes;
            if params.dim > 1 && (i >= params.dim || j >= params.dim || i == j) {
                bail!(
                    "--axes must be two different axes below {}, got {i},{j}",
                    params.dim
                );
            }
            let (set, secs) = timed(&params)?;
            eprintln!("generated {} samples in {secs:.4} s", set.len());
            (set, params.bounds(), params.radius, Some(params))
        }
    };
    let points = project(&set, a.axes).map_err(|e| anyhow!(e))?;
    let (i, j) = if set.dim == 1 { (0, 0) } else { a.axes };
    let (lo, hi) = (
        [bounds[i].0, if set.dim == 1 { 0.0 } else { bounds[j].0 }],
        [bounds[i].1, if set.dim == 1 { 1.0 } else { bounds[j].1 }],
    );
    let view = View::fit(lo, hi, a.draw.size.0, a.draw.size.1, 0.02);
    let mut opts = options(&a.draw, radius);
    opts.by_order = a.order;
    if a.grid {
        opts.grid = Some(radius / (set.dim as f64).sqrt());
        opts.grid_origin = lo;
    }
    let t = Instant::now();
    let img = PointRenderer::render(&gpu, &points, &view, &opts).map_err(|e| anyhow!(e))?;
    save_png("--out", &a.out, &img)?;
    eprintln!(
        "rendered {} points to {} ({}x{}) in {:.3} s on {}",
        points.len(),
        a.out,
        img.width(),
        img.height(),
        t.elapsed().as_secs_f64(),
        poisson_gpu::adapter_summary(&gpu.info)
    );
    if wants_spectrum {
        let mut sets = vec![to_fixed(&points, [(lo[0], hi[0]), (lo[1], hi[1])])];
        if let Some(params) = &params {
            for m in 1..a.sets {
                let p = Params {
                    seed: params.seed.wrapping_add(m as u64),
                    ..params.clone()
                };
                let (s, _) = timed(&p)?;
                let pts = project(&s, a.axes).map_err(|e| anyhow!(e))?;
                sets.push(to_fixed(&pts, [(lo[0], hi[0]), (lo[1], hi[1])]));
            }
        }
        let t = Instant::now();
        let spec = if a.cpu_spectrum {
            periodogram(&sets, a.frequencies)
        } else {
            periodogram_gpu(&gpu, &sets, a.frequencies)
        }
        .map_err(|e| anyhow!(e))?;
        eprintln!(
            "spectrum of {} set(s), {}x{} frequencies in {:.3} s on the {}",
            sets.len(),
            a.frequencies,
            a.frequencies,
            t.elapsed().as_secs_f64(),
            if a.cpu_spectrum { "CPU" } else { "GPU" }
        );
        if let Some(path) = &a.spectrum {
            save_png("--spectrum", path, &spec.image())?;
        }
        if let Some(path) = &a.radial {
            save_png(
                "--radial",
                path,
                &plot::radial_plot(&spec.radial_mean(), 640, 320, 3.0),
            )?;
        }
    }
    Ok(())
}

fn bounding_box(set: &PointSet) -> Vec<(f64, f64)> {
    (0..set.dim)
        .map(|a| {
            let (lo, hi) = set
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p[a]), hi.max(p[a]))
                });
            if lo.is_finite() && hi > lo {
                (lo, hi)
            } else {
                (0.0, 1.0)
            }
        })
        .collect()
}

/// The seed paper's four pictures: (file, shape, radius). On the unit square, Bridson at
/// r = 0.00707 gives about 12.5k samples and its inscribed circle about 9.8k; r = 0.005
/// gives about 24.9k and 19.6k (the report's 9832, 12480, 19607, 24900).
pub const DEMO: [(&str, ShapeKind, f64); 4] = [
    ("circle-9.8k.png", ShapeKind::Ball, 0.007_07),
    ("rectangle-12.5k.png", ShapeKind::Box, 0.007_07),
    ("circle-19.6k.png", ShapeKind::Ball, 0.005),
    ("rectangle-24.9k.png", ShapeKind::Box, 0.005),
];

/// `demo`.
///
/// # Errors
/// An unwritable directory, no adapter.
pub fn demo(a: &DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("--out {:?}: cannot create the directory", a.out))?;
    let gpu = open_gpu(a.draw.adapter.as_deref())?;
    for (name, shape, radius) in DEMO {
        let params = Params {
            radius,
            shape,
            seed: a.seed,
            ..Params::default()
        };
        let (set, secs) = timed(&params)?;
        let points = project(&set, (0, 1)).map_err(|e| anyhow!(e))?;
        let view = View::fit([0.0, 0.0], [1.0, 1.0], a.draw.size.0, a.draw.size.1, 0.02);
        let t = Instant::now();
        let img = PointRenderer::render(&gpu, &points, &view, &options(&a.draw, radius))
            .map_err(|e| anyhow!(e))?;
        let path = std::path::Path::new(&a.out).join(name);
        let path = path.to_string_lossy();
        save_png("--out", &path, &img)?;
        let shape = if shape == ShapeKind::Ball {
            "circle"
        } else {
            "rectangle"
        };
        println!(
            "{shape}: {} samples, generation {secs:.4} s, drawing {:.3} s -> {path}",
            set.len(),
            t.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

fn parse_list(flag: &str, s: &str) -> Result<Vec<usize>> {
    s.split(',')
        .map(|x| {
            x.trim()
                .parse::<usize>()
                .map_err(|_| anyhow!("{flag} must be comma-separated whole numbers, got {s:?}"))
        })
        .collect()
}

fn median(mut f: impl FnMut() -> Result<()>, reps: usize) -> Result<f64> {
    f()?;
    let mut t: Vec<f64> = (0..reps.max(1))
        .map(|_| {
            let s = Instant::now();
            f().map(|()| s.elapsed().as_secs_f64())
        })
        .collect::<Result<_>>()?;
    t.sort_by(f64::total_cmp);
    Ok(t[t.len() / 2])
}

/// `bench-gpu`.
///
/// # Errors
/// Bad lists, no adapter, GPU failures.
pub fn bench_gpu(a: &BenchGpuArgs) -> Result<()> {
    let ns = parse_list("--points", &a.points)?;
    let ks = parse_list("--frequencies", &a.frequencies)?;
    let gpu = open_gpu(a.adapter.as_deref())?;
    println!("adapter: {}\n", poisson_gpu::adapter_summary(&gpu.info));
    println!(
        "| points | frequencies | GPU median s | CPU twin median s ({} threads) | CPU / GPU |",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!("|---:|---:|---:|---:|---:|");
    for &n in &ns {
        let mut rng = poisson_core::Rng::new(n as u64);
        let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
        let sets = vec![to_fixed(&pts, [(0.0, 1.0), (0.0, 1.0)])];
        for &k in &ks {
            let g = median(
                || {
                    periodogram_gpu(&gpu, &sets, k)
                        .map(|_| ())
                        .map_err(|e| anyhow!(e))
                },
                a.reps,
            )?;
            let c = median(
                || periodogram(&sets, k).map(|_| ()).map_err(|e| anyhow!(e)),
                a.reps,
            )?;
            println!("| {n} | {k}x{k} | {g:.4} | {c:.4} | {:.2}x |", c / g);
        }
    }
    if a.render_points > 0 {
        // About the requested count: Bridson at rho ~0.73 in the unit square.
        let r = (0.623 / a.render_points as f64).sqrt();
        let params = Params {
            radius: r,
            ..Params::default()
        };
        let (set, gen_s) = timed(&params)?;
        let points = project(&set, (0, 1)).map_err(|e| anyhow!(e))?;
        let (w, h) = a.render_size;
        let view = View::fit([0.0, 0.0], [1.0, 1.0], w, h, 0.02);
        let opts = RenderOptions {
            width: w,
            height: h,
            radius: r,
            ..RenderOptions::default()
        };
        let mut png = Vec::new();
        let s = median(
            || {
                let img =
                    PointRenderer::render(&gpu, &points, &view, &opts).map_err(|e| anyhow!(e))?;
                png.clear();
                img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)?;
                Ok(())
            },
            a.reps,
        )?;
        println!(
            "\npoints to PNG: {} points at {w}x{h}: median {s:.3} s (render, readback, PNG encode; {} bytes); generation took {gen_s:.3} s",
            points.len(),
            png.len()
        );
    }
    Ok(())
}

/// The most sample values one `trace` run may hold in memory (about 1 GiB of f32).
const MAX_TRACE_VALUES: usize = 1 << 28;

/// `trace`.
pub fn trace(a: &TraceArgs) -> Result<()> {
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
    let kind: poisson_trace::SamplerKind = a.sampler.parse().map_err(|e: String| anyhow!(e))?;
    if a.spp == 0 || a.spp > 4096 {
        bail!("--spp must be between 1 and 4096, got {}", a.spp);
    }
    let (w, h) = a.size;
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        bail!("--size must be between 1x1 and 8192x8192, got {w}x{h}");
    }
    let values = (w as usize) * (h as usize) * a.spp * layout.dim;
    if values > MAX_TRACE_VALUES {
        bail!(
            "--spp {} at --size {w}x{h} needs {values} sample values in {}D, over {MAX_TRACE_VALUES}: lower one of them",
            a.spp,
            layout.dim
        );
    }
    check_out_dir("--out", &a.out)?;
    let t = Instant::now();
    let samples = poisson_trace::samples(kind, (w * h) as usize, a.spp, layout.dim, a.seed)
        .map_err(|e| anyhow!("--sampler {}: {e}", a.sampler))?;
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
        poisson_trace::render_gpu(&gpu, &packed, &samples, frame).map_err(|e| anyhow!(e))?
    };
    let t_render = t.elapsed().as_secs_f64();
    save_png("--out", &a.out, &poisson_trace::to_image(&pixels, w, h))?;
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
