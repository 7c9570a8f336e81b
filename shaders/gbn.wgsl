// Gaussian blue noise on the fixed-point lattice: one iteration is four dispatches, the last of
// which, gbn_step, is the twin of poisson_relax::gbn::gbn_step (word for word: every sum is an
// integer sum, so the order the atomics meet points in changes nothing).
//
//   gbn_count    each point's cell, and its rank there (an atomic count per cell)
//   gbn_scan     the cells' starts (one workgroup, an exclusive prefix sum)
//   gbn_scatter  the points in cell order
//   gbn_step     each point's next position and its share of the energy, in `parts`
//                dispatches (iter[1] the part, iter[2] the parts), each over every parts-th
//                (cell around the point, wall mask) pair, the sums kept in `acc` between them: Mesa's lavapipe
//                keeps one loop limiter an invocation (65,535 iterations) and silently leaves
//                the loops past it, which a 3D walled box's interior points reached in one
//                dispatch (their sums came out short, silently).
//
// The scales (DIFF_LIMIT, ENERGY_SHIFT, MOVE_SHIFT, FINE_BITS) are poisson_relax::Plan's;
// a test holds them equal.

struct Params {
    dim: u32,
    n: u32,
    shift: u32,
    reach2: i32,
    grid_reach: i32,
    tb: u32,
    table_len: u32,
    tau_q: u32,
    span: u32,
    max_fine: i32,
    cells_total: u32,
    pad: u32,
    len: array<vec4<i32>, 2>,
    periodic: array<vec4<u32>, 2>,
    cells: array<vec4<u32>, 2>,
    width: array<vec4<i32>, 2>,
}

const DIFF_LIMIT: i32 = 16384;
const ENERGY_SHIFT: u32 = 4u;
const MOVE_SHIFT: u32 = 1u;
const FINE_BITS: u32 = 8u;
const GROUP: u32 = 64u;

@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var<storage, read> table: array<i32>;
@group(0) @binding(2) var<storage, read> pos_in: array<i32>;
@group(0) @binding(3) var<storage, read_write> pos_out: array<i32>;
@group(0) @binding(4) var<storage, read_write> cell_of: array<u32>;
@group(0) @binding(5) var<storage, read_write> counts: array<atomic<u32>>;
@group(0) @binding(6) var<storage, read_write> start: array<u32>;
@group(0) @binding(7) var<storage, read_write> order: array<u32>;
@group(0) @binding(8) var<storage, read_write> energy: array<atomic<u32>>;
@group(0) @binding(9) var<storage, read> iter: array<u32>;
@group(0) @binding(10) var<storage, read_write> slot: array<u32>;
// The step's sums between its parts: per point, (lo, hi) per axis and the energy share.
@group(0) @binding(11) var<storage, read_write> acc: array<u32>;

fn axis_len(k: u32) -> i32 { return P.len[k / 4u][k % 4u]; }
fn periodic(k: u32) -> bool { return P.periodic[k / 4u][k % 4u] != 0u; }
fn cells(k: u32) -> u32 { return P.cells[k / 4u][k % 4u]; }
fn cell(k: u32, q: i32) -> u32 { return min(u32(q / P.width[k / 4u][k % 4u]), cells(k) - 1u); }

fn index(gid: vec3<u32>, nw: vec3<u32>) -> u32 { return gid.x + gid.y * nw.x * GROUP; }

@compute @workgroup_size(64)
fn gbn_count(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nw: vec3<u32>) {
    let i = index(gid, nw);
    if (i >= P.n) { return; }
    var c = 0u;
    for (var k = 0u; k < P.dim; k++) {
        c = c * cells(k) + cell(k, pos_in[i * P.dim + k]);
    }
    cell_of[i] = c;
    slot[i] = atomicAdd(&counts[c], 1u);
}

var<workgroup> sums: array<u32, 256>;

@compute @workgroup_size(256)
fn gbn_scan(@builtin(local_invocation_index) t: u32) {
    let total = P.cells_total;
    let chunk = (total + 255u) / 256u;
    let a = min(t * chunk, total);
    let b = min(a + chunk, total);
    var s = 0u;
    for (var c = a; c < b; c++) { s += atomicLoad(&counts[c]); }
    sums[t] = s;
    workgroupBarrier();
    // Hillis and Steele's inclusive scan of the 256 chunk sums.
    for (var off = 1u; off < 256u; off *= 2u) {
        var v = 0u;
        if (t >= off) { v = sums[t - off]; }
        workgroupBarrier();
        sums[t] += v;
        workgroupBarrier();
    }
    var run = 0u;
    if (t > 0u) { run = sums[t - 1u]; }
    for (var c = a; c < b; c++) {
        start[c] = run;
        run += atomicLoad(&counts[c]);
    }
    if (t == 255u) { start[total] = sums[255]; }
}

@compute @workgroup_size(64)
fn gbn_scatter(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nw: vec3<u32>) {
    let i = index(gid, nw);
    if (i >= P.n) { return; }
    order[start[cell_of[i]] + slot[i]] = i;
}

// x / 2^s rounded to nearest, halves away from 0, x first held within 2^30.
fn shr0(v: i32, s: u32) -> i32 {
    let x = clamp(v, -(1 << 30), 1 << 30);
    let half = (1 << s) >> 1u;
    let r = (abs(x) + half) >> s;
    let m = x >> 31u;
    return (r ^ m) - m;
}

// Chris Wellons' lowbias32.
fn mix(x: u32) -> u32 {
    var z = x;
    z ^= z >> 16u;
    z *= 0x7feb352du;
    z ^= z >> 15u;
    z *= 0x846ca68bu;
    return z ^ (z >> 16u);
}

fn apart(i: u32, j: u32, k: u32) -> i32 {
    let h = mix((min(i, j) * 0x9e3779b9u) ^ mix(max(i, j)));
    var s = -1;
    if (((h >> (k % 32u)) & 1u) == 1u) { s = 1; }
    if (i < j) { return s; }
    return -s;
}

fn weight(d2: i32) -> i32 {
    let i = u32(d2 >> P.tb);
    let f = d2 & ((1 << P.tb) - 1);
    let a = table[i];
    let b = table[i + 1u];
    return a + (((b - a) * f) >> P.tb);
}

// The move of a force held as (hi, lo), two's complement in 64 bits.
fn advance(hi: i32, lo: u32) -> i32 {
    let cap = 1u << 30u;
    var f = cap;
    if (hi == 0 && lo < cap) { f = lo; }
    if (hi == -1 && lo > 0u - cap) { f = 0u - lo; }
    let t = P.tau_q;
    let fh = f >> 16u;
    let fl = f & 0xffffu;
    let fine = min(i32(((fh * t) + ((fl * t) >> 16u)) >> MOVE_SHIFT), P.max_fine);
    var units: i32;
    if (P.shift >= FINE_BITS) {
        units = fine << (P.shift - FINE_BITS);
    } else {
        units = fine >> (FINE_BITS - P.shift);
    }
    if (hi < 0) { return -units; }
    return units;
}

// The largest move a step takes on an axis (advance's cap), in lattice units.
fn max_move() -> i32 {
    if (P.shift >= FINE_BITS) { return P.max_fine << (P.shift - FINE_BITS); }
    return P.max_fine >> (FINE_BITS - P.shift);
}

// The step's move `by` plus 3/4 of the point's last move (now - before, the nearest image on a
// periodic axis; heavy-ball momentum), held within the largest move: poisson_relax's carried.
fn carried(k: u32, now: i32, before: i32, by: i32) -> i32 {
    var v = now - before;
    if (periodic(k)) {
        let l = axis_len(k);
        if (2 * v > l) { v -= l; }
        if (2 * v < -l) { v += l; }
    }
    let most = max_move();
    return clamp(by + shr0(v, 1u) + shr0(v, 2u), -most, most);
}

fn moved(k: u32, q: i32, by: i32) -> i32 {
    let l = axis_len(k);
    let y = q + by;
    if (periodic(k)) { return ((y % l) + l) % l; }
    return clamp(y, 0, l - 1);
}

// One invocation's state: its point, the neighbour in hand, the walls within reach and the
// sums. Module-scope so that the pair's work is a function with early returns: the loops over
// cells, points and masks hold no `continue`, which lavapipe ran wrongly when lanes of one
// SIMD group took different trip counts (kept: it reads as well).
var<private> p: array<i32, 6>;
var<private> q: array<i32, 6>;
var<private> wall_axis: array<u32, 12>;
var<private> wall_upper: array<u32, 12>;
var<private> walls: u32;
var<private> f_lo: array<u32, 6>;
var<private> f_hi: array<i32, 6>;
var<private> e: u32;

// Point i's pair with neighbour j (at q) reflected across the walls of `mask`: its push added
// to the sums.
fn pair(i: u32, j: u32, mask: u32) {
    let dim = P.dim;
    var ds: array<i32, 6>;
    for (var k = 0u; k < dim; k++) {
        var d = p[k] - q[k];
        if (periodic(k)) {
            let l = axis_len(k);
            if (2 * d > l) { d -= l; } else if (2 * d < -l) { d += l; }
        }
        ds[k] = d;
    }
    // Reflections across the mask's walls; both walls of one axis are skipped.
    var used = 0u;
    for (var w = 0u; w < walls; w++) {
        if ((mask & (1u << w)) != 0u) {
            let k = wall_axis[w];
            if ((used & (1u << k)) != 0u) { return; }
            used |= 1u << k;
            let l = axis_len(k);
            if (wall_upper[w] != 0u) { ds[k] = (p[k] - l) + (q[k] - l); } else { ds[k] = p[k] + q[k]; }
        }
    }
    var d2 = 0;
    for (var k = 0u; k < dim; k++) {
        let x = clamp(shr0(ds[k], P.shift), -DIFF_LIMIT, DIFF_LIMIT);
        ds[k] = x;
        d2 += x * x;
    }
    if (d2 == 0) {
        // Coincident after the shift: a real neighbour parts along the pair's direction; an
        // image pushes off the walls it was reflected in.
        for (var k = 0u; k < dim; k++) {
            var x = 0;
            if (mask == 0u) {
                x = apart(i, j, k);
            } else {
                for (var w = 0u; w < walls; w++) {
                    if ((mask & (1u << w)) != 0u && wall_axis[w] == k) {
                        x += select(1, -1, wall_upper[w] != 0u);
                    }
                }
            }
            ds[k] = x;
            d2 += x * x;
        }
    }
    if (d2 >= P.reach2) { return; }
    let wt = weight(d2);
    for (var k = 0u; k < dim; k++) {
        let v = ds[k] * wt;
        let lo = f_lo[k] + bitcast<u32>(v);
        f_hi[k] += select(0, 1, lo < f_lo[k]) + select(0, -1, v < 0);
        f_lo[k] = lo;
    }
    e += u32(wt) >> ENERGY_SHIFT;
}

@compute @workgroup_size(64)
fn gbn_step(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nw: vec3<u32>) {
    let i = index(gid, nw);
    if (i >= P.n) { return; }
    let dim = P.dim;
    let gr = P.grid_reach;
    let part = iter[1];
    let parts = iter[2];
    let base = i * (2u * dim + 1u);
    for (var k = 0u; k < 6u; k++) { p[k] = 0; q[k] = 0; f_lo[k] = 0u; f_hi[k] = 0; }
    for (var k = 0u; k < dim; k++) { p[k] = pos_in[i * dim + k]; }
    e = 0u;
    if (part > 0u) {
        for (var k = 0u; k < dim; k++) {
            f_lo[k] = acc[base + 2u * k];
            f_hi[k] = bitcast<i32>(acc[base + 2u * k + 1u]);
        }
        e = acc[base + 2u * dim];
    }
    // The walls within reach.
    walls = 0u;
    for (var k = 0u; k < dim; k++) {
        if (!periodic(k)) {
            if (p[k] < gr) { wall_axis[walls] = k; wall_upper[walls] = 0u; walls++; }
            if (axis_len(k) - p[k] < gr) { wall_axis[walls] = k; wall_upper[walls] = 1u; walls++; }
        }
    }
    // The cells around p's: a first cell and a count per axis.
    var first: array<u32, 6>;
    var count: array<u32, 6>;
    let span = P.span;
    for (var k = 0u; k < dim; k++) {
        let own = cell(k, p[k]);
        let g = cells(k);
        if (periodic(k)) {
            if (g <= 2u * span + 1u) {
                first[k] = 0u; count[k] = g;
            } else {
                first[k] = (own + g - span) % g; count[k] = 2u * span + 1u;
            }
        } else {
            let a = select(0u, own - span, own >= span);
            first[k] = a;
            count[k] = min(own + span, g - 1u) - a + 1u;
        }
    }
    var around = 1u;
    for (var k = 0u; k < dim; k++) { around *= count[k]; }
    // The units of work are (cell, mask) pairs, parts of them a dispatch.
    let units = around << walls;
    for (var u = part; u < units; u += parts) {
        let mask = u / around;
        let at = u % around;
        // The at-th cell around p's, the last axis fastest.
        var c = 0u;
        var rest = at;
        var stride = around;
        for (var k = 0u; k < dim; k++) {
            stride /= count[k];
            let pick = rest / stride;
            rest -= pick * stride;
            c = c * cells(k) + (first[k] + pick) % cells(k);
        }
        let b = start[c + 1u];
        for (var s = start[c]; s < b; s++) {
            let j = order[s];
            if (mask != 0u || j != i) {
                for (var k = 0u; k < dim; k++) { q[k] = pos_in[j * dim + k]; }
                pair(i, j, mask);
            }
        }
    }
    if (part + 1u < parts) {
        for (var k = 0u; k < dim; k++) {
            acc[base + 2u * k] = f_lo[k];
            acc[base + 2u * k + 1u] = bitcast<u32>(f_hi[k]);
        }
        acc[base + 2u * dim] = e;
        return;
    }
    // pos_out still holds this point's position a step before p (the buffers alternate).
    for (var k = 0u; k < dim; k++) {
        let by = carried(k, p[k], pos_out[i * dim + k], advance(f_hi[k], f_lo[k]));
        pos_out[i * dim + k] = moved(k, p[k], by);
    }
    // The energy's sum in 64 bits: the low word's carry into the high one.
    let slot_at = 2u * iter[0];
    let old = atomicAdd(&energy[slot_at], e);
    if (old + e < old) { atomicAdd(&energy[slot_at + 1u], 1u); }
}
