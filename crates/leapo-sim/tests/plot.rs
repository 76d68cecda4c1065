//! Pictures: the scenario SVG parses and holds the expected elements; batch plots are
//! written.

use leapo_sim::plot::{BatchPlotData, ScenarioPlotOptions, scenario_svg, write_batch_plots};

use crate::mcap_log::short_run;

fn count(doc: &roxmltree::Document, tag: &str) -> usize {
    doc.descendants().filter(|n| n.has_tag_name(tag)).count()
}

#[test]
fn the_scenario_picture_is_svg_with_paths_footprints_and_boxes() {
    let (record, config) = short_run();
    let k = record
        .steps
        .iter()
        .position(|s| s.obstacles[0].tracked && s.plan.is_some())
        .unwrap();
    let options = ScenarioPlotOptions {
        shape: config.settings.planner.shape,
        footprint_every: 5,
        highlight_steps: Some(vec![k]),
        ..ScenarioPlotOptions::default()
    };
    let svg = scenario_svg(&record, &options).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    assert!(doc.root_element().has_tag_name("svg"));
    let footprints = record.steps.len().div_ceil(5);
    // Polylines: robot path, obstacle path, footprint outlines, the predicted centres and
    // the plan (the dashed reference adds more).
    assert!(
        count(&doc, "polyline") >= 2 + footprints + 2,
        "{}",
        count(&doc, "polyline")
    );
    // Polygons: footprints, the highlighted robot and the obstacle's disc.
    assert!(count(&doc, "polygon") >= footprints + 2);
    // Rectangles: the H predicted boxes, filled and outlined (plus background and legend).
    assert!(count(&doc, "rect") >= 2 * record.horizon);
    assert!(count(&doc, "text") > 0);
    assert!(svg.len() < 200_000, "{} bytes", svg.len());
}

#[test]
fn chosen_steps_are_planned_steps() {
    let (record, config) = short_run();
    let svg = scenario_svg(
        &record,
        &ScenarioPlotOptions {
            shape: config.settings.planner.shape,
            ..ScenarioPlotOptions::default()
        },
    )
    .unwrap();
    roxmltree::Document::parse(&svg).unwrap();
}

#[test]
fn batch_plots_are_written() {
    let (record, _) = short_run();
    let mut data = BatchPlotData::new(&record.predictor, 0.95);
    data.add_run(&record);
    let s = &data.scenarios["circle"];
    assert_eq!(s.count.len(), record.horizon);
    assert!(s.count[0] > 0 && s.count[0] >= s.count[record.horizon - 1]);
    assert!(s.rmse()[0].unwrap() >= 0.0);
    let c = s.coverage()[0].unwrap();
    assert!((0.0..=1.0).contains(&c));
    assert_eq!(s.plan_ms.len(), record.steps.len() - 1);
    let dir = std::env::temp_dir().join(format!("leapo-plot-test-{}", std::process::id()));
    let written = write_batch_plots(&dir, &data).unwrap();
    assert_eq!(written.len(), 3);
    for path in &written {
        let text = std::fs::read_to_string(path).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        assert!(count(&doc, "polyline") + count(&doc, "rect") > 0);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
