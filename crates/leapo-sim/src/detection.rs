//! Detection: what the robot perceives of the world, as the navigator's input.

use leapo_core::runtime::TrackedObject;
use nalgebra::Vector2;

/// The obstacles the robot perceives at `time` from `robot`: each whose true centre is within
/// `range` of it (the paper's detection range R_d), observed exactly, with its index in
/// `centres` as id. An obstacle that leaves the range is not reported, so the navigator forgets
/// it (the paper deletes its recordings then).
pub fn detect(
    time: f64,
    robot: Vector2<f64>,
    centres: impl IntoIterator<Item = (Vector2<f64>, f64)>,
    range: f64,
) -> Vec<TrackedObject> {
    centres
        .into_iter()
        .enumerate()
        .filter(|(_, (centre, _))| in_range(robot, *centre, range))
        .map(|(j, (position, radius))| TrackedObject {
            id: j as u64,
            time,
            position,
            radius,
        })
        .collect()
}

/// Whether `centre` is within `range` of `robot`.
pub fn in_range(robot: Vector2<f64>, centre: Vector2<f64>, range: f64) -> bool {
    (centre - robot).norm() <= range
}
