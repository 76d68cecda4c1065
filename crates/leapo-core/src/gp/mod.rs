//! Exact Gaussian-process regression on scalar time, one GP per axis (paper Sec. IV).
//!
//! The kernel is squared-exponential with Gaussian noise; hyperparameters are refitted at every
//! measurement by minimising NLL = ½ rᵀK⁻¹r + ½ log det K + n/2 log 2π, r = z − μ(t),
//! K = K_tt + σ²I (the paper's (10), with its signs corrected), in log space within bounds.

mod conditioning;
mod dense_cholesky;
mod error;
mod hyperparameter_fit;
mod hyperparameters;
mod hyperprior;
mod kernel_squared_exponential;
mod posterior;
mod settings;

pub use error::GpError;
pub use hyperparameter_fit::{GpFitReport, GpFitter};
pub use hyperparameters::{GpBounds, GpHyperparameters};
pub use hyperprior::GpHyperprior;
pub use kernel_squared_exponential::SquaredExponential;
pub use posterior::{
    GpPosterior, MAX_ABS_DATA, NllEvaluation, PriorMean, negative_log_marginal_likelihood,
};
pub use settings::GpSettings;
