//! The controller fed by the state estimator (`OnboardController`) and the obstacle tracker,
//! open loop on synthetic sensors: no allocation after set-up, finite commands, bad sensors
//! refused with a typed error.

use crate::wbik_common;

use hylo_dynamics::terrain::Obstacle;
use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{ControlCommand, ControlMode, ControllerSettings, MeasuredState};
use hylo_locomotion::estimator::{EstimatorError, EstimatorSettings, ImuMeasurement};
use hylo_locomotion::onboard::{OnboardController, OnboardSensors};
use hylo_locomotion::perception::ObstacleTracker;
use hylo_robot::{Kinematics, PholusModel};
use hylo_testkit::alloc::{assert_counting, thread_allocations};
use nalgebra::{Isometry3, Vector3};

fn onboard() -> (OnboardController<PholusModel>, Vec<f64>) {
    let kin = PholusModel;
    let desc = wbik_common::pholus_description().resolve(&kin).unwrap();
    let q = desc.home_on_ground(&kin, 0.0).unwrap();
    let mut ob = OnboardController::new(
        kin,
        desc,
        ControllerSettings::default(),
        EstimatorSettings::default(),
    )
    .unwrap();
    ob.reset_position(Vector3::new(q[0], q[1], q[2])).unwrap();
    (ob, q)
}

#[test]
fn the_onboard_loop_ticks_on_its_estimate_without_allocating() {
    let (mut ob, q) = onboard();
    let dof = ob.kinematics().dof();
    let imu = ImuMeasurement::at_rest();
    let joints_q = q[7..7 + dof].to_vec();
    let joints_v = vec![0.0; dof];
    let mut terrain = Terrain::new(0.0, 16);
    let world = [Obstacle::resting(
        1.5,
        0.3,
        0.0,
        0.0,
        Vector3::new(0.05, 0.4, 0.1),
    )];
    let mut tracker = ObstacleTracker::new(world.len(), 16, 20.0, 0.25).unwrap();
    let dt = ob.controller().dt();
    let cmd = ControlCommand::new(ControlMode::Drive, 0.2, 0.0, 0.0);
    let (mut q_m, mut v_m) = (vec![0.0; q.len()], vec![0.0; ob.kinematics().nv()]);
    assert_counting();
    let before = thread_allocations();
    for k in 0..2000 {
        let time = k as f64 * dt;
        if k % 10 == 0 {
            tracker.begin_report();
            for (id, o) in world.iter().enumerate() {
                let noisy = Isometry3::translation(0.001 * (k % 3) as f64, 0.0, 0.0);
                tracker.detected(id, noisy * o.world_from_box, o.size);
            }
            tracker.publish(&mut terrain).unwrap();
        }
        let sensors = OnboardSensors {
            imu: &imu,
            joint_position: &joints_q,
            joint_velocity: &joints_v,
        };
        let est = ob.estimate(dt, &sensors, &terrain).unwrap();
        q_m.copy_from_slice(&est.q);
        v_m.copy_from_slice(&est.v);
        let measured = MeasuredState {
            time,
            q: &q_m,
            v: &v_m,
        };
        let out = ob.tick(&measured, &cmd, &terrain);
        assert!(out.command.position.iter().all(|x| x.is_finite()));
        assert!(out.command.velocity.iter().all(|x| x.is_finite()));
    }
    let allocations = thread_allocations() - before;
    assert_eq!(
        allocations, 0,
        "the onboard loop allocated {allocations} times"
    );
    let report = ob.controller().report();
    assert_eq!(report.fault, None, "{report:?}");
}

#[test]
fn bad_sensors_are_refused_and_the_estimate_kept() {
    let (mut ob, q) = onboard();
    let dof = ob.kinematics().dof();
    let imu = ImuMeasurement::at_rest();
    let mut bad = ImuMeasurement::at_rest();
    bad.angular_velocity.x = f64::NAN;
    let joints_q = q[7..7 + dof].to_vec();
    let joints_v = vec![0.0; dof];
    let terrain = Terrain::new(0.0, 16);
    let dt = ob.controller().dt();
    let sensors = |imu| OnboardSensors {
        imu,
        joint_position: &joints_q,
        joint_velocity: &joints_v,
    };
    ob.estimate(dt, &sensors(&imu), &terrain).unwrap();
    let kept = ob.estimated().q.clone();
    let err = ob.estimate(dt, &sensors(&bad), &terrain).unwrap_err();
    assert!(matches!(err, EstimatorError::NonFinite { .. }), "{err}");
    assert_eq!(ob.estimated().q, kept);
}

#[test]
fn an_unknown_imu_frame_is_refused_by_name() {
    let mut desc = wbik_common::pholus_description();
    desc.imu_frame = "no_such_link".into();
    let err = desc.resolve(&PholusModel).unwrap_err().to_string();
    assert!(
        err.contains("imu_frame") && err.contains("no_such_link"),
        "{err}"
    );
}
