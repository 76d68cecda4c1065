//! Pictures as SVG (plotters' SVG backend; text is laid out without system fonts): the
//! scenario picture of one run, like the paper's Fig. 2-4, the summary plots of a batch, and the
//! picture of one crowd episode.

mod batch;
mod crowd;
mod error;
mod scenario;

pub use batch::{BatchPlotData, ScenarioPlotData, write_batch_plots};
pub use crowd::{crowd_svg, write_crowd_svg};
pub use error::PlotError;
pub use scenario::{ScenarioPlotOptions, scenario_svg, write_scenario_svg};
