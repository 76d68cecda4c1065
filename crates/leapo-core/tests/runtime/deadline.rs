//! The step's time budget: a spent budget gives a marked decision, never a panic; without a
//! budget the decision does not depend on the clock.

use leapo_core::{
    planner::{FallbackReason, ScpStatus},
    robot::RobotState,
    runtime::{NavigatorSettings, TrackedObject},
};

use super::{line_navigator, object, reference, timeless};

fn objects(now: f64) -> Vec<TrackedObject> {
    (0..3).map(|id| object(id, now)).collect()
}

#[test]
fn a_budget_of_one_microsecond_gives_a_marked_decision() {
    // 1 µs of a 0.1 s period.
    let settings = NavigatorSettings {
        step_budget: Some(1e-5),
        ..NavigatorSettings::default()
    };
    let mut nav = line_navigator(settings, None);
    let mut state = RobotState::new(0.0, 2.0, 0.0, 6.0);
    for k in 0..5 {
        let now = 0.1 * f64::from(k);
        let d = nav
            .step(now, &state, &reference(now, 8, 0.1), &objects(now))
            .unwrap();
        assert!(d.deadline_hit, "period {k}");
        assert_eq!(
            d.plan.iterations, 0,
            "period {k}: no subproblem after the deadline"
        );
        assert!(
            matches!(
                d.plan.status,
                ScpStatus::Fallback {
                    reason: FallbackReason::TimeBudget,
                    ..
                }
            ),
            "period {k}: {:?}",
            d.plan.status
        );
        assert!(d.input.is_finite());
        state = nav
            .settings()
            .planner
            .model
            .step_euler(&state, &d.input, 0.1);
    }
}

#[test]
fn without_a_budget_two_runs_agree_and_no_deadline_is_hit() {
    let settings = NavigatorSettings {
        step_budget: None,
        planner: leapo_core::planner::PlannerConfig {
            scp: leapo_core::planner::ScpSettings {
                time_budget_ms: f64::INFINITY,
                ..Default::default()
            },
            ..Default::default()
        },
        ..NavigatorSettings::default()
    };
    let run = || {
        let mut nav = line_navigator(settings.clone(), None);
        let mut state = RobotState::new(0.0, 2.0, 0.0, 6.0);
        (0..10)
            .map(|k| {
                let now = 0.1 * f64::from(k);
                let d = nav
                    .step(now, &state, &reference(now, 8, 0.1), &objects(now))
                    .unwrap();
                assert!(!d.deadline_hit);
                state = nav
                    .settings()
                    .planner
                    .model
                    .step_euler(&state, &d.input, 0.1);
                timeless(d)
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(run(), run());
}

#[test]
fn a_budget_must_be_positive_and_finite() {
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let settings = NavigatorSettings {
            step_budget: Some(bad),
            ..NavigatorSettings::default()
        };
        let e = settings.validate().unwrap_err().to_string();
        assert!(e.contains("step_budget"), "{bad}: {e}");
    }
}
