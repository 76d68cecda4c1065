//! A generated family of manoeuvring obstacles, to choose settings on (the built-in scenarios are
//! too few for that).

use std::f64::consts::{FRAC_PI_2, PI};

use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::{Motion, ObstacleSpec, Reference, Scenario, Segment};

/// A family of generated scenarios.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScenarioFamily {
    /// Obstacles that switch velocity, turn either way, speed up, slow down, stop and start
    /// ([`manoeuvre_family`]).
    Manoeuvre,
}

impl ScenarioFamily {
    /// `count` scenarios of the family, drawn from `seed`.
    pub fn generate(&self, count: usize, seed: u64) -> Vec<Scenario> {
        match self {
            Self::Manoeuvre => manoeuvre_family(count, seed),
        }
    }
}

/// Seconds of motion a generated obstacle's manoeuvres cover (the paper's 70 steps of 0.1 s,
/// plus the horizon).
const MANOEUVRE_SECONDS: f64 = 8.0;

/// `count` scenarios, scenario i drawn from stream i of a ChaCha8 generator seeded with `seed`
/// (so the first scenarios do not change with `count`), named `manoeuvre_<seed>_<i>` (i in 4 digits, so that the names sort in order).
///
/// Each has the paper's robot (reference y = 2 m at 6 m/s from x = 0, 70 steps of 0.1 s,
/// detection range 20 m) and 1, 2 or 3 obstacles (equally likely), each a disc of radius 2 m:
/// - it heads for a meeting point on the robot's path, the robot's position at a time
///   U(2, 6) s plus U(-3, 3) m on each axis, from the left or the right (equally likely) along
///   a line within ±π/2 of the perpendicular to the path, starting at the distance its
///   initial speed covers by then; its heading is off that line by U(-0.4, 0.4) rad; an
///   obstacle that would start within 8 m of the robot is drawn again;
/// - its motion is, with probability 1/3, piecewise-constant velocities switching after
///   U(0.8, 3) s each, each a speed U(0, 5) m/s (0 with probability 0.15: a stop) and a
///   heading turned by U(-π/2, π/2) from the last; otherwise segments of U(0.5, 2.5) s each
///   that turn at a rate U(-1, 1) rad/s (0 with probability 0.3: straight; the sign is drawn
///   anew per segment), with the speed ramping to U(0.5, 5) m/s (0 with probability 0.15);
///   the initial speed is U(1, 5) m/s in both;
/// - its velocity noise σ is U(0.5, 1.5) m/s per axis (the paper's is 1).
pub fn manoeuvre_family(count: usize, seed: u64) -> Vec<Scenario> {
    (0..count)
        .map(|i| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(i as u64);
            let reference = Reference {
                x0: 0.0,
                y: 2.0,
                speed: 6.0,
            };
            let obstacles = (0..rng.random_range(1..=3))
                .map(|_| manoeuvring_obstacle(&mut rng, &reference))
                .collect();
            Scenario {
                name: format!("manoeuvre_{seed}_{i:04}"),
                steps: 70,
                dt: 0.1,
                detection_range: 20.0,
                reference,
                robot_start: None,
                obstacles,
            }
        })
        .collect()
}

/// Least distance of an obstacle's start from the robot's, m: it must not start on the robot.
const MIN_START_DISTANCE: f64 = 8.0;

fn manoeuvring_obstacle(rng: &mut impl Rng, reference: &Reference) -> ObstacleSpec {
    loop {
        let obstacle = draw_obstacle(rng, reference);
        let start = nalgebra::Vector2::new(obstacle.start[0], obstacle.start[1]);
        if (start - reference.at(0.0)).norm() >= MIN_START_DISTANCE {
            return obstacle;
        }
    }
}

fn draw_obstacle(rng: &mut impl Rng, reference: &Reference) -> ObstacleSpec {
    let meet_time = rng.random_range(2.0..6.0);
    let meet = reference.at(meet_time)
        + nalgebra::Vector2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
    let speed: f64 = rng.random_range(1.0..5.0);
    // From the left (heading down) or the right (heading up), within ±π/2 of straight across.
    let side = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    let line_heading = -side * FRAC_PI_2 + rng.random_range(-FRAC_PI_2..FRAC_PI_2);
    let start =
        meet - nalgebra::Vector2::new(line_heading.cos(), line_heading.sin()) * speed * meet_time;
    let heading = line_heading + rng.random_range(-0.4..0.4);
    let motion = if rng.random_bool(1.0 / 3.0) {
        switching_velocities(rng, heading, speed)
    } else {
        turning_segments(rng, heading, speed)
    };
    ObstacleSpec {
        start: [start.x, start.y],
        motion,
        noise_std: rng.random_range(0.5..1.5),
        radius: 2.0,
    }
}

/// A speed U(`low`, 5) m/s, or 0 with probability 0.15.
fn speed_or_stop(rng: &mut impl Rng, low: f64) -> f64 {
    if rng.random_bool(0.15) {
        0.0
    } else {
        rng.random_range(low..5.0)
    }
}

fn switching_velocities(rng: &mut impl Rng, heading: f64, speed: f64) -> Motion {
    let (mut heading, mut t) = (heading, 0.0);
    let mut velocities = vec![[speed * heading.cos(), speed * heading.sin()]];
    let mut switch_times = Vec::new();
    loop {
        t += rng.random_range(0.8..3.0);
        if t >= MANOEUVRE_SECONDS {
            break;
        }
        heading += rng.random_range(-FRAC_PI_2..FRAC_PI_2);
        let speed = speed_or_stop(rng, 0.0);
        switch_times.push(t);
        velocities.push([speed * heading.cos(), speed * heading.sin()]);
    }
    Motion::PiecewiseConstant {
        switch_times,
        velocities,
    }
}

fn turning_segments(rng: &mut impl Rng, heading: f64, speed: f64) -> Motion {
    let mut segments = Vec::new();
    let mut t = 0.0;
    while t < MANOEUVRE_SECONDS {
        let duration = rng.random_range(0.5..2.5);
        let turn_rate = if rng.random_bool(0.3) {
            0.0
        } else {
            rng.random_range(-1.0..1.0)
        };
        segments.push(Segment {
            duration,
            turn_rate,
            end_speed: speed_or_stop(rng, 0.5),
        });
        t += duration;
    }
    Motion::Segments {
        heading: heading.rem_euclid(2.0 * PI),
        speed,
        segments,
    }
}
