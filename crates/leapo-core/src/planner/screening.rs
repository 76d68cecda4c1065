//! Screening of (obstacle, step) pairs that cannot become active within the horizon.
//!
//! At step i the robot's centre is within the distance D_i = Σ_{k<i} τ |v|_k,max of its start,
//! where |v|_k,max is the largest speed reachable after k steps of full acceleration from |v_0|
//! (capped at the largest speed bound, or |v_0| when it is beyond). Every point of the robot is
//! then within D_i + ρ of the start, ρ being the footprint's bounding radius (a rectangle's half
//! diagonal). If the obstacle's box at step i is farther than D_i + ρ + c_r + α_max from the start
//! (α_max: α's upper bound), every plan keeps a clearance above α_max from it: the pair's margin
//! sits at its upper bound whatever the plan, its risk cost is a constant and its collision row
//! cannot bind. Dropping it leaves the subproblem's optimum unchanged (for the hinge risk cost the
//! constant is 0; for the linear one it shifts the objective only), and shrinks it: among
//! pedestrians, most pairs of a crowd are screened.

use nalgebra::Vector2;

use super::PlannerConfig;
use crate::chance::InflatedObstacle;
use crate::robot::RobotState;

/// One (obstacle, step) pair of the subproblem: obstacle index j, step i in 1..=H.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct PairIndex {
    pub obstacle: usize,
    pub step: usize,
}

/// Distance from `point` to the box [center − half, center + half] (0 inside).
fn point_box_distance(point: Vector2<f64>, center: Vector2<f64>, half: Vector2<f64>) -> f64 {
    let d = (point - center).abs() - half;
    d.map(|v| v.max(0.0)).norm()
}

/// The largest distance D_i the robot's centre can move in i steps, for i = 1..=H.
pub(crate) fn reach(cfg: &PlannerConfig, state0: &RobotState) -> Vec<f64> {
    let m = &cfg.model;
    let speed0 = state0.v.abs();
    let cap = m.v_max.abs().max(m.v_min.abs()).max(speed0);
    let accel = m.accel_max.max(-m.accel_min);
    let mut travelled = 0.0;
    // Euler moves at the speed a step starts with.
    (1..=cfg.steps())
        .map(|i| {
            let t = cfg.period_of(i - 1) as f64 * cfg.dt;
            travelled += cfg.dt_into(i) * (speed0 + t * accel).min(cap);
            travelled
        })
        .collect()
}

/// The pairs the subproblem keeps, obstacle-major, steps ascending: all of them when
/// `cfg.screening` is off, else those that can become active (see the module's rule).
pub(crate) fn active_pairs(
    cfg: &PlannerConfig,
    state0: &RobotState,
    obstacles: &[InflatedObstacle],
) -> Vec<PairIndex> {
    let h = cfg.steps();
    let all = (0..obstacles.len())
        .flat_map(|obstacle| (1..=h).map(move |step| PairIndex { obstacle, step }));
    if !cfg.screening {
        return all.collect();
    }
    let reach = reach(cfg, state0);
    let extent = cfg.shape.bounding_radius();
    let (_, alpha_max) = cfg.risk.bounds();
    let start = state0.position();
    all.filter(|p| {
        let o = &obstacles[p.obstacle];
        let k = p.step - 1;
        let distance = point_box_distance(start, o.centers[k], o.half_widths[k]);
        distance <= reach[k] + extent + o.radius + alpha_max
    })
    .collect()
}
