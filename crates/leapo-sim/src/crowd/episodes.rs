//! Many episodes of one scenario in parallel.

use super::{CrowdScenario, EpisodeMetrics, EpisodeSetup, run_episode};
use crate::{
    closed_loop::{LoopConfig, RunError},
    parallel::parallel_map,
};

/// Runs every episode on `threads` workers, episode e with `config`'s seed + e; `on_done` is
/// called after each. The result is in episode order and does not depend on `threads`.
///
/// # Errors
/// The first episode's error, in episode order.
pub fn run_episodes(
    scenario: &CrowdScenario,
    setups: &[EpisodeSetup<'_>],
    config: &LoopConfig,
    threads: usize,
    on_done: &(dyn Fn() + Sync),
) -> Result<Vec<EpisodeMetrics>, RunError> {
    // Longest time limits first, for balance.
    let mut order: Vec<usize> = (0..setups.len()).collect();
    order.sort_by(|&a, &b| {
        setups[b]
            .task
            .time_limit
            .total_cmp(&setups[a].task.time_limit)
    });
    let results = parallel_map(&order, threads, |e| {
        let episode = config.with_seed(config.seed + e as u64);
        let out = run_episode(scenario, &setups[e], &episode).map(|r| r.metrics);
        on_done();
        out
    });
    results.into_iter().collect()
}
