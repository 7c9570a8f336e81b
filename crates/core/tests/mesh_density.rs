//! Densities that follow the model: curvature, a picture through UVs and per-face weights
//! give local counts in proportion to `1 / r^2` (Pearson over patches of equal area), and
//! per-face weights give counts in proportion to weight times area.

use poisson_core::field::{Luma, RadiusMap};
use poisson_core::mesh::{Mesh, MeshSampler, curvature_radii, face_radii, picture_radii};
use poisson_core::{Params, Spacing};
use std::sync::Arc;

mod shapes;
use shapes::{Soup, lin, sheet, sphere, torus};

fn mesh(soup: Soup) -> Mesh {
    Mesh::new(soup.0, soup.1).expect("a valid mesh")
}

fn run(mesh: &Mesh, spacing: Spacing) -> MeshSampler<'_> {
    MeshSampler::new(mesh, &Params::surface(spacing).with_seed(4)).expect("a sampler")
}

#[test]
fn the_mean_curvature_of_a_sphere_is_one_over_its_radius() {
    let m = mesh(sphere(2.0, 60, 120));
    let h = m.mean_curvature();
    // The poles' fans are coarse; the rest is within 1%.
    let inner: Vec<f64> = h[200..h.len() - 200].to_vec();
    for x in inner {
        assert!((x - 0.5).abs() < 0.005, "{x}");
    }
}

#[test]
fn curvature_puts_samples_where_the_torus_bends_most() {
    // A torus of radii 1 and 0.4: |H| from 0.36 (outside) to 3.0 (inside).
    let m = mesh(torus(1.0, 0.4, 160, 64));
    let map = RadiusMap::new(0.01, 0.03);
    let radii = curvature_radii(&m, &map).unwrap();
    let set = run(&m, Spacing::VertexRadii(radii.clone()))
        .generate()
        .unwrap();
    let tri = m.triangles().to_vec();
    let r = move |t: usize, [u, v]: [f64; 2]| {
        let [a, b, c] = tri[t].map(|i| radii[i as usize]);
        (1.0 - u - v) * a + u * b + v * c
    };
    let fit = poisson_measure::patch_fit(
        &m,
        &set.faces,
        |t| poisson_measure::inverse_square(&r, t),
        40,
    )
    .unwrap();
    assert!(fit.pearson >= 0.95, "{fit:?}");
}

#[test]
fn a_picture_through_the_uvs_sets_the_density() {
    // A 2 x 1 sheet with u = x / 2, v = y, and a picture dark on the left, light on the right.
    let (v, t) = sheet(&lin(0.0, 2.0, 40), &lin(0.0, 1.0, 20), 0.0);
    let uvs: Vec<[[f64; 2]; 3]> = t
        .iter()
        .map(|tri| tri.map(|i| [v[i as usize][0] / 2.0, v[i as usize][1]]))
        .collect();
    let m = mesh((v, t));
    let values = (0..64 * 8).map(|i| f64::from(i % 64) / 63.0).collect();
    let luma = Arc::new(Luma::new(64, 8, values).unwrap());
    let map = RadiusMap::new(0.008, 0.025);
    let field = picture_radii(&m, luma.clone(), uvs.clone().into(), map).unwrap();
    let set = run(&m, Spacing::Radius(0.008))
        .with_surface_field(field, 0.008, 0.025)
        .generate()
        .unwrap();
    let check = picture_radii(&m, luma, uvs.into(), map).unwrap();
    let fit = poisson_measure::patch_fit(
        &m,
        &set.faces,
        |t| poisson_measure::inverse_square(&check, t),
        40,
    )
    .unwrap();
    assert!(fit.pearson >= 0.95, "{fit:?}");
    // The dark (left) half holds most of the samples.
    let left = set.points.iter().filter(|p| p[0] < 1.0).count();
    assert!(
        left as f64 > 0.7 * set.points.len() as f64,
        "{left} of {}",
        set.points.len()
    );
}

#[test]
fn face_weights_give_counts_in_proportion_to_weight_times_area() {
    // A sphere whose faces above z = 0.3 weigh 4, below z = -0.5 weigh 0, the rest 1.
    let m = mesh(sphere(1.0, 80, 160));
    let weights: Vec<f64> = m
        .triangles()
        .iter()
        .map(|t| {
            let z = t.iter().map(|&i| m.vertices()[i as usize][2]).sum::<f64>() / 3.0;
            if z > 0.3 {
                4.0
            } else if z < -0.5 {
                0.0
            } else {
                1.0
            }
        })
        .collect();
    let (radii, lo, hi) = face_radii(&m, &weights, 0.01).unwrap();
    let set = run(&m, Spacing::Radius(lo))
        .with_surface_field(move |t, _| radii[t], lo, hi)
        .generate()
        .unwrap();
    let mut count = [0.0f64; 3];
    let mut area = [0.0f64; 3];
    let class = |w: f64| {
        if w == 4.0 {
            0
        } else if w == 1.0 {
            1
        } else {
            2
        }
    };
    for &f in &set.faces {
        count[class(weights[f as usize])] += 1.0;
    }
    for (&t, a) in m.live().iter().zip(m.live_areas()) {
        area[class(weights[t as usize])] += a;
    }
    assert_eq!(count[2], 0.0, "weight 0 holds no sample");
    let weighted = [4.0 * area[0], area[1]];
    let total = count[0] + count[1];
    for i in 0..2 {
        let share = count[i] / total;
        let want = weighted[i] / (weighted[0] + weighted[1]);
        assert!(
            (share / want - 1.0).abs() < 0.03,
            "class {i}: {share} against {want}"
        );
    }
    // Bad weights name themselves.
    let err = face_radii(&m, &weights[1..], 0.01).unwrap_err();
    assert_eq!(err.parameter(), Some("face_weights"));
    let mut neg = weights.clone();
    neg[3] = -1.0;
    assert!(
        face_radii(&m, &neg, 0.01)
            .unwrap_err()
            .to_string()
            .contains("triangle 3")
    );
}
