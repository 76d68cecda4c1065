//! Heap allocations of one steady-state control period (observe + predict + plan, one obstacle),
//! counted with an instrumented global allocator. Allocation counts are deterministic for the same
//! inputs, so the bound below is a regression guard, not a timing.

use std::alloc::System;

use leapo_benches::{circle_observations, planning_period};
use leapo_core::{
    planner::{Planner, PlannerConfig},
    predictor::{ObstaclePredictor, Predictor, PredictorSettings},
};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Allocations of the last period, measured after `warm_up` periods.
fn allocations_per_period() -> (usize, usize, usize) {
    let obs = circle_observations(0, 30);
    let (state, reference, _) = planning_period(20, 8, 1);
    let mut predictor = ObstaclePredictor::new(PredictorSettings::default()).expect("valid");
    let mut planner = Planner::new(PlannerConfig::default()).expect("valid");
    for &(t, x) in &obs[..25] {
        predictor.observe(t, x).expect("finite");
        let obstacle = predictor.predict().expect("tracked").inflate(2.0);
        planner
            .plan(&state, &reference, &[obstacle])
            .expect("valid");
    }
    let (t, x) = obs[25];
    let region = Region::new(GLOBAL);
    predictor.observe(t, x).expect("finite");
    let prediction_allocations = region.change().allocations;
    let obstacle = predictor.predict().expect("tracked").inflate(2.0);
    let before_plan = region.change().allocations;
    planner
        .plan(&state, &reference, &[obstacle])
        .expect("valid");
    let total = region.change().allocations;
    (prediction_allocations, total - before_plan, total)
}

// The counts are global, and the test harness allocates when another test finishes: one test
// function measures everything, so that nothing else runs meanwhile.
#[test]
fn allocations_are_bounded() {
    steady_state_period_allocations_are_bounded();
    predictor_update_with_a_full_window_allocates_nothing();
}

fn steady_state_period_allocations_are_bounded() {
    let (predictor, planner, total) = allocations_per_period();
    eprintln!(
        "allocations in one period: predictor update {predictor}, plan {planner}, total {total}"
    );
    // The same inputs allocate the same: a changed count is a changed code path.
    assert_eq!(allocations_per_period(), (predictor, planner, total));
    // Regression bounds (measured when written; see the README's performance section). At
    // this step the predictor's window is still growing and a few of its buffers grow with it.
    assert!(
        predictor <= 20,
        "{predictor} allocations in the predictor update (13 when written)"
    );
    assert!(
        total <= 220,
        "{total} allocations per period (195 when written)"
    );
}

/// Once its window is full the predictor's update reuses its buffers: no allocation at all.
fn predictor_update_with_a_full_window_allocates_nothing() {
    let settings = PredictorSettings::default();
    let full = settings.window + 1;
    let obs = circle_observations(0, full + 20);
    let mut predictor = ObstaclePredictor::new(settings).expect("valid");
    for (k, &(t, x)) in obs.iter().enumerate() {
        let region = Region::new(GLOBAL);
        predictor.observe(t, x).expect("finite");
        let allocations = region.change().allocations;
        assert!(
            k <= full || allocations == 0,
            "observation {k}: {allocations} allocations"
        );
    }
}
