//! Variable density on the command line: `--density IMG|gradient[:AXIS] --rmin A --rmax B
//! [--gamma G] [--invert]`.

use super::names::message;
use anyhow::anyhow;
use clap::Args;
use poisson_core::{field::Density, field::DensitySource, field::Luma, field::RadiusMap};
use std::sync::Arc;

/// The density options, shared by the commands that sample or measure.
#[derive(Debug, Clone, Args)]
pub struct DensityArgs {
    /// A radius field in place of --radius: a picture (PNG, JPEG, TIFF, WebP, BMP or
    /// OpenEXR; dark is dense, stretched over the bounds with row 0 at the top), or
    /// `gradient[:AXIS]` (--rmin at the lower face of AXIS, default 0, to --rmax at the upper
    /// one).
    #[arg(long)]
    pub density: Option<String>,
    /// The radius where the picture is black (value 0). Needs --density.
    #[arg(long, allow_negative_numbers = true, requires = "density")]
    pub rmin: Option<f64>,
    /// The radius where the picture is white (value 1). Needs --density.
    #[arg(long, allow_negative_numbers = true, requires = "density")]
    pub rmax: Option<f64>,
    /// r = rmin + (rmax - rmin) * v^gamma for the value v in [0, 1].
    #[arg(
        long,
        default_value_t = poisson_core::limits::DEFAULT_GAMMA,
        allow_negative_numbers = true,
        requires = "density"
    )]
    pub gamma: f64,
    /// Use 1 - v: light is dense.
    #[arg(long, requires = "density")]
    pub invert: bool,
}

impl DensityArgs {
    /// The density these flags ask for in `dim` dimensions, `None` without --density.
    ///
    /// # Errors
    /// A missing --rmin or --rmax, an unreadable or undecodable picture, a bad gradient axis,
    /// and the radius map's errors, each naming its flag.
    pub fn density(&self, dim: usize) -> anyhow::Result<Option<Density>> {
        let Some(spec) = &self.density else {
            return Ok(None);
        };
        let map = self.map()?;
        let source = if let Some(rest) = spec.strip_prefix("gradient") {
            let axis = match rest.strip_prefix(':') {
                None if rest.is_empty() => 0,
                Some(a) => a.parse::<usize>().map_err(|_| {
                    anyhow!("--density {spec:?}: the gradient axis must be a whole number")
                })?,
                None => return Err(bad_gradient(spec)),
            };
            if axis >= dim {
                return Err(anyhow!(
                    "--density {spec:?}: the gradient axis must be below --dim {dim}"
                ));
            }
            DensitySource::Gradient { axis }
        } else {
            if dim != 2 {
                return Err(anyhow!(
                    "--density {spec:?}: a picture sets the density in 2D only, got --dim {dim}"
                ));
            }
            DensitySource::Image(Arc::new(picture(spec)?))
        };
        Ok(Some(Density { source, map }))
    }
}

impl DensityArgs {
    /// The radius map of --rmin, --rmax, --gamma and --invert (with --density).
    ///
    /// # Errors
    /// A missing --rmin or --rmax, and the map's errors, each naming its flag.
    pub fn map(&self) -> anyhow::Result<RadiusMap> {
        let (Some(r_min), Some(r_max)) = (self.rmin, self.rmax) else {
            return Err(anyhow!(
                "--density needs --rmin and --rmax: the radii where the field is 0 and 1"
            ));
        };
        let map = RadiusMap {
            r_min,
            r_max,
            gamma: self.gamma,
            invert: self.invert,
        };
        map.validate().map_err(|e| anyhow!(message(&e)))?;
        Ok(map)
    }
}

/// The picture of `--density FILE`.
///
/// # Errors
/// An unreadable or undecodable file, naming --density and the file.
pub fn picture(spec: &str) -> anyhow::Result<Luma> {
    picture_file("--density", spec)
}

/// The picture at `path`, errors naming `arg` (the flag or argument that gave it).
///
/// # Errors
/// An unreadable or undecodable file.
pub fn picture_file(arg: &str, path: &str) -> anyhow::Result<Luma> {
    let bytes =
        std::fs::read(path).map_err(|e| anyhow!("{arg} {path:?}: cannot read the picture: {e}"))?;
    poisson_io::read_picture(&bytes).map_err(|e| anyhow!("{arg} {path:?}: {e}"))
}

fn bad_gradient(spec: &str) -> anyhow::Error {
    anyhow!("--density {spec:?}: write gradient or gradient:AXIS")
}
