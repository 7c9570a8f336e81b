//! The one table from the libraries' parameter names to this command line's flags.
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

impl Named for poisson_gpu::GpuError {
    fn parameter(&self) -> Option<&'static str> {
        poisson_gpu::GpuError::parameter(self)
    }
}

/// The message a user sees: the library's, with its parameter spelled as the flag. A message
/// that starts with the parameter's name gets the flag in its place ("radius must be ..."
/// becomes "--radius must be ..."); any other gets the flag in front ("--dim: dimension must
/// be ...").
#[must_use]
pub fn message(e: &impl Named) -> String {
    let msg = e.to_string();
    let Some((param, flag)) = e.parameter().and_then(|p| Some((p, flag(p)?))) else {
        return msg;
    };
    match msg.strip_prefix(param) {
        Some(rest) if rest.starts_with([' ', ':']) => format!("{flag}{rest}"),
        _ => format!("{flag}: {msg}"),
    }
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
}
