//! # leapo-sim
//!
//! Scenarios, the simulated world, metrics and the `leapo-sim` command line for the LEAP-O
//! method of [`leapo_core`].

pub mod batch;
pub mod closed_loop;
pub mod collision;
pub mod crowd;
pub mod detection;
pub mod mcap_log;
pub mod oracle;
pub mod parallel;
mod percentiles;
pub mod plot;
pub mod predict_eval;
mod predictor_config;
mod predictor_kind;
pub mod scenario;
pub mod settings_loader;
mod sim_predictor_choice;
pub mod track_file;
pub mod tracks;

pub use oracle::OraclePredictor;
pub use percentiles::Percentiles;
pub use predictor_config::PredictorConfig;
pub use predictor_kind::PredictorKind;
pub use sim_predictor_choice::SimPredictorChoice;
