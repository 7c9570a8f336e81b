//! The one place WGSL is loaded: every shader of `shaders/`, by name.

/// `shaders/points.wgsl`: instanced disks and the grid overlay.
pub const POINTS: &str = include_str!("../../../shaders/points.wgsl");
/// `shaders/spectrum.wgsl`: the periodogram compute shader.
pub const SPECTRUM: &str = include_str!("../../../shaders/spectrum.wgsl");

/// `shaders/dither.wgsl`: ordered dithering with a tiled blue-noise mask (compute).
pub const DITHER: &str = include_str!("../../../shaders/dither.wgsl");

/// `shaders/phases.wgsl`: one step of the exact phases sampler (compute).
pub const PHASES: &str = include_str!("../../../shaders/phases.wgsl");

/// `shaders/noise.wgsl`: void-and-cluster's whole loop, one workgroup a lane (compute).
pub const NOISE: &str = include_str!("../../../shaders/noise.wgsl");

/// `shaders/trace.wgsl`: the distribution ray tracer (compute).
pub const TRACE: &str = include_str!("../../../shaders/trace.wgsl");

/// `shaders/surface.wgsl`: a shaded mesh and depth-shaded dots on it (the 3D view).
pub const SURFACE: &str = include_str!("../../../shaders/surface.wgsl");

/// `shaders/gbn.wgsl`: one iteration of Gaussian blue noise on the lattice (compute).
pub const GBN: &str = include_str!("../../../shaders/gbn.wgsl");

/// Every shipped shader as `(file name, source)`, for validation.
pub const ALL: [(&str, &str); 8] = [
    ("gbn.wgsl", GBN),
    ("surface.wgsl", SURFACE),
    ("points.wgsl", POINTS),
    ("dither.wgsl", DITHER),
    ("spectrum.wgsl", SPECTRUM),
    ("trace.wgsl", TRACE),
    ("phases.wgsl", PHASES),
    ("noise.wgsl", NOISE),
];

/// A shader module from one of the sources above.
#[must_use]
pub fn module(device: &wgpu::Device, name: &str, source: &str) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(name),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    })
}

/// A compute pipeline with a layout derived from the shader, from entry point `entry`.
#[must_use]
pub fn compute(
    device: &wgpu::Device,
    name: &str,
    source: &str,
    entry: &str,
) -> wgpu::ComputePipeline {
    let module = module(device, name, source);
    device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(entry),
        layout: None,
        module: &module,
        entry_point: Some(entry),
        compilation_options: wgpu::PipelineCompilationOptions::default(),
        cache: None,
    })
}

#[cfg(test)]
mod tests {
    /// Every shader parses and validates with naga: no GPU needed.
    #[test]
    fn shaders_validate() {
        for (name, src) in super::ALL {
            let module = naga::front::wgsl::parse_str(src)
                .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(src)));
            naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::empty(),
            )
            .validate(&module)
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        }
    }
}
