//! Zero heap allocations per MPC tick after construction: a counting global allocator around many
//! ticks of driving, walking, stepping onto a brick, degenerate supports, fallbacks and refused
//! input. The binary's allocator (`hylo_testkit::CountingAllocator`) counts the test's own thread
//! and fills fresh memory with 0x7F, so that a read of uninitialised memory would show up as
//! garbage.

use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_locomotion::com_mpc::{ComMpcSettings, ComState, StateFeedback};
use hylo_testkit::allocations_during;
use nalgebra::{Vector2, Vector3};

/// Brick under all four feet, stepped on one leg after the other (K and the height vary).
struct StepUp;
impl Gait for StepUp {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        let (x, y) = FEET[leg];
        let lift = 0.5 + 0.6 * leg as f64;
        let swing = (lift..lift + 0.4).contains(&t);
        let z = if t >= lift + 0.4 {
            0.15
        } else if swing {
            0.2
        } else {
            0.0
        };
        (Vector3::new(x + 0.2 * t, y, z), !swing)
    }
}

/// A foot pair closing in until the polygon collapses (soft fallback).
struct Shrinking;
impl Gait for Shrinking {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        let (x, y) = FEET[leg];
        let s = (1.0 - 0.45 * t).max(0.02);
        (Vector3::new(x * s, y * s, 0.0), true)
    }
}

/// Runs `duration` of MPC ticks over `gait`; returns (ticks, heap allocations after the first).
fn ticks(settings: ComMpcSettings, gait: &dyn Gait, duration: f64) -> (usize, usize) {
    let (mut mpc, mut plan) = mpc(settings);
    let mut state = ComState::at_rest(Vector3::new(0.0, 0.0, 0.9));
    let mut bad = state;
    bad.position.x = f64::NAN;
    // warm up outside the count (first tick, solver warm start)
    fill_plan(&mut plan, gait, 0.0);
    mpc.step(0.0, &state, &plan).unwrap();
    let n = (duration / TICK) as usize;
    let ((), allocations) = allocations_during(|| {
        for i in 1..n {
            let t = i as f64 * TICK;
            fill_plan(&mut plan, gait, t);
            let out = mpc.step(t, &state, &plan).unwrap();
            let next = out.trajectory.sample(t + TICK).state;
            let _ = out.report.min_margin();
            // refused input allocates nothing either
            let _ = mpc.step(t, &bad, &plan).unwrap_err();
            state = next;
        }
    });
    (n, allocations)
}

#[test]
fn com_mpc_ticks_allocate_nothing() {
    let walk = Walk {
        step: 0.3,
        t_swing: 0.4,
        t_double: 0.2,
        start: 0.5,
    };
    let drive = Drive {
        velocity: Vector2::new(0.5, 0.1),
    };
    let (mut total, mut allocations) = (0, 0);
    for hard in [true, false] {
        for feedback in [StateFeedback::PreviousPlan, StateFeedback::Measured] {
            let s = ComMpcSettings {
                hard_constraints: hard,
                feedback,
                ..Default::default()
            };
            for (gait, duration) in [
                (&drive as &dyn Gait, 3.0),
                (&walk, 5.0),
                (&StepUp, 3.0),
                (&Shrinking, 3.0),
            ] {
                let (n, a) = ticks(s.clone(), gait, duration);
                total += n;
                allocations += a;
            }
        }
    }
    println!("com_mpc_no_alloc: {total} ticks, {allocations} heap allocations");
    assert_eq!(allocations, 0, "the MPC tick allocated");
}
