//! A learned mean function: linear dynamics of the velocity, fitted online by ridge regression.

use nalgebra::{DMatrix, Vector2};
use serde::{Deserialize, Serialize};

use super::PredictorError;
use crate::InvalidSetting;

/// Settings of [`LinearDynamics`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LinearDynamicsSettings {
    /// p, the number of past velocities the next one depends on:
    /// Δv_{k+1} = G_0 v_k + G_1 Δv_k + … + G_{p−1} Δ^{p−1}v_k (+ b). Default 2: the smallest
    /// order in which a 2-d linear system can both turn (G_0 a rotation generator) and
    /// oscillate along one axis while it moves along the other (G_1).
    pub order: usize,
    /// Weight of the prior towards constant velocity (every G_j = 0, b = 0), in equivalent data
    /// points: the penalty is `ridge` · (Σ_j s_j² ‖G_j‖² + ‖b‖²), s_j² the mean square of the
    /// j-th difference Δ^j v in the window (per axis), so that every coefficient is penalised by
    /// what it can change in the prediction. Default 1.
    pub ridge: f64,
    /// Floor of every s_j, m/s: a standing obstacle still gives a positive penalty.
    /// Default 0.01.
    pub min_speed: f64,
    /// Whether the model has the offset b (otherwise b = 0). Default false: a constant
    /// acceleration is G_1 = I already.
    pub offset: bool,
}

impl Default for LinearDynamicsSettings {
    fn default() -> Self {
        Self {
            order: 2,
            ridge: 1.0,
            min_speed: 0.01,
            offset: false,
        }
    }
}

/// Most lags accepted: guards against absurd sizes from a mistyped configuration.
const MAX_ORDER: usize = 16;

/// Growth per step the fitted dynamics may have (ρ ≤ 1 + this): room for rounding and a slight
/// speed-up, none for an exponential extrapolation.
const STABILITY_MARGIN: f64 = 1e-3;

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |c, i| c * (n - i) as f64 / (i + 1) as f64)
}

impl LinearDynamicsSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`PredictorError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), PredictorError> {
        let bad = |field, value: &dyn std::fmt::Display, reason: &str| {
            Err(InvalidSetting::new(field, value, reason).into())
        };
        if !(1..=MAX_ORDER).contains(&self.order) {
            return bad("order", &self.order, &format!("must be in 1..={MAX_ORDER}"));
        }
        if !(self.ridge.is_finite() && self.ridge > 0.0) {
            return bad("ridge", &self.ridge, "must be finite and > 0");
        }
        if !(self.min_speed.is_finite() && self.min_speed > 0.0) {
            return bad("min_speed", &self.min_speed, "must be finite and > 0");
        }
        Ok(())
    }
}

/// Δv_{k+1} ≈ G_0 v_k + G_1 Δv_k + … + G_{p−1} Δ^{p−1}v_k (+ b), learned from a window of
/// velocities.
///
/// This is a linear dynamics v_{k+1} = A_1 v_k + … + A_p v_{k−p+1} (+ b) written in differences
/// of the velocity. Model-free in the sense the predictor needs: it knows no motion family, only
/// that the next change of velocity is a linear function of the last few velocities. G_0 can
/// be a rotation generator (a turn at a constant rate), G_1 carries an acceleration or an
/// oscillation, b a drift. The differences are what the data can tell apart: in lags the same
/// models need large, nearly cancelling coefficients (an oscillation is A_1 ≈ 2I, A_2 ≈ −I),
/// which any prior towards constant velocity suppresses. The ridge prior towards constant
/// velocity decides while the window is short or the data say little. Fitted by least squares
/// in closed form on the whole window at every update (the window holds at most a few dozen
/// points: an O(n p²) sum and a 2p × 2p solve), and rolled out recursively.
///
/// The velocities should be smoothed (the predictor passes the constant-mean GP's posterior
/// mean): noise in the regressors would bias the G_j towards zero (errors in variables).
#[derive(Debug, Clone)]
pub struct LinearDynamics {
    settings: LinearDynamicsSettings,
    /// Θ, (2p + 1) × 2: rows are the coefficients of v_k, Δv_k, …, Δ^{p−1}v_k (x then y each)
    /// and of 1; the prediction of Δv_{k+1} is Θᵀ φ_k.
    coefficients: DMatrix<f64>,
    features: Vec<f64>,
    /// Δ^j v of the current step, j = 0..p−1, scratch for building φ.
    differences: Vec<Vector2<f64>>,
    /// Scratch of the fit (normal equations, the differences' mean squares) and of the rollout.
    gram: DMatrix<f64>,
    rhs: DMatrix<f64>,
    mean_square: Vec<f64>,
    trail: Vec<Vector2<f64>>,
}

impl LinearDynamics {
    /// The constant-velocity model, before any fit.
    ///
    /// # Errors
    /// As [`LinearDynamicsSettings::validate`].
    pub fn new(settings: LinearDynamicsSettings) -> Result<Self, PredictorError> {
        settings.validate()?;
        let width = 2 * settings.order + 1;
        Ok(Self {
            coefficients: DMatrix::zeros(width, 2),
            features: vec![0.0; width],
            differences: vec![Vector2::zeros(); settings.order],
            gram: DMatrix::zeros(0, 0),
            rhs: DMatrix::zeros(0, 0),
            mean_square: Vec::new(),
            trail: Vec::new(),
            settings,
        })
    }

    /// Its settings.
    pub fn settings(&self) -> &LinearDynamicsSettings {
        &self.settings
    }

    /// G_j (j = 0..p−1), the 2 × 2 matrix mapping Δ^j v_k to its share of Δv_{k+1}.
    pub fn gain(&self, difference: usize) -> Option<[[f64; 2]; 2]> {
        (difference < self.settings.order).then(|| {
            let r = 2 * difference;
            let c = &self.coefficients;
            [[c[(r, 0)], c[(r + 1, 0)]], [c[(r, 1)], c[(r + 1, 1)]]]
        })
    }

    /// b, m/s per step.
    pub fn offset(&self) -> Vector2<f64> {
        let r = 2 * self.settings.order;
        Vector2::new(self.coefficients[(r, 0)], self.coefficients[(r, 1)])
    }

    /// Back to constant velocity.
    pub fn reset(&mut self) {
        self.coefficients.fill(0.0);
    }

    /// Refits Θ to the window `velocities` = v_0..v_{n−1} (m/s, oldest first): every v_{k+1}
    /// whose p lags are all in the window is a target. A window of at most p velocities leaves
    /// the model unchanged.
    ///
    /// # Errors
    /// [`PredictorError::NonFinitePosition`] for a non-finite velocity (the model is unchanged).
    pub fn fit(&mut self, velocities: &[Vector2<f64>]) -> Result<(), PredictorError> {
        if let Some(v) = velocities
            .iter()
            .find(|v| !(v.x.is_finite() && v.y.is_finite()))
        {
            return Err(PredictorError::NonFinitePosition { x: v.x, y: v.y });
        }
        let n = velocities.len();
        let p = self.settings.order;
        if n <= p {
            return Ok(());
        }
        // The regressors: p differences, and the constant when the model has an offset.
        let width = 2 * p + usize::from(self.settings.offset);
        // The buffers are reused between fits: the steady state allocates nothing.
        let mut gram = std::mem::replace(&mut self.gram, DMatrix::zeros(0, 0));
        let mut rhs = std::mem::replace(&mut self.rhs, DMatrix::zeros(0, 0));
        if gram.shape() != (width, width) {
            gram = DMatrix::zeros(width, width);
        }
        if rhs.shape() != (width, 2) {
            rhs = DMatrix::zeros(width, 2);
        }
        gram.fill(0.0);
        rhs.fill(0.0);
        let mut mean_square = std::mem::take(&mut self.mean_square);
        mean_square.clear();
        mean_square.resize(p, 0.0);
        let targets = (n - p) as f64;
        for k in p - 1..n - 1 {
            self.fill_features(velocities, k);
            for (j, d) in self.differences.iter().enumerate() {
                mean_square[j] += d.norm_squared() / (2.0 * targets);
            }
            let target = velocities[k + 1] - velocities[k];
            for i in 0..width {
                let fi = self.features[i];
                for j in 0..width {
                    gram[(i, j)] += fi * self.features[j];
                }
                rhs[(i, 0)] += fi * target.x;
                rhs[(i, 1)] += fi * target.y;
            }
        }
        // The ridge prior at Θ = 0: (ΦᵀΦ + Λ) Θ = ΦᵀΔV.
        let floor = self.settings.min_speed.powi(2);
        for i in 0..width {
            let scale = mean_square.get(i / 2).map_or(1.0, |m| m.max(floor));
            gram[(i, i)] += self.settings.ridge * scale;
        }
        // Λ > 0 makes the Gram matrix positive definite; a failure can only come from overflow.
        self.mean_square = mean_square;
        match gram.cholesky() {
            Some(factor) => {
                factor.solve_mut(&mut rhs);
                if rhs.iter().all(|v| v.is_finite()) {
                    self.coefficients.rows_mut(0, width).copy_from(&rhs);
                    self.keep_stable();
                }
                self.gram = factor.unpack();
            }
            None => self.gram = DMatrix::zeros(0, 0),
        }
        self.rhs = rhs;
        Ok(())
    }

    /// Shrinks Θ towards constant velocity until the dynamics do not grow: an obstacle's
    /// velocity does not grow exponentially, and a fit to a short noisy window that says it
    /// does would be extrapolated over the whole horizon.
    fn keep_stable(&mut self) {
        // A factor 0.7 per try; 16 tries reach 3e-3 of the fit.
        for _ in 0..16 {
            if self.spectral_radius() <= 1.0 + STABILITY_MARGIN {
                return;
            }
            self.coefficients *= 0.7;
        }
        self.reset();
    }

    /// ρ of the companion matrix of v_{k+1} = A_0 v_k + … + A_{p−1} v_{k−p+1}, where
    /// A_i = δ_{i0} I + Σ_j (−1)^i C(j, i) G_j (Δ^j v_k = Σ_i (−1)^i C(j, i) v_{k−i}).
    fn spectral_radius(&self) -> f64 {
        let p = self.settings.order;
        let entry = |row: usize, col: usize| -> f64 {
            if row >= 2 {
                // The shift: lag i + 1 of the next state is lag i of this one.
                return f64::from(u8::from(col + 2 == row));
            }
            let (lag, input) = (col / 2, col % 2);
            let sign = if lag % 2 == 0 { 1.0 } else { -1.0 };
            let identity = f64::from(u8::from(lag == 0 && input == row));
            identity
                + (lag..p)
                    .map(|j| sign * binomial(j, lag) * self.coefficients[(2 * j + input, row)])
                    .sum::<f64>()
        };
        let largest = |eigenvalues: &[nalgebra::Complex<f64>]| {
            eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max)
        };
        // Fixed sizes for the usual orders: their eigenvalues allocate nothing.
        match p {
            1 => largest(
                nalgebra::Matrix2::from_fn(entry)
                    .complex_eigenvalues()
                    .as_slice(),
            ),
            2 => largest(
                nalgebra::Matrix4::from_fn(entry)
                    .complex_eigenvalues()
                    .as_slice(),
            ),
            _ => largest(
                DMatrix::from_fn(2 * p, 2 * p, entry)
                    .complex_eigenvalues()
                    .as_slice(),
            ),
        }
    }

    /// The model's prediction of v_{k+1} from v_0..v_k for k = 0..n−2, into `out` (cleared
    /// first; n − 1 values); lags before v_0 are taken as v_0.
    pub fn one_step_into(&mut self, velocities: &[Vector2<f64>], out: &mut Vec<Vector2<f64>>) {
        out.clear();
        for k in 0..velocities.len().saturating_sub(1) {
            self.fill_features(velocities, k);
            out.push(velocities[k] + self.apply());
        }
    }

    /// The next `steps` velocities v_n..v_{n+steps−1} after `velocities` = v_0..v_{n−1}, each fed
    /// back as input, into `out` (cleared first; empty if `velocities` is).
    pub fn rollout_into(
        &mut self,
        velocities: &[Vector2<f64>],
        steps: usize,
        out: &mut Vec<Vector2<f64>>,
    ) {
        out.clear();
        let n = velocities.len();
        if n == 0 {
            return;
        }
        let p = self.settings.order;
        // The last p velocities, oldest first, then the rollout appended.
        let history = p.min(n);
        let mut trail = std::mem::take(&mut self.trail);
        trail.clear();
        trail.extend_from_slice(&velocities[n - history..]);
        for _ in 0..steps {
            let k = trail.len() - 1;
            self.fill_features(&trail, k);
            let next = trail[k] + self.apply();
            out.push(next);
            trail.remove(0);
            trail.push(next);
        }
        self.trail = trail;
    }

    /// φ_k = (v_k, Δv_k, …, Δ^{p−1}v_k, 1), lags before v_0 taken as v_0.
    fn fill_features(&mut self, velocities: &[Vector2<f64>], k: usize) {
        let p = self.settings.order;
        // Δ^j v_k from v_k..v_{k−p+1}, by repeated differencing in place.
        for (j, d) in self.differences.iter_mut().enumerate() {
            *d = velocities[k.saturating_sub(j)];
        }
        for j in 1..p {
            for i in (j..p).rev() {
                self.differences[i] = self.differences[i - 1] - self.differences[i];
            }
        }
        for (j, d) in self.differences.iter().enumerate() {
            self.features[2 * j] = d.x;
            self.features[2 * j + 1] = d.y;
        }
        self.features[2 * p] = 1.0;
    }

    fn apply(&self) -> Vector2<f64> {
        let c = &self.coefficients;
        let mut out = Vector2::zeros();
        for (i, f) in self.features.iter().enumerate() {
            out.x += c[(i, 0)] * f;
            out.y += c[(i, 1)] * f;
        }
        out
    }
}
