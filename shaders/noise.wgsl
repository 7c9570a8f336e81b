// Void-and-cluster (Ulichney 1993) on the device: the whole loop, one workgroup a lane.
//
// A mask runs in two lanes. The even lane relaxes the prototype (its tightest cluster moved
// into its largest void until the move undoes itself) and then removes the set pixels,
// tightest cluster first; the odd lane gets a copy of the relaxed pattern (`fork`) and sets
// the clear pixels, largest void first. Every energy is an integer sum of the
// kernel's integer weights, and ties go by the pixel's priority, so each step's extreme is
// unique and the ranks equal those of the CPU loop (`poisson_noise::generate`) bit for bit,
// whatever search finds it. Here the search keeps one minimum a tile (per side: voids and
// clusters) and reduces over the tiles' minima each step.
//
// A key is (energy, priority), compared as a pair. Voids want the least key among clear
// pixels; clusters the greatest among set pixels, so their key is stored complemented and
// every search takes a minimum. A set pixel's energy holds its own centre weight (> 0), so a
// complemented key is never NONE.

struct Params {
    // Lengths along x, y, z (1 on missing axes); w: pixels.
    len: vec4<u32>,
    // Tile side along x, y, z; w: pixels a tile.
    side: vec4<u32>,
    // Tiles along x, y, z; w: tiles.
    count: vec4<u32>,
    // x: taps; y: reach boxes (1 or 2); z: steps a dispatch; w: lanes.
    misc: vec4<u32>,
    // x: the most relaxation swaps.
    most: vec4<u32>,
    // The reach boxes: offsets lo..=hi per axis.
    lo: array<vec4<i32>, 2>,
    hi: array<vec4<i32>, 2>,
}

@group(0) @binding(0) var<uniform> P: Params;
// Each tap: dx, dy, dz and its weight.
@group(0) @binding(1) var<storage, read> taps: array<vec4<i32>>;
// A mask's priorities (n words), then the pixel of each priority (n words); a mask a block.
@group(0) @binding(2) var<storage, read> perm: array<u32>;
// Per lane, n words each.
@group(0) @binding(3) var<storage, read_write> energy: array<u32>;
@group(0) @binding(4) var<storage, read_write> on: array<u32>;
// Per lane and side (0 voids, 1 clusters), a key a tile.
@group(0) @binding(5) var<storage, read_write> tmin: array<vec2<u32>>;
// Per lane: the pixels removed (even lane) or set (odd lane), in order.
@group(0) @binding(6) var<storage, read_write> picked: array<u32>;
// Per lane: x the mode, y pixels picked, z relaxation swaps.
@group(0) @binding(7) var<storage, read_write> state: array<vec4<u32>>;

const GROUP: u32 = 64u;
const ROW: u32 = 32768u;
const NONE: vec2<u32> = vec2<u32>(0xffffffffu, 0xffffffffu);
const RELAX: u32 = 0u;
const SHRINK: u32 = 1u;
const GROW: u32 = 2u;
const DONE: u32 = 3u;
const VOIDS: u32 = 1u;
const CLUSTERS: u32 = 2u;

var<workgroup> red: array<vec2<u32>, GROUP>;
var<workgroup> lane_state: vec4<u32>;

fn less(a: vec2<u32>, b: vec2<u32>) -> bool {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
}

fn kmin(a: vec2<u32>, b: vec2<u32>) -> vec2<u32> {
    return select(b, a, less(a, b));
}

fn halve(lid: u32, s: u32) {
    workgroupBarrier();
    if lid < s {
        red[lid] = kmin(red[lid], red[lid + s]);
    }
}

// The least of every invocation's `k`, the same value in all of them. The tree is written
// out (GROUP = 64) rather than looped: lavapipe left this shader's loops once an
// invocation had run 65,535 iterations in all in a dispatch (the host sizes the steps a
// dispatch to stay under it), and this runs several times a step.
fn reduce(lid: u32, k: vec2<u32>) -> vec2<u32> {
    red[lid] = k;
    halve(lid, 32u);
    halve(lid, 16u);
    halve(lid, 8u);
    halve(lid, 4u);
    halve(lid, 2u);
    halve(lid, 1u);
    return workgroupUniformLoad(&red[0]);
}

fn coords(i: u32) -> vec3<u32> {
    return vec3<u32>(i % P.len.x, (i / P.len.x) % P.len.y, i / (P.len.x * P.len.y));
}

fn index(c: vec3<u32>) -> u32 {
    return c.x + P.len.x * (c.y + P.len.y * c.z);
}

// c + d on the torus (|d| < the axis's length, as the kernel's taps are).
fn wrap(c: vec3<u32>, d: vec3<i32>) -> vec3<u32> {
    let len = vec3<i32>(P.len.xyz);
    return vec3<u32>((vec3<i32>(c) + d + len) % len);
}

fn key(l: u32, side: u32, i: u32) -> vec2<u32> {
    let at = l * P.len.w + i;
    if on[at] != side {
        return NONE;
    }
    let k = vec2<u32>(energy[at], perm[(l / 2u) * 2u * P.len.w + i]);
    return select(k, ~k, side == 1u);
}

// The least key of `side` in tile `t` of lane `l`.
fn tile_key(l: u32, side: u32, t: u32, lid: u32) -> vec2<u32> {
    let cx = P.count.x;
    let cy = P.count.y;
    let lo = vec3<u32>(t % cx, (t / cx) % cy, t / (cx * cy)) * P.side.xyz;
    var best = NONE;
    for (var q = lid; q < P.side.w; q += GROUP) {
        let c = lo + vec3<u32>(q % P.side.x, (q / P.side.x) % P.side.y, q / (P.side.x * P.side.y));
        if all(c < P.len.xyz) {
            best = kmin(best, key(l, side, index(c)));
        }
    }
    return reduce(lid, best);
}

// The least key of `side` over lane `l`'s tiles.
fn top(l: u32, side: u32, lid: u32) -> vec2<u32> {
    let base = (l * 2u + side) * P.count.w;
    var best = NONE;
    for (var t = lid; t < P.count.w; t += GROUP) {
        best = kmin(best, tmin[base + t]);
    }
    return reduce(lid, best);
}

// The pixel of priority `p` in lane `l`'s mask.
fn pixel(l: u32, p: u32) -> u32 {
    return perm[(l / 2u) * 2u * P.len.w + P.len.w + p];
}

// Sets (`add`) or clears pixel `i` of lane `l` and moves the energy of its footprint.
fn toggle(l: u32, i: u32, add: bool, lid: u32) {
    let c = coords(i);
    let base = l * P.len.w;
    for (var t = lid; t < P.misc.x; t += GROUP) {
        let tap = taps[t];
        let j = base + index(wrap(c, tap.xyz));
        if add {
            energy[j] += u32(tap.w);
        } else {
            energy[j] -= u32(tap.w);
        }
    }
    if lid == 0u {
        on[base + i] = select(0u, 1u, add);
    }
    storageBarrier();
}

// The first tile and the number of tiles that offsets lo..=hi around `c` meet, along an axis
// of length `len` cut into `cnt` tiles of `side`.
fn axis_tiles(len: u32, side: u32, cnt: u32, c: u32, lo: i32, hi: i32) -> vec2<u32> {
    let p0 = u32((i32(c) + lo + i32(len)) % i32(len));
    let last = p0 + u32(hi - lo);
    let t0 = p0 / side;
    var k = last / side - t0 + 1u;
    if last >= len {
        k = cnt - t0 + (last - len) / side + 1u;
    }
    return vec2<u32>(t0, min(k, cnt));
}

// The tiles (first and count, per axis) that reach box `b` around pixel coordinates `c` meets.
fn box_tiles(b: u32, c: vec3<u32>) -> array<vec2<u32>, 3> {
    let lo = P.lo[b];
    let hi = P.hi[b];
    return array<vec2<u32>, 3>(
        axis_tiles(P.len.x, P.side.x, P.count.x, c.x, lo.x, hi.x),
        axis_tiles(P.len.y, P.side.y, P.count.y, c.y, lo.y, hi.y),
        axis_tiles(P.len.z, P.side.z, P.count.z, c.z, lo.z, hi.z),
    );
}

// Recomputes the minima of `sides` (VOIDS | CLUSTERS) in the tiles around pixel `i`: one flat
// loop over (box, tile, side), the fewest loop iterations (see `reduce`).
fn refresh(l: u32, i: u32, sides: u32, lid: u32) {
    let c = coords(i);
    let a = box_tiles(0u, c);
    let b = box_tiles(min(1u, P.misc.y - 1u), c);
    let na = a[0].y * a[1].y * a[2].y;
    let nb = select(0u, b[0].y * b[1].y * b[2].y, P.misc.y > 1u);
    let total = (na + nb) * 2u;
    for (var j = 0u; j < total; j++) {
        let s = j % 2u;
        if ((sides >> s) & 1u) == 0u {
            continue;
        }
        var k = j / 2u;
        var r = a;
        if k >= na {
            k -= na;
            r = b;
        }
        let x = k % r[0].y;
        let y = (k / r[0].y) % r[1].y;
        let z = k / (r[0].y * r[1].y);
        let t = (r[0].x + x) % P.count.x
            + P.count.x * ((r[1].x + y) % P.count.y + P.count.y * ((r[2].x + z) % P.count.z));
        let m = tile_key(l, s, t, lid);
        if lid == 0u {
            tmin[(l * 2u + s) * P.count.w + t] = m;
        }
    }
    storageBarrier();
}

// Every lane's energies from its pattern: the kernel gathered at each pixel.
@compute @workgroup_size(GROUP)
fn energy_init(@builtin(global_invocation_id) g: vec3<u32>) {
    let id = g.x + g.y * ROW * GROUP;
    let n = P.len.w;
    if id >= P.misc.w * n {
        return;
    }
    let l = id / n;
    let c = coords(id % n);
    var e = 0u;
    for (var t = 0u; t < P.misc.x; t++) {
        let tap = taps[t];
        if on[l * n + index(wrap(c, -tap.xyz))] == 1u {
            e += u32(tap.w);
        }
    }
    energy[id] = e;
}

// Every tile's minima, both sides: one workgroup a tile (x, y) and a lane (z).
@compute @workgroup_size(GROUP)
fn tiles_init(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let t = wg.x + wg.y * ROW;
    let l = wg.z;
    if t >= P.count.w {
        return;
    }
    for (var s = 0u; s < 2u; s++) {
        let k = tile_key(l, s, t, lid);
        if lid == 0u {
            tmin[(l * 2u + s) * P.count.w + t] = k;
        }
    }
}

// The fork: each mask's odd lane takes a copy of the even lane's relaxed pattern, energies
// and minima (one invocation a pixel of the even lanes).
@compute @workgroup_size(GROUP)
fn fork(@builtin(global_invocation_id) g: vec3<u32>) {
    let id = g.x + g.y * ROW * GROUP;
    let n = P.len.w;
    let m = id / n;
    if m * 2u >= P.misc.w {
        return;
    }
    let j = id % n;
    let src = 2u * m * n + j;
    energy[src + n] = energy[src];
    on[src + n] = on[src];
    let per_lane = 2u * P.count.w;
    for (var k = j; k < per_lane; k += n) {
        tmin[(2u * m + 1u) * per_lane + k] = tmin[2u * m * per_lane + k];
    }
}

// Up to `misc.z` steps of each lane's phase: one workgroup a lane.
@compute @workgroup_size(GROUP)
fn run(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let l = wg.x;
    let base = l * P.len.w;
    if lid == 0u {
        lane_state = state[l];
    }
    var st = workgroupUniformLoad(&lane_state);
    for (var it = 0u; it < P.misc.z; it++) {
        if st.x == DONE {
            break;
        }
        if st.x == RELAX {
            if st.z >= P.most.x {
                st.x = DONE;
                break;
            }
            let ck = top(l, 1u, lid);
            if all(ck == NONE) {
                st.x = DONE;
                break;
            }
            let c = pixel(l, (~ck).y);
            toggle(l, c, false, lid);
            refresh(l, c, VOIDS | CLUSTERS, lid);
            let vk = top(l, 0u, lid);
            if all(vk == NONE) {
                st.x = DONE;
                break;
            }
            let v = pixel(l, vk.y);
            toggle(l, v, true, lid);
            refresh(l, v, VOIDS | CLUSTERS, lid);
            st.z += 1u;
            if v == c {
                st.x = DONE;
                break;
            }
        } else {
            let grow = st.x == GROW;
            let side = select(1u, 0u, grow);
            let k = top(l, side, lid);
            if all(k == NONE) {
                st.x = DONE;
                break;
            }
            let i = pixel(l, select(~k, k, grow).y);
            if lid == 0u {
                picked[base + st.y] = i;
            }
            st.y += 1u;
            toggle(l, i, grow, lid);
            refresh(l, i, select(CLUSTERS, VOIDS, grow), lid);
        }
    }
    if lid == 0u {
        state[l] = st;
    }
}
