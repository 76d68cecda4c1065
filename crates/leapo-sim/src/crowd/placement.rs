//! Deterministic episodes across a scene: N start/goal pairs at different start times.
//!
//! Episode e draws from stream e of a ChaCha8 generator seeded with the seed, so an episode
//! does not change when N does. The scene (its bounds, else the recording's bounding box) is
//! shrunk by 1 m; the start lies in the first tenth of its longer side, the goal in the last
//! tenth (or the other way round, by a fair coin), each at a uniform place across the shorter
//! side: every episode crosses the scene. The time limit is twice the straight distance at the
//! reference speed plus 10 s; the start time is uniform over the recording's span less that
//! limit. A draw whose start has a person within 1 m of it at the start time is drawn again.

use nalgebra::Vector2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardUniform};

use super::{CrowdError, CrowdScenario, Recording, Task};

/// Draws per episode before giving up.
const ATTEMPTS: usize = 200;
/// Margin from the scene's edge \[m\].
const MARGIN: f64 = 1.0;
/// A start needs every person's centre at least this far at the start time \[m\].
const START_CLEARANCE: f64 = 1.0;

/// Episodes 0..n of `scenario` with `seed`.
///
/// # Errors
/// [`CrowdError::Placement`] when some episode finds no clear start in its draws.
pub fn place_episodes(
    scenario: &CrowdScenario,
    recording: &Recording,
    n: usize,
    seed: u64,
) -> Result<Vec<Task>, CrowdError> {
    (0..n)
        .map(|e| place_episode(scenario, recording, e, seed))
        .collect()
}

/// Episode `e` of `scenario` with `seed` (the same as [`place_episodes`]' e-th).
///
/// # Errors
/// [`CrowdError::Placement`] when it finds no clear start in its draws.
pub fn place_episode(
    scenario: &CrowdScenario,
    recording: &Recording,
    e: usize,
    seed: u64,
) -> Result<Task, CrowdError> {
    let spec = scenario.recording.as_ref();
    let (lo, hi) = match spec.and_then(|r| r.bounds) {
        Some([x0, y0, x1, y1]) => (Vector2::new(x0, y0), Vector2::new(x1, y1)),
        None => recording.extent,
    };
    let lo = lo.add_scalar(MARGIN);
    let hi = hi.add_scalar(-MARGIN).sup(&lo);
    let size = hi - lo;
    let (along, across) = if size.x >= size.y { (0, 1) } else { (1, 0) };
    let (first, last) = recording.span();
    let offset = spec.map_or(0.0, |r| r.time_offset);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(e as u64);
    let mut u = || -> f64 { StandardUniform.sample(&mut rng) };
    for _ in 0..ATTEMPTS {
        let mut start = Vector2::zeros();
        let mut goal = Vector2::zeros();
        start[along] = lo[along] + 0.1 * size[along] * u();
        goal[along] = hi[along] - 0.1 * size[along] * u();
        start[across] = lo[across] + size[across] * u();
        goal[across] = lo[across] + size[across] * u();
        if u() < 0.5 {
            std::mem::swap(&mut start, &mut goal);
        }
        let time_limit = 2.0 * (goal - start).norm() / scenario.speed + 10.0;
        let latest = (last - time_limit).max(first);
        let start_time = first + (latest - first) * u() - offset;
        let crowded = recording
            .present_at(start_time + offset)
            .any(|(_, p)| (p - start).norm() < START_CLEARANCE);
        if !crowded {
            return Ok(Task {
                start: [start.x, start.y],
                goal: [goal.x, goal.y],
                start_time,
                time_limit,
            });
        }
    }
    Err(CrowdError::Placement {
        scene: scenario.name.clone(),
        episode: e,
        attempts: ATTEMPTS,
    })
}
