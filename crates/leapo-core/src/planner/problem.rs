//! One planning call's data, and iterates: input sequences rolled out with the true Euler
//! dynamics and completed with the duals and margins the geometry allows.

use nalgebra::{Rotation2, Vector2, Vector4};

use super::PlannerConfig;
use super::cost_to_go::CostToGo;
use super::exact_choice::split_pairs;
use super::geometry::separation;
use super::half_plane::HalfPlane;
use super::layout::Layout;
use super::screening::{PairIndex, active_pairs};
use crate::chance::InflatedObstacle;
use crate::robot::{RobotInput, RobotState};

/// The data of one planning call.
pub(crate) struct Problem<'a> {
    pub cfg: &'a PlannerConfig,
    pub layout: Layout,
    pub state0: RobotState,
    pub reference: &'a [Vector2<f64>],
    pub obstacles: &'a [InflatedObstacle],
    /// The exact (obstacle, step) pairs of the subproblem, in subproblem order.
    pub pairs: Vec<PairIndex>,
    /// The half-plane pairs, obstacle-major: all of them count in the merit, and each
    /// linearisation gives rows to those of an iterate's [`slots`](Iterate::slots).
    pub half_planes: Vec<PairIndex>,
    /// The step of each half-plane slot of the subproblem, ascending: step i has
    /// min(M, its half-plane pairs) slots
    /// ([`half_planes_per_step`](PlannerConfig::half_planes_per_step)).
    pub slot_steps: Vec<usize>,
    /// Per step i (index i; 0 is empty), the indices into `half_planes` of its pairs.
    half_planes_by_step: Vec<Vec<usize>>,
    /// Speed bounds of s_1..s_H. They are the model's, widened only when the current speed is
    /// outside them, to what full braking (or full acceleration) reaches by each step, so that
    /// every subproblem stays feasible.
    pub v_bounds: Vec<(f64, f64)>,
    /// The value of s_H beyond the horizon, when there is one.
    pub cost_to_go: Option<CostToGo>,
}

/// Duals and margin of one (obstacle, step) pair at an iterate (a half-plane pair's duals are 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PairState {
    pub lam: [f64; 4],
    pub mu: [f64; 4],
    pub alpha: f64,
    /// Margin shortfall below α's lower bound (the slack σ the iterate needs) \[m\].
    pub violation: f64,
    /// Signed distance to the rounded box \[m\]: exact, or a half-plane's (a lower bound).
    pub clearance: f64,
    /// Separating direction w = Eᵀμ, or a half-plane's normal.
    pub normal: Vector2<f64>,
}

/// An iterate: inputs, their Euler roll-out, and its pair states (the exact pairs', then the
/// half-plane pairs').
#[derive(Debug, Clone)]
pub(crate) struct Iterate {
    pub states: Vec<RobotState>,
    pub inputs: Vec<RobotInput>,
    pub pairs: Vec<PairState>,
    /// The half-plane pair (an index into [`Problem::half_planes`]) of each slot: per step,
    /// those with the least clearance at this iterate, least first (ties by index).
    pub slots: Vec<usize>,
    /// NLP objective without the slack penalty.
    pub cost: f64,
    pub max_violation: f64,
    /// cost + ρ Σ violation: the true merit used to accept steps.
    pub merit: f64,
}

fn split(w: Vector2<f64>) -> [f64; 4] {
    [w.x.max(0.0), (-w.x).max(0.0), w.y.max(0.0), (-w.y).max(0.0)]
}

impl<'a> Problem<'a> {
    /// The problem from `state0` along `reference`, its end valued towards `look_ahead` (or,
    /// without one, towards the reference continued beyond r_H); `warm` (u_0..u_{H−1}, the
    /// SCP's start) chooses the exact pairs.
    pub fn new(
        cfg: &'a PlannerConfig,
        state0: RobotState,
        reference: &'a [Vector2<f64>],
        look_ahead: Option<Vector2<f64>>,
        obstacles: &'a [InflatedObstacle],
        warm: &[RobotInput],
    ) -> Self {
        let m = &cfg.model;
        let v_bounds = (1..=cfg.steps())
            .map(|i| {
                let t = cfg.period_of(i) as f64 * cfg.dt;
                (
                    m.v_min.min(state0.v + t * m.accel_max),
                    m.v_max.max(state0.v + t * m.accel_min),
                )
            })
            .collect();
        let cost_to_go = look_ahead
            .or_else(|| {
                // `extension` counts periods; the last segment spans τ_N.
                let extension = cfg.look_ahead.extension as f64 / cfg.step_weight(cfg.steps());
                CostToGo::point_beyond(reference, &state0, extension)
            })
            .and_then(|point| CostToGo::new(cfg, &state0, reference, point));
        let mut problem = Self {
            cfg,
            layout: Layout {
                h: cfg.steps(),
                pairs: 0,
                half_planes: 0,
            },
            state0,
            reference,
            obstacles,
            pairs: Vec::new(),
            half_planes: Vec::new(),
            slot_steps: Vec::new(),
            half_planes_by_step: Vec::new(),
            v_bounds,
            cost_to_go,
        };
        let mut inputs = warm.to_vec();
        problem.project_inputs(&mut inputs);
        let states = problem.rollout_states(&inputs);
        let kept = active_pairs(cfg, &state0, obstacles);
        let (pairs, half_planes) = split_pairs(cfg, &states, obstacles, kept);
        let mut by_step = vec![Vec::new(); cfg.steps() + 1];
        for (q, p) in half_planes.iter().enumerate() {
            by_step[p.step].push(q);
        }
        problem.slot_steps = by_step
            .iter()
            .enumerate()
            .flat_map(|(step, pairs)| {
                std::iter::repeat_n(step, pairs.len().min(cfg.half_planes_per_step))
            })
            .collect();
        problem.half_planes_by_step = by_step;
        problem.layout.pairs = pairs.len();
        problem.layout.half_planes = problem.slot_steps.len();
        problem.pairs = pairs;
        problem.half_planes = half_planes;
        problem
    }

    /// Clamps the inputs to their bounds, and the accelerations so that the speed stays within
    /// `v_bounds` (always possible because the bounds widen at the braking rate).
    pub fn project_inputs(&self, inputs: &mut [RobotInput]) {
        let m = &self.cfg.model;
        let mut v = self.state0.v;
        for (i, (u, &(lo, hi))) in inputs.iter_mut().zip(&self.v_bounds).enumerate() {
            let dt = self.cfg.dt_into(i + 1);
            *u = m.clamp_input(u);
            let a_lo = m.accel_min.max((lo - v) / dt);
            let a_hi = m.accel_max.min((hi - v) / dt);
            u.accel = u.accel.max(a_lo).min(a_hi.max(a_lo));
            v += dt * u.accel;
        }
    }

    /// Euler roll-out of `inputs` from the current state.
    pub fn rollout_states(&self, inputs: &[RobotInput]) -> Vec<RobotState> {
        let mut s = self.state0;
        inputs
            .iter()
            .enumerate()
            .map(|(i, u)| {
                s = self.cfg.model.step_euler(&s, u, self.cfg.dt_into(i + 1));
                s
            })
            .collect()
    }

    /// The iterate of `inputs` (projected first): roll-out, then for every pair the exact
    /// separating direction as μ, λ in closed form from μ and θ, and α as large as the geometry
    /// allows within its bounds. Only the collision inequality can then be violated. A
    /// half-plane pair's margin is its half-plane's value at the iterate.
    pub fn iterate(&self, mut inputs: Vec<RobotInput>) -> Iterate {
        self.project_inputs(&mut inputs);
        let states = self.rollout_states(&inputs);
        let (lo, hi) = self.cfg.risk.bounds();
        let mut pairs = Vec::with_capacity(self.layout.n_pairs() + self.layout.half_planes);
        for pair in &self.pairs {
            let obs = &self.obstacles[pair.obstacle];
            let k = pair.step - 1;
            let s = &states[k];
            let sep = separation(&self.cfg.shape, s, &obs.centers[k], &obs.half_widths[k]);
            let g = sep.distance - obs.radius;
            let m = -(Rotation2::new(s.theta).inverse() * sep.normal);
            pairs.push(PairState {
                lam: split(m),
                mu: split(sep.normal),
                alpha: g.clamp(lo, hi),
                violation: (lo - g).max(0.0),
                clearance: g,
                normal: sep.normal,
            });
        }
        for pair in &self.half_planes {
            let hp = self.half_plane(pair, &states);
            let g = hp.value(states[pair.step - 1].position());
            pairs.push(PairState {
                lam: [0.0; 4],
                mu: [0.0; 4],
                alpha: g.clamp(lo, hi),
                violation: (lo - g).max(0.0),
                clearance: g,
                normal: hp.normal,
            });
        }
        let cost = self.cost(&states, &inputs, &pairs);
        let max_violation = pairs.iter().fold(0.0_f64, |a, p| a.max(p.violation));
        let total: f64 = pairs.iter().map(|p| p.violation).sum();
        let slots = self.slots(&pairs[self.pairs.len()..]);
        Iterate {
            merit: cost + self.cfg.scp.slack_penalty * total,
            states,
            inputs,
            pairs,
            slots,
            cost,
            max_violation,
        }
    }

    /// The slots' half-plane pairs at an iterate whose half-plane pair states are `states`:
    /// per step, the least clearance first, as many as the step has slots.
    fn slots(&self, states: &[PairState]) -> Vec<usize> {
        let m = self.cfg.half_planes_per_step;
        let mut slots = Vec::with_capacity(self.slot_steps.len());
        let mut pairs = Vec::new();
        for step_pairs in &self.half_planes_by_step {
            pairs.clone_from(step_pairs);
            pairs.sort_by(|&a, &b| {
                states[a]
                    .clearance
                    .total_cmp(&states[b].clearance)
                    .then(a.cmp(&b))
            });
            slots.extend(pairs.iter().take(m));
        }
        slots
    }

    /// The half-plane of pair `pair` around the iterate's `states`.
    pub fn half_plane(&self, pair: &PairIndex, states: &[RobotState]) -> HalfPlane {
        let obs = &self.obstacles[pair.obstacle];
        let k = pair.step - 1;
        HalfPlane::new(
            &self.cfg.shape,
            states[k].position(),
            obs.centers[k],
            obs.half_widths[k],
            obs.radius,
        )
    }

    /// The NLP objective (19a), plus the cost-to-go of s_H, without the slack penalty.
    pub fn cost(&self, states: &[RobotState], inputs: &[RobotInput], pairs: &[PairState]) -> f64 {
        let cfg = self.cfg;
        let q = cfg.tracking_weight;
        let r = cfg.input_weight;
        let rd = cfg.rate_weight(self.obstacles.len());
        // Weighted as in the subproblem's cost (see `assembly::cost`).
        let w = |i: usize| cfg.step_weight(i);
        let mut c = 0.0;
        for (i, (s, p)) in states.iter().zip(self.reference).enumerate() {
            c += w(i + 1) * (q[0] * (s.x - p.x).powi(2) + q[1] * (s.y - p.y).powi(2));
        }
        for (i, u) in inputs.iter().enumerate() {
            c += w(i + 1) * (r[0] * u.steer.powi(2) + r[1] * u.accel.powi(2));
        }
        for (i, pair) in inputs.windows(2).enumerate() {
            let rate = cfg.change_weight(i + 1);
            c += rate
                * (rd[0] * (pair[1].steer - pair[0].steer).powi(2)
                    + rd[1] * (pair[1].accel - pair[0].accel).powi(2));
        }
        let beyond = match (&self.cost_to_go, states.last()) {
            (Some(c2g), Some(end)) => c2g.value(end),
            _ => 0.0,
        };
        let steps = self.pairs.iter().chain(&self.half_planes).map(|p| p.step);
        let risk: f64 = pairs
            .iter()
            .zip(steps)
            .map(|(p, step)| w(step) * cfg.risk.value(p.alpha))
            .sum();
        c + beyond + risk
    }

    /// The iterate as a subproblem vector, with σ = its violation (so it is feasible there).
    pub fn to_vector(&self, it: &Iterate) -> Vec<f64> {
        let l = self.layout;
        let mut x = vec![0.0; l.n_vars()];
        for (k, s) in it.states.iter().enumerate() {
            for (c, v) in s.to_vector().iter().enumerate() {
                x[l.s(k + 1, c)] = *v;
            }
        }
        for (k, u) in it.inputs.iter().enumerate() {
            x[l.u(k, 0)] = u.steer;
            x[l.u(k, 1)] = u.accel;
        }
        let (exact, half_planes) = it.pairs.split_at(l.n_pairs());
        for (p, ps) in exact.iter().enumerate() {
            for c in 0..4 {
                x[l.lam(p, c)] = ps.lam[c];
                x[l.mu(p, c)] = ps.mu[c];
            }
            x[l.alpha(p)] = ps.alpha;
            x[l.sigma(p)] = ps.violation;
        }
        for (q, &h) in it.slots.iter().enumerate() {
            x[l.half_plane_alpha(q)] = half_planes[h].alpha;
            x[l.half_plane_sigma(q)] = half_planes[h].violation;
        }
        x
    }

    /// Inputs of a subproblem solution vector.
    pub fn inputs_of(&self, x: &[f64]) -> Vec<RobotInput> {
        let l = self.layout;
        (0..l.h)
            .map(|i| RobotInput::new(x[l.u(i, 0)], x[l.u(i, 1)]))
            .collect()
    }

    /// The braking plan: steering 0, the largest deceleration towards standstill.
    pub fn braking_inputs(&self) -> Vec<RobotInput> {
        let m = &self.cfg.model;
        let mut v = self.state0.v;
        (1..=self.layout.h)
            .map(|i| {
                let dt = self.cfg.dt_into(i);
                let a = (-v / dt).clamp(m.accel_min, m.accel_max);
                v += dt * a;
                RobotInput::new(0.0, a)
            })
            .collect()
    }

    /// A hard swerve to the left (`side` = 1) or right (−1) while braking: a restart point.
    pub fn swerve_inputs(&self, side: f64) -> Vec<RobotInput> {
        let m = &self.cfg.model;
        let mut inputs = vec![RobotInput::new(side * m.steer_max, m.accel_min); self.layout.h];
        self.project_inputs(&mut inputs);
        inputs
    }

    /// Exact clearances of the iterate's states per obstacle, per step (screened pairs too).
    pub fn clearances(&self, it: &Iterate) -> Vec<Vec<f64>> {
        self.obstacles
            .iter()
            .map(|o| {
                it.states
                    .iter()
                    .zip(o.centers.iter().zip(&o.half_widths))
                    .map(|(s, (c, hw))| separation(&self.cfg.shape, s, c, hw).distance - o.radius)
                    .collect()
            })
            .collect()
    }
}

/// Per-step values of a plan made `periods` ago, on the plan's grid now: each step takes the
/// value of the old step under way when it starts, the last repeated beyond the old plan.
pub(crate) fn shift<T: Copy>(cfg: &PlannerConfig, v: &[T], periods: usize) -> Vec<T> {
    let Some(&last) = v.last() else {
        return Vec::new();
    };
    let mut old = 0;
    (0..v.len())
        .map(|i| {
            let start = cfg.period_of(i).saturating_add(periods);
            while old < v.len() && cfg.period_of(old + 1) <= start {
                old += 1;
            }
            v.get(old).copied().unwrap_or(last)
        })
        .collect()
}

/// Multipliers of the dynamics rows, per step.
pub(crate) type DynDuals = Vec<Vector4<f64>>;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::RobotShape;

    #[test]
    fn a_subproblem_holds_each_steps_m_nearest_half_planes() {
        let cfg = PlannerConfig {
            shape: RobotShape::disc(0.3),
            half_planes_per_step: 2,
            coarse_steps: 0,
            ..PlannerConfig::pedestrian()
        };
        let h = cfg.steps();
        // Five people standing beside the path, 0.8-1.6 m off it; the robot coasts past them.
        // Screening keeps the nearer ones, more of them at the later steps.
        let people: Vec<_> = [1.6, 0.8, 1.2, 1.4, 1.0]
            .iter()
            .map(|&y| InflatedObstacle {
                centers: vec![Vector2::new(0.5, y); h],
                half_widths: vec![Vector2::repeat(0.1); h],
                radius: 0.3,
            })
            .collect();
        let s0 = RobotState::new(0.0, 0.0, 0.0, 1.0);
        let reference: Vec<_> = cfg.step_times().map(|t| Vector2::new(t, 0.0)).collect();
        let warm = vec![RobotInput::default(); h];
        let problem = Problem::new(&cfg, s0, &reference, None, &people, &warm);
        let it = problem.iterate(warm);
        let mut slotted = 0;
        for step in 1..=h {
            // The step's kept people, nearest (least y) first.
            let mut kept: Vec<usize> = problem
                .half_planes
                .iter()
                .filter(|p| p.step == step)
                .map(|p| p.obstacle)
                .collect();
            kept.sort_by(|&a, &b| people[a].centers[0].y.total_cmp(&people[b].centers[0].y));
            kept.truncate(2);
            let chosen: Vec<usize> = it
                .slots
                .iter()
                .map(|&q| problem.half_planes[q])
                .filter(|p| p.step == step)
                .map(|p| p.obstacle)
                .collect();
            assert_eq!(chosen, kept, "step {step}");
            slotted += kept.len();
        }
        assert_eq!(problem.layout.half_planes, slotted);
        assert_eq!(problem.slot_steps.len(), slotted);
        // M binds: some step keeps more people than it has rows for.
        let kept_at = |step| {
            problem
                .half_planes
                .iter()
                .filter(|p| p.step == step)
                .count()
        };
        assert!((1..=h).any(|step| kept_at(step) > 2));
        // The merit counts every pair, slotted or not.
        assert_eq!(it.pairs.len(), problem.half_planes.len());
    }
}
