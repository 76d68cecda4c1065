//! The planner's settings: the risk cost, the SCP loop, the look-ahead and the whole PlannerConfig
//! with its presets (default, the reference NLP, a pedestrian-scale robot).

use serde::{Deserialize, Serialize};

use super::PlannerError;
use crate::{
    InvalidSetting,
    robot::{BicycleModel, RobotError, RobotShape},
};

/// The risk cost ℓ(α) of (19a) on each margin α_ij (the clearance the plan keeps to obstacle j
/// at step i, beyond its inflated box and radius), and the range α may take.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RiskCost {
    /// ℓ(α) = −w α with α ∈ [α_min, α_max] (the reference code: w = 10, α ∈ [2, 10]). It pays
    /// the robot for every metre of clearance up to α_max, so it trades tracking for distance
    /// even when the obstacle is no threat.
    Linear {
        /// Reward w per metre of margin, >= 0.
        weight: f64,
        /// Required margin α_min \[m\] (a hard bound, softened only by the L1 slack).
        alpha_min: f64,
        /// Margin above which there is no further reward \[m\], > α_min.
        alpha_max: f64,
    },
    /// ℓ(α) = w max(0, α_d − α)², with α ∈ [α_min, α_d]: a quadratic penalty on the margin falling
    /// short of a desired clearance α_d, and nothing for clearance beyond it.
    Hinge {
        /// Weight w, >= 0.
        weight: f64,
        /// Desired clearance α_d \[m\], > α_min.
        desired: f64,
        /// Required margin α_min \[m\] (a hard bound, softened only by the L1 slack).
        alpha_min: f64,
    },
}

impl RiskCost {
    /// The range [lower, upper] of α.
    pub fn bounds(&self) -> (f64, f64) {
        match *self {
            Self::Linear {
                alpha_min,
                alpha_max,
                ..
            } => (alpha_min, alpha_max),
            Self::Hinge {
                desired, alpha_min, ..
            } => (alpha_min, desired),
        }
    }

    /// ℓ(α).
    pub fn value(&self, alpha: f64) -> f64 {
        match *self {
            Self::Linear { weight, .. } => -weight * alpha,
            Self::Hinge {
                weight, desired, ..
            } => weight * (desired - alpha).max(0.0).powi(2),
        }
    }

    /// Checks the parameters.
    ///
    /// # Errors
    /// [`PlannerError::InvalidSetting`] naming the bad field.
    pub fn validate(&self) -> Result<(), PlannerError> {
        let (weight, lo, hi, hi_name) = match *self {
            Self::Linear {
                weight,
                alpha_min,
                alpha_max,
            } => (weight, alpha_min, alpha_max, "risk.alpha_max"),
            Self::Hinge {
                weight,
                desired,
                alpha_min,
            } => (weight, alpha_min, desired, "risk.desired"),
        };
        finite_nonneg("risk.weight", weight)?;
        if !lo.is_finite() {
            return Err(bad("risk.alpha_min", lo, "must be finite"));
        }
        if !(hi.is_finite() && hi > lo) {
            return Err(bad(hi_name, hi, "must be finite and > risk.alpha_min"));
        }
        Ok(())
    }
}

/// Settings of the sequential convex program.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ScpSettings {
    /// Most convex subproblems per SCP run (default 15).
    pub max_iterations: usize,
    /// Most convex subproblems per plan, over the first SCP run and its swerve restarts together
    /// (default 15): a deterministic bound on a plan's latency. A restart starts only while this
    /// budget lasts, with what is left of it. Measured on 7 scenarios x 100 seeds against 45
    /// (three full runs): the same collision runs and tracking error within 5%, and a plan's
    /// worst case a third.
    pub max_total_iterations: usize,
    /// Most convex subproblems per swerve restart (default 15); 0 turns the restarts off.
    /// Restarts run only when the first run ends short of the margins.
    pub restart_iterations: usize,
    /// Trust radius of the very first plan (default 1). The radius is dimensionless: a speed or
    /// input may move by radius x its scale per iteration (v: 1 m/s; β: 0.2 rad; e: 1 m/s²);
    /// positions and headings follow through the dynamics, and a step's size is measured over
    /// all of them (x, y: 1 m; θ: 0.2 rad). Later plans start from the previous plan's final
    /// radius.
    pub trust_init: f64,
    /// Smallest trust radius; below it the SCP stops as stalled (default 1e-3).
    pub trust_min: f64,
    /// Largest trust radius (default 8).
    pub trust_max: f64,
    /// Weight ρ of the L1 penalty on the collision-row slacks, per metre (default 1e3). It must
    /// exceed the collision rows' multipliers for the penalty to be exact.
    pub slack_penalty: f64,
    /// Smallest ratio of actual to predicted merit decrease for a step to be accepted (default 0.1).
    pub accept_ratio: f64,
    /// Stop when the predicted decrease, or the actual decrease of an accepted step, is below
    /// tol_decrease x (1 + |merit|) (default 1e-3; measured: 1e-4 costs 50% more iterations for
    /// under 1 cm of tracking).
    pub tol_decrease: f64,
    /// Stop after an accepted step whose scaled size is below this (default 1e-2: 2 mrad of
    /// steering, 1 cm/s² of acceleration).
    pub tol_step: f64,
    /// A margin shortfall up to this counts as feasible \[m\] (default 1e-4).
    pub tol_violation: f64,
    /// Wall-time budget per plan \[ms\] (default 50); checked before each subproblem.
    /// `f64::INFINITY` means no budget.
    pub time_budget_ms: f64,
    /// Add the dynamics' curvature, weighted by the subproblem's multipliers of the dynamics rows
    /// and projected to positive semidefinite, to the subproblem's quadratic cost (default true).
    pub second_order: bool,
    /// Clarabel's interior-point iteration cap per subproblem (default 50). Setting it to 1
    /// makes every subproblem fail, which exercises the fallback.
    pub solver_max_iter: u32,
    /// Clarabel's gap and feasibility tolerances (default 1e-4; measured against 1e-6: 20% fewer
    /// interior-point iterations, 10% fewer subproblems, the same plans to within the SCP's own
    /// stopping tolerance).
    pub solver_tolerance: f64,
    /// Clarabel's iterative refinement of every KKT solve (default false; measured: it is 40% of
    /// a subproblem's instructions, and the plans agree without it within the tolerance).
    pub solver_refinement: bool,
}

impl Default for ScpSettings {
    fn default() -> Self {
        Self {
            max_iterations: 15,
            max_total_iterations: 15,
            restart_iterations: 15,
            trust_init: 1.0,
            trust_min: 1e-3,
            trust_max: 8.0,
            slack_penalty: 1e3,
            accept_ratio: 0.1,
            tol_decrease: 1e-3,
            tol_step: 1e-2,
            tol_violation: 1e-4,
            time_budget_ms: 50.0,
            second_order: true,
            solver_max_iter: 50,
            solver_tolerance: 1e-4,
            solver_refinement: false,
        }
    }
}

impl ScpSettings {
    /// Checks the settings.
    ///
    /// # Errors
    /// [`PlannerError::InvalidSetting`] naming the bad field.
    pub fn validate(&self) -> Result<(), PlannerError> {
        if self.max_iterations == 0 {
            return Err(bad("scp.max_iterations", 0.0, "must be >= 1"));
        }
        if self.max_total_iterations == 0 {
            return Err(bad("scp.max_total_iterations", 0.0, "must be >= 1"));
        }
        finite_pos("scp.trust_min", self.trust_min)?;
        if !(self.trust_max.is_finite() && self.trust_max >= self.trust_min) {
            return Err(bad(
                "scp.trust_max",
                self.trust_max,
                "must be finite and >= scp.trust_min",
            ));
        }
        if !(self.trust_init >= self.trust_min && self.trust_init <= self.trust_max) {
            return Err(bad(
                "scp.trust_init",
                self.trust_init,
                "must be in [scp.trust_min, scp.trust_max]",
            ));
        }
        finite_pos("scp.slack_penalty", self.slack_penalty)?;
        if !(self.accept_ratio > 0.0 && self.accept_ratio < 1.0) {
            return Err(bad(
                "scp.accept_ratio",
                self.accept_ratio,
                "must be in (0, 1)",
            ));
        }
        finite_nonneg("scp.tol_decrease", self.tol_decrease)?;
        finite_nonneg("scp.tol_step", self.tol_step)?;
        finite_nonneg("scp.tol_violation", self.tol_violation)?;
        if self.time_budget_ms.is_nan() || self.time_budget_ms <= 0.0 {
            return Err(bad(
                "scp.time_budget_ms",
                self.time_budget_ms,
                "must be > 0",
            ));
        }
        if self.solver_max_iter == 0 {
            return Err(bad("scp.solver_max_iter", 0.0, "must be >= 1"));
        }
        if !(self.solver_tolerance.is_finite()
            && self.solver_tolerance > 0.0
            && self.solver_tolerance < 1.0)
        {
            return Err(bad(
                "scp.solver_tolerance",
                self.solver_tolerance,
                "must be in (0, 1)",
            ));
        }
        Ok(())
    }
}

/// The look-ahead beyond the horizon: a cost-to-go on the plan's last state towards a
/// look-ahead point, and seeding from manoeuvre roll-outs where the SCP's local model is blind.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LookAheadSettings {
    /// Weight w of the cost-to-go (default 1: a second of delay in turning towards the
    /// look-ahead point costs what a second of standing still does); 0 turns it off.
    pub weight: f64,
    /// For a plan given a reference only: the look-ahead point is r_N continued along the
    /// reference's last segment by this many periods τ (default 8).
    pub extension: usize,
    /// Whether the SCP starts from the best of a set of manoeuvre roll-outs (steering levels x
    /// braking, coasting, accelerating) when they beat the warm start on the merit and the warm
    /// start is at rest (default true). At rest the linearised dynamics give steering no effect,
    /// so no local step finds the turn a robot parked facing away needs.
    pub seed_at_rest: bool,
}

impl Default for LookAheadSettings {
    fn default() -> Self {
        Self {
            weight: 1.0,
            extension: 8,
            seed_at_rest: true,
        }
    }
}

impl LookAheadSettings {
    /// Checks the settings.
    ///
    /// # Errors
    /// [`PlannerError::InvalidSetting`] naming the bad field.
    pub fn validate(&self) -> Result<(), PlannerError> {
        finite_nonneg("look_ahead.weight", self.weight)?;
        if self.extension == 0 {
            return Err(bad("look_ahead.extension", 0.0, "must be >= 1"));
        }
        Ok(())
    }
}

/// Planner configuration: horizon, robot, cost weights, risk cost and SCP settings.
///
/// The cost of (19a) is Σ_i (p_i − r_i)ᵀ Q (p_i − r_i) + Σ_i u_iᵀ R u_i
/// + Σ_i (u_{i+1} − u_i)ᵀ R_d (u_{i+1} − u_i) + Σ_ij ℓ(α_ij), with diagonal Q, R, R_d.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlannerConfig {
    /// Horizon H: the plan's fine steps, of τ each (default 8).
    pub horizon: usize,
    /// Step τ \[s\] (default 0.1), at most [`MAX_DT`].
    pub dt: f64,
    /// Coarse steps after the H fine ones (default 0): the plan has N = H + this many steps
    /// and looks (H + this · [`coarse_stride`](Self::coarse_stride)) τ ahead, at the cost of
    /// N steps, not of that many periods. See [`steps`](Self::steps).
    pub coarse_steps: usize,
    /// Periods per coarse step (default 2), at least 1; a coarse step is at most [`MAX_DT`].
    pub coarse_stride: usize,
    /// Robot dynamics and bounds (default: the paper's robot).
    pub model: BicycleModel,
    /// Robot footprint (default: the paper's 5 m x 2 m rectangle).
    pub shape: RobotShape,
    /// Diagonal of Q, (x, y) (default (1, 1)).
    pub tracking_weight: [f64; 2],
    /// Diagonal of R, (steer, accel) (default (0.1, 0.01)): keeps the last inputs, which no
    /// tracked position depends on, determined.
    pub input_weight: [f64; 2],
    /// Diagonal of R_d, (steer, accel) (default (1, 0.1)).
    pub input_rate_weight: [f64; 2],
    /// R_d used instead of `input_rate_weight` when there is no obstacle (default `None`: the
    /// same). The reference NLP smooths steering only when it has no obstacle.
    pub input_rate_weight_no_obstacle: Option<[f64; 2]>,
    /// Risk cost ℓ(α) and the range of α (default: hinge, w = 10, α_d = 2 m, α_min = 0.5 m;
    /// chosen in closed loop over 7 scenarios x 100 seeds against α_d = 1 m, α_d = 3 m, w = 100
    /// and α_min = 1 m: the fewest runs with a collision (1, against 1-4), then the least
    /// tracking error).
    pub risk: RiskCost,
    /// Screen out the (obstacle, step) pairs that cannot become active within the horizon
    /// (default true): an obstacle box farther from the robot's start than the robot can reach
    /// by that step, plus its half diagonal, the obstacle's radius and α's upper bound, leaves
    /// the optimum unchanged and is dropped from the subproblem. Its clearance is still
    /// reported in [`Plan::clearance`](super::Plan::clearance).
    pub screening: bool,
    /// K: the obstacles whose kept (obstacle, step) pairs get the exact OBCA rows (default 5, as
    /// the tud-amr/mpc_planner crowd MPC; at least 1). With more obstacles kept by the
    /// screening, the K nearest to the warm start's roll-out (smallest clearance over the kept
    /// steps) are exact, and every other kept pair is one linear half-plane on the position,
    /// a conservative inner approximation of the same margin: the exact rows, the costly part
    /// of a subproblem, stop growing with the crowd. With at most K the subproblem is
    /// unchanged. The half-plane stands the robot's half diagonal in for its extent, which
    /// costs the paper's 5 m x 2 m car 1.7 m of clearance sideways: its default keeps the
    /// exact rows for every obstacle of a road scene. A disc robot ([`RobotShape::disc`]) has
    /// no exact rows: for a disc the half-plane is exact at the iterate.
    pub exact_obstacles: usize,
    /// M: the most half-plane rows a subproblem holds per step (default 3, at least 1). At
    /// each linearisation a step's M half-plane pairs with the least clearance at the iterate
    /// get rows, so that a subproblem's size, and with it the cost of an SCP iteration, stops
    /// growing with the crowd. Every kept pair still counts in the true merit that accepts or
    /// rejects a step and in a plan's [`max_violation`](super::Plan::max_violation), so a step
    /// into a pair left out is rejected, and the next linearisation gives that pair a row.
    /// Chosen on a generated crowd (docs/results/crowd-pairs.md): outcomes did not depend on
    /// M from 3 to every pair, and 3 plans fastest.
    pub half_planes_per_step: usize,
    /// SCP settings.
    pub scp: ScpSettings,
    /// The look-ahead beyond H (default: on).
    pub look_ahead: LookAheadSettings,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            horizon: 8,
            dt: 0.1,
            coarse_steps: 0,
            coarse_stride: 2,
            model: BicycleModel::default(),
            shape: RobotShape::default(),
            tracking_weight: [1.0, 1.0],
            input_weight: [0.1, 0.01],
            input_rate_weight: [1.0, 0.1],
            input_rate_weight_no_obstacle: None,
            risk: RiskCost::Hinge {
                weight: 10.0,
                desired: 2.0,
                alpha_min: 0.5,
            },
            screening: true,
            exact_obstacles: 5,
            half_planes_per_step: 3,
            scp: ScpSettings::default(),
            look_ahead: LookAheadSettings::default(),
        }
    }
}

impl PlannerConfig {
    /// Exactly the reference code's NLP (as in the Python peer): cost Σ ||p_i − r_i||² − 10 Σ α
    /// with α ∈ [2, 10] and no input cost when there are obstacles; with none, the tracking NLP
    /// Σ ||p_i − r_i||² + 20 Σ (β_{i+1} − β_i)².
    ///
    /// One difference in parametrisation: the peer's steering input is t = tan β with
    /// |t| <= tan 0.6 and smooths t; here the input is β itself with |β| <= 0.6, and β is smoothed.
    pub fn reference() -> Self {
        Self {
            tracking_weight: [1.0, 1.0],
            input_weight: [0.0, 0.0],
            input_rate_weight: [0.0, 0.0],
            input_rate_weight_no_obstacle: Some([20.0, 0.0]),
            risk: RiskCost::Linear {
                weight: 10.0,
                alpha_min: 2.0,
                alpha_max: 10.0,
            },
            ..Self::default()
        }
    }

    /// A pedestrian-scale robot among people: a 0.6 m x 0.5 m rectangle that turns tightly
    /// (wheelbase 0.3 m, steering up to 1 rad: a 0.19 m turning radius, close to a
    /// differential drive's turn on the spot), drives forward only, v ∈ [0, 1.5] m/s,
    /// e ∈ [−2, 1] m/s², and a hinge risk cost that wants 0.5 m of clearance (personal
    /// space) beyond a person's disc and box, with at least 0.1 m, and one exact obstacle
    /// ([`exact_obstacles`](Self::exact_obstacles) = 1: the half diagonal is within 0.14 m of
    /// this robot's extent, and on a dense generated crowd more exact obstacles reached fewer
    /// goals at more than twice the planner's p99; `docs/results/crowd-pairs.md`). It looks 3 s
    /// ahead: 8 steps of 0.1 s, then 11 coarse steps of 0.2 s
    /// ([`coarse_steps`](Self::coarse_steps)), because within 0.8 s a robot among walkers
    /// cannot see that it stands where they will walk, nor get out in time (chosen on
    /// CrowdNav's circle crossing: `docs/results/look-ahead.md`). The rest is
    /// [`PlannerConfig::default`].
    ///
    /// ```
    /// use leapo_core::planner::{PlannerConfig, PlannerError};
    ///
    /// let robot = PlannerConfig::pedestrian();
    /// assert!(robot.validate().is_ok());
    /// assert_eq!(robot.model.v_max, 1.5);
    /// // A bad field is named by its path.
    /// let bad = PlannerConfig { dt: -0.1, ..robot };
    /// let Err(PlannerError::InvalidSetting(e)) = bad.validate() else { panic!() };
    /// assert_eq!(e.field, "dt");
    /// ```
    pub fn pedestrian() -> Self {
        Self {
            model: BicycleModel {
                wheelbase: 0.3,
                steer_max: 1.0,
                accel_min: -2.0,
                accel_max: 1.0,
                v_min: 0.0,
                v_max: 1.5,
            },
            shape: RobotShape {
                half_length: 0.3,
                half_width: 0.25,
                disc: false,
            },
            risk: RiskCost::Hinge {
                weight: 10.0,
                desired: 0.5,
                alpha_min: 0.1,
            },
            exact_obstacles: 1,
            coarse_steps: 11,
            coarse_stride: 2,
            ..Self::default()
        }
    }

    /// R_d for a problem with `n_obstacles` obstacles.
    pub fn rate_weight(&self, n_obstacles: usize) -> [f64; 2] {
        match (n_obstacles, self.input_rate_weight_no_obstacle) {
            (0, Some(w)) => w,
            _ => self.input_rate_weight,
        }
    }

    /// Checks every field.
    ///
    /// # Errors
    /// [`PlannerError::InvalidSetting`] naming the first bad field, (`model.*` and `shape.*` for the robot's).
    pub fn validate(&self) -> Result<(), PlannerError> {
        if self.horizon == 0 {
            return Err(bad("horizon", 0.0, "must be >= 1"));
        }
        finite_pos("dt", self.dt)?;
        if self.dt > MAX_DT {
            return Err(bad("dt", self.dt, &format!("must be at most {MAX_DT} s")));
        }
        self.validate_coarse_steps()?;
        self.model
            .validate()
            .map_err(|RobotError::InvalidSetting(s)| s.within("model"))?;
        self.shape
            .validate()
            .map_err(|RobotError::InvalidSetting(s)| s.within("shape"))?;
        let weights = [
            ("tracking_weight", self.tracking_weight),
            ("input_weight", self.input_weight),
            ("input_rate_weight", self.input_rate_weight),
            (
                "input_rate_weight_no_obstacle",
                self.input_rate_weight_no_obstacle.unwrap_or([0.0; 2]),
            ),
        ];
        for (field, w) in weights {
            for x in w {
                finite_nonneg(field, x)?;
            }
        }
        if self.exact_obstacles == 0 {
            return Err(bad("exact_obstacles", 0.0, "must be >= 1"));
        }
        if self.half_planes_per_step == 0 {
            return Err(bad("half_planes_per_step", 0.0, "must be >= 1"));
        }
        self.risk.validate()?;
        self.look_ahead.validate()?;
        self.scp.validate()
    }
}

pub(super) fn bad(field: &str, value: f64, reason: &str) -> PlannerError {
    InvalidSetting::new(field, value, reason).into()
}

/// The longest step accepted \[s\]: far beyond any control period, and short enough that a
/// horizon's states at the model's speed bounds stay finite (a step of 1e300 s overflowed them).
pub const MAX_DT: f64 = 10.0;

fn finite_pos(field: &'static str, x: f64) -> Result<(), PlannerError> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(bad(field, x, "must be finite and > 0"))
    }
}

fn finite_nonneg(field: &'static str, x: f64) -> Result<(), PlannerError> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(bad(field, x, "must be finite and >= 0"))
    }
}
