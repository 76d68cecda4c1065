//! Between the plan's grid (H fine steps, then coarse ones; see
//! [`PlannerConfig::step_times`](crate::planner::PlannerConfig::step_times)) and the control
//! period's: predictions and the recovery search are per period, the planner per step.

use nalgebra::Vector2;

use super::CoarseBoxes;
use crate::chance::InflatedObstacle;
use crate::planner::PlannerConfig;
use crate::robot::RobotInput;

/// Holds the half widths of `per_period` beyond period H at those of period H, when `coarse`
/// says so: the plan and the recovery search see the same boxes.
pub(crate) fn hold_beyond_horizon(
    cfg: &PlannerConfig,
    coarse: CoarseBoxes,
    per_period: &mut InflatedObstacle,
) {
    if coarse == CoarseBoxes::Held
        && let Some(&at_h) = per_period.half_widths.get(cfg.horizon - 1)
    {
        for w in per_period.half_widths.iter_mut().skip(cfg.horizon) {
            *w = at_h;
        }
    }
}

/// `per_period`'s boxes at the plan's steps (box p_i of the periods' for step i), into `out`.
pub(crate) fn boxes_at_steps(
    cfg: &PlannerConfig,
    per_period: &InflatedObstacle,
    out: &mut InflatedObstacle,
) {
    out.radius = per_period.radius;
    out.centers.clear();
    out.half_widths.clear();
    for i in 1..=cfg.steps() {
        let k = cfg.period_of(i) - 1;
        out.centers.push(per_period.centers[k]);
        out.half_widths.push(per_period.half_widths[k]);
    }
}

/// The reference at period j >= 1: r_i at p_i, linear between the plan's steps (from
/// `start`, the robot, before r_1), and beyond p_N continued along the last step at its rate.
pub(crate) fn reference_at_period(
    cfg: &PlannerConfig,
    start: Vector2<f64>,
    reference: &[Vector2<f64>],
    j: usize,
) -> Vector2<f64> {
    let n = reference.len();
    let before = |i: usize| if i >= 2 { reference[i - 2] } else { start };
    if let Some(i) = (1..=n).find(|&i| cfg.period_of(i) >= j) {
        let (p, q) = (cfg.period_of(i - 1), cfg.period_of(i));
        if q == j {
            return reference[i - 1];
        }
        let a = before(i);
        return a + (reference[i - 1] - a) * ((j - p) as f64 / (q - p) as f64);
    }
    let last = reference[n - 1];
    let step = if n >= 2 {
        last - reference[n - 2]
    } else {
        Vector2::zeros()
    };
    last + step * ((j - cfg.period_of(n)) as f64 / cfg.step_weight(n))
}

/// The plan's inputs per period: u_{i−1} held over the periods of step i.
pub(crate) fn inputs_per_period(cfg: &PlannerConfig, inputs: &[RobotInput]) -> Vec<RobotInput> {
    inputs
        .iter()
        .enumerate()
        .flat_map(|(i, &u)| std::iter::repeat_n(u, cfg.step_weight(i + 1) as usize))
        .collect()
}
