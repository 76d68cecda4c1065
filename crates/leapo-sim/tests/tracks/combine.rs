//! Tests of the scene combination of the predictor with constant velocity, causally.

use leapo_sim::{
    PredictorKind,
    tracks::{
        SceneCombination, TracksConfig, TracksError, WindowRecord, combine_scene, eval_tracks,
    },
};
use nalgebra::Vector2;

use super::{H, STEP, lines, temp_file};

/// Windows with displacement (1, 0) at every step.
fn windows(n: usize, error: Vector2<f64>, variance: f64) -> Vec<Vec<WindowRecord>> {
    super::windows(n, error, Vector2::new(1.0, 0.0), variance)
}

#[test]
fn the_weight_moves_to_the_predictor_that_is_right() {
    let cv_right = windows(40, Vector2::zeros(), 0.04);
    let mut p = windows(40, Vector2::new(1.0, 0.0), 0.04);
    let w = combine_scene(
        &mut p,
        &cv_right,
        STEP,
        0.95,
        SceneCombination::WithCv { min_realised: 5 },
    )
    .unwrap();
    assert_eq!(w, vec![0.0; H]);
    // The first window has nothing realised: an even mixture, error ½.
    assert_eq!(p[0][0].errors[0], Vector2::new(0.5, 0.0));
    // Late windows follow constant velocity exactly.
    assert_eq!(p[0][39].errors, vec![Vector2::zeros(); H]);
    assert_eq!(p[0][39].variance, vec![Vector2::repeat(0.04); H]);

    let mut p_right = windows(40, Vector2::zeros(), 0.04);
    let cv_wrong = windows(40, Vector2::new(0.0, -2.0), 0.04);
    let w = combine_scene(
        &mut p_right,
        &cv_wrong,
        STEP,
        0.95,
        SceneCombination::WithCv { min_realised: 5 },
    )
    .unwrap();
    assert_eq!(w, vec![1.0; H]);
    assert_eq!(p_right[0][39].errors, vec![Vector2::zeros(); H]);
}

#[test]
fn a_window_uses_only_steps_realised_by_its_frame() {
    let cv = windows(3, Vector2::zeros(), 0.01);
    let mut p = windows(3, Vector2::new(1.0, 0.0), 0.01);
    combine_scene(
        &mut p,
        &cv,
        STEP,
        0.95,
        SceneCombination::WithCv { min_realised: 1 },
    )
    .unwrap();
    let ex = |k: usize| -> Vec<f64> { p[0][k].errors.iter().map(|e| e.x).collect() };
    // Frame 0: nothing realised. Frame 10: step 1 of window 0. Frame 20: steps 1-2.
    assert_eq!(ex(0), vec![0.5, 0.5, 0.5]);
    assert_eq!(ex(1), vec![0.0, 0.5, 0.5]);
    assert_eq!(ex(2), vec![0.0, 0.0, 0.5]);
    // The even mixture's variance: ½ v + ½ v + ¼ (m_p − m_cv)² on x, ½ v + ½ v on y; the box
    // (z = 2.236 at γ = 0.95) of half-width 2.236 · √0.26 = 1.14 holds the 0.5 error.
    let v = p[0][0].variance[2];
    assert!(
        (v.x - 0.26).abs() < 1e-12 && (v.y - 0.01).abs() < 1e-12,
        "{v}"
    );
    assert!(p[0][0].inside[2]);
    // Fitted weight 0 on steps 1: the box is constant velocity's, which holds its 0 error.
    assert!(p[0][2].inside[0]);
}

#[test]
fn without_a_combination_nothing_changes() {
    let cv = windows(10, Vector2::zeros(), 0.01);
    let mut p = windows(10, Vector2::new(1.0, 0.0), 0.01);
    let before = p.clone();
    assert!(
        combine_scene(&mut p, &cv, STEP, 0.95, SceneCombination::None)
            .unwrap()
            .is_empty()
    );
    assert_eq!(p, before);
}

#[test]
fn windows_that_do_not_match_are_an_error_and_change_nothing() {
    let with_cv = SceneCombination::WithCv { min_realised: 1 };
    let cv = windows(10, Vector2::zeros(), 0.01);
    let mut p = windows(9, Vector2::new(1.0, 0.0), 0.01);
    let before = p.clone();
    let err = combine_scene(&mut p, &cv, STEP, 0.95, with_cv).unwrap_err();
    assert!(
        matches!(err, TracksError::MismatchedWindows { .. }),
        "{err}"
    );
    assert!(err.to_string().contains("9 windows"), "{err}");
    assert_eq!(p, before);
    // A window with a step missing from one of its fields.
    let mut p = windows(10, Vector2::new(1.0, 0.0), 0.01);
    p[0][3].inside.pop();
    let before = p.clone();
    let err = combine_scene(&mut p, &cv, STEP, 0.95, with_cv).unwrap_err();
    assert!(err.to_string().contains("window 3"), "{err}");
    assert_eq!(p, before);
}

/// Noisy straight walkers (the GP's smoothing wins) and smooth ones that slow down once and
/// then keep their speed (the last displacement wins) in separate scenes.
fn scene(noisy: bool) -> String {
    let mut text = String::new();
    for id in 0..160u32 {
        let phase = id as f64 * 1.3;
        let mut x = 0.0;
        let p: Vec<(f64, f64)> = (0..30)
            .map(|k| {
                let t = k as f64;
                if noisy {
                    let jitter = 0.12 * (7.1 * t + phase).sin() * (3.3 * t * phase).cos();
                    (0.5 * t + jitter, 0.1 * id as f64 + jitter)
                } else {
                    x += if k < 5 + id as usize % 20 { 0.6 } else { 0.2 };
                    (x, 0.1 * id as f64)
                }
            })
            .collect();
        text += &lines(id, id * 30, 10, &p);
    }
    text
}

#[test]
fn the_combination_is_about_as_good_as_the_better_predictor_on_each_scene() {
    for noisy in [true, false] {
        let path = temp_file(&format!("scene-{noisy}.txt"), &scene(noisy));
        let base = TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gp,
        ));
        let plain = eval_tracks(std::slice::from_ref(&path), &base).unwrap();
        let combined = eval_tracks(
            std::slice::from_ref(&path),
            &TracksConfig {
                scene_combination: SceneCombination::WITH_CV,
                ..base
            },
        )
        .unwrap();
        let (gp, cv, both) = (
            plain.overall.ade.unwrap(),
            plain.cv.overall.ade.unwrap(),
            combined.overall.ade.unwrap(),
        );
        assert!(
            both <= 1.1 * gp.min(cv),
            "noisy {noisy}: gp {gp} cv {cv} combined {both}"
        );
        // Within 10 % of the better one: the cost of the first windows, mixed half and half
        // before a step has 50 realisations. The two scenes favour different predictors, and the
        // weights say so.
        let w = &combined.files[0].combination_weights;
        assert_eq!(w.len(), 12);
        assert!(w.iter().all(|w| (0.0..=1.0).contains(w)));
        assert_eq!(noisy, gp < cv, "gp {gp} cv {cv}");
        let mean_w = w.iter().sum::<f64>() / 12.0;
        assert_eq!(noisy, mean_w > 0.5, "{w:?}");
        assert_eq!(combined.scene_combination, "with_cv");
        assert!(combined.cv.files[0].combination_weights.is_empty());
        // Constant velocity itself is untouched (but for its timing).
        let (a, b) = (&plain.cv.overall, &combined.cv.overall);
        assert_eq!(
            (a.ade, a.fde, a.coverage, a.nll),
            (b.ade, b.fde, b.coverage, b.nll)
        );
    }
}
