//! Online prediction of an obstacle's centre with uncertainty (paper Sec. IV).
//!
//! [`ObstaclePredictor`] is LEAP-O's predictor; [`ConstantVelocityPredictor`] and
//! [`CoordinatedTurnPredictor`] are baselines behind the same [`Predictor`] trait (the GP with a constant mean is [`ObstaclePredictor`] with
//! [`MeanFunction::Constant`]); [`PredictorBank`] mixes the linear-dynamics predictor with
//! both baselines by their model probabilities.

mod calibration;
mod constant_velocity;
mod coordinated_turn;
mod dynamics_average;
mod error;
mod kalman_smoother;
mod linear_dynamics;
mod manoeuvre_test;
mod model_average;
mod observation_window;
mod obstacle_predictor;
mod pending_predictions;
mod prediction;
mod predictor_bank;
mod predictor_choice;
mod predictor_preset;
mod predictor_trait;
mod propagation;
mod rotation_normal_equations;
mod settings;

pub use calibration::Calibration;
pub use constant_velocity::{ConstantVelocityPredictor, ConstantVelocitySettings};
pub use coordinated_turn::{CoordinatedTurnPredictor, CoordinatedTurnSettings};
pub use error::PredictorError;
pub use linear_dynamics::{LinearDynamics, LinearDynamicsSettings, Symmetry};
pub use observation_window::{MAX_ABS_POSITION, ObservationWindow};
pub use obstacle_predictor::{MeanSource, ObstaclePredictor, PredictorStats};
pub use prediction::Prediction;
pub use predictor_bank::{BankMember, PredictorBank, PredictorBankSettings};
pub use predictor_choice::{PredictorChoice, PredictorKind};
pub use predictor_preset::{
    PredictorPreset, pedestrian_ct_settings, pedestrian_cv_settings, pedestrian_settings,
};
pub use predictor_trait::Predictor;
pub use propagation::Propagation;
pub use settings::{ConstantMean, MeanFunction, PredictorSettings, rotation_and_general_dynamics};
