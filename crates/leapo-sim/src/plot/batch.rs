//! Summary plots of a batch, from its runs' records: prediction RMSE and coverage of the
//! γ-boxes by horizon step (closed-loop predictions against the obstacles' true future
//! positions), and a histogram of planner time per period, one colour per scenario.

use std::{
    collections::BTreeMap,
    path::{Path, PathBuf},
};

use plotters::{coord::Shift, prelude::*};

use super::error::{PlotError, draw_err, write_svg};
use crate::closed_loop::RunRecord;

/// What one scenario's runs contribute to the batch plots.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ScenarioPlotData {
    /// Per horizon step i = 1..H: sum of ||p_{k+i} − p̄_{i|k}||² over all predictions.
    pub squared_error: Vec<f64>,
    /// Per horizon step: predictions whose true future position is known (k + i ≤ N).
    pub count: Vec<usize>,
    /// Per horizon step: true future positions inside the predicted γ-box of the centre.
    pub covered: Vec<usize>,
    /// Planner wall time of every period \[ms\].
    pub plan_ms: Vec<f64>,
}

impl ScenarioPlotData {
    /// Adds one run.
    pub fn add_run(&mut self, record: &RunRecord) {
        let h = record.horizon;
        if self.squared_error.len() < h {
            self.squared_error.resize(h, 0.0);
            self.count.resize(h, 0);
            self.covered.resize(h, 0);
        }
        let steps = &record.steps;
        for (k, s) in steps.iter().enumerate() {
            if let Some(plan) = &s.plan {
                self.plan_ms.push(plan.solve_time.as_secs_f64() * 1e3);
            }
            for (j, o) in s.obstacles.iter().enumerate() {
                let Some(p) = &o.prediction else { continue };
                for (i, mean) in p.mean().iter().enumerate().take(h) {
                    let Some(future) = steps.get(k + i + 1).and_then(|f| f.obstacles.get(j)) else {
                        break;
                    };
                    self.squared_error[i] += (future.truth - mean).norm_squared();
                    self.count[i] += 1;
                    if p.box_contains(i + 1, &future.truth) == Some(true) {
                        self.covered[i] += 1;
                    }
                }
            }
        }
    }

    /// RMSE by horizon step \[m\] (`None` where nothing was predicted).
    pub fn rmse(&self) -> Vec<Option<f64>> {
        self.squared_error
            .iter()
            .zip(&self.count)
            .map(|(&e, &n)| (n > 0).then(|| (e / n as f64).sqrt()))
            .collect()
    }

    /// Coverage by horizon step (`None` where nothing was predicted).
    pub fn coverage(&self) -> Vec<Option<f64>> {
        self.covered
            .iter()
            .zip(&self.count)
            .map(|(&c, &n)| (n > 0).then(|| c as f64 / n as f64))
            .collect()
    }
}

/// A batch's plot data: one predictor, per scenario.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BatchPlotData {
    /// The batch's predictor.
    pub predictor: String,
    /// The boxes' confidence γ (drawn as the target of the coverage plot).
    pub confidence: f64,
    /// Per scenario name.
    pub scenarios: BTreeMap<String, ScenarioPlotData>,
}

impl BatchPlotData {
    /// Empty data for a batch of `predictor` with boxes of confidence γ.
    pub fn new(predictor: &str, confidence: f64) -> Self {
        Self {
            predictor: predictor.to_string(),
            confidence,
            scenarios: BTreeMap::new(),
        }
    }

    /// Adds one run, under its scenario's name.
    pub fn add_run(&mut self, record: &RunRecord) {
        self.scenarios
            .entry(record.scenario.clone())
            .or_default()
            .add_run(record);
    }
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Writes `prediction_rmse.svg`, `coverage.svg` and `planner_time.svg` into `dir` (created
/// if missing) and returns their paths.
///
/// # Errors
/// [`PlotError::Draw`] when drawing fails, [`PlotError::Io`] when a file cannot be written.
pub fn write_batch_plots(dir: &Path, data: &BatchPlotData) -> Result<Vec<PathBuf>, PlotError> {
    let mut written = Vec::new();
    let series = |f: fn(&ScenarioPlotData) -> Vec<Option<f64>>| -> Vec<(String, Vec<Option<f64>>)> {
        data.scenarios
            .iter()
            .map(|(name, s)| (name.clone(), f(s)))
            .collect()
    };
    let rmse = series(ScenarioPlotData::rmse);
    let coverage = series(ScenarioPlotData::coverage);
    let plots = [
        (
            "prediction_rmse.svg",
            by_step_svg(
                &format!(
                    "prediction RMSE by horizon step ({} predictor, closed loop)",
                    data.predictor
                ),
                "RMSE [m]",
                &rmse,
                None,
            )?,
        ),
        (
            "coverage.svg",
            by_step_svg(
                &format!(
                    "coverage of the {:.0}% boxes by horizon step ({} predictor)",
                    100.0 * data.confidence,
                    data.predictor
                ),
                "coverage",
                &coverage,
                Some(data.confidence),
            )?,
        ),
        ("planner_time.svg", histogram_svg(data)?),
    ];
    for (name, svg) in plots {
        let path = dir.join(name);
        write_svg(&path, &svg)?;
        written.push(path);
    }
    Ok(written)
}

type DrawResult<'a> =
    Result<(), DrawingAreaErrorKind<<SVGBackend<'a> as DrawingBackend>::ErrorType>>;

const SIZE: (u32, u32) = (800, 500);

fn by_step_svg(
    title: &str,
    y_desc: &str,
    series: &[(String, Vec<Option<f64>>)],
    target: Option<f64>,
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        draw_by_step(&root, title, y_desc, series, target).map_err(draw_err("a batch plot"))?;
        root.present().map_err(draw_err("a batch plot"))?;
    }
    Ok(svg)
}

fn draw_by_step<'a>(
    root: &DrawingArea<SVGBackend<'a>, Shift>,
    title: &str,
    y_desc: &str,
    series: &[(String, Vec<Option<f64>>)],
    target: Option<f64>,
) -> DrawResult<'a> {
    root.fill(&WHITE)?;
    let h = series
        .iter()
        .map(|(_, v)| v.len())
        .max()
        .unwrap_or(1)
        .max(1);
    let y_max = series
        .iter()
        .flat_map(|(_, v)| v.iter().flatten().copied())
        .chain(target)
        .fold(0.0_f64, f64::max);
    let y_min = series
        .iter()
        .flat_map(|(_, v)| v.iter().flatten().copied())
        .chain(target)
        .fold(f64::INFINITY, f64::min);
    // Coverage: from a little below the lowest value to 1, so that the gap to γ shows.
    let (y_min, y_max) = match target {
        Some(_) if y_min.is_finite() => (((y_min - 0.05) * 20.0).floor().max(0.0) / 20.0, 1.0),
        Some(_) => (0.0, 1.0),
        None => (0.0, (1.1 * y_max).max(1e-3)),
    };
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.5..(h as f64 + 0.5), y_min..y_max)?;
    chart
        .configure_mesh()
        .max_light_lines(0)
        .x_desc("horizon step i")
        .y_desc(y_desc)
        .x_labels(h.min(20))
        .x_label_formatter(&|x| format!("{x:.0}"))
        .draw()?;
    if let Some(g) = target {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.5, g), (h as f64 + 0.5, g)],
                6,
                4,
                BLACK.stroke_width(1),
            ))?
            .label(format!("γ = {g}"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    }
    for (n, (name, values)) in series.iter().enumerate() {
        let points: Vec<(f64, f64)> = values
            .iter()
            .enumerate()
            .filter_map(|(i, v)| v.map(|v| ((i + 1) as f64, v)))
            .collect();
        let c = color(n);
        chart
            .draw_series(LineSeries::new(points.clone(), c.stroke_width(2)))?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(200, 200, 200))
        .draw()?;
    Ok(())
}

fn histogram_svg(data: &BatchPlotData) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        draw_histogram(&root, data).map_err(draw_err("the planner-time histogram"))?;
        root.present()
            .map_err(draw_err("the planner-time histogram"))?;
    }
    Ok(svg)
}

fn draw_histogram<'a>(
    root: &DrawingArea<SVGBackend<'a>, Shift>,
    data: &BatchPlotData,
) -> DrawResult<'a> {
    root.fill(&WHITE)?;
    const BINS: usize = 40;
    let mut all: Vec<f64> = data
        .scenarios
        .values()
        .flat_map(|s| s.plan_ms.iter().copied())
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    all.sort_by(f64::total_cmp);
    // Log-spaced bins from the fastest to the slowest period: planner times have a long tail.
    let lo = all.first().copied().unwrap_or(0.1).max(1e-3) * 0.9;
    let hi = all.last().copied().unwrap_or(1.0).max(lo * 2.0) * 1.1;
    let ratio = (hi / lo).ln() / BINS as f64;
    let edge = |b: usize| lo * (ratio * b as f64).exp();
    let counts: Vec<(String, Vec<usize>)> = data
        .scenarios
        .iter()
        .map(|(name, s)| {
            let mut c = vec![0usize; BINS];
            for &v in s.plan_ms.iter().filter(|v| v.is_finite() && **v > 0.0) {
                c[(((v / lo).ln() / ratio) as usize).min(BINS - 1)] += 1;
            }
            (name.clone(), c)
        })
        .collect();
    let y_max = counts
        .iter()
        .flat_map(|(_, c)| c.iter().copied())
        .max()
        .unwrap_or(1)
        .max(1) as f64
        * 1.1;
    let median = all.get(all.len() / 2).copied().unwrap_or(0.0);
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!(
                "planner time per period ({} periods, median {median:.2} ms, max {:.1} ms)",
                all.len(),
                all.last().copied().unwrap_or(0.0)
            ),
            ("sans-serif", 16),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d((lo..hi).log_scale(), 0.0..y_max)?;
    chart
        .configure_mesh()
        .max_light_lines(0)
        .x_desc("planner time [ms] (log scale)")
        .y_desc("periods")
        .y_label_formatter(&|y| format!("{y:.0}"))
        .draw()?;
    for (n, (name, c)) in counts.iter().enumerate() {
        let col = color(n);
        chart
            .draw_series(
                c.iter()
                    .enumerate()
                    .filter(|&(_, &v)| v > 0)
                    .map(|(b, &v)| {
                        Rectangle::new(
                            [(edge(b), v as f64), (edge(b + 1), 0.0)],
                            col.mix(0.45).filled(),
                        )
                    }),
            )?
            .label(name.as_str())
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 20, y + 5)], col.mix(0.45).filled())
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(200, 200, 200))
        .draw()?;
    Ok(())
}
