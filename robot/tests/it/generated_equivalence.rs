//! The generated Pholus kinematics agree with the runtime kinematics of the same URDF to 1e-12 at
//! 1,000 random configurations (frame poses and Jacobians, CoM and its Jacobian, joint axes and
//! origins), share their model facts, and their Jacobians agree with finite differences to 1e-6.

use crate::common;

use hylo_robot::{FrameId, JointId, Kinematics, PholusModel, Placements};
use nalgebra::DMatrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const TOL: f64 = 1e-12;

#[test]
fn model_facts_match() {
    let runtime = common::pholus();
    let generated = PholusModel;
    assert_eq!(Kinematics::name(&generated), runtime.name());
    assert_eq!(
        (generated.nq(), generated.nv(), generated.dof()),
        (runtime.nq(), runtime.nv(), runtime.dof())
    );
    assert_eq!(generated.base(), runtime.base());
    assert!((generated.total_mass() - runtime.total_mass()).abs() < 1e-12);
    for j in 0..runtime.dof() {
        let id = JointId::new(j);
        assert_eq!(
            generated.joint_name(id),
            Kinematics::joint_name(&runtime, id)
        );
        assert_eq!(
            generated.joint_kind(id),
            Kinematics::joint_kind(&runtime, id)
        );
        assert_eq!(
            generated.joint_limits(id),
            Kinematics::joint_limits(&runtime, id)
        );
        assert_eq!(generated.joint_idx_q(id), runtime.joint(id).idx_q);
        assert_eq!(generated.joint_idx_v(id), runtime.joint(id).idx_v);
    }
    let names: Vec<&str> = (0..generated.frame_count())
        .map(|f| generated.frame_name(FrameId::new(f)))
        .collect();
    assert_eq!(
        names,
        [
            "pelvis",
            "torso",
            "wheel_hub_lf",
            "wheel_hub_rf",
            "wheel_hub_lh",
            "wheel_hub_rh",
            "imu"
        ]
    );
    assert_eq!(generated.frame_id("wheel_hub_rh"), Some(FrameId::new(5)));
    assert_eq!(
        generated.frame_id("thigh_lf"),
        None,
        "the generated model only places its own frames"
    );
}

#[test]
fn generated_equals_runtime_at_1000_random_configurations() {
    let runtime = common::pholus();
    let generated = PholusModel;
    let nv = runtime.nv();
    let frames: Vec<(FrameId, FrameId)> = (0..generated.frame_count())
        .map(|f| {
            let g = FrameId::new(f);
            (
                g,
                Kinematics::frame_id(&runtime, generated.frame_name(g)).unwrap(),
            )
        })
        .collect();
    let mut ws_r = runtime.new_workspace();
    let mut ws_g = generated.new_workspace();
    let (mut jr, mut jg) = (
        DMatrix::zeros(6, nv),
        DMatrix::from_element(6, nv, f64::NAN),
    );
    let (mut cr, mut cg) = (
        DMatrix::zeros(3, nv),
        DMatrix::from_element(3, nv, f64::NAN),
    );
    let mut rng = ChaCha8Rng::seed_from_u64(2020);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        let q = common::random_configuration(&runtime, &mut rng);
        let fr = runtime.forward_kinematics(&mut ws_r, q.as_slice()).unwrap();
        let fg = generated
            .forward_kinematics(&mut ws_g, q.as_slice())
            .unwrap();
        let mut check = |what: &str, e: f64| {
            worst = worst.max(e);
            assert!(e <= TOL, "{what}: {e:e}");
        };
        check(
            "q",
            (nalgebra::DVector::from_column_slice(fr.q())
                - nalgebra::DVector::from_column_slice(fg.q()))
            .amax(),
        );
        for &(g, r) in &frames {
            let (pg, pr) = (fg.frame_pose(g), fr.frame_pose(r));
            check(
                "frame position",
                (pg.translation.vector - pr.translation.vector).amax(),
            );
            check(
                "frame rotation",
                (pg.rotation.matrix() - pr.rotation.matrix()).amax(),
            );
            fg.frame_jacobian(g, jg.as_view_mut());
            fr.frame_jacobian(r, jr.as_view_mut());
            check("frame Jacobian", (&jg - &jr).amax());
        }
        check("CoM", (fg.com() - fr.com()).amax());
        fg.com_jacobian(cg.as_view_mut());
        fr.com_jacobian(cr.as_view_mut());
        check("CoM Jacobian", (&cg - &cr).amax());
        for j in 0..runtime.dof() {
            let id = JointId::new(j);
            check(
                "joint axis",
                (fg.joint_axis(id).into_inner() - fr.joint_axis(id).into_inner()).amax(),
            );
            check(
                "joint origin",
                (fg.joint_origin(id) - fr.joint_origin(id)).amax(),
            );
        }
    }
    println!("largest generated - runtime difference over 1000 configurations: {worst:e}");
}

#[test]
fn generated_jacobians_match_finite_differences() {
    let generated = PholusModel;
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..50 {
        let q = common::random_configuration(&generated, &mut rng);
        common::check_jacobians_fd(&generated, &q, 1e-6);
    }
}

#[test]
fn generated_refuses_bad_configurations_and_keeps_its_state() {
    let generated = PholusModel;
    let mut ws = generated.new_workspace();
    let mut q = vec![0.0; generated.nq()];
    hylo_robot::neutral_configuration(&generated, &mut q);
    generated.forward_kinematics(&mut ws, &q).unwrap();
    let before = ws.clone();
    let mut bad = q.clone();
    bad[20] = f64::NAN;
    assert_eq!(
        generated.forward_kinematics(&mut ws, &bad).unwrap_err(),
        hylo_robot::StateError::NonFinite { index: 20 }
    );
    let mut bad = q.clone();
    bad[6] = 0.5;
    assert!(matches!(
        generated.forward_kinematics(&mut ws, &bad),
        Err(hylo_robot::StateError::QuaternionNorm { .. })
    ));
    // The workspace still holds the last good configuration's placements.
    assert!(ws == before);
}
