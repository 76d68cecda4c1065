//! Behaviour tests of leapo-core; the modules mirror `src/`.

mod chance;
mod gp;
mod gru;
mod invalid_setting;
mod planner;
mod predictor;
mod robot;
mod runtime;
mod wild;
