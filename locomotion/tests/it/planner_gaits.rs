//! Walking (paper Eqs. 5-6) and moonwalk (paper Eq. 9).
use crate::planner_support;

use hylo_dynamics::Terrain;
use hylo_locomotion::footstep::{LocomotionCommand, MotionMode, PlannerSettings};
use planner_support::*;

fn period() -> f64 {
    let s = PlannerSettings::default();
    s.swing_time + s.stance_time
}

#[test]
fn walking_supporting_feet_are_stationary_and_the_gait_is_periodic() {
    let terrain = Terrain::default();
    let r = run(&terrain, 20.0, |_| {
        LocomotionCommand::new(MotionMode::Walk, 0.08, 0.0, 0.0)
    });
    for o in &r.outputs {
        for f in o.feet.iter().filter(|f| f.in_contact) {
            assert_eq!(f.velocity.norm(), 0.0, "Eq. 5: supporting feet stationary");
        }
        assert!(o.feet.iter().filter(|f| !f.in_contact).count() <= 1);
    }
    // Eq. 5: ṙ_i(t) = ṙ_i(t − T) once the speed is steady.
    let per = (period() / DT).round() as usize;
    let start = (12.0 / DT) as usize;
    for k in start..r.outputs.len() {
        for leg in 0..4 {
            let a = r.outputs[k].feet[leg].velocity;
            let b = r.outputs[k - per].feet[leg].velocity;
            assert!(
                (a - b).norm() < 1e-9,
                "periodicity at {}: leg {leg} {a:?} vs {b:?}",
                r.outputs[k].time
            );
        }
    }
    // Lift sequence LF → RH → RF → LH.
    let first: Vec<f64> = (0..4).map(|l| swings(&r, l)[0].0).collect();
    assert!(first[0] < first[3] && first[3] < first[1] && first[1] < first[2]);
    // Swings clear the ground.
    let top = r
        .outputs
        .iter()
        .flat_map(|o| o.feet.iter().map(|f| f.position.z))
        .fold(0.0, f64::max);
    assert!(top > 0.04);
    let last = r.outputs.last().unwrap();
    assert!(
        last.centre.position.x > 1.0,
        "walked {}",
        last.centre.position.x
    );
    assert!(r.kinematics_ok);
}

#[test]
fn walking_stops_stepping_when_the_command_is_zero() {
    let terrain = Terrain::default();
    let r = run(&terrain, 10.0, |_| {
        LocomotionCommand::new(MotionMode::Walk, 0.0, 0.0, 0.0)
    });
    assert_eq!(max_swinging(&r), 0);
}

#[test]
fn moonwalk_net_displacement_of_every_foot_is_zero_each_period() {
    let terrain = Terrain::default();
    let r = run(&terrain, 20.0, |_| {
        LocomotionCommand::new(MotionMode::Moonwalk, 0.06, 0.0, 0.0)
    });
    let per = (period() / DT).round() as usize;
    // From the gait clock's origin (mode entry + start delay) plus one period, every leg is in
    // its periodic regime: r_i(t + T) − r_i(t) = ∫ ṙ_i dt over the period.
    let s = PlannerSettings::default();
    let t0 = ((s.gait_start_delay + period()) / DT).round() as usize;
    let mut k = t0;
    let mut periods = 0;
    while k + per < r.outputs.len() {
        for leg in 0..4 {
            let a = r.outputs[k].feet[leg].position;
            let b = r.outputs[k + per].feet[leg].position;
            assert!((a - b).norm() < 1e-9, "leg {leg} moved {:?}", b - a);
        }
        periods += 1;
        k += per;
    }
    assert!(periods >= 4);
    for o in &r.outputs {
        assert!(o.centre.velocity.norm() == 0.0 && o.centre.position.norm() == 0.0);
    }
    // Each leg swung forward and rolled back (negative forward velocity while supporting).
    for leg in 0..4 {
        assert!(swings(&r, leg).len() >= 4);
        assert!(r
            .outputs
            .iter()
            .any(|o| o.feet[leg].in_contact && o.feet[leg].velocity.x < -0.01));
        assert!(r
            .outputs
            .iter()
            .any(|o| !o.feet[leg].in_contact && o.feet[leg].velocity.x > 0.01));
    }
}

#[test]
fn mode_changes_do_not_jump() {
    let terrain = Terrain::default();
    let r = run(&terrain, 40.0, |t| {
        let m = if t < 5.0 {
            MotionMode::Drive
        } else if t < 15.0 {
            MotionMode::Walk
        } else if t < 20.0 {
            MotionMode::HybridCrossing
        } else if t < 30.0 {
            MotionMode::Moonwalk
        } else {
            MotionMode::Drive
        };
        LocomotionCommand::new(m, 0.08, 0.0, 0.0)
    });
    let mut modes = Vec::new();
    for w in r.outputs.windows(2) {
        for leg in 0..4 {
            let dp = (w[1].feet[leg].position - w[0].feet[leg].position).norm();
            let dv = (w[1].feet[leg].velocity - w[0].feet[leg].velocity).norm();
            // A foot moves at most ~1.6 m/s (the first walking cycle after driving catches up
            // with strides of up to 0.43 m, covered in swing_xy_fraction 0.85 of a 0.6 s quintic
            // swing: 1.57 m/s at the peak); a jump would be a step change far beyond that.
            assert!(dp < 2.0 * DT, "position jump {dp} at {}", w[1].time);
            assert!(dv < 0.05, "velocity jump {dv} at {}", w[1].time);
        }
        if modes.last() != Some(&w[1].status.mode) {
            modes.push(w[1].status.mode);
        }
    }
    assert_eq!(
        modes,
        [
            MotionMode::Drive,
            MotionMode::Walk,
            MotionMode::HybridCrossing,
            MotionMode::Moonwalk,
            MotionMode::Drive
        ]
    );
}
