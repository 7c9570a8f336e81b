// The periodogram P(k) = |sum_j w_j exp(-2 pi i k.x_j)|^2 / sum_j w_j^2 of a 2D point set
// (periodic, or a crop under a window w) over the integer frequencies -K/2 <= kx, ky < K/2,
// one invocation per frequency, accumulated over sets as out += P / M. Unit weights give
// |sum exp|^2 / N. Loaded by crates/gpu/src/shaders.rs; CPU twin:
// spectrum::periodogram_weighted.
//
// Precision: points arrive as 32-bit fixed point (x * 2^32, x in [0, 1)), so the phase
// k.x mod 1 is computed exactly by wrapping integer arithmetic, whatever the frequency; only
// the final angle is an f32 in [0, 2 pi). A float k * x would lose log2(|k|) bits of phase.

struct Params {
    // Frequencies per axis (K).
    size: u32,
    // Points in this set.
    count: u32,
    // 1 / (sum w^2 * M): the normalization and the average over M sets.
    scale: f32,
    _pad: u32,
};

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> points: array<vec2<u32>>;
@group(0) @binding(2) var<storage, read_write> power: array<f32>;
@group(0) @binding(3) var<storage, read> weights: array<f32>;

@compute @workgroup_size(64)
fn periodogram(@builtin(global_invocation_id) id: vec3<u32>,
               @builtin(num_workgroups) groups: vec3<u32>) {
    let k = params.size;
    // Dispatches are 2D past 65535 workgroups: rows of groups.x * 64 invocations.
    let i = id.x + id.y * groups.x * 64u;
    if i >= k * k {
        return;
    }
    let half = i32(k / 2u);
    let kx = i32(i % k) - half;
    let ky = i32(i / k) - half;
    // Two's-complement wrapping multiply: the fractional turn of k.x in 1/2^32 units.
    let ukx = bitcast<u32>(kx);
    let uky = bitcast<u32>(ky);
    var re = 0.0;
    var im = 0.0;
    for (var j = 0u; j < params.count; j++) {
        let p = points[j];
        let turn = ukx * p.x + uky * p.y;
        let angle = f32(turn) * 1.4629180792671596e-9; // 2 pi / 2^32
        let w = weights[j];
        re += w * cos(angle);
        im -= w * sin(angle);
    }
    power[i] += (re * re + im * im) * params.scale;
}
