//! Tests on the ETH/UCY scenes (skipped without the data): published figures, calibration.

use leapo_sim::{
    PredictorKind,
    tracks::{Protocol, TracksConfig, eval_tracks},
};

use crate::ethucy_scene as scene;

#[test]
fn ethucy_hotel_constant_velocity_matches_the_published_figures() {
    let Some(path) = scene("biwi_hotel.txt") else {
        return;
    };
    let r = eval_tracks(
        &[path],
        &TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Cv,
        )),
    )
    .unwrap();
    assert_eq!(r.files[0].frame_step, Some(10.0));
    assert_eq!(r.files[0].tracks, 389);
    // Published strict 8 + 12 constant velocity: 0.32 / 0.61.
    let (ade, fde) = (r.overall.ade.unwrap(), r.overall.fde.unwrap());
    assert!(
        (ade - 0.32).abs() < 0.005 && (fde - 0.61).abs() < 0.005,
        "{ade} {fde}"
    );
}

#[test]
fn the_recommended_predictor_beats_constant_velocity_and_is_calibrated_on_every_scene() {
    for name in ["biwi_hotel.txt", "crowds_zara01.txt", "students001.txt"] {
        let Some(path) = scene(name) else {
            return;
        };
        for protocol in [Protocol::Strict, Protocol::Online] {
            let config = TracksConfig {
                protocol,
                threads: 2,
                ..TracksConfig::recommended()
            };
            let r = eval_tracks(std::slice::from_ref(&path), &config).unwrap();
            let (o, cv) = (&r.overall, &r.cv.overall);
            let at = format!("{name} {}", r.protocol);
            assert!(o.ade.unwrap() <= cv.ade.unwrap(), "{at}: {o:?} {cv:?}");
            assert!(o.fde.unwrap() <= cv.fde.unwrap(), "{at}: {o:?} {cv:?}");
            let coverage = o.coverage.unwrap();
            assert!((0.92..=0.98).contains(&coverage), "{at}: {coverage}");
        }
    }
}
