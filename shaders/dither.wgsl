// Ordered dithering with a tiled blue-noise mask, in exact integer arithmetic: the CPU twin
// is `poisson_noise::dither_pixel` (one pixel) and `poisson_noise::dither` (a picture), and
// the two give the same bytes.
//
// q = g (L - 1), base = min(q / 255, L - 2), rem = q - 255 base; the pixel takes level
// base + 1 when rem * 131072 > (2 t + 1) * 255 (t the mask's 16-bit threshold), and the
// level is spread over 0..=255 as round(level * 255 / (L - 1)).

struct Params {
    width: u32,
    height: u32,
    mask_width: u32,
    mask_height: u32,
    levels: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

@group(0) @binding(0) var<uniform> params: Params;
// Four grey bytes a word, little-endian.
@group(0) @binding(1) var<storage, read> image: array<u32>;
// Two 16-bit thresholds a word.
@group(0) @binding(2) var<storage, read> mask: array<u32>;
// Four output bytes a word.
@group(0) @binding(3) var<storage, read_write> result: array<u32>;

fn grey(i: u32) -> u32 {
    return (image[i / 4u] >> (8u * (i % 4u))) & 255u;
}

fn threshold(i: u32) -> u32 {
    return (mask[i / 2u] >> (16u * (i % 2u))) & 65535u;
}

fn dither_pixel(g: u32, t: u32, levels: u32) -> u32 {
    let top = levels - 1u;
    let q = g * top;
    let base = min(q / 255u, top - 1u);
    let rem = q - 255u * base;
    var level = base;
    if (rem * 131072u > (2u * t + 1u) * 255u) {
        level = base + 1u;
    }
    return (level * 255u + top / 2u) / top;
}

// One invocation writes one word: four pixels.
@compute @workgroup_size(64)
fn dither(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let word = id.x + id.y * groups.x * 64u;
    let n = params.width * params.height;
    if (word * 4u >= n) {
        return;
    }
    var packed = 0u;
    for (var k = 0u; k < 4u; k = k + 1u) {
        let i = word * 4u + k;
        if (i < n) {
            let x = i % params.width;
            let y = i / params.width;
            let m = (y % params.mask_height) * params.mask_width + x % params.mask_width;
            packed = packed | (dither_pixel(grey(i), threshold(m), params.levels) << (8u * k));
        }
    }
    result[word] = packed;
}
