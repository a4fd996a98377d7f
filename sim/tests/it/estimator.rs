//! The floating-base state estimator of hylo-locomotion against MuJoCo's ground truth: standing,
//! driving straight, driving along an arc with steered wheels, with and without sensor noise.
//! The estimator sees only what the robot sees (IMU, encoders, the planned support, the terrain
//! height); the drift per metre driven is printed (`--nocapture`).

use crate::common;

use hylo_locomotion::estimator as est;
use hylo_robot::{Kinematics, Placements, RobotModel};
use hylo_sim::{Scene, SensorNoise, Sim, SimSettings};
use nalgebra::Vector3;

const LEGS: [&str; 4] = ["lf", "rf", "lh", "rh"];
/// Physics steps per estimator update (1 kHz physics, 200 Hz estimator).
const SUBSTEPS: usize = 5;

fn estimator(model: &RobotModel) -> est::StateEstimator<RobotModel> {
    let description = hylo_testkit::pholus::description().resolve(model).unwrap();
    let em =
        est::StateEstimatorModel::for_robot(model, &description, est::EstimatorSettings::default())
            .unwrap();
    est::StateEstimator::new(model, em)
}

fn imu(sim: &mut Sim) -> est::ImuMeasurement {
    let s = &sim.sensors().imu;
    est::ImuMeasurement {
        orientation: s.orientation,
        angular_velocity: s.angular_velocity,
        linear_acceleration: s.linear_acceleration,
    }
}

/// Per-leg command of a base velocity (vx, vy, yaw rate) in the base frame: steering angle and
/// wheel rate of each leg, from the nominal hub positions.
fn wheel_commands(
    sim: &Sim,
    model: &RobotModel,
    vx: f64,
    vy: f64,
    yaw_rate: f64,
) -> Vec<(usize, f64, usize, f64)> {
    let mut ws = model.new_workspace();
    let mut q = vec![0.0; model.nq()];
    q[6] = 1.0;
    let fk = model.forward_kinematics(&mut ws, &q).unwrap();
    LEGS.iter()
        .map(|l| {
            let hub = fk
                .frame_pose(model.frame_id(&format!("wheel_hub_{l}")).unwrap())
                .translation
                .vector;
            let (hx, hy) = (vx - yaw_rate * hub.y, vy + yaw_rate * hub.x);
            let steer = hy.atan2(hx);
            let rate = hx.hypot(hy) / 0.078;
            (
                common::joint(sim, &format!("ankle_yaw_{l}")),
                steer,
                common::joint(sim, &format!("wheel_{l}")),
                rate,
            )
        })
        .collect()
}

struct Run {
    distance: f64,
    final_xy_error: f64,
    max_xy_error: f64,
    max_z_error: f64,
    rms_velocity_error: f64,
    max_tilt_deg: f64,
}

/// Runs `seconds` of driving at base velocity (vx, vy, yaw rate) (ramped over 1 s after `steer_time`
/// s of steering in place), updating the estimator at 200 Hz, and compares it with the truth.
fn run(noise: SensorNoise, vx: f64, vy: f64, yaw_rate: f64, steer_time: f64, seconds: f64) -> Run {
    let model = common::pholus_model();
    let settings = SimSettings {
        noise,
        seed: 1,
        ..Default::default()
    };
    let mut sim = common::pholus(&Scene::flat(), &settings);
    let mut e = estimator(&model);
    let dof = sim.dof();
    let hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let cmds = wheel_commands(&sim, &model, vx, vy, yaw_rate);
    let (mut position, mut velocity) = (hold.clone(), vec![0.0; dof]);
    let support = [true; 4];
    let ground = [0.0; 4];
    let ticks = (seconds * 200.0) as usize;
    let mut last_xy = sim.ground_truth().q[0..2].to_vec();
    let mut r = Run {
        distance: 0.0,
        final_xy_error: 0.0,
        max_xy_error: 0.0,
        max_z_error: 0.0,
        rms_velocity_error: 0.0,
        max_tilt_deg: 0.0,
    };
    let mut sq = 0.0;
    for tick in 0..ticks {
        let t = tick as f64 / 200.0;
        let steer_ramp = (t / steer_time.max(1e-9)).min(1.0);
        let drive_ramp = ((t - steer_time) / 1.0).clamp(0.0, 1.0);
        for &(steer_j, steer, wheel_j, rate) in &cmds {
            position[steer_j] = steer_ramp * steer;
            velocity[wheel_j] = drive_ramp * rate;
        }
        let _ = sim.set_command(&position, &velocity).unwrap();
        sim.step_n(SUBSTEPS);

        let imu = imu(&mut sim);
        let s = sim.sensors().clone();
        let input = est::EstimatorInput {
            dt: SUBSTEPS as f64 * sim.timestep(),
            imu: &imu,
            joint_position: &s.joint_position,
            joint_velocity: &s.joint_velocity,
            support: &support,
            ground_height: &ground,
        };
        let out = e.update(&model, &input).unwrap().clone();
        assert!(out.q.iter().chain(out.v.iter()).all(|x| x.is_finite()));
        let gt = sim.ground_truth();
        r.distance += (gt.q[0] - last_xy[0]).hypot(gt.q[1] - last_xy[1]);
        last_xy.copy_from_slice(&gt.q[0..2]);
        let exy = (out.q[0] - gt.q[0]).hypot(out.q[1] - gt.q[1]);
        r.max_xy_error = r.max_xy_error.max(exy);
        r.final_xy_error = exy;
        r.max_z_error = r.max_z_error.max((out.q[2] - gt.q[2]).abs());
        let ev = Vector3::new(out.v[0] - gt.v[0], out.v[1] - gt.v[1], out.v[2] - gt.v[2]);
        sq += ev.norm_squared();
        let (roll, pitch) = gt.roll_pitch();
        r.max_tilt_deg = r.max_tilt_deg.max(roll.abs().max(pitch.abs()).to_degrees());
    }
    r.rms_velocity_error = (sq / ticks as f64).sqrt();
    r
}

fn report(name: &str, r: &Run) {
    let per_metre = if r.distance > 0.5 {
        format!(
            " = {:.2} % of the distance",
            100.0 * r.final_xy_error / r.distance
        )
    } else {
        String::new()
    };
    eprintln!(
        "{name}: {:.2} m driven, xy error final {:.4} m (max {:.4}){per_metre}, max |z| error {:.4} m, RMS velocity error {:.4} m/s, max tilt {:.2} deg",
        r.distance, r.final_xy_error, r.max_xy_error, r.max_z_error, r.rms_velocity_error, r.max_tilt_deg
    );
}

#[test]
fn standing_still_the_estimate_does_not_drift() {
    for (name, noise) in [
        ("standing", SensorNoise::default()),
        ("standing, noisy sensors", SensorNoise::typical()),
    ] {
        let r = run(noise, 0.0, 0.0, 0.0, 0.0, 5.0);
        report(name, &r);
        assert!(r.max_xy_error < 0.01, "{name}: xy error {}", r.max_xy_error);
        assert!(r.max_z_error < 0.01, "{name}: z error {}", r.max_z_error);
        assert!(
            r.rms_velocity_error < 0.02,
            "{name}: velocity error {}",
            r.rms_velocity_error
        );
    }
}

#[test]
fn driving_straight_the_drift_stays_below_two_percent_of_the_distance() {
    for (name, noise) in [
        ("straight 0.5 m/s", SensorNoise::default()),
        ("straight 0.5 m/s, noisy sensors", SensorNoise::typical()),
    ] {
        let r = run(noise, 0.5, 0.0, 0.0, 0.0, 8.0);
        report(name, &r);
        assert!(r.distance > 3.0, "{name}: drove only {} m", r.distance);
        assert!(
            r.final_xy_error < 0.02 * r.distance,
            "{name}: drift {} m over {} m",
            r.final_xy_error,
            r.distance
        );
        assert!(r.max_z_error < 0.01, "{name}: z error {}", r.max_z_error);
        assert!(
            r.rms_velocity_error < 0.03,
            "{name}: velocity error {}",
            r.rms_velocity_error
        );
    }
}

#[test]
fn driving_along_an_arc_with_steered_wheels_the_drift_stays_small() {
    for (name, noise) in [
        ("arc 0.4 m/s, 0.3 rad/s", SensorNoise::default()),
        ("arc, noisy sensors", SensorNoise::typical()),
    ] {
        let r = run(noise, 0.4, 0.0, 0.3, 1.0, 10.0);
        report(name, &r);
        assert!(r.distance > 2.5, "{name}: drove only {} m", r.distance);
        assert!(
            r.final_xy_error < 0.03 * r.distance,
            "{name}: drift {} m over {} m",
            r.final_xy_error,
            r.distance
        );
        assert!(r.max_z_error < 0.01, "{name}: z error {}", r.max_z_error);
        assert!(
            r.rms_velocity_error < 0.05,
            "{name}: velocity error {}",
            r.rms_velocity_error
        );
    }
}

#[test]
fn bad_input_is_refused_and_leaves_the_estimate_unchanged() {
    let model = common::pholus_model();
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let mut e = estimator(&model);
    let s = sim.sensors().clone();
    let good_imu = imu(&mut sim);
    let base = est::EstimatorInput {
        dt: 0.005,
        imu: &good_imu,
        joint_position: &s.joint_position,
        joint_velocity: &s.joint_velocity,
        support: &[true; 4],
        ground_height: &[0.0; 4],
    };
    let before = e.update(&model, &base).unwrap().clone();

    let mut nan_imu = good_imu;
    nan_imu.linear_acceleration.x = f64::NAN;
    let bad = est::EstimatorInput {
        imu: &nan_imu,
        ..base
    };
    assert!(matches!(
        e.update(&model, &bad),
        Err(est::EstimatorError::NonFinite { .. })
    ));
    assert_eq!(e.state(), &before);

    let mut joints = s.joint_position.clone();
    joints[3] = f64::INFINITY;
    let bad = est::EstimatorInput {
        joint_position: &joints,
        ..base
    };
    assert!(matches!(
        e.update(&model, &bad),
        Err(est::EstimatorError::NonFinite {
            what: "joint_position",
            index: 3
        })
    ));
    let short = est::EstimatorInput {
        joint_velocity: &s.joint_velocity[1..],
        ..base
    };
    assert!(matches!(
        e.update(&model, &short),
        Err(est::EstimatorError::Length { .. })
    ));
    let stale = est::EstimatorInput { dt: 1.0, ..base };
    assert!(matches!(
        e.update(&model, &stale),
        Err(est::EstimatorError::TimeStep { .. })
    ));
    let zero_dt = est::EstimatorInput { dt: 0.0, ..base };
    assert!(matches!(
        e.update(&model, &zero_dt),
        Err(est::EstimatorError::TimeStep { .. })
    ));
    let nan_ground = [0.0, f64::NAN, 0.0, 0.0];
    let bad_ground = est::EstimatorInput {
        ground_height: &nan_ground,
        ..base
    };
    assert!(matches!(
        e.update(&model, &bad_ground),
        Err(est::EstimatorError::NonFinite {
            what: "ground_height",
            ..
        })
    ));
    // A NaN ground height under a lifted leg is not read.
    let lifted = est::EstimatorInput {
        support: &[true, false, true, true],
        ..bad_ground
    };
    assert!(e.update(&model, &lifted).is_ok());
    assert_eq!(e.state().status, est::EstimatorStatus::Odometry);
    assert!(e.state().q.iter().all(|x| x.is_finite()));

    // With no supporting leg the estimator integrates the IMU and says so.
    let flying = est::EstimatorInput {
        support: &[false; 4],
        ..base
    };
    assert_eq!(
        e.update(&model, &flying).unwrap().status,
        est::EstimatorStatus::ImuOnly
    );
}

#[test]
fn a_slipping_wheel_is_gated_out() {
    // The plan says all four legs support, but the LF wheel spins at 10 rad/s in the air-like
    // encoder reading: its velocity disagrees and is left out.
    let model = common::pholus_model();
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let mut e = estimator(&model);
    let support = [true; 4];
    let ground = [0.0; 4];
    let wheel_lf = common::joint(&sim, "wheel_lf");
    for tick in 0..400 {
        sim.step_n(SUBSTEPS);
        let imu = imu(&mut sim);
        let mut s = sim.sensors().clone();
        if tick >= 200 {
            s.joint_velocity[wheel_lf] = 10.0;
        }
        let input = est::EstimatorInput {
            dt: 0.005,
            imu: &imu,
            joint_position: &s.joint_position,
            joint_velocity: &s.joint_velocity,
            support: &support,
            ground_height: &ground,
        };
        let out = e.update(&model, &input).unwrap();
        if tick >= 200 {
            assert_eq!(out.legs_rejected, 1, "tick {tick}");
            assert_eq!(out.legs_fused, 3);
        }
    }
    let gt = sim.ground_truth().clone();
    let out = e.state();
    assert!((out.q[0] - gt.q[0]).hypot(out.q[1] - gt.q[1]) < 0.01);
}
