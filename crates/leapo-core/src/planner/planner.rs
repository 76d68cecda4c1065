use std::fmt;
use std::time::Instant;

use nalgebra::Vector2;

use super::problem::{DynDuals, Problem, shift};
use super::scp::{self, ScpEnd};
use super::subproblem::Subproblem;
use super::{FallbackKind, FallbackReason, Plan, PlannerConfig, PlannerError, ScpStatus};
use crate::chance::InflatedObstacle;
use crate::robot::{RobotInput, RobotState};

/// Whether SCP outcome `a` is less bad than `b`: less total margin shortfall (beyond `tol`), then
/// lower merit. A failed run is never less bad.
fn less_bad(a: &ScpEnd, b: &ScpEnd, tol: f64) -> bool {
    match (a, b) {
        (ScpEnd::Iterate { iterate: x, .. }, ScpEnd::Iterate { iterate: y, .. }) => {
            let vx: f64 = x.pairs.iter().map(|p| p.violation).sum();
            let vy: f64 = y.pairs.iter().map(|p| p.violation).sum();
            vx < vy - tol || (vx <= vy + tol && x.merit < y.merit)
        }
        (ScpEnd::Iterate { .. }, ScpEnd::Failed(_)) => true,
        _ => false,
    }
}

/// What the next call starts from: the last returned plan's inputs and dynamics multipliers.
#[derive(Debug, Clone)]
struct WarmStart {
    inputs: Vec<RobotInput>,
    dyn_duals: DynDuals,
}

/// The LEAP-O trajectory planner: one sequential convex program per control period.
///
/// It keeps, between calls, one Clarabel instance per obstacle count (built on first use, then
/// updated in place), the last plan for warm starting and for the fallback, and the trust radius.
pub struct Planner {
    config: PlannerConfig,
    solvers: Vec<Option<Subproblem>>,
    warm: Option<WarmStart>,
    radius: f64,
}

impl fmt::Debug for Planner {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Planner")
            .field("config", &self.config)
            .field("warm_start", &self.warm.is_some())
            .field("radius", &self.radius)
            .finish_non_exhaustive()
    }
}

impl Planner {
    /// A planner with `config`.
    ///
    /// # Errors
    /// [`PlannerError::InvalidSetting`] naming the bad field.
    pub fn new(config: PlannerConfig) -> Result<Self, PlannerError> {
        config.validate()?;
        Ok(Self {
            radius: config.scp.trust_init,
            config,
            solvers: Vec::new(),
            warm: None,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// Forgets the warm start (previous plan, multipliers, trust radius); the solver instances
    /// are kept.
    pub fn reset(&mut self) {
        self.warm = None;
        self.radius = self.config.scp.trust_init;
    }

    fn check_input(
        &self,
        state: &RobotState,
        reference: &[Vector2<f64>],
        obstacles: &[InflatedObstacle],
    ) -> Result<(), PlannerError> {
        let h = self.config.horizon;
        if !state.is_finite() {
            return Err(PlannerError::NonFiniteState { state: *state });
        }
        if reference.len() != h {
            return Err(PlannerError::ReferenceLength {
                expected: h,
                got: reference.len(),
            });
        }
        if let Some(k) = reference
            .iter()
            .position(|r| !r.iter().all(|v| v.is_finite()))
        {
            return Err(PlannerError::NonFiniteReference { step: k + 1 });
        }
        for (j, o) in obstacles.iter().enumerate() {
            if o.centers.len() != h || o.half_widths.len() != h {
                return Err(PlannerError::ObstacleHorizon {
                    obstacle: j,
                    expected: h,
                    centers: o.centers.len(),
                    half_widths: o.half_widths.len(),
                });
            }
            if !(o.radius.is_finite() && o.radius >= 0.0) {
                return Err(PlannerError::InvalidObstacle {
                    obstacle: j,
                    step: 0,
                    reason: "radius must be finite and >= 0",
                });
            }
            for k in 0..h {
                if !o.centers[k].iter().all(|v| v.is_finite()) {
                    return Err(PlannerError::InvalidObstacle {
                        obstacle: j,
                        step: k + 1,
                        reason: "centre is not finite",
                    });
                }
                if !o.half_widths[k].iter().all(|v| v.is_finite() && *v >= 0.0) {
                    return Err(PlannerError::InvalidObstacle {
                        obstacle: j,
                        step: k + 1,
                        reason: "half widths must be finite and >= 0",
                    });
                }
            }
        }
        Ok(())
    }

    /// Plans from `state` along `reference` (r_1..r_H) around `obstacles` (each with H steps).
    ///
    /// Always returns a plan whose states are an exact Euler roll-out of its inputs from `state`
    /// and whose inputs and speeds are within bounds (speeds outside the model's bounds at the
    /// start are brought back at the largest rate). Its status says whether it is the
    /// optimiser's plan, whether it meets the collision constraints, or whether it is a fallback
    /// (the previous plan shifted one step, or braking).
    ///
    /// # Errors
    /// Only for bad input: [`PlannerError::NonFiniteState`], [`PlannerError::ReferenceLength`],
    /// [`PlannerError::NonFiniteReference`], [`PlannerError::ObstacleHorizon`],
    /// [`PlannerError::InvalidObstacle`]. Solver trouble is a status, never an error.
    pub fn plan(
        &mut self,
        state: &RobotState,
        reference: &[Vector2<f64>],
        obstacles: &[InflatedObstacle],
    ) -> Result<Plan, PlannerError> {
        self.plan_after(1, state, reference, obstacles)
    }

    /// As [`plan`](Self::plan), `periods` control periods after the last plan: the warm start
    /// (and the shifted-previous fallback) is the last plan shifted by that many steps, its last
    /// input repeated (0 replans the same period; [`plan`](Self::plan) is `plan_after(1, ..)`).
    ///
    /// # Errors
    /// As [`plan`](Self::plan).
    pub fn plan_after(
        &mut self,
        periods: usize,
        state: &RobotState,
        reference: &[Vector2<f64>],
        obstacles: &[InflatedObstacle],
    ) -> Result<Plan, PlannerError> {
        let t0 = Instant::now();
        self.check_input(state, reference, obstacles)?;
        let cfg = self.config;
        let h = cfg.horizon;
        let problem = Problem::new(&cfg, *state, reference, obstacles);
        let (start_inputs, duals) = match &self.warm {
            Some(w) => (shift(&w.inputs, periods), shift(&w.dyn_duals, periods)),
            None => (vec![RobotInput::default(); h], vec![Default::default(); h]),
        };
        let start = problem.iterate(start_inputs);
        let n = obstacles.len();
        if self.solvers.len() <= n {
            self.solvers.resize_with(n + 1, || None);
        }
        let total = cfg.scp.max_total_iterations;
        let mut run = scp::run(
            &problem,
            start.clone(),
            duals,
            self.radius,
            cfg.scp.max_iterations.min(total),
            &mut self.solvers[n],
            t0,
        );
        self.radius = run.radius;
        let mut iterations = run.iterations;
        // The SCP is local: heading straight at an obstacle, the clearance has no lateral
        // gradient and it only brakes. When it ends infeasible, restart it from hard swerves to
        // either side and keep the least violating result.
        if let ScpEnd::Iterate { iterate, .. } = &run.end
            && iterate.max_violation > cfg.scp.tol_violation
        {
            for side in [1.0, -1.0] {
                let left = total - iterations;
                if left == 0 {
                    break;
                }
                let alt = problem.iterate(problem.swerve_inputs(side));
                let restart = scp::run(
                    &problem,
                    alt,
                    vec![Default::default(); h],
                    self.radius.max(cfg.scp.trust_init),
                    cfg.scp.restart_iterations.min(left),
                    &mut self.solvers[n],
                    t0,
                );
                iterations += restart.iterations;
                if less_bad(&restart.end, &run.end, cfg.scp.tol_violation) {
                    run = restart;
                }
            }
        }
        let (iterate, status, dyn_duals) = match run.end {
            ScpEnd::Iterate {
                iterate,
                status,
                dyn_duals,
            } => {
                if iterate.max_violation <= cfg.scp.tol_violation {
                    (iterate, status, dyn_duals)
                } else {
                    // Infeasible: the SCP is local, so check that braking does not violate the
                    // margins less, and take whichever is less bad for safety.
                    let brake = problem.iterate(problem.braking_inputs());
                    let total = |it: &super::problem::Iterate| -> f64 {
                        it.pairs.iter().map(|p| p.violation).sum()
                    };
                    if total(&brake) < total(&iterate) - cfg.scp.tol_violation {
                        let reason = FallbackReason::Infeasible {
                            max_violation: iterate.max_violation,
                        };
                        let kind = FallbackKind::Braking;
                        (brake, ScpStatus::Fallback { reason, kind }, dyn_duals)
                    } else {
                        let max_violation = iterate.max_violation;
                        (iterate, ScpStatus::Infeasible { max_violation }, dyn_duals)
                    }
                }
            }
            ScpEnd::Failed(reason) => {
                let (iterate, kind) = if self.warm.is_some() {
                    (start, FallbackKind::ShiftedPrevious)
                } else {
                    (
                        problem.iterate(problem.braking_inputs()),
                        FallbackKind::Braking,
                    )
                };
                (
                    iterate,
                    ScpStatus::Fallback { reason, kind },
                    vec![Default::default(); h],
                )
            }
        };
        let clearance = problem.clearances(&iterate);
        self.warm = Some(WarmStart {
            inputs: iterate.inputs.clone(),
            dyn_duals,
        });
        Ok(Plan {
            states: iterate.states,
            inputs: iterate.inputs,
            status,
            iterations,
            solve_time: t0.elapsed(),
            clearance,
            cost: iterate.cost,
            max_violation: iterate.max_violation,
        })
    }
}
