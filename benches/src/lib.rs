//! Inputs for the criterion benchmarks, taken from states that occur in the paper's scenarios.

use leapo_core::planner::PlannerConfig;
use leapo_sim::{
    scenario::{Scenario, obstacle_trajectories},
    settings_loader::settings_file,
};
use nalgebra::Vector2;

/// The first `n + 1` observed centres (time, position) of scenario 1's obstacle, seed `seed`,
/// from the step at which it is first detected: the data a predictor holds `n` steps in.
pub fn circle_observations(seed: u64, n: usize) -> Vec<(f64, Vector2<f64>)> {
    let scenario = Scenario::builtin("circle").expect("built-in scenario");
    let track = &obstacle_trajectories(&scenario, seed, scenario.steps + n)[0];
    let first = (0..track.len())
        .find(|&k| {
            let robot = scenario.reference.at(k as f64 * scenario.dt);
            (track[k] - robot).norm() <= scenario.detection_range
        })
        .unwrap_or(0);
    (first..=first + n)
        .map(|k| (k as f64 * scenario.dt, track[k]))
        .collect()
}

use leapo_core::{
    chance::InflatedObstacle,
    predictor::{Calibration, ObstaclePredictor, Predictor, PredictorSettings},
    robot::RobotState,
};

/// One planning period of scenario 1 (seed 0) at step `k`: the robot on its reference at 6 m/s,
/// the reference r_1..r_H, and `n_obstacles` obstacles predicted by the LEAP-O predictor over
/// horizon `horizon`: the circling obstacle, then copies of it mirrored about the reference and
/// shifted ahead, so that every obstacle is near the robot's path.
pub fn planning_period(
    k: usize,
    horizon: usize,
    n_obstacles: usize,
) -> (RobotState, Vec<Vector2<f64>>, Vec<InflatedObstacle>) {
    let scenario = Scenario::builtin("circle").expect("built-in scenario");
    let dt = scenario.dt;
    let track = &obstacle_trajectories(&scenario, 0, scenario.steps + horizon)[0];
    // The miss floor's boxes, the calibration default when the benches' figures were taken:
    // a change of the default does not move the benches' problems.
    let settings = PredictorSettings {
        horizon,
        calibration: Calibration::MISS_FLOOR,
        ..PredictorSettings::default()
    };
    let mut predictor = ObstaclePredictor::new(settings).expect("valid settings");
    for (j, p) in track.iter().enumerate().take(k + 1) {
        let robot = scenario.reference.at(j as f64 * dt);
        if (p - robot).norm() <= scenario.detection_range {
            predictor.observe(j as f64 * dt, *p).expect("finite data");
        }
    }
    let first = predictor
        .predict()
        .expect("the obstacle is tracked by then")
        .inflate(2.0);
    let reference_y = scenario.reference.y;
    let obstacles = (0..n_obstacles)
        .map(|j| {
            let mirror = j % 2 == 1;
            let shift = Vector2::new(4.0 * (j / 2) as f64, 0.0);
            InflatedObstacle {
                centers: first
                    .centers
                    .iter()
                    .map(|c| {
                        let c = if mirror {
                            Vector2::new(c.x + 3.0, 2.0 * reference_y - c.y)
                        } else {
                            *c
                        };
                        c + shift
                    })
                    .collect(),
                ..first.clone()
            }
        })
        .collect();
    let t = k as f64 * dt;
    let p = scenario.reference.at(t);
    let state = RobotState {
        x: p.x,
        y: p.y,
        theta: 0.0,
        v: scenario.reference.speed,
    };
    let reference = (1..=horizon)
        .map(|i| scenario.reference.at(t + i as f64 * dt))
        .collect();
    (state, reference, obstacles)
}

/// The planner settings named by a replay argument: `default`, `reference`, or a planner TOML
/// file (fields of `PlannerConfig` over the default, read by the settings loader of the command
/// line), with no wall budget.
///
/// # Errors
/// A message naming the file and, for a misspelt key or a bad value, its full path.
pub fn planner_setting(arg: &str) -> Result<PlannerConfig, String> {
    let mut config = match arg {
        "default" => PlannerConfig::default(),
        "reference" => PlannerConfig::reference(),
        path => settings_file(&PlannerConfig::default(), std::path::Path::new(path))
            .map_err(|e| e.to_string())?,
    };
    config.scp.time_budget_ms = f64::INFINITY;
    config.validate().map_err(|e| format!("{arg}: {e}"))?;
    Ok(config)
}

/// A pedestrian-scale planning period: the [`PlannerConfig::pedestrian`] robot heading +x at
/// 1.2 m/s along a straight reference at 1.2 m/s from the origin, at the reference's point of
/// period `period`, and `n` people placed uniformly in the 8 m detection disc around the origin
/// (none within 1 m), each walking at 1.3 m/s in a uniform direction from period 0 on,
/// predicted as constant velocity at the plan's step times with boxes growing by 0.5 m per
/// second from 0.05 m at the first step, radius 0.3 m. Scene `seed`, drawn from its own ChaCha8
/// stream: the first `n` people of a scene are the same for every `n`, and period 1 is period 0
/// one step later.
pub fn crowd_period(
    seed: u64,
    n: usize,
    period: usize,
) -> (
    PlannerConfig,
    RobotState,
    Vec<Vector2<f64>>,
    Vec<InflatedObstacle>,
) {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardUniform};
    let cfg = PlannerConfig::pedestrian();
    let dt = cfg.dt;
    // Seconds from period 0 of the plan's steps: the fine ones, then the coarse ones.
    let times: Vec<f64> = cfg.step_times().map(|t| dt * period as f64 + t).collect();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut u = || -> f64 { StandardUniform.sample(&mut rng) };
    let mut people = Vec::with_capacity(n);
    while people.len() < n {
        let r = 8.0 * u().sqrt();
        let (a, heading) = (std::f64::consts::TAU * u(), std::f64::consts::TAU * u());
        if r < 1.0 {
            continue;
        }
        let p = Vector2::new(r * a.cos(), r * a.sin());
        let v = 1.3 * Vector2::new(heading.cos(), heading.sin());
        people.push(InflatedObstacle {
            centers: times.iter().map(|&t| p + v * t).collect(),
            half_widths: times
                .iter()
                .map(|&t| Vector2::repeat(0.5 * (t - dt * period as f64)))
                .collect(),
            radius: 0.3,
        });
    }
    let reference = times.iter().map(|&t| Vector2::new(1.2 * t, 0.0)).collect();
    let state = RobotState::new(1.2 * dt * period as f64, 0.0, 0.0, 1.2);
    (cfg, state, reference, people)
}
