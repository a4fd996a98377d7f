//! Zero heap allocations per MPC tick after construction: a counting global allocator around many
//! ticks of driving, walking, stepping onto a brick, degenerate supports, fallbacks and refused
//! input. Runs without the test harness (`harness = false`), whose threads allocate; fresh memory
//! is filled with 0x7F so that a read of uninitialised memory would show up as garbage.

mod com_mpc_common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use com_mpc_common::*;
use hylo_locomotion::com_mpc::{ComMpcSettings, ComState, StateFeedback};
use nalgebra::{Vector2, Vector3};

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

fn ticks(settings: ComMpcSettings, gait: &dyn Gait, duration: f64) -> usize {
    let (mut mpc, mut plan) = mpc(settings);
    let mut state = ComState::at_rest(Vector3::new(0.0, 0.0, 0.9));
    let mut bad = state;
    bad.position.x = f64::NAN;
    // warm up outside the count (first tick, solver warm start)
    fill_plan(&mut plan, gait, 0.0);
    mpc.step(0.0, &state, &plan).unwrap();
    let n = (duration / TICK) as usize;
    COUNTING.store(true, Ordering::SeqCst);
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
    COUNTING.store(false, Ordering::SeqCst);
    n
}

fn main() {
    let walk = Walk {
        step: 0.3,
        t_swing: 0.4,
        t_double: 0.2,
        start: 0.5,
    };
    let drive = Drive {
        velocity: Vector2::new(0.5, 0.1),
    };
    let mut total = 0;
    for hard in [true, false] {
        for feedback in [StateFeedback::PreviousPlan, StateFeedback::Measured] {
            let s = ComMpcSettings {
                hard_constraints: hard,
                feedback,
                ..Default::default()
            };
            total += ticks(s.clone(), &drive, 3.0);
            total += ticks(s.clone(), &walk, 5.0);
            total += ticks(s.clone(), &StepUp, 3.0);
            total += ticks(s, &Shrinking, 3.0);
        }
    }
    let allocations = ALLOCATIONS.load(Ordering::SeqCst);
    println!("com_mpc_no_alloc: {total} ticks, {allocations} heap allocations");
    assert_eq!(allocations, 0, "the MPC tick allocated");
}
