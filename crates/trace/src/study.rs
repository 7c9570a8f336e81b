//! What accuracy costs in time, for images: RMSE against a high-spp reference for each
//! sampler, against spp and against wall time (sample generation plus rendering).

use crate::gpu_layout::pack;
use crate::render::{Frame, render_cpu};
use crate::sampling::{SamplerKind, samples};
use crate::scene::load;
use std::fmt::Write as _;
use std::time::Instant;

/// One measured point.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Scene name.
    pub scene: &'static str,
    /// Sample dimension.
    pub dim: usize,
    /// Sampler name.
    pub sampler: &'static str,
    /// Samples per pixel.
    pub spp: usize,
    /// RMSE against the reference (linear RGB, mean over seeds).
    pub rmse: f64,
    /// Seconds to make the samples (mean over seeds).
    pub sample_s: f64,
    /// Seconds to render on the CPU twin (mean over seeds).
    pub render_s: f64,
}

/// The study's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Samples per pixel to measure.
    pub spps: Vec<usize>,
    /// Samples per pixel of the reference (uniform random).
    pub reference_spp: usize,
    /// Seeds per point.
    pub seeds: u64,
}

impl Config {
    /// The documented study.
    #[must_use]
    pub fn full() -> Self {
        Self {
            width: 96,
            height: 72,
            spps: vec![1, 4, 16, 64, 256],
            reference_spp: 8192,
            seeds: 3,
        }
    }

    /// A few seconds.
    #[must_use]
    pub fn quick() -> Self {
        Self {
            width: 32,
            height: 24,
            spps: vec![1, 4, 16],
            reference_spp: 128,
            seeds: 1,
        }
    }
}

fn rmse(a: &[[f32; 4]], b: &[[f32; 4]]) -> f64 {
    let s: f64 = a
        .iter()
        .zip(b)
        .map(|(p, q)| (0..3).map(|i| f64::from(p[i] - q[i]).powi(2)).sum::<f64>())
        .sum();
    (s / (3 * a.len()).max(1) as f64).sqrt()
}

/// Why the trace study could not run or be written.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A shipped scene did not parse.
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    /// A sample set could not be made.
    #[error(transparent)]
    Sampling(#[from] poisson_core::Error),
    /// A file or the output directory could not be written (or a chart encoded).
    #[error("{}: {source}", path.display())]
    File {
        /// The file or directory.
        path: std::path::PathBuf,
        /// What failed.
        source: std::io::Error,
    },
}

/// Runs the study over the shipped scenes and every sampler.
///
/// # Errors
/// [`StudyError`] when a scene or a sample set cannot be made.
pub fn run(cfg: &Config, progress: &mut dyn FnMut(&str)) -> Result<Vec<Row>, StudyError> {
    let (w, h) = (cfg.width, cfg.height);
    let pixels = (w * h) as usize;
    let mut rows = Vec::new();
    for (name, _) in crate::scene::SHIPPED {
        let scene = load(name)?;
        let dim = scene.layout().dim;
        let packed = pack(&scene, w, h);
        let frame = |spp| Frame {
            width: w,
            height: h,
            spp,
            dim,
        };
        progress(&format!("{name}: reference at {} spp", cfg.reference_spp));
        // The reference in passes of at most 256 spp, averaged, to bound memory.
        let passes = cfg.reference_spp.div_ceil(256).max(1);
        let per = cfg.reference_spp.div_ceil(passes);
        let mut reference = vec![[0.0f32; 4]; pixels];
        for pass in 0..passes {
            let s = samples(SamplerKind::Random, pixels, per, dim, 1000 + pass as u64)?;
            let img = render_cpu(&packed, &s, frame(per));
            for (r, p) in reference.iter_mut().zip(&img) {
                for i in 0..4 {
                    r[i] += p[i] / passes as f32;
                }
            }
        }
        for kind in SamplerKind::ALL {
            for &spp in &cfg.spps {
                progress(&format!("{name}: {} at {spp} spp", kind.name()));
                let (mut e, mut ts, mut tr) = (0.0, 0.0, 0.0);
                for seed in 0..cfg.seeds {
                    let t = Instant::now();
                    let s = samples(kind, pixels, spp, dim, seed + 1)?;
                    ts += t.elapsed().as_secs_f64();
                    let t = Instant::now();
                    let img = render_cpu(&packed, &s, frame(spp));
                    tr += t.elapsed().as_secs_f64();
                    e += rmse(&img, &reference);
                }
                let n = cfg.seeds as f64;
                rows.push(Row {
                    scene: name,
                    dim,
                    sampler: kind.name(),
                    spp,
                    rmse: e / n,
                    sample_s: ts / n,
                    render_s: tr / n,
                });
            }
        }
    }
    Ok(rows)
}

/// The CSV of the rows, with a header naming each column.
#[must_use]
pub fn csv(rows: &[Row]) -> String {
    let mut s = String::from("scene,sample_dim,sampler,spp,rmse,sample_s,render_s\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{:.6e},{:.6e},{:.6e}",
            r.scene, r.dim, r.sampler, r.spp, r.rmse, r.sample_s, r.render_s
        );
    }
    s
}

/// The markdown summary: one table per scene, RMSE relative to uniform random at equal spp.
#[must_use]
pub fn summary(rows: &[Row], cfg: &Config, command: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# What accuracy costs in time, for images\n");
    let _ = writeln!(
        s,
        "Made by `{command}`: each shipped scene at {}x{}, RMSE (linear RGB) against a \
         {}-spp uniform-random reference, mean of {} seed(s); time is sample generation plus \
         rendering on the CPU twin (the GPU shader gives the same image: \
         `tests/tests/trace.rs`). Raw rows: `trace.csv`.\n",
        cfg.width, cfg.height, cfg.reference_spp, cfg.seeds
    );
    let _ = writeln!(s, "![RMSE against spp](rmse_spp.png)\n");
    let _ = writeln!(s, "![RMSE against time](rmse_time.png)\n");
    let mut scenes: Vec<&str> = rows.iter().map(|r| r.scene).collect();
    scenes.dedup();
    for sc in scenes {
        let dim = rows.iter().find(|r| r.scene == sc).map_or(0, |r| r.dim);
        let _ = writeln!(s, "## {sc} (sample dimension {dim})\n");
        let _ = writeln!(
            s,
            "| sampler | spp | RMSE | RMSE / random | samples (s) | render (s) |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for r in rows.iter().filter(|r| r.scene == sc) {
            let random = rows
                .iter()
                .find(|q| q.scene == sc && q.sampler == "random" && q.spp == r.spp)
                .map_or(f64::NAN, |q| q.rmse);
            let _ = writeln!(
                s,
                "| {} | {} | {:.4} | {:.2} | {:.4} | {:.4} |",
                r.sampler,
                r.spp,
                r.rmse,
                r.rmse / random,
                r.sample_s,
                r.render_s
            );
        }
        let _ = writeln!(s);
    }
    s
}

/// The study's charts: RMSE against spp and against wall time, one panel per scene.
fn charts(rows: &[Row]) -> (image::RgbImage, image::RgbImage) {
    use poisson_plot::chart::{Chart, Mark, Scale, grid};
    let mut spp_charts = Vec::new();
    let mut time_charts = Vec::new();
    let mut scenes: Vec<&str> = rows.iter().map(|r| r.scene).collect();
    scenes.dedup();
    for sc in &scenes {
        let dim = rows.iter().find(|r| r.scene == *sc).map_or(0, |r| r.dim);
        let mut by_spp = Chart::new(
            &format!("{sc} ({dim}D samples): RMSE against spp"),
            "samples per pixel",
            "RMSE",
            Scale::Log,
            Scale::Log,
        );
        let mut by_time = Chart::new(
            &format!("{sc} ({dim}D samples): RMSE against time"),
            "seconds (samples + render)",
            "RMSE",
            Scale::Log,
            Scale::Log,
        );
        for kind in SamplerKind::ALL {
            let pts: Vec<&Row> = rows
                .iter()
                .filter(|r| r.scene == *sc && r.sampler == kind.name())
                .collect();
            by_spp.add(
                kind.name(),
                pts.iter().map(|r| (r.spp as f64, r.rmse)).collect(),
                Mark::LineDots,
            );
            by_time.add(
                kind.name(),
                pts.iter()
                    .map(|r| (r.sample_s + r.render_s, r.rmse))
                    .collect(),
                Mark::LineDots,
            );
        }
        spp_charts.push(by_spp);
        time_charts.push(by_time);
    }
    (
        grid(&spp_charts, 2, 620, 420),
        grid(&time_charts, 2, 620, 420),
    )
}

/// Writes `trace.csv`, `rmse_spp.png`, `rmse_time.png` and `summary.md` into `dir` (created
/// if missing), each atomically; returns the files written. `command` is quoted in the
/// summary as the way to rerun it.
///
/// # Errors
/// [`StudyError::File`] naming the file or directory that could not be written.
pub fn write(
    rows: &[Row],
    cfg: &Config,
    dir: &std::path::Path,
    command: &str,
) -> Result<Vec<std::path::PathBuf>, StudyError> {
    let file = |path: &std::path::Path| {
        let path = path.to_path_buf();
        move |source| StudyError::File { path, source }
    };
    std::fs::create_dir_all(dir).map_err(file(dir))?;
    let (spp, time) = charts(rows);
    let png = |img: &image::RgbImage| {
        poisson_plot::png::to_bytes(img)
            .map_err(std::io::Error::other)
            .map_err(file(dir))
    };
    let files = [
        ("trace.csv", csv(rows).into_bytes()),
        ("rmse_spp.png", png(&spp)?),
        ("rmse_time.png", png(&time)?),
        ("summary.md", summary(rows, cfg, command).into_bytes()),
    ];
    let mut written = Vec::new();
    for (name, bytes) in &files {
        let path = dir.join(name);
        poisson_io::write_file_atomic(&path, bytes).map_err(file(&path))?;
        written.push(path);
    }
    Ok(written)
}
