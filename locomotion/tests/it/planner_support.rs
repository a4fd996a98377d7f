//! Shared fixtures of the planner tests: scenario runner and obstacle builders.
#![allow(dead_code)]

use hylo_dynamics::terrain::WheelCylinder;
use hylo_dynamics::{Obstacle, Terrain};
use hylo_locomotion::footstep::{
    GaitGraph, HybridPlanner, LocomotionCommand, PlannerOutput, PlannerSettings,
};
use nalgebra::Vector3;

/// Controller period used by the tests (s).
pub const DT: f64 = 0.005;

/// A recorded run.
pub struct Run {
    pub graph: GaitGraph,
    pub outputs: Vec<PlannerOutput>,
    pub max_penetration: f64,
    pub kinematics_ok: bool,
}

/// A box standing on the ground at z = 0: centre (x, y) of its footprint, size (length along x,
/// width along y, height).
pub fn block(x: f64, y: f64, lx: f64, ly: f64, h: f64) -> Obstacle {
    Obstacle::resting(x, y, 0.0, 0.0, Vector3::new(lx, ly, h))
}

/// Runs `planner` from rest at the origin through `terrain` with `command` for `duration`.
pub fn run_with(
    settings: &PlannerSettings,
    terrain: &Terrain,
    duration: f64,
    command: impl Fn(f64) -> LocomotionCommand,
) -> Run {
    let model = hylo_testkit::pholus::planner_model();
    let mut planner = HybridPlanner::new(&model, settings).unwrap();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, terrain);
    let mut graph = GaitGraph::for_model(&model);
    graph.record(planner.output());
    let mut outputs = Vec::new();
    let mut max_penetration: f64 = 0.0;
    let mut kinematics_ok = true;
    let steps = (duration / DT).round() as usize;
    for k in 1..=steps {
        let t = k as f64 * DT;
        let out = planner.tick(t, &command(t), terrain).unwrap();
        assert!(out.is_finite(), "non-finite output at t = {t}");
        graph.record(out);
        kinematics_ok &= out.status.kinematics.holds();
        for f in &out.feet {
            let w = WheelCylinder {
                contact: f.position,
                heading: f.steering_yaw,
                radius: model.wheel_radius,
                width: model.wheel_width,
            };
            max_penetration = max_penetration.max(terrain.wheel_penetration(&w));
        }
        outputs.push(out.clone());
    }
    Run {
        graph,
        outputs,
        max_penetration,
        kinematics_ok,
    }
}

/// Runs with default settings.
pub fn run(terrain: &Terrain, duration: f64, command: impl Fn(f64) -> LocomotionCommand) -> Run {
    run_with(&PlannerSettings::default(), terrain, duration, command)
}

/// Largest number of legs in the air at once.
pub fn max_swinging(run: &Run) -> usize {
    run.outputs
        .iter()
        .map(|o| o.feet.iter().filter(|f| !f.in_contact).count())
        .max()
        .unwrap_or(0)
}

/// Swing intervals (start, end) of leg `leg`.
pub fn swings(run: &Run, leg: usize) -> Vec<(f64, f64)> {
    run.graph
        .intervals(leg)
        .iter()
        .filter(|i| i.phase == hylo_locomotion::footstep::LegPhase::Swing)
        .map(|i| (i.start, i.end))
        .collect()
}
