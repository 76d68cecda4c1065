//! Latency of a step that routes: the pedestrian robot at rest in front of a row of people
//! standing across its way to the goal, with `route` on (it routes and plans its way around
//! them) and off (it plans to stay, the cheaper plan). The difference is mostly the planner's:
//! the route's own search is a Dijkstra over 61 x 61 cells.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use leapo_core::{
    predictor::PredictorKind,
    robot::RobotState,
    runtime::{Goal, Navigator, NavigatorSettings, TrackedObject},
};
use nalgebra::Vector2;

/// Periods observed before the measured one: enough for the constant-velocity tracks and for a
/// plan that stops short of the row.
const WARM_UP: usize = 10;

/// `n` people 0.7 m apart (a gap of 0.1 m between their discs) across the way, 2.5 m ahead.
fn row(n: usize, time: f64) -> Vec<TrackedObject> {
    (0..n)
        .map(|k| TrackedObject {
            id: k as u64,
            time,
            position: Vector2::new(2.5, 0.7 * (k as f64 - (n as f64 - 1.0) / 2.0)),
            radius: 0.3,
        })
        .collect()
}

/// The navigator after the warm-up, at rest in front of the row, and the measured period's time.
fn warmed(route: bool, n: usize) -> (Navigator, f64) {
    let mut settings = NavigatorSettings::pedestrian(PredictorKind::Cv);
    settings.step_budget = None;
    settings.planner.scp.time_budget_ms = f64::INFINITY;
    if !route {
        settings.route = None;
    }
    let mut nav = Navigator::new(settings).expect("valid settings");
    let dt = nav.dt();
    let state = RobotState::new(0.0, 0.0, 0.0, 0.0);
    for k in 0..WARM_UP {
        let now = k as f64 * dt;
        nav.step_to_goal(now, &state, &goal(), &row(n, now))
            .expect("valid input");
    }
    (nav, WARM_UP as f64 * dt)
}

fn goal() -> Goal {
    Goal::new(Vector2::new(8.0, 0.0), 1.0)
}

fn route(c: &mut Criterion) {
    let mut group = c.benchmark_group("route");
    let state = RobotState::new(0.0, 0.0, 0.0, 0.0);
    for n in [5, 15] {
        // The bench measures what it says: with the route on, the measured step routes.
        let (mut nav, now) = warmed(true, n);
        let d = nav
            .step_to_goal(now, &state, &goal(), &row(n, now))
            .expect("valid input");
        assert!(
            d.reference.iter().any(|r| r.y.abs() > 0.5),
            "the robot in front of {n} people does not route"
        );
        for on in [false, true] {
            let name = format!("{}_{n}_people", if on { "routed" } else { "straight" });
            group.bench_function(name, |b| {
                b.iter_batched(
                    || warmed(on, n),
                    |(mut nav, now)| nav.step_to_goal(now, &state, &goal(), &row(n, now)),
                    BatchSize::SmallInput,
                );
            });
        }
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = route
}
criterion_main!(benches);
