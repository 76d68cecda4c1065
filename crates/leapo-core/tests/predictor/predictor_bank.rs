//! Tests of the predictor bank: it follows its best member, and its probabilities move.

use leapo_core::predictor::{
    BankMember, ConstantVelocityPredictor, ConstantVelocitySettings, CoordinatedTurnPredictor,
    CoordinatedTurnSettings, Predictor, PredictorBank, PredictorBankSettings, PredictorError,
};
use nalgebra::Vector2;

use super::track;

/// The RMSE over the horizon of `predictor`'s predictions made after observing positions
/// `from..to` of `positions`, averaged over those predictions.
fn mean_rmse(
    predictor: &mut dyn Predictor,
    positions: &[Vector2<f64>],
    from: usize,
    to: usize,
) -> f64 {
    let mut total = 0.0;
    for (k, x) in positions.iter().take(to).enumerate() {
        predictor.observe(0.1 * k as f64, *x).unwrap();
        if k >= from {
            let prediction = predictor.predict().unwrap();
            let squared: f64 = (0..8)
                .map(|i| (prediction.mean()[i] - positions[k + 1 + i]).norm_squared())
                .sum();
            total += (squared / 8.0).sqrt();
        }
    }
    total / (to - from) as f64
}

fn bank() -> PredictorBank {
    PredictorBank::new(PredictorBankSettings::default()).unwrap()
}

#[test]
fn a_noise_free_circle_is_followed_nearly_as_well_as_by_the_turn_filter() {
    let w = std::f64::consts::FRAC_PI_4;
    let positions = track(
        |t| Vector2::new(5.0 * (w * t).cos(), 5.0 * (w * t).sin()),
        60,
    );
    let mut ct = CoordinatedTurnPredictor::new(CoordinatedTurnSettings::default()).unwrap();
    let mut cv = ConstantVelocityPredictor::new(ConstantVelocitySettings::default()).unwrap();
    // Once the probabilities have settled (the early misses of the turn filter have left the
    // bank's window of its misses).
    let ct_rmse = mean_rmse(&mut ct, &positions, 35, 50);
    let cv_rmse = mean_rmse(&mut cv, &positions, 35, 50);
    let mut bank = bank();
    let bank_rmse = mean_rmse(&mut bank, &positions, 35, 50);
    assert!(
        bank_rmse < ct_rmse + 0.05 && bank_rmse < 0.5 * cv_rmse,
        "bank {bank_rmse}, ct {ct_rmse}, cv {cv_rmse}"
    );
    assert!(bank.probability(BankMember::Cv) < bank.probability(BankMember::Ct));
}

#[test]
fn a_noise_free_straight_line_is_followed_nearly_as_well_as_by_constant_velocity() {
    let positions = track(|_| Vector2::new(3.0, -4.0), 60);
    let mut cv = ConstantVelocityPredictor::new(ConstantVelocitySettings::default()).unwrap();
    let cv_rmse = mean_rmse(&mut cv, &positions, 20, 50);
    let mut bank = bank();
    let bank_rmse = mean_rmse(&mut bank, &positions, 20, 50);
    assert!(bank_rmse < cv_rmse + 0.01, "bank {bank_rmse}, cv {cv_rmse}");
}

#[test]
fn the_probabilities_move_to_the_turning_members_after_a_turn() {
    // Straight at 5 m/s for 3 s (30 steps), then a steady left turn at π/4 rad/s.
    let w = std::f64::consts::FRAC_PI_4;
    let turn_start = 3.0;
    let velocity = |t: f64| {
        let heading = w * (t - turn_start).max(0.0);
        Vector2::new(5.0 * heading.cos(), 5.0 * heading.sin())
    };
    let positions = track(velocity, 60);
    let mut bank = bank();
    let mut turning_leads_at = None;
    for (k, x) in positions.iter().enumerate().take(50) {
        bank.observe(0.1 * k as f64, *x).unwrap();
        let p = BankMember::ALL.map(|m| bank.probability(m));
        assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        // No member's probability dies.
        assert!(p.iter().all(|&p| p > 0.0), "step {k}: {p:?}");
        let turning = p[BankMember::Lds as usize] + p[BankMember::Ct as usize];
        if k == 29 {
            assert!(
                p[BankMember::Cv as usize] > p[BankMember::Lds as usize],
                "constant velocity should lead the learned dynamics on the straight: {p:?}"
            );
        }
        if k >= 30 && turning_leads_at.is_none() && turning > 0.5 {
            turning_leads_at = Some(k);
        }
    }
    // Its 8-step predictions made before the turn are realised over the 8 steps after it,
    // for every member alike; the turning members lead within 1.5 s of the switch.
    let at = turning_leads_at.expect("the turning members never took over");
    assert!(at <= 45, "the turning members took over only at step {at}");
    assert!(bank.probability(BankMember::Cv) < 0.2);
}

#[test]
fn bad_settings_and_bad_input_are_errors_naming_the_field() {
    let err = PredictorBank::new(PredictorBankSettings {
        switching_probability: 0.0,
        ..PredictorBankSettings::default()
    })
    .unwrap_err();
    let PredictorError::InvalidSetting(s) = err else {
        panic!("{err}")
    };
    assert_eq!(s.field, "switching_probability");
    let err = PredictorBank::new(PredictorBankSettings {
        ct: CoordinatedTurnSettings {
            velocity_noise: f64::NAN,
            ..CoordinatedTurnSettings::default()
        },
        ..PredictorBankSettings::default()
    })
    .unwrap_err();
    let PredictorError::InvalidSetting(s) = err else {
        panic!("{err}")
    };
    assert_eq!(s.field, "ct.velocity_noise");
    let mut bank = bank();
    assert_eq!(bank.predict().unwrap_err(), PredictorError::NoObservations);
    bank.observe(0.0, Vector2::new(1.0, 1.0)).unwrap();
    assert!(bank.observe(0.0, Vector2::new(1.0, 1.0)).is_err());
    assert!(bank.observe(0.1, Vector2::new(f64::NAN, 1.0)).is_err());
    // The rejected observations changed nothing.
    assert_eq!(bank.n_observations(), 1);
    bank.observe(0.1, Vector2::new(1.5, 1.0)).unwrap();
    assert!(
        bank.predict()
            .unwrap()
            .half_widths()
            .iter()
            .all(|d| d.x > 0.0)
    );
    bank.reset();
    assert_eq!(bank.predict().unwrap_err(), PredictorError::NoObservations);
    assert_eq!(bank.probability(BankMember::Lds), 1.0 / 3.0);
}
