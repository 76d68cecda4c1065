//! Detection and forgetting: an obstacle is observed only while it is within range.

use leapo_core::predictor::{Prediction, Predictor, PredictorError};
use nalgebra::Vector2;

/// One obstacle as the robot perceives it: a predictor fed while the obstacle is within the
/// detection range R_d, and reset as soon as it leaves (the paper deletes its recordings then).
///
/// Generic over the predictor type so that the closed loop can keep a
/// [`SimPredictor`](crate::SimPredictor) (which also reports statistics); by default any
/// [`Predictor`].
pub struct TrackedObstacle<P: ?Sized + Predictor = dyn Predictor> {
    predictor: Box<P>,
}

impl TrackedObstacle {
    /// Tracks with `predictor`, which must hold no data yet.
    pub fn new(predictor: Box<dyn Predictor>) -> Self {
        Self { predictor }
    }
}

impl<P: ?Sized + Predictor> TrackedObstacle<P> {
    /// Tracks with a predictor of any type `P` (e.g. `dyn SimPredictor`), which must hold no
    /// data yet.
    pub fn with_predictor(predictor: Box<P>) -> Self {
        Self { predictor }
    }

    /// Whether the obstacle is currently tracked (observed at least once since it came in range).
    pub fn is_tracked(&self) -> bool {
        self.predictor.n_observations() > 0
    }

    /// The predictor.
    pub fn predictor(&self) -> &P {
        self.predictor.as_ref()
    }

    /// The period at `time`: observes `obstacle` and predicts when it is within `range` of
    /// `robot`, otherwise forgets it and returns `None`.
    ///
    /// # Errors
    /// The predictor's, for non-finite positions or non-increasing times.
    pub fn update(
        &mut self,
        time: f64,
        robot: Vector2<f64>,
        obstacle: Vector2<f64>,
        range: f64,
    ) -> Result<Option<Prediction>, PredictorError> {
        if (obstacle - robot).norm() > range {
            if self.is_tracked() {
                self.predictor.reset();
            }
            return Ok(None);
        }
        self.predictor.observe(time, obstacle)?;
        self.predictor.predict().map(Some)
    }
}
