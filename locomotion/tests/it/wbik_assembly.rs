//! The whole-body IK QP (paper Eq. 14) as assembled from the tasks of Table I, solved by clarabel:
//! what the QP asks for is what the tasks mean.

use crate::wbik_common;

use hylo_locomotion::wbik::{
    build_ik_problem, IkProblem, IkTargets, WholeBodyIkModel, WholeBodyIkSettings,
};
use hylo_robot::{Kinematics, Placements};
use nalgebra::{UnitQuaternion, Vector3};
use wbik_common::{clarabel_solve, pholus_resolved};

const DT: f64 = 0.005;

fn targets_at_rest<P: Placements>(fk: &P, model: &WholeBodyIkModel, radius: f64) -> IkTargets {
    let mut t = IkTargets::new(model.n_legs());
    t.com_position = fk.com();
    t.pelvis_orientation = UnitQuaternion::identity();
    for (i, leg) in model.legs().iter().enumerate() {
        let hub = fk.frame_pose(leg.hub).translation.vector;
        t.feet[i].position = hub;
        t.feet[i].support = true;
        t.feet[i].ground_normal = Vector3::z();
        let _ = radius;
    }
    t
}

#[test]
fn standing_still_asks_for_no_motion_of_base_and_legs() {
    let (kin, desc) = pholus_resolved();
    let model = WholeBodyIkModel::new(&kin, &desc, WholeBodyIkSettings::default()).unwrap();
    let mut ws = kin.new_workspace();
    let q = desc.home.clone();
    let fk = kin.forward_kinematics(&mut ws, &q).unwrap();
    let targets = targets_at_rest(&fk, &model, desc.wheel_radius);
    let mut p = IkProblem::new(&model);
    build_ik_problem(&model, &mut p, &fk, &targets, DT);
    let (ok, v) = clarabel_solve(&p);
    assert!(ok);
    // Targets equal the current state: nothing should move (the home posture is the current one).
    let worst = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(worst < 1e-6, "largest velocity {worst}");
    assert!(p.equality_residual(&v) < 1e-9);
    assert!(p.objective(&v).abs() < 1e-9);
}

#[test]
fn driving_forward_spins_the_wheels_at_speed_over_radius() {
    let (kin, desc) = pholus_resolved();
    let model = WholeBodyIkModel::new(&kin, &desc, WholeBodyIkSettings::default()).unwrap();
    let mut ws = kin.new_workspace();
    let q = desc.home.clone();
    let fk = kin.forward_kinematics(&mut ws, &q).unwrap();
    let mut targets = targets_at_rest(&fk, &model, desc.wheel_radius);
    let speed = 0.5;
    targets.com_velocity = Vector3::new(speed, 0.0, 0.0);
    for f in targets.feet.iter_mut() {
        f.velocity = Vector3::new(speed, 0.0, 0.0);
        f.rolling_speed = speed;
        f.heading = 0.0;
    }
    let mut p = IkProblem::new(&model);
    build_ik_problem(&model, &mut p, &fk, &targets, DT);
    let (ok, v) = clarabel_solve(&p);
    assert!(ok);
    assert!((v[0] - speed).abs() < 1e-6, "base vx {} v {:?}", v[0], &v);
    assert!(v[1].abs() < 1e-6 && v[2].abs() < 1e-6);
    for leg in model.legs() {
        let spin = v[leg.wheel_v];
        assert!(
            (spin - speed / desc.wheel_radius).abs() < 1e-5,
            "{}: spin {spin}",
            leg.name
        );
    }
    assert!(p.equality_residual(&v) < 1e-9);
    // Every other joint stays put.
    for (i, x) in v.iter().enumerate().skip(6) {
        if !desc.is_wheel_v(i) {
            assert!(x.abs() < 1e-6, "joint v[{i}] = {x}");
        }
    }
}

#[test]
fn a_sideways_foot_velocity_cannot_slip_the_wheel() {
    // A supporting wheel heading +x asked to move sideways: the rolling constraint forbids lateral
    // slip, so the hub's lateral speed stays (nearly) zero whatever the foot task wants.
    let (kin, desc) = pholus_resolved();
    let model = WholeBodyIkModel::new(&kin, &desc, WholeBodyIkSettings::default()).unwrap();
    let mut ws = kin.new_workspace();
    let q = desc.home.clone();
    let fk = kin.forward_kinematics(&mut ws, &q).unwrap();
    let mut targets = targets_at_rest(&fk, &model, desc.wheel_radius);
    for f in targets.feet.iter_mut() {
        f.velocity = Vector3::new(0.0, 0.3, 0.0);
    }
    let mut p = IkProblem::new(&model);
    build_ik_problem(&model, &mut p, &fk, &targets, DT);
    let (ok, v) = clarabel_solve(&p);
    assert!(ok);
    assert!(p.equality_residual(&v) < 1e-9);
    assert!(v[1].abs() < 0.05, "base vy {}", v[1]);
}

#[test]
fn joint_limits_become_velocity_bounds_over_one_tick() {
    let (kin, desc) = pholus_resolved();
    let model = WholeBodyIkModel::new(&kin, &desc, WholeBodyIkSettings::default()).unwrap();
    let mut ws = kin.new_workspace();
    let mut q = desc.home.clone();
    // Put the LF knee 2 mrad inside its upper limit (margin 10 mrad: it must move back).
    let knee = kin.joint_id("knee_pitch_lf").unwrap();
    let lim = kin.joint_limits(knee);
    q[kin.joint_idx_q(knee)] = lim.upper - 0.002;
    let fk = kin.forward_kinematics(&mut ws, &q).unwrap();
    let targets = targets_at_rest(&fk, &model, desc.wheel_radius);
    let mut p = IkProblem::new(&model);
    build_ik_problem(&model, &mut p, &fk, &targets, DT);
    let i = kin.joint_idx_v(knee);
    assert!(p.ub[i] < 0.0, "ub {}", p.ub[i]);
    assert!(p.lb[i] <= p.ub[i]);
    for i in 0..model.nv() {
        assert!(p.lb[i] <= p.ub[i], "bounds of v[{i}]");
    }
    let (ok, v) = clarabel_solve(&p);
    assert!(ok);
    assert!(v[i] <= p.ub[i] + 1e-9);
}
