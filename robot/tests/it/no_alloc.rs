//! After set-up (model, workspace, output buffers), forward kinematics, frame and CoM Jacobians,
//! joint axes, `integrate` and `difference` never touch the heap, for the runtime and the generated
//! models. The binary's counting global allocator (`hylo_testkit::CountingAllocator`) counts on the
//! test's own thread (fresh memory is filled with 0x7F so that reads of uninitialised buffers would
//! show).

use crate::common;

use hylo_robot::{difference, integrate, FrameId, JointId, Kinematics, PholusModel, Placements};
use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use hylo_testkit::alloc::{assert_counting, thread_allocations as allocations};

/// Runs the per-tick kinematics 500 times on random configurations prepared beforehand and returns
/// the number of heap allocations during the loop.
fn tick_allocations<K: Kinematics>(model: &K) -> usize {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let configurations: Vec<DVector<f64>> = (0..50)
        .map(|_| common::random_configuration(model, &mut rng))
        .collect();
    let (nq, nv) = (model.nq(), model.nv());
    let mut ws = model.new_workspace();
    let mut jacobian = DMatrix::zeros(6, nv);
    let mut stacked = DMatrix::zeros(6 * model.frame_count() + 3, nv);
    let mut com_jacobian = DMatrix::zeros(3, nv);
    let mut next = DVector::zeros(nq);
    let mut v = DVector::zeros(nv);
    let wheel = model.joint_id("wheel_lf").unwrap();
    let mut bad = configurations[0].clone();
    bad[nq - 1] = f64::NAN;
    assert_counting();
    let before = allocations();
    let mut sink = 0.0;
    for i in 0..500 {
        let q = &configurations[i % configurations.len()];
        let fk = model.forward_kinematics(&mut ws, q.as_slice()).unwrap();
        for f in 0..model.frame_count() {
            let frame = FrameId::new(f);
            sink += fk.frame_pose(frame).translation.x;
            fk.frame_jacobian(frame, jacobian.as_view_mut());
            fk.frame_jacobian(frame, stacked.view_mut((6 * f, 0), (6, nv)));
        }
        fk.com_jacobian(com_jacobian.as_view_mut());
        fk.com_jacobian(stacked.view_mut((6 * model.frame_count(), 0), (3, nv)));
        sink +=
            fk.com().z + fk.joint_axis(wheel).y + fk.joint_origin(JointId::new(0)).x + fk.q()[0];
        v.fill(0.01);
        integrate(
            model,
            q.as_slice(),
            v.as_slice(),
            0.005,
            next.as_mut_slice(),
        )
        .unwrap();
        difference(model, q.as_slice(), next.as_slice(), v.as_mut_slice()).unwrap();
        // Refusing a bad configuration does not allocate either.
        assert!(model.forward_kinematics(&mut ws, bad.as_slice()).is_err());
    }
    std::hint::black_box(sink);
    allocations() - before
}

#[test]
fn runtime_kinematics_do_not_allocate() {
    let model = common::pholus();
    assert_eq!(tick_allocations(&model), 0);
}

#[test]
fn generated_kinematics_do_not_allocate() {
    assert_eq!(tick_allocations(&PholusModel), 0);
}

#[test]
fn the_counter_counts() {
    let before = allocations();
    let v: Vec<u64> = std::hint::black_box(vec![1, 2, 3]);
    assert!(allocations() > before);
    drop(v);
    // Fresh memory is filled with 0x7F. (Read through the allocator itself: bytes a `Vec` has
    // not written are uninitialised to the compiler, whatever the allocator put there.)
    use std::alloc::{GlobalAlloc, Layout};
    let layout = Layout::from_size_align(16, 8).expect("valid layout");
    let a = hylo_testkit::CountingAllocator;
    // SAFETY: a non-zero-sized layout; the block is read only within its 16 bytes, which the
    // allocator wrote, and freed with the same layout.
    unsafe {
        let p = a.alloc(layout);
        assert!(!p.is_null());
        let filled = std::slice::from_raw_parts(p, 16).iter().all(|&b| b == 0x7F);
        a.dealloc(p, layout);
        assert!(filled);
    }
}
