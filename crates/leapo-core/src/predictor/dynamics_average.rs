//! Averaging linear dynamics of different complexity by how well each has predicted lately.

use nalgebra::Vector2;

use super::{LinearDynamics, LinearDynamicsSettings, PredictorError, model_average::ModelAverage};

/// Several [`LinearDynamics`] fitted to the same window, their predictions mixed with weights
/// from each one's own recent realised misses ([`ModelAverage`]).
///
/// This is Bayesian model averaging over model complexity scored prequentially: a model is
/// judged only on data it had not seen when it predicted, so a richer model has to earn its
/// weight by predicting better, not by fitting the window better. A model with few coefficients
/// wins while the window is short; a richer one takes over once it has data to learn from.
#[derive(Debug, Clone)]
pub(crate) struct DynamicsAverage {
    dt: f64,
    members: Vec<Member>,
    average: ModelAverage,
    weights: Vec<f64>,
    /// A member's predicted positions, for its score.
    positions: Vec<Vector2<f64>>,
}

#[derive(Debug, Clone)]
struct Member {
    dynamics: LinearDynamics,
    /// Whether the last fit left a filtered state to predict from.
    fitted: bool,
    velocity: Vec<Vector2<f64>>,
    covariance: [Vec<f64>; 2],
}

impl DynamicsAverage {
    /// One member per entry of `settings` (at least one), scored over `window` realised
    /// predictions per horizon step.
    ///
    /// # Errors
    /// As [`LinearDynamics::new`].
    pub(crate) fn new(
        settings: &[LinearDynamicsSettings],
        dt: f64,
        horizon: usize,
        window: usize,
    ) -> Result<Self, PredictorError> {
        let members = settings
            .iter()
            .map(|s| {
                Ok(Member {
                    dynamics: LinearDynamics::new(*s)?,
                    fitted: false,
                    velocity: Vec::new(),
                    covariance: [Vec::new(), Vec::new()],
                })
            })
            .collect::<Result<Vec<_>, PredictorError>>()?;
        Ok(Self {
            dt,
            average: ModelAverage::new(members.len(), dt, horizon, window),
            weights: vec![0.0; members.len()],
            members,
            positions: Vec::new(),
        })
    }

    /// Fits every member to the window ([`LinearDynamics::fit`]); whether any of them can
    /// predict.
    ///
    /// # Errors
    /// As [`LinearDynamics::fit`]; the members are not all refitted then.
    pub(crate) fn fit(
        &mut self,
        velocities: &[Vector2<f64>],
        noise_variance: f64,
    ) -> Result<bool, PredictorError> {
        for member in &mut self.members {
            member.dynamics.fit(velocities, noise_variance)?;
            member.fitted = member.dynamics.log_likelihood().is_some();
        }
        Ok(self.members.iter().any(|m| m.fitted))
    }

    /// Scores the members' kept predictions against the position observed at `time`.
    pub(crate) fn realize(&mut self, time: f64, position: Vector2<f64>) {
        if self.members.len() > 1 {
            self.average.realize(time, position);
        }
    }

    /// The mixture of the members' predictions of the next `steps` latent velocities after
    /// the last fit's window, made at `time` from the position `position`: its mean into
    /// `velocity` and its joint covariance per axis (`steps` × `steps`, column-major) into
    /// `covariance`. Each member's prediction is kept to be scored.
    pub(crate) fn predict_into(
        &mut self,
        time: f64,
        position: Vector2<f64>,
        steps: usize,
        velocity: &mut Vec<Vector2<f64>>,
        covariance: &mut [Vec<f64>; 2],
    ) {
        // One member is its own prediction: nothing to score or mix.
        if let [member] = self.members.as_mut_slice()
            && member.fitted
        {
            member.dynamics.rollout_into(steps, velocity);
            member.dynamics.future_covariance_into(steps, covariance);
            return;
        }
        for (m, member) in self.members.iter_mut().enumerate() {
            if !member.fitted {
                continue;
            }
            member.dynamics.rollout_into(steps, &mut member.velocity);
            member
                .dynamics
                .future_covariance_into(steps, &mut member.covariance);
            self.positions.clear();
            let mut p = position;
            for v in &member.velocity {
                p += v * self.dt;
                self.positions.push(p);
            }
            self.average.push(m, time, &self.positions);
        }
        self.weights.copy_from_slice(self.average.weights());
        // A member that cannot predict now has no say.
        for (w, member) in self.weights.iter_mut().zip(&self.members) {
            if !member.fitted {
                *w = 0.0;
            }
        }
        let total: f64 = self.weights.iter().sum();
        velocity.clear();
        velocity.resize(steps, Vector2::zeros());
        for c in covariance.iter_mut() {
            c.clear();
            c.resize(steps * steps, 0.0);
        }
        if total <= 0.0 {
            return;
        }
        self.weights.iter_mut().for_each(|w| *w /= total);
        for (w, member) in self.weights.iter().zip(&self.members) {
            for (mixed, v) in velocity.iter_mut().zip(&member.velocity) {
                *mixed += v * *w;
            }
        }
        // The mixture's covariance: Σ_m w_m (C_m + (μ_m − μ)(μ_m − μ)ᵀ).
        for (w, member) in self.weights.iter().zip(&self.members) {
            if *w == 0.0 {
                continue;
            }
            for (axis, mixed) in covariance.iter_mut().enumerate() {
                for j in 0..steps {
                    let dj = member.velocity[j][axis] - velocity[j][axis];
                    for i in 0..steps {
                        let di = member.velocity[i][axis] - velocity[i][axis];
                        mixed[i + j * steps] +=
                            w * (member.covariance[axis][i + j * steps] + di * dj);
                    }
                }
            }
        }
    }

    /// r of the last fit.
    pub(crate) fn observation_noise(&self) -> f64 {
        self.members
            .first()
            .map_or(0.0, |m| m.dynamics.observation_noise())
    }

    /// Back to constant velocity, with no data and no scores.
    pub(crate) fn reset(&mut self) {
        for member in &mut self.members {
            member.dynamics.reset();
            member.fitted = false;
        }
        self.average.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predictor::Symmetry;

    fn circle(n: usize) -> Vec<Vector2<f64>> {
        (0..n)
            .map(|k| {
                let a = std::f64::consts::FRAC_PI_4 * 0.1 * k as f64;
                Vector2::new(5.0 * a.cos(), 5.0 * a.sin())
            })
            .collect()
    }

    #[test]
    fn one_member_is_that_member() {
        let settings = LinearDynamicsSettings::default();
        let mut average = DynamicsAverage::new(&[settings], 0.1, 8, 25).unwrap();
        let mut alone = LinearDynamics::new(settings).unwrap();
        let v = circle(20);
        assert!(average.fit(&v, 1.0).unwrap());
        alone.fit(&v, 1.0).unwrap();
        let (mut mean, mut covariance) = (Vec::new(), [Vec::new(), Vec::new()]);
        average.predict_into(2.0, Vector2::zeros(), 8, &mut mean, &mut covariance);
        let (mut own_mean, mut own_covariance) = (Vec::new(), [Vec::new(), Vec::new()]);
        alone.rollout_into(8, &mut own_mean);
        alone.future_covariance_into(8, &mut own_covariance);
        assert_eq!(mean, own_mean);
        assert_eq!(covariance, own_covariance);
    }

    #[test]
    fn the_mixture_lies_between_its_members_and_carries_their_spread() {
        let members = [
            LinearDynamicsSettings {
                order: 1,
                symmetry: Symmetry::Rotation,
                ..LinearDynamicsSettings::default()
            },
            LinearDynamicsSettings::default(),
        ];
        let mut average = DynamicsAverage::new(&members, 0.1, 8, 25).unwrap();
        let v = circle(15);
        assert!(average.fit(&v, 1.0).unwrap());
        let (mut mean, mut covariance) = (Vec::new(), [Vec::new(), Vec::new()]);
        average.predict_into(1.5, Vector2::zeros(), 8, &mut mean, &mut covariance);
        // No misses yet: equal weights.
        let a = &average.members[0];
        let b = &average.members[1];
        assert!(
            (a.velocity[7] - b.velocity[7]).norm() > 1e-6,
            "the members differ"
        );
        for i in 0..8 {
            let half = 0.5 * (a.velocity[i] + b.velocity[i]);
            assert!((mean[i] - half).norm() < 1e-12);
            for axis in 0..2 {
                let d = 0.5 * (a.velocity[i][axis] - b.velocity[i][axis]);
                let own = 0.5 * (a.covariance[axis][i * 9] + b.covariance[axis][i * 9]);
                assert!((covariance[axis][i * 9] - (own + d * d)).abs() < 1e-12);
            }
        }
    }
}
