//! Zero heap allocations per planner tick (and per contact-plan fill) after `HybridPlanner::new`,
//! over every mode and mode change, with obstacles updated online. The binary's allocator
//! (`hylo_testkit::CountingAllocator`) counts this test's thread only.

use hylo_dynamics::{ContactPlan, Obstacle, Terrain};
use hylo_locomotion::footstep::{
    HybridPlanner, LocomotionCommand, MotionMode, PlannerSettings, Stance,
};
use hylo_testkit::alloc::{assert_counting, thread_allocations};
use nalgebra::Vector3;

#[test]
fn planner_ticks_allocate_nothing_in_any_mode() {
    let model = hylo_testkit::pholus::planner_model();
    let mut planner = HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    let mut terrain = Terrain::default();
    let mut plan = ContactPlan::new(4, 17, 0.1);
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let bricks = Obstacle::resting(6.0, 0.222, 0.0, 0.0, Vector3::new(1.2, 0.3, 0.15));
    let plane = Obstacle::resting(3.0, 0.222, 0.0, 0.0, Vector3::new(0.03, 0.2, 0.10));

    assert_counting();
    let before = thread_allocations();
    let dt = 0.005;
    let ticks = 20_000;
    for k in 1..=ticks {
        let t = k as f64 * dt;
        // Perception updates at 20 Hz: the plane appears, the bricks follow, both re-measured.
        if k % 10 == 0 {
            let jitter = 0.002 * ((k / 10) % 3) as f64;
            let mut p = plane;
            p.world_from_box.translation.x += jitter;
            let list = [p, bricks];
            terrain
                .set_obstacles(&list[..if t > 10.0 { 2 } else { 1 }])
                .unwrap();
        }
        let mode = match (t / 10.0) as usize {
            0 => MotionMode::Drive,
            1..=5 => MotionMode::HybridCrossing,
            6 => MotionMode::Walk,
            7 => MotionMode::Moonwalk,
            _ => MotionMode::Stop,
        };
        let mut cmd = LocomotionCommand::new(
            mode,
            0.1,
            0.0,
            if (5.0..10.0).contains(&t) { 0.05 } else { 0.0 },
        );
        if (2.0..4.0).contains(&t) {
            cmd.stance = Stance {
                length_scale: 1.1,
                width_scale: 0.9,
            };
        }
        let out = planner.tick(t, &cmd, &terrain).expect("tick");
        assert!(out.is_finite());
        planner.fill_contact_plan(&mut plan).expect("plan");
    }
    let after = thread_allocations();
    assert_eq!(
        after - before,
        0,
        "heap allocations in {ticks} planner ticks"
    );
    println!("planner_no_alloc: {ticks} ticks, 0 allocations");
}
