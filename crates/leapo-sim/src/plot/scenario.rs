//! The picture of one run: reference, robot and obstacle paths, robot footprints every few
//! steps, and at a few chosen steps the predicted γ-boxes, the obstacles' true discs, the
//! robot and its plan (the paper's Fig. 2-4).

use std::path::Path;

use leapo_core::robot::{RobotShape, RobotState};
use nalgebra::Vector2;
use plotters::{coord::Shift, prelude::*};

use super::error::{PlotError, draw_err, write_svg};
use crate::closed_loop::{RunRecord, StepRecord};

/// What the scenario picture shows.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioPlotOptions {
    /// The robot rectangle the run used.
    pub shape: RobotShape,
    /// A robot footprint every this many steps (default 5; 0: none).
    pub footprint_every: usize,
    /// Steps at which to draw the predictions, discs and plan; `None` (the default) chooses
    /// them: the closest approach to an obstacle and 10 steps before and after it, among
    /// planned steps (or three evenly spaced steps when no obstacle is ever in range).
    pub highlight_steps: Option<Vec<usize>>,
    /// Picture width \[px\] (default 1200); the height follows from the scene's aspect ratio.
    pub width: u32,
}

impl Default for ScenarioPlotOptions {
    fn default() -> Self {
        Self {
            shape: RobotShape::default(),
            footprint_every: 5,
            highlight_steps: None,
            width: 1200,
        }
    }
}

const ROBOT: RGBColor = RGBColor(31, 119, 180);
const OBSTACLE: RGBColor = RGBColor(214, 39, 40);
const PREDICTION: RGBColor = RGBColor(255, 127, 14);
const PLAN: RGBColor = RGBColor(44, 160, 44);
const REFERENCE: RGBColor = RGBColor(120, 120, 120);

/// The steps at which the picture draws predictions and plans.
pub fn chosen_steps(record: &RunRecord) -> Vec<usize> {
    let planned: Vec<&StepRecord> = record.steps.iter().filter(|s| s.plan.is_some()).collect();
    let closest = planned
        .iter()
        .filter(|s| s.obstacles.iter().any(|o| o.tracked))
        .min_by(|a, b| min_clearance(a).total_cmp(&min_clearance(b)));
    match closest {
        Some(c) => {
            let tracked = |k: usize| {
                record
                    .steps
                    .get(k)
                    .is_some_and(|s| s.plan.is_some() && s.obstacles.iter().any(|o| o.tracked))
            };
            let mut steps = vec![c.step];
            if let Some(k) = c.step.checked_sub(10).filter(|&k| tracked(k)) {
                steps.insert(0, k);
            }
            if tracked(c.step + 10) {
                steps.push(c.step + 10);
            }
            steps
        }
        None if planned.is_empty() => Vec::new(),
        None => (1..=3)
            .map(|q| planned[q * (planned.len() - 1) / 4].step)
            .collect(),
    }
}

fn min_clearance(s: &StepRecord) -> f64 {
    s.obstacles
        .iter()
        .map(|o| o.clearance)
        .fold(f64::INFINITY, f64::min)
}

/// The robot's outline: a rectangle's corners, a disc's circle.
fn outline(shape: &RobotShape, s: &RobotState) -> Vec<(f64, f64)> {
    shape.outline(s).iter().map(|c| (c.x, c.y)).collect()
}

fn disc(centre: &Vector2<f64>, r: f64) -> Vec<(f64, f64)> {
    (0..24)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / 24.0;
            (centre.x + r * a.cos(), centre.y + r * a.sin())
        })
        .collect()
}

fn closed(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if let Some(&first) = points.first() {
        points.push(first);
    }
    points
}

/// The picture's extent: the robot's and reference's paths, the obstacles while within
/// twice the detection-relevant area around the robot's path, and the highlighted boxes.
fn bounds(record: &RunRecord, shape: &RobotShape, highlights: &[usize]) -> (f64, f64, f64, f64) {
    let mut b = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    let mut add = |x: f64, y: f64| {
        if x.is_finite() && y.is_finite() {
            b = (b.0.min(x), b.1.max(x), b.2.min(y), b.3.max(y));
        }
    };
    for s in &record.steps {
        for (x, y) in outline(shape, &s.state) {
            add(x, y);
        }
        add(s.reference.x, s.reference.y);
        for o in &s.obstacles {
            add(o.truth.x - o.radius, o.truth.y - o.radius);
            add(o.truth.x + o.radius, o.truth.y + o.radius);
        }
    }
    for &k in highlights {
        let Some(s) = record.steps.get(k) else {
            continue;
        };
        for o in &s.obstacles {
            let Some(p) = &o.prediction else { continue };
            for (m, d) in p.mean().iter().zip(p.half_widths()) {
                add(m.x - d.x - o.radius, m.y - d.y - o.radius);
                add(m.x + d.x + o.radius, m.y + d.y + o.radius);
            }
        }
    }
    if !b.0.is_finite() {
        return (-1.0, 1.0, -1.0, 1.0);
    }
    let pad = 2.0;
    (b.0 - pad, b.1 + pad, b.2 - pad, b.3 + pad)
}

/// Draws the scenario picture of `record` as SVG text.
///
/// # Errors
/// [`PlotError::Draw`] when the backend fails.
pub fn scenario_svg(
    record: &RunRecord,
    options: &ScenarioPlotOptions,
) -> Result<String, PlotError> {
    let highlights = options
        .highlight_steps
        .clone()
        .unwrap_or_else(|| chosen_steps(record));
    let (x0, x1, y0, y1) = bounds(record, &options.shape, &highlights);
    let (left, bottom, top, right) = (55u32, 45u32, 40u32, 15u32);
    let width = options.width.max(300);
    let plot_w = f64::from(width - left - right);
    let plot_h = (plot_w * (y1 - y0) / (x1 - x0)).clamp(150.0, 3000.0);
    let height = plot_h as u32 + top + bottom;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw(
            &root,
            record,
            options,
            &highlights,
            (x0, x1, y0, y1),
            (left, bottom, top),
        )
        .map_err(draw_err("the scenario picture"))?;
        root.present().map_err(draw_err("the scenario picture"))?;
    }
    Ok(svg)
}

/// Draws the scenario picture of `record` into the SVG file `path`, creating its folder.
///
/// # Errors
/// [`PlotError::Draw`] when drawing fails, [`PlotError::Io`] when the file cannot be written.
pub fn write_scenario_svg(
    path: &Path,
    record: &RunRecord,
    options: &ScenarioPlotOptions,
) -> Result<(), PlotError> {
    write_svg(path, &scenario_svg(record, options)?)
}

type DrawResult<'a> =
    Result<(), DrawingAreaErrorKind<<SVGBackend<'a> as DrawingBackend>::ErrorType>>;

fn draw<'a>(
    root: &DrawingArea<SVGBackend<'a>, Shift>,
    record: &RunRecord,
    options: &ScenarioPlotOptions,
    highlights: &[usize],
    (x0, x1, y0, y1): (f64, f64, f64, f64),
    (left, bottom, top): (u32, u32, u32),
) -> DrawResult<'a> {
    root.fill(&WHITE)?;
    let shape = &options.shape;
    let times: Vec<String> = highlights
        .iter()
        .filter_map(|&k| record.steps.get(k))
        .map(|s| format!("{:.1}", s.time))
        .collect();
    let caption = format!(
        "{} (seed {}, {} predictor): predictions and plan at t = {} s",
        record.scenario,
        record.seed,
        record.predictor,
        times.join(", ")
    );
    let mut chart = ChartBuilder::on(root)
        .caption(caption, ("sans-serif", 18))
        .margin_right(15)
        .margin_top(top.saturating_sub(30))
        .x_label_area_size(bottom)
        .y_label_area_size(left)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .max_light_lines(0)
        .bold_line_style(RGBColor(235, 235, 235))
        .x_desc("x [m]")
        .y_desc("y [m]")
        .draw()?;

    let steps = &record.steps;
    let reference: Vec<(f64, f64)> = steps
        .iter()
        .map(|s| (s.reference.x, s.reference.y))
        .collect();
    chart
        .draw_series(DashedLineSeries::new(
            reference,
            8,
            5,
            REFERENCE.stroke_width(2),
        ))?
        .label("reference")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], REFERENCE.stroke_width(2)));

    let n_obstacles = steps.first().map_or(0, |s| s.obstacles.len());
    for j in 0..n_obstacles {
        let path: Vec<(f64, f64)> = steps
            .iter()
            .filter_map(|s| s.obstacles.get(j))
            .map(|o| (o.truth.x, o.truth.y))
            .collect();
        let series = chart.draw_series(std::iter::once(PathElement::new(
            path,
            OBSTACLE.mix(0.7).stroke_width(2),
        )))?;
        if j == 0 {
            series.label("obstacle paths").legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], OBSTACLE.stroke_width(2))
            });
        }
    }

    if options.footprint_every > 0 {
        chart
            .draw_series(
                steps
                    .iter()
                    .step_by(options.footprint_every)
                    .map(|s| Polygon::new(outline(shape, &s.state), ROBOT.mix(0.12).filled())),
            )?
            .label("robot footprint")
            .legend(|(x, y)| {
                Rectangle::new([(x, y - 5), (x + 20, y + 5)], ROBOT.mix(0.3).filled())
            });
        chart.draw_series(
            steps
                .iter()
                .step_by(options.footprint_every)
                .map(|s| PathElement::new(closed(outline(shape, &s.state)), ROBOT.mix(0.6))),
        )?;
    }
    let path: Vec<(f64, f64)> = steps.iter().map(|s| (s.state.x, s.state.y)).collect();
    chart
        .draw_series(std::iter::once(PathElement::new(
            path,
            ROBOT.stroke_width(2),
        )))?
        .label("robot path")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], ROBOT.stroke_width(2)));

    // Each legend entry once, from the first series that has it.
    let (mut boxes_labelled, mut discs_labelled, mut plan_labelled) = (false, false, false);
    for &k in highlights {
        let Some(s) = steps.get(k) else { continue };
        let h = record.horizon.max(1) as f64;
        for o in &s.obstacles {
            let Some(p) = &o.prediction else { continue };
            let boxes = p
                .mean()
                .iter()
                .zip(p.half_widths())
                .enumerate()
                .map(|(i, (m, d))| {
                    let (wx, wy) = (d.x + o.radius, d.y + o.radius);
                    let fade = 1.0 - i as f64 / h;
                    Rectangle::new(
                        [(m.x - wx, m.y + wy), (m.x + wx, m.y - wy)],
                        PREDICTION.mix(0.05 + 0.15 * fade).filled(),
                    )
                });
            let series = chart.draw_series(boxes)?;
            if !std::mem::replace(&mut boxes_labelled, true) {
                series.label("predicted γ-boxes + radius").legend(|(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 20, y + 5)], PREDICTION.mix(0.4).filled())
                });
            }
            chart.draw_series(p.mean().iter().zip(p.half_widths()).map(|(m, d)| {
                let (wx, wy) = (d.x + o.radius, d.y + o.radius);
                Rectangle::new(
                    [(m.x - wx, m.y + wy), (m.x + wx, m.y - wy)],
                    PREDICTION.mix(0.5),
                )
            }))?;
            let centres: Vec<(f64, f64)> = std::iter::once(&o.truth)
                .chain(p.mean())
                .map(|m| (m.x, m.y))
                .collect();
            chart.draw_series(std::iter::once(PathElement::new(
                centres,
                PREDICTION.stroke_width(2),
            )))?;
        }
        let discs = chart.draw_series(
            s.obstacles
                .iter()
                .map(|o| Polygon::new(disc(&o.truth, o.radius), OBSTACLE.mix(0.55).filled())),
        )?;
        if !s.obstacles.is_empty() && !std::mem::replace(&mut discs_labelled, true) {
            discs.label("obstacle").legend(|(x, y)| {
                Rectangle::new([(x, y - 5), (x + 20, y + 5)], OBSTACLE.mix(0.55).filled())
            });
        }
        chart.draw_series(std::iter::once(Polygon::new(
            outline(shape, &s.state),
            ROBOT.mix(0.5).filled(),
        )))?;
        if let Some(plan) = &s.plan {
            let states: Vec<(f64, f64)> = std::iter::once(&s.state)
                .chain(&plan.states)
                .map(|p| (p.x, p.y))
                .collect();
            let series = chart.draw_series(std::iter::once(PathElement::new(
                states,
                PLAN.stroke_width(3),
            )))?;
            if !std::mem::replace(&mut plan_labelled, true) {
                series.label("plan").legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], PLAN.stroke_width(3))
                });
            }
            chart.draw_series(
                plan.states
                    .iter()
                    .map(|p| Circle::new((p.x, p.y), 2, PLAN.filled())),
            )?;
        }
        chart.draw_series(std::iter::once(Text::new(
            format!("t = {:.1} s", s.time),
            (s.state.x - 2.0, s.state.y + options.shape.half_length + 0.8),
            ("sans-serif", 13),
        )))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(200, 200, 200))
        .label_font(("sans-serif", 13))
        .draw()?;
    Ok(())
}
