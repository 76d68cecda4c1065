//! The GRU network: flat parameter vector, forward pass, recursive rollout
//! and backpropagation through time (BPTT).

use std::ops::Range;

use nalgebra::Vector2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::error::GruError;
use super::settings::MAX_WIDTH;
use crate::dot_product::dot;

/// Initial bias b_u of the update gate. Negative, so u_k = σ(b_u) ≈ 0.27 at
/// the start: the hidden state starts as a slow running average, which
/// suits noisy displacements, and the gradient still flows through
/// (1 − u_k) over many steps.
const UPDATE_GATE_BIAS: f64 = -1.0;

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
    fn w_x(&self) -> Range<usize> {
        self.w_r.start..self.w_c.end
    }

    /// U_r, U_u stacked (2H×H): both gates read the same h_{k−1}.
    fn u_ru(&self) -> Range<usize> {
        self.u_r.start..self.u_u.end
    }

    /// b_r, b_u, b_c stacked (3H).
    fn b_x(&self) -> Range<usize> {
        self.b_r.start..self.b_c.end
    }
}

/// Reusable buffers for [`GruNetwork::loss_and_gradient_in`], so that a
/// training epoch allocates nothing once the buffers have grown to the
/// sequence length.
#[derive(Debug, Clone, Default)]
pub struct BpttWorkspace {
    /// Hidden states h_{−1}..h_{n−1}, (n+1)×H.
    h: Vec<f64>,
    /// Gate activations r_k, u_k and candidates c_k, n×H each.
    r: Vec<f64>,
    u: Vec<f64>,
    c: Vec<f64>,
    /// Dense activations d_k, n×D.
    d: Vec<f64>,
    /// Outputs y_k.
    y: Vec<[f64; 2]>,
    /// Per-step scratch: pre-activations (3H), r ⊙ h (H).
    a: Vec<f64>,
    q: Vec<f64>,
    /// Backward scratch: ∂L/∂h_k, ∂L/∂h_{k−1}, ∂L/∂q (H each),
    /// gate pre-activation gradients (3H), dense gradient (D).
    dh: Vec<f64>,
    dhp: Vec<f64>,
    dq: Vec<f64>,
    da: Vec<f64>,
    dd: Vec<f64>,
}

impl BpttWorkspace {
    /// An empty workspace; it grows on first use.
    pub fn new() -> Self {
        Self::default()
    }

    fn prepare(&mut self, n: usize, hs: usize, ds: usize) {
        // `resize` only allocates when a longer sequence or wider network
        // than before is seen.
        self.h.resize((n + 1) * hs, 0.0);
        self.h[..hs].fill(0.0);
        self.r.resize(n * hs, 0.0);
        self.u.resize(n * hs, 0.0);
        self.c.resize(n * hs, 0.0);
        self.d.resize(n * ds, 0.0);
        self.y.resize(n, [0.0; 2]);
        self.a.resize(3 * hs, 0.0);
        self.q.resize(hs, 0.0);
        self.dh.resize(hs, 0.0);
        self.dhp.resize(hs, 0.0);
        self.dq.resize(hs, 0.0);
        self.da.resize(3 * hs, 0.0);
        self.dd.resize(ds, 0.0);
    }
}

/// A GRU cell followed by a tanh dense layer and a linear 2-d output:
///
/// - r_k = σ(W_r x_k + U_r h_{k−1} + b_r)
/// - u_k = σ(W_u x_k + U_u h_{k−1} + b_u)
/// - c_k = tanh(W_c x_k + U_c (r_k ⊙ h_{k−1}) + b_c)
/// - h_k = (1 − u_k) ⊙ h_{k−1} + u_k ⊙ c_k, with h_{−1} = 0
/// - d_k = tanh(W_d h_k + b_d)
/// - y_k = W_o d_k + b_o, or y_k = x_k + W_o d_k + b_o when residual,
///
/// where y_k predicts x_{k+1}. All parameters live in one flat vector laid
/// out as [`ParamLayout`] says.
#[derive(Debug, Clone, PartialEq)]
pub struct GruNetwork {
    hidden: usize,
    dense: usize,
    residual: bool,
    layout: ParamLayout,
    params: Vec<f64>,
}

impl GruNetwork {
    /// A network with hidden size `hidden`, dense size `dense`, residual
    /// output or not, and parameters drawn from a ChaCha8 generator seeded
    /// with `seed`: weights uniform on ±√(6 / (fan_in + fan_out)) (Glorot),
    /// biases 0 except the update-gate bias b_u = −1 (starts the hidden state
    /// as a slow running average, which smooths noisy inputs). With a
    /// residual output W_o starts at 0, so the untrained network predicts
    /// "same displacement as now" instead of noise.
    ///
    /// Fails with [`GruError::InvalidSettings`] unless
    /// 1 ≤ `hidden`, `dense` ≤ [`MAX_WIDTH`].
    pub fn new(hidden: usize, dense: usize, residual: bool, seed: u64) -> Result<Self, GruError> {
        if hidden == 0 || hidden > MAX_WIDTH {
            return Err(GruError::InvalidSettings {
                field: "hidden",
                reason: "must be between 1 and MAX_WIDTH",
            });
        }
        if dense == 0 || dense > MAX_WIDTH {
            return Err(GruError::InvalidSettings {
                field: "dense",
                reason: "must be between 1 and MAX_WIDTH",
            });
        }
        let layout = ParamLayout::new(hidden, dense);
        let mut params = vec![0.0; layout.num_params()];
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut glorot = |range: &Range<usize>, fan_in: usize, fan_out: usize| {
            let limit = (6.0 / (fan_in + fan_out) as f64).sqrt();
            for p in &mut params[range.clone()] {
                *p = rng.random_range(-limit..=limit);
            }
        };
        let (h, d) = (hidden, dense);
        glorot(&layout.w_r, 2, h);
        glorot(&layout.w_u, 2, h);
        glorot(&layout.w_c, 2, h);
        glorot(&layout.u_r, h, h);
        glorot(&layout.u_u, h, h);
        glorot(&layout.u_c, h, h);
        glorot(&layout.w_d, h, d);
        if !residual {
            glorot(&layout.w_o, d, 2);
        }
        params[layout.b_u.clone()].fill(UPDATE_GATE_BIAS);
        Ok(Self {
            hidden,
            dense,
            residual,
            layout,
            params,
        })
    }

    /// Hidden-state size H.
    pub fn hidden(&self) -> usize {
        self.hidden
    }

    /// Dense-layer width D.
    pub fn dense(&self) -> usize {
        self.dense
    }

    /// Whether the output is residual (y_k = x_k + W_o d_k + b_o).
    pub fn residual(&self) -> bool {
        self.residual
    }

    /// Where each matrix lives in [`params`](Self::params).
    pub fn layout(&self) -> &ParamLayout {
        &self.layout
    }

    /// Number of parameters.
    pub fn num_params(&self) -> usize {
        self.params.len()
    }

    /// The flat parameter vector.
    pub fn params(&self) -> &[f64] {
        &self.params
    }

    /// The flat parameter vector, for an optimiser to update in place.
    pub fn params_mut(&mut self) -> &mut [f64] {
        &mut self.params
    }

    /// Outputs y_0..y_{n−1} for inputs x_0..x_{n−1}, starting from h_{−1} = 0.
    /// Non-finite inputs give non-finite outputs.
    pub fn forward(&self, inputs: &[Vector2<f64>]) -> Vec<Vector2<f64>> {
        let mut state = StepState::new(self.hidden, self.dense);
        inputs
            .iter()
            .map(|x| {
                let y = state.advance(self, [x.x, x.y]);
                Vector2::new(y[0], y[1])
            })
            .collect()
    }

    /// Recursive multi-step prediction: runs over `history`, then feeds each
    /// prediction back as the next input. Returns `steps` predicted future
    /// inputs, the first being y_{n−1}; empty when `history` is empty.
    pub fn rollout(&self, history: &[Vector2<f64>], steps: usize) -> Vec<Vector2<f64>> {
        let mut out = Vec::with_capacity(steps);
        let mut state = StepState::new(self.hidden, self.dense);
        let Some(mut y) = history
            .iter()
            .map(|x| state.advance(self, [x.x, x.y]))
            .last()
        else {
            return out;
        };
        for i in 0..steps {
            out.push(Vector2::new(y[0], y[1]));
            if i + 1 < steps {
                y = state.advance(self, y);
            }
        }
        out
    }

    /// Like [`loss_and_gradient_in`](Self::loss_and_gradient_in) with a
    /// fresh workspace.
    pub fn loss_and_gradient(
        &self,
        inputs: &[Vector2<f64>],
        targets: &[Vector2<f64>],
        grad: &mut [f64],
    ) -> Result<f64, GruError> {
        self.loss_and_gradient_in(&mut BpttWorkspace::new(), inputs, targets, grad)
    }

    /// Loss L = (1/n) Σ_{k=0}^{n−1} ‖y_k − t_k‖² (squared Euclidean error
    /// summed over both components, averaged over the n time steps; 0 for
    /// n = 0) of the outputs for `inputs` against `targets`, and its
    /// gradient ∂L/∂θ with respect to the flat parameter vector θ by full
    /// backpropagation through time, written into `grad` (overwritten).
    ///
    /// Fails with [`GruError::LengthMismatch`] if `targets` is not as long
    /// as `inputs` or `grad` not as long as the parameter vector.
    pub fn loss_and_gradient_in(
        &self,
        ws: &mut BpttWorkspace,
        inputs: &[Vector2<f64>],
        targets: &[Vector2<f64>],
        grad: &mut [f64],
    ) -> Result<f64, GruError> {
        check_len("targets", inputs.len(), targets.len())?;
        check_len("grad", self.params.len(), grad.len())?;
        grad.fill(0.0);
        let n = inputs.len();
        if n == 0 {
            return Ok(0.0);
        }
        let (hs, ds) = (self.hidden, self.dense);
        ws.prepare(n, hs, ds);

        for (k, x) in inputs.iter().enumerate() {
            let x = [x.x, x.y];
            let (past, future) = ws.h.split_at_mut((k + 1) * hs);
            let hp = &past[k * hs..];
            let h = &mut future[..hs];
            let gates = k * hs..(k + 1) * hs;
            self.cell(
                x,
                hp,
                h,
                &mut ws.r[gates.clone()],
                &mut ws.u[gates.clone()],
                &mut ws.c[gates],
                &mut ws.a,
                &mut ws.q,
            );
            ws.y[k] = self.head(h, &mut ws.d[k * ds..(k + 1) * ds], x);
        }

        let inv_n = 1.0 / n as f64;
        let loss =
            ws.y.iter()
                .zip(targets)
                .map(|(y, t)| (y[0] - t.x).powi(2) + (y[1] - t.y).powi(2))
                .sum::<f64>()
                * inv_n;

        self.backward(ws, inputs, targets, inv_n, grad);
        Ok(loss)
    }

    /// Reverse pass of BPTT over the activations stored in `ws`.
    fn backward(
        &self,
        ws: &mut BpttWorkspace,
        inputs: &[Vector2<f64>],
        targets: &[Vector2<f64>],
        inv_n: f64,
        grad: &mut [f64],
    ) {
        let (hs, ds) = (self.hidden, self.dense);
        let l = &self.layout;
        let p = &self.params;
        let (u_ru, u_c, w_d, w_o) = (
            &p[l.u_ru()],
            &p[l.u_c.clone()],
            &p[l.w_d.clone()],
            &p[l.w_o.clone()],
        );
        // The layout order is fixed, so one chain of splits yields every block.
        let (g_wx, rest) = grad.split_at_mut(l.w_x().len());
        let (g_uru, rest) = rest.split_at_mut(l.u_ru().len());
        let (g_uc, rest) = rest.split_at_mut(l.u_c.len());
        let (g_b, rest) = rest.split_at_mut(l.b_x().len());
        let (g_wd, rest) = rest.split_at_mut(l.w_d.len());
        let (g_bd, rest) = rest.split_at_mut(l.b_d.len());
        let (g_wo, g_bo) = rest.split_at_mut(l.w_o.len());

        let BpttWorkspace {
            h: hist,
            r,
            u,
            c,
            d,
            y,
            q,
            dh,
            dhp,
            dq,
            da,
            dd,
            ..
        } = ws;
        dh.fill(0.0);
        for k in (0..inputs.len()).rev() {
            let x = [inputs[k].x, inputs[k].y];
            let hp = &hist[k * hs..(k + 1) * hs];
            let h = &hist[(k + 1) * hs..(k + 2) * hs];
            let gates = k * hs..(k + 1) * hs;
            let (r, u, c) = (&r[gates.clone()], &u[gates.clone()], &c[gates]);
            let d = &d[k * ds..(k + 1) * ds];

            // Output layer.
            let dy = [
                2.0 * inv_n * (y[k][0] - targets[k].x),
                2.0 * inv_n * (y[k][1] - targets[k].y),
            ];
            for (o, &dyo) in dy.iter().enumerate() {
                g_bo[o] += dyo;
                axpy(&mut g_wo[o * ds..(o + 1) * ds], dyo, d);
            }
            // Dense layer: dd = (W_oᵀ dy) ⊙ (1 − d²).
            for j in 0..ds {
                dd[j] = (w_o[j] * dy[0] + w_o[ds + j] * dy[1]) * (1.0 - d[j] * d[j]);
            }
            for (j, &ddj) in dd.iter().enumerate() {
                g_bd[j] += ddj;
                outer_and_transpose(
                    &mut g_wd[j * hs..(j + 1) * hs],
                    h,
                    dh,
                    &w_d[j * hs..(j + 1) * hs],
                    ddj,
                );
            }

            // Blend h = hp + u ⊙ (c − hp), then candidate and gates.
            let (da_ru, da_c) = da.split_at_mut(2 * hs);
            let (da_r, da_u) = da_ru.split_at_mut(hs);
            for i in 0..hs {
                da_c[i] = dh[i] * u[i] * (1.0 - c[i] * c[i]);
                da_u[i] = dh[i] * (c[i] - hp[i]) * u[i] * (1.0 - u[i]);
                dhp[i] = dh[i] * (1.0 - u[i]);
                q[i] = r[i] * hp[i];
            }
            dq.fill(0.0);
            for (i, &dai) in da_c.iter().enumerate() {
                outer_and_transpose(
                    &mut g_uc[i * hs..(i + 1) * hs],
                    q,
                    dq,
                    &u_c[i * hs..(i + 1) * hs],
                    dai,
                );
            }
            for i in 0..hs {
                da_r[i] = dq[i] * hp[i] * r[i] * (1.0 - r[i]);
                dhp[i] += dq[i] * r[i];
            }
            for (i, &dai) in da.iter().enumerate() {
                g_b[i] += dai;
                g_wx[2 * i] += dai * x[0];
                g_wx[2 * i + 1] += dai * x[1];
            }
            for (i, &dai) in da[..2 * hs].iter().enumerate() {
                outer_and_transpose(
                    &mut g_uru[i * hs..(i + 1) * hs],
                    hp,
                    dhp,
                    &u_ru[i * hs..(i + 1) * hs],
                    dai,
                );
            }
            std::mem::swap(dh, dhp);
        }
    }

    /// One GRU cell step: from x_k and h_{k−1} = `hp`, writes h_k, r_k, u_k, c_k.
    #[allow(clippy::too_many_arguments)]
    fn cell(
        &self,
        x: [f64; 2],
        hp: &[f64],
        h: &mut [f64],
        r: &mut [f64],
        u: &mut [f64],
        c: &mut [f64],
        a: &mut [f64],
        q: &mut [f64],
    ) {
        let hs = self.hidden;
        let l = &self.layout;
        let p = &self.params;
        let (w_x, b_x, u_ru, u_c) = (&p[l.w_x()], &p[l.b_x()], &p[l.u_ru()], &p[l.u_c.clone()]);
        for ((ai, b), w) in a.iter_mut().zip(b_x).zip(w_x.chunks_exact(2)) {
            *ai = b + w[0] * x[0] + w[1] * x[1];
        }
        let (a_ru, a_c) = a.split_at_mut(2 * hs);
        for (ai, row) in a_ru.iter_mut().zip(u_ru.chunks_exact(hs)) {
            *ai += dot(row, hp);
        }
        let (a_r, a_u) = a_ru.split_at(hs);
        for ((ri, qi), (&ai, &hpi)) in r.iter_mut().zip(q.iter_mut()).zip(a_r.iter().zip(hp)) {
            *ri = sigmoid(ai);
            *qi = *ri * hpi;
        }
        for (ui, &ai) in u.iter_mut().zip(a_u) {
            *ui = sigmoid(ai);
        }
        for (ai, row) in a_c.iter_mut().zip(u_c.chunks_exact(hs)) {
            *ai += dot(row, q);
        }
        for (ci, &ai) in c.iter_mut().zip(a_c.iter()) {
            *ci = tanh(ai);
        }
        for (((hi, &hpi), &ui), &ci) in h.iter_mut().zip(hp).zip(u.iter()).zip(c.iter()) {
            *hi = hpi + ui * (ci - hpi);
        }
    }

    /// Dense and output layers: from h_k writes d_k and returns y_k.
    fn head(&self, h: &[f64], d: &mut [f64], x: [f64; 2]) -> [f64; 2] {
        let (hs, ds) = (self.hidden, self.dense);
        let l = &self.layout;
        let p = &self.params;
        let (w_d, b_d, w_o, b_o) = (
            &p[l.w_d.clone()],
            &p[l.b_d.clone()],
            &p[l.w_o.clone()],
            &p[l.b_o.clone()],
        );
        for ((dj, &b), row) in d.iter_mut().zip(b_d).zip(w_d.chunks_exact(hs)) {
            *dj = b + dot(row, h);
        }
        for dj in d.iter_mut() {
            *dj = tanh(*dj);
        }
        let skip = if self.residual { x } else { [0.0; 2] };
        [
            skip[0] + b_o[0] + dot(&w_o[..ds], d),
            skip[1] + b_o[1] + dot(&w_o[ds..], d),
        ]
    }
}

/// Running state for inference (no history kept).
#[derive(Debug, Clone)]
pub(crate) struct StepState {
    hp: Vec<f64>,
    h: Vec<f64>,
    r: Vec<f64>,
    u: Vec<f64>,
    c: Vec<f64>,
    a: Vec<f64>,
    q: Vec<f64>,
    d: Vec<f64>,
}

impl StepState {
    pub(crate) fn new(hs: usize, ds: usize) -> Self {
        Self {
            hp: vec![0.0; hs],
            h: vec![0.0; hs],
            r: vec![0.0; hs],
            u: vec![0.0; hs],
            c: vec![0.0; hs],
            a: vec![0.0; 3 * hs],
            q: vec![0.0; hs],
            d: vec![0.0; ds],
        }
    }

    /// Back to h_{−1} = 0.
    pub(crate) fn reset(&mut self) {
        self.hp.fill(0.0);
    }

    /// Feeds x_k, returns y_k.
    pub(crate) fn advance(&mut self, net: &GruNetwork, x: [f64; 2]) -> [f64; 2] {
        net.cell(
            x,
            &self.hp,
            &mut self.h,
            &mut self.r,
            &mut self.u,
            &mut self.c,
            &mut self.a,
            &mut self.q,
        );
        std::mem::swap(&mut self.hp, &mut self.h);
        net.head(&self.hp, &mut self.d, x)
    }
}

fn check_len(what: &'static str, expected: usize, actual: usize) -> Result<(), GruError> {
    if expected == actual {
        Ok(())
    } else {
        Err(GruError::LengthMismatch {
            what,
            expected,
            actual,
        })
    }
}

/// σ(a) = 1 / (1 + e^(−a)).
fn sigmoid(a: f64) -> f64 {
    1.0 / (1.0 + exp(-a))
}

/// tanh(a) = 1 − 2 / (e^(2a) + 1); absolute error ~1e-16.
fn tanh(a: f64) -> f64 {
    1.0 - 2.0 / (exp(2.0 * a) + 1.0)
}

/// 1/k! for k = 13 down to 0: the Taylor coefficients of e^r in Horner order.
const INV_FACTORIALS: [f64; 14] = [
    1.6059043836821613e-10,
    2.08767569878681e-09,
    2.505210838544172e-08,
    2.755731922398589e-07,
    2.7557319223985893e-06,
    2.48015873015873e-05,
    0.0001984126984126984,
    0.001388888888888889,
    0.008333333333333333,
    0.041666666666666664,
    0.16666666666666666,
    0.5,
    1.0,
    1.0,
];

/// e^x to a few ulp, branch-free so that loops over it can vectorise (libm's
/// `tanh` took ~10 ns a call, 64 calls a step): x = n ln 2 + r with
/// |r| ≤ ln 2 / 2, e^r by its degree-13 Taylor polynomial (truncation
/// < 1e-17), 2^n assembled in the exponent bits. Arguments are clamped to
/// ±708, where e^x is still a normal number; NaN stays NaN.
fn exp(x: f64) -> f64 {
    // Adding 1.5·2^52 rounds to an integer held in the low mantissa bits.
    const ROUND: f64 = 6_755_399_441_055_744.0;
    const LN2_HI: f64 = 0.693_147_180_369_123_8;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    let x = x.clamp(-708.0, 708.0);
    let v = x * std::f64::consts::LOG2_E + ROUND;
    let n = v - ROUND;
    let r = (x - n * LN2_HI) - n * LN2_LO;
    // Horner's rule; this unrolled loop has no branches.
    let mut p = 0.0;
    for c in INV_FACTORIALS {
        p = p * r + c;
    }
    let n_bits = v.to_bits().wrapping_sub(ROUND.to_bits());
    p * f64::from_bits(n_bits.wrapping_add(1023) << 52)
}

/// For one matrix row w_i and its output gradient δ_i: the weight gradient
/// row g_i ← g_i + δ_i v (v the layer input) and the input gradient
/// e ← e + δ_i w_i, fused into one pass over the row.
fn outer_and_transpose(g: &mut [f64], v: &[f64], e: &mut [f64], w: &[f64], delta: f64) {
    for (((gj, &vj), ej), &wj) in g.iter_mut().zip(v).zip(e.iter_mut()).zip(w) {
        *gj += delta * vj;
        *ej += delta * wj;
    }
}

/// y ← y + α x.
fn axpy(y: &mut [f64], alpha: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}
