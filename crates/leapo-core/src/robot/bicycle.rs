//! The kinematic bicycle model: its bounds, the Euler step (20), its derivatives and RK4.

use nalgebra::{Matrix3, Matrix4, Matrix4x2, Vector4};
use serde::{Deserialize, Serialize};

use super::{RobotError, RobotInput, RobotState};
use crate::InvalidSetting;

/// Kinematic bicycle (paper (20)): ẋ = v cos θ, ẏ = v sin θ, θ̇ = v tan(β)/ℓ, v̇ = e, with bounds
/// |β| <= β_max, e ∈ [e_min, e_max], v ∈ [v_min, v_max].
///
/// `Default` is the paper's robot: ℓ = 1.9 m, β_max = 0.6 rad, e ∈ [−2, 2] m/s², and
/// v ∈ [−10, 20] m/s from the reference code (the paper's [−1, 2] m/s cannot follow its own
/// 6 m/s reference).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BicycleModel {
    /// Wheelbase ℓ \[m\], > 0.
    pub wheelbase: f64,
    /// Steering limit β_max \[rad\], in (0, π/2).
    pub steer_max: f64,
    /// Smallest acceleration e_min \[m/s²\], <= 0 (the robot must be able to brake).
    pub accel_min: f64,
    /// Largest acceleration e_max \[m/s²\], >= 0.
    pub accel_max: f64,
    /// Smallest speed v_min \[m/s\].
    pub v_min: f64,
    /// Largest speed v_max \[m/s\], > v_min.
    pub v_max: f64,
}

impl Default for BicycleModel {
    fn default() -> Self {
        Self {
            wheelbase: 1.9,
            steer_max: 0.6,
            accel_min: -2.0,
            accel_max: 2.0,
            v_min: -10.0,
            v_max: 20.0,
        }
    }
}

fn bad(field: &str, value: f64, reason: &str) -> RobotError {
    InvalidSetting::new(field, value, reason).into()
}

impl BicycleModel {
    /// Checks the parameters.
    ///
    /// # Errors
    /// [`RobotError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), RobotError> {
        if !(self.wheelbase.is_finite() && self.wheelbase > 0.0) {
            return Err(bad("wheelbase", self.wheelbase, "must be finite and > 0"));
        }
        if !(self.steer_max > 0.0 && self.steer_max < std::f64::consts::FRAC_PI_2) {
            return Err(bad("steer_max", self.steer_max, "must be in (0, pi/2)"));
        }
        if !(self.accel_min.is_finite() && self.accel_min <= 0.0) {
            return Err(bad("accel_min", self.accel_min, "must be finite and <= 0"));
        }
        if !(self.accel_max.is_finite() && self.accel_max >= 0.0 && self.accel_max > self.accel_min)
        {
            return Err(bad(
                "accel_max",
                self.accel_max,
                "must be finite, >= 0 and > accel_min",
            ));
        }
        if !self.v_min.is_finite() {
            return Err(bad("v_min", self.v_min, "must be finite"));
        }
        if !(self.v_max.is_finite() && self.v_max > self.v_min) {
            return Err(bad("v_max", self.v_max, "must be finite and > v_min"));
        }
        Ok(())
    }

    /// The continuous-time derivative ṡ = f_c(s, u) of (20), as (ẋ, ẏ, θ̇, v̇).
    pub fn derivative(&self, state: &RobotState, input: &RobotInput) -> Vector4<f64> {
        let (sin, cos) = state.theta.sin_cos();
        Vector4::new(
            state.v * cos,
            state.v * sin,
            state.v * input.steer.tan() / self.wheelbase,
            input.accel,
        )
    }

    /// One forward-Euler step of length τ = `dt` (the paper's discretisation, used by the
    /// planner): x += τ v cos θ, y += τ v sin θ, θ += τ v tan(β)/ℓ, v += τ e.
    ///
    /// The input is used as given (not clamped), so that callers can check bounds themselves.
    pub fn step_euler(&self, state: &RobotState, input: &RobotInput, dt: f64) -> RobotState {
        RobotState::from_vector(&(state.to_vector() + self.derivative(state, input) * dt))
    }

    /// The continuous model (20) integrated over `dt` with `substeps` classical Runge-Kutta steps
    /// and the input held constant (the simulated world's motion; 0 substeps count as 1).
    pub fn step_rk4(
        &self,
        state: &RobotState,
        input: &RobotInput,
        dt: f64,
        substeps: usize,
    ) -> RobotState {
        let n = substeps.max(1);
        let h = dt / n as f64;
        let f = |s: &Vector4<f64>| self.derivative(&RobotState::from_vector(s), input);
        let mut s = state.to_vector();
        for _ in 0..n {
            let k1 = f(&s);
            let k2 = f(&(s + k1 * (h / 2.0)));
            let k3 = f(&(s + k2 * (h / 2.0)));
            let k4 = f(&(s + k3 * h));
            s += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
        RobotState::from_vector(&s)
    }

    /// Jacobians (∂f/∂s, ∂f/∂u) of the Euler step f(s, u) = s + τ f_c(s, u) at (s, u), with
    /// s = (x, y, θ, v) and u = (β, e).
    pub fn euler_jacobians(
        &self,
        state: &RobotState,
        input: &RobotInput,
        dt: f64,
    ) -> (Matrix4<f64>, Matrix4x2<f64>) {
        let (sin, cos) = state.theta.sin_cos();
        let tan = input.steer.tan();
        let sec2 = 1.0 + tan * tan;
        let l = self.wheelbase;
        let mut js = Matrix4::identity();
        js[(0, 2)] = -dt * state.v * sin;
        js[(0, 3)] = dt * cos;
        js[(1, 2)] = dt * state.v * cos;
        js[(1, 3)] = dt * sin;
        js[(2, 3)] = dt * tan / l;
        let mut ju = Matrix4x2::zeros();
        ju[(2, 0)] = dt * state.v * sec2 / l;
        ju[(3, 1)] = dt;
        (js, ju)
    }

    /// Weighted curvature Σ_k w_k ∇²f_k of the Euler step's components f_k, restricted to the
    /// variables (θ, v, β) (the only ones that enter nonlinearly).
    ///
    /// The planner uses it with the multipliers of the dynamics rows to build the second-order
    /// (SQP) term of its subproblems.
    pub fn euler_weighted_hessian(
        &self,
        state: &RobotState,
        input: &RobotInput,
        dt: f64,
        weights: &Vector4<f64>,
    ) -> Matrix3<f64> {
        let (sin, cos) = state.theta.sin_cos();
        let tan = input.steer.tan();
        let sec2 = 1.0 + tan * tan;
        let l = self.wheelbase;
        let v = state.v;
        let (wx, wy, wt) = (weights[0], weights[1], weights[2]);
        let mut h = Matrix3::zeros();
        // f_x = x + τ v cos θ and f_y = y + τ v sin θ curve in (θ, v).
        h[(0, 0)] = -dt * v * (wx * cos + wy * sin);
        h[(0, 1)] = dt * (-wx * sin + wy * cos);
        h[(1, 0)] = h[(0, 1)];
        // f_θ = θ + τ v tan(β)/ℓ curves in (v, β).
        h[(1, 2)] = wt * dt * sec2 / l;
        h[(2, 1)] = h[(1, 2)];
        h[(2, 2)] = wt * dt * v * 2.0 * sec2 * tan / l;
        h
    }

    /// The input clamped to the steering and acceleration bounds.
    ///
    /// Never panics: on a model that fails [`Self::validate`] (inverted or NaN bounds) each value
    /// is taken to at least its lower and then to at most its upper bound, skipping a NaN bound.
    pub fn clamp_input(&self, input: &RobotInput) -> RobotInput {
        // `f64::clamp` panics on inverted or NaN bounds; max/min ignore a NaN operand.
        let project = |v: f64, lo: f64, hi: f64| v.max(lo).min(hi);
        RobotInput::new(
            project(input.steer, -self.steer_max, self.steer_max),
            project(input.accel, self.accel_min, self.accel_max),
        )
    }

    /// Whether the input is within its bounds, up to `tol`.
    pub fn input_within_bounds(&self, input: &RobotInput, tol: f64) -> bool {
        input.steer.abs() <= self.steer_max + tol
            && input.accel >= self.accel_min - tol
            && input.accel <= self.accel_max + tol
    }
}
