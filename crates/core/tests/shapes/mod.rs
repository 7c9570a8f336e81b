//! Meshes built in code for the mesh tests and the mesh example: a latitude-longitude sphere,
//! a torus, flat sheets and a cube.
#![allow(dead_code, reason = "each user takes a part")]

use std::f64::consts::PI;

/// Vertices and triangles.
pub type Soup = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// A latitude-longitude sphere (slivers at the poles).
pub fn sphere(radius: f64, rings: u32, segments: u32) -> Soup {
    let mut v = Vec::new();
    for i in 0..=rings {
        let theta = PI * f64::from(i) / f64::from(rings);
        for j in 0..segments {
            let phi = 2.0 * PI * f64::from(j) / f64::from(segments);
            v.push([
                radius * libm::sin(theta) * libm::cos(phi),
                radius * libm::sin(theta) * libm::sin(phi),
                radius * libm::cos(theta),
            ]);
        }
    }
    (v, grid_triangles(rings, segments, true))
}

/// The triangles of a `rows x cols` vertex lattice (`rows + 1` rows), wrapping around the
/// columns when `wrap` is set.
pub fn grid_triangles(rows: u32, cols: u32, wrap: bool) -> Vec<[u32; 3]> {
    let width = if wrap { cols } else { cols + 1 };
    let mut t = Vec::new();
    for i in 0..rows {
        for j in 0..cols {
            let j1 = if wrap { (j + 1) % cols } else { j + 1 };
            let (a, b) = (i * width + j, i * width + j1);
            let (c, d) = ((i + 1) * width + j, (i + 1) * width + j1);
            t.push([a, c, b]);
            t.push([b, c, d]);
        }
    }
    t
}

pub fn torus(big: f64, small: f64, n: u32, m: u32) -> Soup {
    let mut v = Vec::new();
    for i in 0..=n {
        let a = 2.0 * PI * f64::from(i % n) / f64::from(n);
        for j in 0..m {
            let b = 2.0 * PI * f64::from(j) / f64::from(m);
            let w = big + small * libm::cos(b);
            v.push([w * libm::cos(a), w * libm::sin(a), small * libm::sin(b)]);
        }
    }
    (v, grid_triangles(n, m, true))
}

/// A flat `nx x ny` lattice over the given x and y coordinates at height `z`.
pub fn sheet(xs: &[f64], ys: &[f64], z: f64) -> Soup {
    let mut v = Vec::new();
    for &y in ys {
        for &x in xs {
            v.push([x, y, z]);
        }
    }
    let t = grid_triangles(ys.len() as u32 - 1, xs.len() as u32 - 1, false);
    (v, t)
}

pub fn join(a: Soup, b: Soup) -> Soup {
    let (mut v, mut t) = a;
    let base = v.len() as u32;
    v.extend(b.0);
    t.extend(b.1.into_iter().map(|f| f.map(|i| i + base)));
    (v, t)
}

pub fn cube() -> Soup {
    let v: Vec<[f64; 3]> = (0..8)
        .map(|i| {
            [
                f64::from(i & 1),
                f64::from((i >> 1) & 1),
                f64::from((i >> 2) & 1),
            ]
        })
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let t = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    (v, t)
}

pub fn lin(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect()
}

/// The x coordinates of 30 columns over [0, 1] whose widths grow 10x from left to right.
pub fn graded_columns() -> Vec<f64> {
    let w: Vec<f64> = (0..30)
        .map(|i| libm::pow(10.0, f64::from(i) / 29.0))
        .collect();
    let total: f64 = w.iter().sum();
    std::iter::once(0.0)
        .chain(w.iter().scan(0.0, |s, x| {
            *s += x / total;
            Some(*s)
        }))
        .collect()
}

/// Two unit squares `gap` apart (at z = 0 and z = gap), joined by a strip along x = 1.
pub fn fold(gap: f64) -> Soup {
    let strip = (
        vec![
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.0, 1.0, gap],
            [1.0, 0.0, gap],
        ],
        vec![[0, 1, 2], [0, 2, 3]],
    );
    join(
        join(
            sheet(&lin(0.0, 1.0, 20), &lin(0.0, 1.0, 20), 0.0),
            sheet(&lin(0.0, 1.0, 20), &lin(0.0, 1.0, 20), gap),
        ),
        strip,
    )
}

/// A unit square at z = 0 and a 2 x 2 square at z = 5: parts of areas 1 and 4.
pub fn two_parts() -> Soup {
    join(
        sheet(&lin(0.0, 1.0, 4), &lin(0.0, 1.0, 4), 0.0),
        sheet(&lin(0.0, 2.0, 3), &lin(0.0, 2.0, 3), 5.0),
    )
}
