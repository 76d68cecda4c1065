//! One episode: the robot's navigator among the crowd, from the start until the goal is
//! reached or the time limit passes, and its measures.
//!
//! Per control period k (t = k dt from the episode's start): every person present then is
//! placed (replayed: at their interpolated recorded position; ORCA: where the simulation has
//! them); the exact clearance of the robot's footprint to each person's disc is measured; the
//! goal test is made; each person within the detection range is observed by the navigator (a
//! person no longer observed is forgotten at once, as by a perception that reports lost
//! tracks); the navigator plans towards the task's goal (H steps of the scenario's plan step
//! τ, along its coarse route when it routes); then the robot moves by RK4 on the continuous
//! model for one period, following its plan when τ is shorter ([`follow_decision`]), while
//! ORCA people take one ORCA step, seeing the robot (when visible) where it was at t.

use std::{
    collections::BTreeMap,
    sync::{Arc, RwLock},
};

use leapo_core::{
    chance::InflatedObstacle,
    planner::Plan,
    predictor::Predictor,
    robot::{RobotInput, RobotState},
    runtime::{Decision, Goal, InputSource, Navigator, PredictorFactory, TrackedObject},
};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::{
    CollisionKind, CrowdOracle, CrowdScenario, EpisodeSetup, People, Person, RobotDisc,
    SharedFutures, Task, follow_decision,
};
use crate::{
    closed_loop::{LoopConfig, RunError},
    percentiles::Percentiles,
};

/// One period of an episode, for pictures and logs.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeStep {
    /// Time since the episode's start \[s\].
    pub time: f64,
    /// The robot's state.
    pub state: RobotState,
    /// Every person present: (track index, position, whether the navigator tracks them).
    pub people: Vec<(usize, Vector2<f64>, bool)>,
    /// The period's reference r_1..r_H (empty at the last step).
    pub reference: Vec<Vector2<f64>>,
    /// The plan (none at the last step).
    pub plan: Option<Plan>,
    /// The input applied (zero at the last step).
    pub input: RobotInput,
    /// Whether the recovery mode chose the input.
    pub recovery: bool,
    /// Exact clearance of the robot's rectangle to the nearest person's disc \[m\] (∞ with
    /// nobody present).
    pub clearance: f64,
    /// The tracked people's predicted boxes the navigator planned around, by id.
    pub boxes: Vec<(u64, InflatedObstacle)>,
}

/// What one episode measured.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeMetrics {
    /// The task.
    pub task: Task,
    /// Whether the robot reached the goal within the time limit.
    pub reached: bool,
    /// Whether the robot's footprint overlapped a person's disc at any step.
    pub collided: bool,
    /// Every kind of the first collision, judged at its first step (empty without a
    /// collision).
    pub collision_kinds: Vec<CollisionKind>,
    /// Reached and never collided.
    pub success: bool,
    /// Seconds to the goal, when reached.
    pub time_to_goal: Option<f64>,
    /// Length of the driven path \[m\].
    pub path_length: f64,
    /// Steps in collision.
    pub collision_steps: usize,
    /// Steps measured (every period and the last step).
    pub steps: usize,
    /// Steps with the robot closer than the scenario's discomfort distance to a person's disc
    /// (collisions included).
    pub discomfort_steps: usize,
    /// Mean magnitude of the robot's jerk, the third difference of its position over the
    /// control period \[m/s³\] (0 over fewer than four steps).
    pub jerk_mean: f64,
    /// Smallest exact clearance to any person \[m\] (∞ with nobody present, which JSON
    /// writes as null).
    #[serde(deserialize_with = "infinite_if_null")]
    pub min_clearance: f64,
    /// Time with some person's disc within the personal space of the robot's rectangle \[s\].
    pub intrusion_s: f64,
    /// Control periods planned.
    pub periods: usize,
    /// Largest number of people tracked at once.
    pub max_tracked: usize,
    /// Periods in which the recovery mode chose the input.
    pub recoveries: usize,
    /// Periods whose plan was a fallback.
    pub fallbacks: usize,
    /// Periods per plan status name.
    pub statuses: BTreeMap<String, usize>,
    /// Planner wall time of each period \[ms\].
    #[serde(skip)]
    pub plan_ms: Vec<f64>,
    /// Their summary.
    pub plan_ms_summary: Percentiles,
}

/// A clearance read back from JSON, where ∞ was written as null.
fn infinite_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
}

impl EpisodeMetrics {
    /// The measures before the first period of `task`.
    fn start(task: &Task) -> Self {
        Self {
            task: task.clone(),
            reached: false,
            collided: false,
            collision_kinds: Vec::new(),
            success: false,
            time_to_goal: None,
            path_length: 0.0,
            collision_steps: 0,
            steps: 0,
            discomfort_steps: 0,
            jerk_mean: 0.0,
            min_clearance: f64::INFINITY,
            intrusion_s: 0.0,
            periods: 0,
            max_tracked: 0,
            recoveries: 0,
            fallbacks: 0,
            statuses: BTreeMap::new(),
            plan_ms: Vec::new(),
            plan_ms_summary: Percentiles::of(Vec::new()),
        }
    }

    /// Counts one step's clearance to the nearest person.
    fn measure(&mut self, clearance: f64, scenario: &CrowdScenario) {
        let (personal_space, dt) = (scenario.personal_space, scenario.dt);
        self.steps += 1;
        self.min_clearance = self.min_clearance.min(clearance);
        if clearance < 0.0 {
            self.collision_steps += 1;
        }
        if clearance < scenario.discomfort_distance {
            self.discomfort_steps += 1;
        }
        if clearance < personal_space {
            self.intrusion_s += dt;
        }
    }

    /// Counts one period's decision.
    fn count(&mut self, decision: &Decision) {
        self.periods += 1;
        self.max_tracked = self.max_tracked.max(decision.obstacles.len());
        self.plan_ms
            .push(decision.plan.solve_time.as_secs_f64() * 1e3);
        *self
            .statuses
            .entry(decision.plan.status.name().to_string())
            .or_default() += 1;
        self.fallbacks += usize::from(decision.plan.is_fallback());
        self.recoveries += usize::from(decision.source == InputSource::Recovery);
    }
}

/// The people within detection range of the robot at `t`, as the perception reports them; a
/// person no longer reported is forgotten at once (as the closed loop forgets an obstacle that
/// leaves the range), so that a track that ended does not linger as a growing box.
fn perceive(
    navigator: &mut Navigator<dyn Predictor>,
    people: &[Person],
    state: &RobotState,
    scenario: &CrowdScenario,
    t: f64,
) -> Vec<TrackedObject> {
    let observed: Vec<TrackedObject> = people
        .iter()
        .filter(|p| (p.position - state.position()).norm() <= scenario.detection_range)
        .map(|p| TrackedObject {
            id: p.id as u64,
            time: t,
            position: p.position,
            radius: p.radius,
        })
        .collect();
    for id in navigator.tracked_ids() {
        if !observed.iter().any(|o| o.id == id) {
            navigator.forget(id);
        }
    }
    observed
}

/// The robot's velocity vector at `state` \[m/s\].
fn velocity(state: &RobotState) -> Vector2<f64> {
    Vector2::new(state.theta.cos(), state.theta.sin()) * state.v
}

/// The mean magnitude of the third difference of `positions` over `dt` \[m/s³\].
fn mean_jerk(positions: &[Vector2<f64>], dt: f64) -> f64 {
    let jerks: Vec<f64> = positions
        .windows(4)
        .map(|w| ((w[3] - w[2] * 3.0 + w[1] * 3.0 - w[0]) / dt.powi(3)).norm())
        .collect();
    if jerks.is_empty() {
        0.0
    } else {
        jerks.iter().sum::<f64>() / jerks.len() as f64
    }
}

/// An episode's steps and measures.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeRecord {
    /// Per step.
    pub steps: Vec<EpisodeStep>,
    /// The measures.
    pub metrics: EpisodeMetrics,
}

/// Runs `setup`'s task among its people with `config`, the scenario robot's settings
/// ([`CrowdScenario::loop_config`]) at the plan's step τ (the oracle reads the recording, or
/// rolls the ORCA crowd forward each period with the robot at its present velocity: exact for
/// an invisible robot).
///
/// # Errors
/// [`RunError`] for invalid settings, or a navigator rejecting its input.
pub fn run_episode(
    scenario: &CrowdScenario,
    setup: &EpisodeSetup<'_>,
    config: &LoopConfig,
) -> Result<EpisodeRecord, RunError> {
    let task: &Task = &setup.task;
    scenario.validate().map_err(|e| RunError::InvalidOption {
        option: "scenario",
        reason: e.to_string(),
    })?;
    let dt = scenario.dt;
    let tau = scenario.plan_step();
    let settings = config.navigator_settings(tau);
    // The predictions cover every period up to the plan's end.
    let periods = settings.planner.look_ahead_periods();
    // Re-anchored at the robot every period, not at the clock or the original line: a robot
    // that waited or gave way is neither pulled towards a reference far ahead nor back to the
    // line, which for a car-like robot at rest facing away from it is a local minimum.
    let way = Goal::new(task.goal(), scenario.speed);
    let model = settings.planner.model;
    let footprint = scenario.robot.footprint();
    let futures: SharedFutures = Arc::new(RwLock::new(BTreeMap::new()));
    let oracle = config.oracle;
    let factory: PredictorFactory<dyn Predictor> = if oracle {
        match &setup.people {
            People::Replay {
                recording, clock, ..
            } => {
                let (tracks, step) = (Arc::new(recording.tracks.clone()), recording.step);
                let clock = *clock;
                Box::new(move |id| {
                    let track = tracks[id as usize].clone();
                    Ok(
                        Box::new(CrowdOracle::recorded(track, step, clock, periods, tau))
                            as Box<dyn Predictor>,
                    )
                })
            }
            People::Orca(_) => {
                let futures = futures.clone();
                Box::new(move |id| {
                    Ok(Box::new(CrowdOracle::simulated(
                        id as usize,
                        futures.clone(),
                        periods,
                        tau,
                    )) as Box<dyn Predictor>)
                })
            }
        }
    } else {
        let predictors = config.predictor_choice(tau);
        Box::new(move |_| predictors.build(None))
    };
    let mut navigator: Navigator<dyn Predictor> = Navigator::with_predictors(settings, factory)?;
    let mut people_now = setup.people.clone();
    let mut positions = Vec::new();
    // Since when each observed person has been observed without a break.
    let mut observed_since: BTreeMap<usize, f64> = BTreeMap::new();
    let goal = task.goal();
    let last_step = (task.time_limit / dt).ceil() as usize;
    let mut state = RobotState::new(task.start[0], task.start[1], task.heading(), 0.0);
    let mut steps = Vec::new();
    let mut m = EpisodeMetrics::start(task);
    for k in 0..=last_step {
        let t = k as f64 * dt;
        let people = people_now.present(t);
        positions.push(state.position());
        let (clearance, nearest) = people
            .iter()
            .map(|p| (footprint.clearance(&state, &p.position, p.radius), p))
            .fold((f64::INFINITY, None), |best, (c, p)| {
                if c < best.0 { (c, Some(p)) } else { best }
            });
        m.measure(clearance, scenario);
        if let (true, true, Some(p)) = (clearance < 0.0, m.collision_kinds.is_empty(), nearest) {
            m.collision_kinds = CollisionKind::classify(
                t - observed_since.get(&p.id).copied().unwrap_or(t),
                state.position(),
                velocity(&state),
                p.position,
                p.velocity,
            );
        }
        let mut step = EpisodeStep {
            time: t,
            state,
            people: people.iter().map(|p| (p.id, p.position, false)).collect(),
            reference: Vec::new(),
            plan: None,
            input: RobotInput::default(),
            recovery: false,
            clearance,
            boxes: Vec::new(),
        };
        if (state.position() - goal).norm() <= scenario.goal_tolerance {
            m.reached = true;
            m.time_to_goal = Some(t);
            steps.push(step);
            break;
        }
        if k == last_step {
            steps.push(step);
            break;
        }
        let observed = perceive(&mut navigator, &people, &state, scenario, t);
        observed_since.retain(|j, _| observed.iter().any(|o| o.id == *j as u64));
        for o in &observed {
            observed_since.entry(o.id as usize).or_insert(t);
        }
        let robot = RobotDisc {
            position: state.position(),
            velocity: velocity(&state),
            radius: footprint.outer_radius(),
        };
        if let (true, People::Orca(crowd)) = (oracle, &people_now) {
            let mut table = futures
                .write()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            *table = crowd
                .futures(periods, tau, dt, &robot)
                .into_iter()
                .collect();
        }
        let decision = navigator.step_to_goal(t, &state, &way, &observed)?;
        let next = follow_decision(&model, &state, &decision, tau, dt, config.rk4_substeps);
        for person in &mut step.people {
            person.2 = decision
                .obstacles
                .iter()
                .any(|(id, _)| *id == person.0 as u64);
        }
        m.count(&decision);
        step.recovery = decision.source == InputSource::Recovery;
        step.input = decision.input;
        step.plan = Some(decision.plan);
        step.boxes = decision.obstacles;
        step.reference = decision.reference;
        steps.push(step);
        m.path_length += (next.position() - state.position()).norm();
        people_now.advance(dt, &robot);
        state = next;
    }
    m.jerk_mean = mean_jerk(&positions, dt);
    m.collided = m.collision_steps > 0;
    m.success = m.reached && !m.collided;
    m.plan_ms_summary = Percentiles::of(m.plan_ms.clone());
    Ok(EpisodeRecord { steps, metrics: m })
}
