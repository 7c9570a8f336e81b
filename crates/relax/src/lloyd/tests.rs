use super::*;

/// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014): uniform points for the tests.
fn uniform(n: usize, bounds: &Bounds, seed: u64) -> Vec<f64> {
    let mut s = seed;
    let mut next = || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n * bounds.dim())
        .map(|i| {
            let k = i % bounds.dim();
            bounds.lo(k) + next() * bounds.extent(k)
        })
        .collect()
}

fn cells(points: &[f64], bounds: &Bounds, grid: bool) -> Vec<Cell> {
    let n = points.len() / bounds.dim();
    let spacing = (bounds.volume() / n as f64).powf(1.0 / bounds.dim() as f64);
    let reach = REACH * spacing;
    let g = Grid::new(points, bounds, reach);
    let mut cut = Cutter::new(bounds);
    (0..n)
        .map(|i| {
            let from_grid = grid.then(|| cut.cell(points, i, Some(&g), reach)).flatten();
            from_grid.unwrap_or_else(|| {
                cut.cell(points, i, None, reach)
                    .expect("without a grid every cell is found")
            })
        })
        .collect()
}

fn boxes() -> Vec<Bounds> {
    vec![
        Bounds::unit(2, false),
        Bounds::unit(2, true),
        Bounds::new(&[(-1.0, 2.0), (0.5, 1.5)], &[true, false]).expect("bounds"),
        Bounds::unit(3, false),
        Bounds::unit(3, true),
        Bounds::new(&[(0.0, 2.0), (0.0, 1.0), (0.0, 1.0)], &[false, true, false]).expect("bounds"),
    ]
}

#[test]
fn the_cells_tile_the_box() {
    for bounds in boxes() {
        for seed in 0..3 {
            let pts = uniform(300, &bounds, seed);
            let total: f64 = cells(&pts, &bounds, true).iter().map(|c| c.measure).sum();
            let v = bounds.volume();
            assert!(
                (total - v).abs() <= 1e-9 * v,
                "{bounds:?} seed {seed}: the cells cover {total}, the box {v}"
            );
        }
    }
}

#[test]
fn the_grid_gives_every_neighbours_cells() {
    for bounds in boxes() {
        let pts = uniform(400, &bounds, 7);
        let (fast, all) = (cells(&pts, &bounds, true), cells(&pts, &bounds, false));
        for (i, (a, b)) in fast.iter().zip(&all).enumerate() {
            let scale = bounds.volume();
            assert!(
                (a.measure - b.measure).abs() <= 1e-9 * scale
                    && (0..3).all(|k| (a.centroid[k] - b.centroid[k]).abs() <= 1e-9),
                "{bounds:?} point {i}: {a:?} from the grid, {b:?} from every point"
            );
        }
    }
}

#[test]
fn a_centroid_is_the_rasters() {
    // The nearest-point raster of a 2D walled box: each cell's pixel mean against the cut.
    let bounds = Bounds::unit(2, false);
    let pts = uniform(20, &bounds, 11);
    let exact = cells(&pts, &bounds, true);
    let side = 600;
    let mut sum = vec![[0.0f64; 3]; 20];
    for y in 0..side {
        for x in 0..side {
            let q = [
                (x as f64 + 0.5) / side as f64,
                (y as f64 + 0.5) / side as f64,
            ];
            let near = (0..20)
                .min_by(|&a, &b| {
                    let d =
                        |i: usize| (pts[2 * i] - q[0]).powi(2) + (pts[2 * i + 1] - q[1]).powi(2);
                    d(a).total_cmp(&d(b))
                })
                .expect("points");
            sum[near][0] += q[0];
            sum[near][1] += q[1];
            sum[near][2] += 1.0;
        }
    }
    for i in 0..20 {
        let area = sum[i][2] / (side * side) as f64;
        assert!(
            (area - exact[i].measure).abs() < 2e-3,
            "point {i}: area {area} against {:?}",
            exact[i]
        );
        for k in 0..2 {
            let c = sum[i][k] / sum[i][2] - pts[2 * i + k];
            assert!(
                (c - exact[i].centroid[k]).abs() < 2e-3,
                "point {i} axis {k}: {c} against {:?}",
                exact[i]
            );
        }
    }
}

#[test]
fn coincident_points_part() {
    let bounds = Bounds::unit(2, false);
    let mut pts = uniform(50, &bounds, 3);
    pts[2] = pts[0];
    pts[3] = pts[1];
    let mut next = vec![0.0; pts.len()];
    lloyd_step(&pts, &bounds, 1, &mut next);
    assert!(
        next[0] != next[2] || next[1] != next[3],
        "the coincident pair stayed together"
    );
    assert!(next.iter().all(|x| x.is_finite()));
}

#[test]
fn a_sparse_torus_reads_the_images() {
    // Two points on a torus: each cell is half the torus.
    let bounds = Bounds::unit(2, true);
    let pts = [0.2, 0.5, 0.4, 0.5];
    for cell in cells(&pts, &bounds, true) {
        assert!((cell.measure - 0.5).abs() < 1e-12, "{cell:?}");
    }
    let one = cells(&[0.3, 0.3, 0.2], &Bounds::unit(3, true), true);
    assert!(
        (one[0].measure - 1.0).abs() < 1e-12 && one[0].centroid.iter().all(|c| c.abs() < 1e-12),
        "{one:?}"
    );
}
