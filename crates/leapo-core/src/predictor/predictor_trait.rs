//! The interface every obstacle predictor offers.

use nalgebra::Vector2;

use super::{Prediction, PredictorError, PredictorStats};

/// An online predictor of one obstacle's centre: fed one observation per period, asked for the
/// distribution of the next H positions.
pub trait Predictor: Send {
    /// Takes the obstacle's observed centre at `time` (seconds) and updates the model.
    ///
    /// # Errors
    /// Non-finite values, a position beyond [`super::MAX_ABS_POSITION`], or a time not after the
    /// previous one: the predictor is unchanged then. A model update that fails (or would
    /// predict non-finite values) is also an error; the observation is kept, and `predict`
    /// reports [`PredictorError::ModelUnavailable`] until the next successful observation.
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError>;

    /// The prediction for steps 1..H after the latest observation.
    ///
    /// Every value of a returned prediction is finite.
    ///
    /// # Errors
    /// [`PredictorError::NoObservations`] before the first observation,
    /// [`PredictorError::ModelUnavailable`] after a failed update.
    fn predict(&self) -> Result<Prediction, PredictorError>;

    /// Forgets the obstacle (it left the detection range).
    fn reset(&mut self);

    /// Positions observed since the last reset.
    fn n_observations(&self) -> usize;

    /// The horizon H.
    fn horizon(&self) -> usize;

    /// What the model's last update did, for a predictor that fits one (`None` by default).
    fn model_stats(&self) -> Option<PredictorStats> {
        None
    }
}
