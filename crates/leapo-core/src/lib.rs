//! # leapo-core
//!
//! The LEAP-O method: online-learned, uncertainty-aware prediction of moving obstacles
//! (Gaussian processes whose mean is a GRU) and chance-constrained trajectory planning.
//!
//! Data flows one way: observations → [`predictor`] → [`chance::InflatedObstacle`]s →
//! [`planner`] → plan. [`runtime::Navigator`] runs that flow once per control period for a robot
//! stack: tracks by id, re-timed predictions, failure policy, recovery and warm start.
//! This crate does no I/O, prints nothing and holds no global state.

pub mod chance;
mod dot_product;
mod error;
mod explicit_none;
pub mod gp;
pub mod gru;
mod invalid_setting;
pub mod planner;
pub mod predictor;
pub mod robot;
pub mod runtime;

pub use error::Error;
pub use invalid_setting::InvalidSetting;
pub(crate) use invalid_setting::{MaybeInvalidSetting, nested};

#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;
