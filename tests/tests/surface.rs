//! The surface renderer on lavapipe: a sampled mesh against its golden, and the depth test
//! that hides samples behind the surface.

use poisson_core::mesh::MeshSampler;
use poisson_core::{Params, Spacing};
use poisson_gpu::Theme;
use poisson_gpu::render::surface::{Camera, SurfaceOptions, SurfaceRenderer};

const BUNNY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/meshes/bunny.obj");

#[test]
fn a_sampled_mesh_matches_its_golden() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    let bytes = std::fs::read(BUNNY).expect("the built-in mesh");
    let mesh = poisson_io::read_mesh(&bytes, BUNNY).expect("a mesh");
    let params = Params::surface(Spacing::Radius(0.05)).with_seed(1);
    let set = MeshSampler::new(&mesh, &params)
        .and_then(|s| s.generate())
        .expect("a set");
    let b = mesh.bounds();
    let opts = SurfaceOptions {
        width: 256,
        height: 192,
        theme: Theme::Dark,
        dot_px: 1.2,
    };
    let img = SurfaceRenderer::render(
        &gpu,
        mesh.vertices(),
        mesh.triangles(),
        &set.points,
        &Camera::fit(b.min, b.max),
        &opts,
    )
    .expect("a render");
    poisson_tests::check_snapshot("surface_bunny_256x192", &img);
}

#[test]
fn samples_behind_the_surface_are_hidden_and_those_in_front_shown() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    // A square in the plane x = 0 seen from +x (yaw 0, pitch 0): a dot at x = -0.5 is behind
    // it, one at x = +0.5 in front.
    let v = [
        [0.0, -1.0, -1.0],
        [0.0, 1.0, -1.0],
        [0.0, 1.0, 1.0],
        [0.0, -1.0, 1.0],
    ];
    let t = [[0, 1, 2], [0, 2, 3]];
    let mut camera = Camera::fit([-1.0; 3], [1.0; 3]);
    camera.yaw = 0.0;
    camera.pitch = 0.0;
    let opts = SurfaceOptions {
        width: 64,
        height: 64,
        theme: Theme::Light,
        dot_px: 6.0,
    };
    let centre = |dots: &[[f64; 3]]| {
        let img = SurfaceRenderer::render(&gpu, &v, &t, dots, &camera, &opts).expect("a render");
        *img.get_pixel(32, 32)
    };
    let bare = centre(&[]);
    assert_eq!(
        centre(&[[-0.5, 0.0, 0.0]]),
        bare,
        "a dot behind the square shows"
    );
    let front = centre(&[[0.5, 0.0, 0.0]]);
    assert!(
        (0..3).any(|i| front[i].abs_diff(bare[i]) > 60),
        "a dot in front is hidden: {front:?} vs {bare:?}"
    );
}
