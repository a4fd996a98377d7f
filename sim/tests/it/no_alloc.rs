//! Stepping, commanding and reading every observation allocate nothing after set-up.

use crate::common;

use hylo_sim::{BoxObstacle, Scene, SimSettings};
use hylo_testkit::alloc::{assert_counting, thread_allocations};

#[test]
fn a_control_loop_over_the_simulator_allocates_nothing() {
    let scene = Scene::with_obstacles(vec![BoxObstacle::on_ground(
        "brick", 0.9, 0.2, 0.0, 0.3, 0.4, 0.1,
    )]);
    let settings = SimSettings {
        noise: hylo_sim::SensorNoise::typical(),
        ..Default::default()
    };
    let mut sim = common::pholus(&scene, &settings);
    let dof = sim.dof();
    let mut position: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let mut velocity = vec![0.0; dof];
    let wheels: Vec<usize> = (0..sim.wheel_count()).map(|w| sim.wheel_joint(w)).collect();
    let mut checksum = 0.0;

    assert_counting();
    let before = thread_allocations();
    for tick in 0..400 {
        // 200 Hz control over 1 kHz physics: read, command, five steps.
        let s = sim.sensors();
        checksum += s.imu.linear_acceleration.z + s.joint_position[0];
        let gt = sim.ground_truth();
        checksum += gt.q[0] + gt.com.z;
        for c in sim.contacts() {
            checksum += c.normal_force;
        }
        for w in sim.wheels() {
            checksum += w.slip_longitudinal;
        }
        for &j in &wheels {
            velocity[j] = 4.0 * (tick as f64 / 100.0).min(1.0);
        }
        position[2] = 0.01 * (tick as f64 * 0.05).sin();
        let _ = sim.set_command(&position, &velocity).unwrap();
        sim.step_n(5);
    }
    let n = thread_allocations() - before;
    assert!(checksum.is_finite());
    assert_eq!(n, 0, "{n} allocations in 400 control ticks");
}

#[test]
fn the_state_estimator_update_allocates_nothing() {
    use hylo_locomotion::estimator as est;
    let model = common::pholus_model();
    let description = hylo_testkit::pholus::description().resolve(&model).unwrap();
    let em = est::StateEstimatorModel::for_robot(
        &model,
        &description,
        est::EstimatorSettings::default(),
    )
    .unwrap();
    let mut estimator = est::StateEstimator::new(&model, em);
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let mut joint_position = vec![0.0; sim.dof()];
    let mut joint_velocity = vec![0.0; sim.dof()];
    let support = [true, true, false, true];
    let ground = [0.0; 4];
    let mut checksum = 0.0;
    assert_counting();
    let before = thread_allocations();
    for _ in 0..1000 {
        sim.step();
        let s = sim.sensors();
        joint_position.copy_from_slice(&s.joint_position);
        joint_velocity.copy_from_slice(&s.joint_velocity);
        let imu = est::ImuMeasurement {
            orientation: s.imu.orientation,
            angular_velocity: s.imu.angular_velocity,
            linear_acceleration: s.imu.linear_acceleration,
        };
        let input = est::EstimatorInput {
            dt: 0.001,
            imu: &imu,
            joint_position: &joint_position,
            joint_velocity: &joint_velocity,
            support: &support,
            ground_height: &ground,
        };
        checksum += estimator.update(&model, &input).unwrap().q[2];
    }
    let n = thread_allocations() - before;
    assert!(checksum.is_finite());
    assert_eq!(n, 0, "{n} allocations in 1000 estimator updates");
}
