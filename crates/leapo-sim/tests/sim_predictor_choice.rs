//! Tests of the simulator's predictor choice: core's catalogue and the oracle, bad settings.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{self, PredictorChoice, PredictorError, PredictorPreset, Propagation},
};
use leapo_sim::{PredictorConfig, PredictorKind, SimPredictorChoice, tracks::TracksConfig};

/// The simulator's and `eval-tracks`' predictors come from the one builder: with the core
/// preset and no overrides, `eval-tracks` resolves exactly the settings `PredictorConfig` does.
#[test]
fn eval_tracks_with_the_core_preset_resolves_the_simulators_settings() {
    for kind in PredictorKind::ALL {
        let tracks = TracksConfig {
            preset: PredictorPreset::Core,
            ..TracksConfig::new(kind)
        };
        let sim = PredictorConfig {
            kind,
            horizon: tracks.pred,
            dt: tracks.dt,
            propagation: Propagation::default(),
            confidence: ConfidenceSchedule::Constant(tracks.confidence),
            calibration: Default::default(),
            seed: tracks.seed,
        };
        assert_eq!(tracks.settings(kind).unwrap(), sim.settings(), "{kind:?}");
    }
}

#[test]
fn the_oracle_without_the_true_motion_is_an_error_naming_the_predictor() {
    let settings = SimPredictorChoice::Oracle {
        horizon: 8,
        dt: 0.1,
        confidence: ConfidenceSchedule::Constant(0.9),
    };
    match settings.build(None) {
        Err(PredictorError::InvalidSetting(s)) => assert_eq!(s.field, "predictor"),
        Err(other) => panic!("expected InvalidSetting, got {other}"),
        Ok(_) => panic!("an oracle without the true motion was built"),
    }
}

#[test]
fn a_bad_setting_is_an_error_from_every_kind() {
    for kind in PredictorKind::ALL {
        let mut config = PredictorConfig {
            kind,
            horizon: 8,
            dt: 0.1,
            propagation: Propagation::default(),
            confidence: ConfidenceSchedule::Constant(1.5),
            calibration: Default::default(),
            seed: 0,
        };
        assert!(
            config.settings().build(None).is_err(),
            "{kind:?} took γ = 1.5"
        );
        config.confidence = ConfidenceSchedule::Constant(0.9);
        if kind != PredictorKind::Oracle {
            assert!(config.settings().build(None).is_ok(), "{kind:?}");
        }
    }
}

/// The simulator's names are core's catalogue, in its order, then the oracle: parsed, listed for
/// help texts and serialised by those names.
#[test]
fn every_catalogue_name_is_a_simulator_name_and_back() {
    use leapo_sim::settings_loader::{enum_from_name, variant_name, variant_names};
    let core: Vec<&str> = predictor::PredictorKind::ALL
        .iter()
        .map(|kind| variant_name(kind))
        .collect();
    let sim: Vec<&str> = PredictorKind::ALL.iter().map(PredictorKind::name).collect();
    assert_eq!(sim, [core.as_slice(), &["oracle"]].concat());
    assert_eq!(variant_names::<PredictorKind>(), sim.as_slice());
    for kind in predictor::PredictorKind::ALL {
        let sim = PredictorKind::from(kind);
        assert_eq!(sim.model(), Some(kind));
        assert_eq!(sim.name(), variant_name(&kind));
    }
    assert_eq!(PredictorKind::Oracle.model(), None);
    for kind in PredictorKind::ALL {
        let json = serde_json::to_value(kind).unwrap();
        assert_eq!(json, serde_json::json!(kind.name()));
        assert_eq!(serde_json::from_value::<PredictorKind>(json).unwrap(), kind);
        assert_eq!(enum_from_name::<PredictorKind>(kind.name()), Ok(kind));
    }
    let err = enum_from_name::<PredictorKind>("lstm").unwrap_err();
    assert!(
        err.starts_with("unknown variant `lstm`") && err.contains("`ct`, `bank`, `oracle`"),
        "{err}"
    );
    let toml_err =
        toml::from_str::<std::collections::BTreeMap<String, PredictorKind>>("kind = \"lstm\"")
            .unwrap_err();
    assert!(toml_err.to_string().contains("`oracle`"), "{toml_err}");
}

#[test]
fn a_kind_takes_the_catalogues_members_and_the_oracle_its_timing() {
    let gamma = ConfidenceSchedule::Constant(0.9);
    let catalogue = PredictorChoice::preset(
        predictor::PredictorKind::Lds,
        PredictorPreset::Pedestrian,
        12,
        0.4,
        gamma,
    );
    let SimPredictorChoice::Model(ct) = SimPredictorChoice::new(
        PredictorKind::Model(predictor::PredictorKind::Ct),
        catalogue.clone(),
    ) else {
        panic!("ct is a catalogue predictor");
    };
    assert_eq!(ct.kind, predictor::PredictorKind::Ct);
    assert_eq!((&ct.ct, &ct.leapo), (&catalogue.ct, &catalogue.leapo));
    assert_eq!(
        SimPredictorChoice::new(PredictorKind::Oracle, catalogue),
        SimPredictorChoice::Oracle {
            horizon: 12,
            dt: 0.4,
            confidence: gamma,
        }
    );
}
