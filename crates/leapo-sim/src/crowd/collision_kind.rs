//! The kinds of an episode's first collision, judged at its first step in collision: whether
//! the robot was moving, who closed the gap, and whether the robot could have seen it coming.
//! A collision carries every kind that applies.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Warning below which a collision counts as [`CollisionKind::Appeared`] \[s\]: within 1 s a
/// walker at 1.3 m/s covers 1.3 m, while the pedestrian robot needs 0.6 s to brake from
/// 1.2 m/s and more to turn away, so no planner can be expected to avoid them.
pub const MIN_WARNING: f64 = 1.0;

/// Speed above which the robot counts as moving, at or below which as at rest \[m/s\].
pub const AT_REST_SPEED: f64 = 0.1;

/// One kind of collision; [`CollisionKind::classify`] gives every kind that applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CollisionKind {
    /// The robot moved faster than [`AT_REST_SPEED`] at contact.
    RobotMoving,
    /// The robot was at rest (at most [`AT_REST_SPEED`]): the person walked into it (passive
    /// safety holds).
    AtRest,
    /// The robot's speed towards the person was at least the person's towards the robot: the
    /// robot drove into them.
    RobotClosed,
    /// The person closed the gap faster (from the side, from behind or head-on).
    PersonClosed,
    /// The person had been observed for less than [`MIN_WARNING`] (e.g. a track that starts
    /// next to the robot, at a door).
    Appeared,
}

impl CollisionKind {
    /// Every kind, in report order.
    pub const ALL: [Self; 5] = [
        Self::RobotMoving,
        Self::AtRest,
        Self::RobotClosed,
        Self::PersonClosed,
        Self::Appeared,
    ];

    /// Its name in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }

    /// The kinds, in [`Self::ALL`]'s order, of a collision with a person observed for
    /// `observed_for` seconds, at `person` moving at `person_velocity`, the robot at `robot`
    /// moving at `robot_velocity`: exactly one of moving / at rest, exactly one of robot closed
    /// / person closed, and appeared when it applies.
    pub fn classify(
        observed_for: f64,
        robot: Vector2<f64>,
        robot_velocity: Vector2<f64>,
        person: Vector2<f64>,
        person_velocity: Vector2<f64>,
    ) -> Vec<Self> {
        let mut kinds = Vec::with_capacity(3);
        kinds.push(if robot_velocity.norm() > AT_REST_SPEED {
            Self::RobotMoving
        } else {
            Self::AtRest
        });
        let towards_person = (person - robot)
            .try_normalize(1e-12)
            .unwrap_or_else(Vector2::zeros);
        let robot_closing = robot_velocity.dot(&towards_person);
        let person_closing = -person_velocity.dot(&towards_person);
        kinds.push(if robot_closing >= person_closing {
            Self::RobotClosed
        } else {
            Self::PersonClosed
        });
        if observed_for < MIN_WARNING {
            kinds.push(Self::Appeared);
        }
        kinds
    }

    /// Whether a collision of `kinds` counts as avoidable by the robot: it was moving and the
    /// person had not just appeared.
    pub fn avoidable(kinds: &[Self]) -> bool {
        kinds.contains(&Self::RobotMoving) && !kinds.contains(&Self::Appeared)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use CollisionKind::*;

    #[test]
    fn every_kind_that_applies_is_given() {
        let z = Vector2::zeros();
        let (robot, person) = (z, Vector2::new(0.5, 0.0));
        let fast = Vector2::new(1.0, 0.0);
        let slow = Vector2::new(0.3, 0.0);
        let c = CollisionKind::classify;
        assert_eq!(
            c(0.5, robot, fast, person, z),
            vec![RobotMoving, RobotClosed, Appeared]
        );
        assert_eq!(c(2.0, robot, z, person, -fast), vec![AtRest, PersonClosed]);
        assert_eq!(
            c(2.0, robot, fast, person, z),
            vec![RobotMoving, RobotClosed]
        );
        assert_eq!(
            c(2.0, robot, slow, person, -fast),
            vec![RobotMoving, PersonClosed]
        );
        // From behind: the person is faster in the robot's direction.
        let behind = Vector2::new(-0.5, 0.0);
        assert_eq!(
            c(2.0, robot, slow, behind, fast),
            vec![RobotMoving, PersonClosed]
        );
        // 0.1 m/s is still at rest.
        let creeping = Vector2::new(AT_REST_SPEED, 0.0);
        assert_eq!(c(2.0, robot, creeping, person, z)[0], AtRest);
    }

    #[test]
    fn avoidable_means_moving_and_not_appeared() {
        assert!(CollisionKind::avoidable(&[RobotMoving, PersonClosed]));
        assert!(!CollisionKind::avoidable(&[
            RobotMoving,
            RobotClosed,
            Appeared
        ]));
        assert!(!CollisionKind::avoidable(&[AtRest, PersonClosed]));
    }
}
