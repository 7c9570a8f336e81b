// The distribution ray tracer: one invocation per pixel, `spp` sample vectors of `dim` values
// each, read from a buffer the CPU filled with Poisson-disk (or reference) samples. The GPU
// twin of `crates/trace/src/render.rs`: same layout, same arithmetic, f32.
//
// Packed scene (vec4 slots): 0 origin, tan(fov/2) | 1 forward, aperture | 2 right, focus
// distance | 3 up, aspect | 4 sky, spheres | 5 sun direction, planes | 6 sun colour, has sun |
// 7 light corner, has light | 8 light u, lens dim | 9 light v, time dim | 10 emission, light
// dim | then 3 slots per sphere (centre, radius | velocity | albedo) and 2 per plane (normal,
// offset | albedo, checker). A dimension of -1 means the effect is off and reads nothing.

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
@group(0) @binding(1) var<storage, read> sc: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> samples: array<f32>;
@group(0) @binding(3) var<storage, read_write> out_color: array<vec4<f32>>;

const HEADER: u32 = 11u;
const EPS: f32 = 1e-3;
const NO_HIT: f32 = 3.0e38;

struct Hit {
    t: f32,
    n: vec3<f32>,
    albedo: vec3<f32>,
}

fn nearest(o: vec3<f32>, d: vec3<f32>, time: f32) -> Hit {
    var best = Hit(NO_HIT, vec3<f32>(0.0), vec3<f32>(0.0));
    let ns = u32(sc[4].w);
    let np = u32(sc[5].w);
    for (var i = 0u; i < ns; i++) {
        let base = HEADER + 3u * i;
        let c = sc[base].xyz + sc[base + 1u].xyz * time;
        let r = sc[base].w;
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
            best = Hit(t, (p - c) * (1.0 / r), sc[base + 2u].xyz);
        }
    }
    for (var i = 0u; i < np; i++) {
        let base = HEADER + 3u * ns + 2u * i;
        let n = sc[base].xyz;
        let denom = dot(n, d);
        if (abs(denom) < 1e-6) {
            continue;
        }
        let t = (sc[base].w - dot(n, o)) / denom;
        if (t >= EPS && t < best.t) {
            var albedo = sc[base + 1u].xyz;
            let checker = sc[base + 1u].w;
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
    let origin = sc[0].xyz;
    let tan_half = sc[0].w;
    let fwd = sc[1].xyz;
    let aperture = sc[1].w;
    let right = sc[2].xyz;
    let focus = sc[2].w;
    let up = sc[3].xyz;
    let aspect = sc[3].w;
    let lens = sc[8].w;
    let time_dim = sc[9].w;
    let light_dim = sc[10].w;
    let sx = ((f32(x) + samples[base]) / f32(params.width)) * 2.0 - 1.0;
    let sy = 1.0 - ((f32(y) + samples[base + 1u]) / f32(params.height)) * 2.0;
    var d = normalize(fwd + right * (sx * tan_half * aspect) + up * (sy * tan_half));
    var o = origin;
    if (lens >= 0.0) {
        let li = base + u32(lens);
        let r = aperture * sqrt(samples[li]);
        let th = 6.2831855 * samples[li + 1u];
        let fp = origin + d * (focus / dot(d, fwd));
        o = origin + right * (r * cos(th)) + up * (r * sin(th));
        d = normalize(fp - o);
    }
    var time = 0.0;
    if (time_dim >= 0.0) {
        time = samples[base + u32(time_dim)];
    }
    let sky = sc[4].xyz;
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
    if (sc[7].w > 0.5) {
        let lu = sc[8].xyz;
        let lv = sc[9].xyz;
        var a = 0.5;
        var b = 0.5;
        if (light_dim >= 0.0) {
            let i = base + u32(light_dim);
            a = samples[i];
            b = samples[i + 1u];
        }
        let q = sc[7].xyz + lu * a + lv * b;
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
                col = col + (h.albedo * sc[10].xyz) * g;
            }
        }
    } else if (sc[6].w > 0.5) {
        let sun = sc[5].xyz;
        let cos_s = dot(n, sun);
        if (cos_s > 0.0) {
            let s = nearest(start, sun, time);
            if (s.t >= NO_HIT) {
                col = col + (h.albedo * sc[6].xyz) * cos_s;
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
