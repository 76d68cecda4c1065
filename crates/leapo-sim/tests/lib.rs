//! Behaviour tests of leapo-sim; the modules mirror `src/`.

mod batch;
mod closed_loop;
mod collision;
mod detection;
mod mcap_log;
mod oracle;
mod plot;
mod predict_eval;
mod scenario;
mod settings_loader;
mod tracks;
