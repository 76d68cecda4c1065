//! The GRU network: flat parameters, forward pass and recursive rollout; the loss and its
//! gradient by backpropagation through time (the reverse pass is in `backward.rs`).

use std::ops::Range;

use nalgebra::Vector2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::activation::{sigmoid, tanh};
use super::error::GruError;
use super::settings::MAX_WIDTH;
use super::step_state::StepState;
use super::{BpttWorkspace, ParamLayout};
use crate::InvalidSetting;
use crate::dot_product::dot;

/// Initial bias b_u of the update gate. Negative, so u_k = σ(b_u) ≈ 0.27 at
/// the start: the hidden state starts as a slow running average, which
/// suits noisy displacements, and the gradient still flows through
/// (1 − u_k) over many steps.
const UPDATE_GATE_BIAS: f64 = -1.0;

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
    pub(super) hidden: usize,
    pub(super) dense: usize,
    pub(super) residual: bool,
    pub(super) layout: ParamLayout,
    pub(super) params: Vec<f64>,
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
    /// Fails with [`GruError::InvalidSetting`] unless
    /// 1 ≤ `hidden`, `dense` ≤ [`MAX_WIDTH`].
    pub fn new(hidden: usize, dense: usize, residual: bool, seed: u64) -> Result<Self, GruError> {
        if hidden == 0 || hidden > MAX_WIDTH {
            return Err(
                InvalidSetting::new("hidden", hidden, "must be between 1 and MAX_WIDTH").into(),
            );
        }
        if dense == 0 || dense > MAX_WIDTH {
            return Err(
                InvalidSetting::new("dense", dense, "must be between 1 and MAX_WIDTH").into(),
            );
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

    /// One GRU cell step: from x_k and h_{k−1} = `hp`, writes h_k, r_k, u_k, c_k.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn cell(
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
    pub(super) fn head(&self, h: &[f64], d: &mut [f64], x: [f64; 2]) -> [f64; 2] {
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
