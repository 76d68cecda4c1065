//! Tests of the planner settings: defaults valid, bad fields named, the reference NLP, budgets.

use leapo_core::{
    planner::{Planner, PlannerConfig, PlannerError, RiskCost},
    robot::RobotState,
};
use nalgebra::Vector2;

fn field_of(cfg: PlannerConfig) -> Option<String> {
    match Planner::new(cfg) {
        Err(PlannerError::InvalidSetting(s)) => Some(s.field),
        _ => None,
    }
}

#[test]
fn defaults_validate() {
    assert!(PlannerConfig::default().validate().is_ok());
    assert!(PlannerConfig::reference().validate().is_ok());
}

#[test]
fn validate_names_the_bad_field() {
    let d = PlannerConfig::default();
    assert_eq!(
        field_of(PlannerConfig { horizon: 0, ..d }),
        Some("horizon".into())
    );
    assert_eq!(field_of(PlannerConfig { dt: -0.1, ..d }), Some("dt".into()));
    assert_eq!(
        field_of(PlannerConfig {
            tracking_weight: [1.0, f64::NAN],
            ..d
        }),
        Some("tracking_weight".into())
    );
    let mut c = d;
    c.scp.trust_min = 0.0;
    assert_eq!(field_of(c), Some("scp.trust_min".into()));
    let mut c = d;
    c.scp.max_total_iterations = 0;
    assert_eq!(field_of(c), Some("scp.max_total_iterations".into()));
    let mut c = d;
    c.scp.trust_init = 100.0;
    assert_eq!(field_of(c), Some("scp.trust_init".into()));
    let mut c = d;
    c.model.wheelbase = 0.0;
    assert_eq!(field_of(c), Some("model.wheelbase".into()));
    assert_eq!(
        field_of(PlannerConfig {
            half_planes_per_step: 0,
            ..d
        }),
        Some("half_planes_per_step".into())
    );
    let c = PlannerConfig {
        risk: RiskCost::Linear {
            weight: 10.0,
            alpha_min: 3.0,
            alpha_max: 2.0,
        },
        ..d
    };
    assert_eq!(field_of(c), Some("risk.alpha_max".into()));
}

#[test]
fn reference_config_is_the_peer_nlp() {
    let r = PlannerConfig::reference();
    assert_eq!(r.tracking_weight, [1.0, 1.0]);
    assert_eq!(r.input_weight, [0.0, 0.0]);
    assert_eq!(r.rate_weight(1), [0.0, 0.0]);
    assert_eq!(r.rate_weight(0), [20.0, 0.0]);
    assert_eq!(r.risk.bounds(), (2.0, 10.0));
    assert_eq!(r.risk.value(3.0), -30.0);
}

#[test]
fn an_infinite_time_budget_means_none() {
    let mut config = PlannerConfig::default();
    config.scp.time_budget_ms = f64::INFINITY;
    let mut planner = Planner::new(config).unwrap();
    let state = RobotState {
        x: 0.0,
        y: 2.0,
        theta: 0.0,
        v: 6.0,
    };
    let reference: Vec<_> = (1..=8).map(|i| Vector2::new(0.6 * i as f64, 2.0)).collect();
    let plan = planner.plan(&state, &reference, &[]).unwrap();
    assert!(plan.ok(), "{:?}", plan.status);
}
