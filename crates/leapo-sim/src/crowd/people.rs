//! The people of one episode: replayed as recorded, or driven by ORCA.

use nalgebra::Vector2;

use super::{OrcaCrowd, Person, Recording, RobotDisc};

/// Where an episode's people come from.
#[derive(Debug, Clone, PartialEq)]
pub enum People<'a> {
    /// The recording as recorded, from recording time `clock` on: nobody sees the robot.
    Replay {
        /// The recording.
        recording: &'a Recording,
        /// Its time at the episode's start \[s\].
        clock: f64,
        /// Every person's disc radius \[m\].
        radius: f64,
    },
    /// ORCA walkers at the episode's start.
    Orca(OrcaCrowd),
}

impl People<'_> {
    /// Everybody present at episode time `t` (for [`People::Orca`], its current time).
    pub fn present(&self, t: f64) -> Vec<Person> {
        match self {
            Self::Replay {
                recording,
                clock,
                radius,
            } => {
                let time = clock + t;
                recording
                    .tracks
                    .iter()
                    .enumerate()
                    .filter_map(|(id, track)| {
                        let position = track.position_at(time, recording.step)?;
                        let velocity = track
                            .velocity_at(time, recording.step)
                            .unwrap_or_else(Vector2::zeros);
                        Some(Person {
                            id,
                            position,
                            velocity,
                            radius: *radius,
                        })
                    })
                    .collect()
            }
            Self::Orca(crowd) => crowd.present(),
        }
    }

    /// Moves the people on by `dt` seconds, while the robot is `robot` (replayed people
    /// ignore it).
    pub fn advance(&mut self, dt: f64, robot: &RobotDisc) {
        if let Self::Orca(crowd) = self {
            crowd.step(dt, robot);
        }
    }
}
