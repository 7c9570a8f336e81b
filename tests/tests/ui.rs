//! UI tests of the viewer with egui_kittest on the software adapter: find widgets by label,
//! click them, check the app state and snapshot the window.

use egui_kittest::{Harness, SnapshotOptions};

/// Text of the statistics can shift by a few glyph pixels between runs (layout settles over
/// frames); 400 of 770,000 pixels is far below any real change of the UI.
fn snapshot(h: &mut Harness<'_, ViewerApp>, name: &str) {
    h.snapshot_options(name, &SnapshotOptions::new().max_failed_pixels(400));
}
use egui_kittest::kittest::Queryable;
use poisson_viewer::{DensityChoice, Settings, ShapeChoice, ViewerApp};

/// Steps until set number `id` (or a later one) is on screen with its statistics.
fn wait_for_set(harness: &mut Harness<'_, ViewerApp>, id: u64) {
    for _ in 0..1000 {
        harness.step();
        if harness.state().set_id() >= id && !harness.state().busy() {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!(
        "no set was generated: {:?}, busy {}, set {}",
        harness.state().message,
        harness.state().busy(),
        harness.state().set_id()
    );
}

/// A harness whose canvas is the real one: the viewer's wgpu point renderer, installed in
/// the harness's own render state on the software adapter, so snapshots show what a user
/// sees. `None` only under the local opt-out `POISSON_LAB_SKIP_GPU=1` (which prints that it
/// skipped); no adapter is a failure with a message.
fn harness(settings: Settings) -> Option<Harness<'static, ViewerApp>> {
    harness_sized(settings, egui::vec2(1100.0, 700.0))
}

/// [`harness`] at a window size.
fn harness_sized(settings: Settings, size: egui::Vec2) -> Option<Harness<'static, ViewerApp>> {
    let _ = poisson_tests::gpu()?;
    let rs = egui_kittest::wgpu::create_render_state(
        egui_kittest::wgpu::default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    );
    let mut app = ViewerApp::with_settings(settings, Some(rs.clone()));
    assert!(
        app.uses_wgpu(),
        "the canvas must draw with the wgpu renderer"
    );
    app.hide_timings = true;
    Some(
        Harness::builder()
            .with_size(size)
            .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
            .build_ui_state(|ui, app: &mut ViewerApp| app.ui_content(ui), app),
    )
}

#[test]
fn default_scene_generates_the_circle() {
    let Some(mut h) = harness(Settings::default()) else {
        return;
    };
    wait_for_set(&mut h, 1);
    let g = h.state().current.clone().expect("a set");
    assert!(g.set.len() > 4000, "{}", g.set.len());
    assert!(g.min_distance.expect("min") >= 0.01);
    assert!(
        g.set
            .iter()
            .all(|p| (p[0] - 0.5).powi(2) + (p[1] - 0.5).powi(2) < 0.25)
    );
    h.get_by_label("count");
    snapshot(&mut h, "viewer_default");
}

#[test]
fn controls_change_the_run() {
    let Some(mut h) = harness(Settings {
        radius: 0.03,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    let before = h.state().current.clone().expect("set").set;
    h.get_by_label("re-roll").click();
    wait_for_set(&mut h, 2);
    let after = h.state().current.clone().expect("set").set;
    assert!(before != after, "re-roll must change the seed and the set");
    assert_ne!(h.state().settings.seed, 0);
    h.get_by_label("light theme").click();
    h.step();
    assert!(h.state().settings.light);
    // A switch of shape through the state: a rectangle fills the corners.
    h.state_mut().settings.shape = ShapeChoice::Rectangle;
    wait_for_set(&mut h, 3);
    let rect = h.state().current.clone().expect("set").set;
    assert!(rect.iter().any(|p| p[0] < 0.1 && p[1] < 0.1));
    snapshot(&mut h, "viewer_light_rectangle");
}

#[test]
fn a_bad_mask_file_shows_a_message() {
    let Some(mut h) = harness(Settings {
        shape: ShapeChoice::MaskFile("/no/such/mask.png".into()),
        ..Settings::default()
    }) else {
        return;
    };
    for _ in 0..5 {
        h.step();
    }
    let msg = h.state().message.clone().expect("a message");
    assert!(msg.contains("/no/such/mask.png"), "{msg}");
    h.get_by_label(&msg);
}

#[test]
fn builtin_mask_and_growth_animation() {
    let Some(mut h) = harness(Settings {
        radius: 0.03,
        shape: ShapeChoice::Mask("star".into()),
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    assert!(h.state().current.as_ref().expect("set").set.len() > 50);
    h.get_by_label("step").click();
    h.step();
    h.get_by_label("step").click();
    h.step();
    let (samples, active) = h.state().growth_state().expect("growth runs");
    assert_eq!(samples, 2);
    assert!(active >= 1);
    h.get_by_label("stop").click();
    h.step();
    assert!(h.state().growth_state().is_none());
}

/// Controls at their extremes: the largest radius with k = 1 still gives a set; maximal mode
/// runs; saved settings outside the sliders' ranges (radius 10, k 0) are clamped into them
/// (radius 0.2, k 1) on the first frame instead of reaching the sampler.
#[test]
fn controls_at_their_extremes() {
    let Some(mut h) = harness(Settings {
        radius: 0.2,
        k: 1,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    assert!(!h.state().current.clone().expect("set").set.is_empty());
    h.state_mut().settings.algorithm = "maximal".into();
    h.state_mut().settings.k = 120;
    wait_for_set(&mut h, 2);
    drop(h);
    let Some(mut h) = harness(Settings {
        radius: 10.0,
        k: 0,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    assert_eq!(h.state().settings.radius, 0.2);
    assert_eq!(h.state().settings.k, 1);
    assert!(h.state().message.is_none(), "{:?}", h.state().message);
}

/// The spectrum in its own window at the default 1280 x 800: the analysis of
/// `poisson-lab spectrum`, with labelled plots large enough to read.
#[test]
fn spectrum_window_shows_the_analysis() {
    let Some(mut h) = harness_sized(
        Settings {
            radius: 0.02,
            ..Settings::default()
        },
        egui::vec2(1280.0, 800.0),
    ) else {
        return;
    };
    wait_for_set(&mut h, 1);
    h.get_by_label("spectrum (window)").click();
    let mut found = false;
    for _ in 0..1000 {
        h.step();
        if h.query_by_label_contains("effective Nyquist: ").is_some() {
            found = true;
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    assert!(found, "the spectrum window shows its measures");
    let text = h
        .query_by_label_contains("effective Nyquist: ")
        .and_then(|n| n.value())
        .unwrap_or_default();
    let nu: f64 = text
        .trim_start_matches("effective Nyquist: ")
        .trim_end_matches(" / r")
        .parse()
        .expect("a number");
    // Bridson's blue-noise hole reaches at least a tenth of 1/r.
    assert!(nu > 0.05 && nu < 1.0, "{nu}");
    h.run();
    snapshot(&mut h, "viewer_spectrum");
}

/// The Density section: a built-in picture stippled in the rectangle, dots at their own
/// size, the rule measured; a picture dropped on the window becomes the density.
#[test]
fn a_picture_sets_the_density() {
    let Some(mut h) = harness(Settings {
        shape: ShapeChoice::Rectangle,
        density: DensityChoice::Image("sphere".into()),
        r_min: 0.004,
        r_max: 0.03,
        disks: true,
        light: true,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    for _ in 0..200 {
        h.step();
        if h.state()
            .current
            .as_ref()
            .is_some_and(|g| g.field.is_some())
        {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let g = h.state().current.clone().expect("a set");
    assert_eq!(g.scales.len(), g.set.len());
    assert!(g.scales.iter().any(|&s| s > 3.0), "dots at their own size");
    let (pairs, fidelity) = g.field.expect("the rule measured");
    assert_eq!(pairs, 0);
    assert!(fidelity.max_relative_error < 0.3, "{fidelity:?}");
    h.get_by_label("pairs < max(r)");
    assert!(h.query_all_by_label("r min (black)").count() >= 1);
    snapshot(&mut h, "viewer_density");
    // Another picture, dropped on the window.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/images/ramp.png");
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(path.clone())));
    h.step();
    assert_eq!(
        h.state().settings.density,
        DensityChoice::ImageFile(path.to_string_lossy().into_owned())
    );
    wait_for_set(&mut h, 2);
    let ramp = h.state().current.clone().expect("a set");
    let left = ramp.set.iter().filter(|p| p[0] < 0.3).count();
    let right = ramp.set.iter().filter(|p| p[0] > 0.7).count();
    assert!(
        left > 4 * right,
        "black on the left is dense: {left} {right}"
    );
}

/// A file dropped on the window, as a windowing backend hands it to egui.
#[derive(Debug)]
struct Dropped(std::path::PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

/// The built-in polygon with its outline drawn, then initial points and a GeoJSON dropped on
/// the window.
#[test]
fn polygons_and_initial_points() {
    let Some(mut h) = harness(Settings {
        shape: ShapeChoice::Polygon("outline".into()),
        radius: 0.012,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    let g = h.state().current.clone().expect("a set");
    let poly = g.params.polygon().cloned().expect("the polygon");
    assert!(
        g.set
            .iter()
            .all(|p| poisson_core::Domain::contains(&*poly, &[p[0], p[1]]))
    );
    assert!(g.set.iter().any(|p| p[0] > 0.86), "the island has samples");
    snapshot(&mut h, "viewer_polygon");
    // A point file dropped on the window: its points come first, unchanged.
    let dir = std::env::temp_dir().join(format!("poisson-ui-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let init = dir.join("initial.csv");
    std::fs::write(&init, "x,y\n0.2,0.5\n0.6,0.2\n").expect("write");
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(init.clone())));
    h.step();
    assert_eq!(
        h.state().settings.initial,
        Some(init.to_string_lossy().into_owned())
    );
    wait_for_set(&mut h, 2);
    let g = h.state().current.clone().expect("a set");
    assert_eq!(&g.set.coords[..4], &[0.2, 0.5, 0.6, 0.2]);
    // A GeoJSON dropped: fitted to the unit square.
    let tri = dir.join("tri.geojson");
    std::fs::write(
        &tri,
        r#"{"type":"Polygon","coordinates":[[[100,100],[300,100],[100,300],[100,100]]]}"#,
    )
    .expect("write");
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(tri.clone())));
    h.step();
    assert_eq!(
        h.state().settings.shape,
        ShapeChoice::Polygon(tri.to_string_lossy().into_owned())
    );
}

/// The Noise window: a 64x64 mask made in the background, its low-band energy listed, the
/// pattern at a threshold, a dithered gradient and the spectrum shown; the mask is the one
/// `poisson-lab noise` makes for the same settings.
#[test]
fn noise_window_makes_and_shows_a_mask() {
    let Some(mut h) = harness_sized(Settings::default(), egui::vec2(1280.0, 800.0)) else {
        return;
    };
    wait_for_set(&mut h, 1);
    h.get_by_label("noise masks (window)").click();
    let mut text = None;
    for _ in 0..1000 {
        h.step();
        if let Some(n) = h.query_by_label_contains("low band (white noise 1): ") {
            text = n.value();
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let text = text.expect("the Noise window lists the low band of its mask");
    // "5%: 0.065, 25%: 0.037, ..." : every level blue.
    for part in text
        .trim_start_matches("low band (white noise 1): ")
        .split(", ")
    {
        let v: f64 = part
            .split(": ")
            .nth(1)
            .expect("level: value")
            .parse()
            .expect("a number");
        assert!(v < 0.12, "{part}");
    }
    h.get_by_label_contains("pattern below 25%");
    h.get_by_label("a gradient dithered with the mask (tiled)");
    h.run();
    snapshot(&mut h, "viewer_noise");
}

/// The built-in mesh in the 3D view: every sample on the surface and r apart in 3D, the
/// picture snapshotted, a drag that orbits the camera (the picture changes), and an STL
/// dropped on the window becoming the shape.
#[test]
fn a_mesh_in_the_3d_view() {
    let Some(mut h) = harness(Settings {
        shape: ShapeChoice::Mesh("bunny".into()),
        radius: 0.04,
        k: 10,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    let g = h.state().current.clone().expect("a set");
    assert_eq!(g.set.dim, 3);
    assert!(g.mesh.is_some() && g.set.len() > 5000, "{}", g.set.len());
    assert!(g.min_distance.expect("measured") >= 0.04);
    assert!(g.rho.expect("rho") >= 0.65);
    h.run();
    snapshot(&mut h, "viewer_mesh_3d");
    let before = h.render().expect("a frame");
    // Drag across the middle of the view: the camera turns.
    let centre = egui::pos2(550.0, 350.0);
    h.hover_at(centre);
    h.step();
    h.drag_at(centre);
    h.step();
    for i in 1..=6 {
        h.hover_at(centre + egui::vec2(20.0 * i as f32, 6.0 * i as f32));
        h.step();
    }
    h.drop_at(centre + egui::vec2(120.0, 36.0));
    h.run();
    let after = h.render().expect("a frame");
    let changed = before
        .pixels()
        .zip(after.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(changed > 10_000, "orbiting changed {changed} pixels");
    // An STL dropped on the window becomes the shape.
    let dir = std::env::temp_dir().join(format!("poisson-ui-mesh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let stl = dir.join("tri.stl");
    std::fs::write(
        &stl,
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n\
         endloop\nendfacet\nendsolid t\n",
    )
    .expect("write");
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(stl.clone())));
    h.step();
    assert_eq!(
        h.state().settings.shape,
        ShapeChoice::Mesh(stl.to_string_lossy().into_owned())
    );
    wait_for_set(&mut h, 2);
    let tri = h.state().current.clone().expect("a set");
    assert!(tri.set.iter().all(|p| p[2] == 0.0 && p[0] + p[1] <= 1.0));
}

#[test]
fn generate_on_the_gpu_writes_the_cpu_phases_set() {
    let Some(mut h) = harness(Settings {
        shape: ShapeChoice::Rectangle,
        radius: 0.02,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    h.get_by_label("generate on the GPU").click();
    wait_for_set(&mut h, 2);
    assert!(h.state().settings.gpu);
    assert_eq!(h.state().settings.algorithm, "phases");
    let twin = |params: &poisson_core::Params| {
        let plan = params.phase_plan().expect("a phases plan");
        plan.set(&plan.run(1))
    };
    let g = h.state().current.clone().expect("a set");
    assert_eq!(g.params.algorithm(), poisson_core::Algorithm::Phases);
    assert!(g.set.len() > 1000, "{}", g.set.len());
    assert!(
        g.set == twin(&g.params),
        "the GPU's set differs from the CPU twin's"
    );
    // Periodic and 3D: the device's set again.
    h.state_mut().settings.periodic = true;
    h.state_mut().settings.dim = 3;
    h.state_mut().settings.radius = 0.1;
    wait_for_set(&mut h, 3);
    let g = h.state().current.clone().expect("a set");
    assert_eq!((g.set.dim, g.params.periodic()), (3, true));
    assert!(
        g.set == twin(&g.params),
        "3D periodic: the GPU's set differs"
    );
    // A shape the phases algorithm does not take is a message, not a quiet run on the CPU.
    h.state_mut().settings.shape = ShapeChoice::Mask("star".into());
    for _ in 0..200 {
        h.step();
        if h.state().message.is_some() && !h.state().busy() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let message = h.state().message.clone().unwrap_or_default();
    assert!(message.starts_with("generate on the GPU:"), "{message:?}");
}

/// The relaxation panel relaxes the shown set live: `relax once` three times gives
/// `poisson_relax::relax`'s bytes for three iterations keeping the radius (what `relax` and
/// Python write), `relax` plays on, rho and the minimum distance follow the set, a new set
/// stops it, and a set in a ball is refused with a message.
#[test]
fn the_set_relaxes_on_screen() {
    // Tall enough that the relaxation panel is inside the left column's view.
    let settings = Settings {
        radius: 0.03,
        shape: ShapeChoice::Rectangle,
        ..Settings::default()
    };
    let Some(mut h) = harness_sized(settings, egui::vec2(1100.0, 1400.0)) else {
        return;
    };
    wait_for_set(&mut h, 1);
    let start = h.state().current.clone().expect("a set");
    h.state_mut().relax_panel().keep = true;
    for _ in 0..3 {
        h.get_by_label("relax once").click();
        h.step();
    }
    assert_eq!(
        h.state().relax_iterations(),
        Some(3),
        "{:?}",
        h.state().message
    );
    let shown = h.state().current.clone().expect("the relaxed set");
    let mut expected = start.set.coords.clone();
    let bounds = poisson_relax::Bounds::unit(2, false);
    let options = poisson_relax::Relax::new()
        .with_iterations(3)
        .with_keep_radius(Some(0.03));
    poisson_relax::relax(&mut expected, &bounds, &options, &mut |_, _| {}).expect("it relaxes");
    assert_eq!(shown.set.coords, expected, "the viewer's bytes are relax's");
    assert!(shown.min_distance.expect("measured") >= 0.03);
    assert!(shown.rho.expect("rho") > 0.0);
    h.get_by_label("relax").click();
    for _ in 0..5 {
        h.step();
    }
    assert!(h.state().relax_iterations().expect("relaxing") > 3);
    h.get_by_label("pause relaxing").click();
    h.step();
    let id = h.state().set_id();
    h.state_mut().settings.radius = 0.04;
    wait_for_set(&mut h, id + 1);
    h.step();
    assert_eq!(h.state().relax_iterations(), None, "a new set stops it");
    h.state_mut().settings.shape = ShapeChoice::Circle;
    let id = h.state().set_id();
    wait_for_set(&mut h, id + 1);
    h.get_by_label("relax once").click();
    h.step();
    let m = h.state().message.clone().unwrap_or_default();
    assert!(m.contains("must be a box to relax"), "{m:?}");
}

#[test]
fn a_mesh_takes_the_curvature_the_maximal_fill_and_refuses_a_picture_without_uvs() {
    let Some(mut h) = harness(Settings {
        shape: ShapeChoice::Mesh("bunny".into()),
        density: DensityChoice::Curvature,
        r_min: 0.02,
        r_max: 0.06,
        ..Settings::default()
    }) else {
        return;
    };
    wait_for_set(&mut h, 1);
    let curved = h.state().current.clone().expect("a set");
    assert_eq!(curved.set.dim, 3);
    assert!(curved.set.len() > 500, "{}", curved.set.len());
    assert!(curved.rho.is_none(), "a field's set has no one rho");
    // The maximal fill at one radius: no probe of the surface farther than r from a sample.
    h.state_mut().settings.density = DensityChoice::None;
    h.state_mut().settings.radius = 0.05;
    h.state_mut().settings.algorithm = "maximal".into();
    wait_for_set(&mut h, 2);
    let full = h.state().current.clone().expect("a set");
    assert!(full.min_distance.expect("measured") >= 0.05);
    assert_eq!(full.coverage.expect("measured").0, 0.0);
    // The built-in bunny has no UVs: a picture density says so.
    h.state_mut().settings.density = DensityChoice::Image("ramp".into());
    for _ in 0..50 {
        h.step();
        if h.state().message.is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let msg = h.state().message.clone().expect("a message");
    assert!(msg.contains("UVs"), "{msg}");
}

/// The Stipple window stipples a built-in picture live: `stipple once` three times gives
/// `poisson_relax::stipple`'s bytes for three iterations (what the CLI writes), playing evens
/// the shares, the tour's pen-up length is below the dots' own order's, the page SVG holds
/// every dot, and a picture that cannot be read leaves a message naming it.
#[test]
fn a_photo_is_stippled_live_toured_and_exported() {
    // No process id in the name: the snapshot shows the folder.
    let dir = std::env::temp_dir().join("poisson-ui-stipple");
    std::fs::create_dir_all(&dir).unwrap();
    let settings = Settings {
        export_dir: dir.to_string_lossy().into_owned(),
        ..Settings::default()
    };
    let Some(mut h) = harness_sized(settings, egui::vec2(1280.0, 1000.0)) else {
        return;
    };
    wait_for_set(&mut h, 1);
    h.get_by_label("stipple a photo (window)").click();
    h.state_mut().stipple_panel().count = 800;
    h.run();
    for _ in 0..3 {
        h.get_by_label("stipple once").click();
        h.run();
    }
    let panel = h.state_mut().stipple_panel();
    assert_eq!(panel.iterations(), Some(3));
    let luma = poisson_io::read_picture(include_bytes!("../../assets/images/sphere.png")).unwrap();
    let (w, ht) = (luma.width() as f64, luma.height() as f64);
    let bounds = [(0.0, w / w.max(ht)), (0.0, ht / w.max(ht))];
    let mut opts = poisson_relax::stipple::Stipple::new(800);
    opts.iterations = 3;
    let expected = poisson_relax::stipple::stipple(&luma, bounds, &opts).unwrap();
    assert_eq!(
        panel.points().unwrap(),
        &expected.points[..],
        "the CLI's bytes"
    );
    let (tour, own) = panel.pen_up().expect("the tour is drawn");
    assert!(tour < own, "tour {tour} against the dots' order {own}");
    h.get_by_label("relax stipples").click();
    for _ in 0..200 {
        h.step();
        if h.state_mut().stipple_panel().iterations() >= Some(20) {
            break;
        }
    }
    h.get_by_label("pause stippling").click();
    h.run();
    let d = h.state_mut().stipple_panel().deviations().unwrap().to_vec();
    assert!(d.len() >= 20 && d[d.len() - 1] < d[0] / 2.0, "{d:?}");
    h.get_by_label_contains("pen-up ");
    h.get_by_label("export page SVG").click();
    h.run();
    let status = h.state_mut().stipple_panel().status().unwrap().to_string();
    assert!(
        status.starts_with("800 dots on the page saved to"),
        "{status}"
    );
    let svg = std::fs::read_to_string(dir.join("poisson-lab-stipple.svg")).unwrap();
    // Dots as wide as the pen are pen-down points.
    assert_eq!(
        svg.matches("<polyline").count(),
        800,
        "every dot on the page"
    );
    assert!(svg.contains("width=\"210mm\""), "an A4 page");
    snapshot(&mut h, "viewer_stipple");
    // A path typed into the photo field and opened.
    h.get_by_label("photo").click();
    h.run();
    h.get_by_label("photo")
        .type_text(&dir.join("none.jpg").to_string_lossy());
    h.run();
    h.get_by_label("open photo").click();
    h.run();
    let status = h.state_mut().stipple_panel().status().unwrap().to_string();
    assert!(status.contains("none.jpg"), "{status}");
    assert_eq!(
        h.state_mut().stipple_panel().iterations(),
        Some(d.len()),
        "the dots stay"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// The Scatter window: a colour a class, and the density brush changes the set around a dab
/// and nowhere else, every radius kept.
#[test]
fn the_density_brush_changes_the_set_only_where_it_paints() {
    let Some(mut h) = harness_sized(Settings::default(), egui::vec2(1280.0, 1000.0)) else {
        return;
    };
    wait_for_set(&mut h, 1);
    h.get_by_label("scatter classes (window)").click();
    h.run();
    let panel = h.state_mut().scatter_panel();
    let before = panel.set().expect("the classes are made").clone();
    assert_eq!(panel.violations(), Some(0));
    let classes: std::collections::BTreeSet<u32> = before.class.iter().copied().collect();
    assert_eq!(classes.len(), 3, "three classes drawn");
    panel.brush = 0.08;
    panel.strength = 0.5;
    panel.dab([0.5, 0.5]).expect("a dab's update");
    let after = panel.set().unwrap().clone();
    assert_eq!(panel.violations(), Some(0), "exact after the dab");
    let r_max = 0.024;
    let far = |s: &poisson_core::classes::Scattered,
               near: bool|
     -> std::collections::BTreeSet<(u64, u64, u32)> {
        s.set
            .coords
            .chunks_exact(2)
            .zip(&s.class)
            .filter(|(p, _)| ((p[0] - 0.5).hypot(p[1] - 0.5) < 0.08) == near)
            .filter(|(p, _)| near || (p[0] - 0.5).hypot(p[1] - 0.5) > 0.08 + 4.0 * r_max)
            .map(|(p, &c)| (p[0].to_bits(), p[1].to_bits(), c))
            .collect()
    };
    assert_eq!(
        far(&before, false),
        far(&after, false),
        "nothing changes far from the dab"
    );
    assert!(
        far(&after, true).len() as f64 > 1.5 * far(&before, true).len() as f64,
        "denser under the brush: {} against {}",
        far(&after, true).len(),
        far(&before, true).len()
    );
    h.run();
    snapshot(&mut h, "viewer_scatter");
}
