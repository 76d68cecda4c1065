//! A learned mean function: linear dynamics of a latent velocity, fitted online by EM.

use nalgebra::{DMatrix, DVector, Vector2};
use serde::{Deserialize, Serialize};

use super::{
    PredictorError,
    kalman_smoother::{KalmanSmoother, StateSpaceModel},
    rotation_normal_equations::RotationNormalEquations,
};
use crate::InvalidSetting;

/// Which 2 × 2 gains G_j the dynamics may have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Symmetry {
    /// Any G_j: 4 coefficients per difference. The axes of the plane may behave differently.
    #[default]
    General,
    /// G_j = a_j I + b_j J (J the rotation by a right angle), the gains that commute with every
    /// rotation of the plane: 2 coefficients per difference. The dynamics have no preferred
    /// axis; in the complex velocity z = v_x + i v_y they are Δz_{k+1} = Σ_j (a_j + i b_j)
    /// Δ^j z_k (+ b). Order 1 is a constant turn rate with a constant rate of speed change;
    /// order 2 with the offset also holds an oscillation along one axis about a drift.
    Rotation,
}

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
    /// EM iterations per fit, warm-started from the last fit. Default 1: the window changes by
    /// one point per update, so the iterations accumulate over the track (3 and 10 measured no
    /// better, at 2-4 times the cost).
    pub em_iterations: usize,
    /// Floor of the fitted innovation variance q, (m/s)² per step and axis: a window that a
    /// deterministic model explains exactly must not make the filter ignore new data.
    /// Default 1e-4.
    pub min_process_noise: f64,
    /// Which gains the fit may have. Default [`Symmetry::General`].
    pub symmetry: Symmetry,
}

impl Default for LinearDynamicsSettings {
    fn default() -> Self {
        Self {
            order: 2,
            ridge: 1.0,
            min_speed: 0.01,
            offset: false,
            em_iterations: 1,
            min_process_noise: 1e-4,
            symmetry: Symmetry::General,
        }
    }
}

/// Most lags accepted: guards against absurd sizes from a mistyped configuration.
const MAX_ORDER: usize = 16;

/// Growth per step the fitted dynamics may have (ρ ≤ 1 + this): room for rounding and a slight
/// speed-up, none for an exponential extrapolation.
const STABILITY_MARGIN: f64 = 1e-3;

/// Most EM iterations per fit: bounds the cost of one update.
const MAX_EM_ITERATIONS: usize = 100;

/// q of the first fit, relative to the observation noise r: EM moves it from there.
const INITIAL_PROCESS_NOISE_RATIO: f64 = 0.1;

/// Bisections of the stable fraction of a fit: 2⁻¹² of it.
const STABILITY_BISECTIONS: usize = 12;

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |c, i| c * (n - i) as f64 / (i + 1) as f64)
}

/// Solves `gram` X = `rhs` in place by Cholesky. Gives the factor's buffer back for reuse and
/// whether X is finite; the ridge makes `gram` positive definite, so only overflow fails (the
/// buffer is made anew next time then).
fn solve_positive_definite(gram: DMatrix<f64>, rhs: &mut DMatrix<f64>) -> (DMatrix<f64>, bool) {
    match gram.cholesky() {
        Some(factor) => {
            factor.solve_mut(rhs);
            (factor.unpack(), rhs.iter().all(|v| v.is_finite()))
        }
        None => (DMatrix::zeros(0, 0), false),
    }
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
        if self.em_iterations > MAX_EM_ITERATIONS {
            return bad(
                "em_iterations",
                &self.em_iterations,
                &format!("must be at most {MAX_EM_ITERATIONS}"),
            );
        }
        if !(self.min_process_noise.is_finite() && self.min_process_noise > 0.0) {
            return bad(
                "min_process_noise",
                &self.min_process_noise,
                "must be finite and > 0",
            );
        }
        Ok(())
    }
}

/// Δv_{k+1} ≈ G_0 v_k + G_1 Δv_k + … + G_{p−1} Δ^{p−1}v_k (+ b), learned from a window of
/// noisy velocities as the dynamics of a latent velocity.
///
/// This is a linear dynamics v_{k+1} = A_1 v_k + … + A_p v_{k−p+1} (+ b) written in differences
/// of the velocity. Model-free in the sense the predictor needs: it knows no motion family, only
/// that the next change of velocity is a linear function of the last few velocities. G_0 can
/// be a rotation generator (a turn at a constant rate), G_1 carries an acceleration or an
/// oscillation, b a drift. The differences are what the data can tell apart: in lags the same
/// models need large, nearly cancelling coefficients (an oscillation is A_1 ≈ 2I, A_2 ≈ −I),
/// which any prior towards constant velocity suppresses. The ridge prior towards constant
/// velocity decides while the window is short or the data say little.
///
/// The observed velocities are y_k = v_k + w_k, w_k white with the variance r the caller
/// gives; the latent v_k follows the dynamics up to an innovation of variance q per step.
/// Regressing the noisy y on themselves would bias the G_j towards zero (errors in variables),
/// and a smoothed series shrinks the turn as well; instead Θ and q are fitted by EM
/// (Shumway-Stoffer): a Kalman/RTS smoother gives the latent states' moments, and Θ is the ridge
/// regression on their expected sufficient statistics. Every fit runs
/// [`LinearDynamicsSettings::em_iterations`] iterations warm-started from the last fit (the
/// window changes by one point per update). Predictions roll out from the filtered last state,
/// with the filter's covariance.
#[derive(Debug, Clone)]
pub struct LinearDynamics {
    settings: LinearDynamicsSettings,
    /// Θ, (2p + 1) × 2: rows are the coefficients of v_k, Δv_k, …, Δ^{p−1}v_k (x then y each)
    /// and of 1; the prediction of Δv_{k+1} is Θᵀ φ_k.
    coefficients: DMatrix<f64>,
    /// D, 2p × 2p: the differences (Δ^j v_k)_j from the lags (v_{k−i})_i of the state.
    differencing: DMatrix<f64>,
    /// A and c of the state s_{k+1} = A s_k + c, built from Θ.
    transition: DMatrix<f64>,
    offset_vector: DVector<f64>,
    /// q and r of the last fit.
    process_noise: f64,
    observation_noise: f64,
    smoother: KalmanSmoother,
    /// Whether the smoother holds the moments of the last fit.
    smoothed: bool,
    /// Scratch of the fit (normal equations, the differences' mean squares, s_0's prior).
    gram: DMatrix<f64>,
    rhs: DMatrix<f64>,
    mean_square: Vec<f64>,
    initial_mean: DVector<f64>,
    initial_covariance: DMatrix<f64>,
    /// Dᵀ.
    differencing_transpose: DMatrix<f64>,
    /// Scratch of the fit with [`Symmetry::Rotation`].
    reduced: RotationNormalEquations,
    scratch: Scratch,
}

/// Buffers of the M step and the predictions, kept so that the steady state allocates nothing.
#[derive(Debug, Clone)]
struct Scratch {
    /// E[s_k s_kᵀ] (also a product buffer of the covariance rollout).
    second: DMatrix<f64>,
    /// E[s_k s_{k+1}ᵀ].
    cross: DMatrix<f64>,
    product: DMatrix<f64>,
    /// D E[s_k s_kᵀ] Dᵀ (also Aᵀ in the covariance rollout).
    features: DMatrix<f64>,
    marginal: DMatrix<f64>,
    /// The fit before the stability guard.
    fit: DMatrix<f64>,
    state: DVector<f64>,
    next_state: DVector<f64>,
}

impl Scratch {
    fn new(d: usize) -> Self {
        let square = || DMatrix::zeros(d, d);
        Self {
            second: square(),
            cross: square(),
            product: square(),
            features: square(),
            marginal: square(),
            fit: DMatrix::zeros(d + 1, 2),
            state: DVector::zeros(d),
            next_state: DVector::zeros(d),
        }
    }
}

impl LinearDynamics {
    /// The constant-velocity model, before any fit.
    ///
    /// # Errors
    /// As [`LinearDynamicsSettings::validate`].
    pub fn new(settings: LinearDynamicsSettings) -> Result<Self, PredictorError> {
        settings.validate()?;
        let p = settings.order;
        let d = 2 * p;
        // Δ^j v_k = Σ_i (−1)^i C(j, i) v_{k−i}, per axis.
        let differencing = DMatrix::from_fn(d, d, |row, col| {
            let (j, i) = (row / 2, col / 2);
            if row % 2 != col % 2 || i > j {
                return 0.0;
            }
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            sign * binomial(j, i)
        });
        let differencing_transpose = differencing.transpose();
        let mut model = Self {
            coefficients: DMatrix::zeros(d + 1, 2),
            differencing,
            transition: DMatrix::zeros(d, d),
            offset_vector: DVector::zeros(d),
            process_noise: 0.0,
            observation_noise: 0.0,
            smoother: KalmanSmoother::default(),
            smoothed: false,
            gram: DMatrix::zeros(0, 0),
            rhs: DMatrix::zeros(0, 0),
            mean_square: Vec::new(),
            initial_mean: DVector::zeros(d),
            initial_covariance: DMatrix::zeros(d, d),
            differencing_transpose,
            reduced: RotationNormalEquations::default(),
            scratch: Scratch::new(d),
            settings,
        };
        model.build_transition();
        Ok(model)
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

    /// q, the fitted variance of the latent velocity's innovation per step and axis, (m/s)².
    pub fn process_noise(&self) -> f64 {
        self.process_noise
    }

    /// Back to constant velocity, with no data.
    pub fn reset(&mut self) {
        self.coefficients.fill(0.0);
        self.process_noise = 0.0;
        self.smoothed = false;
        self.build_transition();
    }

    /// Refits Θ and q to the window `velocities` = y_0..y_{n−1} (m/s, oldest first), observed
    /// with noise variance `noise_variance` per axis, and filters the window for
    /// [`Self::rollout_into`]. A window of at most p velocities only filters.
    ///
    /// # Errors
    /// [`PredictorError::NonFinitePosition`] for a non-finite velocity and
    /// [`PredictorError::InvalidSetting`] (`noise_variance`) for a noise variance that is not
    /// finite and > 0; the model is unchanged then.
    pub fn fit(
        &mut self,
        velocities: &[Vector2<f64>],
        noise_variance: f64,
    ) -> Result<(), PredictorError> {
        if let Some(v) = velocities
            .iter()
            .find(|v| !(v.x.is_finite() && v.y.is_finite()))
        {
            return Err(PredictorError::NonFinitePosition { x: v.x, y: v.y });
        }
        if !(noise_variance.is_finite() && noise_variance > 0.0) {
            return Err(InvalidSetting::new(
                "noise_variance",
                noise_variance,
                "must be finite and > 0",
            )
            .into());
        }
        self.smoothed = false;
        let n = velocities.len();
        if n == 0 {
            return Ok(());
        }
        self.observation_noise = noise_variance;
        if self.process_noise <= 0.0 {
            self.process_noise = noise_variance * INITIAL_PROCESS_NOISE_RATIO;
        }
        self.set_initial_state(velocities);
        let iterations = if n > self.settings.order {
            self.settings.em_iterations
        } else {
            0
        };
        for _ in 0..iterations {
            if !self.run_smoother(velocities) {
                break;
            }
            self.maximise(n);
        }
        self.smoothed = self.run_smoother(velocities);
        Ok(())
    }

    /// log p(y_{0..n−1}) of the last [`Self::fit`]'s window under the fitted model, if it has
    /// one.
    pub fn log_likelihood(&self) -> Option<f64> {
        self.smoothed.then(|| self.smoother.log_likelihood())
    }

    /// s_0's prior: every lag at y_0, each with the variance of anything the window's velocity
    /// can be (its mean square plus the noise), so that the data decide.
    fn set_initial_state(&mut self, velocities: &[Vector2<f64>]) {
        let spread = velocities.iter().map(|v| v.norm_squared()).sum::<f64>()
            / (2.0 * velocities.len() as f64)
            + self.observation_noise;
        let y0 = velocities[0];
        for i in 0..self.settings.order {
            self.initial_mean[2 * i] = y0.x;
            self.initial_mean[2 * i + 1] = y0.y;
        }
        self.initial_covariance.fill(0.0);
        self.initial_covariance.fill_diagonal(spread);
    }

    fn run_smoother(&mut self, velocities: &[Vector2<f64>]) -> bool {
        let model = StateSpaceModel {
            transition: &self.transition,
            offset: &self.offset_vector,
            process_noise: self.process_noise,
            observation_noise: self.observation_noise,
            initial_mean: &self.initial_mean,
            initial_covariance: &self.initial_covariance,
        };
        self.smoother.smooth(&model, velocities)
    }

    /// E[s_k s_kᵀ] and E[s_k s_{k+1}ᵀ] under the smoothed moments, into the scratch buffers.
    fn second_moments(&mut self, k: usize) {
        let (m0, p0) = self.smoother.smoothed(k);
        let (m1, _) = self.smoother.smoothed(k + 1);
        let scratch = &mut self.scratch;
        scratch.second.copy_from(p0);
        scratch.second.ger(1.0, m0, m0, 1.0);
        self.smoother
            .smoothed_cross(k)
            .transpose_to(&mut scratch.cross);
        scratch.cross.ger(1.0, m0, m1, 1.0);
    }

    /// The M step: Θ by ridge regression on the smoothed sufficient statistics of the n − 1
    /// transitions, then q given the new Θ.
    fn maximise(&mut self, n: usize) {
        let p = self.settings.order;
        let d = 2 * p;
        let width = d + usize::from(self.settings.offset);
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
        let targets = (n - 1) as f64;
        for k in 0..n - 1 {
            self.second_moments(k);
            let dm = &self.differencing;
            let scratch = &mut self.scratch;
            // E[φφᵀ] = D E[s_k s_kᵀ] Dᵀ; E[φ Δvᵀ] = D (E[s_k s_{k+1}ᵀ] − E[s_k s_kᵀ]) E₀ᵀ.
            dm.mul_to(&scratch.second, &mut scratch.product);
            scratch
                .product
                .mul_to(&self.differencing_transpose, &mut scratch.features);
            for i in 0..d {
                for j in 0..d {
                    gram[(i, j)] += scratch.features[(i, j)];
                }
                for a in 0..2 {
                    rhs[(i, a)] += (0..d)
                        .map(|c| dm[(i, c)] * (scratch.cross[(c, a)] - scratch.second[(c, a)]))
                        .sum::<f64>();
                }
            }
            if self.settings.offset {
                let (m0, _) = self.smoother.smoothed(k);
                let (m1, _) = self.smoother.smoothed(k + 1);
                for i in 0..d {
                    let mean_feature = (0..d).map(|c| dm[(i, c)] * m0[c]).sum::<f64>();
                    gram[(d, i)] += mean_feature;
                    gram[(i, d)] += mean_feature;
                }
                gram[(d, d)] += 1.0;
                rhs[(d, 0)] += m1[0] - m0[0];
                rhs[(d, 1)] += m1[1] - m0[1];
            }
            for (j, ms) in mean_square.iter_mut().enumerate() {
                *ms += (scratch.features[(2 * j, 2 * j)]
                    + scratch.features[(2 * j + 1, 2 * j + 1)])
                    / (2.0 * targets);
            }
        }
        // The ridge prior at Θ = 0: (E[ΦᵀΦ] + Λ) Θ = E[ΦᵀΔV].
        let floor = self.settings.min_speed.powi(2);
        let ridge =
            |i: usize| self.settings.ridge * mean_square.get(i / 2).map_or(1.0, |m| m.max(floor));
        let solved = match self.settings.symmetry {
            Symmetry::General => {
                for i in 0..width {
                    gram[(i, i)] += ridge(i);
                }
                let (buffer, solved) = solve_positive_definite(gram, &mut rhs);
                self.gram = buffer;
                solved
            }
            Symmetry::Rotation => {
                let reduced = &mut self.reduced;
                reduced.reduce(&gram, &rhs, p, self.settings.offset);
                // ‖a I + b J‖²_F = 2 (a² + b²); the offset keeps its own two coefficients.
                for i in 0..reduced.gram.nrows() {
                    reduced.gram[(i, i)] += if i < d { 2.0 * ridge(i) } else { ridge(d) };
                }
                let taken = std::mem::replace(&mut reduced.gram, DMatrix::zeros(0, 0));
                let (buffer, solved) = solve_positive_definite(taken, &mut reduced.rhs);
                reduced.gram = buffer;
                if solved {
                    reduced.expand_into(p, self.settings.offset, &mut rhs);
                }
                self.gram = gram;
                solved
            }
        };
        if solved {
            self.coefficients.rows_mut(0, width).copy_from(&rhs);
            self.keep_stable();
            self.build_transition();
        }
        self.mean_square = mean_square;
        self.rhs = rhs;
        self.process_noise = self
            .expected_innovation(n)
            .max(self.settings.min_process_noise);
    }

    /// E‖v_{k+1} − A₀ s_k − b‖² / 2 averaged over the window's transitions under the smoothed
    /// moments (A₀ the velocity rows of A): the EM update of q.
    fn expected_innovation(&mut self, n: usize) -> f64 {
        let d = self.transition.nrows();
        let mut sum = 0.0;
        for k in 0..n - 1 {
            self.second_moments(k);
            let (m0, _) = self.smoother.smoothed(k);
            let (m1, p1) = self.smoother.smoothed(k + 1);
            let (a0, scratch) = (&self.transition, &self.scratch);
            for a in 0..2 {
                let b = self.offset_vector[a];
                let next_square = p1[(a, a)] + m1[a] * m1[a];
                let (mut cross_term, mut model_square, mut predicted) = (0.0, 0.0, 0.0);
                for c in 0..d {
                    cross_term += a0[(a, c)] * scratch.cross[(c, a)];
                    predicted += a0[(a, c)] * m0[c];
                    for e in 0..d {
                        model_square += a0[(a, c)] * scratch.second[(c, e)] * a0[(a, e)];
                    }
                }
                sum += next_square - 2.0 * cross_term + model_square
                    - 2.0 * b * (m1[a] - predicted)
                    + b * b;
            }
        }
        sum / (2.0 * (n - 1) as f64)
    }

    /// A and c from Θ: v_{k+1} = v_k + Θᵀ(D s_k, 1), the lags shifted.
    fn build_transition(&mut self) {
        let p = self.settings.order;
        let d = 2 * p;
        self.transition.fill(0.0);
        for a in 0..2 {
            self.transition[(a, a)] = 1.0;
            for col in 0..d {
                let mut sum = 0.0;
                for i in 0..d {
                    sum += self.coefficients[(i, a)] * self.differencing[(i, col)];
                }
                self.transition[(a, col)] += sum;
            }
            self.offset_vector[a] = self.coefficients[(d, a)];
        }
        for row in 2..d {
            self.transition[(row, row - 2)] = 1.0;
        }
    }

    /// Shrinks Θ towards constant velocity, as little as needed, until the dynamics do not
    /// grow: an obstacle's velocity does not grow exponentially, and a fit to a short noisy
    /// window that says it does would be extrapolated over the whole horizon. A turn or an
    /// oscillation has ρ = 1 exactly, so half of the noisy fits of one land just above: the
    /// largest stable fraction of the fit keeps them.
    fn keep_stable(&mut self) {
        let stable = |model: &Self| model.spectral_radius() <= 1.0 + STABILITY_MARGIN;
        if stable(self) {
            return;
        }
        let mut fit = std::mem::replace(&mut self.scratch.fit, DMatrix::zeros(0, 0));
        if fit.shape() != self.coefficients.shape() {
            fit = self.coefficients.clone();
        }
        fit.copy_from(&self.coefficients);
        // Bisection on the fraction α of the fit: α = 0 (constant velocity, ρ = 1) is stable.
        let (mut low, mut high) = (0.0, 1.0);
        for _ in 0..STABILITY_BISECTIONS {
            let mid = 0.5 * (low + high);
            self.coefficients.copy_from(&fit);
            self.coefficients *= mid;
            if stable(self) {
                low = mid;
            } else {
                high = mid;
            }
        }
        self.coefficients.copy_from(&fit);
        self.coefficients *= low;
        self.scratch.fit = fit;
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

    /// The next `steps` latent velocities v_n..v_{n+steps−1} after the last fit's window, the
    /// mean of the dynamics from the filtered last state, into `out` (cleared first; empty
    /// before a fit).
    pub fn rollout_into(&mut self, steps: usize, out: &mut Vec<Vector2<f64>>) {
        out.clear();
        if !self.smoothed {
            return;
        }
        let Some((end, _)) = self.smoother.filtered_end() else {
            return;
        };
        let scratch = &mut self.scratch;
        scratch.state.copy_from(end);
        for _ in 0..steps {
            self.transition
                .mul_to(&scratch.state, &mut scratch.next_state);
            scratch.next_state += &self.offset_vector;
            std::mem::swap(&mut scratch.state, &mut scratch.next_state);
            out.push(Vector2::new(scratch.state[0], scratch.state[1]));
        }
    }

    /// The joint covariance of the latent velocities [`Self::rollout_into`] predicts, per axis:
    /// `out[a]` becomes the `steps` × `steps` matrix (column-major) of axis a (empty before a
    /// fit).
    pub fn future_covariance_into(&mut self, steps: usize, out: &mut [Vec<f64>; 2]) {
        let end = if self.smoothed {
            self.smoother.filtered_end()
        } else {
            None
        };
        let Some((_, end)) = end else {
            out.iter_mut().for_each(Vec::clear);
            return;
        };
        for o in out.iter_mut() {
            o.clear();
            o.resize(steps * steps, 0.0);
        }
        let (a, scratch) = (&self.transition, &mut self.scratch);
        a.transpose_to(&mut scratch.features);
        scratch.marginal.copy_from(end);
        for j in 0..steps {
            // Cov(s_{j+1}) = A Cov(s_j) Aᵀ + Q, then Cov(s_{i+1}, s_{j+1}) = A^{i−j} Cov(s_{j+1}).
            a.mul_to(&scratch.marginal, &mut scratch.product);
            scratch
                .product
                .mul_to(&scratch.features, &mut scratch.marginal);
            scratch.marginal[(0, 0)] += self.process_noise;
            scratch.marginal[(1, 1)] += self.process_noise;
            scratch.second.copy_from(&scratch.marginal);
            for i in j..steps {
                if i > j {
                    a.mul_to(&scratch.second, &mut scratch.product);
                    std::mem::swap(&mut scratch.second, &mut scratch.product);
                }
                for (axis, o) in out.iter_mut().enumerate() {
                    o[i + j * steps] = scratch.second[(axis, axis)];
                    o[j + i * steps] = scratch.second[(axis, axis)];
                }
            }
        }
    }

    /// r of the last fit.
    pub fn observation_noise(&self) -> f64 {
        self.observation_noise
    }
}
