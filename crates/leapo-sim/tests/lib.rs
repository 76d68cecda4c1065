//! Behaviour tests of leapo-sim; the modules mirror `src/`.

mod batch;
mod closed_loop;
mod collision;
mod oracle;
mod predict_eval;
mod scenario;
mod tracking;
mod tracks;
