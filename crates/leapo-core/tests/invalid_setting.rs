//! One shape of "invalid setting" across the modules, with the field's full path from the
//! settings validated.

use leapo_core::{
    Error, InvalidSetting,
    gp::{GpError, GpSettings},
    gru::{GruError, GruSettings},
    planner::{PlannerConfig, PlannerError},
    predictor::{Calibration, PredictorError, PredictorSettings},
    runtime::{Navigator, NavigatorSettings, RuntimeError},
};

fn expect(setting: &InvalidSetting, field: &str, value: &str) {
    assert_eq!(
        (setting.field.as_str(), setting.value.as_str()),
        (field, value)
    );
    assert!(!setting.reason.is_empty());
}

#[test]
fn gp_names_the_nested_hyperparameter() {
    let mut s = GpSettings::default();
    s.bounds.lower.length_scale = -2.0;
    match s.validate() {
        Err(GpError::InvalidSetting(e)) => expect(&e, "bounds.lower.length_scale", "-2"),
        other => panic!("{other:?}"),
    }
    let mut s = GpSettings::default();
    s.bounds.lower.length_scale = 1e3;
    match s.validate() {
        Err(GpError::InvalidSetting(e)) => expect(&e, "bounds.lower.length_scale", "1000"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn gru_names_its_field() {
    let s = GruSettings {
        learning_rate: f64::NAN,
        ..GruSettings::default()
    };
    match s.validate() {
        Err(GruError::InvalidSetting(e)) => expect(&e, "learning_rate", "NaN"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn predictor_names_the_full_path_into_gp_gru_and_linear_dynamics() {
    let mut s = PredictorSettings::default();
    s.gp.max_iterations = 0;
    let mut t = PredictorSettings::default();
    t.gru.hidden = 0;
    let mut u = PredictorSettings::default();
    u.linear_dynamics[0].ridge = f64::INFINITY;
    let v = PredictorSettings {
        window: 1,
        ..PredictorSettings::default()
    };
    let w = PredictorSettings {
        linear_dynamics: Vec::new(),
        ..PredictorSettings::default()
    };
    let x = PredictorSettings {
        calibration: Calibration::MissRatio {
            window: 25,
            manoeuvre_significance: 1.0,
            manoeuvre_window: 3,
            manoeuvre_hold: 7,
        },
        ..PredictorSettings::default()
    };
    let y = PredictorSettings {
        calibration: Calibration::Conformal {
            window: 25,
            manoeuvre_significance: 0.1,
            manoeuvre_window: 0,
            manoeuvre_hold: 7,
        },
        ..PredictorSettings::default()
    };
    let z = PredictorSettings {
        calibration: Calibration::MissRatio {
            window: 25,
            manoeuvre_significance: 0.1,
            manoeuvre_window: 3,
            manoeuvre_hold: 23,
        },
        ..PredictorSettings::default()
    };
    for (s, field, value) in [
        (s, "gp.max_iterations", "0"),
        (t, "gru.hidden", "0"),
        (u, "linear_dynamics[0].ridge", "inf"),
        (v, "window", "1"),
        (w, "linear_dynamics", "[]"),
        (x, "calibration.manoeuvre_significance", "1"),
        (y, "calibration.manoeuvre_window", "0"),
        (z, "calibration.manoeuvre_hold", "23"),
    ] {
        match s.validate() {
            Err(PredictorError::InvalidSetting(e)) => expect(&e, field, value),
            other => panic!("{field}: {other:?}"),
        }
    }
}

#[test]
fn planner_names_the_full_path_into_scp_model_and_shape() {
    let mut a = PlannerConfig::default();
    a.scp.trust_min = -1.0;
    let mut b = PlannerConfig::default();
    b.model.steer_max = f64::NAN;
    let mut c = PlannerConfig::default();
    c.shape.half_width = 0.0;
    // A step of 1e300 s passed validation and overflowed the plan's states; at most MAX_DT now.
    let d = PlannerConfig {
        dt: 20.0,
        ..PlannerConfig::default()
    };
    for (config, field, value) in [
        (a, "scp.trust_min", "-1"),
        (b, "model.steer_max", "NaN"),
        (c, "shape.half_width", "0"),
        (d, "dt", "20"),
    ] {
        match config.validate() {
            Err(PlannerError::InvalidSetting(e)) => expect(&e, field, value),
            other => panic!("{field}: {other:?}"),
        }
    }
}

/// Also `runtime::settings` for the predictor's and planner's own fields.
#[test]
fn the_navigator_names_the_full_path_from_its_settings() {
    let mut a = NavigatorSettings::default();
    a.predictor.leapo.gp.max_iterations = 0;
    let mut c = NavigatorSettings::default();
    c.recovery_settings.clearance_cap = f64::NAN;
    for (settings, field, value) in [
        (a, "predictor.leapo.gp.max_iterations", "0"),
        (c, "recovery_settings.clearance_cap", "NaN"),
    ] {
        match Navigator::new(settings) {
            Err(Error::Runtime(RuntimeError::InvalidSetting(e))) => expect(&e, field, value),
            Err(other) => panic!("{field}: {other:?}"),
            Ok(_) => panic!("{field}: accepted"),
        }
    }
}

#[test]
fn the_message_says_module_path_value_and_reason() {
    let mut s = PredictorSettings::default();
    s.gp.max_iterations = 0;
    assert_eq!(
        s.validate().unwrap_err().to_string(),
        "predictor: invalid setting `gp.max_iterations` = 0: must be at least 1"
    );
}
