//! `eval-tracks`: files, tracks, windows, scores (mirrors `src/tracks/`).

mod calibrate;
mod combine;
mod damp;
mod ethucy;
mod evaluate;

use std::path::PathBuf;

use leapo_sim::tracks::WindowRecord;
use nalgebra::Vector2;

/// Horizon of the hand-made windows.
pub const H: usize = 3;
/// Frame step of the hand-made windows.
pub const STEP: f64 = 10.0;

/// One track of `n` windows made at frames 0, 10, 20, ..., each with the same error,
/// displacement and variance at every step.
pub fn windows(
    n: usize,
    error: Vector2<f64>,
    displacement: Vector2<f64>,
    variance: f64,
) -> Vec<Vec<WindowRecord>> {
    vec![
        (0..n)
            .map(|k| WindowRecord {
                end: k,
                frame: k as f64 * STEP,
                errors: vec![error; H],
                displacement: vec![displacement; H],
                variance: vec![Vector2::repeat(variance); H],
                inside: vec![true; H],
                predict_us: 1.0,
            })
            .collect(),
    ]
}

/// Writes `text` to a fresh file in the temp dir and returns its path.
pub fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("leapo-tracks-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// `frame ped_id x y` lines of pedestrian `id` at frames `start, start + step, ...`.
pub fn lines(id: u32, start: u32, step: u32, points: &[(f64, f64)]) -> String {
    points
        .iter()
        .enumerate()
        .map(|(k, (x, y))| format!("{}\t{id}.0\t{x}\t{y}\n", start + k as u32 * step))
        .collect()
}
