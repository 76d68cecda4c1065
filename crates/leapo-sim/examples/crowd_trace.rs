//! The periods before a crowd episode's first contact, one line each.
//!
//! Usage: `cargo run --release -p leapo-sim --example crowd_trace -- RECORDING EPISODE PREDICTOR
//! [SETTINGS]` runs episode EPISODE (seed 0, replayed people) and prints, for the 20 periods up to
//! its first contact: time, the robot's position, speed and heading, the input and its source, the
//! plan's status and claimed clearance, and the nearest person's distance, velocity and box.

use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopOptions, SettingsSource},
    crowd::{CrowdScenario, Recording, run_episode, setup_episode},
};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let scenario = CrowdScenario::load(std::path::Path::new(&args[1])).expect("scenario");
    let episode: usize = args[2].parse().expect("episode");
    let kind = PredictorKind::ALL
        .into_iter()
        .find(|k| k.name() == args[3])
        .expect("predictor");
    let options = LoopOptions {
        settings: args.get(4).map(|f| SettingsSource::File(f.into())),
        predictor: Some(kind),
        ..LoopOptions::default()
    };
    let config = scenario.loop_config(&options, 0).expect("config");
    let recording = scenario
        .recording
        .as_ref()
        .map(|r| Recording::load(&r.path, r.step_seconds, r.bounds).expect("load"));
    let setup =
        setup_episode(&scenario, recording.as_ref(), episode, 0, None, None).expect("setup");
    let config = config.with_seed(config.seed + episode as u64);
    let record = run_episode(&scenario, &setup, &config).expect("run");
    let m = &record.metrics;
    println!(
        "task {:?} reached {} collided {} kinds {:?}",
        m.task, m.reached, m.collided, m.collision_kinds
    );
    let contact = record.steps.iter().position(|s| s.clearance < 0.0);
    let shown: Vec<_> = match contact {
        Some(c) => record.steps[c.saturating_sub(20)..=c].iter().collect(),
        // No contact: every second.
        None => record.steps.iter().step_by(10).collect(),
    };
    for s in shown {
        let p = s.state.position();
        let nearest = s
            .people
            .iter()
            .min_by(|a, b| (a.1 - p).norm().total_cmp(&(b.1 - p).norm()));
        let plan = s.plan.as_ref();
        print!(
            "t {:5.2} at ({:6.2},{:6.2}) v {:4.2} th {:5.2} a {:5.2} st {:5.2} {} {:>10} plan-clear {:5.2} clear {:5.2}",
            s.time,
            p.x,
            p.y,
            s.state.v,
            s.state.theta,
            s.input.accel,
            s.input.steer,
            if s.recovery { "REC" } else { "   " },
            plan.map_or("-".to_string(), |p| format!("{:?}", p.status)),
            plan.map_or(f64::NAN, leapo_core::planner::Plan::min_clearance),
            s.clearance,
        );
        if let Some((id, q, tracked)) = nearest {
            let boxed = s.boxes.iter().find(|(b, _)| *b == *id as u64);
            print!(
                " | p{id} d {:4.2} tracked {tracked} box1 {}",
                (q - p).norm(),
                boxed.map_or("-".into(), |(_, b)| format!(
                    "({:.2},{:.2}) hw ({:.2},{:.2}) r {:.2}",
                    b.centers[0].x,
                    b.centers[0].y,
                    b.half_widths[0].x,
                    b.half_widths[0].y,
                    b.radius
                ))
            );
        }
        println!();
        if std::env::var("ALL").is_ok() {
            for (id, q, tracked) in &s.people {
                println!(
                    "    person {id} at ({:.2},{:.2}) tracked {tracked}",
                    q.x, q.y
                );
            }
            for (id, b) in &s.boxes {
                let last = b.centers.len() - 1;
                println!(
                    "    box {id} first ({:.2},{:.2}) last ({:.2},{:.2}) hw ({:.2},{:.2})",
                    b.centers[0].x,
                    b.centers[0].y,
                    b.centers[last].x,
                    b.centers[last].y,
                    b.half_widths[last].x,
                    b.half_widths[last].y
                );
                let hw: Vec<String> = b
                    .half_widths
                    .iter()
                    .map(|w| format!("{:.2}/{:.2}", w.x, w.y))
                    .collect();
                println!("      hw {}", hw.join(" "));
            }
            if let Some(plan) = plan {
                let c: Vec<String> = plan
                    .clearance
                    .iter()
                    .map(|row| format!("{:.2}", row.iter().copied().fold(f64::INFINITY, f64::min)))
                    .collect();
                println!("    plan clearance per obstacle {c:?}");
                let xs: Vec<String> = plan
                    .states
                    .iter()
                    .map(|s| format!("({:.2},{:.2})", s.x, s.y))
                    .collect();
                println!("    plan {}", xs.join(" "));
            }
        }
    }
}
