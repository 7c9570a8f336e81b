//! Densities on meshes as people have them: for each mesh file given, the local counts of a
//! set under `--density curvature`, a picture through the mesh's UVs (when it has UVs and a
//! picture is given) and per-face weights, against the counts `1 / r^2` predicts over
//! patches of equal area (Pearson, [`poisson_measure::patch_fit`]), and the weighted faces'
//! share of the samples against their share of weight times area.
//!
//! `cargo bench -p poisson-benches --bench mesh_density -- MESH [MESH ...] [--picture PNG]
//! [--count N]`; each run at about N samples (default 50,000), one thread, seed 1.

use poisson_core::field::RadiusMap;
use poisson_core::mesh::{Mesh, MeshSampler, curvature_radii, face_radii, picture_radii};
use poisson_core::{Params, Spacing};
use std::sync::Arc;

/// Patches the surface is cut into.
const PATCHES: usize = 200;

fn params(spacing: Spacing) -> Params {
    Params::surface(spacing).with_seed(1).with_threads(1)
}

fn report(name: &str, what: &str, mesh: &Mesh, faces: &[u32], r: &dyn Fn(usize, [f64; 2]) -> f64) {
    let fit = poisson_measure::patch_fit(
        mesh,
        faces,
        |t| poisson_measure::inverse_square(r, t),
        PATCHES,
    )
    .expect("patches");
    println!(
        "| {name} | {what} | {} | {PATCHES} | {:.4} | {:.3} |",
        faces.len(),
        fit.pearson,
        fit.worst
    );
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let mut meshes = Vec::new();
    let mut picture = None;
    let mut count = 50_000.0;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--picture" => picture = it.next().cloned(),
            "--count" => count = it.next().and_then(|c| c.parse().ok()).unwrap_or(count),
            _ => meshes.push(a.clone()),
        }
    }
    if meshes.is_empty() {
        println!("no mesh given: cargo bench -p poisson-benches --bench mesh_density -- MESH ...");
        return;
    }
    let luma = picture.map(|p| {
        let bytes = std::fs::read(&p).expect("the picture");
        Arc::new(poisson_io::read_picture(&bytes).expect("a picture"))
    });
    println!("| mesh | density | samples | patches | Pearson | worst patch error |");
    println!("|---|---|---|---|---|---|");
    for path in &meshes {
        let bytes = std::fs::read(path).expect("the mesh");
        let file = poisson_io::read_mesh_file(&bytes, path).expect("a mesh");
        let mesh = &file.mesh;
        let name = std::path::Path::new(path)
            .file_name()
            .map_or(path.clone(), |n| n.to_string_lossy().into_owned());
        // Radii around the hexagonal spacing of `count` samples, a factor 4 apart.
        let hex = (2.0 * mesh.area() / (3f64.sqrt() * count)).sqrt();
        let map = RadiusMap::new(0.5 * hex, 2.0 * hex);
        let radii = curvature_radii(mesh, &map).expect("radii");
        let set = MeshSampler::new(mesh, &params(Spacing::VertexRadii(radii.clone())))
            .and_then(|s| s.generate())
            .expect("a set");
        let tri = mesh.triangles().to_vec();
        let r = move |t: usize, [u, v]: [f64; 2]| {
            let [a, b, c] = tri[t].map(|i| radii[i as usize]);
            (1.0 - u - v) * a + u * b + v * c
        };
        report(&name, "curvature", mesh, &set.faces, &r);
        if let (Some(luma), Some(uvs)) = (&luma, &file.uvs) {
            let uvs: Arc<[[[f64; 2]; 3]]> = uvs.clone().into();
            let field = picture_radii(mesh, luma.clone(), uvs.clone(), map).expect("field");
            let set = MeshSampler::new(mesh, &params(Spacing::Radius(map.r_min)))
                .map(|s| s.with_surface_field(field, map.r_min, map.r_max))
                .and_then(|s| s.generate())
                .expect("a set");
            let check = picture_radii(mesh, luma.clone(), uvs, map).expect("field");
            report(&name, "picture through UVs", mesh, &set.faces, &check);
        }
        // Faces whose centroid lies past the middle of the box's x weigh 4, the rest 1.
        let mid = 0.5 * (mesh.bounds().min[0] + mesh.bounds().max[0]);
        let v = mesh.vertices();
        let weights: Vec<f64> = mesh
            .triangles()
            .iter()
            .map(|t| {
                let x = t.iter().map(|&i| v[i as usize][0]).sum::<f64>() / 3.0;
                if x > mid { 4.0 } else { 1.0 }
            })
            .collect();
        let (radii, lo, hi) = face_radii(mesh, &weights, hex).expect("radii");
        let faces_r = radii.clone();
        let set = MeshSampler::new(mesh, &params(Spacing::Radius(lo)))
            .map(|s| s.with_surface_field(move |t, _| radii[t], lo, hi))
            .and_then(|s| s.generate())
            .expect("a set");
        report(
            &name,
            "face weights 1 and 4",
            mesh,
            &set.faces,
            &move |t, _| faces_r[t],
        );
        let mut heavy = [0.0; 2];
        for (&t, a) in mesh.live().iter().zip(mesh.live_areas()) {
            heavy[usize::from(weights[t as usize] == 4.0)] += weights[t as usize] * a;
        }
        let got = set
            .faces
            .iter()
            .filter(|&&f| weights[f as usize] == 4.0)
            .count() as f64
            / set.faces.len() as f64;
        let want = heavy[1] / (heavy[0] + heavy[1]);
        println!(
            "| {name} | weight-4 faces' share | {} | | {got:.4} against {want:.4} ({:+.2}%) | |",
            set.faces.len(),
            100.0 * (got / want - 1.0)
        );
    }
}
