use leapo_sim::scenario::{
    Scenario, ScenarioError, builtin_names, builtin_toml, obstacle_trajectories,
};

#[test]
fn builtin_scenarios_are_the_papers() {
    assert_eq!(builtin_names(), vec!["circle", "sine", "two"]);
    let circle = Scenario::builtin("circle").unwrap();
    assert_eq!(circle.obstacles.len(), 1);
    assert_eq!(circle.steps, 70);
    let v0 = circle.obstacles[0].motion.velocity(0.0);
    let v2 = circle.obstacles[0].motion.velocity(2.0);
    assert!((v0.x - 5.0).abs() < 1e-12 && v0.y.abs() < 1e-12);
    assert!(v2.x.abs() < 1e-12 && (v2.y - 5.0).abs() < 1e-12);
    let sine = Scenario::builtin("sine").unwrap();
    let v = sine.obstacles[0].motion.velocity(2.0);
    assert!((v.x + 5.0).abs() < 1e-12 && (v.y - 5.0).abs() < 1e-12);
    let two = Scenario::builtin("two").unwrap();
    assert_eq!(two.obstacles[0], circle.obstacles[0]);
    assert_eq!(two.obstacles[1].motion.velocity(3.0).y, -3.5);
}

#[test]
fn unknown_names_and_bad_files_are_explained() {
    let err = Scenario::builtin("spiral").unwrap_err();
    assert!(err.to_string().contains("circle, sine, two"), "{err}");
    let bad = builtin_toml("circle")
        .unwrap()
        .replace("dt = 0.1", "dt = \"fast\"");
    let err = Scenario::from_toml(&bad, "bad.toml").unwrap_err();
    assert!(matches!(err, ScenarioError::Parse { .. }));
    assert!(
        err.to_string().contains("bad.toml") && err.to_string().contains("line"),
        "{err}"
    );
    let negative = builtin_toml("circle")
        .unwrap()
        .replace("noise_std = 1.0", "noise_std = -1.0");
    let err = Scenario::from_toml(&negative, "n.toml").unwrap_err();
    assert!(err.to_string().contains("obstacles[0].noise_std"), "{err}");
    let err = Scenario::load("/nonexistent/x.toml").unwrap_err();
    assert!(matches!(err, ScenarioError::Read { .. }));
}

#[test]
fn trajectories_are_seeded_and_have_the_stated_noise() {
    let s = Scenario::builtin("two").unwrap();
    let a = obstacle_trajectories(&s, 7, 500);
    let b = obstacle_trajectories(&s, 7, 500);
    let c = obstacle_trajectories(&s, 8, 500);
    assert_eq!(a, b);
    assert_ne!(a, c);
    // The circle obstacle's noise does not depend on the second obstacle being there.
    let circle = Scenario::builtin("circle").unwrap();
    assert_eq!(obstacle_trajectories(&circle, 7, 500)[0], a[0]);
    // Velocity residuals of the straight obstacle are N(0, 1).
    let residuals: Vec<f64> = a[1]
        .windows(2)
        .flat_map(|w| {
            let v = (w[1] - w[0]) / s.dt;
            [v.x, v.y + 3.5]
        })
        .collect();
    let n = residuals.len() as f64;
    let mean = residuals.iter().sum::<f64>() / n;
    let var = residuals.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / n;
    assert!(mean.abs() < 0.15, "mean {mean}");
    assert!((var - 1.0).abs() < 0.15, "variance {var}");
}
