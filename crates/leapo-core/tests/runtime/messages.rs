//! Tests of the navigator's messages: a sink receives every step's.

use leapo_core::{
    predictor::Predictor,
    robot::RobotState,
    runtime::{Decision, NavigatorMessages, NavigatorSettings, TrackedObject},
};

use super::{Line, line_navigator, object, reference};

/// What a caller's sink keeps of one period.
#[derive(Debug, PartialEq)]
struct Kept {
    now: f64,
    state: RobotState,
    reference_len: usize,
    decision: Decision,
    tracks: Vec<(TrackedObject, bool, usize)>,
}

fn keep(m: &NavigatorMessages<'_, Line>) -> Kept {
    Kept {
        now: m.now,
        state: *m.state,
        reference_len: m.reference.len(),
        decision: m.decision.clone(),
        tracks: m
            .tracks
            .iter()
            .map(|t| (t.object, t.prediction.is_ok(), t.predictor.n_observations()))
            .collect(),
    }
}

/// A caller-provided sink receives the messages of every step of a run: the decision the step
/// returned, and every track with its latest observation, prediction and predictor; a rejected
/// step publishes nothing.
#[test]
fn a_sink_receives_every_steps_messages() {
    let mut nav = line_navigator(NavigatorSettings::default(), None);
    let state = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let mut kept = Vec::new();
    let mut sink = |m: &NavigatorMessages<'_, Line>| kept.push(keep(m));
    let mut decisions = Vec::new();
    for k in 0..12 {
        let now = 0.1 * k as f64;
        // Object 3 is seen from the start, 5 from step 4 on.
        let ids: &[u64] = if k < 4 { &[3] } else { &[3, 5] };
        let objects: Vec<TrackedObject> = ids.iter().map(|&id| object(id, now)).collect();
        let d = nav
            .step_published(now, &state, &reference(now, 8, 0.1), &objects, &mut sink)
            .unwrap();
        decisions.push(d);
    }
    // Time going backwards is refused, and nothing is published.
    assert!(
        nav.step_published(0.5, &state, &reference(0.5, 8, 0.1), &[], &mut sink)
            .is_err()
    );
    assert_eq!(kept.len(), 12);
    for (k, (kept, decision)) in kept.iter().zip(&decisions).enumerate() {
        assert_eq!(kept.now, 0.1 * k as f64);
        assert_eq!(kept.state, state);
        assert_eq!(kept.reference_len, 8);
        assert_eq!(&kept.decision, decision, "step {k}");
        let ids: Vec<u64> = kept.tracks.iter().map(|t| t.0.id).collect();
        assert_eq!(ids, if k < 4 { vec![3] } else { vec![3, 5] }, "step {k}");
        for (object, has_prediction, observations) in &kept.tracks {
            assert_eq!(object.time, kept.now);
            assert!(has_prediction);
            let first = if object.id == 3 { 0 } else { 4 };
            assert_eq!(*observations, k + 1 - first, "step {k}, id {}", object.id);
        }
    }
}
