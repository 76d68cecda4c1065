//! Tests of `leapo-sim crowd` from the command line: JSON, bad files, plots, logs, ORCA.

use leapo_sim::crowd::CollisionKind;

use super::{json_lines, two_walkers, write_recording};
use crate::{ethucy_scene, run_cli};

#[test]
fn crowd_json_has_the_issue_s_fields_and_one_object_per_predictor() {
    let path = two_walkers("cli.txt");
    let out = run_cli([
        "crowd".as_ref(),
        "--input".as_ref(),
        path.as_os_str(),
        "--episodes".as_ref(),
        "2".as_ref(),
        "--predictor".as_ref(),
        "cv,lds".as_ref(),
        "--json".as_ref(),
    ]);
    let lines = json_lines(out);
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[0]["predictor"], "cv");
    assert_eq!(lines[1]["predictor"], "lds");
    for v in &lines {
        assert_eq!(v["scene"], "cli");
        assert_eq!(v["episodes"], 2);
        for key in [
            "collision_episodes",
            "success_episodes",
            "min_clearance",
            "time_to_goal_mean",
            "intrusion_s_mean",
            "robot_moving_avoidable",
        ] {
            assert!(v[key].is_number(), "{key}: {v}");
        }
        for kind in CollisionKind::ALL {
            assert!(v["collision_kinds"][kind.name()].is_number(), "{v}");
        }
        for q in ["median", "p99", "max"] {
            assert!(v["plan_ms"][q].as_f64().unwrap() > 0.0, "{v}");
        }
    }
}

#[test]
fn crowd_on_a_bad_file_fails_naming_file_and_line() {
    let path = write_recording("bad_cli.txt", "0\t1\t0.0\t0.0\n10\t1\tx\t0.0\n");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args(["crowd", "--input"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("{}:2:", path.display())), "{err}");
}

#[test]
fn crowd_runs_on_an_ethucy_scene() {
    let Some(path) = ethucy_scene("crowds_zara01.txt") else {
        return;
    };
    let out = run_cli([
        "crowd".as_ref(),
        "--input".as_ref(),
        path.as_os_str(),
        "--episodes".as_ref(),
        "2".as_ref(),
        "--json".as_ref(),
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["scene"], "crowds_zara01");
    assert_eq!(v["predictor"], "lds");
    assert_eq!(v["episodes"], 2);
}

#[test]
fn crowd_plots_draw_every_chosen_episode() {
    let path = two_walkers("plots.txt");
    let dir = path.with_file_name("plots");
    let _ = std::fs::remove_dir_all(&dir);
    run_cli([
        "crowd".as_ref(),
        "--input".as_ref(),
        path.as_os_str(),
        "--episodes".as_ref(),
        "1".as_ref(),
        "--predictor".as_ref(),
        "cv".as_ref(),
        "--plots".as_ref(),
        dir.as_os_str(),
    ]);
    let svg = std::fs::read_to_string(dir.join("plots_cv_0.svg")).unwrap();
    assert!(svg.starts_with("<svg"), "{}", &svg[..80.min(svg.len())]);
    // The robot's footprints and the people's discs are polygons; their walks are lines.
    assert!(svg.matches("<polygon").count() >= 4);
    assert!(svg.contains("<polyline"));
}

#[test]
fn crowd_mcap_writes_a_log_per_chosen_episode_and_the_oracle_runs() {
    let path = two_walkers("mcap.txt");
    let dir = path.with_file_name("mcap");
    let _ = std::fs::remove_dir_all(&dir);
    let out = run_cli([
        "crowd".as_ref(),
        "--input".as_ref(),
        path.as_os_str(),
        "--episodes".as_ref(),
        "1".as_ref(),
        "--predictor".as_ref(),
        "cv,oracle".as_ref(),
        "--json".as_ref(),
        "--mcap".as_ref(),
        dir.as_os_str(),
    ]);
    let text = String::from_utf8(out).unwrap();
    assert_eq!(text.lines().count(), 2, "{text}");
    for name in ["mcap_cv_0.mcap", "mcap_oracle_0.mcap"] {
        let bytes = std::fs::read(dir.join(name)).unwrap();
        let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary");
        let people = summary
            .channels
            .values()
            .find(|c| c.topic == "/obstacles/truth")
            .expect("the people's channel");
        let stats = summary.stats.as_ref().expect("statistics");
        assert!(stats.channel_message_counts[&people.id] > 10, "{name}");
    }
}

#[test]
fn crowd_drives_recorded_people_by_orca_and_rejects_replaying_a_circle_crossing() {
    let path = two_walkers("cli_orca.txt");
    let out = run_cli([
        "crowd".as_ref(),
        "--input".as_ref(),
        path.as_os_str(),
        "--episodes".as_ref(),
        "2".as_ref(),
        "--people".as_ref(),
        "orca".as_ref(),
        "--predictor".as_ref(),
        "oracle".as_ref(),
        "--json".as_ref(),
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["episodes"], 2);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args(["crowd", "--input", "circle_crossing", "--people", "replay"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("circle_crossing"), "{err}");
    // Replayed people cannot see the robot: asking them to is an error, not a no-op.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args(["crowd", "--robot-visible", "--input"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("robot_visible"), "{err}");
}

/// `crowd --settings FILE` takes `run`'s settings file: a value in it reaches the episodes, and
/// an unknown key is an error naming its path before any episode runs.
#[test]
fn crowd_settings_reach_the_episodes_and_a_bad_key_is_named() {
    let dir = std::env::temp_dir().join(format!("leapo-crowd-settings-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("no_recovery.toml");
    std::fs::write(&good, "recovery = false\n").unwrap();
    let bad = dir.join("typo.toml");
    std::fs::write(&bad, "[planner]\nexact_obstacle = 1\n").unwrap();
    let crowd = |extra: &[&std::ffi::OsStr]| -> serde_json::Value {
        let mut args: Vec<&std::ffi::OsStr> = ["crowd", "--input", "circle_crossing"]
            .iter()
            .map(|s| s.as_ref())
            .collect();
        args.extend(["--episodes", "2", "--json"].map(std::ffi::OsStr::new));
        args.extend_from_slice(extra);
        serde_json::from_slice(&run_cli(args)).unwrap()
    };
    let default = crowd(&[]);
    let from_file = crowd(&["--settings".as_ref(), good.as_os_str()]);
    assert!(default["recoveries"].as_u64().unwrap() > 0, "{default}");
    assert_eq!(from_file["recoveries"], 0, "{from_file}");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args([
            "crowd",
            "--input",
            "circle_crossing",
            "--episodes",
            "2",
            "--settings",
        ])
        .arg(&bad)
        .output()
        .unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("`planner.exact_obstacle`"), "{err}");
}

#[test]
fn crowd_takes_the_planners_time_budget_and_rejects_a_bad_one_by_name() {
    let crowd = |budget: &str| {
        std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
            .args(["crowd", "--input", "circle_crossing", "--episodes", "1"])
            .args(["--json", "--time-budget-ms", budget])
            .output()
            .unwrap()
    };
    let ok = crowd("50");
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let bad = crowd("0");
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("scp.time_budget_ms"), "{err}");
}
