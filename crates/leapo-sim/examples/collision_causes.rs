//! Why closed-loop runs on the manoeuvre family collide: for each colliding run, whether the
//! colliding obstacle's true centre lay outside the predicted boxes in the periods before contact
//! (the boxes) or inside them while the robot was planning around them (the planner).
//!
//! Usage: `cargo run --release -p leapo-sim --example collision_causes -- COUNT FAMILY_SEED
//! SEEDS PREDICTOR [CALIBRATION_JSON]` runs the family's first COUNT scenarios over seeds
//! 0..SEEDS (on `THREADS` worker threads, 1 by default) and prints one row per colliding run;
//! `RUNS=2#0,84#4` replays only those runs (scenario index # seed), and `TRACE=1` with it prints
//! every step of them.
//!
//! A row: the run, the contact step k_c, the obstacle, the robot's and the obstacle's speed
//! then, the one-step boxes of the last 5 periods (`X`: the truth fell outside), the boxes made
//! within H before contact that missed the truth at contact, the last 5 plan statuses and
//! recovery inputs, the plan's claimed clearance at k_c − 1, and the onset of the trouble (the
//! first period of the run of non-ok plans or recovery inputs before contact) with the share of
//! the boxes made in the H periods up to it that missed the truth.

use leapo_sim::{
    PredictorKind,
    batch::run_batch_observed,
    closed_loop::{LoopConfig, PlannerPreset, RunRecord},
    scenario::manoeuvre_family,
};
use std::sync::Mutex;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let count: usize = args[1].parse().expect("count");
    let family_seed: u64 = args[2].parse().expect("family seed");
    let seeds: u64 = args[3].parse().expect("seeds");
    let kind = PredictorKind::ALL
        .into_iter()
        .find(|k| k.name() == args[4])
        .expect("predictor");
    let threads: usize = std::env::var("THREADS")
        .ok()
        .and_then(|t| t.parse().ok())
        .unwrap_or(1);
    let scenarios = manoeuvre_family(count, family_seed);
    // RUNS="2#0,84#4": only those scenario indices and seeds.
    let only: Option<Vec<(usize, u64)>> = std::env::var("RUNS").ok().map(|runs| {
        runs.split(',')
            .map(|r| {
                let (i, s) = r.split_once('#').expect("index#seed");
                (i.parse().expect("index"), s.parse().expect("seed"))
            })
            .collect()
    });
    let mut config = LoopConfig::new(kind, PlannerPreset::Default, 8, 0);
    if let Some(c) = args.get(5) {
        let calibration = serde_json::from_str(c).expect("calibration JSON");
        config.settings.predictor = config.settings.predictor.with_calibration(calibration);
    }
    let rows = Mutex::new(Vec::new());
    let observe = |r: &RunRecord| {
        if r.metrics.collided() {
            let row = diagnose(r);
            eprintln!("{row}");
            rows.lock().unwrap().push(row);
        }
    };
    if let Some(only) = only {
        let mut collided = 0;
        for (i, seed) in only {
            let r = leapo_sim::closed_loop::run_closed_loop(&scenarios[i], &config.with_seed(seed))
                .expect("run");
            collided += usize::from(r.metrics.collided());
            if std::env::var("TRACE").is_ok() {
                trace(&r);
            }
            if r.metrics.collided() {
                println!("{}", diagnose(&r));
            } else {
                println!(
                    "{}#{seed} | no collision, min clearance {:.2}",
                    r.scenario, r.metrics.min_clearance
                );
            }
        }
        println!("collision runs {collided}");
        return;
    }
    let report =
        run_batch_observed(&scenarios, &config, seeds, threads, &|| {}, &observe).expect("batch");
    let mut rows = rows.into_inner().unwrap();
    rows.sort();
    println!(
        "run | contact k | obst | v robot | v obst | miss 1-step (last 5) | miss any (k..kc) | statuses kc-5..kc-1 | recov | plan clr@1 kc-1"
    );
    for r in &rows {
        println!("{r}");
    }
    let runs: usize = report.scenarios.values().map(|s| s.collision_runs).sum();
    let mean_track: f64 = report
        .scenarios
        .values()
        .map(|s| s.tracking_error_mean)
        .sum::<f64>()
        / report.scenarios.len() as f64;
    println!("collision runs {runs}, mean tracking {mean_track:.3}");
}

fn diagnose(r: &RunRecord) -> String {
    let h = r.horizon;
    let (kc, j) = r
        .steps
        .iter()
        .find_map(|s| {
            s.obstacles
                .iter()
                .position(|o| o.clearance < 0.0)
                .map(|j| (s.step, j))
        })
        .expect("a collision");
    let truth_at = |k: usize| r.steps[k].obstacles[j].truth;
    let speed = |k: usize| {
        if k == 0 {
            0.0
        } else {
            (truth_at(k) - truth_at(k - 1)).norm() / r.dt
        }
    };
    // One-step boxes of the five periods before contact: truth at k + 1 in the box made at k.
    let mut one_step_miss = String::new();
    for k in kc.saturating_sub(5)..kc {
        let inside = r.steps[k].obstacles[j]
            .prediction
            .as_ref()
            .and_then(|p| p.box_contains(1, &truth_at(k + 1)));
        one_step_miss.push(match inside {
            Some(true) => '.',
            Some(false) => 'X',
            None => '-',
        });
    }
    // Every box made within H before contact for the contact time.
    let (mut miss, mut total) = (0, 0);
    for k in kc.saturating_sub(h)..kc {
        if let Some(inside) = r.steps[k].obstacles[j]
            .prediction
            .as_ref()
            .and_then(|p| p.box_contains(kc - k, &truth_at(kc)))
        {
            total += 1;
            miss += usize::from(!inside);
        }
    }
    let statuses: Vec<&str> = (kc.saturating_sub(5)..kc)
        .map(|k| {
            r.steps[k]
                .plan
                .as_ref()
                .map_or("-", |p| match p.status.name() {
                    "converged" => "C",
                    "max_iterations" => "M",
                    "stalled" => "S",
                    "infeasible" => "I",
                    "fallback_braking" => "FB",
                    "fallback_shifted_previous" => "FS",
                    other => other,
                })
        })
        .collect();
    let recov: String = (kc.saturating_sub(5)..kc)
        .map(|k| if r.steps[k].recovery { 'R' } else { '.' })
        .collect();
    // Onset: the first period of the streak of non-converged plans or recovery before contact.
    let troubled =
        |k: usize| r.steps[k].recovery || r.steps[k].plan.as_ref().is_some_and(|p| !p.ok());
    let mut k0 = kc - 1;
    while k0 > 0 && troubled(k0 - 1) {
        k0 -= 1;
    }
    // Boxes made in the H periods up to onset, for times up to onset + H, against the truth.
    let (mut early_miss, mut early_total) = (0, 0);
    for k in k0.saturating_sub(h)..=k0 {
        if let Some(p) = r.steps[k].obstacles[j].prediction.as_ref() {
            for i in 1..=h {
                if k + i <= kc
                    && let Some(inside) = p.box_contains(i, &truth_at(k + i))
                {
                    early_total += 1;
                    early_miss += usize::from(!inside);
                }
            }
        }
    }
    let distance = (truth_at(k0) - r.steps[k0].state.position()).norm();
    let onset = format!(
        "onset {k0} ({} before, dist {distance:.1} m, v {:.1}) early miss {early_miss}/{early_total}",
        kc - k0,
        r.steps[k0].state.v
    );
    let last = &r.steps[kc - 1];
    let clearance = last
        .planned_obstacles
        .iter()
        .position(|&o| o == j)
        .and_then(|idx| last.plan.as_ref()?.clearance.get(idx)?.first().copied());
    format!(
        "{}#{} | {kc} | {j} | {:.2} | {:.2} | {one_step_miss} | {miss}/{total} | {} | {recov} | {} | {onset}",
        r.scenario,
        r.seed,
        r.steps[kc].state.v,
        speed(kc),
        statuses.join(" "),
        clearance.map_or("-".into(), |c| format!("{c:.2}")),
    )
}

fn trace(r: &RunRecord) {
    for s in &r.steps {
        let obstacles: Vec<String> = s
            .obstacles
            .iter()
            .map(|o| {
                let inside = o
                    .prediction
                    .as_ref()
                    .map(|p| format!("hw8 {:.1}", p.half_widths()[p.len() - 1].x));
                format!(
                    "({:.1},{:.1}) clr {:.2} {}",
                    o.truth.x,
                    o.truth.y,
                    o.clearance,
                    inside.unwrap_or_default()
                )
            })
            .collect();
        println!(
            "k {:>2} robot ({:.1},{:.1}) th {:.2} v {:.2} ref ({:.1},{:.1}) {} {} | {}",
            s.step,
            s.state.x,
            s.state.y,
            s.state.theta,
            s.state.v,
            s.reference.x,
            s.reference.y,
            s.plan.as_ref().map_or("-", |p| p.status.name()),
            if s.recovery { "R" } else { "." },
            obstacles.join(" ; ")
        );
    }
}
