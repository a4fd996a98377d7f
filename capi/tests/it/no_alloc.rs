//! Zero heap allocations over thousands of C API ticks in every mode, a mode change each few
//! seconds, obstacles re-reported by perception at 20 Hz, a faulting tick and refused calls (whose
//! messages are formatted in place), for the generated and the runtime kinematics. The binary's
//! counting allocator counts this test's thread only; fresh memory is filled with 0x7F.

use crate::common::{self, command, resting_box, Capi};
use hylo_capi::{HyloError, HyloFault, HyloMode, HyloObstacle, HyloTickReport};
use hylo_testkit::allocations_during;

/// (duration s, mode, vx, vy, omega) segments covering every mode.
const TIMELINE: [(f64, HyloMode, f64, f64, f64); 8] = [
    (1.0, HyloMode::Stop, 0.0, 0.0, 0.0),
    (3.0, HyloMode::Drive, 0.3, 0.1, 0.2),
    (1.0, HyloMode::Stop, 0.0, 0.0, 0.0),
    (12.0, HyloMode::HybridCrossing, 0.15, 0.0, 0.0),
    (5.0, HyloMode::Walk, 0.1, 0.0, 0.0),
    (5.0, HyloMode::Moonwalk, 0.1, 0.0, 0.0),
    (2.0, HyloMode::Home, 0.0, 0.0, 0.0),
    (1.0, HyloMode::Stop, 0.0, 0.0, 0.0),
];

fn run(name: &str, mut c: Capi) -> usize {
    let mut q = c.standing();
    let v = vec![0.0; c.dims.nv];
    let mut bad_q = q.clone();
    let mut out = c.outputs();
    let mut report = HyloTickReport::default();
    let dt = 1.0 / c.dims.rate;
    let mut obstacles: [HyloObstacle; 1] = [resting_box(50.0, 50.0, 0.0, [0.05, 0.4, 0.1])];
    let (mut t, mut ticks, mut faults, mut swings) = (0.0, 0usize, 0usize, 0usize);

    let ((), allocations) = allocations_during(|| {
        for &(duration, mode, vx, vy, omega) in &TIMELINE {
            let cmd = command(mode, vx, vy, omega);
            let plane_at = |q: &[f64]| {
                // 1 m ahead, 0.3 m to the left of the commanded base, turned with it.
                let yaw = 2.0 * q[5].atan2(q[6]);
                let (s, co) = yaw.sin_cos();
                resting_box(
                    q[0] + co - 0.3 * s,
                    q[1] + s + 0.3 * co,
                    yaw,
                    [0.05, 0.4, 0.1],
                )
            };
            if mode == HyloMode::HybridCrossing {
                obstacles[0] = plane_at(&q);
            }
            for _ in 0..(duration / dt).round() as usize {
                // Perception re-reports the plane at 20 Hz, moved by a nanometre: a changed terrain.
                if ticks % 10 == 0 {
                    obstacles[0].position[2] += 1e-9 * if ticks % 20 == 0 { 1.0 } else { -1.0 };
                }
                let code = if ticks == 2000 {
                    bad_q.copy_from_slice(&q);
                    bad_q[12] = f64::NAN;
                    c.tick(t, &bad_q, &v, &cmd, &obstacles, &mut out, &mut report)
                } else {
                    c.tick(t, &q, &v, &cmd, &obstacles, &mut out, &mut report)
                };
                assert_eq!(code, HyloError::Ok, "{name}: {}", c.last_error());
                if report.fault != HyloFault::None as u32 {
                    faults += 1;
                    assert!(out.safe);
                }
                assert!(out
                    .position
                    .iter()
                    .chain(&out.wheel_velocity)
                    .all(|x| x.is_finite()));
                swings += (report.n_support < 4) as usize;
                if ticks == 3000 {
                    // Refused calls: a short state and an unknown mode (nothing ticks).
                    let short = c.tick(t, &q[..10], &v, &cmd, &obstacles, &mut out, &mut report);
                    assert_eq!(short, HyloError::Length);
                    let mut unknown = cmd;
                    unknown.mode = 99;
                    let refused = c.tick(t, &q, &v, &unknown, &obstacles, &mut out, &mut report);
                    assert_eq!(refused, HyloError::InvalidArgument);
                }
                c.commanded_configuration(&mut q);
                t += dt;
                ticks += 1;
            }
        }
    });
    println!("{name}: {ticks} ticks, {faults} faulted, {swings} with a leg up, {allocations} heap allocations");
    assert_eq!(faults, 1, "{name}: exactly the corrupted tick faults");
    assert!(swings > 500, "{name}: the legs stepped ({swings} ticks)");
    allocations
}

#[test]
fn c_api_ticks_never_allocate_generated_kinematics() {
    let description = common::pholus_description();
    let c = Capi::new(Some(&common::pholus_urdf()), &description, None).unwrap();
    assert_eq!(
        c.dims.kinematics,
        hylo_capi::HyloKinematics::GeneratedPholus as u32
    );
    let allocations = run("C API, generated Pholus kinematics", c);
    assert_eq!(
        allocations, 0,
        "a C API tick allocated (generated kinematics)"
    );
}

#[test]
fn c_api_ticks_never_allocate_runtime_kinematics() {
    let description = common::pholus_description();
    let c = Capi::new(Some(&common::pholus_urdf_copy()), &description, None).unwrap();
    assert_eq!(c.dims.kinematics, hylo_capi::HyloKinematics::Runtime as u32);
    let allocations = run("C API, runtime URDF kinematics", c);
    assert_eq!(
        allocations, 0,
        "a C API tick allocated (runtime kinematics)"
    );
}
