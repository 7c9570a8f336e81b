//! How long the viewer takes to show a large set after the radius slider moves: the viewer
//! starts on its default scene (its pipelines built, that frame rendered), then the radius
//! changes; timed from the change to the frame that draws the new set (generation on every
//! core, projection, the canvas's frame), then the render of that frame by the viewer's wgpu
//! point renderer on the adapter (lavapipe here), each the median of several fresh starts.
//!
//! `cargo run --release -p poisson-tests --example viewer_latency -- [RADIUS] [REPS]`
//! (default r = 0.0007 in the default circle, about 1M samples, 5 starts).

use egui_kittest::Harness;
use poisson_viewer::{Settings, ViewerApp};
use std::time::{Duration, Instant};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let radius: f64 = args.next().map_or(0.0007, |a| a.parse().expect("RADIUS"));
    let reps: usize = args.next().map_or(5, |a| a.parse().expect("REPS"));
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    println!("adapter: {}", gpu.info.name);
    let (mut shown, mut rendered, mut total) = (Vec::new(), Vec::new(), Vec::new());
    for rep in 0..reps {
        let rs = egui_kittest::wgpu::create_render_state(
            egui_kittest::wgpu::default_wgpu_setup(),
            egui_wgpu::RendererOptions::PREDICTABLE,
        );
        let app = ViewerApp::with_settings(Settings::default(), Some(rs.clone()));
        let mut h = Harness::builder()
            .with_size(egui::vec2(1100.0, 700.0))
            .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
            .build_ui_state(|ui, app: &mut ViewerApp| app.ui_content(ui), app);
        let start = Instant::now();
        let wait = |h: &mut Harness<'_, ViewerApp>, id: u64, before: Option<f64>| {
            while h.state().set_id() <= id || h.state().latency() == before {
                assert!(
                    start.elapsed() < Duration::from_secs(120),
                    "no set in 120 s"
                );
                h.step();
                std::thread::sleep(Duration::from_millis(1));
            }
        };
        wait(&mut h, 0, None);
        h.render().expect("render");
        let (id, before) = (h.state().set_id(), h.state().latency());
        h.state_mut().settings.radius = radius;
        wait(&mut h, id, before);
        let latency = h.state().latency().expect("drawn");
        let t = Instant::now();
        let image = h.render().expect("render");
        let draw = t.elapsed().as_secs_f64();
        let n = h.state().current.as_ref().map_or(0, |g| g.set.len());
        println!(
            "start {rep}: {n} samples on screen {latency:.3} s after the change, its frame \
             rendered ({}x{}) in {draw:.3} s: {:.3} s",
            image.width(),
            image.height(),
            latency + draw
        );
        // Let the run's statistics finish, so the next start has the cores to itself.
        while h.state().busy() {
            h.step();
            std::thread::sleep(Duration::from_millis(5));
        }
        shown.push(latency);
        rendered.push(draw);
        total.push(latency + draw);
    }
    println!(
        "median over {reps}: shown {:.3} s, rendered {:.3} s, change to picture {:.3} s \
         ({} threads available)",
        median(shown),
        median(rendered),
        median(total),
        std::thread::available_parallelism().map_or(1, usize::from)
    );
}
