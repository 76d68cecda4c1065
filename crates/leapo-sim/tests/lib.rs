//! Behaviour tests of leapo-sim; the modules mirror `src/`.

mod oracle;
mod predict_eval;
mod scenario;
mod tracking;
mod tracks;
