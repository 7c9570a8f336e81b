// Instanced anti-aliased disks, and a background-grid overlay drawn as a full-screen pass.
// Loaded by crates/gpu/src/shaders.rs.

struct Uniforms {
    // Target size in pixels.
    size: vec2<f32>,
    // Disk radius in pixels.
    radius_px: f32,
    // 1 to colour by insertion order (t in 0..1), 0 for the flat foreground colour.
    by_order: u32,
    fg: vec4<f32>,
    // Colour of the last sample when colouring by order.
    fg_late: vec4<f32>,
    grid_color: vec4<f32>,
    // Grid cell size in pixels and the pixel offset of line 0 (x, y).
    grid_cell: vec2<f32>,
    grid_origin: vec2<f32>,
    // Pan and zoom: a centre c in 0..1 lands at (c * xform.xy + xform.zw) * size.
    xform: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

struct PointOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) local: vec2<f32>,
    @location(1) t: f32,
    // This disk's radius in pixels.
    @location(2) radius: f32,
};

// Triangle-strip corners of the quad around one disk.
const CORNERS = array<vec2<f32>, 4>(
    vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(-1.0, 1.0), vec2<f32>(1.0, 1.0)
);

@vertex
fn vs_points(@builtin(vertex_index) vi: u32, @location(0) center: vec2<f32>,
             @location(1) t: f32, @location(2) scale: f32) -> PointOut {
    let c = CORNERS[vi];
    let radius = max(u.radius_px * scale, 0.5);
    // One pixel of margin for the anti-aliased rim.
    let extent = radius + 1.0;
    let px = (center * u.xform.xy + u.xform.zw) * u.size + c * extent;
    var out: PointOut;
    out.pos = vec4<f32>(px.x / u.size.x * 2.0 - 1.0, 1.0 - px.y / u.size.y * 2.0, 0.0, 1.0);
    out.local = c * extent;
    out.t = t;
    out.radius = radius;
    return out;
}

@fragment
fn fs_points(in: PointOut) -> @location(0) vec4<f32> {
    let d = length(in.local);
    let alpha = clamp(in.radius + 0.5 - d, 0.0, 1.0);
    if alpha <= 0.0 {
        discard;
    }
    var color = u.fg;
    if u.by_order == 1u {
        color = mix(u.fg, u.fg_late, in.t);
    }
    return vec4<f32>(color.rgb, color.a * alpha);
}

struct GridOut {
    @builtin(position) pos: vec4<f32>,
};

@vertex
fn vs_grid(@builtin(vertex_index) vi: u32) -> GridOut {
    // A triangle that covers the screen.
    let p = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u));
    var out: GridOut;
    out.pos = vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
    return out;
}

@fragment
fn fs_grid(in: GridOut) -> @location(0) vec4<f32> {
    let q = (in.pos.xy - u.grid_origin) / u.grid_cell;
    // Distance in pixels to the nearest line on each axis.
    let f = abs(q - round(q)) * u.grid_cell;
    let d = min(f.x, f.y);
    let alpha = clamp(1.0 - d, 0.0, 1.0);
    if alpha <= 0.0 {
        discard;
    }
    return vec4<f32>(u.grid_color.rgb, u.grid_color.a * alpha);
}

// Dense sets: one pixel per sample (a point list), where a disk would be under a pixel
// across; its alpha is the disk's area in pixels, so a pixel holds the ink the disk would.
struct DotOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) t: f32,
    @location(1) alpha: f32,
};

@vertex
fn vs_dots(@location(0) center: vec2<f32>, @location(1) t: f32,
           @location(2) scale: f32) -> DotOut {
    let radius = max(u.radius_px * scale, 0.5);
    let px = (center * u.xform.xy + u.xform.zw) * u.size;
    var out: DotOut;
    out.pos = vec4<f32>(px.x / u.size.x * 2.0 - 1.0, 1.0 - px.y / u.size.y * 2.0, 0.0, 1.0);
    out.t = t;
    out.alpha = min(3.14159265 * radius * radius, 1.0);
    return out;
}

@fragment
fn fs_dots(in: DotOut) -> @location(0) vec4<f32> {
    var color = u.fg;
    if u.by_order == 1u {
        color = mix(u.fg, u.fg_late, in.t);
    }
    return vec4<f32>(color.rgb, color.a * in.alpha);
}
