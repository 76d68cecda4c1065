//! `eval-tracks`: files, tracks, windows, scores (mirrors `src/tracks/`).

mod calibrate;
mod combine;
mod ethucy;
mod evaluate;
mod read;
mod split;

use std::path::PathBuf;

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
