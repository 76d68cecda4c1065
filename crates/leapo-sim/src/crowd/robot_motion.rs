//! The robot's motion over one control period, when the plan's step τ is shorter than the
//! period: the robot follows its plan's inputs, one per τ, as a robot stack follows its
//! trajectory between decisions, and its speed controller keeps the speed within the model's
//! bounds.

use leapo_core::{
    robot::{BicycleModel, RobotInput, RobotState},
    runtime::{Decision, InputSource},
};

/// Pieces of a period at most.
const MAX_PIECES: f64 = 1000.0;

/// The state after `period` seconds of `decision` from `state`, by RK4 with `substeps` per
/// piece. The period is cut into pieces of at most `tau`; piece j applies the plan's input j
/// when the decision is the plan's own (piece 0 the decision's input), else the decision's
/// input throughout. In each piece the acceleration is cut so that the speed ends within
/// [v_min, v_max]: an input planned for τ and held longer must not reverse a forward-only robot
/// or drive it past its top speed. A period that is not positive and finite leaves `state` as
/// it is; a `tau` that is not is taken as the period.
pub fn follow_decision(
    model: &BicycleModel,
    state: &RobotState,
    decision: &Decision,
    tau: f64,
    period: f64,
    substeps: usize,
) -> RobotState {
    if !(period.is_finite() && period > 0.0) {
        return *state;
    }
    // A step that is not positive and finite counts as the whole period, and one too short for
    // MAX_PIECES pieces as the period's share.
    let tau = if tau.is_finite() && tau > 0.0 {
        tau.max(period / MAX_PIECES)
    } else {
        period
    };
    let follows_plan = decision.source == InputSource::Plan && !decision.passive_safety;
    let mut s = *state;
    let mut elapsed = 0.0;
    let mut j = 0;
    // A piece shorter than a nanosecond is rounding, not motion.
    while period - elapsed > 1e-9 {
        let length = tau.min(period - elapsed);
        let planned = decision
            .plan
            .inputs
            .get(j)
            .filter(|_| follows_plan && j > 0);
        let input = within_speed_bounds(model, &s, planned.unwrap_or(&decision.input), length);
        s = model.step_rk4(&s, &input, length, substeps);
        elapsed += length;
        j += 1;
    }
    s
}

/// `input` with its acceleration cut so that `length` seconds of it keep the speed within the
/// model's bounds (no cut for a speed already outside them, beyond stopping its growth).
fn within_speed_bounds(
    model: &BicycleModel,
    state: &RobotState,
    input: &RobotInput,
    length: f64,
) -> RobotInput {
    let lo = ((model.v_min - state.v) / length).min(0.0);
    let hi = ((model.v_max - state.v) / length).max(0.0);
    RobotInput {
        accel: input.accel.max(lo).min(hi),
        ..*input
    }
}
