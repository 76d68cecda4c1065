//! Dense linear algebra on flat row-major buffers for the GP: the Cholesky factor of K_tt + dI
//! (built row block by row block), triangular solves with it, and the inverses it gives.
//!
//! L is lower triangular, stored by rows with stride n; L⁻¹ and K⁻¹ by columns (lower triangles
//! only), so that every inner loop is a contiguous dot product or axpy.

use crate::dot_product::dot;

/// Solves L y = b in place, L lower triangular stored by rows with stride `b.len()`.
pub(crate) fn forward_solve(lower: &[f64], b: &mut [f64]) {
    let n = b.len();
    for i in 0..n {
        let row = &lower[i * n..i * n + i];
        b[i] = (b[i] - dot(row, &b[..i])) / lower[i * n + i];
    }
}

/// Solves Lᵀ x = b in place (L as in [`forward_solve`]), row by row of L as axpys.
fn backward_solve(lower: &[f64], b: &mut [f64]) {
    let n = b.len();
    for i in (0..n).rev() {
        let row = &lower[i * n..i * n + i];
        let xi = b[i] / lower[i * n + i];
        b[i] = xi;
        for (bk, &lik) in b[..i].iter_mut().zip(row) {
            *bk -= lik * xi;
        }
    }
}

/// Solves K x = b in place with K's factor L = `lower`.
pub(crate) fn cholesky_solve(lower: &[f64], b: &mut [f64]) {
    forward_solve(lower, b);
    backward_solve(lower, b);
}

/// Moves the first `rows` rows of L from stride `rows` to stride `n` (> `rows`).
pub(crate) fn restride_lower(lower: &mut Vec<f64>, rows: usize, n: usize) {
    lower.resize(n * n, 0.0);
    // Backwards, so that no row is overwritten before it has moved.
    for i in (0..rows).rev() {
        lower.copy_within(i * rows..i * rows + i + 1, i * n);
    }
}

/// Rows `from`.. of the Cholesky factor of `kernel` + `diagonal` I (n×n, by rows) into `lower`,
/// rows before `from` being already in place (each row depends only on the rows above it).
/// Returns ½ log det of the factored matrix, continuing `log_det_half` of the rows in place; or
/// `None` when a pivot is not positive.
///
/// Entry (i, j) is (k_ij − L_i,<j · L_j,<j) / L_jj, one contiguous dot product of two rows; the
/// entries are computed column by column, so that the dot products and divisions of one column
/// are independent of each other (row by row, each entry would wait for the division before it).
pub(crate) fn cholesky_rows(
    lower: &mut [f64],
    kernel: &[f64],
    n: usize,
    from: usize,
    diagonal: f64,
    log_det_half: f64,
) -> Option<f64> {
    let mut log_det_half = if from == 0 { 0.0 } else { log_det_half };
    for j in 0..n {
        let (head, tail) = lower.split_at_mut((j + 1) * n);
        let row_j = &mut head[j * n..j * n + j + 1];
        if j >= from {
            let pivot = kernel[j * n + j] + diagonal - dot(&row_j[..j], &row_j[..j]);
            if !(pivot > 0.0 && pivot.is_finite()) {
                return None;
            }
            row_j[j] = pivot.sqrt();
            log_det_half += row_j[j].ln();
        }
        let row_j = &*row_j;
        for i in (j + 1).max(from)..n {
            let row_i = &mut tail[(i - j - 1) * n..(i - j - 1) * n + j + 1];
            let s = kernel[i * n + j] - dot(&row_i[..j], &row_j[..j]);
            row_i[j] = s / row_j[j];
        }
    }
    Some(log_det_half)
}

/// L⁻¹ by columns (forward substitution of each unit vector), then K⁻¹'s lower triangle by
/// columns: K⁻¹_ij = Σ_{k ≥ i} L⁻¹_ki L⁻¹_kj for i ≥ j, one contiguous dot product each.
pub(crate) fn invert_factor(
    lower: &[f64],
    n: usize,
    l_inverse: &mut Vec<f64>,
    k_inverse: &mut Vec<f64>,
) {
    l_inverse.resize(n * n, 0.0);
    k_inverse.resize(n * n, 0.0);
    for j in 0..n {
        let column = &mut l_inverse[j * n..(j + 1) * n];
        column[j] = 1.0 / lower[j * n + j];
        for i in j + 1..n {
            let row = &lower[i * n + j..i * n + i];
            column[i] = -dot(row, &column[j..i]) / lower[i * n + i];
        }
    }
    for j in 0..n {
        let column_j = &l_inverse[j * n..(j + 1) * n];
        for i in j..n {
            let column_i = &l_inverse[i * n..(i + 1) * n];
            k_inverse[j * n + i] = dot(&column_i[i..], &column_j[i..]);
        }
    }
}
