//! Tests of episode placement: deterministic, inside the scene, within the recording.

use leapo_sim::crowd::{CrowdScenario, Recording, place_episodes};

use super::{track_lines, write_recording};

fn scene() -> (CrowdScenario, Recording) {
    // Two people crossing a 20 m x 10 m scene over 40 s.
    let a: Vec<(f64, f64)> = (0..=100).map(|k| (0.2 * k as f64, 0.0)).collect();
    let b: Vec<(f64, f64)> = (0..=100).map(|k| (20.0 - 0.2 * k as f64, 10.0)).collect();
    let path = write_recording(
        "placement.txt",
        &(track_lines(1, 0, &a) + &track_lines(2, 0, &b)),
    );
    (
        CrowdScenario::around(&path),
        Recording::load(&path, 0.4, None).unwrap(),
    )
}

#[test]
fn episodes_are_deterministic_and_do_not_depend_on_their_number() {
    let (s, r) = scene();
    let ten = place_episodes(&s, &r, 10, 3).unwrap();
    assert_eq!(ten, place_episodes(&s, &r, 10, 3).unwrap());
    assert_eq!(ten[..4], place_episodes(&s, &r, 4, 3).unwrap()[..]);
    assert_ne!(ten, place_episodes(&s, &r, 10, 4).unwrap());
}

#[test]
fn episodes_cross_the_scene_inside_it_within_the_recording() {
    let (s, r) = scene();
    for t in place_episodes(&s, &r, 20, 0).unwrap() {
        for p in [t.start, t.goal] {
            assert!(
                (1.0..=19.0).contains(&p[0]) && (1.0..=9.0).contains(&p[1]),
                "{t:?}"
            );
        }
        // Along the longer side (x), from one tenth to the other.
        assert!((t.goal[0] - t.start[0]).abs() > 0.8 * 18.0, "{t:?}");
        assert!(
            t.start_time >= 0.0 && t.start_time + t.time_limit <= 40.0 + 1e-9,
            "{t:?}"
        );
    }
}
