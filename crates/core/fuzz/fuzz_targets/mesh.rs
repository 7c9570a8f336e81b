//! Fuzzes the mesh readers (OBJ, PLY, STL, and sniffing the format) and, on whatever they
//! accept, the mesh sampler and its measures: no panic, no hang, and every set exact.
#![no_main]

use libfuzzer_sys::fuzz_target;
use poisson_core::{Params, Spacing};
use poisson_core::mesh::MeshSampler;
use poisson_io::read_mesh;

fuzz_target!(|data: &[u8]| {
    let Some((&first, bytes)) = data.split_first() else {
        return;
    };
    let name = ["m.obj", "m.ply", "m.stl", "m"][usize::from(first % 4)];
    let Ok(mesh) = read_mesh(bytes, name) else {
        return;
    };
    assert!(mesh.area() > 0.0 && mesh.area().is_finite());
    // A radius that gives at most a few thousand samples.
    let r = (mesh.area() / 2000.0).sqrt().max(mesh.scale() * 1e-6) * (1.0 + f64::from(first >> 2));
    let params = Params::surface(Spacing::Radius(r))
        .with_k(3)
        .with_memory_budget(4 << 20);
    let Ok(set) = MeshSampler::new(&mesh, &params).and_then(|s| s.generate()) else {
        return;
    };
    assert_eq!(set.points.len(), set.faces.len());
    let flat: Vec<f64> = set.points.iter().flatten().copied().collect();
    if let Some(d) = poisson_measure::min_distance(&flat, 3, None) {
        assert!(d >= r, "a pair at {d} under r = {r}");
    }
    for ((p, &f), uv) in set.points.iter().zip(&set.faces).zip(&set.barycentric) {
        let q = mesh.point(f as usize, uv[0], uv[1]).expect("a face of the mesh");
        assert_eq!(p, &q);
    }
    let _ = poisson_measure::mesh_stats(&mesh, &set.points, r, 256);
});
