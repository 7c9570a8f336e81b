//! The radii between classes: a symmetric matrix `r_ij`, given or built from the classes' own
//! radii by one of Li-Yi Wei's rules ("Multi-class blue noise sampling", SIGGRAPH 2010,
//! section 4; his RainbowNoise code, `RMatrix.cpp`).

use poisson_geom::error::{Error, Result};

/// How the cross radii `r_ij` (`i != j`) follow from the classes' own radii `r_i`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ClassRule {
    /// Every cross radius is the radius of the union: `(sum_k r_k^-d)^(-1/d)`.
    Uniform,
    /// The mean of the two radii: `(r_i + r_j) / 2` (RainbowNoise's `GEOMETRIC`).
    Geometric,
    /// Wei's optimal rule: classes from the sparsest, the classes with the same radius in one
    /// group; a class against any class of its own group or a sparser one is kept at the
    /// radius of the union of the groups so far, `(sum r_k^-d)^(-1/d)`. Every prefix of the
    /// groups is then as blue as one class of its density.
    #[default]
    Optimal,
}

impl ClassRule {
    /// The rules by name: `uniform`, `geometric`, `optimal`.
    pub const ALL: [(&'static str, Self); 3] = [
        ("uniform", Self::Uniform),
        ("geometric", Self::Geometric),
        ("optimal", Self::Optimal),
    ];

    /// The rule's name.
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, r)| *r == self)
            .map_or("optimal", |(n, _)| n)
    }
}

/// A symmetric matrix of radii between `n` classes, every entry finite and > 0.
#[derive(Debug, Clone, PartialEq)]
pub struct RMatrix {
    n: usize,
    r: Vec<f64>,
}

impl RMatrix {
    /// The matrix of the classes' own `radii` (the diagonal) and `rule`, in `dim` dimensions.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `classes` for no class, a radius that is not finite and
    /// > 0, or a dimension of 0.
    pub fn from_rule(dim: usize, radii: &[f64], rule: ClassRule) -> Result<Self> {
        check_radii(radii)?;
        if dim == 0 {
            return Err(Error::parameter_error("dim", "must be at least 1, got 0"));
        }
        let n = radii.len();
        let density = |r: f64| libm::pow(r, -(dim as f64));
        let radius = |d: f64| libm::pow(d, -1.0 / dim as f64);
        let mut r = vec![0.0; n * n];
        match rule {
            ClassRule::Uniform => {
                let union = radius(radii.iter().map(|&x| density(x)).sum());
                r.fill(union);
            }
            ClassRule::Geometric => {
                for i in 0..n {
                    for j in 0..n {
                        r[i * n + j] = (radii[i] + radii[j]) / 2.0;
                    }
                }
            }
            ClassRule::Optimal => {
                let mut order: Vec<usize> = (0..n).collect();
                order.sort_by(|&a, &b| radii[b].total_cmp(&radii[a]).then(a.cmp(&b)));
                let mut done: Vec<usize> = Vec::new();
                let mut so_far = 0.0;
                let mut k = 0;
                while k < n {
                    let group: Vec<usize> = order[k..]
                        .iter()
                        .copied()
                        .take_while(|&c| radii[c] == radii[order[k]])
                        .collect();
                    k += group.len();
                    done.extend(&group);
                    so_far += group.iter().map(|&c| density(radii[c])).sum::<f64>();
                    for &i in &group {
                        for &j in &done {
                            r[i * n + j] = radius(so_far);
                            r[j * n + i] = radius(so_far);
                        }
                    }
                }
            }
        }
        for i in 0..n {
            r[i * n + i] = radii[i];
        }
        Ok(Self { n, r })
    }

    /// A matrix given row by row.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `classes` for rows that do not make a square, an entry
    /// that is not finite and > 0, or `r_ij != r_ji`.
    pub fn from_rows(rows: &[Vec<f64>]) -> Result<Self> {
        let n = rows.len();
        if n == 0 {
            return Err(Error::parameter_error("classes", "need at least one class"));
        }
        if let Some((i, row)) = rows.iter().enumerate().find(|(_, r)| r.len() != n) {
            return Err(Error::parameter_error(
                "classes",
                format!(
                    "the matrix must be square: row {i} has {} entries, not {n}",
                    row.len()
                ),
            ));
        }
        let r: Vec<f64> = rows.iter().flatten().copied().collect();
        if let Some(k) = r.iter().position(|&x| !(x.is_finite() && x > 0.0)) {
            return Err(Error::parameter_error(
                "classes",
                format!(
                    "every radius must be finite and > 0, got {} at row {}, column {}",
                    r[k],
                    k / n,
                    k % n
                ),
            ));
        }
        for i in 0..n {
            for j in i + 1..n {
                if r[i * n + j] != r[j * n + i] {
                    return Err(Error::parameter_error(
                        "classes",
                        format!(
                            "the matrix must be symmetric: r[{i}][{j}] = {} but r[{j}][{i}] = {}",
                            r[i * n + j],
                            r[j * n + i]
                        ),
                    ));
                }
            }
        }
        Ok(Self { n, r })
    }

    /// Classes.
    #[must_use]
    pub fn classes(&self) -> usize {
        self.n
    }

    /// `r_ij`.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.r[i * self.n + j]
    }

    /// The smallest entry.
    #[must_use]
    pub fn min(&self) -> f64 {
        self.r.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// The largest entry of row `i`: how far a sample of class `i` keeps any other away.
    #[must_use]
    pub fn reach(&self, i: usize) -> f64 {
        self.r[i * self.n..(i + 1) * self.n]
            .iter()
            .copied()
            .fold(0.0, f64::max)
    }
}

fn check_radii(radii: &[f64]) -> Result<()> {
    if radii.is_empty() {
        return Err(Error::parameter_error("classes", "need at least one class"));
    }
    if let Some((i, r)) = radii
        .iter()
        .enumerate()
        .find(|(_, r)| !(r.is_finite() && **r > 0.0))
    {
        return Err(Error::parameter_error(
            "classes",
            format!("must each be finite and > 0, got {r} for class {i}"),
        ));
    }
    Ok(())
}
