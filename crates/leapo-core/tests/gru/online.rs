//! The online trainer's contract.

use leapo_core::gru::{GruError, GruNetwork, GruSettings, OnlineGru, Representation};
use nalgebra::Vector2;

fn arc(len: usize) -> Vec<Vector2<f64>> {
    (0..len)
        .map(|k| {
            let a = 0.08 * k as f64;
            Vector2::new(0.5 * a.cos(), 0.5 * a.sin())
        })
        .collect()
}

fn trainer() -> OnlineGru {
    OnlineGru::new(GruSettings::default()).expect("default settings are valid")
}

#[test]
fn non_finite_inputs_are_rejected_and_change_nothing() {
    let mut gru = trainer();
    let mut data = arc(10);
    data[4].y = f64::NAN;
    data[7].x = f64::INFINITY;
    let before = gru.network().clone();
    assert_eq!(
        gru.update(&data),
        Err(GruError::NonFiniteInput { index: 4 })
    );
    assert_eq!(
        gru.one_step_predictions(&data),
        Err(GruError::NonFiniteInput { index: 4 })
    );
    assert_eq!(
        gru.rollout(&data[5..], 3),
        Err(GruError::NonFiniteInput { index: 2 })
    );
    assert_eq!(gru.network(), &before);
    assert_eq!(gru.scale(), None);
    assert_eq!(gru.last_loss(), None);
}

#[test]
fn reset_restores_the_initial_parameters() {
    let mut gru = trainer();
    let initial = gru.network().clone();
    let data = arc(30);
    for _ in 0..3 {
        gru.update(&data).expect("finite data");
    }
    assert_ne!(gru.network(), &initial);
    assert!(gru.last_loss().is_some() && gru.scale().is_some());
    gru.reset();
    assert_eq!(gru.network(), &initial);
    assert_eq!(gru.last_loss(), None);
    assert_eq!(gru.scale(), None);
    // After a reset training repeats exactly: the optimiser state is gone too.
    let mut fresh = trainer();
    gru.update(&data).expect("finite data");
    fresh.update(&data).expect("finite data");
    assert_eq!(gru.network(), fresh.network());
}

#[test]
fn same_seed_gives_identical_results_and_another_seed_does_not() {
    let data = arc(40);
    let run = |seed| {
        let mut gru = OnlineGru::new(GruSettings {
            seed,
            ..GruSettings::default()
        })
        .expect("valid");
        for n in 9..=data.len() {
            gru.update(&data[..n]).expect("finite data");
        }
        (gru.rollout(&data, 8).expect("finite"), gru.last_loss())
    };
    assert_eq!(run(7), run(7));
    assert_ne!(run(7), run(8));
    let a = GruNetwork::new(16, 16, false, 3).expect("valid");
    assert_eq!(a, GruNetwork::new(16, 16, false, 3).expect("valid"));
}

#[test]
fn prediction_shapes_and_units() {
    let mut gru = trainer();
    let data = arc(20);
    assert!(gru.one_step_predictions(&[]).expect("finite").is_empty());
    assert!(
        gru.one_step_predictions(&data[..1])
            .expect("finite")
            .is_empty()
    );
    assert!(gru.rollout(&[], 5).expect("finite").is_empty());
    assert!(gru.rollout(&data, 0).expect("finite").is_empty());
    gru.update(&data[..1])
        .expect("too short to train is not an error");
    assert_eq!(gru.last_loss(), None);
    for _ in 0..5 {
        gru.update(&data).expect("finite data");
    }
    let s = gru.scale().expect("trained");
    assert!((s - 0.5).abs() < 1e-9, "scale {s}");
    let one_step = gru.one_step_predictions(&data).expect("finite");
    assert_eq!(one_step.len(), data.len() - 1);
    let rollout = gru.rollout(&data, 4).expect("finite");
    assert_eq!(rollout.len(), 4);
    // Outputs are in metres per step, of the order of the data.
    assert!(one_step.iter().chain(&rollout).all(|y| y.norm() < 5.0));
}

#[test]
fn rollout_starts_with_the_next_one_step_prediction() {
    // Without the heading frame (which depends on the latest displacements)
    // the frame is the same for a window and its extension.
    let settings = GruSettings {
        representation: Representation::Cartesian,
        ..GruSettings::default()
    };
    let mut gru = OnlineGru::new(settings).expect("valid settings");
    let data = arc(20);
    gru.update(&data).expect("finite data");
    let extended = [&data[..], &[Vector2::zeros()]].concat();
    let one_step = gru.one_step_predictions(&extended).expect("finite");
    let rollout = gru.rollout(&data, 4).expect("finite");
    assert!((rollout[0] - one_step[data.len() - 1]).norm() < 1e-12);
}

#[test]
fn heading_frame_and_speed_turn_make_predictions_rotation_equivariant() {
    let (sin, cos) = 1.3_f64.sin_cos();
    let rotate = |z: &Vector2<f64>| Vector2::new(cos * z.x - sin * z.y, sin * z.x + cos * z.y);
    let data = arc(30);
    let rotated: Vec<_> = data.iter().map(rotate).collect();
    for representation in [Representation::HeadingFrame, Representation::SpeedTurn] {
        let settings = GruSettings {
            representation,
            ..GruSettings::default()
        };
        let (mut a, mut b) = (
            OnlineGru::new(settings.clone()).expect("valid"),
            OnlineGru::new(settings).expect("valid"),
        );
        for n in 9..=data.len() {
            a.update(&data[..n]).expect("finite data");
            b.update(&rotated[..n]).expect("finite data");
        }
        let (ra, rb) = (
            a.rollout(&data, 8).expect("finite"),
            b.rollout(&rotated, 8).expect("finite"),
        );
        for (x, y) in ra.iter().zip(&rb) {
            // Speed-turn features go through atan2, whose last-bit rounding differs with the
            // rotation and is amplified by training (seen: 3e-6 to 1.2e-5 m, build to build);
            // a representation that is not equivariant is off by tenths of a metre.
            let tolerance = match representation {
                Representation::SpeedTurn => 1e-3,
                _ => 1e-9,
            };
            let error = (rotate(x) - y).norm();
            assert!(
                error < tolerance,
                "{representation:?}: rotated prediction off by {error:e}"
            );
        }
    }
    // Without the frame the network sees different numbers and disagrees.
    let off = GruSettings {
        representation: Representation::Cartesian,
        ..GruSettings::default()
    };
    let (mut a, mut b) = (
        OnlineGru::new(off.clone()).expect("valid"),
        OnlineGru::new(off).expect("valid"),
    );
    a.update(&data).expect("finite data");
    b.update(&rotated).expect("finite data");
    let (ra, rb) = (
        a.rollout(&data, 8).expect("finite"),
        b.rollout(&rotated, 8).expect("finite"),
    );
    assert!((rotate(&ra[7]) - rb[7]).norm() > 1e-6);
}

#[test]
fn network_rollout_feeds_predictions_back() {
    let net = GruNetwork::new(4, 3, true, 1).expect("valid");
    let history = arc(5);
    let rollout = net.rollout(&history, 3);
    let mut extended = history.clone();
    extended.push(rollout[0]);
    extended.push(rollout[1]);
    let forward = net.forward(&extended);
    for (r, f) in rollout.iter().zip(&forward[4..]) {
        assert!((r - f).norm() < 1e-12);
    }
}

#[test]
fn a_standing_obstacle_gives_finite_predictions() {
    let mut gru = trainer();
    let still = vec![Vector2::zeros(); 30];
    for _ in 0..3 {
        gru.update(&still).expect("finite data");
    }
    assert_eq!(gru.scale(), Some(GruSettings::default().min_scale));
    let out = gru.rollout(&still, 8).expect("finite");
    assert!(out.iter().all(|y| y.x.is_finite() && y.y.is_finite()));
}

#[test]
fn divergence_is_recovered_and_never_yields_nan() {
    // An absurd step size drives the parameters to ±1e300 and the loss to
    // infinity; the trainer must fall back to its last good parameters.
    let settings = GruSettings {
        learning_rate: 1e300,
        gradient_clip: f64::INFINITY,
        ..GruSettings::default()
    };
    let mut gru = OnlineGru::new(settings).expect("valid settings");
    let data = arc(30);
    for _ in 0..20 {
        gru.update(&data).expect("finite data");
    }
    assert!(gru.recoveries() > 0);
    assert!(gru.network().params().iter().all(|p| p.is_finite()));
    assert!(gru.last_loss().is_some_and(f64::is_finite));
    let outputs = [
        gru.one_step_predictions(&data).expect("finite"),
        gru.rollout(&data, 8).expect("finite"),
    ];
    assert!(
        outputs
            .iter()
            .flatten()
            .all(|y| y.x.is_finite() && y.y.is_finite())
    );
}

#[test]
fn settings_validation_names_the_field() {
    let field_of = |s: GruSettings| match s.validate() {
        Err(GruError::InvalidSetting(s)) => s.field,
        other => panic!("expected invalid settings, got {other:?}"),
    };
    let d = GruSettings::default;
    assert_eq!(d().validate(), Ok(()));
    assert_eq!(field_of(GruSettings { hidden: 0, ..d() }), "hidden");
    assert_eq!(field_of(GruSettings { dense: 0, ..d() }), "dense");
    assert_eq!(
        field_of(GruSettings {
            dense: 1 << 20,
            ..d()
        }),
        "dense"
    );
    assert_eq!(
        field_of(GruSettings {
            learning_rate: -1.0,
            ..d()
        }),
        "learning_rate"
    );
    assert_eq!(
        field_of(GruSettings {
            learning_rate: f64::NAN,
            ..d()
        }),
        "learning_rate"
    );
    assert_eq!(
        field_of(GruSettings {
            epochs_per_update: 0,
            ..d()
        }),
        "epochs_per_update"
    );
    assert_eq!(
        field_of(GruSettings {
            gradient_clip: 0.0,
            ..d()
        }),
        "gradient_clip"
    );
    assert_eq!(
        field_of(GruSettings {
            min_scale: 0.0,
            ..d()
        }),
        "min_scale"
    );
    assert!(OnlineGru::new(GruSettings { hidden: 0, ..d() }).is_err());
    assert!(GruNetwork::new(0, 4, false, 0).is_err());
    let message = GruSettings { hidden: 0, ..d() }
        .validate()
        .unwrap_err()
        .to_string();
    assert_eq!(
        message,
        "GRU: invalid setting `hidden` = 0: must be between 1 and MAX_WIDTH"
    );
}

/// The predictor's path (one pass, the trainer's own buffers, reused) gives exactly what the
/// separate allocating calls give, for every representation.
#[test]
fn predict_into_matches_one_step_predictions_and_rollout() {
    for representation in [
        Representation::Cartesian,
        Representation::HeadingFrame,
        Representation::SpeedTurn,
    ] {
        let mut gru = OnlineGru::new(GruSettings {
            representation,
            ..GruSettings::default()
        })
        .expect("valid settings");
        let data = arc(40);
        let (mut one_step, mut future) = (Vec::new(), Vec::new());
        for end in [40, 25, 2, 1, 0, 30] {
            let window = &data[..end];
            if end >= 2 {
                gru.update(window).expect("finite data");
            }
            gru.predict_into(window, 8, &mut one_step, &mut future)
                .expect("finite data");
            assert_eq!(one_step, gru.one_step_predictions(window).expect("finite"));
            assert_eq!(future, gru.rollout(window, 8).expect("finite"));
        }
    }
}
