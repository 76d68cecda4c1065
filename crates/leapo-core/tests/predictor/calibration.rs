//! Calibration after an abrupt manoeuvre: the boxes widen within a few periods of a switch.

use leapo_core::predictor::{Calibration, ObstaclePredictor, Predictor, PredictorSettings};
use nalgebra::Vector2;

/// Straight at 3 m/s along x for 4 s, then a sudden turn to 3 m/s along y, positions every
/// 0.1 s with a deterministic jitter of a few centimetres (a hash of the step, not a model).
fn abrupt_turn(steps: usize) -> Vec<Vector2<f64>> {
    turn(steps, 0.1)
}

/// As [`abrupt_turn`], with a jitter of at most `jitter_scale` / 2 per axis (0: noise-free).
fn turn(steps: usize, jitter_scale: f64) -> Vec<Vector2<f64>> {
    let jitter = |k: usize, axis: u64| {
        let h = (k as u64 + 1)
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(axis.wrapping_mul(0xBF58_476D_1CE4_E5B9));
        ((h >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * jitter_scale
    };
    let mut p = Vector2::new(0.0, 0.0);
    (0..steps)
        .map(|k| {
            let v = if k < SWITCH {
                Vector2::new(3.0, 0.0)
            } else {
                Vector2::new(0.0, 3.0)
            };
            p += v * 0.1;
            p + Vector2::new(jitter(k, 1), jitter(k, 2))
        })
        .collect()
}

/// The period at which the obstacle turns.
const SWITCH: usize = 40;

/// The step-8 half-widths (x, y) of the predictions made at every period, and the share of the
/// boxes of the predictions made in the 8 periods after the turn that hold the truth.
fn run(calibration: Calibration) -> (Vec<Vector2<f64>>, f64) {
    let settings = PredictorSettings {
        calibration,
        ..PredictorSettings::default()
    };
    let track = abrupt_turn(SWITCH + 20);
    let mut p = ObstaclePredictor::new(settings).unwrap();
    let (mut widths, mut inside, mut total) = (Vec::new(), 0, 0);
    for (k, position) in track.iter().enumerate().take(SWITCH + 10) {
        p.observe(0.1 * k as f64, *position).unwrap();
        let prediction = p.predict().unwrap();
        widths.push(prediction.half_widths()[7]);
        if (SWITCH..SWITCH + 8).contains(&k) {
            for i in 1..=8 {
                total += 1;
                inside += usize::from(prediction.box_contains(i, &track[k + i]).unwrap());
            }
        }
    }
    (widths, inside as f64 / total as f64)
}

#[test]
fn boxes_widen_within_a_few_periods_of_an_abrupt_turn() {
    let (widths, coverage) = run(Calibration::default());
    let Calibration::MissRatio { window, .. } = Calibration::default() else {
        panic!("the default is the miss ratio");
    };
    let (_, untested) = run(Calibration::MissRatio {
        window,
        manoeuvre_significance: 0.0,
        manoeuvre_window: 1,
        manoeuvre_hold: 0,
    });
    println!("{widths:?} {coverage} {untested}");
    // Within 3 periods of the turn the step-8 box is wider along the new heading.
    let before = widths[SWITCH - 1];
    let after = widths[SWITCH + 2];
    assert!(after.y > 2.0 * before.y, "{before} -> {after}");
    // The boxes made right after the turn hold the truth more often than without the test.
    assert!(coverage >= untested + 0.2, "{coverage} vs {untested}");
}

/// The predictions made at every period of `track` (observed from period 0 on) by a predictor
/// of horizon `horizon` with `calibration`.
fn predictions(
    track: &[Vector2<f64>],
    horizon: usize,
    calibration: Calibration,
) -> Vec<leapo_core::predictor::Prediction> {
    let settings = PredictorSettings {
        horizon,
        calibration,
        ..PredictorSettings::default()
    };
    let mut p = ObstaclePredictor::new(settings).unwrap();
    track
        .iter()
        .enumerate()
        .map(|(k, position)| {
            p.observe(0.1 * k as f64, *position).unwrap();
            p.predict().unwrap()
        })
        .collect()
}

/// The default calibration with the manoeuvre test switched off.
fn untested() -> Calibration {
    let Calibration::MissRatio { window, .. } = Calibration::default() else {
        panic!("the default is the miss ratio");
    };
    Calibration::MissRatio {
        window,
        manoeuvre_significance: 0.0,
        manoeuvre_window: 1,
        manoeuvre_hold: 0,
    }
}

/// The periods at which the step-1 box of the default calibration is wider than without the
/// manoeuvre test.
fn widened_periods(track: &[Vector2<f64>], horizon: usize) -> Vec<usize> {
    let tested = predictions(track, horizon, Calibration::default());
    let plain = predictions(track, horizon, untested());
    tested
        .iter()
        .zip(&plain)
        .enumerate()
        .filter(|(_, (t, u))| t.half_widths()[0].max() > u.half_widths()[0].max() * (1.0 + 1e-9))
        .map(|(k, _)| k)
        .collect()
}

#[test]
fn noise_free_calm_motion_is_not_widened_and_a_noise_free_turn_is_within_two_periods() {
    let track = turn(SWITCH + 20, 0.0);
    let widened = widened_periods(&track, 8);
    // Straight and noise-free before the turn: no period widened.
    assert!(widened.iter().all(|&k| k >= SWITCH), "{widened:?}");
    // The turn shows in the miss realised at the period after it; widened from then on.
    assert!(
        widened.first().is_some_and(|&k| k <= SWITCH + 2),
        "{widened:?}"
    );
    // Calm noise-free motion keeps boxes that hold the truth: every box of the straight part.
    let straight = predictions(&track[..SWITCH], 8, Calibration::default());
    for (k, prediction) in straight.iter().enumerate().skip(10) {
        for i in 1..=8.min(SWITCH - 1 - k) {
            assert_eq!(
                prediction.box_contains(i, &track[k + i]),
                Some(true),
                "{k} + {i}"
            );
        }
    }
}

#[test]
fn the_widening_lasts_as_many_periods_at_a_horizon_of_30_as_at_8() {
    let track = abrupt_turn(SWITCH + 40);
    let (short, long) = (widened_periods(&track, 8), widened_periods(&track, 30));
    assert!(!short.is_empty(), "the turn widens the boxes");
    // The hold is in periods: the widening after the turn ends within a few periods of the
    // same period for any H (the models' means differ a little with H), long before a hold of
    // H − 1 = 29 periods after the last failing miss would let it.
    let end = |w: &[usize]| w.iter().copied().filter(|&k| k >= SWITCH).max().unwrap();
    assert!(end(&long) <= end(&short) + 3, "{short:?} vs {long:?}");
    assert!(end(&long) < SWITCH + 20, "{long:?}");
    // Every step of the long horizon is calibrated: the step-30 box made after the turn is
    // wider than the model's claim, and no step is narrower than the one before.
    let p = &predictions(&track, 30, Calibration::default())[SWITCH + 3];
    let claimed = &predictions(&track, 30, Calibration::Model)[SWITCH + 3];
    assert!(p.half_widths()[29].max() > claimed.half_widths()[29].max());
    for i in 1..30 {
        assert!(
            p.variance()[i].x >= p.variance()[i - 1].x
                && p.variance()[i].y >= p.variance()[i - 1].y,
            "step {}",
            i + 1
        );
    }
}
