// A triangle mesh, shaded, and its samples as depth-shaded dots on it (the 3D view and
// `render --mesh`). Loaded by crates/gpu/src/shaders.rs.

struct Uniforms {
    view_proj: mat4x4<f32>,
    // The eye (xyz) and the dots' radius in pixels (w).
    eye: vec4<f32>,
    // Towards the key light (xyz).
    light: vec4<f32>,
    surface: vec4<f32>,
    // The dots' colour nearest the eye and farthest from it.
    near: vec4<f32>,
    far: vec4<f32>,
    // Target size in pixels (xy); the eye distances that map to near and far (zw).
    size_depth: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

struct MeshOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) world: vec3<f32>,
};

@vertex
fn vs_mesh(@location(0) pos: vec3<f32>, @location(1) normal: vec3<f32>) -> MeshOut {
    var out: MeshOut;
    out.pos = u.view_proj * vec4<f32>(pos, 1.0);
    out.normal = normal;
    out.world = pos;
    return out;
}

@fragment
fn fs_mesh(in: MeshOut) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    let to_eye = normalize(u.eye.xyz - in.world);
    // Two-sided: a mesh need not be closed or consistently wound.
    let key = abs(dot(n, normalize(u.light.xyz)));
    let head = abs(dot(n, to_eye));
    let shade = 0.22 + 0.48 * key + 0.30 * head;
    return vec4<f32>(u.surface.rgb * shade, 1.0);
}

struct DotOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) local: vec2<f32>,
    @location(1) t: f32,
};

const CORNERS = array<vec2<f32>, 4>(
    vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(-1.0, 1.0), vec2<f32>(1.0, 1.0)
);

@vertex
fn vs_dots(@builtin(vertex_index) vi: u32, @location(0) center: vec3<f32>) -> DotOut {
    let c = CORNERS[vi];
    var clip = u.view_proj * vec4<f32>(center, 1.0);
    let extent = u.eye.w + 1.0;
    // A constant size in pixels, whatever the depth.
    clip = vec4<f32>(clip.xy + c * extent * 2.0 / u.size_depth.xy * clip.w, clip.z, clip.w);
    // Pulled a little towards the eye, so that a dot on the surface is not cut by it.
    clip.z = clip.z - 0.002 * clip.w;
    var out: DotOut;
    out.pos = clip;
    out.local = c * extent;
    let d = distance(u.eye.xyz, center);
    out.t = clamp((d - u.size_depth.z) / max(u.size_depth.w - u.size_depth.z, 1e-6), 0.0, 1.0);
    return out;
}

@fragment
fn fs_dots(in: DotOut) -> @location(0) vec4<f32> {
    let d = length(in.local);
    let alpha = clamp(u.eye.w + 0.5 - d, 0.0, 1.0);
    if alpha <= 0.0 {
        discard;
    }
    let color = mix(u.near, u.far, in.t);
    return vec4<f32>(color.rgb, alpha);
}
