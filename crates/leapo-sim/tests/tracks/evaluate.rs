//! Tests of the track evaluation: exact cases, step lengths, JSON, bad options, windows.

use leapo_sim::{
    PredictorKind,
    tracks::{Protocol, TracksConfig, eval_tracks, window_ends},
};

use super::{lines, temp_file};

fn config(kind: PredictorKind, protocol: Protocol) -> TracksConfig {
    TracksConfig {
        protocol,
        ..TracksConfig::new(kind)
    }
}

/// 30 points at 1.2 m/s along a diagonal, and a second pedestrian too short for a window.
fn straight_line() -> String {
    let v = (0.4 * 1.2 * 0.6, 0.4 * 1.2 * 0.8);
    let p: Vec<(f64, f64)> = (0..30)
        .map(|k| (1.0 + k as f64 * v.0, -2.0 + k as f64 * v.1))
        .collect();
    lines(1, 0, 10, &p) + &lines(2, 0, 10, &p[..10])
}

#[test]
fn straight_line_at_constant_speed_constant_velocity_is_exact() {
    let path = temp_file("straight.txt", &straight_line());
    for protocol in [Protocol::Strict, Protocol::Online] {
        for kind in [
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Gp),
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
        ] {
            let r = eval_tracks(std::slice::from_ref(&path), &config(kind, protocol)).unwrap();
            // 30 − 8 − 12 + 1 windows, none from the 10-point track.
            assert_eq!(r.overall.windows, 11);
            assert_eq!(r.files[0].tracks, 2);
            assert_eq!(r.files[0].frame_step, Some(10.0));
            let cv = &r.cv.overall;
            assert!(cv.ade.unwrap() < 1e-12 && cv.fde.unwrap() < 1e-12, "{cv:?}");
            // The GP-based predictors learn the constant velocity too.
            let (ade, fde) = (r.overall.ade.unwrap(), r.overall.fde.unwrap());
            assert!(
                ade < 0.02 && fde < 0.04,
                "{kind:?} {protocol:?}: {ade} {fde}"
            );
            assert_eq!(r.overall.coverage_by_step.len(), 12);
        }
    }
}

#[test]
fn standing_still_every_predictor_stays_put() {
    let p = vec![(3.5, 4.25); 25];
    let path = temp_file("standing.txt", &lines(7, 100, 10, &p));
    for kind in [
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Gp),
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
    ] {
        let r = eval_tracks(std::slice::from_ref(&path), &config(kind, Protocol::Strict)).unwrap();
        assert_eq!(r.overall.windows, 6);
        assert!(r.overall.ade.unwrap() < 1e-6, "{kind:?}: {:?}", r.overall);
        assert!(r.cv.overall.fde.unwrap() < 1e-12);
        // Zero error lies in every box, even a zero-size one.
        assert_eq!(r.cv.overall.coverage, Some(1.0));
        assert!(r.overall.nll.unwrap().is_finite());
    }
}

#[test]
fn turn_constant_velocity_error_is_the_geometric_one() {
    // A walker on a circle of radius 4 m turning 0.1 rad per step.
    let (r0, w) = (4.0, 0.1_f64);
    let p: Vec<(f64, f64)> = (0..40)
        .map(|k| (r0 * (k as f64 * w).cos(), r0 * (k as f64 * w).sin()))
        .collect();
    let path = temp_file("turn.txt", &lines(3, 0, 10, &p));
    let r = eval_tracks(
        std::slice::from_ref(&path),
        &config(
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Gp),
            Protocol::Strict,
        ),
    )
    .unwrap();
    // Constant velocity from the last displacement: its error at step i is the same in every
    // window by symmetry, |p_{k+i} − p_k − i (p_k − p_{k−1})|.
    let at = |k: usize| nalgebra::Vector2::new(p[k].0, p[k].1);
    let k = 7;
    let errors: Vec<f64> = (1..=12)
        .map(|i| (at(k + i) - at(k) - (at(k) - at(k - 1)) * i as f64).norm())
        .collect();
    let ade = errors.iter().sum::<f64>() / 12.0;
    assert_eq!(r.cv.overall.windows, 40 - 8 - 12 + 1);
    assert!((r.cv.overall.ade.unwrap() - ade).abs() < 1e-9);
    assert!((r.cv.overall.fde.unwrap() - errors[11]).abs() < 1e-9);
    assert!(r.cv.overall.fde.unwrap() > 1.0, "the turn matters");
    // The scores are sane for the GP too.
    let c = r.overall.coverage.unwrap();
    assert!((0.0..=1.0).contains(&c) && r.overall.ade.unwrap().is_finite());
}

#[test]
fn another_step_length_scales_time_not_accuracy() {
    // Frame step 1 at 0.1 s: the straight line is still exact for constant velocity; the GP-based
    // predictor sees speeds in m/s (the same 1.2 m/s).
    let p: Vec<(f64, f64)> = (0..30).map(|k| (k as f64 * 0.12, 0.0)).collect();
    let path = temp_file("dt01.txt", &lines(1, 0, 1, &p));
    let cfg = TracksConfig {
        dt: 0.1,
        obs: 10,
        pred: 5,
        ..config(
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Gp),
            Protocol::Online,
        )
    };
    let r = eval_tracks(std::slice::from_ref(&path), &cfg).unwrap();
    assert_eq!(r.files[0].frame_step, Some(1.0));
    assert_eq!(r.overall.windows, 30 - 10 - 5 + 1);
    assert_eq!(r.overall.coverage_by_step.len(), 5);
    assert!(r.cv.overall.ade.unwrap() < 1e-12);
    assert!(r.overall.fde.unwrap() < 0.02, "{:?}", r.overall);
}

#[test]
fn json_has_the_issue_fields_and_is_deterministic_across_threads() {
    let a = temp_file("json_a.txt", &straight_line());
    let b = temp_file(
        "json_b.txt",
        &lines(
            4,
            0,
            10,
            &(0..24)
                .map(|k| (0.3 * k as f64, 0.01 * (k * k) as f64))
                .collect::<Vec<_>>(),
        ),
    );
    let inputs = vec![a.clone(), b];
    let one = eval_tracks(
        &inputs,
        &config(
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
            Protocol::Online,
        ),
    )
    .unwrap();
    let two = eval_tracks(
        &inputs,
        &TracksConfig {
            threads: 2,
            ..config(
                PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
                Protocol::Online,
            )
        },
    )
    .unwrap();
    let strip = |mut v: serde_json::Value| {
        // Timings differ from run to run.
        for p in [
            "/overall",
            "/cv/overall",
            "/files/0",
            "/files/1",
            "/cv/files/0",
            "/cv/files/1",
        ] {
            v.pointer_mut(p).unwrap()["predict_us"] = serde_json::Value::Null;
        }
        v
    };
    let json = serde_json::to_value(&one).unwrap();
    assert_eq!(
        strip(json.clone()),
        strip(serde_json::to_value(&two).unwrap())
    );
    for field in [
        "predictor",
        "protocol",
        "confidence",
        "overall",
        "files",
        "cv",
    ] {
        assert!(json.get(field).is_some(), "{field}");
    }
    assert_eq!(json["predictor"], "gru");
    assert_eq!(json["protocol"], "online");
    assert_eq!(json["files"][0]["path"], a.display().to_string());
    for score in [
        "windows",
        "ade",
        "fde",
        "coverage",
        "coverage_by_step",
        "nll",
        "predict_us",
    ] {
        assert!(json["overall"].get(score).is_some(), "{score}");
        assert!(json["files"][1].get(score).is_some(), "{score}");
        assert!(json["cv"]["overall"].get(score).is_some(), "{score}");
        assert!(json["cv"]["files"][0].get(score).is_some(), "{score}");
    }
    assert!(one.table().contains("json_b.txt"));
}

#[test]
fn bad_options_and_files_are_errors() {
    let path = temp_file("ok.txt", &straight_line());
    let bad = TracksConfig {
        obs: 1,
        ..config(
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
            Protocol::Strict,
        )
    };
    assert!(eval_tracks(std::slice::from_ref(&path), &bad).is_err());
    let oracle = config(PredictorKind::Oracle, Protocol::Strict);
    assert!(eval_tracks(std::slice::from_ref(&path), &oracle).is_err());
    let dup = temp_file("dup.txt", "0 1 0 0\n0 1 0 0\n");
    let e = eval_tracks(
        &[path, dup.clone()],
        &config(
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
            Protocol::Strict,
        ),
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with(&format!("{}:2:", dup.display())), "{e}");
}

/// Issue 14: `eval-tracks --input F --json` with no other flag runs the recommended pedestrian
/// predictor (`TracksConfig::recommended`), and `--predictor gru` with the scene options off
/// still gives the old default's figures.
#[test]
fn eval_tracks_without_flags_is_the_recommended_predictor() {
    // Three walkers turning gently, long enough for many windows.
    let walker = |id: u32, turn: f64| {
        let p: Vec<(f64, f64)> = (0..60)
            .map(|k| {
                let a = turn * k as f64;
                (
                    id as f64 + 8.0 * a.sin(),
                    0.5 * id as f64 + 8.0 * (1.0 - a.cos()),
                )
            })
            .collect();
        lines(id, 0, 10, &p)
    };
    let path = temp_file(
        "walkers.txt",
        &(walker(1, 0.02) + &walker(2, -0.03) + &walker(3, 0.01)),
    );
    let cli = |extra: &[&str]| -> serde_json::Value {
        let base = ["eval-tracks", "--input", path.to_str().unwrap(), "--json"];
        serde_json::from_slice(&crate::run_cli(base.iter().chain(extra))).unwrap()
    };
    let library = |config: &TracksConfig| {
        serde_json::to_value(eval_tracks(std::slice::from_ref(&path), config).unwrap()).unwrap()
    };
    // Everything but the timings.
    let scores = |v: &serde_json::Value| {
        let mut files = v["files"].clone();
        for f in files.as_array_mut().unwrap() {
            f.as_object_mut().unwrap().remove("predict_us");
        }
        (files, v["predictor"].clone())
    };
    let recommended = library(&TracksConfig::recommended());
    assert_eq!(scores(&cli(&[])), scores(&recommended));
    let old = cli(&[
        "--predictor",
        "gru",
        "--scene-combination",
        "none",
        "--scene-damping",
        "none",
        "--scene-calibration",
        "none",
    ]);
    assert_eq!(
        scores(&old),
        scores(&library(&TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gru
        ))))
    );
    assert_ne!(scores(&old), scores(&recommended));
}

#[test]
fn windows_need_obs_past_and_pred_future_points() {
    assert_eq!(window_ends(20, 8, 12), 7..8);
    assert_eq!(window_ends(19, 8, 12), 0..0);
    assert_eq!(window_ends(25, 8, 12).len(), 6);
}
