//! Where each weight matrix and bias vector of the GRU lives in its flat parameter vector.

use std::ops::Range;

/// Where each weight matrix and bias vector lives in the flat parameter
/// vector. Matrices are row-major; with H = hidden size, D = dense size:
/// W_r, W_u, W_c are H×2, U_r, U_u, U_c are H×H, W_d is D×H, W_o is 2×D.
/// The order in memory is W_r W_u W_c U_r U_u U_c b_r b_u b_c W_d b_d W_o b_o.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParamLayout {
    /// Input weights W_r of the reset gate (H×2).
    pub w_r: Range<usize>,
    /// Input weights W_u of the update gate (H×2).
    pub w_u: Range<usize>,
    /// Input weights W_c of the candidate state (H×2).
    pub w_c: Range<usize>,
    /// Recurrent weights U_r of the reset gate (H×H).
    pub u_r: Range<usize>,
    /// Recurrent weights U_u of the update gate (H×H).
    pub u_u: Range<usize>,
    /// Recurrent weights U_c of the candidate state (H×H).
    pub u_c: Range<usize>,
    /// Bias b_r of the reset gate (H).
    pub b_r: Range<usize>,
    /// Bias b_u of the update gate (H).
    pub b_u: Range<usize>,
    /// Bias b_c of the candidate state (H).
    pub b_c: Range<usize>,
    /// Weights W_d of the dense layer (D×H).
    pub w_d: Range<usize>,
    /// Bias b_d of the dense layer (D).
    pub b_d: Range<usize>,
    /// Weights W_o of the output layer (2×D).
    pub w_o: Range<usize>,
    /// Bias b_o of the output layer (2).
    pub b_o: Range<usize>,
}

impl ParamLayout {
    /// The layout for hidden size `hidden` and dense size `dense`.
    pub fn new(hidden: usize, dense: usize) -> Self {
        let mut next = 0;
        let mut take = |len: usize| {
            let range = next..next + len;
            next += len;
            range
        };
        let (h, d) = (hidden, dense);
        Self {
            w_r: take(h * 2),
            w_u: take(h * 2),
            w_c: take(h * 2),
            u_r: take(h * h),
            u_u: take(h * h),
            u_c: take(h * h),
            b_r: take(h),
            b_u: take(h),
            b_c: take(h),
            w_d: take(d * h),
            b_d: take(d),
            w_o: take(2 * d),
            b_o: take(2),
        }
    }

    /// Total number of parameters.
    pub fn num_params(&self) -> usize {
        self.b_o.end
    }

    /// W_r, W_u, W_c stacked (3H×2): one loop computes all input terms.
    pub(super) fn w_x(&self) -> Range<usize> {
        self.w_r.start..self.w_c.end
    }

    /// U_r, U_u stacked (2H×H): both gates read the same h_{k−1}.
    pub(super) fn u_ru(&self) -> Range<usize> {
        self.u_r.start..self.u_u.end
    }

    /// b_r, b_u, b_c stacked (3H).
    pub(super) fn b_x(&self) -> Range<usize> {
        self.b_r.start..self.b_c.end
    }
}
