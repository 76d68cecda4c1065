//! The picture of one crowd episode: every person's walk during it (red while tracked, grey
//! otherwise), the robot's path with its footprint every second, the plan every second, start
//! and goal.

use std::path::Path;

use leapo_core::robot::RobotShape;
use plotters::prelude::*;

use super::error::{PlotError, draw_err, write_svg};
use crate::crowd::EpisodeRecord;

const TRACKED: RGBColor = RGBColor(200, 40, 40);
const UNTRACKED: RGBColor = RGBColor(170, 170, 170);
const ROBOT: RGBColor = RGBColor(30, 90, 200);
const PLAN: RGBColor = RGBColor(30, 150, 60);

/// Draws `record` (robot `shape`, people of `radius`) as SVG text titled `title`.
///
/// # Errors
/// [`PlotError::Draw`] when the backend fails.
pub fn crowd_svg(
    record: &EpisodeRecord,
    shape: &RobotShape,
    radius: f64,
    title: &str,
) -> Result<String, PlotError> {
    let mut lo = (f64::INFINITY, f64::INFINITY);
    let mut hi = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    let mut add = |x: f64, y: f64| {
        lo = (lo.0.min(x), lo.1.min(y));
        hi = (hi.0.max(x), hi.1.max(y));
    };
    for s in &record.steps {
        add(s.state.x, s.state.y);
        for (_, p, _) in &s.people {
            add(p.x, p.y);
        }
    }
    let task = &record.metrics.task;
    for p in [task.start, task.goal] {
        add(p[0], p[1]);
    }
    let (x0, x1, y0, y1) = (lo.0 - 1.0, hi.0 + 1.0, lo.1 - 1.0, hi.1 + 1.0);
    let width = 900u32;
    let height = ((f64::from(width - 70) * (y1 - y0) / (x1 - x0)).clamp(200.0, 2000.0)) as u32 + 85;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        let what = "the crowd picture";
        root.fill(&WHITE).map_err(draw_err(what))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(draw_err(what))?;
        chart
            .configure_mesh()
            .max_light_lines(0)
            .x_desc("x [m]")
            .y_desc("y [m]")
            .draw()
            .map_err(draw_err(what))?;
        // Each person's walk, one segment per period, coloured by whether it was tracked.
        let segments = record.steps.windows(2).flat_map(|w| {
            w[1].people.iter().filter_map(move |&(j, p, tracked)| {
                let (_, q, _) = w[0].people.iter().find(|(k, _, _)| *k == j)?;
                let colour = if tracked { TRACKED } else { UNTRACKED };
                Some(PathElement::new(
                    vec![(q.x, q.y), (p.x, p.y)],
                    colour.stroke_width(1),
                ))
            })
        });
        chart.draw_series(segments).map_err(draw_err(what))?;
        let every_second = (1.0 / (record.steps.get(1).map_or(1.0, |s| s.time)))
            .round()
            .max(1.0) as usize;
        for s in record.steps.iter().step_by(every_second) {
            let outline: Vec<(f64, f64)> =
                shape.outline(&s.state).iter().map(|c| (c.x, c.y)).collect();
            chart
                .draw_series(std::iter::once(Polygon::new(outline, ROBOT.mix(0.3))))
                .map_err(draw_err(what))?;
            let plan: Vec<(f64, f64)> = s
                .plan
                .iter()
                .flat_map(|p| &p.states)
                .map(|p| (p.x, p.y))
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(
                    plan,
                    PLAN.stroke_width(2),
                )))
                .map_err(draw_err(what))?;
            for &(_, p, tracked) in &s.people {
                let colour = if tracked { TRACKED } else { UNTRACKED };
                let disc: Vec<(f64, f64)> = (0..16)
                    .map(|i| {
                        let a = f64::from(i) * std::f64::consts::TAU / 16.0;
                        (p.x + radius * a.cos(), p.y + radius * a.sin())
                    })
                    .collect();
                chart
                    .draw_series(std::iter::once(Polygon::new(disc, colour.mix(0.15))))
                    .map_err(draw_err(what))?;
            }
        }
        let path: Vec<(f64, f64)> = record
            .steps
            .iter()
            .map(|s| (s.state.x, s.state.y))
            .collect();
        chart
            .draw_series(std::iter::once(PathElement::new(
                path,
                ROBOT.stroke_width(2),
            )))
            .map_err(draw_err(what))?;
        chart
            .draw_series(
                [task.start, task.goal].map(|p| Circle::new((p[0], p[1]), 5, BLACK.filled())),
            )
            .map_err(draw_err(what))?;
        root.present().map_err(draw_err(what))?;
    }
    Ok(svg)
}

/// Draws `record` into the SVG file `path`, creating its folder.
///
/// # Errors
/// As [`crowd_svg`], and [`PlotError::Io`] when the file cannot be written.
pub fn write_crowd_svg(
    path: &Path,
    record: &EpisodeRecord,
    shape: &RobotShape,
    radius: f64,
    title: &str,
) -> Result<(), PlotError> {
    write_svg(path, &crowd_svg(record, shape, radius, title)?)
}
