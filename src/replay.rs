//! A 3D replay of a closed-loop run as a Rerun recording (`replay.rrd`, issue 20; feature
//! `rerun`).
//!
//! Entities (simulation time on the `sim_time` timeline; x forward, z up, metres):
//!
//! | entity | what | when |
//! |---|---|---|
//! | `world/ground`, `world/obstacles/<name>` | the floor and the simulated boxes | static |
//! | `world/robot/<link>` | a link's measured pose (MuJoCo's ground truth); its collision primitives below it | every frame |
//! | `world/commanded/<link>` | the same link at the configuration the whole-body IK commanded, a translucent ghost | every frame |
//! | `world/com/{planned,ik,measured}` | the CoM of the MPC's plan, of the IK's configuration, measured (paper Fig. 6) | every frame |
//! | `world/hubs/<leg>/{planned,measured}` | each wheel hub, planned and measured | every frame |
//! | `world/zmp/planned` | the plan's ZMP at the tick (Eq. 11) | every tick with an MPC solution |
//! | `world/zmp/horizon` | the plan's ZMP over the MPC's horizon | every frame with an MPC solution |
//! | `world/zmp/measured` | the measured centre of pressure of the wheels | every tick with a wheel down |
//! | `world/support_polygon` | the support polygon of the tick (Eq. 13) | every tick with a support |
//! | `world/paths/<curve>` | the whole run's CoM, hub and pelvis paths | static |
//! | `plots/contact/<leg>/{planned,measured}` | contact state: the plan's $c_i$, a loaded wheel | every tick |
//! | `plots/gait/<leg>/forward_velocity` | the extended gait graph's foot velocity (Fig. 2) | every tick |
//! | `plots/gait/pattern` | the crossing pattern's index ([`CrossingPattern`]) | every tick |
//! | `plots/base/{roll,pitch,height}`, `plots/tracking/com_error` | the measured pelvis, the CoM's tracking error | every tick |
//!
//! A frame is every [`ReplaySettings::rate`](crate::run::ReplaySettings)-th of a second; the time
//! series have one point per control tick.

use crate::run::{ReplayCapture, ScenarioResult};
use hylo_locomotion::footstep::CrossingPattern;
use hylo_sim::{GeomShape, RobotGeom};
use nalgebra::{Isometry3, Vector3};
use rerun::{
    Boxes3D, Capsules3D, Cylinders3D, Ellipsoids3D, EntityPath, EntityPathPart, FillMode,
    LineStrips3D, Points3D, Quaternion, RecordingStream, Scalars, SeriesLines, TimeColumn,
    Transform3D, ViewCoordinates,
};
use std::path::Path;

/// The timeline every entity is logged on: simulated time.
pub const TIMELINE: &str = "sim_time";

/// The recording could not be written.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {message}")]
pub struct ReplayError {
    /// The recording's file.
    pub path: String,
    /// What went wrong.
    pub message: String,
}

/// Colours, unmultiplied RGBA.
type Rgba = [u8; 4];

const ROBOT: Rgba = [170, 180, 195, 255];
const WHEEL: Rgba = [60, 60, 66, 255];
const GHOST: Rgba = [255, 160, 40, 70];
const OBSTACLE: Rgba = [185, 120, 80, 255];
const GROUND: Rgba = [225, 225, 220, 255];
const PLANNED: Rgba = [30, 110, 220, 255];
const IK: Rgba = [40, 170, 80, 255];
const MEASURED: Rgba = [220, 50, 40, 255];
const SUPPORT: Rgba = [250, 200, 0, 255];

/// Writes the replay of `result` (whose [`ScenarioResult::replay`] holds the capture) to `path`.
///
/// # Errors
/// [`ReplayError`] when the result holds no capture, or the file cannot be written.
pub fn write(result: &ScenarioResult, path: &Path) -> Result<(), ReplayError> {
    let err = |message: String| ReplayError {
        path: path.display().to_string(),
        message,
    };
    let capture = result
        .replay
        .as_ref()
        .ok_or_else(|| err("the run captured no replay (RunOptions::replay)".into()))?;
    let rec = rerun::RecordingStreamBuilder::new("hylo")
        .recording_name(format!("hylo run {}", result.scenario.name))
        .save(path)
        .map_err(|e| err(e.to_string()))?;
    log_all(&rec, result, capture).map_err(|e| err(e.to_string()))?;
    rec.flush_blocking().map_err(|e| err(e.to_string()))?;
    Ok(())
}

type Logged = Result<(), Box<dyn std::error::Error>>;

fn log_all(rec: &RecordingStream, result: &ScenarioResult, capture: &ReplayCapture) -> Logged {
    // Wall-clock time means nothing in a replay: simulated time only.
    rec.set_log_time_enabled(false);
    log_scene(rec, capture)?;
    log_bodies(rec, capture)?;
    log_support(rec, capture)?;
    log_points(rec, result, capture)?;
    log_paths(rec, result, capture)?;
    log_series(rec, result)?;
    Ok(())
}

fn entity(parts: &[&str]) -> EntityPath {
    EntityPath::new(parts.iter().map(|p| EntityPathPart::new(*p)).collect())
}

fn vec3(v: &Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

fn quaternion(iso: &Isometry3<f64>) -> Quaternion {
    let q = iso.rotation.quaternion();
    Quaternion::from_xyzw([q.i as f32, q.j as f32, q.k as f32, q.w as f32])
}

/// The ground, the obstacles and the robot's collision primitives (measured and ghost).
fn log_scene(rec: &RecordingStream, capture: &ReplayCapture) -> Logged {
    let scene = &capture.scene;
    rec.log_static("world", &ViewCoordinates::RIGHT_HAND_Z_UP())?;
    let (lo, hi) = scene_extent(capture);
    let centre = 0.5 * (lo + hi);
    let half = [
        0.5 * (hi.x - lo.x) as f32 + 1.0,
        0.5 * (hi.y - lo.y) as f32 + 1.0,
        0.005,
    ];
    rec.log_static(
        "world/ground",
        &Boxes3D::from_centers_and_half_sizes(
            [[
                centre.x as f32,
                centre.y as f32,
                scene.ground as f32 - 0.005,
            ]],
            [half],
        )
        .with_colors([GROUND])
        .with_fill_mode(FillMode::Solid),
    )?;
    for (name, o) in &scene.obstacles {
        let c = o.world_from_box.translation.vector;
        rec.log_static(
            entity(&["world", "obstacles", name]),
            &Boxes3D::from_centers_and_half_sizes([vec3(&c)], [vec3(&(0.5 * o.size))])
                .with_quaternions([quaternion(&o.world_from_box)])
                .with_colors([OBSTACLE])
                .with_fill_mode(FillMode::Solid),
        )?;
    }
    for g in &scene.geoms {
        let Some((_, link)) = scene.links.iter().find(|(l, _)| *l == g.link) else {
            continue;
        };
        let k = g.name.rsplit('/').next().unwrap_or("0");
        let colour = if g.wheel.is_some() { WHEEL } else { ROBOT };
        log_geom(rec, entity(&["world", "robot", link, k]), g, colour)?;
        log_geom(rec, entity(&["world", "commanded", link, k]), g, GHOST)?;
    }
    Ok(())
}

/// The box around the robot's and the obstacles' whereabouts over the run (for the ground).
fn scene_extent(capture: &ReplayCapture) -> (Vector3<f64>, Vector3<f64>) {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    let mut grow = |p: Vector3<f64>| {
        lo = lo.inf(&p);
        hi = hi.sup(&p);
    };
    for f in &capture.frames {
        if let Some(p) = f.measured.get(capture.scene.root) {
            grow(p.translation.vector);
        }
    }
    for (_, o) in &capture.scene.obstacles {
        grow(o.world_from_box.translation.vector);
    }
    if lo.x > hi.x {
        return (Vector3::zeros(), Vector3::zeros());
    }
    (lo, hi)
}

/// One collision primitive, static, in its link's frame.
fn log_geom(rec: &RecordingStream, path: EntityPath, g: &RobotGeom, colour: Rgba) -> Logged {
    let centre = g.local.translation.vector;
    let q = [quaternion(&g.local)];
    match g.shape {
        GeomShape::Box { half_extents } => rec.log_static(
            path,
            &Boxes3D::from_centers_and_half_sizes([vec3(&centre)], [vec3(&half_extents)])
                .with_quaternions(q)
                .with_colors([colour])
                .with_fill_mode(FillMode::Solid),
        )?,
        GeomShape::Sphere { radius } => rec.log_static(
            path,
            &Ellipsoids3D::from_centers_and_radii([vec3(&centre)], [radius as f32])
                .with_colors([colour])
                .with_fill_mode(FillMode::Solid),
        )?,
        GeomShape::Ellipsoid { radii } => rec.log_static(
            path,
            &Ellipsoids3D::from_centers_and_half_sizes([vec3(&centre)], [vec3(&radii)])
                .with_quaternions(q)
                .with_colors([colour])
                .with_fill_mode(FillMode::Solid),
        )?,
        GeomShape::Capsule {
            radius,
            half_length,
        } => {
            // Rerun's capsule runs from its origin along +z; MuJoCo's is centred.
            let start = g.local * nalgebra::Point3::new(0.0, 0.0, -half_length);
            rec.log_static(
                path,
                &Capsules3D::from_lengths_and_radii([2.0 * half_length as f32], [radius as f32])
                    .with_translations([vec3(&start.coords)])
                    .with_quaternions(q)
                    .with_colors([colour]),
            )?
        }
        GeomShape::Cylinder {
            radius,
            half_length,
        } => rec.log_static(
            path,
            &Cylinders3D::from_lengths_and_radii([2.0 * half_length as f32], [radius as f32])
                .with_centers([vec3(&centre)])
                .with_quaternions(q)
                .with_colors([colour]),
        )?,
        GeomShape::Other => {}
    }
    Ok(())
}

fn time_column(times: &[f64]) -> TimeColumn {
    TimeColumn::new_duration_secs(TIMELINE, times.iter().copied())
}

/// Every link's pose at every frame, measured and commanded, one column per link.
fn log_bodies(rec: &RecordingStream, capture: &ReplayCapture) -> Logged {
    for (i, (_, name)) in capture.scene.links.iter().enumerate() {
        let measured = capture.frames.iter().map(|f| (f.time, f.measured.get(i)));
        send_poses(rec, entity(&["world", "robot", name]), measured)?;
        let commanded = capture.frames.iter().map(|f| (f.time, f.commanded.get(i)));
        send_poses(rec, entity(&["world", "commanded", name]), commanded)?;
    }
    Ok(())
}

/// Poses, one per frame that has one, as columns.
fn send_poses<'a>(
    rec: &RecordingStream,
    path: EntityPath,
    poses: impl Iterator<Item = (f64, Option<&'a Isometry3<f64>>)>,
) -> Logged {
    let (t, p): (Vec<f64>, Vec<&Isometry3<f64>>) =
        poses.filter_map(|(t, p)| p.map(|p| (t, p))).unzip();
    let columns = Transform3D::update_fields()
        .with_many_translation(p.iter().map(|p| vec3(&p.translation.vector)))
        .with_many_quaternion(p.iter().map(|p| quaternion(p)))
        .columns_of_unit_batches()?;
    rec.send_columns(path, [time_column(&t)], columns)?;
    Ok(())
}

/// Points, one per frame where `point` gives one, as columns; their look static.
fn send_points(
    rec: &RecordingStream,
    path: EntityPath,
    points: impl Iterator<Item = (f64, Option<Vector3<f64>>)>,
    radius: f32,
    colour: Rgba,
) -> Logged {
    let (t, p): (Vec<f64>, Vec<[f32; 3]>) = points
        .filter_map(|(t, p)| {
            p.filter(|p| p.iter().all(|v| v.is_finite()))
                .map(|p| (t, vec3(&p)))
        })
        .unzip();
    rec.log_static(
        path.clone(),
        &Points3D::update_fields()
            .with_radii([radius])
            .with_colors([colour]),
    )?;
    rec.send_columns(
        path,
        [time_column(&t)],
        Points3D::new(p).columns_of_unit_batches()?,
    )?;
    Ok(())
}

/// The plan's ZMP, the measured centre of pressure and the support polygon at every tick, the
/// plan's ZMP over the horizon at every frame.
fn log_support(rec: &RecordingStream, capture: &ReplayCapture) -> Logged {
    let ticks = &capture.support;
    let zmp = ticks.iter().map(|s| (s.time, s.zmp));
    send_points(rec, "world/zmp/planned".into(), zmp, 0.015, PLANNED)?;
    let cop = ticks.iter().map(|s| (s.time, s.centre_of_pressure));
    send_points(rec, "world/zmp/measured".into(), cop, 0.015, MEASURED)?;
    let look = |radius: f32, colour: Rgba| {
        LineStrips3D::update_fields()
            .with_radii([radius])
            .with_colors([colour])
    };
    rec.log_static("world/zmp/horizon", &look(0.003, PLANNED))?;
    rec.log_static("world/support_polygon", &look(0.004, SUPPORT))?;
    for s in ticks.iter().filter(|s| !s.polygon.is_empty()) {
        rec.set_duration_secs(TIMELINE, s.time);
        let mut ring: Vec<[f32; 3]> = s.polygon.iter().map(vec3).collect();
        ring.push(ring[0]);
        rec.log("world/support_polygon", &LineStrips3D::new([ring]))?;
    }
    for f in capture.frames.iter().filter(|f| !f.zmp_horizon.is_empty()) {
        rec.set_duration_secs(TIMELINE, f.time);
        let horizon: Vec<[f32; 3]> = f.zmp_horizon.iter().map(vec3).collect();
        rec.log("world/zmp/horizon", &LineStrips3D::new([horizon]))?;
    }
    Ok(())
}

/// The CoM and hub points of the trace, at the frames' ticks.
fn log_points(rec: &RecordingStream, result: &ScenarioResult, capture: &ReplayCapture) -> Logged {
    let at_frames = || result.samples.iter().step_by(capture.every());
    let kinds = [("planned", PLANNED), ("ik", IK), ("measured", MEASURED)];
    for (i, (kind, colour)) in kinds.iter().enumerate() {
        let com = at_frames().map(|s| (s.time, Some(s.com[i])));
        send_points(rec, entity(&["world", "com", kind]), com, 0.02, *colour)?;
    }
    for (l, leg) in result.legs.iter().enumerate() {
        for i in [0, 2] {
            let (kind, colour) = kinds[i];
            let hub = at_frames().map(|s| (s.time, Some(s.hubs[l][i])));
            send_points(
                rec,
                entity(&["world", "hubs", leg, kind]),
                hub,
                0.012,
                colour,
            )?;
        }
    }
    Ok(())
}

/// The whole run's paths, static.
fn log_paths(rec: &RecordingStream, result: &ScenarioResult, capture: &ReplayCapture) -> Logged {
    let strip = |points: Vec<[f32; 3]>, colour: Rgba| {
        LineStrips3D::new([points])
            .with_radii([0.004])
            .with_colors([colour])
    };
    let kinds = [("planned", PLANNED), ("ik", IK), ("measured", MEASURED)];
    for (i, (kind, colour)) in kinds.iter().enumerate() {
        let com = result.samples.iter().map(|s| vec3(&s.com[i])).collect();
        rec.log_static(
            entity(&["world", "paths", &format!("com_{kind}")]),
            &strip(com, *colour),
        )?;
    }
    for (l, leg) in result.legs.iter().enumerate() {
        for i in [0, 2] {
            let (kind, colour) = kinds[i];
            let hub = result
                .samples
                .iter()
                .map(|s| s.hubs[l][i])
                .filter(|p| p.iter().all(|v| v.is_finite()))
                .map(|p| vec3(&p))
                .collect();
            rec.log_static(
                entity(&["world", "paths", &format!("hub_{leg}_{kind}")]),
                &strip(hub, colour),
            )?;
        }
    }
    let root = capture.scene.root;
    let pelvis = capture
        .frames
        .iter()
        .filter_map(|f| f.measured.get(root))
        .map(|p| vec3(&p.translation.vector))
        .collect();
    rec.log_static("world/paths/pelvis", &strip(pelvis, MEASURED))?;
    Ok(())
}

/// One scalar series at every tick, sent as columns.
fn series(rec: &RecordingStream, path: EntityPath, times: &[f64], values: Vec<f64>) -> Logged {
    let columns = Scalars::new(values).columns_of_unit_batches()?;
    rec.send_columns(path, [time_column(times)], columns)?;
    Ok(())
}

/// The contact states, the gait graph and the pelvis as time series.
fn log_series(rec: &RecordingStream, result: &ScenarioResult) -> Logged {
    let samples = &result.samples;
    let times: Vec<f64> = samples.iter().map(|s| s.time).collect();
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    for (l, leg) in result.legs.iter().enumerate() {
        let planned = samples.iter().map(|s| flag(s.support[l])).collect();
        series(
            rec,
            entity(&["plots", "contact", leg, "planned"]),
            &times,
            planned,
        )?;
        let loaded = samples
            .iter()
            .map(|s| flag(s.normal_force[l] > crate::run::LOADED_WHEEL))
            .collect();
        series(
            rec,
            entity(&["plots", "contact", leg, "measured"]),
            &times,
            loaded,
        )?;
    }
    let graph = &result.gait_graph;
    let gait_times: Vec<f64> = graph.samples().iter().map(|s| s.time).collect();
    for (l, leg) in graph.leg_names().iter().enumerate() {
        let v = graph
            .samples()
            .iter()
            .map(|s| s.forward_velocity[l])
            .collect();
        series(
            rec,
            entity(&["plots", "gait", leg, "forward_velocity"]),
            &gait_times,
            v,
        )?;
    }
    let pattern = graph
        .samples()
        .iter()
        .map(|s| pattern_index(s.pattern))
        .collect();
    series(
        rec,
        entity(&["plots", "gait", "pattern"]),
        &gait_times,
        pattern,
    )?;
    let roll = samples
        .iter()
        .map(|s| s.roll_pitch[0].to_degrees())
        .collect();
    let pitch = samples
        .iter()
        .map(|s| s.roll_pitch[1].to_degrees())
        .collect();
    let height = samples.iter().map(|s| s.base_height).collect();
    let com_error = samples
        .iter()
        .map(|s| 1e3 * (s.com[2] - s.com[0]).norm())
        .collect();
    series(rec, entity(&["plots", "base", "roll"]), &times, roll)?;
    series(rec, entity(&["plots", "base", "pitch"]), &times, pitch)?;
    series(rec, entity(&["plots", "base", "height"]), &times, height)?;
    series(
        rec,
        entity(&["plots", "tracking", "com_error"]),
        &times,
        com_error,
    )?;
    rec.log_static(
        "plots/base/roll",
        &SeriesLines::new().with_names(["roll (deg)"]),
    )?;
    rec.log_static(
        "plots/base/pitch",
        &SeriesLines::new().with_names(["pitch (deg)"]),
    )?;
    rec.log_static(
        "plots/tracking/com_error",
        &SeriesLines::new().with_names(["CoM measured - planned (mm)"]),
    )?;
    Ok(())
}

/// A crossing pattern as a number for a plot (its order in [`CrossingPattern`]).
fn pattern_index(p: CrossingPattern) -> f64 {
    p as u8 as f64
}
