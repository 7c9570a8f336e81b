//! Scenes: a small RON format, validated field by field, and the analysis that derives a
//! scene's effects and sample dimension from what it contains.

use serde::{Deserialize, Deserializer};

/// A 3-vector.
pub type V3 = [f32; 3];

macro_rules! checked {
    ($fn:ident, $name:literal, |$v:ident| $ok:expr, $allowed:literal) => {
        fn $fn<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
            let $v = f32::deserialize(d)?;
            if $v.is_finite() && $ok {
                Ok($v)
            } else {
                Err(serde::de::Error::custom(format!(
                    concat!($name, " must be ", $allowed, ", got {}"),
                    $v
                )))
            }
        }
    };
}

macro_rules! checked_v3 {
    ($fn:ident, $name:literal, |$v:ident| $ok:expr, $allowed:literal) => {
        fn $fn<'de, D: Deserializer<'de>>(d: D) -> Result<V3, D::Error> {
            let $v = <V3>::deserialize(d)?;
            if $v.iter().all(|x| x.is_finite()) && $ok {
                Ok($v)
            } else {
                Err(serde::de::Error::custom(format!(
                    concat!($name, " must be ", $allowed, ", got {:?}"),
                    $v
                )))
            }
        }
    };
}

checked!(
    fov,
    "camera.fov",
    |v| v > 1.0 && v < 170.0,
    "between 1 and 170 degrees"
);
checked!(
    aperture,
    "camera.aperture",
    |v| v >= 0.0,
    "a finite number >= 0"
);
checked!(
    focus,
    "camera.focus_distance",
    |v| v > 0.0,
    "a finite number > 0"
);
checked!(
    sphere_radius,
    "sphere.radius",
    |v| v > 0.0,
    "a finite number > 0"
);
checked!(
    checker,
    "plane.checker",
    |v| v >= 0.0,
    "a finite number >= 0 (0: plain)"
);
checked_v3!(point, "position", |v| true, "three finite numbers");
checked_v3!(
    velocity,
    "sphere.velocity",
    |v| true,
    "three finite numbers"
);
checked_v3!(
    colour,
    "colour",
    |v| v.iter().all(|c| *c >= 0.0),
    "three finite numbers >= 0"
);
checked_v3!(
    direction,
    "direction",
    |v| v.iter().any(|c| *c != 0.0),
    "a finite, non-zero vector"
);

/// The camera.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// Eye position.
    #[serde(deserialize_with = "point")]
    pub position: V3,
    /// The point looked at.
    #[serde(deserialize_with = "point")]
    pub look_at: V3,
    /// Vertical field of view in degrees.
    #[serde(deserialize_with = "fov", default = "default_fov")]
    pub fov: f32,
    /// Lens radius; 0 is a pinhole (no depth of field).
    #[serde(deserialize_with = "aperture", default)]
    pub aperture: f32,
    /// Distance to the plane in focus.
    #[serde(deserialize_with = "focus", default = "default_focus")]
    pub focus_distance: f32,
}

fn default_fov() -> f32 {
    40.0
}
fn default_focus() -> f32 {
    4.0
}
fn default_sky() -> V3 {
    [0.55, 0.65, 0.85]
}

/// A sphere, optionally moving during the shutter interval.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sphere {
    /// Centre at shutter open.
    #[serde(deserialize_with = "point")]
    pub center: V3,
    /// Radius.
    #[serde(deserialize_with = "sphere_radius")]
    pub radius: f32,
    /// Diffuse colour.
    #[serde(deserialize_with = "colour")]
    pub albedo: V3,
    /// Displacement over the shutter interval (0: static).
    #[serde(deserialize_with = "velocity", default)]
    pub velocity: V3,
}

/// An infinite plane.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plane {
    /// A point on the plane.
    #[serde(deserialize_with = "point")]
    pub point: V3,
    /// Its normal.
    #[serde(deserialize_with = "direction")]
    pub normal: V3,
    /// Diffuse colour.
    #[serde(deserialize_with = "colour")]
    pub albedo: V3,
    /// Checker square size (0: plain).
    #[serde(deserialize_with = "checker", default)]
    pub checker: f32,
}

/// A parallelogram area light: `corner + s u + t v` for s, t in [0, 1].
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaLight {
    /// One corner.
    #[serde(deserialize_with = "point")]
    pub corner: V3,
    /// First edge.
    #[serde(deserialize_with = "direction")]
    pub u: V3,
    /// Second edge.
    #[serde(deserialize_with = "direction")]
    pub v: V3,
    /// Emitted radiance.
    #[serde(deserialize_with = "colour")]
    pub emission: V3,
}

/// A directional light (used when there is no area light).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sun {
    /// Direction toward the sun.
    #[serde(deserialize_with = "direction")]
    pub direction: V3,
    /// Irradiance colour.
    #[serde(deserialize_with = "colour")]
    pub color: V3,
}

/// A scene.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Background radiance.
    #[serde(deserialize_with = "colour", default = "default_sky")]
    pub sky: V3,
    /// A sun, lighting the scene when there is no area light.
    #[serde(default)]
    pub sun: Option<Sun>,
    /// Spheres.
    #[serde(default)]
    pub spheres: Vec<Sphere>,
    /// Planes.
    #[serde(default)]
    pub planes: Vec<Plane>,
    /// An area light (soft shadows: two sample dimensions).
    #[serde(default)]
    pub light: Option<AreaLight>,
}

/// An effect a scene can call for, with the sample dimensions it spends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Effect {
    /// Pixel-area integration: 2 dimensions, always.
    Antialiasing,
    /// A lens with an aperture: 2 dimensions.
    DepthOfField,
    /// Something moves during the shutter interval: 1 dimension.
    MotionBlur,
    /// An area light: 2 dimensions for the point on the light.
    AreaLight,
}

impl Effect {
    /// The name used when a scene explains its effects.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Antialiasing => "antialiasing",
            Self::DepthOfField => "depth_of_field",
            Self::MotionBlur => "motion_blur",
            Self::AreaLight => "area_light",
        }
    }

    /// Sample dimensions the effect spends.
    #[must_use]
    pub fn dims(self) -> usize {
        match self {
            Self::MotionBlur => 1,
            _ => 2,
        }
    }
}

/// Which sample dimension each effect reads (`None`: the effect is off and costs nothing).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Total sample dimension.
    pub dim: usize,
    /// First lens dimension.
    pub lens: Option<usize>,
    /// The time dimension.
    pub time: Option<usize>,
    /// First light dimension.
    pub light: Option<usize>,
}

/// A scene file that could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct SceneError(pub String);

impl Scene {
    /// Parses and validates a scene; `name` prefixes error messages, which carry the line,
    /// the column and the field.
    ///
    /// # Errors
    /// [`SceneError`] with `name:line:column: message`.
    pub fn parse(name: &str, text: &str) -> Result<Self, SceneError> {
        let scene: Self = ron::from_str(text).map_err(|e| {
            SceneError(format!(
                "{name}:{}:{}: {}",
                e.span.start.line, e.span.start.col, e.code
            ))
        })?;
        if scene.spheres.is_empty() && scene.planes.is_empty() {
            return Err(SceneError(format!(
                "{name}: the scene needs at least one sphere or plane"
            )));
        }
        let c = &scene.camera;
        let d: f32 = (0..3).map(|i| (c.look_at[i] - c.position[i]).powi(2)).sum();
        if d == 0.0 {
            return Err(SceneError(format!(
                "{name}: camera.look_at must differ from camera.position"
            )));
        }
        Ok(scene)
    }

    /// The effects the scene's content calls for, in sample-dimension order.
    #[must_use]
    pub fn effects(&self) -> Vec<Effect> {
        let mut e = vec![Effect::Antialiasing];
        if self.camera.aperture > 0.0 {
            e.push(Effect::DepthOfField);
        }
        if self
            .spheres
            .iter()
            .any(|s| s.velocity.iter().any(|v| *v != 0.0))
        {
            e.push(Effect::MotionBlur);
        }
        if self.area_light().is_some() {
            e.push(Effect::AreaLight);
        }
        e
    }

    /// The area light, when it emits: a light whose emission is zero lights nothing, calls
    /// for no sample dimensions, and leaves the sun (if any) to light the scene.
    #[must_use]
    pub fn area_light(&self) -> Option<&AreaLight> {
        self.light
            .as_ref()
            .filter(|l| l.emission.iter().any(|&c| c > 0.0))
    }

    /// Where each effect's dimensions sit in a sample vector.
    #[must_use]
    pub fn layout(&self) -> Layout {
        let mut l = Layout {
            dim: 2,
            lens: None,
            time: None,
            light: None,
        };
        for e in self.effects() {
            let slot = match e {
                Effect::Antialiasing => continue,
                Effect::DepthOfField => &mut l.lens,
                Effect::MotionBlur => &mut l.time,
                Effect::AreaLight => &mut l.light,
            };
            *slot = Some(l.dim);
            l.dim += e.dims();
        }
        l
    }
}

/// The shipped scenes, by name: `(name, RON source)`.
pub const SHIPPED: [(&str, &str); 4] = [
    (
        "pinhole",
        include_str!("../../../assets/scenes/pinhole.ron"),
    ),
    ("focus", include_str!("../../../assets/scenes/focus.ron")),
    ("motion", include_str!("../../../assets/scenes/motion.ron")),
    (
        "everything",
        include_str!("../../../assets/scenes/everything.ron"),
    ),
];

/// Loads a shipped scene by name, or a scene file by path.
///
/// # Errors
/// An unreadable file, or [`Scene::parse`]'s errors.
pub fn load(name_or_path: &str) -> Result<Scene, SceneError> {
    if let Some((n, src)) = SHIPPED.iter().find(|(n, _)| *n == name_or_path) {
        return Scene::parse(&format!("{n}.ron"), src);
    }
    let text = std::fs::read_to_string(name_or_path).map_err(|e| {
        let names: Vec<&str> = SHIPPED.iter().map(|(n, _)| *n).collect();
        SceneError(format!(
            "scene {name_or_path:?}: {e} (shipped scenes: {})",
            names.join(", ")
        ))
    })?;
    Scene::parse(name_or_path, &text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_scenes_have_the_expected_effects_and_dimension() {
        let expect: [(&str, &[&str], usize); 4] = [
            ("pinhole", &["antialiasing"], 2),
            ("focus", &["antialiasing", "depth_of_field"], 4),
            ("motion", &["antialiasing", "motion_blur"], 3),
            (
                "everything",
                &[
                    "antialiasing",
                    "depth_of_field",
                    "motion_blur",
                    "area_light",
                ],
                7,
            ),
        ];
        for (name, effects, dim) in expect {
            let s = load(name).unwrap();
            let got: Vec<&str> = s.effects().iter().map(|e| e.name()).collect();
            assert_eq!(got, effects, "{name}");
            assert_eq!(s.layout().dim, dim, "{name}");
        }
        // Disabled effects read no dimension.
        let l = load("pinhole").unwrap().layout();
        assert_eq!((l.lens, l.time, l.light), (None, None, None));
        let l = load("everything").unwrap().layout();
        assert_eq!((l.lens, l.time, l.light), (Some(2), Some(4), Some(5)));
    }

    #[test]
    fn a_dark_light_calls_for_no_dimensions() {
        let lit = GOOD.replace(
            "],\n)",
            "],\n light: Some((corner: (-1.0, 3.0, -1.0), u: (2.0, 0.0, 0.0), v: (0.0, 0.0, 2.0), emission: (4.0, 4.0, 4.0))),\n)",
        );
        let s = Scene::parse("lit.ron", &lit).unwrap();
        assert!(s.effects().contains(&Effect::AreaLight));
        assert_eq!(s.layout().dim, 4);
        let dark = lit.replace("emission: (4.0, 4.0, 4.0)", "emission: (0.0, 0.0, 0.0)");
        let s = Scene::parse("dark.ron", &dark).unwrap();
        assert!(!s.effects().contains(&Effect::AreaLight));
        assert_eq!(s.layout().dim, 2);
        assert!(s.area_light().is_none());
    }

    fn err(text: &str) -> String {
        Scene::parse("bad.ron", text).unwrap_err().0
    }

    const GOOD: &str = "Scene(\n camera: (position: (0.0, 1.0, -4.0), look_at: (0.0, 0.0, 0.0)),\n spheres: [(center: (0.0, 0.5, 0.0), radius: 0.5, albedo: (0.5, 0.5, 0.5))],\n)";

    #[test]
    fn bad_scenes_name_the_line_and_the_field() {
        assert!(Scene::parse("good.ron", GOOD).is_ok());
        // Negative aperture, on line 2.
        let e = err(&GOOD.replace(
            "look_at: (0.0, 0.0, 0.0)",
            "look_at: (0.0, 0.0, 0.0), aperture: -1.0",
        ));
        assert!(
            e.starts_with("bad.ron:2:") && e.contains("camera.aperture") && e.contains("-1"),
            "{e}"
        );
        // A NaN velocity, on line 3.
        let e = err(&GOOD.replace(
            "albedo: (0.5, 0.5, 0.5)",
            "albedo: (0.5, 0.5, 0.5), velocity: (NaN, 0.0, 0.0)",
        ));
        assert!(
            e.starts_with("bad.ron:3:") && e.contains("sphere.velocity"),
            "{e}"
        );
        // A negative radius, an unknown field, a syntax error.
        let e = err(&GOOD.replace("radius: 0.5", "radius: -0.5"));
        assert!(
            e.contains("sphere.radius must be a finite number > 0"),
            "{e}"
        );
        let e = err(&GOOD.replace("radius: 0.5", "radius: 0.5, colour: (1.0, 0.0, 0.0)"));
        assert!(e.starts_with("bad.ron:3:") && e.contains("colour"), "{e}");
        let e = err("Scene(camera: (position: (0.0, 1.0, -4.0)");
        assert!(e.starts_with("bad.ron:1:"), "{e}");
        // No geometry; camera looking at itself.
        let e = err("Scene(camera: (position: (0.0, 1.0, -4.0), look_at: (0.0, 0.0, 0.0)))");
        assert!(e.contains("at least one sphere or plane"), "{e}");
        let e = err(&GOOD.replace("look_at: (0.0, 0.0, 0.0)", "look_at: (0.0, 1.0, -4.0)"));
        assert!(e.contains("camera.look_at"), "{e}");
        assert!(
            load("/no/such/scene.ron")
                .unwrap_err()
                .0
                .contains("shipped scenes: pinhole")
        );
    }
}
