//! Per-tick cost of the hybrid foot placement planner (issue #5; target ≤ 2 µs per tick) and of
//! filling the MPC's contact plan. Each measurement clones a planner prepared outside the timed
//! routine at an interesting instant and times one tick from there.
//!
//! `cargo bench --bench planner`
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use hylo::dynamics::{ContactPlan, Obstacle, Terrain};
use hylo::locomotion::footstep::{HybridPlanner, LocomotionCommand, MotionMode, PlannerSettings};
use nalgebra::Vector3;
use std::hint::black_box;

const DT: f64 = 0.005;

/// A planner run from rest for `t_end` seconds.
fn prepared(terrain: &Terrain, cmd: &LocomotionCommand, t_end: f64) -> (HybridPlanner, f64) {
    let model = hylo::open_loop::pholus_planner_model(&Default::default()).unwrap();
    let mut p = HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    p.reset_nominal(0.0, 0.0, 0.0, 0.0, terrain);
    let n = (t_end / DT).round() as usize;
    for k in 1..=n {
        p.tick(k as f64 * DT, cmd, terrain).unwrap();
    }
    (p, n as f64 * DT)
}

fn thin_plane() -> Terrain {
    let mut t = Terrain::default();
    t.push(Obstacle::resting(
        1.5,
        0.25,
        0.0,
        0.0,
        Vector3::new(0.03, 0.3, 0.10),
    ))
    .unwrap();
    t
}

fn bench_tick(
    c: &mut Criterion,
    name: &str,
    terrain: &Terrain,
    tick_terrain: &Terrain,
    cmd: LocomotionCommand,
    t: f64,
) {
    let (planner, t0) = prepared(terrain, &cmd, t);
    c.bench_function(name, |b| {
        b.iter_batched(
            || planner.clone(),
            |mut p| {
                let out = p.tick(t0 + DT, black_box(&cmd), tick_terrain).unwrap();
                black_box(out.feet[0].position);
                p
            },
            BatchSize::SmallInput,
        )
    });
}

fn planner(c: &mut Criterion) {
    let flat = Terrain::default();
    let plane = thin_plane();
    // The same obstacles re-reported by perception (new revision): the look-ahead is rebuilt.
    let mut replane = plane.clone();
    replane.set_obstacles(plane.obstacles()).unwrap();
    let drive = LocomotionCommand::new(MotionMode::Drive, 0.3, 0.0, 0.2);
    let cross = LocomotionCommand::new(MotionMode::HybridCrossing, 0.1, 0.0, 0.0);
    let walk = LocomotionCommand::new(MotionMode::Walk, 0.08, 0.0, 0.0);
    let moon = LocomotionCommand::new(MotionMode::Moonwalk, 0.06, 0.0, 0.0);

    bench_tick(
        c,
        "planner tick: drive, flat ground",
        &flat,
        &flat,
        drive,
        5.0,
    );
    bench_tick(
        c,
        "planner tick: crossing, LF over the plane",
        &plane,
        &plane,
        cross,
        12.0,
    );
    bench_tick(
        c,
        "planner tick: crossing, approaching (look-ahead cached)",
        &plane,
        &plane,
        cross,
        5.0,
    );
    bench_tick(
        c,
        "planner tick: crossing, obstacles re-reported (look-ahead rebuilt)",
        &plane,
        &replane,
        cross,
        12.0,
    );
    bench_tick(c, "planner tick: walk", &flat, &flat, walk, 6.0);
    bench_tick(c, "planner tick: moonwalk", &flat, &flat, moon, 6.0);

    let (p, _) = prepared(&plane, &cross, 12.0);
    let mut plan = ContactPlan::new(4, 17, 0.1);
    c.bench_function("contact plan: 17 knots, crossing", |b| {
        b.iter(|| {
            p.fill_contact_plan(black_box(&mut plan)).unwrap();
            black_box(plan.point(16, 0));
        })
    });
}

criterion_group!(benches, planner);
criterion_main!(benches);
