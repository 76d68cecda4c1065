//! CrowdNav's circle crossing (vita-epfl/CrowdNav, `crowd_sim.py`, `env.config`): humans start
//! on a circle with noise and head for the opposite point, while the robot crosses the circle.
//!
//! Episode e draws from stream e of a ChaCha8 generator seeded with the seed, so an episode
//! does not change when the number of episodes does. Each human draws an angle uniformly on the
//! circle and a uniform noise in ±`start_noise` on each axis, start s = R (cos, sin) + noise and
//! goal −s, again until neither s nor −s is closer than the two radii plus `gap` to another
//! agent's (the robot's first) start or goal.

use nalgebra::Vector2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardUniform};
use serde::{Deserialize, Serialize};

use super::{CrowdError, Task, Walker};

/// Draws per human before giving up.
const ATTEMPTS: usize = 1000;

/// The layout's parameters (defaults: CrowdNav's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CircleCrossing {
    /// Number of humans (default 5).
    pub humans: usize,
    /// Their disc radius \[m\] (default 0.3).
    pub human_radius: f64,
    /// Their preferred (and largest) speed \[m/s\] (default 1).
    pub human_speed: f64,
    /// Radius of the circle they start on \[m\] (default 4).
    pub circle_radius: f64,
    /// Half-width of the uniform noise added to each start coordinate \[m\] (default 0.5).
    pub start_noise: f64,
    /// Starts and goals keep the two radii plus this apart \[m\] (default 0.2, CrowdNav's
    /// discomfort distance).
    pub gap: f64,
    /// The robot's start \[m\] (default (0, −4)).
    pub robot_start: [f64; 2],
    /// The robot's goal \[m\] (default (0, 4)).
    pub robot_goal: [f64; 2],
    /// The radius the placement keeps the robot's start and goal clear by \[m\] (default 0.3).
    pub robot_radius: f64,
    /// Time allowed to reach the goal \[s\] (default 25).
    pub time_limit: f64,
    /// Whether the humans see (and avoid) the robot (default false: CrowdNav's invisible robot).
    pub robot_visible: bool,
}

impl Default for CircleCrossing {
    fn default() -> Self {
        Self {
            humans: 5,
            human_radius: 0.3,
            human_speed: 1.0,
            circle_radius: 4.0,
            start_noise: 0.5,
            gap: 0.2,
            robot_start: [0.0, -4.0],
            robot_goal: [0.0, 4.0],
            robot_radius: 0.3,
            time_limit: 25.0,
            robot_visible: false,
        }
    }
}

impl CircleCrossing {
    /// Checks every field of scenario `scenario`.
    ///
    /// # Errors
    /// [`CrowdError::Invalid`] naming the first bad field (`circle_crossing.<key>`).
    pub fn validate(&self, scenario: &str) -> Result<(), CrowdError> {
        let bad = |field: &str, reason: &str| {
            Err(CrowdError::Invalid {
                scenario: scenario.into(),
                field: format!("circle_crossing.{field}"),
                reason: reason.into(),
            })
        };
        for (field, v) in [
            ("human_radius", self.human_radius),
            ("human_speed", self.human_speed),
            ("circle_radius", self.circle_radius),
            ("time_limit", self.time_limit),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(field, "must be finite and > 0");
            }
        }
        for (field, v) in [
            ("start_noise", self.start_noise),
            ("gap", self.gap),
            ("robot_radius", self.robot_radius),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(field, "must be finite and >= 0");
            }
        }
        for (field, p) in [
            ("robot_start", self.robot_start),
            ("robot_goal", self.robot_goal),
        ] {
            if !p.iter().all(|v| v.is_finite()) {
                return bad(field, "must be finite");
            }
        }
        Ok(())
    }

    /// The robot's task: from the start to the goal at time 0 within the time limit.
    pub fn task(&self) -> Task {
        Task {
            start: self.robot_start,
            goal: self.robot_goal,
            start_time: 0.0,
            time_limit: self.time_limit,
        }
    }

    /// The humans of episode `episode` with `seed` (ids 0..n, staying at their goals).
    ///
    /// # Errors
    /// [`CrowdError::Placement`] when a human finds no place in its draws (too many humans for
    /// the circle).
    pub fn walkers(&self, episode: usize, seed: u64) -> Result<Vec<Walker>, CrowdError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(episode as u64);
        let mut u = || -> f64 { StandardUniform.sample(&mut rng) };
        let robot = (
            Vector2::from(self.robot_start),
            Vector2::from(self.robot_goal),
            self.robot_radius,
        );
        let mut placed: Vec<(Vector2<f64>, Vector2<f64>, f64)> = vec![robot];
        for _ in 0..self.humans {
            let mut found = None;
            for _ in 0..ATTEMPTS {
                let angle = u() * std::f64::consts::TAU;
                let noise = Vector2::new(u() - 0.5, u() - 0.5) * (2.0 * self.start_noise);
                let start = Vector2::new(angle.cos(), angle.sin()) * self.circle_radius + noise;
                let goal = -start;
                let clear = placed.iter().all(|(s, g, r)| {
                    let min = self.human_radius + r + self.gap;
                    [start, goal]
                        .iter()
                        .all(|p| (p - s).norm() >= min && (p - g).norm() >= min)
                });
                if clear {
                    found = Some((start, goal));
                    break;
                }
            }
            let (start, goal) = found.ok_or(CrowdError::Placement {
                scene: "circle_crossing".into(),
                episode,
                attempts: ATTEMPTS,
            })?;
            placed.push((start, goal, self.human_radius));
        }
        Ok(placed
            .into_iter()
            .skip(1)
            .enumerate()
            .map(|(id, (start, goal, radius))| Walker {
                id,
                start,
                goal,
                appear: 0.0,
                speed: self.human_speed,
                radius,
                leave_after: None,
            })
            .collect())
    }
}
