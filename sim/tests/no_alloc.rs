//! Stepping, commanding and reading every observation allocate nothing after set-up.

mod common;

use hylo_sim::{BoxObstacle, Scene, SimSettings};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// Counts allocations made on the test's own thread while counting is on, and fills fresh memory
/// with 0x7F so that reads of uninitialised memory show.
struct Counting;

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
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
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_control_loop_over_the_simulator_allocates_nothing() {
    let scene = Scene {
        obstacles: vec![BoxObstacle::on_ground(
            "brick", 0.9, 0.2, 0.0, 0.3, 0.4, 0.1,
        )],
    };
    let settings = SimSettings {
        noise: hylo_sim::SensorNoise::typical(),
        ..Default::default()
    };
    let mut sim = common::pholus(&scene, &settings);
    let dof = sim.dof();
    let mut position: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let mut velocity = vec![0.0; dof];
    let wheels: Vec<usize> = (0..sim.wheel_count()).map(|w| sim.wheel_joint(w)).collect();
    let mut checksum = 0.0;

    COUNTING.with(|c| c.set(true));
    for tick in 0..400 {
        // 200 Hz control over 1 kHz physics: read, command, five steps.
        let s = sim.sensors();
        checksum += s.imu.linear_acceleration.z + s.joint_position[0];
        let gt = sim.ground_truth();
        checksum += gt.q[0] + gt.com.z;
        for c in sim.contacts() {
            checksum += c.normal_force;
        }
        for w in sim.wheels() {
            checksum += w.slip_longitudinal;
        }
        for &j in &wheels {
            velocity[j] = 4.0 * (tick as f64 / 100.0).min(1.0);
        }
        position[2] = 0.01 * (tick as f64 * 0.05).sin();
        let _ = sim.set_command(&position, &velocity).unwrap();
        sim.step_n(5);
    }
    COUNTING.with(|c| c.set(false));
    let n = ALLOCATIONS.with(Cell::get);
    assert!(checksum.is_finite());
    assert_eq!(n, 0, "{n} allocations in 400 control ticks");
}
