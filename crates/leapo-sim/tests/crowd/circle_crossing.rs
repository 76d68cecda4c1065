//! Tests of the built-in circle-crossing crowd: CrowdNav's parameters, placement, seeds.

use leapo_sim::{
    PredictorKind,
    crowd::{CircleCrossing, CrowdScenario, Footprint, People, run_episode, setup_episodes},
};
use nalgebra::Vector2;

use super::{json_lines, robot_config};
use crate::run_cli;

#[test]
fn the_built_in_scenario_has_crowdnav_s_parameters() {
    let s = CrowdScenario::circle_crossing();
    let c = s.circle_crossing.as_ref().unwrap();
    assert_eq!((c.humans, c.human_radius, c.human_speed), (5, 0.3, 1.0));
    assert_eq!((c.circle_radius, c.start_noise, c.gap), (4.0, 0.5, 0.2));
    assert_eq!((c.robot_start, c.robot_goal), ([0.0, -4.0], [0.0, 4.0]));
    assert_eq!((c.time_limit, c.robot_visible), (25.0, false));
    assert_eq!((s.dt, s.speed, s.discomfort_distance), (0.25, 1.0, 0.2));
    assert_eq!(s.robot.footprint(), Footprint::Disc(0.3));
    assert!(s.robot.planner_config().shape.disc);
    assert_eq!(s.robot.planner_config().model.v_max, 1.0);
}

#[test]
fn a_disc_shape_is_a_disc_to_the_world_and_to_the_planner() {
    let text =
        "[robot.shape]\nhalf_length = 0.4\nhalf_width = 0.4\ndisc = true\n[circle_crossing]\n";
    let s = CrowdScenario::parse("t", text).unwrap();
    assert_eq!(s.robot.footprint(), Footprint::Disc(0.4));
    assert!(s.robot.planner_config().shape.disc);
    let lopsided = text.replace("half_width = 0.4", "half_width = 0.3");
    let err = CrowdScenario::parse("t", &lopsided)
        .unwrap_err()
        .to_string();
    assert!(err.contains("half_width"), "{err}");
}

#[test]
fn placement_keeps_crowdnav_s_separation_and_goals_are_opposite() {
    let c = CircleCrossing::default();
    for e in 0..300 {
        let walkers = c.walkers(e, 7).unwrap();
        assert_eq!(walkers.len(), 5);
        let robot = (Vector2::new(0.0, -4.0), Vector2::new(0.0, 4.0));
        let mut points: Vec<(usize, Vector2<f64>)> = vec![(99, robot.0), (99, robot.1)];
        for w in &walkers {
            assert!((w.goal + w.start).norm() < 1e-12);
            let off = (w.start.norm() - 4.0).abs();
            assert!(off <= 0.5 * 2f64.sqrt() + 1e-12, "{w:?}");
            points.push((w.id, w.start));
            points.push((w.id, w.goal));
        }
        for (a, p) in &points {
            for (b, q) in &points {
                if a != b {
                    assert!((p - q).norm() >= 0.8 - 1e-12, "episode {e}: {p} {q}");
                }
            }
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_episodes() {
    let s = CrowdScenario::circle_crossing();
    let a = setup_episodes(&s, None, 4, 3, None, None).unwrap();
    let b = setup_episodes(&s, None, 6, 3, None, None).unwrap();
    assert_eq!(a[..], b[..4]);
    let c = setup_episodes(&s, None, 4, 4, None, None).unwrap();
    assert_ne!(a, c);
    let People::Orca(crowd) = &a[0].people else {
        panic!("circle crossing people are ORCA walkers");
    };
    assert!(!crowd.robot_visible());
    let config = robot_config(
        &s,
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        3,
    );
    let runs: Vec<Vec<_>> = (0..2)
        .map(|_| {
            let r = run_episode(&s, &a[1], &config).unwrap();
            r.steps
                .iter()
                .map(|s| (s.state, s.people.clone()))
                .collect()
        })
        .collect();
    assert_eq!(runs[0], runs[1]);
}

#[test]
fn a_bad_layout_parameter_is_an_error_naming_its_key() {
    // (TOML, what the error must name)
    let cases = [
        (
            "[circle_crossing]\nhuman_radius = -0.3\n",
            "circle_crossing.human_radius",
        ),
        (
            "[circle_crossing]\nstart_noise = nan\n",
            "circle_crossing.start_noise",
        ),
        ("[circle_crossing]\nhumans_count = 3\n", "humans_count"),
        (
            "[robot]\ndisc_radius = 0.0\n[circle_crossing]\n",
            "robot.disc_radius",
        ),
        (
            "[orca]\ntime_horizon = 0.0\n[circle_crossing]\n",
            "orca.time_horizon",
        ),
        ("dt = 0.25\n", "circle_crossing"),
    ];
    for (text, key) in cases {
        let err = CrowdScenario::parse("t", text).unwrap_err().to_string();
        assert!(err.contains(key), "{text}: {err}");
    }
}

#[test]
fn crowd_runs_the_built_in_circle_crossing_with_every_measure() {
    let out = run_cli([
        "crowd",
        "--input",
        "circle_crossing",
        "--episodes",
        "2",
        "--predictor",
        "cv,oracle",
        "--json",
    ]);
    let lines = json_lines(out);
    assert_eq!(lines.len(), 2);
    for v in &lines {
        assert_eq!(v["scene"], "circle_crossing");
        let rates: f64 = ["success_rate", "collision_rate", "timeout_rate"]
            .iter()
            .map(|k| v[k].as_f64().unwrap())
            .sum();
        assert!((rates - 1.0).abs() < 1e-12, "{v}");
        for key in [
            "discomfort_share",
            "min_clearance_mean",
            "jerk_mean",
            "path_length_mean",
        ] {
            assert!(v[key].as_f64().unwrap() >= 0.0, "{key}: {v}");
        }
        assert_eq!(v["max_tracked"], 5);
    }
}
