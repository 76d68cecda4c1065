//! Tests of the crowd oracle: the recorded future, the last position past a track's end.

use leapo_core::predictor::Predictor;
use leapo_sim::crowd::{CrowdOracle, Recording};
use nalgebra::Vector2;

use super::{track_lines, write_recording};

#[test]
fn the_oracle_predicts_the_recorded_future_and_holds_the_last_position() {
    // Walking +x at 1 m/s from (0, 1) for 2 s (frames 0.4 s apart).
    let positions: Vec<(f64, f64)> = (0..=5).map(|k| (0.4 * k as f64, 1.0)).collect();
    let path = write_recording("oracle.txt", &track_lines(1, 0, &positions));
    let recording = Recording::load(&path, 0.4, None).unwrap();
    // Episode time 0 is recording time 0.5.
    let mut oracle = CrowdOracle::recorded(recording.tracks[0].clone(), 0.4, 0.5, 16, 0.1);
    oracle.observe(0.0, Vector2::new(0.5, 1.0)).unwrap();
    let p = oracle.predict().unwrap();
    assert_eq!(p.mean().len(), 16);
    for (i, m) in p.mean().iter().enumerate() {
        // Recording time 0.5 + 0.1 (i + 1), capped at the track's end at 2 s.
        let x = (0.5 + 0.1 * (i + 1) as f64).min(2.0);
        assert!((m - Vector2::new(x, 1.0)).norm() < 1e-9, "step {i}: {m}");
    }
    assert!(p.half_widths().iter().all(|d| d.norm() == 0.0));
}
