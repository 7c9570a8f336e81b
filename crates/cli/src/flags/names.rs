//! The one table from the libraries' parameter names to this command line's flags, and the
//! names of the flags the commands' own messages use.
//!
//! Library errors name the parameter they are about (`poisson_core::Error::parameter`,
//! `poisson_gpu::GpuError::parameter`); only here does a parameter get its flag spelling.

use std::fmt::Display;

/// Library parameter name, then the flag that sets it.
pub const FLAGS: &[(&str, &str)] = &[
    ("radius", "--radius"),
    ("count", "--count"),
    ("initial", "--initial"),
    ("polygon", "--polygon"),
    ("k", "--k"),
    ("dim", "--dim"),
    ("bounds", "--bounds"),
    // A ball is the one inscribed in the bounds.
    ("ball", "--bounds"),
    ("shape", "--shape"),
    ("domain", "--shape/--bounds"),
    ("periodic", "--periodic"),
    ("algorithm", "--algorithm"),
    ("memory_budget", "--memory-mib"),
    ("threads", "--threads"),
    ("tile_size", "--tile-size"),
    ("r_min", "--rmin"),
    ("r_max", "--rmax"),
    ("gamma", "--gamma"),
    ("image", "--density"),
    ("radius_field", "--density"),
    ("density", "--density"),
    ("gradient", "--density"),
    ("axis", "--density"),
    ("dot_scale", "--dot-scale"),
    ("format", "--format"),
    ("size", "--size"),
    ("axes", "--axes"),
    ("adapter", "--adapter"),
    ("frequencies", "--frequencies"),
    ("spp", "--spp"),
    ("sampler", "--sampler"),
    ("dims", "--dims"),
    ("algorithms", "--algorithms"),
    ("ks", "--ks"),
    ("seeds", "--seeds"),
    ("sigma", "--sigma"),
    ("time_sigma", "--time-sigma"),
    ("kind", "--kind"),
    ("mask", "--mask"),
    ("levels", "--levels"),
    ("values", "--values"),
    ("device", "--device"),
    ("mesh", "--mesh"),
    ("vertex_radii", "--mesh"),
    ("face_weights", "--face-weights"),
    ("uvs", "--mesh"),
    ("iterations", "--iterations"),
    ("step", "--step"),
    ("keep_radius", "--keep-radius"),
    ("method", "--method"),
    ("classes", "--classes"),
    ("class_rule", "--class-rule"),
    ("class_count", "--class-count"),
    ("class_density", "--class-density"),
    ("stable", "--stable"),
];

// The flags the commands name in their own messages; `NAMED` lists them for the test that
// checks each against clap's command tree.
/// `--adapter`.
pub const ADAPTER: &str = "--adapter";
/// `--algorithm`.
pub const ALGORITHM: &str = "--algorithm";
/// `--classes`.
pub const CLASSES: &str = "--classes";
/// `--class`.
pub const CLASS: &str = "--class";
/// `--algorithms`.
pub const ALGORITHMS: &str = "--algorithms";
/// `--device`.
pub const DEVICE: &str = "--device";
/// `--count`.
pub const COUNT: &str = "--count";
/// `--axes`.
pub const AXES: &str = "--axes";
/// `--density`.
pub const DENSITY: &str = "--density";
/// `--dim`.
pub const DIM: &str = "--dim";
/// `--dims`.
pub const DIMS: &str = "--dims";
/// `--dot-scale`.
pub const DOT_SCALE: &str = "--dot-scale";
/// `--format`.
pub const FORMAT: &str = "--format";
/// `--frequencies`.
pub const FREQUENCIES: &str = "--frequencies";
/// `--initial`.
pub const INITIAL: &str = "--initial";
/// `--input`.
pub const INPUT: &str = "--input";
/// `--iterations`.
pub const ITERATIONS: &str = "--iterations";
/// `--keep-radius`.
pub const KEEP_RADIUS: &str = "--keep-radius";
/// `--k`.
pub const K: &str = "--k";
/// `--method`.
pub const METHOD: &str = "--method";
/// `--ks`.
pub const KS: &str = "--ks";
/// `--mesh`.
pub const MESH: &str = "--mesh";
/// `--face-weights`.
pub const FACE_WEIGHTS: &str = "--face-weights";
/// `--dot-size`.
pub const DOT_SIZE: &str = "--dot-size";
/// `--with-faces`.
pub const WITH_FACES: &str = "--with-faces";
/// `--memory-mib`.
pub const MEMORY_MIB: &str = "--memory-mib";
/// `--out`.
pub const OUT: &str = "--out";
/// `--periodic`.
pub const PERIODIC: &str = "--periodic";
/// `--phases`.
pub const PHASES: &str = "--phases";
/// `--points`.
pub const POINTS: &str = "--points";
/// `--radial`.
pub const RADIAL: &str = "--radial";
/// `--radius`.
pub const RADIUS: &str = "--radius";
/// `--reps`.
pub const REPS: &str = "--reps";
/// `--rmax`.
pub const RMAX: &str = "--rmax";
/// `--rmin`.
pub const RMIN: &str = "--rmin";
/// `--sampler`.
pub const SAMPLER: &str = "--sampler";
/// `--sets`.
pub const SETS: &str = "--sets";
/// `--shape`.
pub const SHAPE: &str = "--shape";
/// `--size`.
pub const SIZE: &str = "--size";
/// `--spectrum`.
pub const SPECTRUM: &str = "--spectrum";
/// `--spp`.
pub const SPP: &str = "--spp";
/// `--kind`.
pub const KIND: &str = "--kind";
/// `--channels`.
pub const CHANNELS: &str = "--channels";
/// `--bits`.
pub const BITS: &str = "--bits";
/// `--mask`.
pub const MASK: &str = "--mask";
/// `--levels`.
pub const LEVELS: &str = "--levels";
/// `--values`.
pub const VALUES: &str = "--values";

/// Every flag constant above.
pub const NAMED: &[&str] = &[
    ADAPTER,
    CLASSES,
    CLASS,
    ALGORITHM,
    DEVICE,
    COUNT,
    ALGORITHMS,
    AXES,
    DENSITY,
    DIM,
    DIMS,
    DOT_SCALE,
    FORMAT,
    FREQUENCIES,
    INITIAL,
    ITERATIONS,
    KEEP_RADIUS,
    METHOD,
    INPUT,
    K,
    KS,
    MEMORY_MIB,
    MESH,
    WITH_FACES,
    OUT,
    PERIODIC,
    PHASES,
    POINTS,
    RADIAL,
    RADIUS,
    REPS,
    RMAX,
    RMIN,
    SAMPLER,
    SETS,
    SHAPE,
    SIZE,
    SPECTRUM,
    SPP,
    KIND,
    CHANNELS,
    BITS,
    MASK,
    LEVELS,
    VALUES,
    FACE_WEIGHTS,
    DOT_SIZE,
];

/// The flag of a library parameter.
#[must_use]
pub fn flag(parameter: &str) -> Option<&'static str> {
    FLAGS.iter().find(|(p, _)| *p == parameter).map(|(_, f)| *f)
}

/// An error that may name a library parameter.
pub trait Named: Display {
    /// The parameter, as the library names it.
    fn parameter(&self) -> Option<&'static str>;
}

impl Named for poisson_core::Error {
    fn parameter(&self) -> Option<&'static str> {
        poisson_core::Error::parameter(self)
    }
}

impl Named for poisson_noise::NoiseError {
    fn parameter(&self) -> Option<&'static str> {
        poisson_noise::NoiseError::parameter(self)
    }
}

impl Named for poisson_gpu::GpuError {
    fn parameter(&self) -> Option<&'static str> {
        poisson_gpu::GpuError::parameter(self)
    }
}

/// The message a user sees: the library's, with its parameter spelled as the flag. A message
/// that starts with the parameter's name gets the flag in its place ("radius must be ..."
/// becomes "--radius must be ..."); any other gets the flag in front ("--dim: dimension must
/// be ...").
/// Other parameters the message names (`r_max` in "r_min must be at most r_max") are spelled
/// as their flags too: the names with an underscore, which are never English words.
#[must_use]
pub fn message(e: &impl Named) -> String {
    let msg = spell_others(&e.to_string(), e.parameter());
    let Some((param, flag)) = e.parameter().and_then(|p| Some((p, flag(p)?))) else {
        return msg;
    };
    match msg.strip_prefix(param) {
        Some(rest) if rest.starts_with([' ', ':']) => format!("{flag}{rest}"),
        _ => format!("{flag}: {msg}"),
    }
}

/// `msg` with each parameter name that holds an underscore, other than `own`, replaced by
/// its flag where it stands as a whole word.
fn spell_others(msg: &str, own: Option<&str>) -> String {
    let mut out = msg.to_string();
    for (param, flag) in FLAGS {
        if !param.contains('_') || Some(*param) == own {
            continue;
        }
        let mut from = 0;
        while let Some(at) = out[from..].find(param).map(|i| i + from) {
            let end = at + param.len();
            let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
            if word(out[..at].chars().next_back()) || word(out[end..].chars().next()) {
                from = end;
                continue;
            }
            out.replace_range(at..end, flag);
            from = at + flag.len();
        }
    }
    out
}

/// [`message`] as an error.
#[must_use]
pub fn user_error(e: &impl Named) -> anyhow::Error {
    anyhow::anyhow!(message(e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use poisson_core::Error;

    #[test]
    fn other_parameters_in_a_message_are_spelled_as_flags() {
        let e = Error::parameter_error("r_min", "must be at most r_max (0.01), got 0.02");
        assert_eq!(
            message(&e),
            "--rmin must be at most --rmax (0.01), got 0.02"
        );
        let e = Error::parameter_error("radius", "needs more than memory_budget_x; r_maxed");
        assert_eq!(
            message(&e),
            "--radius needs more than memory_budget_x; r_maxed"
        );
    }

    #[test]
    fn every_core_parameter_has_a_flag() {
        let errors = [
            Error::InvalidRadius(-1.0),
            Error::InvalidK(0),
            Error::InvalidBounds {
                axis: 0,
                min: 1.0,
                max: 0.0,
            },
            Error::InvalidBall { radius: -1.0 },
            Error::InvalidDimension { got: 0, max: 12 },
            Error::AlgorithmDimension {
                algorithm: "maximal",
                got: 5,
                max: 4,
            },
            Error::PeriodicNeedsBox { shape: "ball" },
            Error::EmptyDomain { tries: 1 },
            Error::parameter_error("shape", "must be box or ball"),
            Error::parameter_error("format", "must be csv"),
        ];
        for e in errors {
            let p = e.parameter().expect("a parameter");
            let f = flag(p).unwrap_or_else(|| panic!("no flag for {p}"));
            assert!(message(&e).starts_with(f), "{}", message(&e));
        }
    }

    #[test]
    fn the_name_is_replaced_or_prefixed() {
        assert_eq!(
            message(&Error::InvalidRadius(-1.0)),
            "--radius must be a finite number > 0, got -1"
        );
        assert_eq!(
            message(&Error::InvalidDimension { got: 0, max: 12 }),
            "--dim: dimension must be between 1 and 12, got 0"
        );
        assert_eq!(message(&Error::Cancelled), "cancelled");
        let gpu = poisson_gpu::GpuError::parameter_error("frequencies", "must be even, got 3");
        assert_eq!(message(&gpu), "--frequencies must be even, got 3");
    }

    /// Every long flag of every subcommand, from clap's command tree.
    fn clap_flags() -> std::collections::BTreeSet<String> {
        fn walk(c: &clap::Command, out: &mut std::collections::BTreeSet<String>) {
            for a in c.get_arguments() {
                if let Some(l) = a.get_long() {
                    out.insert(format!("--{l}"));
                }
            }
            for s in c.get_subcommands() {
                walk(s, out);
            }
        }
        let mut out = std::collections::BTreeSet::new();
        walk(
            &<crate::flags::Cli as clap::CommandFactory>::command(),
            &mut out,
        );
        out
    }

    #[test]
    fn every_flag_in_the_table_and_the_names_is_a_real_flag() {
        let real = clap_flags();
        assert!(real.contains("--radius") && real.len() > 40, "{real:?}");
        for (param, flags) in FLAGS {
            for f in flags.split('/') {
                assert!(
                    real.contains(f),
                    "FLAGS maps {param:?} to {f:?}, which no command has"
                );
            }
        }
        for f in NAMED {
            assert!(
                real.contains(*f),
                "names.rs names {f:?}, which no command has"
            );
        }
        // The check fails for a flag that is not there.
        assert!(!real.contains("--no-such-flag"));
    }
}
