//! `integrate`, `difference` and `neutral_configuration`: the one implementation of the
//! configuration-space conventions (world-frame base velocity, left-multiplied rotation).

use crate::common;

use hylo_robot::{
    difference, integrate, neutral_configuration, BaseKind, Kinematics, LoadSettings, PholusModel,
    Placements, RobotModel, StateError,
};
use nalgebra::{DVector, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn quat(q: &DVector<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[6], q[3], q[4], q[5]))
}

#[test]
fn neutral_configuration_layout() {
    let model = PholusModel;
    let mut q = vec![1.0; model.nq()];
    neutral_configuration(&model, &mut q);
    assert_eq!(
        &q[..7],
        &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        "base at the origin, quaternion (x y z w) = (0 0 0 1)"
    );
    assert!(q[7..].iter().all(|&x| x == 0.0));
}

#[test]
fn integrate_follows_the_documented_rule() {
    let model = PholusModel;
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..100 {
        let q = common::random_configuration(&model, &mut rng);
        let v = DVector::from_fn(model.nv(), |_, _| rng.gen_range(-2.0..2.0));
        let dt = rng.gen_range(0.0..0.1);
        let mut out = DVector::zeros(model.nq());
        integrate(&model, q.as_slice(), v.as_slice(), dt, out.as_mut_slice()).unwrap();
        // Position: p + ṗ dt (world frame).
        for i in 0..3 {
            assert!((out[i] - (q[i] + v[i] * dt)).abs() < 1e-15);
        }
        // Orientation: R⁺ = exp(ω dt) R, world-frame ω, left-multiplied.
        let expected =
            UnitQuaternion::from_scaled_axis(Vector3::new(v[3], v[4], v[5]) * dt) * quat(&q);
        assert!(quat(&out).angle_to(&expected) < 1e-13);
        assert!((out.rows(3, 4).norm() - 1.0).abs() < 1e-15);
        // Joints, continuous ones included: q + q̇ dt.
        for j in 7..model.nq() {
            assert!((out[j] - (q[j] + v[j - 1] * dt)).abs() < 1e-14);
        }
    }
}

#[test]
fn world_frame_angular_velocity_is_what_the_kinematics_see() {
    // Turning the base about the world z axis moves the pelvis frame's x axis about world z,
    // whatever the base orientation.
    let model = PholusModel;
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let q = common::random_configuration(&model, &mut rng);
    let mut v = DVector::zeros(model.nv());
    v[5] = 1.0;
    let mut q2 = DVector::zeros(model.nq());
    integrate(&model, q.as_slice(), v.as_slice(), 0.3, q2.as_mut_slice()).unwrap();
    let pelvis = model.frame_id("pelvis").unwrap();
    let (mut w1, mut w2) = (model.new_workspace(), model.new_workspace());
    let r1 = *model
        .forward_kinematics(&mut w1, q.as_slice())
        .unwrap()
        .frame_pose(pelvis)
        .rotation
        .matrix();
    let r2 = *model
        .forward_kinematics(&mut w2, q2.as_slice())
        .unwrap()
        .frame_pose(pelvis)
        .rotation
        .matrix();
    let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3);
    assert!((r2 - rz.matrix() * r1).amax() < 1e-14);
}

#[test]
fn difference_inverts_integrate() {
    for model in [
        common::pholus(),
        RobotModel::from_urdf_file_with(
            common::pholus_urdf(),
            &LoadSettings {
                base: BaseKind::Fixed,
                ..Default::default()
            },
        )
        .unwrap(),
    ] {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for _ in 0..200 {
            let q0 = common::random_configuration(&model, &mut rng);
            let mut v = DVector::from_fn(model.nv(), |_, _| rng.gen_range(-1.0..1.0));
            if model.base() == BaseKind::Floating {
                // Keep the rotation angle below π so that log(exp(ω)) = ω.
                let w = Vector3::new(v[3], v[4], v[5]);
                if w.norm() > 3.0 {
                    v.rows_mut(3, 3).scale_mut(3.0 / w.norm());
                }
            }
            let mut q1 = DVector::zeros(model.nq());
            integrate(&model, q0.as_slice(), v.as_slice(), 1.0, q1.as_mut_slice()).unwrap();
            let mut back = DVector::zeros(model.nv());
            difference(&model, q0.as_slice(), q1.as_slice(), back.as_mut_slice()).unwrap();
            assert!((&back - &v).amax() < 1e-12, "{}", (&back - &v).amax());
            // And integrate(q0, difference(q0, q1), 1) = q1, whatever q1.
            let q1 = common::random_configuration(&model, &mut rng);
            difference(&model, q0.as_slice(), q1.as_slice(), back.as_mut_slice()).unwrap();
            let mut again = DVector::zeros(model.nq());
            integrate(
                &model,
                q0.as_slice(),
                back.as_slice(),
                1.0,
                again.as_mut_slice(),
            )
            .unwrap();
            if model.base() == BaseKind::Floating {
                assert!(quat(&again).angle_to(&quat(&q1)) < 1e-12);
                assert!((again.rows(0, 3) - q1.rows(0, 3)).amax() < 1e-12);
                assert!((again.rows(7, model.dof()) - q1.rows(7, model.dof())).amax() < 1e-12);
            } else {
                assert!((&again - &q1).amax() < 1e-12);
            }
        }
    }
}

#[test]
fn continuous_joints_are_not_wrapped() {
    let model = PholusModel;
    let wheel = model.joint_idx_q(model.joint_id("wheel_lf").unwrap());
    let mut q0 = vec![0.0; model.nq()];
    neutral_configuration(&model, &mut q0);
    let mut q1 = q0.clone();
    q1[wheel] = 10.0;
    let mut v = vec![0.0; model.nv()];
    difference(&model, &q0, &q1, &mut v).unwrap();
    assert_eq!(v[wheel - 1], 10.0);
}

#[test]
fn bad_input_is_refused_and_outputs_untouched() {
    let model = PholusModel;
    let mut q = vec![0.0; model.nq()];
    neutral_configuration(&model, &mut q);
    let v = vec![0.1; model.nv()];
    let mut out = vec![7.0; model.nq()];
    assert_eq!(
        integrate(&model, &q, &v, -0.1, &mut out),
        Err(StateError::TimeStep { dt: -0.1 })
    );
    assert!(matches!(
        integrate(&model, &q, &v, f64::NAN, &mut out),
        Err(StateError::TimeStep { .. })
    ));
    let mut bad_v = v.clone();
    bad_v[9] = f64::INFINITY;
    assert_eq!(
        integrate(&model, &q, &bad_v, 0.1, &mut out),
        Err(StateError::NonFinite { index: 9 })
    );
    let mut bad_q = q.clone();
    bad_q[3] = 0.7;
    bad_q[6] = 0.7;
    assert!(matches!(
        integrate(&model, &bad_q, &v, 0.1, &mut out),
        Err(StateError::QuaternionNorm { .. })
    ));
    assert!(out.iter().all(|&x| x == 7.0), "out untouched on error");
    let mut dv = vec![7.0; model.nv()];
    assert!(difference(&model, &q, &bad_q, &mut dv).is_err());
    assert!(dv.iter().all(|&x| x == 7.0));
    // A quaternion within the tolerance is normalised, not refused.
    let mut near = q.clone();
    near[6] = 1.0 + 1e-5;
    integrate(&model, &near, &v, 0.1, &mut out).unwrap();
    assert!((out[3..7].iter().map(|x| x * x).sum::<f64>().sqrt() - 1.0).abs() < 1e-15);
    // Forward kinematics refuses too, naming the coordinate.
    let mut ws = model.new_workspace();
    let mut nan_q = q.clone();
    nan_q[40] = f64::NAN;
    assert_eq!(
        model.forward_kinematics(&mut ws, &nan_q).unwrap_err(),
        StateError::NonFinite { index: 40 }
    );
    let runtime = common::pholus();
    let mut rws = runtime.new_workspace();
    runtime.forward_kinematics(&mut rws, &q).unwrap();
    let before = rws.clone();
    assert_eq!(
        runtime.forward_kinematics(&mut rws, &nan_q).unwrap_err(),
        StateError::NonFinite { index: 40 }
    );
    assert!(matches!(
        runtime.forward_kinematics(&mut rws, &bad_q),
        Err(StateError::QuaternionNorm { .. })
    ));
    assert!(
        rws == before,
        "a refused configuration leaves the workspace as it was"
    );
}
