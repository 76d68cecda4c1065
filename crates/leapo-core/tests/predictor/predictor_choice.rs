//! Tests of the predictor catalogue: every kind builds, settings files round-trip, presets.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{
        MeanFunction, PredictorChoice, PredictorError, PredictorKind, PredictorPreset,
        PredictorSettings,
    },
};

fn every_choice(preset: PredictorPreset) -> Vec<PredictorChoice> {
    PredictorKind::ALL
        .iter()
        .map(|&kind| {
            PredictorChoice::preset(kind, preset, 8, 0.1, ConfidenceSchedule::Constant(0.9))
        })
        .collect()
}

#[test]
fn every_kind_builds_with_its_name_and_timing() {
    for preset in [PredictorPreset::Core, PredictorPreset::Pedestrian] {
        for (choice, kind) in every_choice(preset).iter().zip(PredictorKind::ALL) {
            assert_eq!(choice.kind, kind);
            let built = choice.clone().with_timing(12, 0.4).build().unwrap();
            assert_eq!(built.horizon(), 12, "{kind:?}");
            assert_eq!(choice.confidence(), ConfidenceSchedule::Constant(0.9));
        }
    }
}

#[test]
fn a_settings_file_round_trips_and_names_the_kind() {
    for choice in every_choice(PredictorPreset::Pedestrian) {
        let text = toml::to_string(&choice).unwrap();
        assert!(text.starts_with("kind = "), "{text}");
        let back: PredictorChoice = toml::from_str(&text).unwrap();
        // H and τ are not file fields: they come back at their defaults.
        assert_eq!(back, choice.clone().with_timing(8, 0.1));
    }
}

#[test]
fn the_kind_decides_the_mean_and_a_file_cannot_set_it() {
    let gru: PredictorChoice = toml::from_str("kind = \"gru\"\n[leapo]\nwindow = 30").unwrap();
    let settings = gru.gp_settings().unwrap();
    assert_eq!((settings.mean, settings.window), (MeanFunction::Gru, 30));
    let gp: PredictorChoice = toml::from_str("kind = \"gp\"").unwrap();
    assert_eq!(gp.gp_settings().unwrap().mean, MeanFunction::Constant);
    assert!(toml::from_str::<PredictorChoice>("[leapo]\nmean = \"gru\"").is_err());
    assert!(toml::from_str::<PredictorChoice>("kind = \"lstm\"").is_err());
    let unknown = toml::from_str::<PredictorChoice>("[cv]\nwindow = 3").unwrap_err();
    assert!(unknown.to_string().contains("window"), "{unknown}");
    // Another kind keeps every member's settings: switching is one key.
    let walker = every_choice(PredictorPreset::Pedestrian).remove(0);
    let ct = PredictorChoice {
        kind: PredictorKind::Ct,
        ..walker.clone()
    };
    assert_eq!(ct.ct, walker.ct);
    assert_eq!(ct.gp_settings(), None);
}

#[test]
fn the_presets_differ_where_walkers_differ_from_vehicles() {
    let [core, walker] = [PredictorPreset::Core, PredictorPreset::Pedestrian].map(|p| {
        PredictorChoice::preset(
            PredictorKind::Lds,
            p,
            12,
            0.4,
            ConfidenceSchedule::default(),
        )
        .gp_settings()
        .unwrap()
    });
    assert_eq!(
        core.gru_min_points,
        PredictorSettings::default().gru_min_points
    );
    assert_ne!(core.gru_min_points, walker.gru_min_points);
    assert!(walker.gp.initial.signal_variance < core.gp.initial.signal_variance);
}

#[test]
fn a_bad_setting_is_named() {
    let mut choice = PredictorChoice::default();
    choice.leapo.window = 1;
    match choice.validate() {
        Err(PredictorError::InvalidSetting(s)) => assert_eq!(s.field, "leapo.window"),
        other => panic!("{other:?}"),
    }
    let mut choice = PredictorChoice {
        kind: PredictorKind::Ct,
        ..PredictorChoice::default()
    };
    choice.ct.velocity_noise = -1.0;
    match choice.validate() {
        Err(PredictorError::InvalidSetting(s)) => assert_eq!(s.field, "ct.velocity_noise"),
        other => panic!("{other:?}"),
    }
}
