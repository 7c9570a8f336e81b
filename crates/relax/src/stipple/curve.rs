//! The start: the samples walked along a Hilbert curve, a dot dropped each time the darkness
//! passed reaches the next `(k + 1/2) M`, so each dot holds `M` along the curve (stratified
//! sampling along a space-filling curve).

use super::cells::Samples;

/// `count` dots over the samples' darkness, flat `x, y`.
pub(super) fn start(samples: &Samples, count: usize) -> Vec<f64> {
    let share = samples.total / count as f64;
    let side = samples.width.max(samples.height).next_power_of_two();
    let mut dots = Vec::with_capacity(2 * count);
    let mut passed = 0.0;
    let mut next = 0.5 * share;
    let cells = side as u64 * side as u64;
    for t in 0..cells {
        let (i, j) = d2xy(side as u64, t);
        if i >= samples.width as u64 || j >= samples.height as u64 {
            continue;
        }
        let (i, j) = (i as usize, j as usize);
        passed += f64::from(samples.darkness[j * samples.width + i]);
        while passed >= next && dots.len() < 2 * count {
            // Dots dropped on one sample are spread over it by the golden ratio's multiples.
            let k = (dots.len() / 2) as f64;
            let (fx, fy) = (
                (k * 0.618_033_988_749_895).fract(),
                (k * 0.754_877_666_246_693).fract(),
            );
            let [x, y] = samples.position(i, j);
            dots.push(x + (fx - 0.5) * samples.step[0]);
            dots.push(y + (fy - 0.5) * samples.step[1]);
            next += share;
        }
        if dots.len() == 2 * count {
            break;
        }
    }
    // Rounding can leave the last dot short of its threshold: it goes on the darkest
    // sample's place, as the walk would have put it at the very end.
    while dots.len() < 2 * count {
        let (i, j) = samples.last_dark();
        let [x, y] = samples.position(i, j);
        dots.extend([x, y]);
    }
    dots
}

/// The cell at distance `t` along the Hilbert curve through a `side x side` grid (`side` a
/// power of two): the classic iterative d2xy.
fn d2xy(side: u64, t: u64) -> (u64, u64) {
    let (mut x, mut y) = (0u64, 0u64);
    let mut t = t;
    let mut s = 1;
    while s < side {
        let rx = 1 & (t / 2);
        let ry = 1 & (t ^ rx);
        if ry == 0 {
            if rx == 1 {
                x = s - 1 - x;
                y = s - 1 - y;
            }
            std::mem::swap(&mut x, &mut y);
        }
        x += s * rx;
        y += s * ry;
        t /= 4;
        s *= 2;
    }
    (x, y)
}

#[cfg(test)]
mod tests {
    use super::d2xy;

    #[test]
    fn the_walk_visits_every_cell_by_unit_steps() {
        let side = 16;
        let mut seen = vec![false; 256];
        let mut last = d2xy(side, 0);
        seen[(last.1 * side + last.0) as usize] = true;
        for t in 1..256 {
            let c = d2xy(side, t);
            assert_eq!(c.0.abs_diff(last.0) + c.1.abs_diff(last.1), 1);
            seen[(c.1 * side + c.0) as usize] = true;
            last = c;
        }
        assert!(seen.iter().all(|&s| s));
    }
}
