//! The values of flags that are more than a number: `--radius` (one or one per axis) and
//! `--periodic` (every axis or the axes named), with the parsers clap calls for them.

use anyhow::anyhow;

/// `--radius`: one minimum distance, or one per axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Radii(pub Vec<f64>);

impl Radii {
    /// The smallest of the radii (the one radius when there is one).
    #[must_use]
    pub fn smallest(&self) -> f64 {
        self.0.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// The per-axis radii, when more than one was given.
    #[must_use]
    pub fn per_axis(&self) -> Vec<f64> {
        if self.0.len() > 1 {
            self.0.clone()
        } else {
            Vec::new()
        }
    }
}

/// `--periodic`: every axis, or the axes named.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Periodic {
    /// `--periodic` alone: every axis.
    All,
    /// `--periodic 0,2`: these axes.
    Axes(Vec<usize>),
}

impl Periodic {
    /// Whether a picture or spectrum of axes `i` and `j` wraps: `--periodic` absent or naming
    /// neither gives false, every axis or both true.
    ///
    /// # Errors
    /// One of the two axes periodic and the other not (a plane's window wraps both or neither).
    pub fn on_plane(flag: Option<&Self>, i: usize, j: usize) -> anyhow::Result<bool> {
        match flag {
            None => Ok(false),
            Some(Self::All) => Ok(true),
            Some(Self::Axes(v)) => match (v.contains(&i), v.contains(&j)) {
                (a, b) if a == b => Ok(a),
                _ => Err(anyhow!(
                    "--periodic {}: the plane of axes {i},{j} wraps on both axes or neither",
                    v.iter().map(usize::to_string).collect::<Vec<_>>().join(",")
                )),
            },
        }
    }
}

pub(super) fn parse_periodic(s: &str) -> anyhow::Result<Periodic> {
    if s == "all" {
        return Ok(Periodic::All);
    }
    s.split(',')
        .map(|x| {
            x.trim().parse::<usize>().map_err(|_| {
                anyhow!(
                    "{x:?} is not an axis number (axes from 0, comma-separated: 0,2; or no \
                     value for every axis)"
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Periodic::Axes)
}

pub(super) fn parse_radii(s: &str) -> anyhow::Result<Radii> {
    s.split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .ok()
                .filter(|r| r.is_finite())
                .ok_or_else(|| {
                    anyhow!("{x:?} is not a finite number (one radius, or one per axis: 0.01,0.04)")
                })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Radii)
}
