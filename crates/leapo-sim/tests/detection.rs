//! Tests of detection: the obstacles within range, by index.

use leapo_sim::detection::detect;
use nalgebra::Vector2;

/// Only obstacles within the range are reported, with their index as id, at the given time.
#[test]
fn detection_reports_the_obstacles_in_range_by_index() {
    let robot = Vector2::new(1.0, 2.0);
    let centres = [
        (Vector2::new(21.0, 2.0), 2.0),  // exactly 20 m: in
        (Vector2::new(21.0, 2.1), 1.0),  // just beyond
        (Vector2::new(-5.0, -3.0), 0.5), // 7.8 m
    ];
    let seen = detect(4.2, robot, centres, 20.0);
    assert_eq!(seen.iter().map(|o| o.id).collect::<Vec<_>>(), vec![0, 2]);
    assert!(seen.iter().all(|o| o.time == 4.2));
    assert_eq!(seen[1].position, centres[2].0);
    assert_eq!(seen[1].radius, 0.5);
}
