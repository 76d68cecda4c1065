//! One object's track: its predictor, its latest observations, and its boxes at any later time.

use nalgebra::Vector2;

use super::TrackedObject;
use crate::{
    chance::InflatedObstacle,
    predictor::{Prediction, Predictor, PredictorError},
};

/// A position observed at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Observation {
    pub(crate) time: f64,
    pub(crate) position: Vector2<f64>,
}

/// One tracked object.
pub(crate) struct Track<P: ?Sized> {
    predictor: Box<P>,
    radius: f64,
    last: Observation,
    previous: Option<Observation>,
    /// The model's prediction after `last` (steps 1..H after `last.time`), or why there is none.
    model: Result<Prediction, PredictorError>,
}

impl<P: ?Sized + Predictor> Track<P> {
    /// A track whose first observation is `object`, observed by `predictor` (which holds no
    /// data yet).
    pub(crate) fn start(predictor: Box<P>, object: &TrackedObject) -> Self {
        let mut track = Self {
            predictor,
            radius: object.radius,
            last: Observation {
                time: object.time,
                position: object.position,
            },
            previous: None,
            model: Err(PredictorError::NoObservations),
        };
        track.model = track.fit();
        track
    }

    /// Takes `object`'s new observation (its time is at or after the last one; at the same time
    /// it is the same observation again, and nothing changes).
    pub(crate) fn observe(&mut self, object: &TrackedObject) {
        self.radius = object.radius;
        if object.time == self.last.time {
            return;
        }
        self.previous = Some(self.last);
        self.last = Observation {
            time: object.time,
            position: object.position,
        };
        self.model = self.fit();
    }

    /// Feeds the latest observation to the predictor and asks for its prediction (finite by the
    /// [`crate::predictor::Predictor`] contract).
    fn fit(&mut self) -> Result<Prediction, PredictorError> {
        self.predictor.observe(self.last.time, self.last.position)?;
        self.predictor.predict()
    }

    pub(crate) fn last(&self) -> Observation {
        self.last
    }

    /// The latest observation as the object `id` reported it.
    pub(crate) fn object(&self, id: u64) -> TrackedObject {
        TrackedObject {
            id,
            time: self.last.time,
            position: self.last.position,
            radius: self.radius,
        }
    }

    pub(crate) fn predictor(&self) -> &P {
        &self.predictor
    }

    pub(crate) fn model(&self) -> &Result<Prediction, PredictorError> {
        &self.model
    }

    /// The boxes to avoid at `now + iτ`, i = 1..`horizon`, into `out`: the model's prediction
    /// re-timed, or, when the model failed, the constant-velocity box whose half width grows by
    /// `spread` per second ahead.
    pub(crate) fn obstacle_into(
        &self,
        now: f64,
        dt: f64,
        horizon: usize,
        spread: f64,
        out: &mut InflatedObstacle,
    ) {
        out.radius = self.radius;
        out.centers.clear();
        out.half_widths.clear();
        match &self.model {
            Ok(p) if now == self.last.time && p.len() == horizon => {
                // On the grid: the prediction as it is.
                out.centers.extend_from_slice(p.mean());
                out.half_widths.extend_from_slice(p.half_widths());
            }
            Ok(p) => {
                for i in 1..=horizon {
                    let (c, d) = retimed(self.last, p, now + i as f64 * dt);
                    out.centers.push(c);
                    out.half_widths.push(d);
                }
            }
            Err(_) => {
                let velocity = self
                    .previous
                    .map(|q| (self.last.position - q.position) / (self.last.time - q.time))
                    .filter(|v| v.iter().all(|x| x.is_finite()))
                    .unwrap_or_else(Vector2::zeros);
                for i in 1..=horizon {
                    let ahead = now + i as f64 * dt - self.last.time;
                    out.centers.push(self.last.position + velocity * ahead);
                    out.half_widths.push(Vector2::repeat(spread * ahead));
                }
            }
        }
    }
}

/// The centre and half widths of `prediction` (made after `last`) at `time`: piecewise linear
/// between the observation (no spread) and the predicted steps, and beyond the last step along
/// the last segment, the box never shrinking there.
fn retimed(last: Observation, prediction: &Prediction, time: f64) -> (Vector2<f64>, Vector2<f64>) {
    let n = prediction
        .times
        .len()
        .min(prediction.mean().len())
        .min(prediction.half_widths().len());
    if n == 0 {
        return (last.position, Vector2::zeros());
    }
    let point = |k: usize| -> (f64, Vector2<f64>, Vector2<f64>) {
        if k == 0 {
            (last.time, last.position, Vector2::zeros())
        } else {
            (
                prediction.times()[k - 1],
                prediction.mean()[k - 1],
                prediction.half_widths()[k - 1],
            )
        }
    };
    // The segment [k − 1, k] holding `time`, or the last one.
    let k = (1..=n)
        .find(|&k| prediction.times()[k - 1] >= time)
        .unwrap_or(n);
    let (t0, c0, d0) = point(k - 1);
    let (t1, c1, d1) = point(k);
    let span = t1 - t0;
    if span.is_nan() || span <= 0.0 {
        return (c1, d1);
    }
    let s = (time - t0) / span;
    let centre = c0 + (c1 - c0) * s;
    let half_width = if time <= t1 {
        d0 + (d1 - d0) * s
    } else {
        d1 + (d1 - d0).map(|g| g.max(0.0)) * (s - 1.0)
    };
    (centre, half_width)
}
