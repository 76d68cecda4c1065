//! The normal equations of the linear dynamics whose gains commute with rotations.

use nalgebra::DMatrix;

/// The normal equations of [`super::Symmetry::Rotation`]: the unknowns are (a_j, b_j)_j, then the
/// offset's x and y; both axes of every transition are an observation of the same unknowns,
/// Δv_{k+1} ≈ Σ_j (a_j φ_j + b_j J φ_j) + b with φ_j = Δ^j v_k.
#[derive(Debug, Clone, Default)]
pub(crate) struct RotationNormalEquations {
    /// The Gram matrix of the unknowns (the caller adds the prior and factors it in place).
    pub(crate) gram: DMatrix<f64>,
    /// The right-hand side, one column; the solution after the caller's solve.
    pub(crate) rhs: DMatrix<f64>,
}

impl RotationNormalEquations {
    /// From the general normal equations' data terms: `gram` = E[ΦᵀΦ] (the offset's row last),
    /// `rhs` = E[ΦᵀΔV] with a column per axis.
    pub(crate) fn reduce(
        &mut self,
        gram: &DMatrix<f64>,
        rhs: &DMatrix<f64>,
        order: usize,
        offset: bool,
    ) {
        let d = 2 * order;
        let width = d + 2 * usize::from(offset);
        if self.gram.shape() != (width, width) {
            self.gram = DMatrix::zeros(width, width);
        }
        if self.rhs.shape() != (width, 1) {
            self.rhs = DMatrix::zeros(width, 1);
        }
        // E[φ_iᵀ φ_j] = E[(Jφ_i)ᵀ Jφ_j] and E[φ_iᵀ J φ_j], from the 2 × 2 blocks of E[φ φᵀ].
        let dot = |i: usize, j: usize| gram[(2 * i, 2 * j)] + gram[(2 * i + 1, 2 * j + 1)];
        let turn = |i: usize, j: usize| gram[(2 * i + 1, 2 * j)] - gram[(2 * i, 2 * j + 1)];
        let (g, r) = (&mut self.gram, &mut self.rhs);
        for i in 0..order {
            for j in 0..order {
                g[(2 * i, 2 * j)] = dot(i, j);
                g[(2 * i + 1, 2 * j + 1)] = dot(i, j);
                g[(2 * i, 2 * j + 1)] = turn(i, j);
                g[(2 * i + 1, 2 * j)] = turn(j, i);
            }
            r[2 * i] = rhs[(2 * i, 0)] + rhs[(2 * i + 1, 1)];
            r[2 * i + 1] = rhs[(2 * i, 1)] - rhs[(2 * i + 1, 0)];
        }
        if offset {
            for i in 0..order {
                // E[φ_i] and E[Jφ_i] = (−E[φ_i^y], E[φ_i^x]) against the offset's x and y.
                let (mx, my) = (gram[(d, 2 * i)], gram[(d, 2 * i + 1)]);
                for (col, a, b) in [(d, mx, -my), (d + 1, my, mx)] {
                    g[(2 * i, col)] = a;
                    g[(col, 2 * i)] = a;
                    g[(2 * i + 1, col)] = b;
                    g[(col, 2 * i + 1)] = b;
                }
            }
            g[(d, d)] = gram[(d, d)];
            g[(d + 1, d + 1)] = gram[(d, d)];
            g[(d, d + 1)] = 0.0;
            g[(d + 1, d)] = 0.0;
            r[d] = rhs[(d, 0)];
            r[d + 1] = rhs[(d, 1)];
        }
    }

    /// The solution, left in `rhs` by the solve, as Θ: G_j = [[a_j, −b_j], [b_j, a_j]].
    pub(crate) fn expand_into(&self, order: usize, offset: bool, coefficients: &mut DMatrix<f64>) {
        let r = &self.rhs;
        for j in 0..order {
            let (a, b) = (r[2 * j], r[2 * j + 1]);
            coefficients[(2 * j, 0)] = a;
            coefficients[(2 * j + 1, 0)] = -b;
            coefficients[(2 * j, 1)] = b;
            coefficients[(2 * j + 1, 1)] = a;
        }
        if offset {
            let d = 2 * order;
            coefficients[(d, 0)] = r[d];
            coefficients[(d, 1)] = r[d + 1];
        }
    }
}
