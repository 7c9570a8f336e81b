//! `generate --mesh`, `stats --mesh` and `render --mesh`: sets on the surface of a triangle
//! mesh.

use crate::common::{
    check_out_dir, check_radius, fmt_min_distance, fmt_opt, save_png, write_atomic,
};
use crate::flags::names::{DEVICE, FORMAT, MESH, OUT, RADIUS};
use crate::flags::{
    Device, GenerateArgs, OutFormat, RenderArgs, StatsArgs, mesh_sampler, read_mesh, user_error,
};
use anyhow::{Context, Result, anyhow, bail};
use poisson_gpu::Style;
use poisson_gpu::render::surface::{Camera, SurfaceOptions, SurfaceRenderer};
use poisson_io::{self as io, Format, SurfaceFormat};
use std::time::Instant;

/// `generate --mesh FILE`: the set, written as CSV, JSON, `.npy` or PLY, and its summary.
///
/// # Errors
/// Bad parameters or mesh, an unwritable output.
pub fn generate(a: &GenerateArgs, file: &str) -> Result<()> {
    if a.device.device == Device::Gpu {
        bail!("{DEVICE} gpu does not apply with {MESH}: sets on a mesh are made on the CPU");
    }
    let format = match (a.format, &a.out) {
        (Some(f), _) => f,
        (None, Some(out)) => OutFormat::from_path(out).unwrap_or(OutFormat::Points(Format::Csv)),
        (None, None) => OutFormat::Points(Format::Csv),
    };
    let format = match format {
        OutFormat::Points(f) => SurfaceFormat::Points(f),
        OutFormat::Ply => SurfaceFormat::Ply,
        OutFormat::Svg => {
            bail!("{FORMAT} svg draws 2D sets; a set on a mesh is 3D (csv, json, npy or ply)")
        }
    };
    if let Some(out) = &a.out {
        check_out_dir(OUT, out)?;
    }
    let read = read_mesh(file)?;
    let mesh = &read.mesh;
    let sampler = mesh_sampler(&a.sample, &read, a.surface.face_weights.as_deref())?;
    let t = Instant::now();
    let mut set = sampler.generate().map_err(|e| user_error(&e))?;
    let secs = t.elapsed().as_secs_f64();
    if a.plot.order == crate::flags::SetOrder::Tour {
        let coords: Vec<f64> = set.points.iter().flatten().copied().collect();
        set.permute(&super::plot::tour_order(&coords, 3, a.sample.threads)?);
    }
    let write = |w: &mut dyn std::io::Write| {
        io::write_surface(&set, format, a.surface.with_faces, w).map_err(anyhow::Error::from)
    };
    match &a.out {
        Some(out) => write_atomic(OUT, out, write)?,
        None => write(&mut std::io::stdout().lock()).context("writing to stdout")?,
    }
    let n = set.points.len();
    let rho = fmt_opt(poisson_measure::rho(set.achieved.radius, n, mesh.area(), 2));
    let radius = match a.sample.count {
        Some(_) if a.sample.field.density.is_none() => {
            format!("radius achieved {}, rho = {rho}", set.achieved.radius)
        }
        _ if a.sample.radius.is_none() => format!("radius field from {}", set.achieved.radius),
        _ => format!("rho = {rho}"),
    };
    eprintln!(
        "generated {n} samples on {} triangles ({} degenerate, ignored; area {:.6}) in {secs:.4} \
         s ({:.0} samples/s, {} darts), {radius}",
        mesh.triangles().len(),
        mesh.degenerate(),
        mesh.area(),
        n as f64 / secs.max(1e-12),
        set.darts,
    );
    Ok(())
}

/// `render --mesh M`: the set (generated on the mesh, or `--input`) drawn on the shaded mesh.
///
/// # Errors
/// Bad parameters, an unreadable file or mesh, an unwritable output.
pub fn render(a: &RenderArgs, gpu: &poisson_gpu::Gpu, file: &str) -> Result<()> {
    let read = read_mesh(file)?;
    let mesh = &read.mesh;
    let (points, radius) = match &a.input {
        Some(input) => {
            let points = read_surface_points(input)?;
            let flat: Vec<f64> = points.iter().flatten().copied().collect();
            let radius = match &a.sample.radius {
                Some(r) => r.smallest(),
                None => poisson_measure::min_distance(&flat, 3, None).unwrap_or(0.01),
            };
            (points, radius)
        }
        None => {
            let set = mesh_sampler(&a.sample, &read, None)?
                .generate()
                .map_err(|e| user_error(&e))?;
            (set.points, set.achieved.radius)
        }
    };
    let b = mesh.bounds();
    let camera = Camera::fit(b.min, b.max);
    let (width, height) = a.draw.size;
    // A sample's disk (r / 2) in pixels at the target's distance; dots are smaller, so the
    // surface shows between them.
    let px = 0.5 * radius as f32 * height as f32 / (2.0 * camera.distance * 0.35f32.tan());
    let dot_px = match a.draw.style {
        Style::Disks => px,
        Style::Dots => (0.55 * px).max(1.0),
    };
    let opts = SurfaceOptions {
        width,
        height,
        theme: a.draw.theme,
        dot_px,
    };
    let t = Instant::now();
    let img = SurfaceRenderer::render(
        gpu,
        mesh.vertices(),
        mesh.triangles(),
        &points,
        &camera,
        &opts,
    )
    .map_err(|e| user_error(&e))?;
    save_png(OUT, &a.out, &img)?;
    eprintln!(
        "rendered {} points on {} triangles to {} ({width}x{height}) in {:.3} s on {}",
        points.len(),
        mesh.triangles().len(),
        a.out,
        t.elapsed().as_secs_f64(),
        poisson_gpu::adapter_summary(&gpu.info)
    );
    Ok(())
}

/// A set on a mesh from a point file (CSV, JSON, `.npy` or PLY; 3 columns, or 6 with faces).
fn read_surface_points(path: &str) -> Result<Vec<[f64; 3]>> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {path:?}"))?;
    let set = if path.to_ascii_lowercase().ends_with(".ply") {
        io::read_ply_points(&bytes)
    } else {
        io::read(&bytes, Format::from_path(path))
    }
    .map_err(|e| anyhow!("{path:?}: {e}"))?;
    // A file written with --with-faces has x, y, z, face, u, v.
    match set.dim {
        3 | 6 => Ok(set
            .coords
            .chunks_exact(set.dim)
            .map(|p| [p[0], p[1], p[2]])
            .collect()),
        d => bail!("{path:?}: points on a mesh have 3 coordinates (6 with faces), got {d}"),
    }
}

/// `stats FILE --mesh M --radius R`: the measures of a set on a mesh.
///
/// # Errors
/// Bad parameters, an unreadable file or mesh.
pub fn stats(a: &StatsArgs, file: &str) -> Result<()> {
    let radius = match &a.radius {
        Some(r) if r.0.len() == 1 => r.smallest(),
        Some(_) => bail!("{RADIUS}: one radius on a mesh (a surface has no axes of its own)"),
        None => bail!("{RADIUS} is required with {MESH}: the distance the set was made at"),
    };
    check_radius(radius)?;
    let mesh = read_mesh(file)?.mesh;
    let points = read_surface_points(&a.file)?;
    let st = poisson_measure::mesh_stats(&mesh, &points, radius, a.probes)
        .map_err(|e| user_error(&e))?;
    if a.json {
        println!("{}", st.to_json());
        return Ok(());
    }
    println!("count: {}", st.count);
    println!(
        "mesh: {} triangles ({} degenerate), area {}",
        st.triangles, st.degenerate_triangles, st.area
    );
    println!("min_distance: {}", fmt_min_distance(st.min_distance));
    println!("pairs_closer_than_radius: {}", st.pairs_closer_than_radius);
    println!("rho: {}", fmt_opt(st.rho));
    println!("uncovered_fraction: {:.6}", st.uncovered_fraction);
    println!(
        "largest_gap: {} ({} r; probe estimate, {} probes)",
        fmt_opt(st.largest_gap),
        fmt_opt(st.largest_gap.map(|g| g / radius)),
        st.probes
    );
    Ok(())
}
