//! The one place where flags become values, layered after ripgrep's `flags/` and `hiargs`:
//! `defs.rs` declares every flag (clap derive), `convert.rs` turns them into library values,
//! `density.rs` does both for the density field's flags, `device.rs` for `--device`, `domain.rs` is `stats`' domain (flags, else the file's provenance), `mesh.rs` converts
//! for `--mesh`, `gbn.rs` for `--algorithm gbn`, its flags and `relax`'s, `noise.rs` declares `noise` and `dither`, `classes.rs` declares and converts the multi-class flags, `values.rs` parses
//! `--radius` and `--periodic`, and `names.rs` holds the table from
//! the libraries' parameter names to flags and the flag names the commands' messages use.
//! Command modules spell no flag: they name one through [`names`]'s constants.

mod classes;
mod convert;
mod defs;
mod density;
mod device;
mod domain;
mod gbn;
mod mesh;
pub mod names;
mod noise;
mod plot;
mod stipple;
mod values;

pub use classes::ClassArgs;
pub use convert::{parse_bounds, polygon_shape, read_points, sample_params, spacing};
pub use defs::*;
pub use density::{DensityArgs, picture_file};
pub use device::{Device, DeviceArgs};
pub use domain::stats_params;
pub use gbn::{GbnArgs, Keep, Method, RelaxArgs};
pub use mesh::{mesh_sampler, read_mesh};
pub use names::{FLAGS, Named, flag, message, user_error};
pub use noise::{DitherArgs, NoiseArgs};
pub use plot::{DotStyleArg, PlotArgs, SetOrder};
pub use stipple::{StippleArgs, StippleMethod};
pub use values::{Periodic, Radii};
