//! The scene as the GPU reads it: `#[repr(C)]` Pod structs whose fields match, one for one,
//! the structs `Header`, `Sphere` and `Plane` of `shaders/trace.wgsl` (a vec3 and an f32
//! share one 16-byte slot, as in WGSL's storage layout). A unit test checks the sizes and
//! offsets against the shader itself through naga, so the two cannot drift apart.

use crate::scene::{Layout, Scene};
use crate::vec3::{cross, dot, normalize, sub};
use bytemuck::{Pod, Zeroable};

/// The camera, the lights and which sample dimension each effect reads (-1: the effect is
/// off and reads nothing).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Header {
    /// Camera position.
    pub origin: [f32; 3],
    /// tan(fov / 2).
    pub tan_half: f32,
    /// Unit forward vector.
    pub forward: [f32; 3],
    /// Lens radius (0 for a pinhole).
    pub aperture: f32,
    /// Unit right vector.
    pub right: [f32; 3],
    /// Distance to the plane in focus.
    pub focus: f32,
    /// Unit up vector.
    pub up: [f32; 3],
    /// Width over height.
    pub aspect: f32,
    /// Sky colour.
    pub sky: [f32; 3],
    /// Number of spheres.
    pub spheres: u32,
    /// Unit direction toward the sun.
    pub sun_dir: [f32; 3],
    /// Number of planes.
    pub planes: u32,
    /// Sun colour.
    pub sun_color: [f32; 3],
    /// 1 when the sun lights the scene.
    pub has_sun: u32,
    /// The area light's corner.
    pub light_corner: [f32; 3],
    /// 1 when an emitting area light lights the scene.
    pub has_light: u32,
    /// The area light's first edge.
    pub light_u: [f32; 3],
    /// Sample dimension of the lens (2 values), or -1.
    pub lens_dim: i32,
    /// The area light's second edge.
    pub light_v: [f32; 3],
    /// Sample dimension of the time (1 value), or -1.
    pub time_dim: i32,
    /// The area light's emitted radiance.
    pub emission: [f32; 3],
    /// Sample dimension of the point on the light (2 values), or -1.
    pub light_dim: i32,
}

/// A sphere moving linearly over the shutter interval [0, 1].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Sphere {
    /// Centre at time 0.
    pub center: [f32; 3],
    /// Radius.
    pub radius: f32,
    /// Displacement over the shutter interval.
    pub velocity: [f32; 3],
    /// Padding to 16 bytes.
    pub pad0: f32,
    /// Diffuse albedo.
    pub albedo: [f32; 3],
    /// Padding to 16 bytes.
    pub pad1: f32,
}

/// A plane `dot(normal, p) = offset`, optionally checkered.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Plane {
    /// Unit normal.
    pub normal: [f32; 3],
    /// `dot(normal, point)`.
    pub offset: f32,
    /// Diffuse albedo.
    pub albedo: [f32; 3],
    /// Checker size (0: plain).
    pub checker: f32,
}

/// A scene packed for an image: what both the shader and the CPU twin read.
#[derive(Debug, Clone, PartialEq)]
pub struct Packed {
    /// Camera, lights and effect dimensions.
    pub header: Header,
    /// The spheres.
    pub spheres: Vec<Sphere>,
    /// The planes.
    pub planes: Vec<Plane>,
}

/// Packs a scene for an image of `width` x `height`.
#[must_use]
pub fn pack(scene: &Scene, width: u32, height: u32) -> Packed {
    let c = &scene.camera;
    let forward = normalize(sub(c.look_at, c.position));
    let mut right = cross([0.0, 1.0, 0.0], forward);
    if dot(right, right) < 1e-12 {
        right = [1.0, 0.0, 0.0];
    }
    let right = normalize(right);
    let up = cross(forward, right);
    let l: Layout = scene.layout();
    let dim_of = |d: Option<usize>| d.map_or(-1, |d| d as i32);
    let (light_corner, light_u, light_v, emission, has_light) = match scene.area_light() {
        Some(a) => (a.corner, a.u, a.v, a.emission, 1),
        None => ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3], 0),
    };
    let (sun_dir, sun_color, has_sun) = match &scene.sun {
        Some(s) => (normalize(s.direction), s.color, 1),
        None => ([0.0, 1.0, 0.0], [0.0; 3], 0),
    };
    let header = Header {
        origin: c.position,
        tan_half: (c.fov.to_radians() * 0.5).tan(),
        forward,
        aperture: c.aperture,
        right,
        focus: c.focus_distance,
        up,
        aspect: width as f32 / height as f32,
        sky: scene.sky,
        spheres: scene.spheres.len() as u32,
        sun_dir,
        planes: scene.planes.len() as u32,
        sun_color,
        has_sun,
        light_corner,
        has_light,
        light_u,
        lens_dim: dim_of(l.lens),
        light_v,
        time_dim: dim_of(l.time),
        emission,
        light_dim: dim_of(l.light),
    };
    let spheres = scene
        .spheres
        .iter()
        .map(|s| Sphere {
            center: s.center,
            radius: s.radius,
            velocity: s.velocity,
            pad0: 0.0,
            albedo: s.albedo,
            pad1: 0.0,
        })
        .collect();
    let planes = scene
        .planes
        .iter()
        .map(|p| {
            let n = normalize(p.normal);
            Plane {
                normal: n,
                offset: dot(n, p.point),
                albedo: p.albedo,
                checker: p.checker,
            }
        })
        .collect();
    Packed {
        header,
        spheres,
        planes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The size and field offsets of a struct of `shaders/trace.wgsl`, as naga lays it out.
    fn wgsl_layout(name: &str) -> (u32, Vec<(String, u32)>) {
        let module = naga::front::wgsl::parse_str(poisson_gpu::shaders::TRACE).expect("WGSL");
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(module.to_ctx()).expect("layout");
        let (handle, ty) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some(name))
            .unwrap_or_else(|| panic!("no struct {name} in trace.wgsl"));
        let naga::TypeInner::Struct { members, .. } = &ty.inner else {
            panic!("{name} is not a struct");
        };
        (
            layouter[handle].size,
            members
                .iter()
                .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                .collect(),
        )
    }

    #[test]
    fn rust_structs_match_the_shader() {
        let (size, fields) = wgsl_layout("Header");
        assert_eq!(size as usize, size_of::<Header>());
        let rust = [
            ("origin", core::mem::offset_of!(Header, origin)),
            ("tan_half", core::mem::offset_of!(Header, tan_half)),
            ("forward", core::mem::offset_of!(Header, forward)),
            ("aperture", core::mem::offset_of!(Header, aperture)),
            ("right", core::mem::offset_of!(Header, right)),
            ("focus", core::mem::offset_of!(Header, focus)),
            ("up", core::mem::offset_of!(Header, up)),
            ("aspect", core::mem::offset_of!(Header, aspect)),
            ("sky", core::mem::offset_of!(Header, sky)),
            ("spheres", core::mem::offset_of!(Header, spheres)),
            ("sun_dir", core::mem::offset_of!(Header, sun_dir)),
            ("planes", core::mem::offset_of!(Header, planes)),
            ("sun_color", core::mem::offset_of!(Header, sun_color)),
            ("has_sun", core::mem::offset_of!(Header, has_sun)),
            ("light_corner", core::mem::offset_of!(Header, light_corner)),
            ("has_light", core::mem::offset_of!(Header, has_light)),
            ("light_u", core::mem::offset_of!(Header, light_u)),
            ("lens_dim", core::mem::offset_of!(Header, lens_dim)),
            ("light_v", core::mem::offset_of!(Header, light_v)),
            ("time_dim", core::mem::offset_of!(Header, time_dim)),
            ("emission", core::mem::offset_of!(Header, emission)),
            ("light_dim", core::mem::offset_of!(Header, light_dim)),
        ];
        let rust: Vec<(String, u32)> = rust
            .iter()
            .map(|(n, o)| ((*n).to_string(), *o as u32))
            .collect();
        assert_eq!(fields, rust);
        let (size, fields) = wgsl_layout("Sphere");
        assert_eq!(size as usize, size_of::<Sphere>());
        assert_eq!(
            fields.iter().map(|f| f.1).collect::<Vec<_>>(),
            [
                core::mem::offset_of!(Sphere, center),
                core::mem::offset_of!(Sphere, radius),
                core::mem::offset_of!(Sphere, velocity),
                core::mem::offset_of!(Sphere, pad0),
                core::mem::offset_of!(Sphere, albedo),
                core::mem::offset_of!(Sphere, pad1),
            ]
            .map(|o| o as u32)
        );
        let (size, fields) = wgsl_layout("Plane");
        assert_eq!(size as usize, size_of::<Plane>());
        assert_eq!(
            fields.iter().map(|f| f.1).collect::<Vec<_>>(),
            [
                core::mem::offset_of!(Plane, normal),
                core::mem::offset_of!(Plane, offset),
                core::mem::offset_of!(Plane, albedo),
                core::mem::offset_of!(Plane, checker),
            ]
            .map(|o| o as u32)
        );
    }
}
