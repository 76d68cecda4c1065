//! A GRU mean function for obstacle motion prediction.
//!
//! A gated recurrent unit (Cho et al. 2014) followed by a tanh dense layer
//! reads an obstacle's displacements z_0..z_{n−1} (metres per step) and
//! predicts the next one. [`OnlineGru`] trains it online on a sliding
//! window with warm-started [`Adam`]; its one-step predictions serve as the
//! prior mean of a Gaussian process and its rollouts as multi-step forecasts.

mod activation;
mod adam;
mod backward;
mod bptt_workspace;
mod error;
mod network;
mod online_gru;
mod param_layout;
mod representation;
mod settings;
mod step_state;

pub use adam::Adam;
pub use bptt_workspace::BpttWorkspace;
pub use error::GruError;
pub use network::GruNetwork;
pub use online_gru::OnlineGru;
pub use param_layout::ParamLayout;
pub use representation::Representation;
pub use settings::{GruSettings, MAX_WIDTH};
