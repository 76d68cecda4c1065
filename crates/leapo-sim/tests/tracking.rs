use leapo_core::predictor::{ObstaclePredictor, PredictorSettings};
use leapo_sim::TrackedObstacle;
use nalgebra::Vector2;

#[test]
fn an_obstacle_that_leaves_range_is_forgotten() {
    let predictor = ObstaclePredictor::new(PredictorSettings::default()).unwrap();
    let mut tracked = TrackedObstacle::new(Box::new(predictor));
    let robot = Vector2::zeros();
    let range = 20.0;
    // Outside, walking in along x at 5 m/s, then out at 30 m/s.
    let x = |k: usize| -> f64 {
        match k {
            0..40 => -25.0 + 0.5 * k as f64,
            _ => -5.0 + 3.0 * (k - 40) as f64,
        }
    };
    let mut seen = Vec::new();
    for k in 0..60 {
        let t = 0.1 * k as f64;
        let p = Vector2::new(x(k), 1.0);
        let prediction = tracked.update(t, robot, p, range).unwrap();
        assert_eq!(prediction.is_some(), p.norm() <= range, "step {k}");
        seen.push(tracked.predictor().n_observations());
    }
    // First detected at step 10 (x = -20, |p| = 20.02 > 20 → step 11), counted up while inside…
    let first = seen.iter().position(|&n| n > 0).unwrap();
    assert_eq!(first, 11);
    assert_eq!(seen[39], 29);
    // …and forgotten the moment it leaves (x > 19.97 from step 49 on).
    let left = (40..60)
        .find(|&k| Vector2::new(x(k), 1.0).norm() > range)
        .unwrap();
    assert_eq!(seen[left], 0);
    assert!(!tracked.is_tracked());
}
