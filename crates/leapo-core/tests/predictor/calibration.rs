//! Calibration after an abrupt manoeuvre: the boxes widen within a few periods of a switch.

use leapo_core::predictor::{Calibration, ObstaclePredictor, Predictor, PredictorSettings};
use nalgebra::Vector2;

/// Straight at 3 m/s along x for 4 s, then a sudden turn to 3 m/s along y, positions every
/// 0.1 s with a deterministic jitter of a few centimetres (a hash of the step, not a model).
fn abrupt_turn(steps: usize) -> Vec<Vector2<f64>> {
    let jitter = |k: usize, axis: u64| {
        let h = (k as u64 + 1)
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(axis.wrapping_mul(0xBF58_476D_1CE4_E5B9));
        ((h >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.1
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
    });
    println!("{widths:?} {coverage} {untested}");
    // Within 3 periods of the turn the step-8 box is wider along the new heading.
    let before = widths[SWITCH - 1];
    let after = widths[SWITCH + 2];
    assert!(after.y > 2.0 * before.y, "{before} -> {after}");
    // The boxes made right after the turn hold the truth more often than without the test.
    assert!(coverage >= untested + 0.2, "{coverage} vs {untested}");
}
