//! Crowd tests and the helpers they share: synthetic recordings written to a scratch folder.

mod circle_crossing;
mod cli;
mod crowd_oracle;
mod episode;
mod episode_log;
mod loop_config;
mod orca_crowd;
mod placement;
mod recording;
mod robot_motion;

use std::path::PathBuf;

use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopConfig, LoopOptions},
    crowd::{CrowdScenario, EpisodeSetup, People, Recording, Task},
};

/// `scenario`'s robot with predictor `kind` and seed `seed`, as `leapo-sim crowd` runs it.
pub fn robot_config(scenario: &CrowdScenario, kind: PredictorKind, seed: u64) -> LoopConfig {
    let options = LoopOptions {
        predictor: Some(kind),
        ..LoopOptions::default()
    };
    scenario.loop_config(&options, seed).unwrap()
}

/// Writes `text` as recording `name` in this process's scratch folder and returns its path.
pub fn write_recording(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("leapo-crowd-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// A `frame ped_id x y` text: person `id` at `positions`, one every 10 frames from `first`.
pub fn track_lines(id: u32, first: u32, positions: &[(f64, f64)]) -> String {
    positions
        .iter()
        .enumerate()
        .map(|(k, (x, y))| format!("{}\t{id}\t{x}\t{y}\n", first + 10 * k as u32))
        .collect()
}

/// Recording `name`: two people crossing a 20 m x 4 m strip in opposite directions over 40 s.
pub fn two_walkers(name: &str) -> PathBuf {
    let a: Vec<(f64, f64)> = (0..=100).map(|k| (0.2 * k as f64, 3.0)).collect();
    let b: Vec<(f64, f64)> = (0..=100).map(|k| (20.0 - 0.2 * k as f64, 7.0)).collect();
    write_recording(name, &(track_lines(1, 0, &a) + &track_lines(2, 0, &b)))
}

/// `task` among `recording`'s people replayed from the task's start time (0.3 m discs).
pub fn replay<'a>(recording: &'a Recording, task: &Task) -> EpisodeSetup<'a> {
    EpisodeSetup {
        task: task.clone(),
        people: People::Replay {
            recording,
            clock: task.start_time,
            radius: 0.3,
        },
    }
}

/// `leapo-sim crowd --json`'s output `out`: one object per line.
pub fn json_lines(out: Vec<u8>) -> Vec<serde_json::Value> {
    String::from_utf8(out)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}
