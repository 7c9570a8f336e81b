//! Maximal sets on meshes: no pair under r, and no point of the surface farther than r from
//! a sample, on smooth, sharp, sliver and holed meshes; exact counts that keep both; the same
//! bits for any thread count.

use poisson_core::mesh::{Mesh, MeshSampler, MeshSamples};
use poisson_core::{Algorithm, Params, Spacing};

mod shapes;
use shapes::{Soup, cube, fold, join, lin, sheet, sphere};

fn mesh(soup: Soup) -> Mesh {
    Mesh::new(soup.0, soup.1).expect("a valid mesh")
}

fn maximal(mesh: &Mesh, spacing: Spacing, seed: u64, threads: usize) -> MeshSamples {
    let params = Params::surface(spacing)
        .with_seed(seed)
        .with_threads(threads)
        .with_algorithm(Algorithm::Maximal);
    MeshSampler::new(mesh, &params)
        .expect("a surface takes maximal")
        .generate()
        .expect("a run")
}

/// The nearest sample's squared distance from `p`, by a scan.
fn nearest2(points: &[[f64; 3]], p: &[f64; 3]) -> f64 {
    points
        .iter()
        .map(|q| (0..3).map(|a| (p[a] - q[a]) * (p[a] - q[a])).sum::<f64>())
        .fold(f64::INFINITY, f64::min)
}

/// Both rules, checked by scans independent of the sampler: no pair under r; every vertex,
/// a lattice of 66 barycentric points on every triangle, and random probes within r of a
/// sample.
fn check_maximal(mesh: &Mesh, set: &MeshSamples, r: f64) {
    let pts = &set.points;
    for (i, p) in pts.iter().enumerate() {
        let others = [&pts[..i], &pts[i + 1..]].concat();
        assert!(
            nearest2(&others, p) >= r * r,
            "sample {i} has a neighbour under r"
        );
    }
    let mut probes: Vec<[f64; 3]> = Vec::new();
    for &t in mesh.live() {
        // The lattice holds the triangle's corners (the vertices that are in use).
        for i in 0..=10 {
            for j in 0..=10 - i {
                let (u, v) = (f64::from(i) / 10.0, f64::from(j) / 10.0);
                probes.push(mesh.point(t as usize, u, v).expect("a triangle"));
            }
        }
    }
    probes.extend(mesh.random_points(20 * pts.len(), 9));
    for p in &probes {
        let d2 = nearest2(pts, p);
        assert!(
            d2 <= r * r,
            "({}, {}, {}) is {} from every sample, r = {r}",
            p[0],
            p[1],
            p[2],
            d2.sqrt()
        );
    }
}

/// A 1 x 1 sheet with a square hole of side 0.4 in its middle (its cells cut out).
fn holed_sheet() -> Soup {
    let (v, t) = sheet(&lin(0.0, 1.0, 11), &lin(0.0, 1.0, 11), 0.0);
    let t = t
        .into_iter()
        .filter(|tri| {
            let c = [0, 1].map(|a| tri.iter().map(|&i| v[i as usize][a]).sum::<f64>() / 3.0);
            !(c.iter().all(|x| (0.3..0.7).contains(x)))
        })
        .collect();
    (v, t)
}

/// Slivers: a fan of triangles 1e-4 wide around a point, and a needle 1 long and 1e-6 wide.
fn slivers() -> Soup {
    let mut v = vec![[0.0, 0.0, 0.0]];
    let mut t = Vec::new();
    for i in 0..40 {
        let a = f64::from(i) * 1e-4;
        v.push([libm::cos(a), libm::sin(a), 0.0]);
        if i > 0 {
            t.push([0, i as u32, i as u32 + 1]);
        }
    }
    let needle = (
        vec![[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.5, 1e-6, 1.0]],
        vec![[0, 1, 2]],
    );
    join((v, t), needle)
}

#[test]
fn maximal_sets_cover_smooth_sharp_sliver_and_holed_meshes() {
    let cases: [(&str, Soup, f64); 5] = [
        ("sphere", sphere(1.0, 24, 48), 0.12),
        ("cube", cube(), 0.07),
        ("fold", fold(0.05), 0.06),
        ("holed sheet", holed_sheet(), 0.04),
        ("slivers", slivers(), 0.03),
    ];
    for (name, soup, r) in cases {
        let m = mesh(soup);
        let set = maximal(&m, Spacing::Radius(r), 3, 1);
        assert!(set.points.len() > 20, "{name}: {}", set.points.len());
        check_maximal(&m, &set, r);
        // Each sample lies on its triangle at its barycentrics.
        for ((p, &f), &[u, v]) in set.points.iter().zip(&set.faces).zip(&set.barycentric) {
            assert!(
                u >= 0.0 && v >= 0.0 && u + v <= 1.0 + 1e-12,
                "{name}: ({u}, {v})"
            );
            assert_eq!(m.point(f as usize, u, v), Some(*p), "{name}");
        }
    }
}

#[test]
fn a_maximal_set_packs_closer_than_dart_throwing() {
    let m = mesh(sphere(1.0, 40, 80));
    let r = 0.05;
    let full = maximal(&m, Spacing::Radius(r), 5, 1);
    let darts = MeshSampler::new(&m, &Params::surface(Spacing::Radius(r)).with_seed(5))
        .unwrap()
        .generate()
        .unwrap();
    // Maximal sets hold about 20% more samples than k = 10 dart throwing.
    let ratio = full.points.len() as f64 / darts.points.len() as f64;
    assert!((1.05..1.35).contains(&ratio), "{ratio}");
}

#[test]
fn a_maximal_count_is_exact_and_keeps_both_rules() {
    let m = mesh(sphere(1.0, 24, 48));
    for n in [300, 1000, 1001] {
        let set = maximal(&m, Spacing::Count(n), 2, 1);
        assert_eq!(set.points.len(), n);
        assert_eq!(set.faces.len(), n);
        assert_eq!(set.barycentric.len(), n);
        let r = set.achieved.radius;
        check_maximal(&m, &set, r);
        let rho = r / (2.0 * m.area() / (3f64.sqrt() * n as f64)).sqrt();
        assert!(rho > 0.75, "rho {rho} at {n}");
    }
}

#[test]
fn maximal_sets_have_the_same_bits_on_any_thread_count() {
    let m = mesh(sphere(1.0, 80, 160));
    for spacing in [Spacing::Radius(0.02), Spacing::Count(20_000)] {
        let one = maximal(&m, spacing.clone(), 11, 1);
        for threads in [2, 3] {
            assert_eq!(
                maximal(&m, spacing.clone(), 11, threads),
                one,
                "{threads} threads"
            );
        }
    }
}

#[test]
fn maximal_refuses_what_it_cannot_keep() {
    let m = mesh(sphere(1.0, 12, 24));
    let params = Params::surface(Spacing::VertexRadii(vec![0.1; m.vertices().len()]))
        .with_algorithm(Algorithm::Maximal);
    let err = MeshSampler::new(&m, &params)
        .unwrap()
        .generate()
        .unwrap_err();
    assert!(err.to_string().contains("maximal"), "{err}");
    let params = Params::surface(Spacing::Radius(0.1)).with_algorithm(Algorithm::Phases);
    let err = MeshSampler::new(&m, &params).unwrap_err();
    assert_eq!(err.parameter(), Some("algorithm"));
}
