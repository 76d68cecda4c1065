//! Tests of the confidence schedule γ_i: constant and linear levels, bad levels refused.

use leapo_core::chance::{ChanceError, ConfidenceSchedule};

#[test]
fn constant_and_linear_levels() {
    assert_eq!(ConfidenceSchedule::Constant(0.9).at(5, 8), 0.9);
    let s = ConfidenceSchedule::Linear {
        first: 0.99,
        last: 0.9,
    };
    assert!((s.at(1, 8) - 0.99).abs() < 1e-15);
    assert!((s.at(8, 8) - 0.9).abs() < 1e-15);
    assert!(s.at(4, 8) < s.at(3, 8));
}

#[test]
fn levels_outside_the_open_unit_interval_are_rejected() {
    for g in [0.0, 1.0, -0.5, 1.5, f64::NAN] {
        let err = ConfidenceSchedule::Constant(g).validate().unwrap_err();
        assert!(matches!(
            err,
            ChanceError::ConfidenceOutOfRange {
                field: "confidence",
                ..
            }
        ));
        assert!(err.to_string().contains("(0, 1)"), "{err}");
    }
    let err = ConfidenceSchedule::Linear {
        first: 0.9,
        last: 0.99,
    }
    .validate()
    .unwrap_err();
    assert!(matches!(err, ChanceError::NotDecaying { .. }));
    let err = ConfidenceSchedule::Linear {
        first: 0.99,
        last: 0.0,
    }
    .validate()
    .unwrap_err();
    assert!(matches!(
        err,
        ChanceError::ConfidenceOutOfRange { field: "last", .. }
    ));
}
