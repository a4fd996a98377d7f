//! Zero heap allocations over 10,000+ controller ticks spanning every mode, every mode change, a
//! fault and its recovery, and online terrain updates, after `Controller::new`, for the generated
//! Pholus kinematics (the deployment path) and the runtime URDF model. Runs without the test
//! harness (`harness = false`), whose threads allocate; fresh memory is filled with 0x7F.

#[path = "wbik_common/mod.rs"]
mod wbik_common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use hylo_dynamics::terrain::Obstacle;
use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{
    ControlCommand, ControlMode, Controller, ControllerSettings, MeasuredState,
};
use hylo_robot::{Kinematics, PholusModel, Placements};
use nalgebra::Vector3;

struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::SeqCst) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            unsafe { p.write_bytes(0x7F, layout.size()) };
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::SeqCst) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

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
    let mut q = desc.home.clone();
    let mut ws = kin.new_workspace();
    let fk = kin.forward_kinematics(&mut ws, &q).unwrap();
    let lowest = desc
        .legs
        .iter()
        .map(|l| fk.frame_pose(l.hub).translation.vector.z - desc.wheel_radius)
        .fold(f64::INFINITY, f64::min);
    q[2] -= lowest;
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
    COUNTING.store(true, Ordering::SeqCst);
    ALLOCATIONS.store(0, Ordering::SeqCst);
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
            if first_allocating_tick.is_none() && ALLOCATIONS.load(Ordering::SeqCst) > 0 {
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
    COUNTING.store(false, Ordering::SeqCst);
    let allocations = ALLOCATIONS.load(Ordering::SeqCst);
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

fn main() {
    let generated = run("generated Pholus kinematics", PholusModel);
    let (runtime, _) = wbik_common::pholus_resolved();
    let runtime_allocs = run("runtime URDF kinematics", runtime);
    assert_eq!(
        generated, 0,
        "the controller tick allocated (generated kinematics)"
    );
    assert_eq!(
        runtime_allocs, 0,
        "the controller tick allocated (runtime kinematics)"
    );
    println!("controller_no_alloc: ok");
}
