//! A person present at one step of an episode, as the world sees them.

use nalgebra::Vector2;

/// Where a person is, how fast they move and how big they are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Person {
    /// Their id (a recording's track index, or a walker's id).
    pub id: usize,
    /// Centre \[m\].
    pub position: Vector2<f64>,
    /// Velocity \[m/s\].
    pub velocity: Vector2<f64>,
    /// Disc radius \[m\].
    pub radius: f64,
}
