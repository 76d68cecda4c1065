//! A scene's episodes summarised for one predictor: what `crowd` prints.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::{CollisionKind, EpisodeMetrics};
use crate::Percentiles;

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
    /// Smallest exact clearance to a person over every episode \[m\].
    pub min_clearance: f64,
    /// Mean time to the goal over the episodes that reached it \[s\] (0 when none did).
    pub time_to_goal_mean: f64,
    /// Mean driven path length \[m\].
    pub path_length_mean: f64,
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
            min_clearance: episodes
                .iter()
                .map(|e| e.min_clearance)
                .fold(f64::INFINITY, f64::min),
            time_to_goal_mean: mean(episodes.iter().filter_map(|e| e.time_to_goal)),
            path_length_mean: mean(episodes.iter().map(|e| e.path_length)),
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
        "| scene | predictor | episodes | success | with a collision | of which moving / at rest \
         / robot closed / person closed / appeared | moving, avoidable | min clearance [m] | \
         time to goal, mean [s] | path, mean [m] | personal-space intrusion, mean [s] | \
         planner ms, median / p99 / max | most tracked |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|"
    }

    /// This report as a table row.
    pub fn table_row(&self) -> String {
        format!(
            "| {} | {} | {} | {} | {} | {} | {} | {:.2} | {:.1} | {:.1} | {:.2} | {:.2} / {:.1} / {:.0} | {} |",
            self.scene,
            self.predictor,
            self.episodes,
            self.success_episodes,
            self.collision_episodes,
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
            self.min_clearance,
            self.time_to_goal_mean,
            self.path_length_mean,
            self.intrusion_s_mean,
            self.plan_ms.median,
            self.plan_ms.p99,
            self.plan_ms.max,
            self.max_tracked
        )
    }
}
