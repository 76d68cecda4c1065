//! Tests of scenarios: the paper's built-ins, TOML round trips, seeded noise, the manoeuvre family.

use leapo_sim::scenario::{
    Scenario, ScenarioError, builtin_names, builtin_toml, obstacle_trajectories,
};

#[test]
fn builtin_scenarios_are_the_papers() {
    assert_eq!(builtin_names()[..3], ["circle", "sine", "two"]);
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

#[test]
fn every_builtin_scenario_round_trips_through_toml() {
    for name in builtin_names() {
        let s = Scenario::builtin(name).unwrap();
        let text = toml::to_string(&s).unwrap();
        let back = Scenario::from_toml(&text, name).unwrap();
        assert_eq!(back, s, "{name}:\n{text}");
        assert_eq!(back.name, name);
    }
    assert!(builtin_names().len() >= 7);
}

#[test]
fn nan_in_a_scenario_file_is_rejected_with_the_field_named() {
    let circle = builtin_toml("circle").unwrap();
    let cases = [
        (
            "start = [18.0, -10.0]",
            "start = [nan, -10.0]",
            "obstacles[0].start",
        ),
        (
            "frequency = 0.7853981633974483",
            "frequency = nan",
            "obstacles[0].motion.frequency",
        ),
        ("x0 = 0.0", "x0 = nan", "reference.x0"),
        ("dt = 0.1", "dt = nan", "dt"),
        (
            "detection_range = 20.0",
            "detection_range = inf",
            "detection_range",
        ),
    ];
    for (from, to, field) in cases {
        assert!(circle.contains(from), "{from}");
        let text = circle.replacen(from, to, 1);
        let err = Scenario::from_toml(&text, "nan.toml").unwrap_err();
        assert!(
            matches!(&err, ScenarioError::Invalid { field: f, .. } if f == field),
            "{field}: {err}"
        );
        assert!(err.to_string().contains(field), "{err}");
    }
    let with_start = format!("robot_start = [0.0, nan, 0.0, 6.0]\n{circle}");
    let err = Scenario::from_toml(&with_start, "s.toml").unwrap_err();
    assert!(err.to_string().contains("robot_start"), "{err}");
}

#[test]
fn piecewise_motion_turns_and_is_checked() {
    let s = Scenario::builtin("sudden_turn").unwrap();
    let m = &s.obstacles[0].motion;
    assert_eq!(m.velocity(2.4).y, 0.0);
    assert_eq!(m.velocity(2.5).y, -6.0);
    assert_eq!(m.velocity(10.0).x, -3.0);
    let text = builtin_toml("sudden_turn").unwrap().replace(
        "velocities = [[-3.0, 0.0], [-3.0, -6.0]]",
        "velocities = [[-3.0, 0.0]]",
    );
    let err = Scenario::from_toml(&text, "t.toml").unwrap_err();
    assert!(
        err.to_string().contains("obstacles[0].motion.velocities"),
        "{err}"
    );
    // A scenario without `robot_start` starts on the reference.
    let start = Scenario::builtin("circle").unwrap().robot_start_state();
    assert_eq!(
        (start.x, start.y, start.theta, start.v),
        (0.0, 2.0, 0.0, 6.0)
    );
}

#[test]
fn segments_turn_ramp_and_hold_after_the_last() {
    use leapo_sim::scenario::{Motion, Segment};
    let motion = Motion::Segments {
        heading: 0.0,
        speed: 2.0,
        segments: vec![
            Segment {
                duration: 1.0,
                turn_rate: std::f64::consts::FRAC_PI_2,
                end_speed: 4.0,
            },
            Segment {
                duration: 2.0,
                turn_rate: -std::f64::consts::FRAC_PI_4,
                end_speed: 0.0,
            },
        ],
    };
    assert!(motion.invalid().is_none());
    let close =
        |a: nalgebra::Vector2<f64>, b: [f64; 2]| (a.x - b[0]).abs() + (a.y - b[1]).abs() < 1e-9;
    assert!(close(motion.velocity(0.0), [2.0, 0.0]));
    // Half-way through the first: turned by π/4, speed 3.
    let h = std::f64::consts::FRAC_PI_4;
    assert!(close(motion.velocity(0.5), [3.0 * h.cos(), 3.0 * h.sin()]));
    // The second turns back by π/4 per second while slowing to a stop.
    let v = motion.velocity(2.0);
    assert!(
        (v.norm() - 2.0).abs() < 1e-9 && (v.y.atan2(v.x) - h).abs() < 1e-9,
        "{v}"
    );
    // Stopped after the last.
    assert!(motion.velocity(5.0).norm() < 1e-12);
    let bad = Motion::Segments {
        heading: 0.0,
        speed: 1.0,
        segments: vec![Segment {
            duration: 0.0,
            turn_rate: 0.0,
            end_speed: 1.0,
        }],
    };
    assert_eq!(bad.invalid().map(|(f, _)| f), Some("segments.duration"));
}

#[test]
fn the_manoeuvre_family_is_seeded_valid_and_manoeuvres() {
    use leapo_sim::scenario::{ScenarioFamily, manoeuvre_family};
    let family = manoeuvre_family(40, 3);
    assert_eq!(family, ScenarioFamily::Manoeuvre.generate(40, 3));
    assert_ne!(family, manoeuvre_family(40, 4));
    // The first scenarios do not depend on how many are drawn.
    assert_eq!(family[..10], manoeuvre_family(10, 3)[..]);
    let mut counts = [0; 4];
    let (mut stops, mut left, mut right) = (0, 0, 0);
    for s in &family {
        s.validate().unwrap();
        counts[s.obstacles.len()] += 1;
        let back = Scenario::from_toml(&toml::to_string(s).unwrap(), &s.name).unwrap();
        assert_eq!(&back, s);
        for o in &s.obstacles {
            assert!((0.5..1.5).contains(&o.noise_std));
            let speeds: Vec<f64> = (0..80)
                .map(|k| o.motion.velocity(k as f64 * 0.1).norm())
                .collect();
            if speeds.iter().any(|&v| v < 1e-9) {
                stops += 1;
            }
            // The heading's rate of change, where the obstacle moves.
            for k in 0..79 {
                let (a, b) = (
                    o.motion.velocity(k as f64 * 0.1),
                    o.motion.velocity((k + 1) as f64 * 0.1),
                );
                if a.norm() > 0.5 && b.norm() > 0.5 {
                    let turn = a.perp(&b).atan2(a.dot(&b));
                    if turn > 0.01 {
                        left += 1;
                    } else if turn < -0.01 {
                        right += 1;
                    }
                }
            }
        }
    }
    assert_eq!(counts[0], 0);
    assert!(counts[1..].iter().all(|&c| c > 5), "{counts:?}");
    assert!(stops > 5, "{stops} obstacles stop");
    assert!(
        left > 100 && right > 100,
        "{left} left, {right} right turning steps"
    );
}

#[test]
fn a_directory_loads_every_scenario_file_in_it_by_name() {
    let dir = std::env::temp_dir().join(format!("leapo-scenarios-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (file, name) in [("b.toml", "two"), ("a.toml", "circle")] {
        std::fs::write(dir.join(file), builtin_toml(name).unwrap()).unwrap();
    }
    std::fs::write(dir.join("notes.txt"), "not a scenario").unwrap();
    let loaded = Scenario::load_all(dir.to_str().unwrap()).unwrap();
    let names: Vec<&str> = loaded.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["circle", "two"]);
    assert_eq!(Scenario::load_all("sine").unwrap().len(), 1);
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let err = Scenario::load_all(empty.to_str().unwrap()).unwrap_err();
    assert!(matches!(err, ScenarioError::Read { .. }), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
