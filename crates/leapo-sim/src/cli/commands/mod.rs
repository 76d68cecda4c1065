//! One module per subcommand: its arguments and what it does.

pub mod batch;
pub mod crowd;
pub mod eval_tracks;
pub mod predict_eval;
pub mod run;
pub mod scenario;
pub mod settings;
