//! Driving (paper Eq. 4): foot velocities, contacts, steering.
use crate::planner_support;

use hylo_dynamics::Terrain;
use hylo_locomotion::footstep::{LocomotionCommand, MotionMode, Stance};
use nalgebra::Vector3;
use planner_support::*;
use std::f64::consts::PI;

fn drive(vx: f64, vy: f64, w: f64) -> LocomotionCommand {
    LocomotionCommand::new(MotionMode::Drive, vx, vy, w)
}

/// ṙ_i − (ṙ_0 + ω × (r_i − r_0)): zero when l̇_i = 0.
fn eq4_residual(o: &hylo_locomotion::footstep::PlannerOutput, leg: usize) -> f64 {
    let c = &o.centre;
    let f = &o.feet[leg];
    let l = f.position - c.position;
    let expect = c.velocity + Vector3::new(-c.yaw_rate * l.y, c.yaw_rate * l.x, 0.0);
    (f.velocity - expect).xy().norm()
}

#[test]
fn foot_velocities_follow_eq4_exactly_with_all_feet_supporting() {
    let terrain = Terrain::default();
    let r = run(&terrain, 12.0, |t| {
        if t < 4.0 {
            drive(0.4, 0.0, 0.0)
        } else if t < 8.0 {
            drive(0.3, 0.1, 0.5)
        } else {
            drive(-0.2, 0.0, -0.3)
        }
    });
    for o in &r.outputs {
        for leg in 0..4 {
            assert!(o.feet[leg].in_contact, "c_i = 1 while driving");
            assert!(eq4_residual(o, leg) < 1e-12, "Eq. 4 at t = {}", o.time);
            assert_eq!(o.feet[leg].velocity.z, 0.0);
            assert_eq!(o.feet[leg].position.z, 0.0);
        }
    }
    assert!(r.kinematics_ok);
}

#[test]
fn steering_aligns_with_foot_velocity_and_rolling_speed_matches() {
    let terrain = Terrain::default();
    let r = run(&terrain, 10.0, |t| {
        if t < 5.0 {
            drive(0.3, 0.0, 0.4)
        } else {
            drive(0.0, 0.0, 0.6)
        }
    });
    for o in r
        .outputs
        .iter()
        .filter(|o| (3.0..5.0).contains(&o.time) || o.time > 8.0)
    {
        for f in &o.feet {
            let v = f.velocity.xy();
            let (s, c) = f.steering_yaw.sin_cos();
            // No lateral component: the nonholonomic rolling constraint.
            let lateral = -s * v.x + c * v.y;
            assert!(lateral.abs() < 1e-9, "lateral slip {lateral} at {}", o.time);
            assert!(
                (f.rolling_speed - v.norm()).abs() < 1e-9
                    || (f.rolling_speed + v.norm()).abs() < 1e-9
            );
        }
    }
}

#[test]
fn wheels_turn_first_then_the_base_follows() {
    let terrain = Terrain::default();
    // From rest, a sideways command: wheels must turn 90° at 3 rad/s (≥ 0.52 s) before moving.
    let r = run(&terrain, 3.0, |_| drive(0.0, 0.3, 0.0));
    let mut aligned_at = None;
    let mut prev_yaw = [0.0; 4];
    for o in &r.outputs {
        for (leg, f) in o.feet.iter().enumerate() {
            assert!(f.steering_rate.abs() <= 3.0 + 1e-9);
            assert!((f.steering_yaw - prev_yaw[leg]).abs() <= 3.0 * DT + 1e-9);
            prev_yaw[leg] = f.steering_yaw;
        }
        let misaligned = o
            .feet
            .iter()
            .map(|f| (f.steering_yaw.abs() - PI / 2.0).abs())
            .fold(0.0, f64::max);
        if misaligned > 0.35 {
            assert!(
                o.centre.velocity.norm() < 1e-12,
                "base moved before the wheels turned"
            );
            assert!(o.status.reactions.waiting_for_steering);
        } else if aligned_at.is_none() {
            aligned_at = Some(o.time);
        }
    }
    let t = aligned_at.expect("wheels aligned");
    assert!(t >= (PI / 2.0 - 0.35) / 3.0 - DT, "aligned too early: {t}");
    let last = r.outputs.last().unwrap();
    assert!((last.centre.twist.vy - 0.3).abs() < 1e-9);
}

#[test]
fn reverse_spin_instead_of_a_half_turn_and_heading_kept_at_rest() {
    let terrain = Terrain::default();
    let r = run(&terrain, 6.0, |t| {
        if t < 2.0 {
            drive(0.3, 0.0, 0.0)
        } else if t < 4.0 {
            drive(-0.3, 0.0, 0.0)
        } else {
            LocomotionCommand::stop()
        }
    });
    for o in &r.outputs {
        for f in &o.feet {
            assert!(
                f.steering_yaw.abs() < 1e-12,
                "wheels never turn to drive backward"
            );
        }
    }
    let back = r
        .outputs
        .iter()
        .find(|o| (o.time - 3.5).abs() < 1e-9)
        .unwrap();
    assert!(back
        .feet
        .iter()
        .all(|f| (f.rolling_speed + 0.3).abs() < 1e-9));
    let last = r.outputs.last().unwrap();
    assert!(last.centre.velocity.norm() < 1e-12);
    assert!(last.feet.iter().all(|f| f.steering_yaw.abs() < 1e-12));
}

#[test]
fn support_shape_changes_while_driving_eq4_with_leg_velocity() {
    let terrain = Terrain::default();
    let narrow = Stance {
        length_scale: 1.2,
        width_scale: 0.8,
    };
    let r = run(&terrain, 8.0, |t| LocomotionCommand {
        stance: if t > 2.0 { narrow } else { Stance::NOMINAL },
        ..drive(0.3, 0.0, 0.2)
    });
    // ṙ_i = ṙ_0 + ω × l_i + l̇_i: the residual of the first two terms is R(θ) l̇_i, whose
    // integral is the change of l_i in the heading frame.
    let mut moved = false;
    for w in r.outputs.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        for leg in 0..4 {
            let la = a.feet[leg].position - a.centre.position;
            let lb = b.feet[leg].position - b.centre.position;
            let rot = |l: Vector3<f64>, yaw: f64| {
                let (s, c) = yaw.sin_cos();
                nalgebra::Vector2::new(c * l.x + s * l.y, -s * l.x + c * l.y)
            };
            let dl = (rot(lb, b.centre.yaw) - rot(la, a.centre.yaw)) / DT;
            let c = &b.centre;
            let l = lb;
            let expect = c.velocity + Vector3::new(-c.yaw_rate * l.y, c.yaw_rate * l.x, 0.0);
            let resid = b.feet[leg].velocity - expect;
            let (s, co) = c.yaw.sin_cos();
            let ldot =
                nalgebra::Vector2::new(co * resid.x + s * resid.y, -s * resid.x + co * resid.y);
            assert!(
                (ldot - dl).norm() < 2e-3,
                "l̇ at {}: {ldot:?} vs {dl:?}",
                b.time
            );
            moved |= ldot.norm() > 0.01;
        }
    }
    assert!(moved, "the support shape changed");
    let last = r.outputs.last().unwrap();
    let lf = last.feet[0].position - last.centre.position;
    assert!((lf.norm() - (0.3f64.powi(2) + (0.8 * 0.222f64).powi(2)).sqrt()).abs() < 1e-6);
    assert!(r.kinematics_ok);
}

#[test]
fn stance_breaking_eq2_is_rejected() {
    let terrain = Terrain::default();
    let r = run(&terrain, 2.0, |_| LocomotionCommand {
        stance: Stance {
            length_scale: 0.2,
            width_scale: 0.2,
        },
        ..drive(0.2, 0.0, 0.0)
    });
    assert!(r.outputs.iter().all(|o| o.status.reactions.stance_rejected));
    assert!(r.kinematics_ok);
}

#[test]
fn commands_beyond_the_limits_are_clamped() {
    let terrain = Terrain::default();
    let r = run(&terrain, 4.0, |_| drive(5.0, 0.0, 9.0));
    let last = r.outputs.last().unwrap();
    assert!(last.status.reactions.command_clamped);
    assert!(last.centre.twist.vx <= 1.0 + 1e-12 && last.centre.twist.omega <= 1.0 + 1e-12);
    // Acceleration limits on the way: 0.5 m/s², 1 rad/s².
    for w in r.outputs.windows(2) {
        let (a, b) = (w[0].centre.twist, w[1].centre.twist);
        assert!((b.vx - a.vx).hypot(b.vy - a.vy) <= 0.5 * DT * (1.0 + 1e-9));
        assert!((b.omega - a.omega).abs() <= 1.0 * DT * (1.0 + 1e-9));
    }
}
