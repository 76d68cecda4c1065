use std::path::PathBuf;

use leapo_sim::{
    PredictorKind,
    tracks::{TracksConfig, eval_tracks},
};

#[test]
fn ethucy_hotel_constant_velocity_matches_the_published_figures() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ethucy");
    let path = dir.join("biwi_hotel.txt");
    if !path.exists() {
        eprintln!("skipped: {} is absent", path.display());
        return;
    }
    let r = eval_tracks(&[path], &TracksConfig::new(PredictorKind::Cv)).unwrap();
    assert_eq!(r.files[0].frame_step, Some(10.0));
    assert_eq!(r.files[0].tracks, 389);
    // Published strict 8 + 12 constant velocity: 0.32 / 0.61.
    let (ade, fde) = (r.overall.ade.unwrap(), r.overall.fde.unwrap());
    assert!(
        (ade - 0.32).abs() < 0.005 && (fde - 0.61).abs() < 0.005,
        "{ade} {fde}"
    );
}
