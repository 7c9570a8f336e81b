//! The declarations of `noise` and `dither`: blue-noise masks and dithering with them.

use clap::Args;

/// `noise`.
#[derive(Debug, Args)]
pub struct NoiseArgs {
    /// The mask's size: W, WxH or WxHxDEPTH pixels.
    #[arg(long, default_value = "64x64")]
    pub size: String,
    /// void-cluster (blue over every axis) or stbn (spatiotemporal: WxHxDEPTH, each slice
    /// blue, each pixel's values over the slices blue).
    #[arg(long, default_value = "void-cluster")]
    pub kind: String,
    /// Independent masks, one a channel (1 to 4: grey, grey+alpha, RGB, RGBA).
    #[arg(long, default_value_t = 1)]
    pub channels: usize,
    /// The energy kernel's sigma in pixels (1.5 as Ulichney; 1.9 is also common).
    #[arg(long, default_value_t = poisson_noise::DEFAULT_SIGMA, allow_negative_numbers = true)]
    pub sigma: f64,
    /// The temporal sigma of an stbn mask, in slices.
    #[arg(long, default_value_t = poisson_noise::DEFAULT_SIGMA, allow_negative_numbers = true)]
    pub time_sigma: f64,
    /// The seed (channel c uses seed + c).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Bits a value in a PNG (8 or 16; a 16-bit PNG keeps every rank of up to 65,536 pixels).
    #[arg(long, default_value_t = 8)]
    pub bits: u32,
    /// scalar (a rank a pixel), unit2 or unit3 (a unit vector a pixel, arranged by
    /// blue-noise dithered sampling's energy; PNG: (c + 1) / 2 in red, green, blue; .npy:
    /// float32 with the components last).
    #[arg(long, default_value = "scalar")]
    pub values: String,
    /// Swap trials a pixel for unit-vector masks.
    #[arg(long, default_value_t = poisson_noise::DEFAULT_SWEEPS)]
    pub sweeps: usize,
    /// Threads (0: every core). The mask does not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// The device (`--device`, `--adapter`).
    #[command(flatten)]
    pub device: super::device::DeviceArgs,
    /// mask.png or mask.exr (1D or 2D; EXR: rank / n as 32-bit floats), a folder (3D: one PNG
    /// a slice) or mask.npy (the exact ranks as uint32, shape (DEPTH, H, W[, CHANNELS])).
    #[arg(long)]
    pub out: String,
}

/// `dither`.
#[derive(Debug, Args)]
pub struct DitherArgs {
    /// The picture: PNG, JPEG, TIFF, WebP, BMP or OpenEXR (colour is taken as its luminance,
    /// alpha over white; docs/pictures.md).
    pub image: String,
    /// The mask: a 2D mask PNG (8- or 16-bit grey) or a 2D .npy of ranks, no larger than the
    /// picture.
    #[arg(long)]
    pub mask: String,
    /// Grey levels of the output (2 to 256).
    #[arg(long, default_value_t = 2)]
    pub levels: u32,
    /// The dithered picture (PNG, 8-bit grey).
    #[arg(long)]
    pub out: String,
    /// Dither on the GPU (the `dither` shader; the same bytes as on the CPU).
    #[arg(long)]
    pub gpu: bool,
    /// With --gpu: the first adapter whose name contains NAME.
    #[arg(long)]
    pub adapter: Option<String>,
}
