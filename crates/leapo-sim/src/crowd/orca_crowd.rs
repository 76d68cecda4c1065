//! People who react: every walker is an ORCA agent (`dodgy_2d`, a port of RVO2) that heads for
//! its goal and avoids the others and, when visible, the robot.
//!
//! `dodgy_2d`'s own `Simulator` is not used: its neighbour query keeps the agents *beyond* the
//! query distance (0.5.5), so the neighbours are chosen here, nearest first.
//!
//! People who see the robot do not step into it: a walker whose time to appear has come waits
//! while their first position is within `ENTRY_SECONDS` of the robot's travel (or overlaps it
//! at rest), and enters once it is clear. A recorded person who appears on top of the robot is
//! an artefact of replaying a recording the robot was not in; as a reactive person they would
//! wait at the door. An invisible robot does not hold anyone back.

use std::borrow::Cow;

use dodgy_2d::{Agent, AvoidanceOptions, Vec2};
use nalgebra::Vector2;

use super::{OrcaSettings, Person, Recording, Walker};

/// A walker within this of their goal has reached it \[m\].
const AT_GOAL: f64 = 0.05;

/// A visible robot holds a walker back while their first position is within this many seconds
/// of its travel, beyond contact (the crowd's `appeared` label counts contacts within 1 s of
/// being seen as unavoidable) \[s\].
const ENTRY_SECONDS: f64 = 1.0;

/// The robot as the people see it: a disc moving at a constant velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotDisc {
    /// Centre \[m\].
    pub position: Vector2<f64>,
    /// Velocity \[m/s\].
    pub velocity: Vector2<f64>,
    /// Radius \[m\].
    pub radius: f64,
}

/// Where a walker is in their walk.
#[derive(Debug, Clone, PartialEq)]
enum Phase {
    Waiting,
    Walking(Agent),
    Left,
}

/// The ORCA crowd of one episode at its current time.
#[derive(Debug, Clone, PartialEq)]
pub struct OrcaCrowd {
    walkers: Vec<Walker>,
    phases: Vec<Phase>,
    time: f64,
    settings: OrcaSettings,
    robot_visible: bool,
}

fn to_vec2(v: Vector2<f64>) -> Vec2 {
    Vec2::new(v.x as f32, v.y as f32)
}

fn from_vec2(v: Vec2) -> Vector2<f64> {
    Vector2::new(f64::from(v.x), f64::from(v.y))
}

fn agent(position: Vector2<f64>, velocity: Vector2<f64>, radius: f64) -> Agent {
    Agent {
        position: to_vec2(position),
        velocity: to_vec2(velocity),
        radius: radius as f32,
        // Every agent, the robot too, is assumed to take half of each avoidance (CrowdNav's
        // ORCA humans assume the same of its robot).
        avoidance_responsibility: 1.0,
    }
}

impl OrcaCrowd {
    /// `walkers` at episode time 0; the people see the robot when `robot_visible`.
    pub fn new(walkers: Vec<Walker>, settings: OrcaSettings, robot_visible: bool) -> Self {
        let phases = vec![Phase::Waiting; walkers.len()];
        let mut crowd = Self {
            walkers,
            phases,
            time: 0.0,
            settings,
            robot_visible,
        };
        crowd.appear(None);
        crowd
    }

    /// The recording's people from recording time `clock` for `duration` seconds: a track that
    /// starts in that window starts at its first position and time, one already walking at
    /// `clock` at its recorded position then; each heads for the track's last position at the
    /// track's mean speed and leaves there once the track has ended. Every id is the track's
    /// index.
    pub fn from_recording(
        recording: &Recording,
        clock: f64,
        duration: f64,
        radius: f64,
        settings: OrcaSettings,
        robot_visible: bool,
    ) -> Self {
        let step = recording.step;
        let walkers = recording
            .tracks
            .iter()
            .enumerate()
            .filter(|(_, t)| t.end(step) >= clock && t.start <= clock + duration)
            .filter_map(|(id, t)| {
                let start = t.position_at(clock.max(t.start), step)?;
                let goal = *t.positions.last()?;
                let length: f64 = t.positions.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
                let span = t.end(step) - t.start;
                Some(Walker {
                    id,
                    start,
                    goal,
                    appear: (t.start - clock).max(0.0),
                    speed: if span > 0.0 { length / span } else { 0.0 },
                    radius,
                    leave_after: Some(t.end(step) - clock),
                })
            })
            .collect();
        Self::new(walkers, settings, robot_visible)
    }

    /// Whether the people see the robot.
    pub fn robot_visible(&self) -> bool {
        self.robot_visible
    }

    /// The walkers.
    pub fn walkers(&self) -> &[Walker] {
        &self.walkers
    }

    /// Every walker present now.
    pub fn present(&self) -> Vec<Person> {
        self.walkers
            .iter()
            .zip(&self.phases)
            .filter_map(|(w, phase)| match phase {
                Phase::Walking(a) => Some(Person {
                    id: w.id,
                    position: from_vec2(a.position),
                    velocity: from_vec2(a.velocity),
                    radius: w.radius,
                }),
                _ => None,
            })
            .collect()
    }

    /// Walkers whose time has come enter, unless `robot` (visible, now) stands on their way in.
    fn appear(&mut self, robot: Option<&RobotDisc>) {
        let blocked = |w: &Walker| {
            robot.is_some_and(|r| {
                let gap = (w.start - r.position).norm() - r.radius - w.radius;
                gap < ENTRY_SECONDS * r.velocity.norm() || gap <= 0.0
            })
        };
        for (w, phase) in self.walkers.iter().zip(&mut self.phases) {
            if *phase == Phase::Waiting && w.appear <= self.time + 1e-9 && !blocked(w) {
                *phase = Phase::Walking(agent(w.start, Vector2::zeros(), w.radius));
            }
        }
    }

    /// Moves every walker by `dt` seconds: each takes ORCA's velocity nearest its preferred one
    /// (towards the goal at its speed, slowing to arrive), avoiding its nearest neighbours and
    /// `robot` when visible. Walkers appear (where a visible robot, moved on at its velocity,
    /// leaves room) and leave at the new time.
    pub fn step(&mut self, dt: f64, robot: &RobotDisc) {
        let robot_agent = agent(robot.position, robot.velocity, robot.radius);
        let options = AvoidanceOptions {
            obstacle_margin: 0.0,
            time_horizon: self.settings.time_horizon as f32,
            obstacle_time_horizon: self.settings.time_horizon as f32,
        };
        let agents: Vec<Option<&Agent>> = self
            .phases
            .iter()
            .map(|p| match p {
                Phase::Walking(a) => Some(a),
                _ => None,
            })
            .collect();
        let reach = self.settings.neighbour_distance as f32;
        let velocities: Vec<Option<Vec2>> = agents
            .iter()
            .zip(&self.walkers)
            .enumerate()
            .map(|(i, (a, w))| {
                let a = (*a)?;
                if w.speed <= 0.0 {
                    // A recorded person who stood still stays put.
                    return Some(Vec2::ZERO);
                }
                let mut near: Vec<(f32, &Agent)> = agents
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .filter_map(|(_, b)| b.map(|b| (a.position.distance(b.position), b)))
                    .chain(
                        self.robot_visible
                            .then(|| (a.position.distance(robot_agent.position), &robot_agent)),
                    )
                    .filter(|(d, _)| *d <= reach)
                    .collect();
                near.sort_by(|x, y| x.0.total_cmp(&y.0));
                near.truncate(self.settings.max_neighbours);
                let neighbours: Vec<Cow<'_, Agent>> =
                    near.into_iter().map(|(_, b)| Cow::Borrowed(b)).collect();
                let to_goal = w.goal - from_vec2(a.position);
                let preferred = if to_goal.norm() <= w.speed * dt {
                    to_goal / dt
                } else {
                    to_goal.normalize() * w.speed
                };
                let v = a.compute_avoiding_velocity(
                    &neighbours,
                    &[],
                    to_vec2(preferred),
                    w.speed as f32,
                    dt as f32,
                    &options,
                );
                Some(if v.is_finite() { v } else { Vec2::ZERO })
            })
            .collect();
        self.time += dt;
        for ((phase, w), v) in self.phases.iter_mut().zip(&self.walkers).zip(velocities) {
            if let (Phase::Walking(a), Some(v)) = (&mut *phase, v) {
                a.velocity = v;
                a.position += v * dt as f32;
                let arrived = (from_vec2(a.position) - w.goal).norm() <= AT_GOAL;
                if arrived && w.leave_after.is_some_and(|l| self.time >= l - 1e-9) {
                    *phase = Phase::Left;
                }
            }
        }
        let moved = RobotDisc {
            position: robot.position + robot.velocity * dt,
            ..*robot
        };
        self.appear(self.robot_visible.then_some(&moved));
    }

    /// The positions of the walkers present now at times iτ, i = 1..=`horizon`, from a copy
    /// stepped every `dt` seconds with the robot moving at its constant velocity (exact for an
    /// invisible robot); a walker who leaves holds their last position.
    pub fn futures(
        &self,
        horizon: usize,
        tau: f64,
        dt: f64,
        robot: &RobotDisc,
    ) -> Vec<(usize, Vec<Vector2<f64>>)> {
        let present = self.present();
        let mut copy = self.clone();
        let mut robot = *robot;
        // Positions at 0, dt, 2 dt, ... by walker.
        let steps = ((horizon as f64 * tau) / dt).ceil() as usize + 1;
        let mut samples: Vec<Vec<Vector2<f64>>> =
            present.iter().map(|p| vec![p.position]).collect();
        for _ in 0..steps {
            copy.step(dt, &robot);
            robot.position += robot.velocity * dt;
            let now = copy.present();
            for (p, s) in present.iter().zip(&mut samples) {
                let last = *s.last().expect("one sample at least");
                s.push(
                    now.iter()
                        .find(|q| q.id == p.id)
                        .map_or(last, |q| q.position),
                );
            }
        }
        present
            .iter()
            .zip(samples)
            .map(|(p, s)| {
                let at = |time: f64| {
                    let x = time / dt;
                    let k = (x.floor() as usize).min(s.len() - 2);
                    let f = (x - k as f64).clamp(0.0, 1.0);
                    s[k] + (s[k + 1] - s[k]) * f
                };
                (p.id, (1..=horizon).map(|i| at(i as f64 * tau)).collect())
            })
            .collect()
    }
}
