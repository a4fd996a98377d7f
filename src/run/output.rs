//! What a run writes: `trace.csv`, `summary.json`, the CoM and hub plots (x, y, z against time;
//! planned, IK and measured, as paper Figs. 6, 8, 10) and the extended gait graph (Fig. 2), as PNG
//! and SVG.

use super::{CheckOutcome, Figures, ScenarioResult};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// `summary.json`.
#[derive(Serialize)]
pub struct Summary<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// Its description.
    pub description: &'a str,
    /// The file it came from.
    pub origin: &'a str,
    /// Whether every check holds.
    pub passed: bool,
    /// The checks.
    pub checks: &'a [CheckOutcome],
    /// The figures.
    pub figures: &'a Figures,
    /// Leg names, leg order (for the per-leg figures).
    pub legs: &'a [String],
    /// Files written, relative to the scenario's folder.
    pub files: Vec<String>,
    /// The 3D replay's capture, when the run took one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub replay: Option<ReplaySummary>,
}

/// What `summary.json` says of a run's replay capture.
#[derive(Debug, Serialize)]
pub struct ReplaySummary {
    /// 3D frames captured.
    pub frames: usize,
    /// Control ticks between two frames.
    pub every: usize,
    /// The root link (the pelvis), whose pose in the replay is the trace's base position.
    pub root_link: String,
}

/// Writes everything of `result` into `dir` (created), the plots only with `plots`. Returns the
/// files written.
///
/// # Errors
/// The first I/O or drawing error, as text.
pub fn write_all(result: &ScenarioResult, dir: &Path, plots: bool) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut files = Vec::new();
    let csv = dir.join("trace.csv");
    std::fs::write(&csv, trace_csv(result)).map_err(|e| format!("{}: {e}", csv.display()))?;
    files.push(csv);
    #[cfg(feature = "plots")]
    if plots {
        files.extend(plots::write(result, dir)?);
    }
    #[cfg(not(feature = "plots"))]
    let _ = plots;
    #[cfg(feature = "rerun")]
    if result.replay.is_some() {
        let rrd = dir.join("replay.rrd");
        crate::replay::write(result, &rrd).map_err(|e| e.to_string())?;
        files.push(rrd);
    }
    let summary_path = dir.join("summary.json");
    let mut names: Vec<String> = files
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    names.push("summary.json".into());
    let summary = Summary {
        scenario: &result.scenario.name,
        description: &result.scenario.description,
        origin: &result.scenario.origin,
        passed: result.passed(),
        checks: &result.checks,
        figures: &result.figures,
        legs: &result.legs,
        files: names,
        replay: result.replay.as_ref().map(|r| ReplaySummary {
            frames: r.frames.len(),
            every: r.every(),
            root_link: r.scene.root_name.clone(),
        }),
    };
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    std::fs::write(&summary_path, json).map_err(|e| format!("{}: {e}", summary_path.display()))?;
    files.push(summary_path);
    Ok(files)
}

/// The trace as CSV: one row per control tick.
pub fn trace_csv(result: &ScenarioResult) -> String {
    let mut s = String::from("time");
    for c in ["planned", "ik", "measured"] {
        for a in ["x", "y", "z"] {
            let _ = write!(s, ",com_{c}_{a}");
        }
    }
    for leg in &result.legs {
        for c in ["planned", "ik", "measured"] {
            for a in ["x", "y", "z"] {
                let _ = write!(s, ",hub_{leg}_{c}_{a}");
            }
        }
        let _ = write!(
            s,
            ",support_{leg},slip_long_{leg},slip_lat_{leg},force_{leg}"
        );
    }
    s.push_str(",roll,pitch,base_height,est_err_x,est_err_y,est_err_z,fault,balance_speed");
    s.push_str(",base_x,base_y,base_z\n");
    for r in &result.samples {
        let _ = write!(s, "{:.4}", r.time);
        for v in &r.com {
            let _ = write!(s, ",{:.5},{:.5},{:.5}", v.x, v.y, v.z);
        }
        for (i, h) in r.hubs.iter().enumerate() {
            for v in h {
                let _ = write!(s, ",{:.5},{:.5},{:.5}", v.x, v.y, v.z);
            }
            let [l, a] = r.slip[i];
            let _ = write!(
                s,
                ",{},{l:.4},{a:.4},{:.1}",
                u8::from(r.support[i]),
                r.normal_force[i]
            );
        }
        let e = r.estimator_error;
        let _ = write!(
            s,
            ",{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{},{:.4}",
            r.roll_pitch[0],
            r.roll_pitch[1],
            r.base_height,
            e.x,
            e.y,
            e.z,
            u8::from(r.fault),
            r.balance_speed
        );
        let b = r.base;
        let _ = writeln!(s, ",{:.5},{:.5},{:.5}", b.x, b.y, b.z);
    }
    s
}

#[cfg(feature = "plots")]
mod plots {
    use super::ScenarioResult;
    use nalgebra::Vector3;
    use plotters::coord::Shift;
    use plotters::prelude::*;
    use std::path::{Path, PathBuf};

    const PLANNED: RGBColor = RGBColor(0x1f, 0x3a, 0x93);
    const IK: RGBColor = RGBColor(0xe0, 0x7b, 0x00);
    const MEASURED: RGBColor = RGBColor(0x2c, 0xa0, 0x2c);

    pub fn write(result: &ScenarioResult, dir: &Path) -> Result<Vec<PathBuf>, String> {
        let mut files = Vec::new();
        let name = &result.scenario.name;
        let times: Vec<f64> = result.samples.iter().map(|s| s.time).collect();
        let com: Vec<[Vector3<f64>; 3]> = result.samples.iter().map(|s| s.com).collect();
        for ext in ["png", "svg"] {
            let p = dir.join(format!("com.{ext}"));
            figure(&p, &format!("{name}: CoM"), &times, &com)?;
            files.push(p);
            for (i, leg) in result.legs.iter().enumerate() {
                let hubs: Vec<[Vector3<f64>; 3]> =
                    result.samples.iter().map(|s| s.hubs[i]).collect();
                let p = dir.join(format!("hub_{leg}.{ext}"));
                figure(&p, &format!("{name}: wheel hub {leg}"), &times, &hubs)?;
                files.push(p);
            }
            let p = dir.join(format!("gait_graph.{ext}"));
            let style = crate::plot::GaitGraphStyle {
                title: format!("{name}: extended gait graph"),
                ..Default::default()
            };
            crate::plot::render_gait_graph(&result.gait_graph, &p, &style)
                .map_err(|e| format!("{}: {e}", p.display()))?;
            files.push(p);
        }
        Ok(files)
    }

    /// Three panels (x, y, z against time), each with the planned, IK and measured curves.
    fn figure(
        path: &Path,
        title: &str,
        t: &[f64],
        curves: &[[Vector3<f64>; 3]],
    ) -> Result<(), String> {
        let size = (1000, 900);
        let draw = |labels: bool| -> Result<(), String> {
            if path.extension().is_some_and(|e| e == "svg") {
                let root = SVGBackend::new(path, size).into_drawing_area();
                panels(&root, title, t, curves, labels)?;
                root.present().map_err(|e| e.to_string())
            } else {
                let root = BitMapBackend::new(path, size).into_drawing_area();
                panels(&root, title, t, curves, labels)?;
                root.present().map_err(|e| e.to_string())
            }
        };
        // Without usable fonts (a bare machine), draw the curves without text.
        draw(true)
            .or_else(|_| draw(false))
            .map_err(|e| format!("{}: {e}", path.display()))
    }

    fn panels<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        title: &str,
        t: &[f64],
        curves: &[[Vector3<f64>; 3]],
        labels: bool,
    ) -> Result<(), String> {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(err)?;
        let area = if labels {
            root.titled(title, ("sans-serif", 24)).map_err(err)?
        } else {
            root.clone()
        };
        let rows = area.split_evenly((3, 1));
        let (t0, t1) = (
            t.first().copied().unwrap_or(0.0),
            t.last().copied().unwrap_or(1.0).max(1e-3),
        );
        for (axis, row) in rows.iter().enumerate() {
            let vals = curves
                .iter()
                .flat_map(|c| c.iter().map(move |v| v[axis]))
                .filter(|v| v.is_finite());
            let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
            let pad = ((hi - lo) * 0.08).max(0.005);
            let mut builder = ChartBuilder::on(row);
            builder.margin(8);
            if labels {
                builder.x_label_area_size(30).y_label_area_size(60);
            }
            let mut chart = builder
                .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
                .map_err(err)?;
            let axis_name = ["x (m)", "y (m)", "z (m)"][axis];
            if labels {
                chart
                    .configure_mesh()
                    .x_desc("time (s)")
                    .y_desc(axis_name)
                    .light_line_style(WHITE.mix(0.0))
                    .draw()
                    .map_err(err)?;
            }
            for (k, (color, name)) in [(PLANNED, "planned"), (IK, "IK"), (MEASURED, "measured")]
                .into_iter()
                .enumerate()
            {
                let series = LineSeries::new(
                    t.iter()
                        .zip(curves)
                        .filter(|(_, c)| c[k][axis].is_finite())
                        .map(|(&ti, c)| (ti, c[k][axis])),
                    ShapeStyle::from(&color).stroke_width(if k == 0 { 3 } else { 2 }),
                );
                let drawn = chart.draw_series(series).map_err(err)?;
                if labels {
                    drawn.label(name).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
                    });
                }
            }
            if labels {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .position(SeriesLabelPosition::UpperLeft)
                    .draw()
                    .map_err(err)?;
            }
        }
        Ok(())
    }
}
