//! Issue 45, item 7 between the CLI and the viewer: the option sets both can express (radius,
//! dimension, seed, k, box or ball, periodic, algorithm, a gradient field, initial points)
//! give equal descriptions of the run (`Params`) through the CLI's flag conversion and the
//! viewer's settings, and the same set through `poisson_run`.

use clap::Parser;
use poisson_core::Params;
use poisson_lab::flags::{Cli, Command, sample_params};
use poisson_run::{Device, Run};
use poisson_viewer::{DensityChoice, Settings, ShapeChoice, worker};
use std::path::Path;

fn cli_params(flags: &[&str]) -> Params {
    let mut argv = vec!["poisson-lab", "generate"];
    argv.extend_from_slice(flags);
    let Some(Command::Generate(g)) = Cli::try_parse_from(&argv).expect("flags parse").command
    else {
        panic!("not generate: {argv:?}");
    };
    sample_params(&g.sample).expect("the flags convert")
}

fn set(p: &Params) -> poisson_core::PointSet {
    let run = Run::new(p, &Device::Cpu).expect("a CPU run");
    run.generate(&mut |_| {}, None).expect("it runs").set
}

fn check(cases: &[(Vec<&str>, Settings)]) {
    for (flags, settings) in cases {
        let cli = cli_params(flags);
        let (viewer, mask) = worker::plan(settings).expect("the viewer plans it");
        assert!(mask.is_none());
        assert_eq!(cli, viewer, "{flags:?}");
        assert_eq!(set(&cli), set(&viewer), "{flags:?}");
    }
}

#[test]
fn plain_runs_are_described_alike() {
    check(&[
        (
            vec!["--radius", "0.02", "--seed", "1"],
            Settings {
                radius: 0.02,
                seed: 1,
                shape: ShapeChoice::Rectangle,
                ..Settings::default()
            },
        ),
        (
            vec!["--radius", "0.01", "--shape", "ball"],
            Settings::default(),
        ),
        (
            vec![
                "--dim",
                "3",
                "--radius",
                "0.08",
                "--periodic",
                "--seed",
                "4",
                "--k",
                "12",
            ],
            Settings {
                dim: 3,
                radius: 0.08,
                periodic: true,
                seed: 4,
                k: 12,
                shape: ShapeChoice::Rectangle,
                ..Settings::default()
            },
        ),
        (
            vec!["--radius", "0.03", "--algorithm", "maximal", "--seed", "5"],
            Settings {
                radius: 0.03,
                algorithm: "maximal".into(),
                seed: 5,
                shape: ShapeChoice::Rectangle,
                ..Settings::default()
            },
        ),
        (
            vec![
                "--radius",
                "0.02",
                "--algorithm",
                "dart",
                "--shape",
                "ball",
                "--seed",
                "6",
            ],
            Settings {
                radius: 0.02,
                algorithm: "dart".into(),
                seed: 6,
                ..Settings::default()
            },
        ),
    ]);
}

#[test]
fn fields_initial_points_and_the_lattice_are_described_alike() {
    let initial = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/equivalence/initial.csv");
    let initial = initial.to_str().expect("a UTF-8 path").to_string();
    check(&[
        (
            vec![
                "--density",
                "gradient",
                "--rmin",
                "0.01",
                "--rmax",
                "0.04",
                "--gamma",
                "2",
                "--invert",
                "--seed",
                "7",
            ],
            Settings {
                density: DensityChoice::Gradient,
                r_min: 0.01,
                r_max: 0.04,
                gamma: 2.0,
                invert: true,
                seed: 7,
                shape: ShapeChoice::Rectangle,
                ..Settings::default()
            },
        ),
        (
            vec!["--radius", "0.05", "--initial", &initial, "--seed", "8"],
            Settings {
                radius: 0.05,
                seed: 8,
                initial: Some(initial.clone()),
                shape: ShapeChoice::Rectangle,
                ..Settings::default()
            },
        ),
        (
            vec!["--radius", "0.01", "--algorithm", "phases", "--seed", "9"],
            Settings {
                radius: 0.01,
                algorithm: "phases".into(),
                seed: 9,
                shape: ShapeChoice::Rectangle,
                ..Settings::default()
            },
        ),
    ]);
}

/// `--periodic` alone is every axis, `--periodic 0,2` those axes: the description names the
/// axes, and the set is the core sampler's with exactly those axes wrapping.
#[test]
fn periodic_axes_are_described_axis_by_axis() {
    let every = cli_params(&["--dim", "2", "--radius", "0.05", "--periodic"]);
    let named = cli_params(&["--dim", "2", "--radius", "0.05", "--periodic", "1,0"]);
    assert_eq!(every, named);
    assert!(every.periodic() && every.periodic_axes() == [0, 1]);
    let some = cli_params(&[
        "--dim",
        "3",
        "--radius",
        "0.1",
        "--periodic",
        "0,2",
        "--seed",
        "4",
    ]);
    assert_eq!(
        (some.periodic_axes(), some.periodic()),
        (&[0, 2][..], false)
    );
    assert!(some.partly_periodic());
    let want = poisson_core::Sampler::<3>::new(0.1)
        .with_seed(4)
        .with_periodic_axes([true, false, true])
        .generate()
        .expect("the core's set");
    assert_eq!(set(&some), poisson_core::PointSet::from_points(&want));
    let none = cli_params(&["--dim", "3", "--radius", "0.1", "--seed", "4"]);
    assert_ne!(set(&some), set(&none));
}
