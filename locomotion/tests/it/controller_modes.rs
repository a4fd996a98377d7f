//! Open-loop tracking in every mode (issue 6): CoM and feet within 1 cm RMS of the references, joint
//! limits never exceeded, rolling constraint residual ≤ 1e-6, steering aligned.

use crate::controller_common;

use controller_common::{run, RunStats, Segment};
use hylo_dynamics::terrain::Obstacle;
use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{ControlCommand, ControlMode, ControllerSettings};
use nalgebra::Vector3;

fn seg(duration: f64, mode: ControlMode, vx: f64, vy: f64, w: f64) -> Segment {
    Segment {
        duration,
        command: ControlCommand::new(mode, vx, vy, w),
    }
}

fn check(name: &str, s: &RunStats) {
    println!(
        "{name}: ticks {} com {:.4} foot {:.4} (max {:.4}) rolling {:.1e} steer {:.3} limits {:.1e} swings {} pen {:.4} arms {:.2} lat {:.3} patterns {:?} x {:.3}",
        s.ticks, s.com_rms, s.foot_rms, s.foot_max, s.max_rolling_residual, s.max_steering_error,
        s.joint_limit_violation, s.swings, s.max_penetration, s.max_upper_body_speed, s.max_lateral_com, s.patterns, s.final_q[0]
    );
    assert_eq!(s.faults, 0, "{name}: faults");
    assert!(s.com_rms < 0.01, "{name}: CoM RMS {}", s.com_rms);
    assert!(s.foot_rms < 0.01, "{name}: foot RMS {}", s.foot_rms);
    assert!(
        s.max_rolling_residual <= 1e-6,
        "{name}: rolling residual {}",
        s.max_rolling_residual
    );
    assert!(
        s.joint_limit_violation <= 1e-9,
        "{name}: joint limit exceeded by {}",
        s.joint_limit_violation
    );
    // Transients while the planner steers at its rate limit and the lateral path-following
    // correction fades in stay below 0.1 rad (the IK follows with a 1/40 s lag).
    assert!(
        s.max_steering_error < 0.1,
        "{name}: steering error {}",
        s.max_steering_error
    );
}

#[test]
fn walking() {
    let terrain = Terrain::new(0.0, 16);
    let (s, _) = run(
        ControllerSettings::default(),
        &terrain,
        &[
            seg(1.0, ControlMode::Stop, 0.0, 0.0, 0.0),
            seg(8.0, ControlMode::Walk, 0.1, 0.0, 0.0),
            seg(3.0, ControlMode::Stop, 0.0, 0.0, 0.0),
        ],
    );
    check("walking", &s);
    assert!(s.swings >= 8);
}

#[test]
fn moonwalk() {
    let terrain = Terrain::new(0.0, 16);
    let (s, _) = run(
        ControllerSettings::default(),
        &terrain,
        &[
            seg(1.0, ControlMode::Stop, 0.0, 0.0, 0.0),
            seg(10.0, ControlMode::Moonwalk, 0.06, 0.0, 0.0),
            seg(3.0, ControlMode::Stop, 0.0, 0.0, 0.0),
        ],
    );
    check("moonwalk", &s);
    assert!(
        s.final_q[0].abs() < 0.03,
        "moonwalk drifted {}",
        s.final_q[0]
    );
}

#[test]
fn thin_plane_crossing() {
    let mut terrain = Terrain::new(0.0, 16);
    // 10 cm high thin plane on the left side (paper Sec. IV-A).
    terrain
        .push(Obstacle::resting(
            1.2,
            0.3,
            0.0,
            0.0,
            Vector3::new(0.05, 0.4, 0.10),
        ))
        .unwrap();
    let (s, _) = run(
        ControllerSettings::default(),
        &terrain,
        &[
            seg(1.0, ControlMode::Stop, 0.0, 0.0, 0.0),
            seg(20.0, ControlMode::HybridCrossing, 0.1, 0.0, 0.0),
            seg(2.0, ControlMode::Stop, 0.0, 0.0, 0.0),
        ],
    );
    check("thin plane", &s);
    assert!(s.swings >= 2);
    assert!(s.max_penetration < 1e-3);
    // Both left wheels past the plane (it ends at x = 1.225).
    assert!(
        s.final_q[0] - 0.25 - 0.085 > 1.225,
        "stopped at {}",
        s.final_q[0]
    );
}

#[test]
fn long_bricks() {
    let mut terrain = Terrain::new(0.0, 16);
    // 15 cm high, 120 cm long bricks blocking the left half (paper Sec. IV-B).
    terrain
        .push(Obstacle::resting(
            1.5,
            0.3,
            0.0,
            0.0,
            Vector3::new(1.2, 0.4, 0.15),
        ))
        .unwrap();
    let (s, _) = run(
        ControllerSettings::default(),
        &terrain,
        &[
            seg(1.0, ControlMode::Stop, 0.0, 0.0, 0.0),
            seg(30.0, ControlMode::HybridCrossing, 0.1, 0.0, 0.0),
            seg(2.0, ControlMode::Stop, 0.0, 0.0, 0.0),
        ],
    );
    check("long bricks", &s);
    assert!(s.max_penetration < 1e-3);
    assert!(s.final_q[0] > 2.5);
}

#[test]
fn driving_turning_and_changing_shape() {
    let terrain = Terrain::new(0.0, 16);
    let mut wide = ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0);
    wide.stance.width_scale = 1.2;
    let (s, _) = run(
        ControllerSettings::default(),
        &terrain,
        &[
            seg(1.0, ControlMode::Stop, 0.0, 0.0, 0.0),
            seg(4.0, ControlMode::Drive, 0.4, 0.0, 0.0),
            seg(4.0, ControlMode::Drive, 0.2, 0.2, 0.3),
            Segment {
                duration: 4.0,
                command: wide,
            },
            seg(3.0, ControlMode::Home, 0.0, 0.0, 0.0),
        ],
    );
    check("driving", &s);
}

/// The shipped `drive` scenario's timeline: forward, sideways (wheels steer 90°), an arc while
/// widening the stance, back to nominal while turning in place.
#[test]
fn drive_scenario_timeline() {
    let terrain = Terrain::new(0.0, 16);
    let mut arc = ControlCommand::new(ControlMode::Drive, 0.2, 0.0, 0.3);
    arc.stance.length_scale = 1.1;
    arc.stance.width_scale = 1.25;
    let (s, _) = run(
        ControllerSettings::default(),
        &terrain,
        &[
            seg(4.0, ControlMode::Drive, 0.3, 0.0, 0.0),
            seg(4.0, ControlMode::Drive, 0.0, 0.2, 0.0),
            Segment {
                duration: 6.0,
                command: arc,
            },
            seg(6.0, ControlMode::Drive, 0.0, 0.0, 0.4),
            seg(4.0, ControlMode::Stop, 0.0, 0.0, 0.0),
        ],
    );
    check("drive scenario", &s);
}
