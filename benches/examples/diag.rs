use leapo_core::{chance::ConfidenceSchedule, predictor::Propagation};
use leapo_sim::{
    PredictorConfig, PredictorKind, TrackedObstacle,
    scenario::{Scenario, obstacle_trajectories},
};
fn main() {
    for name in ["circle", "sine"] {
        let s = Scenario::builtin(name).unwrap();
        let mut inside = vec![(0usize, 0usize, 0.0f64); 8];
        for seed in 0..20 {
            let tr = &obstacle_trajectories(&s, seed, 90)[0];
            let cfg = PredictorConfig {
                kind: PredictorKind::Gru,
                horizon: 8,
                dt: 0.1,
                propagation: Propagation::Joint,
                confidence: ConfidenceSchedule::Constant(0.95),
                seed,
            };
            let mut t = TrackedObstacle::new(cfg.build(&s.obstacles[0]).unwrap());
            let mut age = 0;
            for k in 0..=70 {
                let Some(p) = t
                    .update(k as f64 * 0.1, s.reference.at(k as f64 * 0.1), tr[k], 20.0)
                    .unwrap()
                else {
                    continue;
                };
                let b = (age / 8).min(7);
                age += 1;
                for i in 0..8 {
                    inside[b].1 += 1;
                    if p.box_contains(i + 1, &tr[k + 1 + i]) {
                        inside[b].0 += 1;
                    }
                }
                let se: f64 = (0..8)
                    .map(|i| (p.mean[i] - tr[k + 1 + i]).norm_squared())
                    .sum();
                inside[b].2 += (se / 8.0).sqrt() / 8.0;
            }
        }
        for (b, (a, n, r)) in inside.iter().enumerate() {
            if *n > 0 {
                println!(
                    "{name} age {}..{}: coverage {:.3} rmse {:.3} (n={})",
                    b * 8,
                    b * 8 + 7,
                    *a as f64 / *n as f64,
                    r / (*n as f64 / 8.0) * 8.0,
                    n / 8
                );
            }
        }
    }
}
