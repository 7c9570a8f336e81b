//! Timing probe for development.
use poisson_core::{Algorithm, Sampler};
use std::time::Instant;
fn main() {
    macro_rules! dims {
        ($($n:literal => $r:expr),*) => {$(
            for algo in Algorithm::ALL {
                let t = Instant::now();
                let s = Sampler::<$n>::new($r).with_box([0.0; $n], [2.0; $n]).with_seed(9).with_algorithm(algo);
                let mut it = s.iter().unwrap();
                while it.advance() {}
                eprintln!("dim {} {algo}: {} samples, {} cand, {:?}", $n, it.points().len(), it.candidates(), t.elapsed());
            }
        )*};
    }
    dims!(6 => 0.6, 7 => 0.7, 8 => 0.8, 9 => 0.9, 10 => 1.0);
}
