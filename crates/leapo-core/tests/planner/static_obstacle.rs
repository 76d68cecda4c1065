//! Tests of planning around a static obstacle with the hinge and the linear risk cost.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Planner, PlannerConfig, RiskCost, ScpStatus, box_clearance},
    robot::RobotState,
};

use nalgebra::Vector2;

use super::{dynamics_error, reference};

fn drive_past(cfg: PlannerConfig) {
    let (alpha_min, _) = cfg.risk.bounds();
    let h = cfg.horizon;
    let centre = Vector2::new(14.0, 2.0);
    let obs = InflatedObstacle {
        centers: vec![centre; h],
        half_widths: (0..h)
            .map(|i| Vector2::repeat(0.1 + 0.05 * i as f64))
            .collect(),
        radius: 2.0,
    };
    let mut planner = Planner::new(cfg).unwrap();
    let mut s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let mut min_executed = f64::INFINITY;
    let mut max_lateral = 0.0_f64;
    let mut flagged = 0usize;
    for k in 0..50 {
        let plan = planner
            .plan(&s, &reference(0.0, k, h), std::slice::from_ref(&obs))
            .unwrap();
        // A 0.8 s look-ahead at 6 m/s sees the obstacle too late to keep the margin at every
        // period (stopping takes 9 m): such periods must be flagged, never silently unsafe.
        assert!(
            plan.ok() || plan.max_violation > 0.0,
            "period {k}: {:?}",
            plan.status
        );
        flagged += usize::from(!plan.ok());
        assert!(dynamics_error(&cfg, &s, &plan) < 1e-9);
        if plan.status == ScpStatus::Converged {
            for (i, c) in plan.clearance[0].iter().enumerate() {
                assert!(
                    *c >= alpha_min - 1e-3,
                    "period {k} step {}: clearance {c} < {alpha_min}",
                    i + 1
                );
            }
        }
        s = cfg.model.step_rk4(&s, &plan.inputs[0], cfg.dt, 4);
        min_executed = min_executed.min(box_clearance(
            &cfg.shape,
            &s,
            &centre,
            &Vector2::zeros(),
            obs.radius,
        ));
        max_lateral = max_lateral.max((s.y - 2.0).abs());
    }
    eprintln!("flagged periods: {flagged}, executed min clearance {min_executed:.3}");
    assert!(flagged <= 8, "{flagged} flagged periods");
    assert!(s.x > centre.x + 6.0, "did not get past: {s:?}");
    assert!(min_executed > 0.0, "touched the obstacle: {min_executed}");
    // Going around, not through: the obstacle sits on the reference line.
    assert!(max_lateral > 3.0, "lateral excursion only {max_lateral}");
}

#[test]
fn default_goes_around_static_obstacle_with_margin() {
    drive_past(PlannerConfig::default());
}

#[test]
fn linear_risk_goes_around_static_obstacle_with_margin() {
    let cfg = PlannerConfig {
        risk: RiskCost::Linear {
            weight: 10.0,
            alpha_min: 1.0,
            alpha_max: 3.0,
        },
        ..PlannerConfig::default()
    };
    drive_past(cfg);
}
