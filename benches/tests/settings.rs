//! The replay example's settings argument goes through the one settings loader.

use leapo_benches::planner_setting;

#[test]
fn a_misspelt_key_in_a_replay_settings_file_names_its_path() {
    let dir = std::env::temp_dir().join(format!("leapo-replay-settings-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("typo.toml");
    std::fs::write(&bad, "[scp]\nmax_iteratons = 3\n").unwrap();
    let e = planner_setting(bad.to_str().unwrap()).unwrap_err();
    assert!(e.contains("`scp.max_iteratons`"), "{e}");
    let good = dir.join("good.toml");
    std::fs::write(&good, "[scp]\nmax_iterations = 3\n").unwrap();
    let c = planner_setting(good.to_str().unwrap()).unwrap();
    assert_eq!(c.scp.max_iterations, 3);
    assert_eq!(c.scp.time_budget_ms, f64::INFINITY);
    std::fs::remove_dir_all(&dir).unwrap();
}
