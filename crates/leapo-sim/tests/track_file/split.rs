//! Tests of splitting rows into tracks: the frame step from the data, duplicates, gaps.

use leapo_sim::track_file::{TrackFileError, parse_rows, split_tracks};

fn split(text: &str, dt: f64) -> Result<leapo_sim::track_file::SceneTracks, TrackFileError> {
    split_tracks("scene.txt", &parse_rows("scene.txt", text).unwrap(), dt)
}

#[test]
fn frame_step_is_read_from_the_data_and_tracks_are_per_id() {
    // Two pedestrians, interleaved and unsorted; 10 frame numbers per step.
    let s = split("20 2 0 0\n0 1 0 0\n10 1 1 0\n10 2 0 1\n20 1 2 0\n", 0.4).unwrap();
    assert_eq!(s.frame_step, Some(10.0));
    assert_eq!(s.tracks.len(), 2);
    let (a, b) = (&s.tracks[0], &s.tracks[1]);
    assert_eq!((a.id, b.id), (2.0, 1.0));
    assert_eq!(b.frames, vec![0.0, 10.0, 20.0]);
    assert_eq!(b.times, vec![0.0, 0.4, 0.8]);
    assert_eq!(b.lines, vec![2, 3, 5]);
    // Times count from the file's first frame, at any dt.
    assert_eq!(a.times, vec![0.4, 0.8]);
    let s = split("5 1 0 0\n6 1 1 0\n7 1 2 0\n", 0.1).unwrap();
    assert_eq!(s.frame_step, Some(1.0));
    assert!((s.tracks[0].times[2] - 0.2).abs() < 1e-12);
}

#[test]
fn duplicated_frame_and_id_names_both_lines() {
    let e = split("0 1 0 0\n10 1 1 0\n0 2 5 5\n10 1 1.1 0\n", 0.4).unwrap_err();
    assert!(
        matches!(
            e,
            TrackFileError::DuplicateObservation {
                line: 4,
                first_line: 2,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(
        e.to_string().starts_with("scene.txt:4: pedestrian 1"),
        "{e}"
    );
}

#[test]
fn non_uniform_steps_name_the_line() {
    // Pedestrian 1 skips frame 20.
    let e = split("0 1 0 0\n10 1 1 0\n0 2 0 0\n10 2 0 0\n30 1 3 0\n", 0.4).unwrap_err();
    assert!(
        matches!(
            e,
            TrackFileError::NonUniformStep {
                line: 5,
                previous_line: 2,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().starts_with("scene.txt:5:"), "{e}");
    assert!(e.to_string().contains("frame step is 10"), "{e}");
    // A step that is not a multiple either.
    let e = split("0 1 0 0\n10 1 1 0\n25 1 2 0\n", 0.4).unwrap_err();
    assert!(e.to_string().starts_with("scene.txt:3:"), "{e}");
}
