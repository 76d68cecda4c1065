//! A scene's episodes summarised for one predictor: what `crowd` prints.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::{CollisionKind, EpisodeMetrics};
use crate::percentiles::Percentiles;

/// What `leapo-sim crowd --json` prints per predictor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CrowdReport {
    /// The scenario's name.
    pub scene: String,
    /// The predictor's name.
    pub predictor: String,
    /// Episodes run.
    pub episodes: usize,
    /// Episodes with at least one step in collision.
    pub collision_episodes: usize,
    /// Collision episodes per kind of their first collision ([`CollisionKind::name`]); an
    /// episode counts under every kind that applies.
    pub collision_kinds: BTreeMap<String, usize>,
    /// Collision episodes whose robot was moving and whose person had not just appeared
    /// ([`CollisionKind::avoidable`]).
    pub robot_moving_avoidable: usize,
    /// Episodes that reached the goal within the time limit without a collision.
    pub success_episodes: usize,
    /// Episodes that reached the goal within the time limit.
    pub reached_episodes: usize,
    /// Share of episodes that succeeded.
    pub success_rate: f64,
    /// Share of episodes with a collision.
    pub collision_rate: f64,
    /// Share of episodes that neither collided nor reached the goal in time (so that the three
    /// rates add up to 1, as CrowdNav's do).
    pub timeout_rate: f64,
    /// Smallest exact clearance to a person over every episode \[m\].
    pub min_clearance: f64,
    /// Mean over the episodes with somebody present of their smallest clearance \[m\].
    pub min_clearance_mean: f64,
    /// Discomfort: the share of all steps of all episodes with the robot closer than the
    /// scenario's discomfort distance to a person's disc (CrowdNav's 0.2 m).
    pub discomfort_share: f64,
    /// Mean time to the goal over the successful episodes \[s\] (0 when none).
    pub time_to_goal_mean: f64,
    /// Mean driven path length \[m\].
    pub path_length_mean: f64,
    /// Mean over the episodes of their mean jerk magnitude \[m/s³\].
    pub jerk_mean: f64,
    /// Mean time within a person's personal space per episode \[s\].
    pub intrusion_s_mean: f64,
    /// Planner wall time over every period of every episode \[ms\].
    pub plan_ms: Percentiles,
    /// Largest number of people tracked at once in any episode.
    pub max_tracked: usize,
    /// Periods in which the recovery mode chose the input, over every episode.
    pub recoveries: usize,
    /// The episodes that collided (indices).
    pub collision_episode_indices: Vec<usize>,
    /// The episodes that did not reach the goal (indices).
    pub unreached_episode_indices: Vec<usize>,
}

fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    if n == 0 { 0.0 } else { sum / n as f64 }
}

impl CrowdReport {
    /// Summarises `episodes` (in episode order).
    pub fn of(scene: &str, predictor: &str, episodes: &[EpisodeMetrics]) -> Self {
        let indices = |f: fn(&EpisodeMetrics) -> bool| -> Vec<usize> {
            episodes
                .iter()
                .enumerate()
                .filter(|(_, e)| f(e))
                .map(|(k, _)| k)
                .collect()
        };
        let n = episodes.len();
        let share = |k: usize| if n == 0 { 0.0 } else { k as f64 / n as f64 };
        let count = |f: fn(&EpisodeMetrics) -> bool| episodes.iter().filter(|e| f(e)).count();
        let steps: usize = episodes.iter().map(|e| e.steps).sum();
        let discomfort: usize = episodes.iter().map(|e| e.discomfort_steps).sum();
        Self {
            scene: scene.to_string(),
            predictor: predictor.to_string(),
            episodes: episodes.len(),
            collision_episodes: episodes.iter().filter(|e| e.collided).count(),
            collision_kinds: CollisionKind::ALL
                .iter()
                .map(|k| {
                    let n = episodes
                        .iter()
                        .filter(|e| e.collision_kinds.contains(k))
                        .count();
                    (k.name().to_string(), n)
                })
                .collect(),
            robot_moving_avoidable: episodes
                .iter()
                .filter(|e| CollisionKind::avoidable(&e.collision_kinds))
                .count(),
            success_episodes: episodes.iter().filter(|e| e.success).count(),
            reached_episodes: episodes.iter().filter(|e| e.reached).count(),
            success_rate: share(count(|e| e.success)),
            collision_rate: share(count(|e| e.collided)),
            timeout_rate: share(count(|e| !e.collided && !e.reached)),
            min_clearance: episodes
                .iter()
                .map(|e| e.min_clearance)
                .fold(f64::INFINITY, f64::min),
            min_clearance_mean: mean(
                episodes
                    .iter()
                    .map(|e| e.min_clearance)
                    .filter(|c| c.is_finite()),
            ),
            discomfort_share: if steps == 0 {
                0.0
            } else {
                discomfort as f64 / steps as f64
            },
            time_to_goal_mean: mean(
                episodes
                    .iter()
                    .filter(|e| e.success)
                    .filter_map(|e| e.time_to_goal),
            ),
            path_length_mean: mean(episodes.iter().map(|e| e.path_length)),
            jerk_mean: mean(episodes.iter().map(|e| e.jerk_mean)),
            intrusion_s_mean: mean(episodes.iter().map(|e| e.intrusion_s)),
            plan_ms: Percentiles::of(episodes.iter().flat_map(|e| e.plan_ms.clone()).collect()),
            max_tracked: episodes.iter().map(|e| e.max_tracked).max().unwrap_or(0),
            recoveries: episodes.iter().map(|e| e.recoveries).sum(),
            collision_episode_indices: indices(|e| e.collided),
            unreached_episode_indices: indices(|e| !e.reached),
        }
    }

    /// The table's header line.
    pub fn table_header() -> &'static str {
        "| scene | predictor | episodes | success | collision | timeout | collisions: moving / at rest \
         / robot closed / person closed / appeared | moving, avoidable | time to goal, mean [s] | \
         discomfort share | min clearance, mean / min [m] | path, mean [m] | jerk, mean [m/s³] | \
         personal-space intrusion, mean [s] | planner ms, median / p99 / max | most tracked |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    }

    /// This report as a table row.
    pub fn table_row(&self) -> String {
        format!(
            "| {} | {} | {} | {:.3} | {:.3} | {:.3} | {} | {} | {:.2} | {:.3} | {:.2} / {:.2} | {:.1} | {:.2} | {:.2} | {:.2} / {:.1} / {:.0} | {} |",
            self.scene,
            self.predictor,
            self.episodes,
            self.success_rate,
            self.collision_rate,
            self.timeout_rate,
            CollisionKind::ALL
                .iter()
                .map(|k| self
                    .collision_kinds
                    .get(k.name())
                    .copied()
                    .unwrap_or(0)
                    .to_string())
                .collect::<Vec<_>>()
                .join(" / "),
            self.robot_moving_avoidable,
            self.time_to_goal_mean,
            self.discomfort_share,
            self.min_clearance_mean,
            self.min_clearance,
            self.path_length_mean,
            self.jerk_mean,
            self.intrusion_s_mean,
            self.plan_ms.median,
            self.plan_ms.p99,
            self.plan_ms.max,
            self.max_tracked
        )
    }
}
