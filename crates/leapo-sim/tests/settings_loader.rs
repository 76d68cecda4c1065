//! Tests of the settings loader: keys by path, merging, serde names, `settings show` round trips.

use leapo_core::{planner::PlannerConfig, runtime::NavigatorSettings};
use leapo_sim::settings_loader::settings_from_toml;

/// A misspelt key is an error naming the key with its full path; so is a bad value.
#[test]
fn a_misspelt_key_or_bad_value_names_its_path() {
    let base = PlannerConfig::default();
    let e = settings_from_toml(&base, "[scp]\nmax_iteratons = 3\n", "F").unwrap_err();
    assert_eq!(e.path, "scp.max_iteratons", "{e}");
    assert!(e.to_string().contains("scp.max_iteratons"), "{e}");
    let e = settings_from_toml(&base, "[scp]\nmax_iterations = \"many\"\n", "F").unwrap_err();
    assert_eq!(e.path, "scp.max_iterations", "{e}");
    let e = settings_from_toml(&base, "[model]\nwheel_base = 2.0\n", "F").unwrap_err();
    assert_eq!(e.path, "model.wheel_base", "{e}");
    let e = settings_from_toml(&base, "[risk]\nkind = \"hinge\"\nweigth = 1.0\n", "F").unwrap_err();
    assert!(e.path.starts_with("risk"), "{e}");
    let nav = NavigatorSettings::default();
    let e = settings_from_toml(
        &nav,
        "[predictor.leapo.calibration.miss_floor]\nwindw = 9\n",
        "F",
    )
    .unwrap_err();
    assert!(e.path.starts_with("predictor.leapo.calibration"), "{e}");
    let e = settings_from_toml(&nav, "[predictor]\nkind = \"lstm\"\n", "F").unwrap_err();
    assert_eq!(e.path, "predictor.kind", "{e}");
}

/// Keys given replace the base's; the others keep the base's values (not the defaults).
#[test]
fn given_keys_replace_the_base_and_the_rest_stay() {
    let base = PlannerConfig::reference();
    let c: PlannerConfig = settings_from_toml(&base, "[scp]\nmax_iterations = 3\n", "F").unwrap();
    assert_eq!(c.scp.max_iterations, 3);
    assert_eq!(c.risk, base.risk);
    assert_eq!(c.scp.trust_init, base.scp.trust_init);
    // Infinite values of the base survive the round trip.
    let mut base = PlannerConfig::default();
    base.scp.time_budget_ms = f64::INFINITY;
    let c: PlannerConfig = settings_from_toml(&base, "horizon = 6\n", "F").unwrap();
    assert_eq!((c.horizon, c.scp.time_budget_ms), (6, f64::INFINITY));
}

/// The command line: `run --planner-config F` and `eval-tracks --settings F` with a misspelt key
/// fail, naming the key with its full path (the issue's `scp.max_iteratons`).
#[test]
fn the_command_line_rejects_a_misspelt_key_naming_its_path() {
    let dir = std::env::temp_dir().join(format!("leapo-cli-settings-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let planner = dir.join("planner.toml");
    std::fs::write(&planner, "[scp]\nmax_iteratons = 3\n").unwrap();
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
            .args(args)
            .output()
            .unwrap();
        (
            out.status.success(),
            String::from_utf8_lossy(&out.stderr).to_string(),
        )
    };
    let (ok, err) = run(&[
        "run",
        "circle",
        "--planner-config",
        planner.to_str().unwrap(),
        "--no-mcap",
        "--no-plot",
    ]);
    assert!(!ok);
    assert!(err.contains("`scp.max_iteratons`"), "{err}");
    let tracks = dir.join("tracks.txt");
    std::fs::write(&tracks, "0 1 0.0 0.0\n10 1 0.4 0.0\n").unwrap();
    let settings = dir.join("settings.toml");
    std::fs::write(&settings, "[predictor.gp]\nmax_iteratons = 3\n").unwrap();
    let (ok, err) = run(&[
        "eval-tracks",
        "--input",
        tracks.to_str().unwrap(),
        "--settings",
        settings.to_str().unwrap(),
        "--json",
    ]);
    assert!(!ok);
    assert!(err.contains("`predictor.gp.max_iteratons`"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A map from Python (as JSON): keys replace the base's, a null clears its key to the default.
#[test]
fn a_value_map_merges_and_null_clears() {
    let mut base = PlannerConfig::reference();
    base.input_rate_weight_no_obstacle = Some([3.0, 3.0]);
    let over = serde_json::json!({"horizon": 5, "input_rate_weight_no_obstacle": null, "scp": {"max_iterations": 2}});
    let c: PlannerConfig =
        leapo_sim::settings_loader::settings_from_value(&base, &over, "d").unwrap();
    assert_eq!((c.horizon, c.scp.max_iterations), (5, 2));
    assert_eq!(c.input_rate_weight_no_obstacle, None);
    assert_eq!(c.risk, base.risk);
    let e = leapo_sim::settings_loader::settings_from_value(
        &base,
        &serde_json::json!({"scp": {"tol": 1}}),
        "d",
    )
    .unwrap_err();
    assert_eq!(e.path, "scp.tol");
}

/// Names reach enums through serde alone: a variant with fields is named alone when its fields
/// have serde defaults, and the same value comes from a file's `{ name = {} }`.
#[test]
fn a_bare_name_reaches_a_variant_with_defaulted_fields() {
    use leapo_core::predictor::Calibration;
    use leapo_sim::{
        settings_loader::{enum_from_name, settings_from_toml, variant_names},
        tracks::{SceneCalibration, SceneCombination, SceneDamping},
    };
    assert_eq!(enum_from_name("miss_floor"), Ok(Calibration::MISS_FLOOR));
    assert_eq!(enum_from_name("miss-floor"), Ok(Calibration::MISS_FLOOR));
    assert_eq!(enum_from_name("model"), Ok(Calibration::Model));
    assert_eq!(enum_from_name("with-cv"), Ok(SceneCombination::WITH_CV));
    assert_eq!(enum_from_name("none"), Ok(SceneCombination::None));
    assert_eq!(enum_from_name("fitted"), Ok(SceneDamping::FITTED));
    assert_eq!(enum_from_name("conformal"), Ok(SceneCalibration::CONFORMAL));
    let e = enum_from_name::<Calibration>("miss_flor").unwrap_err();
    assert!(e.contains("`model`") && e.contains("`miss_floor`"), "{e}");
    assert_eq!(
        variant_names::<Calibration>(),
        ["model", "miss_floor", "miss_ratio", "conformal"]
    );
    assert_eq!(
        enum_from_name("miss_ratio"),
        Ok(Calibration::MissRatio {
            window: 25,
            manoeuvre_significance: 0.1,
            manoeuvre_window: 3,
            manoeuvre_hold: 7,
        })
    );
    assert_eq!(variant_names::<SceneCombination>(), ["none", "with_cv"]);
    assert!(variant_names::<f64>().is_empty());
    let nav = NavigatorSettings::default();
    let from_file: NavigatorSettings = settings_from_toml(
        &NavigatorSettings {
            predictor: nav.predictor.clone().with_calibration(Calibration::Model),
            ..nav.clone()
        },
        "[predictor.leapo.calibration.miss_floor]\n",
        "F",
    )
    .unwrap();
    let loaded = from_file.predictor.gp_settings().unwrap();
    assert_eq!(loaded.calibration, Calibration::MISS_FLOOR);
}

/// A value's name is its variant's serde name, with or without fields, and reads back as it.
#[test]
fn a_name_is_the_serde_name_of_the_variant() {
    use leapo_core::predictor::Calibration;
    use leapo_sim::{
        PredictorKind,
        crowd::CollisionKind,
        settings_loader::{enum_from_name, variant_name},
        tracks::{SceneCombination, SceneDamping},
    };
    assert_eq!(variant_name(&Calibration::default()), "miss_ratio");
    assert_eq!(variant_name(&Calibration::MISS_FLOOR), "miss_floor");
    assert_eq!(variant_name(&SceneCombination::WITH_CV), "with_cv");
    assert_eq!(variant_name(&SceneDamping::None), "none");
    assert_eq!(CollisionKind::AtRest.name(), "at_rest");
    for kind in PredictorKind::ALL {
        assert_eq!(enum_from_name::<PredictorKind>(kind.name()), Ok(kind));
    }
    assert_eq!(variant_name(&1.5), "");
}

/// The command line takes data-carrying enums by their serde names, and a wrong one is refused
/// with the names the Rust type accepts.
#[test]
fn the_command_line_lists_the_rust_types_names() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args(["predict-eval", "--calibration", "floor"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("`model`") && err.contains("`miss_floor`"),
        "{err}"
    );
    let help = String::from_utf8(super::run_cli(["eval-tracks", "--help"])).unwrap();
    for names in [
        "[possible values: model, miss_floor, miss_ratio, conformal]",
        "[possible values: none, with_cv]",
        "[possible values: none, fitted]",
        "[possible values: none, conformal]",
    ] {
        assert!(help.contains(names), "{names} not in\n{help}");
    }
}

/// `settings show` prints settings that load back to the same settings, for both presets.
#[test]
fn settings_show_round_trips() {
    use leapo_core::{predictor::PredictorKind, runtime::NavigatorPreset};
    for (preset, kind) in [
        ("car", PredictorKind::Lds),
        ("pedestrian", PredictorKind::Ct),
    ] {
        let name = leapo_sim::settings_loader::variant_name(&kind);
        let text = String::from_utf8(super::run_cli([
            "settings",
            "show",
            "--preset",
            preset,
            "--predictor",
            name,
        ]))
        .unwrap();
        let expected = match preset {
            "car" => NavigatorPreset::Car.settings(kind),
            _ => NavigatorPreset::Pedestrian.settings(kind),
        };
        // Loaded over the other preset, so that every value must come from the text.
        let other = NavigatorSettings::pedestrian(PredictorKind::Gp);
        let loaded: NavigatorSettings = settings_from_toml(&other, &text, "shown").unwrap();
        // The predictors' horizon and step are not in the text: the navigator sets them from
        // the planner's look-ahead and τ (`track_predictor`).
        let timed = |s: NavigatorSettings| NavigatorSettings {
            predictor: s.track_predictor(),
            ..s
        };
        assert_eq!(timed(loaded), timed(expected), "{preset}");
    }
}

/// `run --settings FILE` applies the file; a flag given beside it wins.
#[test]
fn a_settings_file_reaches_the_run_and_flags_override_it() {
    let dir = std::env::temp_dir().join(format!("leapo-settings-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("nav.toml");
    std::fs::write(
        &file,
        "[predictor]\nkind = \"cv\"\n[planner]\nhorizon = 6\n",
    )
    .unwrap();
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "run",
            "circle",
            "--no-mcap",
            "--no-plot",
            "--json",
            "--settings",
        ];
        args.push(file.to_str().unwrap());
        args.extend_from_slice(extra);
        serde_json::from_slice(&super::run_cli(args)).unwrap()
    };
    let from_file = run(&[]);
    let with_flags = run(&["--predictor", "ct", "--horizon", "8"]);
    let by_flags: serde_json::Value = serde_json::from_slice(&super::run_cli([
        "run",
        "circle",
        "--no-mcap",
        "--no-plot",
        "--json",
        "--predictor",
        "ct",
    ]))
    .unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let cut = |v: &serde_json::Value| v["tracking_error_mean"].clone();
    assert_eq!(cut(&with_flags), cut(&by_flags));
    assert_ne!(cut(&from_file), cut(&by_flags));
}
