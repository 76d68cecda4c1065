//! The value of the plan's end beyond the horizon: a cost-to-go towards a look-ahead point.
//!
//! Within H the tracking cost sees positions only. What it cannot see is that a robot facing
//! away from where it must go will need time to turn after H. For a car-like robot with the
//! smallest turning radius R, a goal at distance d ≫ R and a heading error Δ (the angle between
//! its heading and the bearing of the goal), the shortest path (turn, then straight on) is
//! longer than the straight line by about e = R (|Δ| − sin |Δ|): third order for small errors
//! (tracking within H is not disturbed), πR when facing away. A robot that may reverse takes
//! the smaller of its forward and backward heading errors. Near the point the turning radius is
//! replaced by ℓ(d) = R d / (d + R), so that the value vanishes there.
//!
//! The extra path is priced as the time it costs at the reference's speed v_r, and a second of
//! delay as a second of standing still at the reference's start: standing still costs
//! q̄ Σ_i (τ_i / τ) (v_r p_i τ)² per period (see [`PlannerConfig::step_times`] for p_i, τ_i),
//! q̄ the mean tracking weight. That is the price for a robot at
//! rest. A robot already moving at the reference's speed has its heading priced by the tracking
//! cost within H (its heading moves its positions), so the price is scaled by how much slower
//! than the reference it starts, max(0, 1 − |v_0| / v_r). The cost-to-go is then
//! w q̄ v_r τ Σ_i (τ_i / τ) p_i² max(0, 1 − |v_0| / v_r) e(s_H), with w the configured weight, v_r the
//! speed of the reference's last step.
//!
//! When the reference ends at the look-ahead point (a goal within H), its last steps stand
//! still, and v_r is the speed of its fastest step instead. The distance d from s_H to the
//! point is then priced too, as its pseudo-Huber length √(d² + ε²) − ε, ε = [`SETTLE`]. The
//! tracking cost alone is quadratic in the distance, so its pull fades near the goal: a robot
//! at rest beside it would stay there, since a turn costs more in inputs than a few tenths of a
//! metre of tracking error, and personal space keeps it off a goal where people stand.

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

use super::PlannerConfig;
use crate::robot::RobotState;

/// Below this distance \[m\] the pull towards a goal that ends the reference fades
/// quadratically, so that the robot settles on it.
pub(crate) const SETTLE: f64 = 0.1;

/// The cost-to-go of one planning call.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CostToGo {
    /// The look-ahead point.
    point: Vector2<f64>,
    /// Cost per metre of extra path.
    price: f64,
    /// Smallest turning radius R \[m\].
    turn_radius: f64,
    /// Whether the robot may reverse.
    reverses: bool,
    /// Whether the reference ends at the point: the remaining distance is priced too.
    ends_at_point: bool,
}

/// A local model of the cost-to-go in (x, y, θ) of s_H: value, gradient, and a positive
/// semidefinite curvature.
pub(crate) struct LocalModel {
    pub value: f64,
    pub gradient: Vector3<f64>,
    pub curvature: Matrix3<f64>,
}

/// The angle wrapped to [−π, π].
fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(std::f64::consts::TAU);
    if a > std::f64::consts::PI {
        a - std::f64::consts::TAU
    } else {
        a
    }
}

impl CostToGo {
    /// The cost-to-go towards `point` for a plan along `reference` (r_1..r_H) from `state0`, or
    /// `None` when it is off (weight 0), the reference stands still or the robot keeps pace.
    pub fn new(
        cfg: &PlannerConfig,
        state0: &RobotState,
        reference: &[Vector2<f64>],
        point: Vector2<f64>,
    ) -> Option<Self> {
        let h = reference.len();
        let weight = cfg.look_ahead.weight;
        if weight == 0.0 || h == 0 || !point.iter().all(|v| v.is_finite()) {
            return None;
        }
        let ends_at_point = (reference[h - 1] - point).norm() <= 1e-9 * (1.0 + point.norm());
        let speeds = std::iter::once(state0.position())
            .chain(reference.iter().copied())
            .zip(reference)
            .enumerate()
            .map(|(i, (a, b))| (b - a).norm() / cfg.dt_into(i + 1));
        // A reference that ends at the point has stopped there: its speed is that of its
        // fastest step (the one from the robot, unless the goal is within a step).
        let speed = if ends_at_point {
            speeds.fold(0.0, f64::max)
        } else {
            speeds.last().unwrap_or(0.0)
        };
        let tracking = 0.5 * (cfg.tracking_weight[0] + cfg.tracking_weight[1]);
        // Σ_i (τ_i / τ) p_i²: standing still's tracking cost per (v_r τ)², as weighed in (19a).
        let squares: f64 = (1..=h)
            .map(|i| cfg.step_weight(i) * (cfg.period_of(i) * cfg.period_of(i)) as f64)
            .sum();
        let slowness = if speed > 0.0 {
            (1.0 - state0.v.abs() / speed).max(0.0)
        } else {
            0.0
        };
        let price = weight * tracking * speed * cfg.dt * squares * slowness;
        let m = &cfg.model;
        let turn_radius = m.wheelbase / m.steer_max.tan();
        (price > 0.0 && price.is_finite() && turn_radius.is_finite()).then_some(Self {
            point,
            price,
            turn_radius,
            reverses: m.v_min < 0.0,
            ends_at_point,
        })
    }

    /// The look-ahead point for a reference given alone: r_N continued along its last segment
    /// by `extension` of its lengths.
    pub fn point_beyond(
        reference: &[Vector2<f64>],
        state0: &RobotState,
        extension: f64,
    ) -> Option<Vector2<f64>> {
        let h = reference.len();
        let last = *reference.last()?;
        let before = if h >= 2 {
            reference[h - 2]
        } else {
            state0.position()
        };
        Some(last + (last - before) * extension)
    }

    /// The cost-to-go at `state` (only its position and heading count).
    pub fn value(&self, state: &RobotState) -> f64 {
        self.model(state).value
    }

    /// The value and a local model at `state`. The gradient is exact but for ℓ(d), which is
    /// held; the curvature is the Gauss-Newton part f''(Δ) ∇Δ ∇Δᵀ (f'' = sin |Δ| >= 0).
    pub fn model(&self, state: &RobotState) -> LocalModel {
        let to_point = self.point - state.position();
        let d = to_point.norm();
        let r = self.turn_radius;
        let length = r * d / (d + r);
        if d < 1e-9 {
            return LocalModel {
                value: 0.0,
                gradient: Vector3::zeros(),
                curvature: Matrix3::zeros(),
            };
        }
        let bearing = to_point.y.atan2(to_point.x);
        let mut delta = wrap(bearing - state.theta);
        if self.reverses {
            let backward = wrap(delta - std::f64::consts::PI);
            if backward.abs() < delta.abs() {
                delta = backward;
            }
        }
        let a = delta.abs();
        let f = a - a.sin();
        let df = delta.signum() * (1.0 - a.cos());
        let ddf = a.sin();
        // ∂Δ/∂(x, y, θ): the bearing turns by 1/d per metre across the line of sight.
        let grad_delta = Vector3::new(to_point.y / (d * d), -to_point.x / (d * d), -1.0);
        let scale = self.price * length;
        let mut local = LocalModel {
            value: scale * f,
            gradient: grad_delta * (scale * df),
            curvature: grad_delta * grad_delta.transpose() * (scale * ddf),
        };
        if self.ends_at_point {
            // price (√(d² + ε²) − ε): gradient −price u d / √(d² + ε²) along the position, u
            // the unit vector to the point; Hessian price (I − u uᵀ d²/(d² + ε²)) / √(d² + ε²).
            let root = d.hypot(SETTLE);
            let u = to_point / d;
            local.value += self.price * (root - SETTLE);
            let pull = u * (-self.price * d / root);
            local.gradient[0] += pull.x;
            local.gradient[1] += pull.y;
            let outer = u * u.transpose() * (d * d / (root * root));
            let hessian = (Matrix2::identity() - outer) * (self.price / root);
            let mut block = local.curvature.fixed_view_mut::<2, 2>(0, 0);
            block += hessian;
        }
        local
    }
}
