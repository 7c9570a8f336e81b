//! What a picture looks like: the style of its disks, the theme, the view and the options
//! that gather them.

use crate::error::{GpuError, Result};

/// How samples are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    /// Small dots of a fixed pixel size.
    #[default]
    Dots,
    /// Disks of radius r/2: they touch but never overlap, which shows the packing.
    Disks,
}

impl core::str::FromStr for Style {
    type Err = GpuError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "dots" => Ok(Self::Dots),
            "disks" => Ok(Self::Disks),
            _ => Err(GpuError::parameter_error(
                "style",
                format!("must be dots or disks, got {s:?}"),
            )),
        }
    }
}

/// Colour scheme: the seed paper's `make draw` (light on dark) and `make draw-white`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Theme {
    /// Light samples on a dark background.
    #[default]
    Dark,
    /// Dark samples on white.
    Light,
}

impl core::str::FromStr for Theme {
    type Err = GpuError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "dark" => Ok(Self::Dark),
            "light" => Ok(Self::Light),
            _ => Err(GpuError::parameter_error(
                "theme",
                format!("must be dark or light, got {s:?}"),
            )),
        }
    }
}

/// sRGB bytes to linear floats (the target is an sRGB format, so blending is linear).
pub(super) fn linear(rgb: [u8; 3], a: f32) -> [f32; 4] {
    let f = |c: u8| {
        let c = f32::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    [f(rgb[0]), f(rgb[1]), f(rgb[2]), a]
}

impl Theme {
    /// Background, sample, late-sample (by order) and grid colours, as sRGB bytes.
    #[must_use]
    pub fn palette(self) -> [[u8; 3]; 4] {
        match self {
            Self::Dark => [[16, 20, 24], [240, 230, 200], [90, 170, 255], [60, 70, 80]],
            Self::Light => [
                [255, 255, 255],
                [20, 20, 20],
                [200, 50, 40],
                [205, 205, 205],
            ],
        }
    }
}

/// The window of the domain that maps onto the image (y up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Lower-left corner in domain units.
    pub min: [f64; 2],
    /// Upper-right corner in domain units.
    pub max: [f64; 2],
}

impl View {
    /// The smallest window around `min..max` with the image's aspect ratio, centred, with
    /// a small margin.
    #[must_use]
    pub fn fit(min: [f64; 2], max: [f64; 2], width: u32, height: u32, margin: f64) -> Self {
        let (w, h) = (
            (max[0] - min[0]) * (1.0 + 2.0 * margin),
            (max[1] - min[1]) * (1.0 + 2.0 * margin),
        );
        let aspect = f64::from(width) / f64::from(height.max(1));
        let (w, h) = if w / h > aspect {
            (w, w / aspect)
        } else {
            (h * aspect, h)
        };
        let c = [0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1])];
        Self {
            min: [c[0] - 0.5 * w, c[1] - 0.5 * h],
            max: [c[0] + 0.5 * w, c[1] + 0.5 * h],
        }
    }

    /// Pixels per domain unit along x for an image `width` wide.
    #[must_use]
    pub fn scale(&self, width: u32) -> f64 {
        f64::from(width) / (self.max[0] - self.min[0])
    }
}

/// What to draw and how.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Dots or disks.
    pub style: Style,
    /// Colours.
    pub theme: Theme,
    /// The sampling radius (disks are r/2).
    pub radius: f64,
    /// Dot radius in pixels for [`Style::Dots`].
    pub dot_px: f32,
    /// Draw the background grid with this cell size (domain units) from `grid_origin`.
    pub grid: Option<f64>,
    /// Where grid line 0 lies (domain units).
    pub grid_origin: [f64; 2],
    /// Colour samples by insertion order.
    pub by_order: bool,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 1024,
            height: 1024,
            style: Style::Dots,
            theme: Theme::Dark,
            radius: 0.01,
            dot_px: 1.6,
            grid: None,
            grid_origin: [0.0, 0.0],
            by_order: false,
        }
    }
}
