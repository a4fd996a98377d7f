//! Rendering of an extended gait graph in the style of paper Fig. 2: one row per leg, dark blue
//! support, light blue swing, the foot's forward velocity as a yellow line around a white dashed
//! zero line, time along the horizontal axis.

use hylo_locomotion::footstep::{GaitGraph, LegPhase};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Colours and size of the rendering.
#[derive(Clone, Debug, PartialEq)]
pub struct GaitGraphStyle {
    /// Image width (px).
    pub width: u32,
    /// Height of one leg's row (px).
    pub row_height: u32,
    /// Support phase (Fig. 2: dark blue).
    pub support: RGBColor,
    /// Swing phase (light blue).
    pub swing: RGBColor,
    /// Support on an obstacle's top (a lighter dark blue).
    pub support_on_obstacle: RGBColor,
    /// Forward velocity (yellow).
    pub velocity: RGBColor,
    /// Zero-velocity line (white, dashed).
    pub zero: RGBColor,
    /// Title above the graph.
    pub title: String,
}

impl Default for GaitGraphStyle {
    fn default() -> Self {
        Self {
            width: 1200,
            row_height: 90,
            support: RGBColor(0x1f, 0x3a, 0x93),
            swing: RGBColor(0x9e, 0xc9, 0xf0),
            support_on_obstacle: RGBColor(0x3e, 0x64, 0xc8),
            velocity: RGBColor(0xff, 0xd2, 0x1f),
            zero: WHITE,
            title: String::new(),
        }
    }
}

/// A rendering failure.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The file extension is neither `.svg` nor `.png`.
    #[error("output `{0}` must end in .svg or .png")]
    Format(String),
    /// Nothing recorded.
    #[error("the gait graph is empty")]
    Empty,
    /// The drawing backend failed.
    #[error("drawing failed: {0}")]
    Backend(String),
}

/// Renders `graph` to `path` (`.svg` or `.png`). Text needs a system font; without one the graph
/// is drawn without labels.
///
/// # Errors
/// [`PlotError`].
pub fn render_gait_graph(
    graph: &GaitGraph,
    path: &Path,
    style: &GaitGraphStyle,
) -> Result<(), PlotError> {
    if graph.samples().is_empty() {
        return Err(PlotError::Empty);
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    let rows = graph.leg_names().len() as u32;
    let size = (style.width, 70 + 50 + rows * style.row_height);
    let draw = |labels: bool| -> Result<(), PlotError> {
        match ext.as_deref() {
            Some("svg") => {
                let root = SVGBackend::new(path, size).into_drawing_area();
                draw_graph(&root, graph, style, labels)?;
                root.present()
                    .map_err(|e| PlotError::Backend(e.to_string()))
            }
            Some("png") => {
                let root = BitMapBackend::new(path, size).into_drawing_area();
                draw_graph(&root, graph, style, labels)?;
                root.present()
                    .map_err(|e| PlotError::Backend(e.to_string()))
            }
            _ => Err(PlotError::Format(path.display().to_string())),
        }
    };
    match draw(true) {
        Err(PlotError::Backend(_)) => draw(false),
        r => r,
    }
}

fn draw_graph<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    graph: &GaitGraph,
    style: &GaitGraphStyle,
    labels: bool,
) -> Result<(), PlotError> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::Backend(e.to_string());
    root.fill(&WHITE).map_err(err)?;
    let (t0, t1) = graph.span();
    let t1 = if t1 > t0 { t1 } else { t0 + 1.0 };
    let n = graph.leg_names().len();
    let vmax = graph.max_speed().max(1e-3);
    let mut builder = ChartBuilder::on(root);
    builder
        .margin(15)
        .x_label_area_size(if labels { 45 } else { 5 })
        .y_label_area_size(if labels { 60 } else { 5 });
    if labels && !style.title.is_empty() {
        builder.caption(&style.title, ("sans-serif", 22));
    }
    let mut chart = builder
        .build_cartesian_2d(t0..t1, 0.0..n as f64)
        .map_err(err)?;
    let names = graph.leg_names().to_vec();
    if labels {
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("time (s)")
            .y_labels(n * 2 + 1)
            .y_label_formatter(&|y: &f64| {
                // Row centres carry the leg names, top row first.
                let r = y - y.floor();
                let row = n as isize - 1 - y.floor() as isize;
                if (r - 0.5).abs() < 1e-6 && row >= 0 && (row as usize) < n {
                    names[row as usize].clone()
                } else {
                    String::new()
                }
            })
            .draw()
            .map_err(err)?;
    }
    for leg in 0..n {
        let base = (n - 1 - leg) as f64;
        // Phases.
        for iv in graph.intervals(leg) {
            let colour = match (iv.phase, iv.on_obstacle) {
                (LegPhase::Swing, _) => style.swing,
                (LegPhase::Support, true) => style.support_on_obstacle,
                (LegPhase::Support, false) => style.support,
            };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [
                        (iv.start, base + 0.04),
                        (iv.end.max(iv.start + 1e-3), base + 0.96),
                    ],
                    colour.filled(),
                )))
                .map_err(err)?;
        }
        // Dashed zero line.
        let mid = base + 0.5;
        let dash = (t1 - t0) / 150.0;
        let mut t = t0;
        while t < t1 {
            let e = (t + 0.5 * dash).min(t1);
            chart
                .draw_series(LineSeries::new(
                    [(t, mid), (e, mid)],
                    style.zero.stroke_width(1),
                ))
                .map_err(err)?;
            t += dash;
        }
        // Forward velocity, scaled to ±0.42 of the row.
        let pts = graph
            .samples()
            .iter()
            .map(|s| (s.time, mid + 0.42 * s.forward_velocity[leg] / vmax));
        chart
            .draw_series(LineSeries::new(pts, style.velocity.stroke_width(2)))
            .map_err(err)?;
    }
    if labels {
        let note = format!("velocity scale: ±{vmax:.2} m/s per half row");
        root.draw(&Text::new(note, (20, 8), ("sans-serif", 14)))
            .map_err(err)?;
    }
    Ok(())
}
