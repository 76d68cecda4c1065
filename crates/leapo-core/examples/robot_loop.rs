//! A complete robot control loop on `leapo_core::runtime::Navigator`, with a toy world of its
//! own: the car-like robot drives along y = 2 at 6 m/s while two pedestrians cross its path.
//!
//! The perception is imperfect the way a robot's is: each detection is stamped 30 ms before the
//! control period that receives it, one pedestrian is missed now and then, and one control
//! period is skipped (the loop overran). The navigator handles all of that inside `step`.
//!
//! `cargo run --release -p leapo-core --example robot_loop`

use leapo_core::{
    planner::box_clearance,
    robot::RobotState,
    runtime::{InputSource, Navigator, NavigatorSettings, TrackedObject},
};
use nalgebra::Vector2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A pedestrian of the toy world: a start, a walking velocity, a disc radius.
struct Pedestrian {
    id: u64,
    start: Vector2<f64>,
    velocity: Vector2<f64>,
    radius: f64,
}

impl Pedestrian {
    fn at(&self, t: f64) -> Vector2<f64> {
        self.start + self.velocity * t
    }
}

fn main() -> Result<(), leapo_core::Error> {
    let mut nav = Navigator::new(NavigatorSettings::default())?;
    let (h, dt) = (nav.horizon(), nav.dt());
    let model = nav.settings().planner.model;
    let shape = nav.settings().planner.shape;
    let pedestrians = [
        Pedestrian {
            id: 11,
            start: Vector2::new(24.0, -6.0),
            velocity: Vector2::new(0.0, 1.6),
            radius: 0.6,
        },
        Pedestrian {
            id: 12,
            start: Vector2::new(40.0, 9.0),
            velocity: Vector2::new(-0.5, -1.4),
            radius: 0.6,
        },
    ];
    let latency = 0.03;
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut state = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let mut counts = [0usize; 3];
    let mut min_gap = f64::INFINITY;
    let periods = 80;
    for k in 0..periods {
        let now = k as f64 * dt;
        // The world: the exact clearance of the robot's rectangle to each pedestrian's disc.
        for p in &pedestrians {
            let gap = box_clearance(&shape, &state, &p.at(now), &Vector2::zeros(), p.radius);
            min_gap = min_gap.min(gap);
        }
        // Period 37 is skipped: the robot keeps its last input for two periods.
        if k == 37 {
            continue;
        }
        // Perception: detections within 25 m, 30 ms old; pedestrian 12 is missed 20 % of
        // the time.
        let seen = now - latency;
        let objects: Vec<TrackedObject> = pedestrians
            .iter()
            .filter(|p| (p.at(seen) - state.position()).norm() <= 25.0)
            .filter(|p| p.id != 12 || rng.random::<f64>() >= 0.2)
            .map(|p| TrackedObject {
                id: p.id,
                time: seen,
                position: p.at(seen),
                radius: p.radius,
            })
            .collect();
        let reference: Vec<Vector2<f64>> = (1..=h)
            .map(|i| Vector2::new(6.0 * (now + i as f64 * dt), 2.0))
            .collect();
        let decision = nav.step(now, &state, &reference, &objects)?;
        counts[match decision.source {
            InputSource::Plan => 0,
            InputSource::Recovery => 1,
            InputSource::Fallback => 2,
        }] += 1;
        for (id, e) in &decision.predictor_failures {
            println!("t = {now:.1} s: track {id} on its constant-velocity fallback: {e}");
        }
        // Apply the input until the next period (two, after the skipped one).
        let hold = if k == 36 { 2 } else { 1 };
        for _ in 0..hold {
            state = model.step_rk4(&state, &decision.input, dt, 10);
        }
    }
    println!(
        "{periods} periods: {} planned, {} recovery, {} fallback; tracks at the end {:?}",
        counts[0],
        counts[1],
        counts[2],
        nav.tracked_ids()
    );
    println!(
        "closest approach of the robot to a pedestrian: {min_gap:.2} m; robot at ({:.1}, {:.1})",
        state.x, state.y
    );
    if min_gap < 0.0 {
        eprintln!("collision");
        std::process::exit(1);
    }
    Ok(())
}
