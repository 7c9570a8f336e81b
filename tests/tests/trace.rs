//! The ray tracer on the software adapter: golden images of the shipped scenes, and the GPU
//! against its CPU twin on the same samples.

use poisson_tests::{check_snapshot, gpu};
use poisson_trace::{Frame, SamplerKind, load, pack, render_cpu, render_gpu, samples, to_image};

/// A GPU render and a CPU-twin render of the same samples.
type Pair = (Vec<[f32; 4]>, Vec<[f32; 4]>);

const W: u32 = 64;
const H: u32 = 48;
const SPP: usize = 8;

fn render(name: &str, kind: SamplerKind) -> Option<Pair> {
    let gpu = gpu()?;
    let scene = load(name).expect("shipped scene");
    let dim = scene.layout().dim;
    let s = samples(kind, (W * H) as usize, SPP, dim, 3).expect("samples");
    let packed = pack(&scene, W, H);
    let frame = Frame {
        width: W,
        height: H,
        spp: SPP,
        dim,
    };
    let on_gpu = render_gpu(&gpu, &packed, &s, frame).expect("GPU render");
    let on_cpu = render_cpu(&packed, &s, frame);
    Some((on_gpu, on_cpu))
}

#[test]
fn shipped_scenes_match_their_golden_images() {
    for name in ["pinhole", "focus", "motion", "everything"] {
        let Some((on_gpu, _)) = render(name, SamplerKind::Poisson) else {
            return;
        };
        check_snapshot(&format!("trace_{name}_{W}x{H}"), &to_image(&on_gpu, W, H));
    }
}

#[test]
fn gpu_matches_the_cpu_twin() {
    for name in ["pinhole", "everything"] {
        for kind in SamplerKind::ALL {
            let Some((g, c)) = render(name, kind) else {
                return;
            };
            let n = g.len() as f64;
            let mut sum = 0.0f64;
            let mut far = 0usize;
            for (a, b) in g.iter().zip(&c) {
                let d = (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0f32, f32::max);
                sum += f64::from(d);
                far += usize::from(d > 0.1);
            }
            let mean = sum / n;
            // Only rays that graze an edge may land differently (sqrt, sin, cos in the shader
            // are not bit-equal to Rust's): a tiny mean and a handful of pixels.
            assert!(
                mean < 2e-3,
                "{name} {}: mean difference {mean}",
                kind.name()
            );
            assert!(
                (far as f64) < 0.01 * n,
                "{name} {}: {far} pixels differ by more than 0.1",
                kind.name()
            );
        }
    }
}
