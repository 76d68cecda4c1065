//! Tests of a recorded crowd: presence, interpolation, errors naming the file and line.

use leapo_sim::crowd::{CrowdError, Recording};
use nalgebra::Vector2;

use super::{track_lines, write_recording};

fn two_people() -> Recording {
    // Person 1 at frames 0..=40 (0-1.6 s) walking +x; person 2 at frames 20..=60 (0.8-2.4 s).
    let text = track_lines(
        1,
        0,
        &[(0.0, 0.0), (0.4, 0.0), (0.8, 0.0), (1.2, 0.0), (1.6, 0.0)],
    ) + &track_lines(
        2,
        20,
        &[(5.0, 5.0), (5.0, 4.0), (5.0, 3.0), (5.0, 2.0), (5.0, 1.0)],
    );
    let path = write_recording("two_people.txt", &text);
    Recording::load(&path, 0.4, None).unwrap()
}

fn present(r: &Recording, t: f64) -> Vec<usize> {
    r.present_at(t).map(|(j, _)| j).collect()
}

#[test]
fn a_track_is_present_from_its_first_to_its_last_frame() {
    let r = two_people();
    let (first, last) = r.span();
    assert!(first == 0.0 && (last - 2.4).abs() < 1e-12, "{first} {last}");
    assert_eq!(present(&r, 0.0), vec![0]);
    assert_eq!(present(&r, 0.79), vec![0]);
    assert_eq!(present(&r, 0.8), vec![0, 1]);
    assert_eq!(present(&r, 1.6), vec![0, 1]);
    assert_eq!(present(&r, 1.61), vec![1]);
    assert_eq!(present(&r, 2.4), vec![1]);
    assert!(present(&r, 2.41).is_empty());
    assert!(present(&r, -0.1).is_empty());
}

#[test]
fn positions_between_frames_are_interpolated() {
    let r = two_people();
    let at = |t: f64, j: usize| r.present_at(t).find(|(k, _)| *k == j).unwrap().1;
    assert!((at(0.2, 0) - Vector2::new(0.2, 0.0)).norm() < 1e-12);
    assert!((at(1.0, 1) - Vector2::new(5.0, 4.5)).norm() < 1e-12);
    assert!((at(2.4, 1) - Vector2::new(5.0, 1.0)).norm() < 1e-12);
}

#[test]
fn a_malformed_line_is_an_error_naming_file_and_line() {
    let path = write_recording("malformed.txt", "0\t1\t0.0\t0.0\n10\t1\t0.4\n");
    let e = Recording::load(&path, 0.4, None).unwrap_err();
    let text = e.to_string();
    assert!(text.contains(&format!("{}:2:", path.display())), "{text}");
}

#[test]
fn a_track_outside_the_scene_is_an_error_naming_file_and_line() {
    let text = track_lines(1, 0, &[(0.0, 0.0), (1.0, 0.0)])
        + &track_lines(7, 0, &[(3.0, 0.0), (30.0, 0.0)]);
    let path = write_recording("outside.txt", &text);
    let e = Recording::load(&path, 0.4, Some([-5.0, -5.0, 5.0, 5.0])).unwrap_err();
    assert!(
        matches!(e, CrowdError::OutsideScene { line: 4, id, .. } if id == 7.0),
        "{e:?}"
    );
    let message = e.to_string();
    assert!(
        message.contains(&format!("{}:4:", path.display())),
        "{message}"
    );
    assert!(message.contains("outside the scene"), "{message}");
    // The same file inside larger bounds loads.
    assert!(Recording::load(&path, 0.4, Some([-50.0, -50.0, 50.0, 50.0])).is_ok());
}

#[test]
fn a_recording_where_nobody_moves_is_an_error() {
    let path = write_recording("still.txt", "0\t1\t0.0\t0.0\n0\t2\t1.0\t0.0\n");
    assert!(matches!(
        Recording::load(&path, 0.4, None),
        Err(CrowdError::NoMotion { .. })
    ));
}
