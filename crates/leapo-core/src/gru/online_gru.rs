//! The online trainer: a GRU network trained on a sliding data window by
//! warm-started Adam, in normalised units.

use nalgebra::Vector2;

use super::adam::Adam;
use super::error::GruError;
use super::representation::Encoding;
use super::settings::GruSettings;
use super::step_state::StepState;
use super::{BpttWorkspace, GruNetwork};

/// Weight α of the current window in the scale update s ← s + α (s_window − s):
/// slow, so the meaning of the network's normalised units drifts little
/// between updates, yet a change of speed is followed within ~1/α updates.
const SCALE_TRACKING: f64 = 0.05;

/// A training loss (normalised units) above this counts as divergence:
/// with inputs of order 1 it means errors of ~1000 scales.
const DIVERGENCE_LOSS: f64 = 1e6;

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
/// The network sees the displacements in a [`Representation`](super::Representation) chosen in the
/// settings (see there for what each does and what it measured).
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
    /// The window in the network's representation.
    encoded: Vec<Vector2<f64>>,
    inference: StepState,
    scale: Option<f64>,
    last_loss: Option<f64>,
    recoveries: usize,
}

impl OnlineGru {
    /// A trainer with freshly initialised parameters (from `settings.seed`).
    ///
    /// Fails with [`GruError::InvalidSetting`] if `settings.validate()` does.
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
        let inference = StepState::new(settings.hidden, settings.dense);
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
            encoded: Vec::new(),
            inference,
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
        self.encoding(displacements, s)
            .encode_into(displacements, &mut self.encoded);
        self.inputs.clear();
        self.inputs.extend_from_slice(&self.encoded[..n - 1]);
        self.targets.clear();
        self.targets.extend_from_slice(&self.encoded[1..]);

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
        let mut one_step = Vec::new();
        self.predict_with_fresh_buffers(displacements, 0, &mut one_step, &mut Vec::new())?;
        Ok(one_step)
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
        let mut future = Vec::new();
        self.predict_with_fresh_buffers(displacements, steps, &mut Vec::new(), &mut future)?;
        Ok(future)
    }

    /// [`Self::one_step_predictions`] into `one_step` and [`Self::rollout`] into `future` (both
    /// cleared first) from one pass of the network over the window, in the trainer's own buffers.
    ///
    /// Fails with [`GruError::NonFiniteInput`] if a displacement is not finite.
    pub fn predict_into(
        &mut self,
        displacements: &[Vector2<f64>],
        steps: usize,
        one_step: &mut Vec<Vector2<f64>>,
        future: &mut Vec<Vector2<f64>>,
    ) -> Result<(), GruError> {
        check_finite(displacements)?;
        let encoding = self.encoding(displacements, self.scale_for(displacements));
        predict(
            &self.network,
            &encoding,
            &mut self.inference,
            &mut self.encoded,
            displacements,
            steps,
            one_step,
            future,
        );
        Ok(())
    }

    fn predict_with_fresh_buffers(
        &self,
        displacements: &[Vector2<f64>],
        steps: usize,
        one_step: &mut Vec<Vector2<f64>>,
        future: &mut Vec<Vector2<f64>>,
    ) -> Result<(), GruError> {
        check_finite(displacements)?;
        let encoding = self.encoding(displacements, self.scale_for(displacements));
        let mut state = StepState::new(self.network.hidden(), self.network.dense());
        predict(
            &self.network,
            &encoding,
            &mut state,
            &mut Vec::new(),
            displacements,
            steps,
            one_step,
            future,
        );
        Ok(())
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

    fn encoding(&self, displacements: &[Vector2<f64>], scale: f64) -> Encoding {
        Encoding::new(self.settings.representation, displacements, scale)
    }

    fn scale_for(&self, displacements: &[Vector2<f64>]) -> f64 {
        self.scale
            .unwrap_or_else(|| rms(displacements).max(self.settings.min_scale))
    }
}

/// Runs `network` over the window once: the outputs after z_0..z_{n−2} are the one-step
/// predictions, and the output after z_{n−1}, fed back `steps − 1` times, the rollout.
fn predict(
    network: &GruNetwork,
    encoding: &Encoding,
    state: &mut StepState,
    encoded: &mut Vec<Vector2<f64>>,
    displacements: &[Vector2<f64>],
    steps: usize,
    one_step: &mut Vec<Vector2<f64>>,
    future: &mut Vec<Vector2<f64>>,
) {
    one_step.clear();
    future.clear();
    let Some(&last) = displacements.last() else {
        return;
    };
    encoding.encode_into(displacements, encoded);
    state.reset();
    let mut y = [0.0; 2];
    for (k, x) in encoded.iter().enumerate() {
        y = state.advance(network, [x.x, x.y]);
        if k + 1 < displacements.len() {
            one_step.push(encoding.decode_next(&displacements[k], &Vector2::new(y[0], y[1])));
        }
    }
    let mut previous = last;
    for i in 0..steps {
        previous = encoding.decode_next(&previous, &Vector2::new(y[0], y[1]));
        future.push(previous);
        if i + 1 < steps {
            y = state.advance(network, y);
        }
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
