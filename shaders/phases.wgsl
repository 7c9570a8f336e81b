// The phases sampler's step (poisson_core::phases; its CPU twin is crates/core/src/phases/run.rs,
// and every line below has its twin there). One dispatch runs every cell of one colour: in a
// dart pass, each empty cell throws one dart; in the settling round, each empty cell searches
// itself for a free lattice point, VISITS boxes a dispatch (the host repeats the step until no
// lane is left searching: lavapipe ends a lane's loops after 65,535 iterations in all, so no
// lane may loop long), keeping where it stands in `state`. Only u32/i32 arithmetic decides
// anything.

struct Params {
    // Cells on each axis; w: dimensions.
    cells: vec4<u32>,
    // Steps on each axis (the period on a periodic axis).
    extent: vec4<u32>,
    // Base cell width on each axis; w: halvings from the root box to a point.
    base: vec4<u32>,
    // Cells one step wider than the base at the start of each axis.
    rem: vec4<u32>,
    // The step's cells of its colour on each axis; w: the pass (0xffffffff: settling).
    span: vec4<u32>,
    // The step's colour on each axis.
    colour: vec4<u32>,
    // 1 on a periodic axis.
    periodic: vec4<u32>,
    // x: the conflict bound, y: the cover bound, z and w: the seed's keys.
    misc: vec4<u32>,
}

@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var<storage, read_write> grid: array<u32>;
// Per cell, a settling search: x0 | x1 << 16, x2 | j << 16 | OPEN | STARTED | ENDED, darts
// thrown.
@group(0) @binding(2) var<storage, read_write> state: array<u32>;
// Lanes still searching after this dispatch.
@group(0) @binding(3) var<storage, read_write> searching: atomic<u32>;
// One bit a cell settled empty with a box of one step left undecided (Grid::open), for the
// host's finish.
@group(0) @binding(4) var<storage, read_write> open_cells: array<atomic<u32>>;

const EMPTY: u32 = 0xffffffffu;
const SETTLE: u32 = 0xffffffffu;
const SETTLE_STREAM: u32 = 0x80000000u;
const REACH: i32 = 2;
// Boxes a lane visits in one dispatch of the settling round.
const VISITS: u32 = 128u;
const OPEN: u32 = 0x20000000u;
const STARTED: u32 = 0x40000000u;
const ENDED: u32 = 0x80000000u;

// The samples within reach of the cell, in steps from its corner.
var<private> near: array<array<i32, 3>, 125>;
var<private> count: u32;

fn mix(v: u32) -> u32 {
    var x = v;
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

fn draw(cell: u32, stream: u32) -> u32 {
    return mix(mix(mix(cell ^ P.misc.z) + stream) ^ P.misc.w);
}

// floor(a * b / 2^32), from 16-bit halves.
fn scale(a: u32, b: u32) -> u32 {
    let al = a & 0xffffu;
    let ah = a >> 16u;
    let bl = b & 0xffffu;
    let bh = b >> 16u;
    let ll = al * bl;
    let lh = al * bh;
    let hl = ah * bl;
    let mid = (ll >> 16u) + (lh & 0xffffu) + (hl & 0xffffu);
    return ah * bh + (lh >> 16u) + (hl >> 16u) + (mid >> 16u);
}

fn corner(i: u32, c: u32) -> u32 {
    return c * P.base[i] + min(c, P.rem[i]);
}

fn index(c: array<u32, 3>) -> u32 {
    return c[0] + P.cells.x * (c[1] + P.cells.y * c[2]);
}

fn cell_extent(i: u32, c: u32) -> u32 {
    if i >= P.cells.w {
        return 1u;
    }
    let wide = P.base[i] + select(0u, 1u, c < P.rem[i]);
    return min(P.extent[i] - corner(i, c), wide);
}

fn reach(i: u32) -> i32 {
    return select(0, REACH, i < P.cells.w);
}

// Axis i of the neighbour at offset o from cell coordinate c: w = 1 when inside the grid,
// x the neighbour's coordinate, y the shift of its image (a period on a wrap).
fn axis_of(i: u32, c: u32, o: i32) -> vec3<u32> {
    let cells = i32(P.cells[i]);
    let v = i32(c) + o;
    if v >= 0 && v < cells {
        return vec3<u32>(u32(v), 0u, 1u);
    }
    if P.periodic[i] == 0u {
        return vec3<u32>(0u);
    }
    let period = P.extent[i];
    return vec3<u32>(u32(select(v - cells, v + cells, v < 0)), select(period, 0u - period, v < 0), 1u);
}

// The sample of the cell at offset o from cell c, in steps from c's corner; [3] = 1 when
// there is one.
fn neighbour(c: array<u32, 3>, o0: i32, o1: i32, o2: i32) -> array<i32, 4> {
    let a0 = axis_of(0u, c[0], o0);
    let a1 = axis_of(1u, c[1], o1);
    let a2 = axis_of(2u, c[2], o2);
    var none = array<i32, 4>(0, 0, 0, 0);
    if a0.z == 0u || a1.z == 0u || a2.z == 0u {
        return none;
    }
    let d = P.cells.w;
    let at = index(array<u32, 3>(a0.x, a1.x, a2.x)) * d;
    if grid[at] == EMPTY {
        return none;
    }
    // Wrapping u32 sums, as the twin's: the true value is small.
    var q = array<i32, 4>(0, 0, 0, 1);
    q[0] = i32(corner(0u, a0.x) + grid[at] + a0.y - corner(0u, c[0]));
    if d > 1u {
        q[1] = i32(corner(1u, a1.x) + grid[at + 1u] + a1.y - corner(1u, c[1]));
    }
    if d > 2u {
        q[2] = i32(corner(2u, a2.x) + grid[at + 2u] + a2.y - corner(2u, c[2]));
    }
    return q;
}

fn gather(c: array<u32, 3>) {
    count = 0u;
    for (var o2 = -reach(2u); o2 <= reach(2u); o2++) {
        for (var o1 = -reach(1u); o1 <= reach(1u); o1++) {
            for (var o0 = -reach(0u); o0 <= reach(0u); o0++) {
                let q = neighbour(c, o0, o1, o2);
                if q[3] == 1 {
                    near[count] = array<i32, 3>(q[0], q[1], q[2]);
                    count += 1u;
                }
            }
        }
    }
}

// Whether p is free of every sample within reach of cell c, read straight from the grid
// (a dart pass tests one point: no list is gathered).
fn free_at(c: array<u32, 3>, p: array<u32, 3>) -> bool {
    var ok = true;
    for (var o2 = -reach(2u); o2 <= reach(2u) && ok; o2++) {
        for (var o1 = -reach(1u); o1 <= reach(1u) && ok; o1++) {
            for (var o0 = -reach(0u); o0 <= reach(0u) && ok; o0++) {
                let q = neighbour(c, o0, o1, o2);
                ok = q[3] == 0 || dist2(p, array<i32, 3>(q[0], q[1], q[2])) >= P.misc.x;
            }
        }
    }
    return ok;
}

// Unused axes are 0 in both points, and |p - q| < 2^15, so the three squares never wrap
// a u32 and a sum past the bound says what the twin's early exits say.
fn dist2(p: array<u32, 3>, q: array<i32, 3>) -> u32 {
    let a = u32(abs(i32(p[0]) - q[0]));
    let b = u32(abs(i32(p[1]) - q[1]));
    let c = u32(abs(i32(p[2]) - q[2]));
    return a * a + b * b + c * c;
}

fn far2(lo: array<u32, 3>, hi: array<u32, 3>, q: array<i32, 3>) -> u32 {
    let a = max(u32(abs(i32(lo[0]) - q[0])), u32(abs(i32(hi[0]) - q[0])));
    let b = max(u32(abs(i32(lo[1]) - q[1])), u32(abs(i32(hi[1]) - q[1])));
    let c = max(u32(abs(i32(lo[2]) - q[2])), u32(abs(i32(hi[2]) - q[2])));
    return a * a + b * b + c * c;
}

fn free(p: array<u32, 3>) -> bool {
    var ok = true;
    for (var k = 0u; k < count; k++) {
        if dist2(p, near[k]) < P.misc.x {
            ok = false;
            break;
        }
    }
    return ok;
}

fn covered(lo: array<u32, 3>, hi: array<u32, 3>) -> bool {
    var hit = false;
    for (var k = 0u; k < count; k++) {
        if far2(lo, hi, near[k]) <= P.misc.y {
            hit = true;
            break;
        }
    }
    return hit;
}

// The settling search's place (Search in the twin): the next box and the darts thrown.
var<private> sx: array<u32, 3>;
var<private> sj: u32;
var<private> tries: u32;
// OPEN when a point's box was left neither covered nor holding a free point.
var<private> sopen: u32;

const NEXT: u32 = 0u;
const FOUND: u32 = 1u;
const END: u32 = 2u;

// Moves past the current box's subtree: its next sibling, or its nearest ancestor's.
fn advance() -> bool {
    let d = P.cells.w;
    let levels = P.base.w;
    var more = false;
    while sj < levels {
        let j = sj;
        var b = 0u;
        for (var i = 0u; i < d; i++) {
            b |= ((sx[i] >> j) & 1u) << i;
        }
        let parent = ~((2u << j) - 1u);
        for (var i = 0u; i < d; i++) {
            sx[i] &= parent;
        }
        if b + 1u < (1u << d) {
            for (var i = 0u; i < d; i++) {
                sx[i] += (((b + 1u) >> i) & 1u) << j;
            }
            more = true;
            break;
        }
        sj = j + 1u;
    }
    return more;
}

// One box of cell `id`; a found point is left in `point`.
var<private> point: array<u32, 3>;

fn visit(id: u32, ext: array<u32, 3>) -> u32 {
    let d = P.cells.w;
    var x = sx;
    let j = sj;
    var inside = true;
    var hi = array<u32, 3>(0u, 0u, 0u);
    for (var i = 0u; i < d; i++) {
        inside = inside && x[i] < ext[i];
        hi[i] = min(x[i] + (1u << j), ext[i]);
    }
    if inside && !covered(x, hi) {
        let stream = SETTLE_STREAM + tries * 4u;
        tries += 1u;
        var p = array<u32, 3>(0u, 0u, 0u);
        for (var i = 0u; i < d; i++) {
            p[i] = x[i] + scale(draw(id, stream + i), hi[i] - x[i]);
        }
        if free(p) {
            point = p;
            return FOUND;
        }
        if j > 0u {
            sj = j - 1u;
            return NEXT;
        }
        sopen = OPEN;
    }
    return select(END, NEXT, advance());
}

@compute @workgroup_size(64)
fn step(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let t = gid.x + gid.y * groups.x * 64u;
    let span = P.span.xyz;
    if t >= span.x * span.y * span.z {
        return;
    }
    var j = array<u32, 3>(t % span.x, (t / span.x) % span.y, t / (span.x * span.y));
    var c = array<u32, 3>(0u, 0u, 0u);
    for (var i = 0u; i < 3u; i++) {
        let colour = P.colour[i];
        c[i] = select(P.cells[i] - P.cells[i] % 3u + colour - 3u, colour + 3u * j[i], colour < 3u);
    }
    let id = index(c);
    let d = P.cells.w;
    if grid[id * d] != EMPTY {
        return;
    }
    var ext = array<u32, 3>(cell_extent(0u, c[0]), cell_extent(1u, c[1]), cell_extent(2u, c[2]));
    var got = array<u32, 4>(0u, 0u, 0u, 0u);
    if P.span.w == SETTLE {
        let s1 = state[id * 3u + 1u];
        if (s1 & ENDED) != 0u {
            return;
        }
        gather(c);
        if (s1 & STARTED) == 0u {
            sx = array<u32, 3>(0u, 0u, 0u);
            sj = P.base.w;
            tries = 0u;
            sopen = 0u;
        } else {
            let s0 = state[id * 3u];
            sx = array<u32, 3>(s0 & 0xffffu, s0 >> 16u, s1 & 0xffffu);
            sj = (s1 >> 16u) & 0xfffu;
            tries = state[id * 3u + 2u];
            sopen = s1 & OPEN;
        }
        var v = NEXT;
        for (var k = 0u; k < VISITS; k++) {
            v = visit(id, ext);
            if v != NEXT {
                break;
            }
        }
        if v == FOUND {
            got = array<u32, 4>(point[0], point[1], point[2], 1u);
        } else if v == END {
            state[id * 3u + 1u] = ENDED;
            if sopen != 0u {
                atomicOr(&open_cells[id / 32u], 1u << (id % 32u));
            }
        } else {
            state[id * 3u] = sx[0] | (sx[1] << 16u);
            state[id * 3u + 1u] = sx[2] | (sj << 16u) | sopen | STARTED;
            state[id * 3u + 2u] = tries;
            atomicAdd(&searching, 1u);
        }
    } else {
        var p = array<u32, 3>(0u, 0u, 0u);
        for (var i = 0u; i < d; i++) {
            p[i] = scale(draw(id, P.span.w * 4u + i), ext[i]);
        }
        got = array<u32, 4>(p[0], p[1], p[2], select(0u, 1u, free_at(c, p)));
    }
    if got[3] == 1u {
        if d > 2u {
            grid[id * d + 2u] = got[2];
        }
        if d > 1u {
            grid[id * d + 1u] = got[1];
        }
        grid[id * d] = got[0];
    }
}
