//! Tests of `gp` (mirrors `src/gp/`).

mod hyperparameter_fit;
mod hyperprior;
mod no_panic;
mod posterior;
