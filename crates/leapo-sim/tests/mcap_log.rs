//! MCAP logs: a run written and read back with the `mcap` crate.

use std::{collections::BTreeMap, io::Cursor};

use foxglove::{
    messages::{FrameTransform, PoseInFrame, SceneUpdate},
    prost_types::FileDescriptorSet,
};
use leapo_core::robot::RobotShape;
use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopConfig, PlannerPreset, RunRecord, run_closed_loop},
    mcap_log::{
        LogError, MESSAGE_ENCODING, Payload, SCHEMA_ENCODING, TOPICS, run_messages, write_run,
        write_run_file,
    },
    scenario::Scenario,
};

/// A short circle run in which the obstacle is tracked (cheap: 25 periods).
pub(crate) fn short_run() -> (RunRecord, LoopConfig) {
    let mut scenario = Scenario::builtin("circle").unwrap();
    scenario.steps = 25;
    let mut config = LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
        PlannerPreset::Default,
        8,
        0,
    );
    config.settings.planner.scp.time_budget_ms = 1e6;
    let record = run_closed_loop(&scenario, &config).unwrap();
    assert!(record.steps.iter().any(|s| s.obstacles[0].tracked));
    (record, config)
}

/// Whether the protobuf `FileDescriptorSet` `data` defines the message `full_name`
/// (`package.Message`).
fn defines_message(data: &[u8], full_name: &str) -> bool {
    let set = <FileDescriptorSet as prost::Message>::decode(data).unwrap();
    set.file.iter().any(|f| {
        f.message_type
            .iter()
            .any(|m| format!("{}.{}", f.package(), m.name()) == full_name)
    })
}

/// `payload` decoded from `data` with the SDK's decoder where it has one (Foxglove's types);
/// the derived `leapo.*` types have none, and are compared by their encoding.
fn decodes_to(payload: &Payload, data: &[u8]) -> bool {
    match payload {
        Payload::FrameTransform(m) => {
            <FrameTransform as foxglove::Decode>::decode(data).unwrap() == *m
        }
        Payload::PoseInFrame(m) => <PoseInFrame as foxglove::Decode>::decode(data).unwrap() == *m,
        Payload::SceneUpdate(m) => <SceneUpdate as foxglove::Decode>::decode(data).unwrap() == *m,
        Payload::PlannerStats(_) | Payload::PredictorStats(_) => true,
    }
}

#[test]
fn a_run_round_trips_through_the_mcap_crate() {
    let (record, config) = short_run();
    let shape = config.settings.planner.shape;
    let expected = run_messages(&record, &shape);
    let (cursor, count) = write_run(Cursor::new(Vec::new()), &record, &shape).unwrap();
    let bytes = cursor.into_inner();
    assert_eq!(count as usize, expected.len());

    // Summary: schemas, channels, statistics, compressed and indexed chunks, metadata.
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("a summary section");
    assert_eq!(summary.channels.len(), TOPICS.len());
    for topic in &TOPICS {
        let channel = summary
            .channels
            .values()
            .find(|c| c.topic == topic.name)
            .unwrap_or_else(|| panic!("no channel {}", topic.name));
        assert_eq!(channel.message_encoding, MESSAGE_ENCODING);
        let schema = channel.schema.as_ref().expect("a schema");
        assert_eq!(schema.name, topic.schema_name);
        assert_eq!(schema.encoding, SCHEMA_ENCODING);
        assert!(
            defines_message(&schema.data, topic.schema_name),
            "{}",
            topic.name
        );
    }
    let stats = summary.stats.as_ref().expect("statistics");
    assert_eq!(stats.message_count, count);
    assert!(!summary.chunk_indexes.is_empty());
    assert!(
        summary
            .chunk_indexes
            .iter()
            .all(|c| c.compression == "zstd" && !c.message_index_offsets.is_empty())
    );
    let meta_index = summary
        .metadata_indexes
        .iter()
        .find(|m| m.name == "leapo.run")
        .expect("a leapo.run metadata record");
    let meta = mcap::read::metadata(&bytes, meta_index).unwrap();
    assert_eq!(meta.metadata["scenario"], "circle");
    assert_eq!(meta.metadata["predictor"], "gru");

    // Every message is what was encoded, and Foxglove's types decode into what was written.
    let mut last_time: BTreeMap<String, u64> = BTreeMap::new();
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    let mut n = 0;
    for (message, want) in mcap::MessageStream::new(&bytes).unwrap().zip(&expected) {
        let message = message.unwrap();
        n += 1;
        assert_eq!(message.channel.topic, want.topic);
        assert_eq!(
            (message.log_time, message.publish_time),
            (want.log_time, want.log_time)
        );
        let schema = message.channel.schema.as_ref().unwrap();
        assert_eq!(schema.name, want.payload.schema_name());
        assert_eq!(
            *message.data,
            *want.payload.encode().unwrap(),
            "{}",
            want.topic
        );
        assert!(decodes_to(&want.payload, &message.data), "{}", want.topic);
        if let Some(&t) = last_time.get(want.topic) {
            assert!(
                message.log_time > t,
                "{}: log time not increasing",
                want.topic
            );
        }
        last_time.insert(want.topic.to_string(), message.log_time);
        *counts.entry(want.topic.to_string()).or_default() += 1;
    }
    assert_eq!(n, expected.len());
    // One message per simulated step: states k = 0..=N, plans and predictions k = 0..N-1.
    let periods = record.steps.len() - 1;
    for topic in &TOPICS {
        let want = periods + usize::from(topic.includes_final_step);
        assert_eq!(counts[topic.name], want, "{}", topic.name);
    }
}

#[test]
fn the_scene_holds_what_the_run_did() {
    let (record, config) = short_run();
    let messages = run_messages(&record, &config.settings.planner.shape);
    let k = record
        .steps
        .iter()
        .position(|s| s.obstacles[0].tracked)
        .unwrap();
    let t = leapo_sim::mcap_log::step_nanos(&record.steps[k]);
    let at = |topic: &str| {
        messages
            .iter()
            .find(|m| m.topic == topic && m.log_time == t)
            .map(|m| m.payload.clone())
            .unwrap()
    };
    let Payload::SceneUpdate(prediction) = at("/obstacles/prediction") else {
        panic!("scene update")
    };
    assert_eq!(prediction.entities.len(), 1);
    assert_eq!(prediction.entities[0].id, "prediction_0");
    assert_eq!(prediction.entities[0].cubes.len(), record.horizon);
    let Payload::SceneUpdate(plan) = at("/robot/plan") else {
        panic!("scene update")
    };
    assert_eq!(plan.entities[0].lines[0].points.len(), record.horizon + 1);
    let Payload::PlannerStats(stats) = at("/planner/stats") else {
        panic!("planner stats")
    };
    let p = record.steps[k].plan.as_ref().unwrap();
    assert_eq!(stats.iterations as usize, p.iterations);
    assert_eq!(stats.planned_obstacles, 1);
    let Payload::PredictorStats(pred) = at("/predictor/stats") else {
        panic!("predictor stats")
    };
    assert!(pred.obstacles[0].tracked && pred.obstacles[0].model.is_some());
    // Before detection, nothing is predicted: the prediction entity is deleted.
    if k > 0 {
        let t0 = leapo_sim::mcap_log::step_nanos(&record.steps[0]);
        let first = messages
            .iter()
            .find(|m| m.topic == "/obstacles/prediction" && m.log_time == t0)
            .unwrap();
        let Payload::SceneUpdate(u) = &first.payload else {
            panic!("scene update")
        };
        assert!(u.entities.is_empty() && u.deletions[0].id == "prediction_0");
    }
}

#[test]
fn the_footprint_is_drawn_as_the_robots_shape() {
    let (record, config) = short_run();
    let footprint = |shape: &RobotShape| {
        let messages = run_messages(&record, shape);
        let m = messages
            .iter()
            .find(|m| m.topic == "/robot/footprint")
            .unwrap();
        let Payload::SceneUpdate(u) = &m.payload else {
            panic!("scene update")
        };
        u.entities[0].clone()
    };
    let rectangle = footprint(&config.settings.planner.shape);
    assert_eq!((rectangle.cubes.len(), rectangle.cylinders.len()), (1, 0));
    assert_eq!(rectangle.lines[0].points.len(), 4);
    let disc = footprint(&RobotShape::disc(0.3));
    assert_eq!((disc.cubes.len(), disc.cylinders.len()), (0, 1));
    let size = disc.cylinders[0].size.as_ref().unwrap();
    assert_eq!((size.x, size.y), (0.6, 0.6));
    let s = &record.steps[0].state;
    let outline = &disc.lines[0].points;
    assert_eq!(outline.len(), RobotShape::DISC_OUTLINE_POINTS);
    assert!(
        outline
            .iter()
            .all(|p| ((p.x - s.x).hypot(p.y - s.y) - 0.3).abs() < 1e-9)
    );
}

#[test]
fn an_unwritable_log_path_is_a_typed_error() {
    let (record, config) = short_run();
    let dir = std::env::temp_dir().join(format!("leapo-mcap-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A regular file where the log's folder should be.
    let blocker = dir.join("not-a-dir");
    std::fs::write(&blocker, b"x").unwrap();
    let err = write_run_file(
        &blocker.join("run.mcap"),
        &record,
        &config.settings.planner.shape,
    )
    .unwrap_err();
    assert!(matches!(err, LogError::Io { .. }), "{err:?}");
    // And a writable one works, creating its folder.
    let path = dir.join("sub").join("run.mcap");
    let summary = write_run_file(&path, &record, &config.settings.planner.shape).unwrap();
    assert_eq!(summary.bytes, std::fs::metadata(&path).unwrap().len());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(feature = "live")]
#[test]
fn a_live_view_with_a_bad_speed_is_a_typed_error_naming_it() {
    use leapo_sim::mcap_log::{LiveSettings, LiveView};
    for speed in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let settings = LiveSettings { port: 0, speed };
        let Err(err) = LiveView::start(&settings, |_| panic!("no server for speed {speed}")) else {
            panic!("a live view at speed {speed}");
        };
        assert!(
            matches!(err, LogError::InvalidSetting { field: "speed", .. }),
            "{err:?}"
        );
    }
    assert!(LiveSettings::default().validate().is_ok());
}

#[test]
fn run_command_writes_the_log_and_the_picture() {
    let dir = std::env::temp_dir().join(format!("leapo-run-cli-{}", std::process::id()));
    let (log, svg) = (dir.join("logs").join("s.mcap"), dir.join("s.svg"));
    let out = crate::run_cli([
        "run".as_ref(),
        "sine".as_ref(),
        "--mcap".as_ref(),
        log.as_os_str(),
        "--plot".as_ref(),
        svg.as_os_str(),
    ]);
    let stdout = String::from_utf8_lossy(&out);
    // The summary names the log, its size and the time writing it took against the run's.
    assert!(
        stdout.contains("log: ") && stdout.contains("% of the run's time"),
        "{stdout}"
    );
    // A 70-step run's log is well under 1 MB.
    let size = std::fs::metadata(&log).unwrap().len();
    assert!(0 < size && size < 1_000_000, "{size} bytes");
    let summary = mcap::Summary::read(&std::fs::read(&log).unwrap())
        .unwrap()
        .unwrap();
    assert_eq!(summary.stats.unwrap().message_count, 5 * 71 + 4 * 70);
    roxmltree::Document::parse(&std::fs::read_to_string(&svg).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A robot stack with its own Foxglove context gets the navigator's messages through
/// [`FoxgloveSink`]: every period on every robot-side topic, decoding with the SDK's decoders
/// into the navigator's plan and predicted boxes; a dropped track's entity is deleted.
#[test]
fn a_foxglove_sink_logs_every_navigator_period_on_the_callers_context() {
    use foxglove::{Context, McapWriteOptions, McapWriter};
    use leapo_core::{
        predictor::ObstaclePredictor,
        robot::RobotState,
        runtime::{Navigator, NavigatorSettings, TrackedObject},
    };
    use leapo_sim::mcap_log::FoxgloveSink;
    use nalgebra::Vector2;

    let settings = NavigatorSettings::default();
    let (h, dt) = (settings.planner.horizon, settings.planner.dt);
    let shape = settings.planner.shape;
    let predictor =
        ObstaclePredictor::new(settings.track_predictor().gp_settings().unwrap()).unwrap();
    let mut nav: Navigator<ObstaclePredictor> =
        Navigator::with_predictors(settings, Box::new(move |_| Ok(Box::new(predictor.clone()))))
            .unwrap();
    let context = Context::new();
    let writer = McapWriter::with_options(McapWriteOptions::new())
        .context(&context)
        .create(Cursor::new(Vec::new()))
        .unwrap();
    let mut sink = FoxgloveSink::new(&context, shape, "lds", |p: &ObstaclePredictor| {
        p.stats().copied()
    })
    .unwrap();
    let state = RobotState::new(0.0, 0.0, 0.0, 5.0);
    let periods = 15;
    let mut decisions = Vec::new();
    for k in 0..periods {
        let now = k as f64 * dt;
        let reference: Vec<_> = (1..=h)
            .map(|i| Vector2::new(5.0 * (now + i as f64 * dt), 0.0))
            .collect();
        let mut objects = vec![TrackedObject {
            id: 1,
            time: now,
            position: Vector2::new(20.0 - 1.5 * now, 1.0),
            radius: 0.5,
        }];
        if (3..8).contains(&k) {
            objects.push(TrackedObject {
                id: 2,
                time: now,
                position: Vector2::new(15.0, -3.0 + now),
                radius: 0.5,
            });
        }
        if k == 8 {
            assert!(nav.forget(2));
        }
        decisions.push(
            nav.step_published(now, &state, &reference, &objects, &mut sink)
                .unwrap(),
        );
    }
    assert!(sink.error().is_none());
    let bytes = writer.close().unwrap().into_inner();
    let mut by_topic: BTreeMap<String, Vec<(u64, Vec<u8>)>> = BTreeMap::new();
    for message in mcap::MessageStream::new(&bytes).unwrap() {
        let message = message.unwrap();
        by_topic
            .entry(message.channel.topic.clone())
            .or_default()
            .push((message.log_time, message.data.to_vec()));
    }
    for topic in TOPICS.iter().filter(|t| t.name != "/obstacles/truth") {
        let messages = &by_topic[topic.name];
        assert_eq!(messages.len(), periods, "{}", topic.name);
        for (k, (t, _)) in messages.iter().enumerate() {
            assert_eq!(*t, (k as f64 * dt * 1e9).round() as u64, "{}", topic.name);
        }
    }
    assert!(!by_topic.contains_key("/obstacles/truth"));
    let decode = |data: &[u8]| <SceneUpdate as foxglove::Decode>::decode(data).unwrap();
    for (k, decision) in decisions.iter().enumerate() {
        // The plan's line: the state, then the planned states.
        let plan = decode(&by_topic["/robot/plan"][k].1);
        let points = &plan.entities[0].lines[0].points;
        assert_eq!(points.len(), decision.plan.states.len() + 1);
        assert_eq!(points[1].x, decision.plan.states[0].x);
        // One entity per track, a cube per step centred on the prediction's mean.
        let boxes = decode(&by_topic["/obstacles/prediction"][k].1);
        let ids: Vec<&str> = boxes.entities.iter().map(|e| e.id.as_str()).collect();
        let expected: &[&str] = if (3..8).contains(&k) {
            &["prediction_1", "prediction_2"]
        } else {
            &["prediction_1"]
        };
        assert_eq!(ids, expected, "period {k}");
        let one = &boxes.entities[0];
        assert_eq!(one.cubes.len(), h);
        let deleted: Vec<&str> = boxes.deletions.iter().map(|d| d.id.as_str()).collect();
        assert_eq!(deleted, if k == 8 { vec!["prediction_2"] } else { vec![] });
    }
    // Model statistics come through the caller's `stats`.
    // (protobuf strings are their bytes: the predictor's name and, after 9 points, the
    // learned mean's source from ObstaclePredictor::stats).
    let stats = &by_topic["/predictor/stats"][periods - 1].1;
    let has = |s: &[u8]| stats.windows(s.len()).any(|w| w == s);
    assert!(has(b"lds") && has(b"linear_dynamics"));
    // The last period's boxes are the navigator's prediction of track 1.
    let last = decode(&by_topic["/obstacles/prediction"][periods - 1].1);
    let prediction = nav.prediction(1).unwrap().unwrap();
    for (cube, m) in last.entities[0].cubes.iter().zip(prediction.mean()) {
        let p = cube.pose.as_ref().unwrap().position.as_ref().unwrap();
        assert_eq!((p.x, p.y), (m.x, m.y));
    }
}
