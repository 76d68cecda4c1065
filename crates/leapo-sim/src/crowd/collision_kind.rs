//! What kind of collision an episode had, judged at its first step in collision: whether the
//! robot could have seen it coming, and who closed the gap.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Warning below which a collision counts as [`CollisionKind::Appeared`] \[s\]: within 1 s a
/// walker at 1.3 m/s covers 1.3 m, while the pedestrian robot needs 0.6 s to brake from
/// 1.2 m/s and more to turn away, so no planner can be expected to avoid them.
pub const MIN_WARNING: f64 = 1.0;

/// Speed below which the robot counts as at rest \[m/s\].
pub const AT_REST_SPEED: f64 = 0.1;

/// The kinds of collision, in order of precedence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CollisionKind {
    /// The person had been observed for less than [`MIN_WARNING`] (e.g. a track that starts
    /// next to the robot, at a door).
    Appeared,
    /// The robot was at rest (below [`AT_REST_SPEED`]) and the person walked into it.
    AtRest,
    /// The robot was moving and its speed towards the person was at least the person's speed
    /// towards the robot: the robot drove into them.
    RobotClosed,
    /// The robot was moving but the person closed the gap faster (from the side, from behind
    /// or head-on).
    PersonClosed,
}

impl CollisionKind {
    /// Every kind, in report order.
    pub const ALL: [Self; 4] = [
        Self::Appeared,
        Self::AtRest,
        Self::RobotClosed,
        Self::PersonClosed,
    ];

    /// Its name in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }

    /// Classifies a collision with a person observed for `observed_for` seconds, at
    /// `person` moving at `person_velocity`, the robot at `robot` moving at `robot_velocity`.
    pub fn classify(
        observed_for: f64,
        robot: Vector2<f64>,
        robot_velocity: Vector2<f64>,
        person: Vector2<f64>,
        person_velocity: Vector2<f64>,
    ) -> Self {
        if observed_for < MIN_WARNING {
            return Self::Appeared;
        }
        if robot_velocity.norm() < AT_REST_SPEED {
            return Self::AtRest;
        }
        let towards_person = (person - robot)
            .try_normalize(1e-12)
            .unwrap_or_else(Vector2::zeros);
        let robot_closing = robot_velocity.dot(&towards_person);
        let person_closing = -person_velocity.dot(&towards_person);
        if robot_closing >= person_closing {
            Self::RobotClosed
        } else {
            Self::PersonClosed
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kinds_follow_warning_rest_and_who_closed() {
        let z = Vector2::zeros();
        let (robot, person) = (z, Vector2::new(0.5, 0.0));
        let fast = Vector2::new(1.0, 0.0);
        let slow = Vector2::new(0.3, 0.0);
        let c = CollisionKind::classify;
        assert_eq!(c(0.5, robot, fast, person, z), CollisionKind::Appeared);
        assert_eq!(c(2.0, robot, z, person, -fast), CollisionKind::AtRest);
        assert_eq!(c(2.0, robot, fast, person, z), CollisionKind::RobotClosed);
        assert_eq!(
            c(2.0, robot, slow, person, -fast),
            CollisionKind::PersonClosed
        );
        // From behind: the person is faster in the robot's direction.
        let behind = Vector2::new(-0.5, 0.0);
        assert_eq!(
            c(2.0, robot, slow, behind, fast),
            CollisionKind::PersonClosed
        );
    }
}
