//! Heap allocations of one steady-state control period (observe + predict + plan, one obstacle;
//! and the same through `Navigator::step`), counted with an instrumented global allocator. Allocation counts are deterministic for the same
//! inputs, so the bound below is a regression guard, not a timing.

use std::alloc::System;

use leapo_benches::{circle_observations, planning_period};
use leapo_core::{
    planner::{Planner, PlannerConfig},
    predictor::{Calibration, ObstaclePredictor, Predictor, PredictorSettings},
    runtime::{Navigator, NavigatorSettings, TrackedObject},
};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Allocations of the last period, measured after `warm_up` periods.
fn allocations_per_period() -> (usize, usize, usize) {
    let obs = circle_observations(0, 30);
    let (state, reference, _) = planning_period(20, 8, 1);
    // The problem the bounds were measured on: the boxes of the miss floor, the calibration
    // default when they were written (with the miss ratio's the same period plans otherwise).
    let settings = PredictorSettings {
        calibration: Calibration::MISS_FLOOR,
        ..PredictorSettings::default()
    };
    let mut predictor = ObstaclePredictor::new(settings).expect("valid");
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
    navigator_step_allocates_little_beyond_predictor_and_planner();
}

/// Allocations of one `Navigator::step` (one track, full window), and of the same period done by
/// hand with a predictor and a planner fed the same (the navigator's boxes are the predictor's
/// on the τ grid, so both plan the same problem). Recovery and passive safety are off: the hand
/// loop has neither (the robot here stands still, and they would act and reset the planner);
/// so is the step budget, which the hand loop's planner does not get.
fn navigator_and_hand_loop_allocations() -> (usize, usize) {
    let settings = NavigatorSettings {
        recovery: false,
        passive_safety: false,
        step_budget: None,
        ..NavigatorSettings::default()
    };
    let full = settings.predictor.leapo.window + 5;
    let obs = circle_observations(0, full + 1);
    let (state, reference, _) = planning_period(20, 8, 1);
    let mut nav = Navigator::new(settings.clone()).expect("valid");
    let leapo = settings
        .track_predictor()
        .gp_settings()
        .expect("lds is GP-based");
    let mut predictor = ObstaclePredictor::new(leapo).expect("valid");
    let mut planner = Planner::new(settings.planner).expect("valid");
    let object = |k: usize| TrackedObject {
        id: 3,
        time: obs[k].0,
        position: obs[k].1,
        radius: 2.0,
    };
    let mut hand = |k: usize, predictor: &mut ObstaclePredictor| {
        predictor.observe(obs[k].0, obs[k].1).expect("finite");
        let obstacle = predictor.predict().expect("tracked").inflate(2.0);
        planner
            .plan(&state, &reference, &[obstacle])
            .expect("valid")
    };
    for k in 0..full {
        let d = nav
            .step(obs[k].0, &state, &reference, &[object(k)])
            .expect("valid");
        let plan = hand(k, &mut predictor);
        assert_eq!(d.plan.inputs, plan.inputs, "period {k}");
    }
    let region = Region::new(GLOBAL);
    let decision = nav
        .step(obs[full].0, &state, &reference, &[object(full)])
        .expect("valid");
    let navigator = region.change().allocations;
    drop(decision);
    let region = Region::new(GLOBAL);
    let plan = hand(full, &mut predictor);
    let by_hand = region.change().allocations;
    drop(plan);
    (navigator, by_hand)
}

/// The navigator's own bookkeeping (tracks, re-timing, the decision) allocates a bounded few
/// per period beyond what the predictor and the planner's solver allocate.
fn navigator_step_allocates_little_beyond_predictor_and_planner() {
    let (navigator, by_hand) = navigator_and_hand_loop_allocations();
    eprintln!(
        "allocations in one period, one track, full window: Navigator::step {navigator}, \
         predictor + planner by hand {by_hand}, navigator's own {}",
        navigator as i64 - by_hand as i64
    );
    assert_eq!(navigator_and_hand_loop_allocations(), (navigator, by_hand));
    assert!(
        navigator <= by_hand + 4,
        "Navigator::step allocates {navigator}, the predictor and planner by hand {by_hand} (1 more when written)"
    );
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
