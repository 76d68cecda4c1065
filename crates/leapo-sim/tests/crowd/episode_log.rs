//! Tests of a crowd episode's MCAP log: every person present, and the plan.

use std::collections::BTreeMap;

use foxglove::messages::{SceneUpdate, scene_entity_deletion::Type as DeletionType};
use leapo_sim::{
    PredictorKind,
    crowd::{CrowdScenario, EpisodeMetrics, Recording, Task, run_episode},
    mcap_log::{episode_messages, write_episode_file},
};

use super::{replay, robot_config, track_lines, write_recording};

#[test]
fn a_crowd_episode_log_shows_every_person_present_and_the_plan() {
    // One person crossing the robot's path, one far beyond detection range (never tracked).
    let crossing: Vec<(f64, f64)> = (0..=30).map(|k| (4.0, -5.0 + 0.5 * k as f64)).collect();
    let far: Vec<(f64, f64)> = (0..=60).map(|k| (30.0, 0.1 * k as f64)).collect();
    let path = write_recording(
        "logged.txt",
        &(track_lines(1, 0, &crossing) + &track_lines(2, 0, &far)),
    );
    let scenario = CrowdScenario::around(&path);
    let recording = Recording::load(&path, 0.4, None).unwrap();
    let task = Task {
        start: [0.0, 0.0],
        goal: [8.0, 0.0],
        start_time: 0.0,
        time_limit: 20.0,
    };
    let config = robot_config(
        &scenario,
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        0,
    );
    let record = run_episode(&scenario, &replay(&recording, &task), &config).unwrap();
    let shape = scenario.robot.planner_config().shape;
    let file = std::env::temp_dir()
        .join(format!("leapo-crowd-log-{}", std::process::id()))
        .join("episode.mcap");
    let labels = [
        ("scene", "logged".to_string()),
        ("episode", "3".to_string()),
        ("predictor", "cv".to_string()),
    ];
    let summary = write_episode_file(&file, &record, &shape, 0.3, labels).unwrap();
    let bytes = std::fs::read(&file).unwrap();
    assert_eq!(
        summary.messages as usize,
        episode_messages(&record, &shape, 0.3).len()
    );

    let mut by_topic: BTreeMap<String, Vec<SceneUpdate>> = BTreeMap::new();
    for message in mcap::MessageStream::new(&bytes).unwrap() {
        let message = message.unwrap();
        if message.channel.schema.as_ref().unwrap().name == "foxglove.SceneUpdate" {
            let update = <SceneUpdate as foxglove::Decode>::decode(&message.data[..]).unwrap();
            by_topic
                .entry(message.channel.topic.clone())
                .or_default()
                .push(update);
        }
    }
    let truth = &by_topic["/obstacles/truth"];
    assert_eq!(truth.len(), record.steps.len());
    for (update, step) in truth.iter().zip(&record.steps) {
        // The period's people replace the previous period's.
        assert_eq!(update.deletions[0].r#type, DeletionType::All as i32);
        let ids: Vec<&str> = update.entities.iter().map(|e| e.id.as_str()).collect();
        let want: Vec<String> = step
            .people
            .iter()
            .map(|p| format!("person_{}", p.0))
            .collect();
        assert_eq!(ids, want, "t {}", step.time);
    }
    // The far person is in the log though never tracked; the crossing one is tracked.
    assert!(
        record
            .steps
            .iter()
            .all(|s| s.people.iter().any(|p| p.0 == 1 && !p.2))
    );
    assert!(
        record
            .steps
            .iter()
            .any(|s| s.people.iter().any(|p| p.0 == 0 && p.2))
    );
    let plans = &by_topic["/robot/plan"];
    assert_eq!(plans.len(), record.steps.len() - 1);
    // Each plan line starts at the robot and has a point per plan step (N = H + coarse).
    let steps = scenario.robot.planner_config().steps();
    assert!(steps > 8);
    assert!(
        plans
            .iter()
            .all(|u| u.entities[0].lines[0].points.len() == steps + 1)
    );
    let boxes = &by_topic["/obstacles/prediction"];
    assert!(
        boxes
            .iter()
            .any(|u| u.entities.iter().any(|e| e.id == "prediction_0"))
    );
    assert!(
        !boxes
            .iter()
            .any(|u| u.entities.iter().any(|e| e.id == "prediction_1"))
    );

    let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary");
    let index = summary
        .metadata_indexes
        .iter()
        .find(|m| m.name == "leapo.crowd_episode")
        .expect("a leapo.crowd_episode record");
    let meta = mcap::read::metadata(&bytes, index).unwrap();
    assert_eq!(meta.metadata["episode"], "3");
    let logged: EpisodeMetrics = serde_json::from_str(&meta.metadata["metrics"]).unwrap();
    assert_eq!(logged.periods, record.metrics.periods);
    assert_eq!(logged.reached, record.metrics.reached);
    assert!(logged.periods > 10, "{logged:?}");
}
