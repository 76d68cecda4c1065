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
    let e = settings_from_toml(&nav, "[predictor.calibration.miss_floor]\nwindw = 9\n", "F")
        .unwrap_err();
    assert!(e.path.starts_with("predictor.calibration"), "{e}");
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
