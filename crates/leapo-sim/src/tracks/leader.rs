//! Follow-the-leader choice among a grid of candidate values, per horizon step.

use super::order::{SceneEvent, SceneOrder};

/// Per horizon step, the candidate value whose predictions of the step's realised windows have
/// the least summed distance error so far (follow the leader). Distance rather than squared
/// error: it is what ADE and FDE score, and one wild miss (a pedestrian who turns back) moves
/// the choice by its distance, not its square. `None` until a step has `min_realised`
/// realisations; ties go to the earlier candidate.
#[derive(Debug, Clone)]
pub(super) struct StepLeader {
    candidates: Vec<f64>,
    /// Summed cost of each candidate, step-major.
    costs: Vec<f64>,
    counts: Vec<usize>,
    min_realised: usize,
}

impl StepLeader {
    pub(super) fn new(candidates: Vec<f64>, horizon: usize, min_realised: usize) -> Self {
        Self {
            costs: vec![0.0; candidates.len() * horizon],
            counts: vec![0; horizon],
            candidates,
            min_realised,
        }
    }

    /// Adds one realisation of `step`: `cost(c)` is the distance error candidate c would have had.
    fn add(&mut self, step: usize, cost: impl Fn(f64) -> f64) {
        let g = self.candidates.len();
        for (sum, &c) in self.costs[step * g..(step + 1) * g]
            .iter_mut()
            .zip(&self.candidates)
        {
            *sum += cost(c);
        }
        self.counts[step] += 1;
    }

    /// The leading candidate of `step`, once it has `min_realised` realisations.
    pub(super) fn choice(&self, step: usize) -> Option<f64> {
        if self.counts[step] < self.min_realised {
            return None;
        }
        let g = self.candidates.len();
        let costs = &self.costs[step * g..(step + 1) * g];
        let best = (1..g).fold(0, |b, j| if costs[j] < costs[b] { j } else { b });
        Some(self.candidates[best])
    }

    /// Walks a scene causally: each realisation of step i of window k of track t adds
    /// `cost(t, k, i, c)` for every candidate c; each prediction calls `apply(t, k, i, choice)`
    /// for every step i with the choice in force at its frame.
    pub(super) fn walk(
        &mut self,
        order: &SceneOrder,
        cost: impl Fn(usize, usize, usize, f64) -> f64,
        mut apply: impl FnMut(usize, usize, usize, Option<f64>),
    ) {
        for event in order.events() {
            match event {
                SceneEvent::Realised {
                    step,
                    track,
                    window,
                } => self.add(step, |c| cost(track, window, step, c)),
                SceneEvent::Predicted { track, window } => {
                    for step in 0..self.counts.len() {
                        apply(track, window, step, self.choice(step));
                    }
                }
            }
        }
    }
}

/// `n ≥ 2` evenly spaced values from `lo` to `hi`, both included.
pub(super) fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| lo + (hi - lo) * j as f64 / (n - 1) as f64)
        .collect()
}
