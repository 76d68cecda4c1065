//! Every bad input is a typed error and changes nothing: a navigator that saw it decides the
//! next good period exactly as one that never did.

use leapo_core::{
    Error,
    planner::PlannerError,
    robot::RobotState,
    runtime::{NavigatorSettings, RuntimeError, TrackedObject},
};
use nalgebra::Vector2;

use super::{line_navigator, object, reference, timeless};

type Call = (f64, RobotState, Vec<Vector2<f64>>, Vec<TrackedObject>);
/// Whether an error is the one expected.
type Expected = fn(&Error) -> bool;

fn good(k: usize) -> Call {
    let now = 0.1 * k as f64;
    (
        now,
        RobotState::new(0.6 * k as f64, 2.0, 0.0, 6.0),
        reference(now, 8, 0.1),
        vec![object(0, now), object(1, now)],
    )
}

/// The bad calls made after period 2, each with the error kind it must give.
fn bad_calls() -> Vec<(&'static str, Call, Expected)> {
    let (now, state, r, objects) = good(3);
    let with_object = |f: &dyn Fn(&mut TrackedObject)| {
        let mut o = objects.clone();
        f(&mut o[1]);
        (now, state, r.clone(), o)
    };
    let invalid_object =
        |e: &Error| matches!(e, Error::Runtime(RuntimeError::InvalidObject { id: 1, .. }));
    vec![
        (
            "NaN position",
            with_object(&|o| o.position.x = f64::NAN),
            invalid_object,
        ),
        (
            "infinite position",
            with_object(&|o| o.position.y = f64::INFINITY),
            invalid_object,
        ),
        (
            "huge position",
            with_object(&|o| o.position.y = 1e300),
            invalid_object,
        ),
        (
            "NaN time stamp",
            with_object(&|o| o.time = f64::NAN),
            invalid_object,
        ),
        (
            "infinite time stamp",
            with_object(&|o| o.time = f64::NEG_INFINITY),
            invalid_object,
        ),
        (
            "negative radius",
            with_object(&|o| o.radius = -1.0),
            invalid_object,
        ),
        (
            "NaN radius",
            with_object(&|o| o.radius = f64::NAN),
            invalid_object,
        ),
        (
            "stamped after now",
            with_object(&|o| o.time = now + 0.01),
            |e| {
                matches!(
                    e,
                    Error::Runtime(RuntimeError::ObservationInFuture { id: 1, .. })
                )
            },
        ),
        (
            "older than the track's last",
            with_object(&|o| o.time = 0.15),
            |e| {
                matches!(
                    e,
                    Error::Runtime(RuntimeError::ObservationOutOfOrder { id: 1, .. })
                )
            },
        ),
        (
            "same stamp, other place",
            with_object(&|o| {
                o.time = 0.2;
                o.position.x += 1.0;
            }),
            |e| {
                matches!(
                    e,
                    Error::Runtime(RuntimeError::ObservationOutOfOrder { id: 1, .. })
                )
            },
        ),
        (
            "duplicate id",
            {
                let mut o = objects.clone();
                o.push(object(1, now));
                (now, state, r.clone(), o)
            },
            |e| matches!(e, Error::Runtime(RuntimeError::DuplicateId { id: 1 })),
        ),
        ("now NaN", (f64::NAN, state, r.clone(), vec![]), |e| {
            matches!(e, Error::Runtime(RuntimeError::NonFiniteTime { .. }))
        }),
        (
            "now infinite",
            (f64::INFINITY, state, r.clone(), vec![]),
            |e| matches!(e, Error::Runtime(RuntimeError::NonFiniteTime { .. })),
        ),
        ("now backwards", (0.15, state, r.clone(), vec![]), |e| {
            matches!(e, Error::Runtime(RuntimeError::TimeWentBackwards { .. }))
        }),
        (
            "NaN state",
            (
                now,
                RobotState::new(f64::NAN, 2.0, 0.0, 6.0),
                r.clone(),
                objects.clone(),
            ),
            |e| matches!(e, Error::Planner(PlannerError::NonFiniteState { .. })),
        ),
        (
            "infinite state",
            (
                now,
                RobotState::new(0.0, 2.0, 0.0, f64::INFINITY),
                r.clone(),
                objects.clone(),
            ),
            |e| matches!(e, Error::Planner(PlannerError::NonFiniteState { .. })),
        ),
        (
            "short reference",
            (now, state, r[..7].to_vec(), objects.clone()),
            |e| {
                matches!(
                    e,
                    Error::Planner(PlannerError::ReferenceLength {
                        expected: 8,
                        got: 7
                    })
                )
            },
        ),
        (
            "long reference",
            (now, state, reference(now, 9, 0.1), objects.clone()),
            |e| {
                matches!(
                    e,
                    Error::Planner(PlannerError::ReferenceLength {
                        expected: 8,
                        got: 9
                    })
                )
            },
        ),
        (
            "NaN reference",
            {
                let mut r = r.clone();
                r[3].y = f64::NAN;
                (now, state, r, objects.clone())
            },
            |e| {
                matches!(
                    e,
                    Error::Planner(PlannerError::NonFiniteReference { step: 4 })
                )
            },
        ),
    ]
}

#[test]
fn every_bad_input_is_an_error_that_changes_nothing() {
    for (what, (now, state, r, objects), is_expected) in bad_calls() {
        let mut clean = line_navigator(NavigatorSettings::default(), None);
        let mut hit = line_navigator(NavigatorSettings::default(), None);
        for k in 0..3 {
            let (now, state, r, objects) = good(k);
            clean.step(now, &state, &r, &objects).unwrap();
            hit.step(now, &state, &r, &objects).unwrap();
        }
        let e = hit.step(now, &state, &r, &objects).unwrap_err();
        assert!(is_expected(&e), "{what}: {e:?}");
        assert!(!e.to_string().is_empty());
        assert_eq!(hit.tracked_ids(), clean.tracked_ids(), "{what}");
        for k in 3..5 {
            let (now, state, r, objects) = good(k);
            let a = timeless(clean.step(now, &state, &r, &objects).unwrap());
            let b = timeless(hit.step(now, &state, &r, &objects).unwrap());
            assert_eq!(a, b, "{what}: period {k} differs after the bad call");
            for id in [0, 1] {
                assert_eq!(
                    hit.predictor(id).unwrap().observations,
                    clean.predictor(id).unwrap().observations,
                    "{what}"
                );
            }
        }
    }
}
