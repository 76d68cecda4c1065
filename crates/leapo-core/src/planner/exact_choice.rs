//! Which obstacles get the exact OBCA pairs: the K that matter
//! ([`PlannerConfig::exact_obstacles`]).
//!
//! Among the obstacles with a pair kept by the screening, each is scored by its smallest exact
//! clearance over its kept steps along the warm start's roll-out: the previous plan shifted to
//! this period and rolled out from the current state (coasting straight ahead on a first call).
//! That is where the robot is about to go, so an obstacle close to it there is the one whose
//! pairs the SCP has to negotiate; one as close but behind, or beside a path leaving it, scores
//! lower than its distance to the robot's reachable set would say. The K lowest scores are
//! exact, ties broken by the obstacles' data (centres, half widths, radius) and only then by
//! index, so that the chosen set does not depend on the order of the obstacle list. Every other
//! kept pair becomes a half-plane (see [`HalfPlane`](super::half_plane::HalfPlane)), and so do
//! a chosen obstacle's steps at which the warm start overlaps its box, and every pair of a disc
//! robot.
//!
//! [`PlannerConfig::exact_obstacles`]: super::PlannerConfig::exact_obstacles

use std::cmp::Ordering;

use super::PlannerConfig;
use super::geometry::separation;
use super::screening::PairIndex;
use crate::chance::InflatedObstacle;
use crate::robot::RobotState;

/// The kept pairs split into (exact, half-plane), each in `kept`'s order (obstacle-major, steps
/// ascending); `states` is the warm start's roll-out s_1..s_H. The exact pairs are the chosen
/// obstacles' steps at which the roll-out is apart from the box. A disc robot's are all
/// half-planes: for a disc the half-plane is exact at the iterate.
pub(crate) fn split_pairs(
    cfg: &PlannerConfig,
    states: &[RobotState],
    obstacles: &[InflatedObstacle],
    kept: Vec<PairIndex>,
) -> (Vec<PairIndex>, Vec<PairIndex>) {
    if cfg.shape.disc {
        return (Vec::new(), kept);
    }
    let chosen = exact_obstacles(cfg, states, obstacles, &kept);
    kept.into_iter().partition(|p| {
        chosen.binary_search(&p.obstacle).is_ok() && apart(cfg, states, obstacles, p)
    })
}

/// Whether the robot at the warm start's step is apart from the pair's (unrounded) box. The
/// exact rows bound the distance by a dual value that is at least 0 whatever the overlap (the
/// duals scale to zero), so at an overlapping iterate the subproblem would count a penetration
/// as a touch and predict a decrease that no step delivers: the SCP would reject every step and
/// shrink its trust region to nothing. The half-plane measures the penetration.
fn apart(
    cfg: &PlannerConfig,
    states: &[RobotState],
    obstacles: &[InflatedObstacle],
    p: &PairIndex,
) -> bool {
    let o = &obstacles[p.obstacle];
    let k = p.step - 1;
    states
        .get(k)
        .is_some_and(|s| separation(&cfg.shape, s, &o.centers[k], &o.half_widths[k]).distance > 0.0)
}

/// The indices of the obstacles whose pairs are exact, ascending: every obstacle with a kept
/// pair when there are at most K, else the K with the lowest score.
pub(crate) fn exact_obstacles(
    cfg: &PlannerConfig,
    states: &[RobotState],
    obstacles: &[InflatedObstacle],
    kept: &[PairIndex],
) -> Vec<usize> {
    // `kept` is obstacle-major.
    let mut ids: Vec<usize> = kept.iter().map(|p| p.obstacle).collect();
    ids.dedup();
    if ids.len() <= cfg.exact_obstacles {
        return ids;
    }
    // Lowest clearance per obstacle over its kept steps.
    let mut scores: Vec<(usize, f64)> = Vec::new();
    for p in kept {
        let o = &obstacles[p.obstacle];
        let k = p.step - 1;
        let clearance = match states.get(k) {
            Some(s) => {
                separation(&cfg.shape, s, &o.centers[k], &o.half_widths[k]).distance - o.radius
            }
            None => f64::NEG_INFINITY,
        };
        match scores.last_mut() {
            Some((j, score)) if *j == p.obstacle => *score = score.min(clearance),
            _ => scores.push((p.obstacle, clearance)),
        }
    }
    scores.sort_by(|(a, sa), (b, sb)| {
        sa.total_cmp(sb)
            .then_with(|| data_order(&obstacles[*a], &obstacles[*b]))
            .then(a.cmp(b))
    });
    scores.truncate(cfg.exact_obstacles);
    let mut chosen: Vec<usize> = scores.into_iter().map(|(j, _)| j).collect();
    chosen.sort_unstable();
    chosen
}

/// A total order on obstacles by their data alone.
fn data_order(a: &InflatedObstacle, b: &InflatedObstacle) -> Ordering {
    let values = |o: &InflatedObstacle| {
        let (centers, halves) = (o.centers.iter(), o.half_widths.iter());
        centers
            .chain(halves)
            .flat_map(|v| [v.x, v.y])
            .chain([o.radius])
            .collect::<Vec<_>>()
    };
    let (va, vb) = (values(a), values(b));
    va.iter()
        .zip(&vb)
        .map(|(x, y)| x.total_cmp(y))
        .find(|o| o.is_ne())
        .unwrap_or_else(|| va.len().cmp(&vb.len()))
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector2;
    use proptest::prelude::*;
    use rand::{SeedableRng, seq::SliceRandom};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::planner::screening::active_pairs;

    fn person(x: f64, y: f64, h: usize) -> InflatedObstacle {
        InflatedObstacle {
            centers: (1..=h)
                .map(|i| Vector2::new(x - 0.1 * i as f64, y))
                .collect(),
            half_widths: (1..=h).map(|i| Vector2::repeat(0.05 * i as f64)).collect(),
            radius: 0.3,
        }
    }

    /// The pedestrian robot coasting along +x at 1.2 m/s.
    fn coasting(cfg: &PlannerConfig) -> Vec<RobotState> {
        (1..=cfg.horizon)
            .map(|i| RobotState::new(1.2 * cfg.dt * i as f64, 0.0, 0.0, 1.2))
            .collect()
    }

    fn chosen(people: &[(f64, f64)]) -> Vec<(u64, u64)> {
        let cfg = PlannerConfig {
            exact_obstacles: 3,
            // The fine steps only: the people below are H boxes long.
            coarse_steps: 0,
            ..PlannerConfig::pedestrian()
        };
        let obstacles: Vec<_> = people
            .iter()
            .map(|&(x, y)| person(x, y, cfg.horizon))
            .collect();
        let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
        let kept = active_pairs(&cfg, &s0, &obstacles);
        exact_obstacles(&cfg, &coasting(&cfg), &obstacles, &kept)
            .into_iter()
            .map(|j| (people[j].0.to_bits(), people[j].1.to_bits()))
            .collect()
    }

    #[test]
    fn the_nearest_to_the_coming_path_are_exact_and_the_rest_half_planes() {
        let cfg = PlannerConfig {
            exact_obstacles: 5,
            // The fine steps only: the people below are H boxes long.
            coarse_steps: 0,
            ..PlannerConfig::pedestrian()
        };
        let h = cfg.horizon;
        // Seven people within reach, walking towards the robot: five ahead of it, on or near
        // its path, and two behind it.
        let spots = [
            (1.6, 0.0),
            (-0.9, 0.0),
            (1.0, 0.9),
            (1.4, 0.4),
            (2.0, 1.2),
            (-0.8, 1.0),
            (1.2, -0.7),
        ];
        let obstacles: Vec<_> = spots.iter().map(|&(x, y)| person(x, y, h)).collect();
        let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
        let kept = active_pairs(&cfg, &s0, &obstacles);
        let states = coasting(&cfg);
        let (exact, half) = split_pairs(&cfg, &states, &obstacles, kept.clone());
        assert_eq!(exact.len() + half.len(), kept.len());
        assert_eq!(kept.iter().map(|p| p.obstacle).max(), Some(6));
        // The five ahead are exact; the one right behind the robot is not, although it is the
        // nearest to the start.
        let chosen = exact_obstacles(&cfg, &states, &obstacles, &kept);
        assert_eq!(chosen, [0, 2, 3, 4, 6]);
        assert!(exact.iter().all(|p| chosen.contains(&p.obstacle)));
        // A chosen obstacle's pair is a half-plane only where the coasting robot overlaps it.
        let overlapping = |p: &PairIndex| !apart(&cfg, &states, &obstacles, p);
        assert!(
            half.iter()
                .all(|p| [1, 5].contains(&p.obstacle) || overlapping(p))
        );
        assert!(half.iter().any(overlapping), "the test should overlap");
    }

    #[test]
    fn with_at_most_k_obstacles_every_kept_pair_is_exact() {
        let cfg = PlannerConfig {
            exact_obstacles: 2,
            // The fine steps only: the people below are H boxes long.
            coarse_steps: 0,
            ..PlannerConfig::pedestrian()
        };
        // Both beside the path: the coasting robot is apart from every box.
        let obstacles: Vec<_> = [(1.5, 0.9), (0.5, -1.0)]
            .iter()
            .map(|&(x, y)| person(x, y, cfg.horizon))
            .collect();
        let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
        let kept = active_pairs(&cfg, &s0, &obstacles);
        let (exact, half) = split_pairs(&cfg, &coasting(&cfg), &obstacles, kept.clone());
        assert_eq!(exact, kept);
        assert!(half.is_empty());
    }

    #[test]
    fn the_steps_at_which_the_warm_start_overlaps_a_chosen_box_are_half_planes() {
        let cfg = PlannerConfig {
            exact_obstacles: 1,
            coarse_steps: 0,
            ..PlannerConfig::pedestrian()
        };
        // A person standing 0.5 m ahead: the coasting robot (half length 0.3 m) reaches their
        // box (half width 0.1 m) at step 1 and is past it after step 7.
        let standing = InflatedObstacle {
            centers: vec![Vector2::new(0.5, 0.0); cfg.horizon],
            half_widths: vec![Vector2::repeat(0.1); cfg.horizon],
            radius: 0.3,
        };
        let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
        let kept = active_pairs(&cfg, &s0, std::slice::from_ref(&standing));
        assert_eq!(kept.len(), cfg.horizon);
        let states = coasting(&cfg);
        let (exact, half) = split_pairs(&cfg, &states, &[standing], kept);
        let steps = |pairs: &[PairIndex]| pairs.iter().map(|p| p.step).collect::<Vec<_>>();
        // x_i = 0.12 i: apart while the front 0.12 i + 0.3 is short of 0.4 and once the back
        // 0.12 i - 0.3 is beyond 0.6.
        assert_eq!(steps(&half), [1, 2, 3, 4, 5, 6, 7]);
        assert_eq!(steps(&exact), [8]);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// The choice is a function of the obstacles, not of their order: the same input
        /// twice, and any permutation of it, choose the same obstacles.
        #[test]
        fn the_choice_is_deterministic_and_does_not_depend_on_the_order(
            people in prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0), 0..30),
            // Exact ties too: some people twice, some at mirrored spots.
            doubled in prop::collection::vec(0usize..30, 0..5),
            seed in any::<u64>(),
        ) {
            let mut people = people;
            for d in doubled {
                if let Some(&p) = people.get(d) {
                    people.push(p);
                    people.push((p.0, -p.1));
                }
            }
            let first = chosen(&people);
            prop_assert_eq!(&first, &chosen(&people));
            let mut shuffled = people.clone();
            shuffled.shuffle(&mut ChaCha8Rng::seed_from_u64(seed));
            let mut a = first;
            let mut b = chosen(&shuffled);
            a.sort_unstable();
            b.sort_unstable();
            prop_assert_eq!(a, b);
        }
    }
}
