//! Tests of the ORCA crowd: people avoid each other and a visible robot, recorded people as
//! walkers.

use leapo_core::robot::BicycleModel;
use leapo_sim::{
    PredictorKind,
    crowd::{
        CollisionKind, CrowdScenario, EpisodeSetup, OrcaCrowd, OrcaSettings, People, Recording,
        RobotDisc, Task, Walker, run_episode,
    },
};
use nalgebra::Vector2;

use super::{robot_config, track_lines, two_walkers, write_recording};

fn walker(id: usize, start: (f64, f64), goal: (f64, f64)) -> Walker {
    Walker {
        id,
        start: Vector2::new(start.0, start.1),
        goal: Vector2::new(goal.0, goal.1),
        appear: 0.0,
        speed: 1.0,
        radius: 0.3,
        leave_after: None,
    }
}

fn standing_robot() -> RobotDisc {
    RobotDisc {
        position: Vector2::zeros(),
        velocity: Vector2::zeros(),
        radius: 0.3,
    }
}

/// Steps `crowd` for `seconds` by 0.25 s; the smallest centre distance between walkers 0 and
/// 1 (∞ with one walker) and to the robot, and where everybody ends.
fn walk(crowd: &mut OrcaCrowd, seconds: f64, robot: &RobotDisc) -> (f64, f64, Vec<Vector2<f64>>) {
    let (mut between, mut to_robot) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..(seconds / 0.25) as usize {
        crowd.step(0.25, robot);
        let p = crowd.present();
        if p.len() > 1 {
            between = between.min((p[0].position - p[1].position).norm());
        }
        for q in &p {
            to_robot = to_robot.min((q.position - robot.position).norm());
        }
    }
    let ends = crowd.present().iter().map(|p| p.position).collect();
    (between, to_robot, ends)
}

#[test]
fn orca_people_avoid_each_other_and_reach_their_goals() {
    // Head-on along y = 5, far from the robot: walking straight they would pass through each
    // other.
    let walkers = vec![
        walker(0, (-4.0, 5.0), (4.0, 5.0)),
        walker(1, (4.0, 5.0), (-4.0, 5.0)),
    ];
    let mut crowd = OrcaCrowd::new(walkers, OrcaSettings::default(), false);
    let (between, _, ends) = walk(&mut crowd, 20.0, &standing_robot());
    assert!(between >= 0.6 - 1e-3, "{between}");
    assert!((ends[0] - Vector2::new(4.0, 5.0)).norm() < 0.05, "{ends:?}");
    assert!(
        (ends[1] - Vector2::new(-4.0, 5.0)).norm() < 0.05,
        "{ends:?}"
    );
}

#[test]
fn orca_people_avoid_a_visible_robot_and_walk_through_an_invisible_one() {
    // Slightly off the robot's centre: exactly head-on, ORCA has no side to choose and stops.
    let walkers = vec![walker(0, (-4.0, 0.1), (4.0, 0.1))];
    let mut visible = OrcaCrowd::new(walkers.clone(), OrcaSettings::default(), true);
    let (_, clearance, ends) = walk(&mut visible, 20.0, &standing_robot());
    assert!(clearance >= 0.6 - 1e-3, "{clearance}");
    assert!((ends[0] - Vector2::new(4.0, 0.1)).norm() < 0.05, "{ends:?}");
    let mut invisible = OrcaCrowd::new(walkers, OrcaSettings::default(), false);
    let (_, clearance, _) = walk(&mut invisible, 20.0, &standing_robot());
    // Straight through, 0.1 m off the robot's centre.
    assert!(clearance < 0.1 + 1e-6, "{clearance}");
}

#[test]
fn a_visible_robot_on_a_walkers_way_in_holds_them_back_and_an_invisible_one_does_not() {
    // Due at 0.5 s, 0.5 m from the robot's centre: their discs would overlap.
    let late = Walker {
        appear: 0.5,
        ..walker(0, (0.5, 0.0), (4.0, 0.0))
    };
    let mut robot = standing_robot();
    let mut visible = OrcaCrowd::new(vec![late.clone()], OrcaSettings::default(), true);
    let mut invisible = OrcaCrowd::new(vec![late], OrcaSettings::default(), false);
    for _ in 0..4 {
        visible.step(0.25, &robot);
        invisible.step(0.25, &robot);
    }
    assert!(visible.present().is_empty(), "entered into the robot");
    assert_eq!(invisible.present().len(), 1);
    // The robot drives off at 1 m/s along -x: once the way in is a second of its travel clear
    // (gap >= 1 m, centre 1.6 m from the start), the walker enters.
    robot.velocity = Vector2::new(-1.0, 0.0);
    let mut entered = None;
    for k in 1..=12 {
        visible.step(0.25, &robot);
        robot.position += robot.velocity * 0.25;
        if entered.is_none() && !visible.present().is_empty() {
            entered = Some(k);
            let gap = (Vector2::new(0.5, 0.0) - robot.position).norm() - 0.6;
            assert!(gap >= 1.0 - 1e-9, "entered with a gap of {gap} m");
        }
    }
    assert!(entered.is_some(), "never entered");
}

#[test]
fn recorded_people_become_walkers_from_their_first_position_and_time() {
    let path = two_walkers("orca_from.txt");
    let mut text = std::fs::read_to_string(&path).unwrap();
    // Person 3 walks 4 m in 4 s from frame 100 (t = 4 s).
    let late: Vec<(f64, f64)> = (0..=10).map(|k| (10.0, 0.4 * k as f64)).collect();
    text += &track_lines(3, 100, &late);
    let path = write_recording("orca_from_3.txt", &text);
    let recording = Recording::load(&path, 0.4, None).unwrap();
    let crowd =
        OrcaCrowd::from_recording(&recording, 2.0, 30.0, 0.3, OrcaSettings::default(), true);
    let w = crowd.walkers();
    assert_eq!(w.len(), 3);
    // Already walking at the clock: from their recorded position then, at 0.5 m/s.
    assert_eq!(w[0].appear, 0.0);
    assert!(
        (w[0].start - Vector2::new(1.0, 3.0)).norm() < 1e-9,
        "{:?}",
        w[0]
    );
    assert!((w[0].goal - Vector2::new(20.0, 3.0)).norm() < 1e-9);
    assert!((w[0].speed - 0.5).abs() < 1e-9);
    assert!((w[2].appear - 2.0).abs() < 1e-9 && (w[2].speed - 1.0).abs() < 1e-9);
    assert_eq!(w[2].leave_after, Some(6.0));
    // Only the first two are present before person 3's first time.
    assert_eq!(crowd.present().len(), 2);
}

/// A disc robot that cannot move faster than 0.05 m/s, facing a walker 4 m ahead on its line.
fn stuck_robot_episode(visible: bool) -> leapo_sim::crowd::EpisodeMetrics {
    let mut scenario = CrowdScenario::circle_crossing();
    scenario.robot.model = Some(BicycleModel {
        v_max: 0.05,
        ..scenario.robot.planner_config().model
    });
    let walkers = vec![walker(0, (4.0, 0.0), (-4.0, 0.0))];
    let setup = EpisodeSetup {
        task: Task {
            start: [0.0, 0.0],
            goal: [8.0, 0.0],
            start_time: 0.0,
            time_limit: 10.0,
        },
        people: People::Orca(OrcaCrowd::new(walkers, OrcaSettings::default(), visible)),
    };
    let config = robot_config(
        &scenario,
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        0,
    );
    run_episode(&scenario, &setup, &config).unwrap().metrics
}

#[test]
fn an_invisible_robot_standing_on_a_path_is_walked_into_at_rest_and_a_visible_one_is_not() {
    let m = stuck_robot_episode(false);
    assert!(m.collided, "{m:?}");
    assert!(m.collision_kinds.contains(&CollisionKind::AtRest), "{m:?}");
    assert!(
        m.collision_kinds.contains(&CollisionKind::PersonClosed),
        "{m:?}"
    );
    assert!(
        !m.collision_kinds.contains(&CollisionKind::Appeared),
        "{m:?}"
    );
    assert!(!CollisionKind::avoidable(&m.collision_kinds));
    let m = stuck_robot_episode(true);
    assert!(!m.collided, "{m:?}");
}
