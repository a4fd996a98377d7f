//! Zero heap allocations over 10,000+ controller ticks spanning every mode, every mode change, a
//! fault and its recovery, and online terrain updates, after `Controller::new`, for the generated
//! Pholus kinematics (the deployment path) and the runtime URDF model. The binary's allocator
//! (`hylo_testkit::CountingAllocator`) counts the test's own thread; fresh memory is filled with
//! 0x7F.

use crate::wbik_common;

use hylo_dynamics::terrain::Obstacle;
use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{
    ControlCommand, ControlMode, Controller, ControllerSettings, MeasuredState,
};
use hylo_robot::{Kinematics, PholusModel};
use nalgebra::Vector3;

use hylo_testkit::alloc::{assert_counting, thread_allocations};

/// (duration s, command) segments covering every mode and change between them.
fn timeline() -> Vec<(f64, ControlCommand)> {
    let c = ControlCommand::new;
    let mut wide = c(ControlMode::Drive, 0.2, 0.0, 0.1);
    wide.stance.width_scale = 1.15;
    vec![
        (1.0, c(ControlMode::Stop, 0.0, 0.0, 0.0)),
        (2.0, c(ControlMode::Home, 0.0, 0.0, 0.0)),
        (4.0, c(ControlMode::Drive, 0.4, 0.0, 0.0)),
        (3.0, c(ControlMode::Drive, 0.1, 0.2, 0.3)),
        (2.0, wide),
        (2.0, c(ControlMode::Stop, 0.0, 0.0, 0.0)),
        (14.0, c(ControlMode::HybridCrossing, 0.15, 0.0, 0.0)),
        (2.0, c(ControlMode::Stop, 0.0, 0.0, 0.0)),
        // a plane across both sides: the front pair, then the hind pair (line-support balance)
        (14.0, c(ControlMode::HybridCrossing, 0.15, 0.0, 0.0)),
        (2.0, c(ControlMode::Stop, 0.0, 0.0, 0.0)),
        (8.0, c(ControlMode::Walk, 0.1, 0.0, 0.0)),
        (8.0, c(ControlMode::Moonwalk, 0.1, 0.0, 0.0)),
        (2.0, c(ControlMode::Home, 0.0, 0.0, 0.0)),
        (2.0, c(ControlMode::Stop, 0.0, 0.0, 0.0)),
    ]
}

fn run<K: Kinematics + Clone>(name: &str, kin: K) -> usize {
    let desc = wbik_common::pholus_description().resolve(&kin).unwrap();
    let mut ctrl =
        Controller::new(kin.clone(), desc.clone(), ControllerSettings::default()).unwrap();
    let mut terrain = Terrain::new(0.0, 16);
    // Stand on the ground.
    let mut q = desc.home_on_ground(&kin, 0.0).unwrap();
    let v = vec![0.0; kin.nv()];
    let mut bad_q = q.clone();
    // A thin plane on the left, placed ahead of the robot when the crossing segment starts.
    let mut obstacles = [Obstacle::resting(
        50.0,
        50.0,
        0.0,
        0.0,
        Vector3::new(0.05, 0.4, 0.1),
    )];
    let dt = ctrl.dt();
    let mut t = 0.0;
    let mut ticks = 0usize;
    let mut faults = 0usize;
    let mut first_allocating_tick = None;
    let mut swing_ticks = [0usize; 3];
    let mut balance_ticks = 0usize;
    let mut crossings = 0usize;

    let timeline = timeline();
    assert_counting();
    let before = thread_allocations();
    for &(duration, cmd) in &timeline {
        let n = (duration / dt).round() as usize;
        if cmd.mode == ControlMode::HybridCrossing {
            let c = ctrl.planner().output().centre;
            let (s, co) = c.yaw.sin_cos();
            let (x, y) = (
                c.position.x + 1.0 * co - 0.3 * s,
                c.position.y + 1.0 * s + 0.3 * co,
            );
            // first a thin plane on the left, then a plane across both sides
            obstacles[0] = if crossings == 0 {
                Obstacle::resting(x, y, 0.0, c.yaw, Vector3::new(0.05, 0.4, 0.1))
            } else {
                let (x, y) = (c.position.x + 1.0 * co, c.position.y + 1.0 * s);
                Obstacle::resting(x, y, 0.0, c.yaw, Vector3::new(0.05, 1.2, 0.05))
            };
            crossings += 1;
        }
        for k in 0..n {
            // Perception re-reports the obstacles at 20 Hz.
            if ticks % 10 == 0 {
                terrain.set_obstacles(&obstacles).unwrap();
            }
            let out = if ticks == 5000 {
                // A corrupted state: the safe command, then recovery.
                bad_q.copy_from_slice(&q);
                bad_q[12] = f64::NAN;
                ctrl.tick(
                    &MeasuredState {
                        time: t,
                        q: &bad_q,
                        v: &v,
                    },
                    &cmd,
                    &terrain,
                )
            } else {
                ctrl.tick(
                    &MeasuredState {
                        time: t,
                        q: &q,
                        v: &v,
                    },
                    &cmd,
                    &terrain,
                )
            };
            if out.report.fault.is_some() {
                faults += 1;
            }
            if first_allocating_tick.is_none() && thread_allocations() > before {
                first_allocating_tick = Some(ticks);
            }
            assert!(out.command.is_finite());
            if out.report.balance.is_some() {
                balance_ticks += 1;
            }
            if ctrl.contacts().any(|c| !c) {
                match cmd.mode {
                    ControlMode::HybridCrossing => swing_ticks[0] += 1,
                    ControlMode::Walk => swing_ticks[1] += 1,
                    ControlMode::Moonwalk => swing_ticks[2] += 1,
                    _ => {}
                }
            }
            q.copy_from_slice(ctrl.commanded_configuration());
            t += dt;
            ticks += 1;
            let _ = k;
        }
    }
    let allocations = thread_allocations() - before;
    println!(
        "{name}: {ticks} ticks, {faults} faulted, {allocations} heap allocations (first at tick {first_allocating_tick:?})"
    );
    assert!(ticks >= 10_000);
    // Every stepping mode did step (the crossing lifted legs over the plane).
    assert!(
        swing_ticks.iter().all(|&n| n > 50),
        "{name}: swing ticks {swing_ticks:?}"
    );
    assert_eq!(faults, 1, "{name}: exactly the corrupted tick faults");
    assert!(
        balance_ticks > 50,
        "{name}: the plane across gave {balance_ticks} line-support balance ticks"
    );
    allocations
}

#[test]
fn controller_ticks_allocate_nothing_generated_kinematics() {
    let allocations = run("generated Pholus kinematics", PholusModel);
    assert_eq!(
        allocations, 0,
        "the controller tick allocated (generated kinematics)"
    );
}

#[test]
fn controller_ticks_allocate_nothing_runtime_kinematics() {
    let (runtime, _) = wbik_common::pholus_resolved();
    let allocations = run("runtime URDF kinematics", runtime);
    assert_eq!(
        allocations, 0,
        "the controller tick allocated (runtime kinematics)"
    );
}
