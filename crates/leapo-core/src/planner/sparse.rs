//! Fixed sparsity patterns: entries are generated in the same order every iteration (zeros
//! included), mapped once to CSC positions, and then only their values change. Clarabel can only
//! update values in place when the pattern is unchanged.

use clarabel::algebra::CscMatrix;

/// Entries (row, column, value) in generation order.
#[derive(Debug, Clone, Default)]
pub(crate) struct Triplets {
    pub rows: Vec<usize>,
    pub cols: Vec<usize>,
    pub vals: Vec<f64>,
}

impl Triplets {
    pub fn clear(&mut self) {
        self.rows.clear();
        self.cols.clear();
        self.vals.clear();
    }
    pub fn push(&mut self, row: usize, col: usize, val: f64) {
        self.rows.push(row);
        self.cols.push(col);
        self.vals.push(val);
    }
}

/// A CSC pattern built from a triplet order; duplicate (row, column) slots are summed.
#[derive(Debug, Clone)]
pub(crate) struct Pattern {
    m: usize,
    n: usize,
    colptr: Vec<usize>,
    rowval: Vec<usize>,
    slot_to_nz: Vec<usize>,
    rows: Vec<usize>,
    cols: Vec<usize>,
}

impl Pattern {
    pub fn new(m: usize, n: usize, t: &Triplets) -> Self {
        let mut order: Vec<usize> = (0..t.rows.len()).collect();
        order.sort_by_key(|&s| (t.cols[s], t.rows[s]));
        let mut colptr = vec![0usize; n + 1];
        let mut rowval = Vec::with_capacity(order.len());
        let mut slot_to_nz = vec![0usize; order.len()];
        let mut last: Option<(usize, usize)> = None;
        for &s in &order {
            let key = (t.cols[s], t.rows[s]);
            if last != Some(key) {
                rowval.push(key.1);
                colptr[key.0 + 1] += 1;
                last = Some(key);
            }
            slot_to_nz[s] = rowval.len() - 1;
        }
        for c in 0..n {
            colptr[c + 1] += colptr[c];
        }
        Self {
            m,
            n,
            colptr,
            rowval,
            slot_to_nz,
            rows: t.rows.clone(),
            cols: t.cols.clone(),
        }
    }

    /// Whether `t` was generated in this pattern's order.
    pub fn matches(&self, t: &Triplets) -> bool {
        self.rows == t.rows && self.cols == t.cols
    }

    /// The CSC values of `t` (which must match).
    pub fn values(&self, t: &Triplets, out: &mut Vec<f64>) {
        out.clear();
        out.resize(self.rowval.len(), 0.0);
        for (s, &v) in t.vals.iter().enumerate() {
            out[self.slot_to_nz[s]] += v;
        }
    }

    pub fn matrix(&self, vals: Vec<f64>) -> CscMatrix<f64> {
        CscMatrix::new(
            self.m,
            self.n,
            self.colptr.clone(),
            self.rowval.clone(),
            vals,
        )
    }
}

/// ½ xᵀ P x for an upper-triangular P given as triplets (off-diagonal entries count twice).
pub(crate) fn half_quadratic(p: &Triplets, x: &[f64]) -> f64 {
    p.rows
        .iter()
        .zip(&p.cols)
        .zip(&p.vals)
        .map(|((&r, &c), &v)| {
            if r == c {
                0.5 * v * x[r] * x[r]
            } else {
                v * x[r] * x[c]
            }
        })
        .sum()
}
