//! Void-and-cluster (R. Ulichney, "The void-and-cluster method for dither array generation",
//! Proc. SPIE 1913, 1993): a prototype pattern relaxed by moving its tightest cluster into
//! its largest void until the move would undo itself, then ranked both ways from it.
//!
//! Phase 1 removes the prototype's tightest clusters one by one, ranking them downwards from
//! the prototype's size. Phase 2 fills the largest voids, ranking upwards to the last pixel.
//! Ulichney's phase 3 (past half the pixels, the tightest cluster of the *clear* pixels) is
//! the same choice as phase 2's on a torus: every pixel's energy over the whole pattern sums
//! to the same constant, so the clear pixel with the most clear-pixel energy is the one with
//! the least set-pixel energy. The two phases start from the same prototype and run side by
//! side on two threads; both are exact integer arithmetic, so the ranks are the same on any
//! thread count.

use crate::field::{Extreme, Field, Tiles};
use crate::kernel::Kernel;
use crate::plan::Plan;
use crate::shape::Shape;

/// The void-and-cluster ranks of `plan` run on the CPU, as the two lists
/// [`Plan::ranks`] takes: the prototype's pixels as removed, the others as added.
pub(crate) fn void_and_cluster(plan: &Plan, threads: usize) -> (Vec<u32>, Vec<u32>) {
    let (shape, kernel, tiles) = (plan.shape, &plan.kernel, plan.tiles);
    let n = shape.pixels();
    let ones = plan.prototype.len();
    let prio = &plan.prio;
    let mut field = Field::new(shape, kernel);
    for &i in &plan.prototype {
        field.toggle(i as usize);
    }
    let mut step = Step {
        shape,
        kernel,
        tiles,
        prio,
        order: &plan.order,
        touched: Vec::new(),
    };
    let mut clusters = Extreme::new(true, tiles, &field, prio);
    let mut voids = Extreme::new(false, tiles, &field, prio);
    step.relax(&mut field, &mut clusters, &mut voids, plan.most_swaps());
    drop(voids);

    let grow_field = field.clone();
    let (mut a, mut b) = (step.clone(), step);
    let shrink = move || {
        let mut out = Vec::with_capacity(ones);
        a.shrink(field, clusters, &mut out);
        out
    };
    let grow = move || {
        let mut out = Vec::with_capacity(n - ones);
        b.grow(grow_field, &mut out);
        out
    };
    if threads >= 2 {
        std::thread::scope(|s| {
            let h = s.spawn(shrink);
            let added = grow();
            (h.join().expect("the shrinking phase does not panic"), added)
        })
    } else {
        (shrink(), grow())
    }
}

/// What every step needs: the geometry, the tie-break priorities and a scratch list.
#[derive(Clone)]
struct Step<'a> {
    shape: Shape,
    kernel: &'a Kernel,
    tiles: Tiles,
    prio: &'a [u32],
    order: &'a [u32],
    touched: Vec<usize>,
}

impl Step<'_> {
    fn pixel(&self, e: &Extreme) -> Option<usize> {
        e.top().map(|p| self.order[p as usize] as usize)
    }

    /// Toggles pixel `i` and refreshes the searches given.
    fn toggle(&mut self, field: &mut Field<'_>, i: usize, searches: &mut [&mut Extreme]) {
        field.toggle(i);
        self.tiles.touched(
            &self.shape,
            self.kernel,
            self.shape.coords(i),
            &mut self.touched,
        );
        for s in searches {
            s.refresh(&self.touched, field, self.prio);
        }
    }

    /// Ulichney's prototype: move the tightest cluster into the largest void until the void
    /// found is the pixel just cleared.
    fn relax(
        &mut self,
        field: &mut Field<'_>,
        clusters: &mut Extreme,
        voids: &mut Extreme,
        most: usize,
    ) {
        for _ in 0..most {
            let Some(c) = self.pixel(clusters) else {
                return;
            };
            self.toggle(field, c, &mut [clusters, voids]);
            let Some(v) = self.pixel(voids) else { return };
            self.toggle(field, v, &mut [clusters, voids]);
            if v == c {
                return;
            }
        }
    }

    /// Phase 1: the set pixels, tightest cluster first.
    fn shrink(&mut self, mut field: Field<'_>, mut clusters: Extreme, out: &mut Vec<u32>) {
        while let Some(c) = self.pixel(&clusters) {
            out.push(c as u32);
            self.toggle(&mut field, c, &mut [&mut clusters]);
        }
    }

    /// Phases 2 and 3: the clear pixels, largest void first.
    fn grow(&mut self, mut field: Field<'_>, out: &mut Vec<u32>) {
        let mut voids = Extreme::new(false, self.tiles, &field, self.prio);
        while let Some(v) = self.pixel(&voids) {
            out.push(v as u32);
            self.toggle(&mut field, v, &mut [&mut voids]);
        }
    }
}
