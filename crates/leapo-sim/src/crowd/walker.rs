//! A person driven by ORCA: where they start and when, where they head and how fast.

use nalgebra::Vector2;

/// One ORCA walker, on the episode's clock.
#[derive(Debug, Clone, PartialEq)]
pub struct Walker {
    /// Their id in observations (a recording's track index, or 0..n).
    pub id: usize,
    /// Where they appear \[m\].
    pub start: Vector2<f64>,
    /// Where they head \[m\].
    pub goal: Vector2<f64>,
    /// Episode time at which they appear \[s\].
    pub appear: f64,
    /// Preferred (and largest) speed \[m/s\].
    pub speed: f64,
    /// Disc radius \[m\].
    pub radius: f64,
    /// Episode time after which, once at the goal, they leave (a recorded track's end); `None`:
    /// they stay at the goal (CrowdNav's humans).
    pub leave_after: Option<f64>,
}
