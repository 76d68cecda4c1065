//! Tests of the navigator settings: defaults, one horizon and step, bad fields by full path.

use leapo_core::{
    Error,
    runtime::{Navigator, NavigatorSettings, RuntimeError},
};

fn rejected(settings: NavigatorSettings) -> String {
    match Navigator::new(settings) {
        Err(Error::Runtime(RuntimeError::InvalidSetting(s))) => s.field,
        other => panic!("expected an invalid setting, got {other:?}"),
    }
}

#[test]
fn the_defaults_are_leapo_s() {
    let nav = Navigator::new(NavigatorSettings::default()).unwrap();
    assert_eq!((nav.horizon(), nav.dt()), (8, 0.1));
    let s = nav.settings();
    assert!(s.recovery);
    assert_eq!(s.forget_after, 1.0);
}

#[test]
fn the_planner_s_horizon_and_step_are_the_predictors_and_forget_after_is_positive() {
    let mut s = NavigatorSettings::default();
    s.planner.horizon = 10;
    s.planner.dt = 0.05;
    let choice = s.track_predictor();
    assert_eq!((choice.horizon(), choice.dt()), (10, 0.05));
    assert_eq!(choice.build().unwrap().horizon(), 10);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let s = NavigatorSettings {
            forget_after: bad,
            ..NavigatorSettings::default()
        };
        assert_eq!(rejected(s), "forget_after");
    }
    let s = NavigatorSettings {
        fallback_spread: f64::NAN,
        ..NavigatorSettings::default()
    };
    assert_eq!(rejected(s), "fallback_spread");
    let nav = Navigator::new(NavigatorSettings::default().with_timing(12, 0.05)).unwrap();
    assert_eq!((nav.horizon(), nav.dt()), (12, 0.05));
}

#[test]
fn an_invalid_predictor_or_planner_setting_is_named_by_its_full_path() {
    let mut s = NavigatorSettings::default();
    s.predictor.leapo.window = 1;
    assert_eq!(rejected(s), "predictor.leapo.window");
    let mut s = NavigatorSettings::default();
    s.planner.scp.trust_min = -1.0;
    assert_eq!(rejected(s), "planner.scp.trust_min");
}

#[test]
fn a_step_budget_turned_off_survives_a_settings_file() {
    let off = NavigatorSettings {
        step_budget: None,
        ..NavigatorSettings::default()
    };
    let text = toml::to_string(&off).unwrap();
    assert!(text.contains("step_budget = \"none\""), "{text}");
    assert_eq!(toml::from_str::<NavigatorSettings>(&text).unwrap(), off);
    let on: NavigatorSettings = toml::from_str("step_budget = 0.25").unwrap();
    assert_eq!(on.step_budget, Some(0.25));
    let whole: NavigatorSettings = toml::from_str("step_budget = 1").unwrap();
    assert_eq!(whole.step_budget, Some(1.0));
    assert!(toml::from_str::<NavigatorSettings>("step_budget = \"off\"").is_err());
}
