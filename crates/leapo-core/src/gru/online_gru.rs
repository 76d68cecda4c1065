//! The online trainer: a GRU network trained on a sliding data window by
//! warm-started Adam, in normalised units.

use nalgebra::Vector2;

use super::adam::Adam;
use super::error::GruError;
use super::network::{BpttWorkspace, GruNetwork};
use super::settings::GruSettings;

/// Weight α of the current window in the scale update s ← s + α (s_window − s):
/// slow, so the meaning of the network's normalised units drifts little
/// between updates, yet a change of speed is followed within ~1/α updates.
const SCALE_TRACKING: f64 = 0.05;

/// A training loss (normalised units) above this counts as divergence:
/// with inputs of order 1 it means errors of ~1000 scales.
const DIVERGENCE_LOSS: f64 = 1e6;

/// Number of latest displacements whose mean sets the heading φ of the
/// network's frame.
const HEADING_STEPS: usize = 5;

/// Largest normalised output magnitude returned; a last guard so that even
/// a badly trained network never yields an infinite or NaN prediction.
const OUTPUT_LIMIT: f64 = 1e3;

/// A GRU mean function for obstacle motion, trained online.
///
/// It owns a [`GruNetwork`], an [`Adam`] optimiser and its
/// [`GruSettings`]. Displacements z_k (metres per step) are divided by a
/// scale s before they reach the network and predictions are multiplied
/// by s. s is the RMS magnitude √((1/n) Σ ‖z_k‖²) of the first window
/// passed to [`update`](Self::update), then follows the RMS of each new
/// window slowly (s ← s + 0.05 (s_window − s)); every RMS is floored at
/// `min_scale` so a standing obstacle gives s > 0. Before the first
/// update, predictions use the RMS of the displacements they are given.
///
/// With `heading_frame` (the default) each call also rotates its
/// displacements by −φ, φ being the direction of the mean of the last 5 of
/// them, and rotates predictions back: a turning obstacle then presents the
/// same picture at every update, so warm-started training accumulates
/// instead of chasing ever new directions. On the circle test this halved
/// the rollout error.
#[derive(Debug, Clone)]
pub struct OnlineGru {
    settings: GruSettings,
    network: GruNetwork,
    initial_params: Vec<f64>,
    last_good: Vec<f64>,
    adam: Adam,
    workspace: BpttWorkspace,
    grad: Vec<f64>,
    inputs: Vec<Vector2<f64>>,
    targets: Vec<Vector2<f64>>,
    scale: Option<f64>,
    last_loss: Option<f64>,
    recoveries: usize,
}

impl OnlineGru {
    /// A trainer with freshly initialised parameters (from `settings.seed`).
    ///
    /// Fails with [`GruError::InvalidSettings`] if `settings.validate()` does.
    pub fn new(settings: GruSettings) -> Result<Self, GruError> {
        settings.validate()?;
        let network = GruNetwork::new(
            settings.hidden,
            settings.dense,
            settings.residual,
            settings.seed,
        )?;
        let n = network.num_params();
        let adam = Adam::new(n, settings.learning_rate, settings.gradient_clip)?;
        Ok(Self {
            initial_params: network.params().to_vec(),
            last_good: network.params().to_vec(),
            settings,
            network,
            adam,
            workspace: BpttWorkspace::new(),
            grad: vec![0.0; n],
            inputs: Vec::new(),
            targets: Vec::new(),
            scale: None,
            last_loss: None,
            recoveries: 0,
        })
    }

    /// The settings it was built with.
    pub fn settings(&self) -> &GruSettings {
        &self.settings
    }

    /// The network with its current parameters (normalised units).
    pub fn network(&self) -> &GruNetwork {
        &self.network
    }

    /// The normalisation scale s in metres per step; `None` before the
    /// first update.
    pub fn scale(&self) -> Option<f64> {
        self.scale
    }

    /// Training loss (normalised units, see
    /// [`GruNetwork::loss_and_gradient`]) of the last epoch run; `None`
    /// before any training.
    pub fn last_loss(&self) -> Option<f64> {
        self.last_loss
    }

    /// How many times training diverged and the last good parameters were
    /// restored.
    pub fn recoveries(&self) -> usize {
        self.recoveries
    }

    /// Trains on the window `displacements` = z_0..z_{n−1} by teacher
    /// forcing (inputs z_0..z_{n−2}, targets z_1..z_{n−1}) for
    /// `epochs_per_update` Adam steps, continuing from the current
    /// parameters and optimiser state. Windows shorter than 2 only check
    /// their input. If the loss or gradient becomes non-finite (or the loss
    /// exceeds 10⁶), the last parameters with a finite loss are restored,
    /// the Adam moments are reset and this update stops.
    ///
    /// Fails with [`GruError::NonFiniteInput`] if a displacement is not
    /// finite; nothing is changed then.
    pub fn update(&mut self, displacements: &[Vector2<f64>]) -> Result<(), GruError> {
        check_finite(displacements)?;
        let n = displacements.len();
        if n < 2 {
            return Ok(());
        }
        let window = rms(displacements).max(self.settings.min_scale);
        let s = match self.scale {
            Some(s) => s + SCALE_TRACKING * (window - s),
            None => window,
        };
        self.scale = Some(s);
        let frame = self.frame(displacements, s);
        self.inputs.clear();
        self.inputs
            .extend(displacements[..n - 1].iter().map(|z| frame.normalise(z)));
        self.targets.clear();
        self.targets
            .extend(displacements[1..].iter().map(|z| frame.normalise(z)));

        for _ in 0..self.settings.epochs_per_update {
            let loss = self.network.loss_and_gradient_in(
                &mut self.workspace,
                &self.inputs,
                &self.targets,
                &mut self.grad,
            )?;
            let healthy = loss.is_finite() && loss <= DIVERGENCE_LOSS && all_finite(&self.grad);
            if !healthy {
                self.recover();
                break;
            }
            self.last_good.copy_from_slice(self.network.params());
            self.last_loss = Some(loss);
            self.adam.step(self.network.params_mut(), &mut self.grad)?;
            if !all_finite(self.network.params()) {
                self.recover();
                break;
            }
        }
        Ok(())
    }

    /// The network's prediction of z_{k+1} from z_0..z_k, for
    /// k = 0..n−2, in metres per step (n − 1 values; none for n < 2).
    ///
    /// Fails with [`GruError::NonFiniteInput`] if a displacement is not finite.
    pub fn one_step_predictions(
        &self,
        displacements: &[Vector2<f64>],
    ) -> Result<Vec<Vector2<f64>>, GruError> {
        check_finite(displacements)?;
        let Some((_, history)) = displacements.split_last() else {
            return Ok(Vec::new());
        };
        let frame = self.frame(displacements, self.scale_for(displacements));
        let inputs: Vec<_> = history.iter().map(|z| frame.normalise(z)).collect();
        Ok(self
            .network
            .forward(&inputs)
            .iter()
            .map(|y| frame.denormalise(y))
            .collect())
    }

    /// Predicts the next `steps` displacements z_n..z_{n+steps−1} (metres
    /// per step) after `displacements` = z_0..z_{n−1}, feeding each
    /// prediction back as input; empty if `displacements` is.
    ///
    /// Fails with [`GruError::NonFiniteInput`] if a displacement is not finite.
    pub fn rollout(
        &self,
        displacements: &[Vector2<f64>],
        steps: usize,
    ) -> Result<Vec<Vector2<f64>>, GruError> {
        check_finite(displacements)?;
        let frame = self.frame(displacements, self.scale_for(displacements));
        let history: Vec<_> = displacements.iter().map(|z| frame.normalise(z)).collect();
        Ok(self
            .network
            .rollout(&history, steps)
            .iter()
            .map(|y| frame.denormalise(y))
            .collect())
    }

    /// Re-initialises the parameters from the seed and forgets the
    /// optimiser state, the scale and the last loss.
    pub fn reset(&mut self) {
        self.network
            .params_mut()
            .copy_from_slice(&self.initial_params);
        self.last_good.copy_from_slice(&self.initial_params);
        self.adam.reset();
        self.scale = None;
        self.last_loss = None;
        self.recoveries = 0;
    }

    fn recover(&mut self) {
        self.network.params_mut().copy_from_slice(&self.last_good);
        self.adam.reset();
        self.recoveries += 1;
    }

    fn frame(&self, displacements: &[Vector2<f64>], scale: f64) -> Frame {
        let heading = if self.settings.heading_frame {
            let recent = &displacements[displacements.len().saturating_sub(HEADING_STEPS)..];
            let mean: Vector2<f64> = recent.iter().sum();
            // atan2(0, 0) = 0: no motion, no rotation.
            mean.y.atan2(mean.x)
        } else {
            0.0
        };
        let (sin, cos) = heading.sin_cos();
        Frame { scale, cos, sin }
    }

    fn scale_for(&self, displacements: &[Vector2<f64>]) -> f64 {
        self.scale
            .unwrap_or_else(|| rms(displacements).max(self.settings.min_scale))
    }
}

fn check_finite(displacements: &[Vector2<f64>]) -> Result<(), GruError> {
    match displacements
        .iter()
        .position(|z| !(z.x.is_finite() && z.y.is_finite()))
    {
        Some(index) => Err(GruError::NonFiniteInput { index }),
        None => Ok(()),
    }
}

fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// √((1/n) Σ ‖z_k‖²); 0 for an empty slice.
fn rms(displacements: &[Vector2<f64>]) -> f64 {
    if displacements.is_empty() {
        return 0.0;
    }
    (displacements.iter().map(|z| z.norm_squared()).sum::<f64>() / displacements.len() as f64)
        .sqrt()
}

/// The map between metres per step and the network's units: divide by the
/// scale s and rotate by −φ, where φ is the heading (0 when the heading
/// frame is off).
struct Frame {
    scale: f64,
    cos: f64,
    sin: f64,
}

impl Frame {
    fn normalise(&self, z: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(
            self.cos * z.x + self.sin * z.y,
            self.cos * z.y - self.sin * z.x,
        ) / self.scale
    }

    /// Back to metres per step, with non-finite values mapped to 0 and the
    /// rest clamped to ±[`OUTPUT_LIMIT`], so no NaN or infinity escapes.
    fn denormalise(&self, y: &Vector2<f64>) -> Vector2<f64> {
        let guard = |v: f64| {
            if v.is_finite() {
                v.clamp(-OUTPUT_LIMIT, OUTPUT_LIMIT) * self.scale
            } else {
                0.0
            }
        };
        let (x, y) = (guard(y.x), guard(y.y));
        Vector2::new(self.cos * x - self.sin * y, self.sin * x + self.cos * y)
    }
}
