//! Tests of the scene damping of the predictor's displacements, causally.

use leapo_sim::{
    PredictorKind,
    tracks::{SceneDamping, TracksConfig, damp_scene, eval_tracks},
};
use nalgebra::Vector2;

use super::{H, STEP, lines, temp_file, windows};

#[test]
fn the_factor_moves_to_the_share_of_the_displacement_that_is_realised() {
    // Every prediction overshoots: the truth is 0.8 of the predicted displacement (1, 0.5),
    // so the error is −0.2 of it.
    let d = Vector2::new(1.0, 0.5);
    let mut p = windows(40, d * -0.2, d, 0.04);
    let a = damp_scene(&mut p, STEP, 0.95, SceneDamping::Fitted { min_realised: 5 }).unwrap();
    assert_eq!(a.len(), H);
    assert!(a.iter().all(|a| (a - 0.8).abs() < 1e-9), "{a:?}");
    // Undamped before any step is realised; exact once it is learnt; the variance is kept.
    assert_eq!(p[0][0].errors[0], d * -0.2);
    assert_eq!(p[0][0].displacement[0], d);
    assert!(p[0][39].errors.iter().all(|e| e.norm() < 1e-9));
    assert!((p[0][39].displacement[2] - d * 0.8).norm() < 1e-9);
    assert_eq!(p[0][39].variance, vec![Vector2::repeat(0.04); H]);

    // A prediction that is right keeps its length.
    let mut right = windows(40, Vector2::zeros(), d, 0.04);
    let a = damp_scene(&mut right, STEP, 0.95, SceneDamping::FITTED).unwrap();
    assert_eq!(a, vec![1.0; H]);
    assert_eq!(right, windows(40, Vector2::zeros(), d, 0.04));
}

#[test]
fn a_window_is_damped_only_by_steps_realised_by_its_frame() {
    // Truth at 0.6 of a displacement (2, 0): error (−0.8, 0); box half-width 2.236 · 0.1.
    let d = Vector2::new(2.0, 0.0);
    let mut p = windows(3, d * -0.4, d, 0.01);
    damp_scene(&mut p, STEP, 0.95, SceneDamping::Fitted { min_realised: 1 }).unwrap();
    let ex = |k: usize| -> Vec<f64> { p[0][k].errors.iter().map(|e| e.x).collect() };
    // Frame 0: nothing realised. Frame 10: step 1 of window 0. Frame 20: steps 1-2.
    let (undamped, damped) = (-0.8, 0.0);
    for (k, want) in [
        [undamped, undamped, undamped],
        [damped, undamped, undamped],
        [damped, damped, undamped],
    ]
    .iter()
    .enumerate()
    {
        assert!(
            ex(k).iter().zip(want).all(|(e, w)| (e - w).abs() < 1e-9),
            "window {k}: {:?}",
            ex(k)
        );
    }
    // The box moves with the mean: it holds the truth once the mean is on it.
    assert!(!p[0][0].inside[0] && p[0][2].inside[0] && !p[0][2].inside[2]);
}

#[test]
fn without_damping_nothing_changes() {
    let d = Vector2::new(1.0, 0.0);
    let mut p = windows(10, d * -0.5, d, 0.01);
    let before = p.clone();
    assert!(
        damp_scene(&mut p, STEP, 0.95, SceneDamping::None)
            .unwrap()
            .is_empty()
    );
    assert_eq!(p, before);
}

#[test]
fn windows_of_different_step_counts_are_an_error_and_change_nothing() {
    let d = Vector2::new(1.0, 0.0);
    let mut p = windows(10, d * -0.5, d, 0.01);
    p[0][4].displacement.pop();
    let before = p.clone();
    let err = damp_scene(&mut p, STEP, 0.95, SceneDamping::FITTED).unwrap_err();
    assert!(err.to_string().contains("track 0, window 4"), "{err}");
    assert_eq!(p, before);
}

/// Pedestrians who walk at 0.5 m per step and stop at a random-looking step, or never stop.
fn scene(stopping: bool) -> String {
    let mut text = String::new();
    for id in 0..80u32 {
        let stop = if stopping {
            8 + (id * 7) % 15
        } else {
            u32::MAX
        };
        let mut x = 0.0;
        let p: Vec<(f64, f64)> = (0..30u32)
            .map(|k| {
                if k > 0 && k <= stop {
                    x += 0.5;
                }
                (x, 0.2 * id as f64)
            })
            .collect();
        text += &lines(id, id * 30, 10, &p);
    }
    text
}

#[test]
fn damping_helps_where_people_stop_and_leaves_straight_walkers_alone() {
    for stopping in [true, false] {
        let path = temp_file(&format!("stop-{stopping}.txt"), &scene(stopping));
        let base = TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Cv,
        ));
        let plain = eval_tracks(std::slice::from_ref(&path), &base).unwrap();
        let damped = eval_tracks(
            std::slice::from_ref(&path),
            &TracksConfig {
                scene_damping: SceneDamping::FITTED,
                ..base
            },
        )
        .unwrap();
        let (before, after) = (plain.overall.ade.unwrap(), damped.overall.ade.unwrap());
        let a = &damped.files[0].damping_factors;
        assert_eq!(a.len(), 12);
        assert_eq!(damped.scene_damping, "fitted");
        assert!(damped.cv.files[0].damping_factors.is_empty());
        if stopping {
            // The factors shrink with the horizon, and the ADE with them.
            assert!(after < 0.9 * before, "{before} -> {after}");
            assert!(a[11] < a[0] && a[11] < 0.9, "{a:?}");
        } else {
            assert_eq!(a, &vec![1.0; 12]);
            assert!(before < 1e-9 && after < 1e-9, "{before} -> {after}");
        }
    }
}

#[test]
fn a_damping_fitted_from_no_realisations_is_refused() {
    let config = TracksConfig {
        scene_damping: SceneDamping::Fitted { min_realised: 0 },
        ..TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gp,
        ))
    };
    let e = config.validate().unwrap_err().to_string();
    assert!(e.contains("--scene-damping"), "{e}");
}
