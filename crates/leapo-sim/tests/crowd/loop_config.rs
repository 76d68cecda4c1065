//! Tests of a crowd robot's settings: the scenario's robot as the base, the settings over it.

use leapo_core::{
    chance::ConfidenceSchedule,
    planner::PlannerConfig,
    predictor::{self, PredictorChoice, PredictorPreset},
};
use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopOptions, SettingsSource},
    crowd::CrowdScenario,
};

fn table(text: &str) -> Option<SettingsSource> {
    Some(SettingsSource::Table(
        toml::from_str(text).unwrap(),
        "settings".to_string(),
    ))
}

/// Without settings the robot is the scenario's: its planner, the walkers' predictor preset at
/// the plan's step, the crowd's recovery; a settings table changes what it names and only that,
/// and the flags win over it.
#[test]
fn the_scenarios_robot_is_the_base_the_settings_and_flags_go_over() {
    let mut scenario = CrowdScenario::circle_crossing();
    scenario.plan_step = Some(0.25);
    let base = scenario.loop_config(&LoopOptions::default(), 3).unwrap();
    let robot = scenario.robot.planner_config();
    assert_eq!(base.settings.planner.model, robot.model);
    assert_eq!(base.settings.planner.shape, robot.shape);
    assert_eq!(base.settings.planner.scp.time_budget_ms, f64::INFINITY);
    assert_eq!(base.horizon(), 8);
    assert_eq!(base.seed, 3);
    assert_eq!(
        base.settings.predictor,
        PredictorChoice::preset(
            predictor::PredictorKind::default(),
            PredictorPreset::Pedestrian,
            8,
            0.25,
            ConfidenceSchedule::default(),
        )
    );
    assert_eq!(base.settings.recovery_settings.lookahead, 8);
    assert!(!base.settings.recovery_settings.check_ok_plans);

    let options = LoopOptions {
        settings: table("recovery = false\n[planner]\nexact_obstacles = 3\nhorizon = 12\n"),
        ..LoopOptions::default()
    };
    let over = scenario.loop_config(&options, 3).unwrap();
    assert_ne!(
        robot.exact_obstacles, 3,
        "the test needs a value the robot does not have"
    );
    assert_eq!(over.settings.planner.exact_obstacles, 3);
    assert!(!over.settings.recovery);
    assert_eq!(over.horizon(), 12);
    let mut expected = base.settings.clone();
    expected.recovery = false;
    expected.planner.exact_obstacles = 3;
    expected.planner.horizon = 12;
    // As a file holds them: the predictors' H and τ are not file fields (the episode sets them).
    let file = |s: &leapo_core::runtime::NavigatorSettings| toml::Value::try_from(s).unwrap();
    assert_eq!(file(&over.settings), file(&expected));

    let flags = LoopOptions {
        predictor: Some(PredictorKind::Model(predictor::PredictorKind::Cv)),
        horizon: Some(6),
        confidence: Some(0.9),
        ..options
    };
    let flagged = scenario.loop_config(&flags, 3).unwrap();
    assert_eq!(flagged.horizon(), 6);
    assert_eq!(
        flagged.settings.predictor.kind,
        predictor::PredictorKind::Cv
    );
    assert_eq!(flagged.confidence(), ConfidenceSchedule::Constant(0.9));
    assert_eq!(flagged.settings.planner.exact_obstacles, 3);
    assert_ne!(
        flagged.settings.planner.model,
        PlannerConfig::default().model,
        "still the scenario's robot, not the car"
    );
}

#[test]
fn an_unknown_key_is_an_error_naming_its_path() {
    let options = LoopOptions {
        settings: table("[recovery_settings]\nlook_ahead = 3\n"),
        ..LoopOptions::default()
    };
    let err = CrowdScenario::circle_crossing()
        .loop_config(&options, 0)
        .unwrap_err();
    assert_eq!(err.path, "recovery_settings.look_ahead");
    assert!(err.to_string().contains("unknown field"), "{err}");
}
