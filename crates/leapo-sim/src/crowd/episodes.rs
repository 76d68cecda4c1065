//! Many episodes of one scene in parallel.

use super::{CrowdScenario, EpisodeMetrics, Recording, Task, run_episode};
use crate::{SimError, closed_loop::LoopConfig, tracks::parallel_map};

/// Runs every task on `threads` workers, episode e with `config`'s seed + e; `on_done` is
/// called after each. The result is in task order and does not depend on `threads`.
///
/// # Errors
/// The first episode's error, in task order.
pub fn run_episodes(
    scenario: &CrowdScenario,
    recording: &Recording,
    tasks: &[Task],
    config: &LoopConfig,
    threads: usize,
    on_done: &(dyn Fn() + Sync),
) -> Result<Vec<EpisodeMetrics>, SimError> {
    // Longest time limits first, for balance.
    let mut order: Vec<usize> = (0..tasks.len()).collect();
    order.sort_by(|&a, &b| tasks[b].time_limit.total_cmp(&tasks[a].time_limit));
    let results = parallel_map(&order, threads, |e| {
        let episode = config.with_seed(config.seed + e as u64);
        let out = run_episode(scenario, recording, &tasks[e], &episode).map(|r| r.metrics);
        on_done();
        out
    });
    results.into_iter().collect()
}
