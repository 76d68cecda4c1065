//! Tests of a crowd episode: people on and across the path avoided, collision kinds, the oracle.

use leapo_sim::{
    PredictorKind,
    crowd::{CollisionKind, CrowdScenario, EpisodeRecord, Recording, Task, run_episode},
};

use super::{replay, robot_config, track_lines, write_recording};

fn run(name: &str, text: &str, task: Task) -> EpisodeRecord {
    let path = write_recording(name, text);
    let scenario = CrowdScenario::around(&path);
    let recording = Recording::load(&path, 0.4, None).unwrap();
    let config = robot_config(
        &scenario,
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Lds),
        0,
    );
    run_episode(&scenario, &replay(&recording, &task), &config).unwrap()
}

fn along_x(time_limit: f64) -> Task {
    Task {
        start: [0.0, 0.0],
        goal: [10.0, 0.0],
        start_time: 0.0,
        time_limit,
    }
}

#[test]
fn a_person_standing_on_the_path_is_avoided() {
    // Standing at (5, 0), on the reference, for 40 s.
    let text = track_lines(1, 0, &vec![(5.0, 0.0); 101]);
    let r = run("standing.txt", &text, along_x(25.0));
    let m = &r.metrics;
    assert!(!m.collided, "{m:?}");
    // The plan's required margin is 0.1 m beyond the disc.
    assert!(m.min_clearance > 0.05, "{}", m.min_clearance);
    // It did drive towards the person (who stands 4.7 m from the robot's front), so the margin
    // was the planner's doing; how close it stops depends on the person's predicted box.
    assert!(m.min_clearance < 1.5 && m.path_length > 3.0, "{m:?}");
}

#[test]
fn a_person_crossing_the_path_is_avoided() {
    // Walking +y at 1.25 m/s along x = 4, at y = 0 after 4 s: where the robot is then on a
    // straight drive at its reference speed.
    let positions: Vec<(f64, f64)> = (0..=30).map(|k| (4.0, -5.0 + 0.5 * k as f64)).collect();
    let text = track_lines(1, 0, &positions);
    let r = run("crossing.txt", &text, along_x(25.0));
    let m = &r.metrics;
    assert!(m.reached && !m.collided, "{m:?}");
    assert!(m.min_clearance > 0.0, "{}", m.min_clearance);
}

#[test]
fn replayed_people_are_tracked_only_while_their_tracks_last() {
    // Person 1 walks beside the path from 0 to 2 s; person 2 from 2.4 to 4.4 s.
    let first: Vec<(f64, f64)> = (0..=5).map(|k| (1.0 + 0.4 * k as f64, 3.0)).collect();
    let second: Vec<(f64, f64)> = (0..=5).map(|k| (4.0 + 0.4 * k as f64, -3.0)).collect();
    let text = track_lines(1, 0, &first) + &track_lines(2, 60, &second);
    let r = run("appear.txt", &text, along_x(8.0));
    let tracked_at = |t: f64| -> Vec<u64> {
        let s = r.steps.iter().find(|s| (s.time - t).abs() < 1e-9).unwrap();
        s.boxes.iter().map(|(id, _)| *id).collect()
    };
    assert_eq!(tracked_at(0.0), vec![0]);
    assert_eq!(tracked_at(1.9), vec![0]);
    assert!(tracked_at(2.2).is_empty());
    assert_eq!(tracked_at(2.5), vec![1]);
    assert!(tracked_at(4.5).is_empty());
    for s in &r.steps {
        for (id, _) in &s.boxes {
            assert!(
                s.people.iter().any(|p| p.0 as u64 == *id),
                "t {}: {id} tracked but absent",
                s.time
            );
        }
    }
}

#[test]
fn a_person_who_appears_on_the_robot_is_a_collision_of_kind_appeared() {
    // A track that starts overlapping the robot's front at t = 0 and stays.
    let text = track_lines(1, 0, &vec![(0.5, 0.0); 20]);
    let r = run("appears.txt", &text, along_x(5.0));
    let m = &r.metrics;
    assert!(m.collided, "{m:?}");
    assert!(
        m.collision_kinds.contains(&CollisionKind::Appeared),
        "{m:?}"
    );
}

#[test]
fn the_oracle_runs_an_episode_among_recorded_people() {
    let positions: Vec<(f64, f64)> = (0..=30).map(|k| (4.0, -5.0 + 0.5 * k as f64)).collect();
    let path = write_recording("oracle_episode.txt", &track_lines(1, 0, &positions));
    let scenario = CrowdScenario::around(&path);
    let recording = Recording::load(&path, 0.4, None).unwrap();
    let config = robot_config(&scenario, PredictorKind::Oracle, 0);
    let r = run_episode(&scenario, &replay(&recording, &along_x(25.0)), &config).unwrap();
    let m = &r.metrics;
    assert!(
        m.reached && !m.collided && m.collision_kinds.is_empty(),
        "{m:?}"
    );
    // Its boxes are the person's future positions, not a spread around the present one.
    let s = r.steps.iter().find(|s| !s.boxes.is_empty()).unwrap();
    let (_, b) = &s.boxes[0];
    assert!(b.half_widths.iter().all(|d| d.norm() < 1e-9));
    assert!(b.centers[7].y - b.centers[0].y > 0.8, "{:?}", b.centers);
}

#[test]
fn a_plan_step_longer_than_the_period_looks_further_ahead_and_a_bad_one_is_named() {
    let positions: Vec<(f64, f64)> = (0..=30).map(|k| (4.0, -5.0 + 0.5 * k as f64)).collect();
    let path = write_recording("plan_step.txt", &track_lines(1, 0, &positions));
    let mut scenario = CrowdScenario::around(&path);
    scenario.plan_step = Some(0.25);
    let recording = Recording::load(&path, 0.4, None).unwrap();
    let config = robot_config(
        &scenario,
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Lds),
        0,
    );
    let r = run_episode(&scenario, &replay(&recording, &along_x(25.0)), &config).unwrap();
    // r_1 is 1.2 m/s x 0.25 s ahead, r_H 2 s ahead; the robot still moves every 0.1 s.
    let first = &r.steps[0];
    assert!(
        (first.reference[0].x - 0.3).abs() < 1e-9,
        "{:?}",
        first.reference
    );
    assert!(
        (first.reference[7].x - 2.4).abs() < 1e-9,
        "{:?}",
        first.reference
    );
    assert!((r.steps[1].time - 0.1).abs() < 1e-12);
    assert!(r.metrics.reached && !r.metrics.collided, "{:?}", r.metrics);

    scenario.plan_step = Some(-0.1);
    let err = scenario.validate().unwrap_err().to_string();
    assert!(err.contains("plan_step"), "{err}");
}
