// The distribution ray tracer: one invocation per pixel, `spp` sample vectors of `dim` values
// each, read from a buffer the CPU filled with Poisson-disk (or reference) samples. The GPU
// twin of `crates/trace/src/render.rs`: same layout, same arithmetic, f32.
//
// The scene: `Header`, `Sphere` and `Plane` are the `#[repr(C)]` structs of
// `crates/trace/src/gpu_layout.rs`, field for field (a unit test checks the offsets through
// naga). A dimension of -1 means the effect is off and reads nothing.

struct Header {
    origin: vec3<f32>,
    tan_half: f32,
    forward: vec3<f32>,
    aperture: f32,
    right: vec3<f32>,
    focus: f32,
    up: vec3<f32>,
    aspect: f32,
    sky: vec3<f32>,
    spheres: u32,
    sun_dir: vec3<f32>,
    planes: u32,
    sun_color: vec3<f32>,
    has_sun: u32,
    light_corner: vec3<f32>,
    has_light: u32,
    light_u: vec3<f32>,
    lens_dim: i32,
    light_v: vec3<f32>,
    time_dim: i32,
    emission: vec3<f32>,
    light_dim: i32,
}

struct Sphere {
    center: vec3<f32>,
    radius: f32,
    velocity: vec3<f32>,
    pad0: f32,
    albedo: vec3<f32>,
    pad1: f32,
}

struct Plane {
    normal: vec3<f32>,
    offset: f32,
    albedo: vec3<f32>,
    checker: f32,
}

struct Params {
    width: u32,
    height: u32,
    spp: u32,
    dim: u32,
    y0: u32,
    rows: u32,
    pad0: u32,
    pad1: u32,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> scene: Header;
@group(0) @binding(2) var<storage, read> spheres: array<Sphere>;
@group(0) @binding(3) var<storage, read> planes: array<Plane>;
@group(0) @binding(4) var<storage, read> samples: array<f32>;
@group(0) @binding(5) var<storage, read_write> out_color: array<vec4<f32>>;

const EPS: f32 = 1e-3;
const NO_HIT: f32 = 3.0e38;

struct Hit {
    t: f32,
    n: vec3<f32>,
    albedo: vec3<f32>,
}

fn nearest(o: vec3<f32>, d: vec3<f32>, time: f32) -> Hit {
    var best = Hit(NO_HIT, vec3<f32>(0.0), vec3<f32>(0.0));
    for (var i = 0u; i < scene.spheres; i++) {
        let s = spheres[i];
        let c = s.center + s.velocity * time;
        let r = s.radius;
        let oc = o - c;
        let b = dot(oc, d);
        let cc = dot(oc, oc) - r * r;
        let disc = b * b - cc;
        if (disc < 0.0) {
            continue;
        }
        let sq = sqrt(disc);
        var t = -b - sq;
        if (t < EPS) {
            t = -b + sq;
        }
        if (t >= EPS && t < best.t) {
            let p = o + d * t;
            best = Hit(t, (p - c) * (1.0 / r), s.albedo);
        }
    }
    for (var i = 0u; i < scene.planes; i++) {
        let pl = planes[i];
        let n = pl.normal;
        let denom = dot(n, d);
        if (abs(denom) < 1e-6) {
            continue;
        }
        let t = (pl.offset - dot(n, o)) / denom;
        if (t >= EPS && t < best.t) {
            var albedo = pl.albedo;
            let checker = pl.checker;
            if (checker > 0.0) {
                let p = o + d * t;
                let k = floor(p.x / checker) + floor(p.z / checker);
                if (k - 2.0 * floor(k * 0.5) > 0.5) {
                    albedo = albedo * 0.35;
                }
            }
            best = Hit(t, n, albedo);
        }
    }
    return best;
}

fn shade(x: u32, y: u32, base: u32) -> vec3<f32> {
    let origin = scene.origin;
    let tan_half = scene.tan_half;
    let fwd = scene.forward;
    let aperture = scene.aperture;
    let right = scene.right;
    let focus = scene.focus;
    let up = scene.up;
    let aspect = scene.aspect;
    let lens = scene.lens_dim;
    let time_dim = scene.time_dim;
    let light_dim = scene.light_dim;
    let sx = ((f32(x) + samples[base]) / f32(params.width)) * 2.0 - 1.0;
    let sy = 1.0 - ((f32(y) + samples[base + 1u]) / f32(params.height)) * 2.0;
    var d = normalize(fwd + right * (sx * tan_half * aspect) + up * (sy * tan_half));
    var o = origin;
    if (lens >= 0) {
        let li = base + u32(lens);
        let r = aperture * sqrt(samples[li]);
        let th = 6.2831855 * samples[li + 1u];
        let fp = origin + d * (focus / dot(d, fwd));
        o = origin + right * (r * cos(th)) + up * (r * sin(th));
        d = normalize(fp - o);
    }
    var time = 0.0;
    if (time_dim >= 0) {
        time = samples[base + u32(time_dim)];
    }
    let sky = scene.sky;
    let h = nearest(o, d, time);
    if (h.t >= NO_HIT) {
        return sky;
    }
    var n = h.n;
    if (dot(n, d) > 0.0) {
        n = -n;
    }
    let p = o + d * h.t;
    let start = p + n * EPS;
    var col = h.albedo * (sky * 0.3);
    if (scene.has_light != 0u) {
        let lu = scene.light_u;
        let lv = scene.light_v;
        var a = 0.5;
        var b = 0.5;
        if (light_dim >= 0) {
            let i = base + u32(light_dim);
            a = samples[i];
            b = samples[i + 1u];
        }
        let q = scene.light_corner + lu * a + lv * b;
        let wi = q - start;
        let dist2 = dot(wi, wi);
        let dist = sqrt(dist2);
        let w = wi * (1.0 / dist);
        let cos_s = dot(n, w);
        let ln = cross(lu, lv);
        let area = sqrt(dot(ln, ln));
        let cos_l = abs(dot(ln, w) / area);
        if (cos_s > 0.0) {
            let s = nearest(start, w, time);
            if (s.t >= NO_HIT || s.t > dist - EPS) {
                let g = cos_s * cos_l * area / (3.1415927 * dist2);
                col = col + (h.albedo * scene.emission) * g;
            }
        }
    } else if (scene.has_sun != 0u) {
        let sun = scene.sun_dir;
        let cos_s = dot(n, sun);
        if (cos_s > 0.0) {
            let s = nearest(start, sun, time);
            if (s.t >= NO_HIT) {
                col = col + (h.albedo * scene.sun_color) * cos_s;
            }
        }
    }
    return col;
}

@compute @workgroup_size(8, 8, 1)
fn trace(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= params.width || id.y >= params.rows) {
        return;
    }
    let local = id.y * params.width + id.x;
    var acc = vec3<f32>(0.0);
    for (var k = 0u; k < params.spp; k++) {
        acc = acc + shade(id.x, params.y0 + id.y, (local * params.spp + k) * params.dim);
    }
    out_color[local] = vec4<f32>(acc * (1.0 / f32(params.spp)), 1.0);
}
