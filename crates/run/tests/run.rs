//! The one place a run starts: the CPU's set is the sampler's, a GPU's the CPU twin's byte
//! for byte (lavapipe in CI; `POISSON_LAB_SKIP_GPU=1` skips those, saying so), a GPU asked
//! for another algorithm is refused before any work, and the in-memory choice follows the
//! run's kind.

use poisson_core::{Algorithm, Params, PointSet, Spacing};
use poisson_run::{Device, GPU_ALGORITHM, Run, RunError, algorithm_for};

fn skip_gpu() -> bool {
    let skip = std::env::var_os("POISSON_LAB_SKIP_GPU").is_some_and(|v| v == "1");
    if skip {
        eprintln!("SKIPPED: POISSON_LAB_SKIP_GPU=1, the GPU run did not happen");
    }
    skip
}

fn params(dim: usize, spacing: Spacing) -> Params {
    let mut p = Params::new(dim, spacing);
    p = p.with_seed(9);
    p
}

fn sampler_set(p: &Params) -> PointSet {
    p.build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .expect("the sampler runs")
}

#[test]
fn the_cpu_run_is_the_samplers_set_and_reports_what_it_achieved() {
    for p in [
        params(2, Spacing::Radius(0.02)),
        params(3, Spacing::Radius(0.08)),
        params(2, Spacing::Radius(0.004)),
        params(2, Spacing::Count(400)),
    ] {
        let run = Run::new(&p, &Device::Cpu).expect("a CPU run");
        let made = run.generate(&mut |_| {}, None).expect("it runs");
        assert_eq!(made.set, sampler_set(&p), "{p:?}");
        assert!(made.dispatches.is_none() && run.plan().is_none() && run.adapter().is_none());
        if p.count().is_some() {
            assert_eq!(made.set.len(), 400);
            assert!(made.achieved.radius > 0.02 && made.achieved.radius < 0.08);
            assert!(made.achieved.runs >= 1);
            // The outcome names the spacing the set keeps: the radius the search found.
            assert_eq!(made.spacing, Spacing::Radius(made.achieved.radius));
        } else {
            assert_eq!(Some(made.achieved.radius), p.radius());
            assert_eq!(&made.spacing, p.spacing());
        }
        // The stream hands over the same coordinates, in the same order.
        let mut streamed = Vec::new();
        let (n, _) = run
            .stream(
                &mut |c| {
                    streamed.extend_from_slice(c);
                    Ok(())
                },
                &mut |_| {},
                None,
            )
            .expect("it streams");
        assert_eq!((n, &streamed), (made.set.len(), &made.set.coords));
    }
}

#[test]
fn a_set_is_made_in_memory_where_a_whole_run_reports_on_it() {
    let in_memory = |p: &Params| Run::new(p, &Device::Cpu).expect("a run").in_memory();
    assert!(in_memory(&params(2, Spacing::Count(300))));
    let mut progressive = params(2, Spacing::Radius(0.05));
    progressive = progressive.with_progressive(true);
    assert!(in_memory(&progressive));
    let mut initial = params(2, Spacing::Radius(0.05));
    initial = initial.with_initial(Some(PointSet {
        dim: 2,
        coords: vec![0.5, 0.5],
    }));
    assert!(in_memory(&initial));
    assert!(!in_memory(&params(2, Spacing::Radius(0.004))));
}

#[test]
fn a_gpu_implies_phases_and_refuses_any_other_algorithm_before_any_work() {
    let gpu = Device::Gpu { adapter: None };
    assert_eq!(algorithm_for(&gpu, None).ok(), Some(Some(GPU_ALGORITHM)));
    assert_eq!(
        algorithm_for(&gpu, Some(GPU_ALGORITHM)).ok(),
        Some(Some(GPU_ALGORITHM))
    );
    assert!(matches!(
        algorithm_for(&gpu, Some(Algorithm::Dart)),
        Err(RunError::GpuAlgorithm(Algorithm::Dart))
    ));
    assert_eq!(algorithm_for(&Device::Cpu, None).ok(), Some(None));
    assert_eq!(
        algorithm_for(&Device::Cpu, Some(Algorithm::Maximal)).ok(),
        Some(Some(Algorithm::Maximal))
    );
    // Refused by the parameters before an adapter is looked for (this holds without one).
    let e = Run::new(&params(2, Spacing::Radius(0.02)), &gpu).expect_err("bridson on a GPU");
    assert!(
        matches!(e, RunError::GpuAlgorithm(Algorithm::Bridson)),
        "{e}"
    );
    assert!(e.to_string().contains("phases"), "{e}");
    let mut ball = params(2, Spacing::Radius(0.02));
    ball = ball.with_algorithm(GPU_ALGORITHM);
    ball = ball.with_shape(poisson_core::ShapeKind::Ball);
    let e = Run::new(&ball, &gpu).expect_err("phases samples boxes");
    assert!(
        matches!(&e, RunError::Core(c) if c.parameter() == Some("algorithm")),
        "{e}"
    );
}

#[test]
fn the_gpu_writes_the_cpu_twins_bytes() {
    if skip_gpu() {
        return;
    }
    for (dim, r, periodic) in [(2, 0.01, false), (3, 0.06, true)] {
        let mut p = params(dim, Spacing::Radius(r));
        p = p.with_algorithm(GPU_ALGORITHM);
        p = p.with_periodic(periodic);
        let run = Run::new(&p, &Device::Gpu { adapter: None }).unwrap_or_else(|e| {
            panic!("no GPU run ({e}); CI needs lavapipe, or set POISSON_LAB_SKIP_GPU=1 to skip")
        });
        assert!(run.in_memory() && run.adapter().is_some() && run.plan().is_some());
        let made = run
            .generate(&mut |_| {}, None)
            .expect("the device runs the plan");
        assert_eq!(made.set, sampler_set(&p), "{dim}D r = {r}");
        assert!(made.dispatches.is_some_and(|d| d > 0));
        let mut pieces = 0;
        let (n, _) = run
            .stream(
                &mut |_| {
                    pieces += 1;
                    Ok(())
                },
                &mut |_| {},
                None,
            )
            .expect("it streams");
        assert_eq!((n, pieces), (made.set.len(), 1));
    }
}
