//! An episode's task and people, and the episodes of a scenario.

use super::{
    CrowdError, CrowdScenario, OrcaCrowd, People, PeopleMotion, Recording, Task, place_episode,
};

/// One episode before it runs: the robot's task and the people around it.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeSetup<'a> {
    /// The robot's task.
    pub task: Task,
    /// The people at the episode's start.
    pub people: People<'a>,
}

/// Episodes 0..n of `scenario` with `seed` ([`setup_episode`] each).
///
/// # Errors
/// As [`setup_episode`], for the first episode that fails.
pub fn setup_episodes<'a>(
    scenario: &CrowdScenario,
    recording: Option<&'a Recording>,
    n: usize,
    seed: u64,
    motion: Option<PeopleMotion>,
    robot_visible: Option<bool>,
) -> Result<Vec<EpisodeSetup<'a>>, CrowdError> {
    (0..n)
        .map(|e| setup_episode(scenario, recording, e, seed, motion, robot_visible))
        .collect()
}

/// Episode `e` of `scenario` with `seed`. A circle crossing draws its humans
/// ([`super::CircleCrossing::walkers`]), who see the robot when `robot_visible` says so, else
/// as its layout says. A recording (`recording`, loaded from the scenario's) places the task
/// ([`place_episode`]) and its people move by `motion` (default replay); ORCA people see the
/// robot unless `robot_visible` is `Some(false)`.
///
/// # Errors
/// [`CrowdError::Placement`] when the episode cannot be placed, [`CrowdError::Invalid`] for
/// replayed circle-crossing people, a visibility for replayed people, or a recording scenario
/// without its recording.
pub fn setup_episode<'a>(
    scenario: &CrowdScenario,
    recording: Option<&'a Recording>,
    e: usize,
    seed: u64,
    motion: Option<PeopleMotion>,
    robot_visible: Option<bool>,
) -> Result<EpisodeSetup<'a>, CrowdError> {
    let invalid = |field: &str, reason: &str| CrowdError::Invalid {
        scenario: scenario.name.clone(),
        field: field.into(),
        reason: reason.into(),
    };
    if let Some(layout) = &scenario.circle_crossing {
        if motion == Some(PeopleMotion::Replay) {
            return Err(invalid(
                "circle_crossing",
                "its people are ORCA walkers, there is no recording to replay",
            ));
        }
        let visible = robot_visible.unwrap_or(layout.robot_visible);
        let walkers = layout.walkers(e, seed)?;
        return Ok(EpisodeSetup {
            task: layout.task(),
            people: People::Orca(OrcaCrowd::new(walkers, scenario.orca.clone(), visible)),
        });
    }
    let motion = motion.unwrap_or_default();
    if motion == PeopleMotion::Replay && robot_visible.is_some() {
        return Err(invalid(
            "robot_visible",
            "replayed people never see the robot: visibility needs ORCA people (--people orca)",
        ));
    }
    let (Some(spec), Some(recording)) = (&scenario.recording, recording) else {
        return Err(invalid("recording", "the recording is not loaded"));
    };
    let task = place_episode(scenario, recording, e, seed)?;
    let clock = spec.time_offset + task.start_time;
    let people = match motion {
        PeopleMotion::Replay => People::Replay {
            recording,
            clock,
            radius: spec.radius,
        },
        PeopleMotion::Orca => People::Orca(OrcaCrowd::from_recording(
            recording,
            clock,
            task.time_limit,
            spec.radius,
            scenario.orca.clone(),
            robot_visible.unwrap_or(true),
        )),
    };
    Ok(EpisodeSetup { task, people })
}
