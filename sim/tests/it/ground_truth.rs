//! MuJoCo's state and kinematics against hylo-robot's kinematics at the same (q, v): the ground
//! truth conversions (quaternion order, free-joint angular velocity frame, joint order) are right.

use crate::common;

use hylo_robot::{Kinematics, Placements};
use hylo_sim::{Scene, SimSettings};
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A random configuration within the joint limits and a random velocity.
fn random_state(model: &hylo_robot::RobotModel, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>) {
    let mut q = vec![0.0; model.nq()];
    q[0] = rng.gen_range(-2.0..2.0);
    q[1] = rng.gen_range(-2.0..2.0);
    q[2] = rng.gen_range(0.5..1.5);
    let rot = UnitQuaternion::from_euler_angles(
        rng.gen_range(-0.5..0.5),
        rng.gen_range(-0.5..0.5),
        rng.gen_range(-3.1..3.1),
    );
    q[3] = rot.i;
    q[4] = rot.j;
    q[5] = rot.k;
    q[6] = rot.w;
    for j in 0..model.dof() {
        let lim = model.joint_limits(hylo_robot::JointId::new(j));
        let (lo, hi) = if lim.lower.is_finite() {
            (lim.lower, lim.upper)
        } else {
            (-10.0, 10.0)
        };
        q[7 + j] = rng.gen_range(lo..hi);
    }
    let v: Vec<f64> = (0..model.nv()).map(|_| rng.gen_range(-1.0..1.0)).collect();
    (q, v)
}

#[test]
fn ground_truth_poses_com_and_velocities_match_hylo_kinematics() {
    let model = common::pholus_model();
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let names = common::names(&model);
    assert_eq!(
        sim.joint_names().collect::<Vec<_>>(),
        names.iter().map(String::as_str).collect::<Vec<_>>()
    );
    let mass: f64 = sim.mj_model().body_mass().iter().sum();
    assert!(
        (mass - model.total_mass()).abs() < 1e-9,
        "MuJoCo mass {mass}, hylo {}",
        model.total_mass()
    );

    let mut ws = model.new_workspace();
    let mut jac = DMatrix::zeros(6, model.nv());
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut compared_frames = 0;
    for _ in 0..50 {
        let (q, v) = random_state(&model, &mut rng);
        sim.set_state(&q, &v).unwrap();
        let gt = sim.ground_truth().clone();
        // Round trip in hylo's conventions (the quaternion exactly, not just up to sign).
        for (i, (a, b)) in gt.q.iter().zip(&q).enumerate() {
            assert!((a - b).abs() < 1e-12, "q[{i}]: {a} vs {b}");
        }
        for (i, (a, b)) in gt.v.iter().zip(&v).enumerate() {
            assert!((a - b).abs() < 1e-12, "v[{i}]: {a} vs {b}");
        }

        let fk = model.forward_kinematics(&mut ws, &q).unwrap();
        // Every link's pose.
        for f in 0..model.frame_count() {
            let frame = hylo_robot::FrameId::new(f);
            let name = model.frame_name(frame);
            let Some(link) = sim.link_id(name) else {
                continue;
            };
            let hylo = fk.frame_pose(frame);
            let mj = sim.link_pose(link);
            let dp = (hylo.translation.vector - mj.translation.vector).norm();
            let dr = (hylo.rotation.matrix() - mj.rotation.to_rotation_matrix().matrix()).norm();
            assert!(
                dp < 1e-9 && dr < 1e-9,
                "frame {name}: position error {dp:.2e}, rotation error {dr:.2e}"
            );
            compared_frames += 1;
        }
        // CoM.
        assert!(
            (fk.com() - gt.com).norm() < 1e-9,
            "CoM {} vs {}",
            fk.com(),
            gt.com
        );
        // Wheel centres and hub velocities against the hub frames and their Jacobians.
        let vv = DVector::from_column_slice(&v);
        for leg in ["lf", "rf", "lh", "rh"] {
            let hub = model.frame_id(&format!("wheel_hub_{leg}")).unwrap();
            let wheel = sim
                .joint_names()
                .position(|n| n == format!("wheel_{leg}"))
                .unwrap();
            let w = (0..sim.wheel_count())
                .find(|&w| sim.wheel_joint(w) == wheel)
                .unwrap();
            let p = fk.frame_pose(hub).translation.vector;
            assert!(
                (gt.wheel_centers[w] - p).norm() < 1e-9,
                "wheel centre {leg}"
            );
            fk.frame_jacobian(hub, jac.as_view_mut());
            let twist = &jac * &vv;
            let (lin, ang) = sim.link_velocity(sim.link_id(&format!("wheel_hub_{leg}")).unwrap());
            let lin_h = Vector3::new(twist[0], twist[1], twist[2]);
            let ang_h = Vector3::new(twist[3], twist[4], twist[5]);
            assert!(
                (lin - lin_h).norm() < 1e-9,
                "hub {leg} velocity {lin} vs {lin_h}"
            );
            assert!(
                (ang - ang_h).norm() < 1e-9,
                "hub {leg} angular velocity {ang} vs {ang_h}"
            );
        }
        // The base: MuJoCo's root body velocity in the world frame equals v[0..6].
        let (lin, ang) = sim.link_velocity(sim.link_id("pelvis").unwrap());
        assert!((lin - Vector3::new(v[0], v[1], v[2])).norm() < 1e-9);
        assert!((ang - Vector3::new(v[3], v[4], v[5])).norm() < 1e-9);
    }
    assert!(
        compared_frames >= 50 * 40,
        "compared only {compared_frames} frames"
    );
}

#[test]
fn noiseless_sensors_match_the_ground_truth() {
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let dof = sim.dof();
    let hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let mut vel = vec![0.0; dof];
    for w in 0..sim.wheel_count() {
        vel[sim.wheel_joint(w)] = 3.0;
    }
    // The IMU link of Pholus is `imu`, fixed to the pelvis with identity offset.
    assert_eq!(sim.imu_link(), "imu");
    let _ = sim.set_command(&hold, &vel).unwrap();
    for k in 0..1500 {
        sim.step();
        if k % 100 != 99 {
            continue;
        }
        let gt = sim.ground_truth().clone();
        let s = sim.sensors().clone();
        assert_eq!(s.time, gt.time);
        let rot = gt.base.rotation;
        assert!(s.imu.orientation.angle_to(&rot) < 1e-9);
        let w_body = rot.inverse() * Vector3::new(gt.v[3], gt.v[4], gt.v[5]);
        assert!(
            (s.imu.angular_velocity - w_body).norm() < 1e-9,
            "gyro {} vs {}",
            s.imu.angular_velocity,
            w_body
        );
        for j in 0..dof {
            assert_eq!(s.joint_position[j], gt.q[7 + j]);
            assert_eq!(s.joint_velocity[j], gt.v[6 + j]);
        }
    }
    // At rest the accelerometer measures the reaction to gravity, in the IMU frame.
    let zero = vec![0.0; dof];
    let hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let _ = sim.set_command(&hold, &zero).unwrap();
    sim.step_n(3000);
    // (a reading is the mean since the previous one: leave the braking out of it)
    let _ = sim.sensors();
    sim.step_n(100);
    let rot = sim.ground_truth().base.rotation;
    let acc = sim.sensors().imu.linear_acceleration;
    let expected = rot.inverse() * Vector3::new(0.0, 0.0, hylo_dynamics::STANDARD_GRAVITY);
    assert!(
        (acc - expected).norm() < 0.05,
        "accelerometer {acc} at rest, expected {expected}"
    );
}

#[test]
fn sensor_noise_is_seeded_and_has_the_set_size() {
    let settings = SimSettings {
        noise: hylo_sim::SensorNoise::typical(),
        seed: 3,
        ..Default::default()
    };
    let mut a = common::pholus(&Scene::flat(), &settings);
    let mut b = common::pholus(&Scene::flat(), &settings);
    let mut errors = Vec::new();
    for _ in 0..500 {
        a.step();
        b.step();
        let sa = a.sensors().clone();
        assert_eq!(&sa, b.sensors(), "same seed, same readings");
        let dof = a.dof();
        let gt = a.ground_truth();
        errors.extend((0..dof).map(|j| sa.joint_position[j] - gt.q[7 + j]));
    }
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    let set = settings.noise.joint_position;
    assert!(
        (rms - set).abs() < 0.05 * set,
        "encoder noise RMS {rms:.3e}, set {set:.3e}"
    );
}

/// The accelerometer reports the mean specific force over the steps between two readings: its
/// world-frame reading minus gravity is the base's velocity change over the interval divided by
/// it (an IMU's delta-velocity output), however much the contacts ring in between. Sampled once
/// per interval instead, the ringing of four stiff wheel contacts aliased into biases of metres
/// per second squared.
#[test]
fn the_accelerometer_reports_the_mean_over_the_interval_since_the_last_reading() {
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let dof = sim.dof();
    let hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let mut vel = vec![0.0; dof];
    let h = sim.timestep();
    let _ = sim.set_command(&hold, &vel).unwrap();
    sim.step_n(500);
    // drive off from rest: the base accelerates, the contacts ring
    for w in 0..sim.wheel_count() {
        vel[sim.wheel_joint(w)] = 4.0;
    }
    let _ = sim.set_command(&hold, &vel).unwrap();
    let _ = sim.sensors();
    let mut v0 = Vector3::from_column_slice(&sim.ground_truth().v[..3]);
    let mut worst = 0.0_f64;
    let mut largest = 0.0_f64;
    for k in 0..200 {
        sim.step_n(5);
        let v1 = Vector3::from_column_slice(&sim.ground_truth().v[..3]);
        let imu = sim.sensors().imu.clone();
        let a = imu.orientation * imu.linear_acceleration
            - Vector3::new(0.0, 0.0, hylo_dynamics::STANDARD_GRAVITY);
        let dv = (v1 - v0) / (5.0 * h);
        v0 = v1;
        // (the first 0.15 s after the step of the wheel command: the implicit integration of the
        // servos' damping makes the velocity change differ from the accelerations sensed)
        if k >= 30 {
            worst = worst.max((a - dv).norm());
            largest = largest.max(dv.norm());
        }
    }
    println!("largest mean acceleration {largest:.3} m/s², worst mismatch {worst:.2e} m/s²");
    assert!(largest > 1.0, "the base barely accelerated: {largest}");
    // (0.014 m/s² measured; a single sample per interval: 0.095)
    assert!(worst < 0.03, "mismatch {worst} m/s²");
}
