//! Poisson-disk sets on triangle meshes: exact in 3D, on the surface, area-true, full, and the
//! same bits for any thread count.

use poisson_core::mesh::{Mesh, MeshSampler, MeshSamples};
use poisson_core::{Params, PointSet, Spacing};

mod shapes;
use shapes::{Soup, cube, fold, graded_columns, lin, sheet, sphere, torus, two_parts};

fn mesh(soup: Soup) -> Mesh {
    Mesh::new(soup.0, soup.1).expect("a valid mesh")
}

/// The description of a run on a surface at this spacing (k: the surface's default).
fn on(spacing: Spacing) -> Params {
    Params::surface(spacing)
}

fn sampler<'m>(mesh: &'m Mesh, params: &Params) -> MeshSampler<'m> {
    MeshSampler::new(mesh, params).expect("a description a surface takes")
}

fn sample(mesh: &Mesh, r: f64, seed: u64) -> MeshSamples {
    sampler(mesh, &on(Spacing::Radius(r)).with_seed(seed))
        .generate()
        .expect("a run")
}

/// The closest pair's squared distance, by a sweep along x (independent of the sampler's grid).
fn min_d2(points: &[[f64; 3]], window: f64) -> f64 {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| points[a][0].total_cmp(&points[b][0]));
    let mut best = f64::INFINITY;
    for (n, &i) in order.iter().enumerate() {
        for &j in &order[n + 1..] {
            let (p, q) = (points[i], points[j]);
            if q[0] - p[0] >= window {
                break;
            }
            let d = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
            best = best.min(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        }
    }
    best
}

/// Exactness: no pair under r, each sample on its (live) triangle at its barycentrics.
fn check_exact(mesh: &Mesh, set: &MeshSamples, r: f64) {
    assert!(set.points.len() > 10, "{} samples", set.points.len());
    assert!(
        min_d2(&set.points, r) >= r * r,
        "a pair closer than r = {r}"
    );
    let scale = mesh.scale();
    for ((p, &f), &[u, v]) in set.points.iter().zip(&set.faces).zip(&set.barycentric) {
        assert!(u >= 0.0 && v >= 0.0 && u + v <= 1.0, "({u}, {v})");
        let q = mesh.point(f as usize, u, v).expect("its face");
        let d = sub(*p, q);
        let off = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        assert!(off <= 1e-12 * scale, "{off}");
        // On the triangle's plane.
        let [a, b, c] = mesh.triangles()[f as usize].map(|i| mesh.vertices()[i as usize]);
        let (e1, e2) = (sub(b, a), sub(c, a));
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let h = sub(*p, a);
        let height = (h[0] * n[0] + h[1] * n[1] + h[2] * n[2]).abs() / len;
        assert!(height <= 1e-12 * scale, "{height}");
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// rho: the radius over the hexagonal spacing of as many samples on the area.
fn rho(mesh: &Mesh, set: &MeshSamples, r: f64) -> f64 {
    r / (2.0 * mesh.area() / (3f64.sqrt() * set.points.len() as f64)).sqrt()
}

/// The largest gap, from 40 random probes per sample plus the vertices.
fn largest_gap(mesh: &Mesh, set: &MeshSamples, r: f64) -> f64 {
    let stats = poisson_measure::mesh_stats(mesh, &set.points, r, 40 * set.points.len())
        .expect("the measures");
    assert_eq!(stats.pairs_closer_than_radius, 0);
    stats.largest_gap.expect("a sample")
}

#[test]
fn a_sphere_is_exact_full_and_covered() {
    let m = mesh(sphere(1.0, 60, 120));
    let r = 0.05;
    let set = sample(&m, r, 1);
    check_exact(&m, &set, r);
    let rho = rho(&m, &set, r);
    assert!(rho >= 0.65, "rho {rho}");
    let gap = largest_gap(&m, &set, r);
    assert!(gap < 2.0 * r, "gap {gap}");
}

#[test]
fn a_torus_and_a_cube_are_exact() {
    for (soup, r) in [(torus(1.0, 0.3, 80, 30), 0.03), (cube(), 0.04)] {
        let m = mesh(soup);
        let set = sample(&m, r, 2);
        check_exact(&m, &set, r);
        assert!(rho(&m, &set, r) >= 0.65, "rho {}", rho(&m, &set, r));
        assert!(largest_gap(&m, &set, r) < 2.0 * r);
    }
}

#[test]
fn both_sides_of_a_fold_keep_their_distance() {
    let r = 0.05;
    let gap = 0.1 * r;
    // Two layers 0.1 r apart, joined by a strip along x = 1.
    let m = mesh(fold(gap));
    let set = sample(&m, r, 3);
    check_exact(&m, &set, r);
    // Both layers hold samples, and together about as many as one layer alone.
    let up = set.points.iter().filter(|p| p[2] > 0.5 * gap).count();
    assert!(
        up > 20 && set.points.len() - up > 20,
        "{up} of {}",
        set.points.len()
    );
    let single = sample(
        &mesh(sheet(&lin(0.0, 1.0, 20), &lin(0.0, 1.0, 20), 0.0)),
        r,
        3,
    );
    assert!(set.points.len() < single.points.len() * 11 / 10);
}

#[test]
fn triangles_ten_times_apart_in_size_are_sampled_by_area() {
    // Columns whose widths grow 10x across the square.
    let m = mesh(sheet(&graded_columns(), &lin(0.0, 1.0, 10), 0.0));
    let r = 0.01;
    let set = sample(&m, r, 4);
    check_exact(&m, &set, r);
    let left = set.points.iter().filter(|p| p[0] < 0.5).count() as f64;
    let ratio = left / set.points.len() as f64;
    assert!((ratio - 0.5).abs() < 0.02, "{ratio}");
}

#[test]
fn two_parts_of_areas_one_and_four_get_one_to_four() {
    let m = mesh(two_parts());
    assert!((m.area() - 5.0).abs() < 1e-12);
    let set = sample(&m, 0.005, 5);
    let n_small = set.points.iter().filter(|p| p[2] < 1.0).count() as f64;
    let n_big = set.points.len() as f64 - n_small;
    let ratio = n_big / n_small;
    assert!((ratio / 4.0 - 1.0).abs() < 0.03, "{ratio}");
}

#[test]
fn a_million_triangles_are_exact() {
    let m = mesh(sphere(1.0, 500, 1000));
    assert!(m.triangles().len() >= 1_000_000);
    let r = 0.02;
    let set = sampler(&m, &on(Spacing::Radius(r)).with_threads(2))
        .generate()
        .unwrap();
    check_exact(&m, &set, r);
    assert!(rho(&m, &set, r) >= 0.65);
}

#[test]
fn any_thread_count_gives_the_same_bits() {
    let m = mesh(torus(1.0, 0.4, 40, 20));
    let one = on(Spacing::Radius(0.02)).with_seed(8);
    let a = sampler(&m, &one.clone().with_threads(1))
        .generate()
        .unwrap();
    for t in [2, 3, 8] {
        assert_eq!(
            a,
            sampler(&m, &one.clone().with_threads(t))
                .generate()
                .unwrap(),
            "{t} threads"
        );
    }
    let other = sampler(&m, &one.with_seed(9)).generate().unwrap();
    assert_ne!(a.points, other.points);
}

#[test]
fn a_count_is_exact_and_keeps_the_distance() {
    let m = mesh(sphere(1.0, 40, 80));
    for n in [50, 1000, 20_000] {
        let set = sampler(&m, &on(Spacing::Count(n))).generate().unwrap();
        assert_eq!(set.points.len(), n);
        assert!(
            min_d2(&set.points, set.achieved.radius) >= set.achieved.radius * set.achieved.radius
        );
        assert!(
            rho(&m, &set, set.achieved.radius) >= 0.65,
            "n {n}: rho {}",
            rho(&m, &set, set.achieved.radius)
        );
    }
}

#[test]
fn vertex_radii_and_position_fields_set_the_density() {
    let m = mesh(sheet(&lin(0.0, 1.0, 10), &lin(0.0, 1.0, 10), 0.0));
    // Per vertex: 0.01 at x = 0 up to 0.03 at x = 1.
    let radii: Vec<f64> = m.vertices().iter().map(|p| 0.01 + 0.02 * p[0]).collect();
    let by_vertex = sampler(&m, &on(Spacing::VertexRadii(radii)))
        .generate()
        .unwrap();
    // A field of the library's own replaces the spacing's radius.
    let by_position = sampler(&m, &on(Spacing::Radius(0.02)))
        .with_radius_field(|p: &[f64; 3]| 0.01 + 0.02 * p[0], 0.01, 0.03)
        .generate()
        .unwrap();
    for set in [&by_vertex, &by_position] {
        let left = set.points.iter().filter(|p| p[0] < 0.5).count();
        assert!(
            left > 2 * (set.points.len() - left),
            "{left} of {}",
            set.points.len()
        );
        // The bigger-disks rule, pair by pair.
        for (i, p) in set.points.iter().enumerate() {
            for q in &set.points[i + 1..] {
                let d = sub(*p, *q);
                let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                let r = (0.01 + 0.02 * p[0]).max(0.01 + 0.02 * q[0]);
                assert!(d2 >= r * r * (1.0 - 1e-12));
            }
        }
    }
}

#[test]
fn initial_points_are_kept_and_respected() {
    let m = mesh(cube());
    let initial = vec![[0.5, 0.5, 0.0], [0.0, 0.25, 0.75], [1.0, 1.0, 1.0]];
    let given = Some(PointSet::from_points(&initial));
    let set = sampler(&m, &on(Spacing::Radius(0.1)).with_initial(given))
        .generate()
        .unwrap();
    assert_eq!(&set.points[..3], &initial[..]);
    assert!(min_d2(&set.points, 0.1) >= 0.01);
    let outside = Some(PointSet::from_points(&[[0.5, 0.5, 0.5]]));
    let off = sampler(&m, &on(Spacing::Radius(0.1)).with_initial(outside))
        .generate()
        .unwrap_err();
    assert!(off.to_string().contains("initial point 0"), "{off}");
}

#[test]
fn hard_meshes_stay_exact() {
    // Vertices at 1e15 (r = 2e4 is 1.6e5 ulps there), duplicated vertices, zero-area triangles, a non-manifold edge.
    let big = 1e15;
    let v = vec![
        [big, big, big],
        [big + 1e6, big, big],
        [big, big + 1e6, big],
        [big, big, big],
        [big + 2e6, big, big],
        [big, big, big + 1e6],
        [big, big - 1e6, big],
    ];
    let t = vec![
        [0, 1, 2],
        [3, 1, 2],
        [0, 3, 1],
        [0, 1, 4],
        [0, 1, 5],
        [0, 1, 6],
    ];
    let m = Mesh::new(v, t).unwrap();
    assert_eq!(m.degenerate(), 2);
    let set = sample(&m, 2e4, 6);
    check_exact(&m, &set, 2e4);
    // A mesh thinner than r: a sliver 1e-3 r wide still gets samples r apart.
    let sliver = Mesh::new(
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-5, 0.0]],
        vec![[0, 1, 2]],
    )
    .unwrap();
    let set = sample(&sliver, 0.01, 7);
    assert!(min_d2(&set.points, 0.01) >= 1e-4);
    assert!(set.points.len() >= 60, "{}", set.points.len());
    // A thread 1e4 long and 1e-6 wide holds a sample per r of its length: 1e7 at r = 1e-3,
    // though its area suggests 1e4. The memory check counts its length.
    let thread = Mesh::new(
        vec![[0.0, 0.0, 0.0], [1e4, 0.0, 0.0], [0.0, 1e-6, 0.0]],
        vec![[0, 1, 2]],
    )
    .expect("a mesh");
    let err = sampler(
        &thread,
        &on(Spacing::Radius(1e-3)).with_memory_budget(64 << 20),
    )
    .generate()
    .expect_err("over the budget");
    assert!(err.to_string().contains("memory budget"), "{err}");
}

fn gradient() -> poisson_core::field::Density {
    poisson_core::field::Density {
        source: poisson_core::field::DensitySource::Gradient { axis: 0 },
        map: poisson_core::field::RadiusMap::new(0.05, 0.1),
    }
}

#[test]
fn bad_input_is_refused_with_its_name() {
    let m = mesh(cube());
    let err = |s: MeshSampler| s.generate().unwrap_err().to_string();
    let of = |spacing| sampler(&m, &on(spacing));
    assert!(err(of(Spacing::Radius(-1.0))).contains("radius"));
    assert!(err(of(Spacing::Radius(1e-9))).contains("memory budget"));
    assert!(err(of(Spacing::AxisRadii(vec![0.1; 3]))).contains("per-axis"));
    assert!(err(sampler(&m, &on(Spacing::Radius(0.1)).with_k(0))).contains("k must"));
    assert!(err(of(Spacing::VertexRadii(vec![0.1; 3]))).contains("vertex_radii"));
    assert!(err(of(Spacing::Field(gradient()).counted(9))).contains("count"));
    let flat = Some(PointSet::from_points(&[[0.5, 0.5]]));
    let e = MeshSampler::new(&m, &on(Spacing::Radius(0.1)).with_initial(flat)).unwrap_err();
    assert!(e.to_string().contains("initial"), "{e}");
    assert!(
        err(of(Spacing::Radius(0.1)).with_radius_field(|_: &[f64; 3]| 0.5, 0.1, 0.2))
            .contains("radius_field")
    );
}
