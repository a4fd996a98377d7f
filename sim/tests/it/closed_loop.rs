//! `ClosedLoop`: the controller on MuJoCo, fed by the estimator or by ground truth. (The paper's
//! scenarios run through it in the root package's `tests/it/scenarios.rs`.)

use crate::common;

use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{ControlCommand, ControlMode, ControllerSettings};
use hylo_robot::{Kinematics, Placements, RobotModel};
use hylo_sim::{ClosedLoop, ClosedLoopError, ClosedLoopSettings, StateSource};

fn description(model: &RobotModel) -> hylo_locomotion::description::ResolvedDescription {
    hylo_testkit::pholus::description().resolve(model).unwrap()
}

fn closed_loop(source: StateSource) -> ClosedLoop<RobotModel> {
    closed_loop_with(source, ControllerSettings::default())
}

fn closed_loop_with(source: StateSource, controller: ControllerSettings) -> ClosedLoop<RobotModel> {
    let model = common::pholus_model();
    let desc = description(&model);
    let settings = ClosedLoopSettings {
        state_source: source,
        ..Default::default()
    };
    ClosedLoop::new(
        &common::pholus_urdf(),
        model,
        desc,
        controller,
        &Terrain::new(0.0, 16),
        (0.0, 0.0, 0.0),
        settings,
    )
    .unwrap()
}

/// Standing 1 s, then driving at 0.3 m/s for 5 s: no fault, upright, the measured CoM within 1 cm
/// RMS of the IK's, and the robot where the plan says, with either state source.
#[test]
fn drives_forward_on_the_estimator_and_on_ground_truth() {
    for source in [StateSource::GroundTruth, StateSource::Estimator] {
        let mut cl = closed_loop(source);
        let model = cl.kinematics().clone();
        let mut ws = model.new_workspace();
        let (mut worst_tilt, mut com2, mut n, mut faults) = (0.0f64, 0.0, 0, 0);
        for k in 0..1200 {
            let cmd = if k < 200 {
                ControlCommand::stop()
            } else {
                ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0)
            };
            faults += usize::from(cl.step(&cmd).unwrap().fault.is_some());
            let gt = cl.sim().ground_truth().clone();
            let (r, p, _) = gt.base.rotation.euler_angles();
            worst_tilt = worst_tilt.max(r.abs()).max(p.abs());
            let q_ik = cl.controller().commanded_configuration().to_vec();
            let com_ik = model.forward_kinematics(&mut ws, &q_ik).unwrap().com();
            com2 += (gt.com - com_ik).norm_squared();
            n += 1;
        }
        let rms = (com2 / n as f64).sqrt();
        let gt = cl.sim().ground_truth().clone();
        let planned = cl.controller().ik_targets().com_position;
        println!(
            "{source:?}: CoM RMS {rms:.4}, tilt {:.2} deg, x {:.3}, CoM {:.3} (planned {:.3}), estimate x {:.3}",
            worst_tilt.to_degrees(),
            gt.q[0],
            gt.com.x,
            planned.x,
            cl.estimate().q[0]
        );
        assert_eq!(faults, 0, "{source:?}");
        assert!(worst_tilt < 2f64.to_radians(), "{source:?}: tilt");
        assert!(rms < 0.01, "{source:?}: CoM RMS {rms}");
        assert!(gt.q[0] > 1.2, "{source:?}: drove {}", gt.q[0]);
        assert!(
            (gt.com - planned).norm() < 0.02,
            "{source:?}: the CoM where the plan has it"
        );
        if source == StateSource::Estimator {
            assert!(
                (cl.estimate().q[0] - gt.q[0]).abs() < 0.03,
                "estimator drift"
            );
        }
    }
}

/// Standing and driving, the controller's torque feed-forward of the planned load
/// (`JointCommand::effort`) is what the joints need: the position servos then hold their
/// targets, where without it they sag under the robot's weight (1.5 mrad at the legs here, about
/// a centimetre at the wheels).
#[test]
fn the_load_feed_forward_holds_the_joints_on_their_targets() {
    let sag = |feed_forward: bool| {
        let settings = ControllerSettings {
            load_feed_forward: feed_forward,
            ..Default::default()
        };
        let mut cl = closed_loop_with(StateSource::Estimator, settings);
        let wheels: Vec<usize> = (0..cl.sim().wheel_count())
            .map(|w| cl.sim().wheel_joint(w))
            .collect();
        let mut worst = 0.0f64;
        for k in 0..600 {
            let cmd = if k < 300 {
                ControlCommand::stop()
            } else {
                ControlCommand::new(ControlMode::Drive, 0.2, 0.0, 0.0)
            };
            let _ = cl.step(&cmd).unwrap();
            // standing, and driving at a steady speed (after the first second: the controller
            // first brings the robot from the neutral pose the simulation starts in to its home
            // posture; while it speeds up, the joints lag their moving targets)
            if !(200..300).contains(&k) && k < 500 || k % 50 != 49 {
                continue;
            }
            let (target, _) = cl.sim().command();
            let target = target.to_vec();
            let q = cl.sim().sensors().joint_position.clone();
            for j in (0..q.len()).filter(|j| !wheels.contains(j)) {
                worst = worst.max((target[j] - q[j]).abs());
            }
        }
        let effort = cl.controller().command().effort.clone();
        (worst, effort, wheels)
    };
    let (with, effort, wheels) = sag(true);
    let (without, zero, _) = sag(false);
    println!("largest joint error: {with:.2e} rad with the feed-forward, {without:.2e} without");
    assert!(without > 5e-4, "no sag without it: {without}");
    assert!(with < 0.3 * without, "{with} vs {without} rad");
    assert!(effort.iter().all(|e| e.is_finite()));
    assert!(
        wheels.iter().all(|&w| effort[w] == 0.0),
        "wheels get no torque"
    );
    assert!(effort.iter().map(|e| e.abs()).fold(0.0, f64::max) > 10.0);
    assert!(zero.iter().all(|&e| e == 0.0), "off: no efforts");
}

/// The perception's tracker smooths noisy detections: standing 1.5 m before a box seen with 2 cm
/// of position noise, the reported position scatters by the noise raw and by a fraction of it
/// tracked (τ = 0.25 s at 20 Hz: α = 0.18, a steady scatter of √(α/(2−α)) = 0.31 of the noise).
#[test]
fn the_perception_tracker_smooths_noisy_detections() {
    let scatter = |smoothing: f64| {
        let model = common::pholus_model();
        let desc = description(&model);
        let mut terrain = Terrain::new(0.0, 16);
        let size = nalgebra::Vector3::new(0.2, 0.4, 0.1);
        terrain
            .push(hylo_dynamics::terrain::Obstacle::resting(
                1.5, 0.0, 0.0, 0.0, size,
            ))
            .unwrap();
        let mut settings = ClosedLoopSettings::default();
        settings.perception.position_noise = 0.02;
        settings.perception.smoothing = smoothing;
        let mut cl = ClosedLoop::new(
            &common::pholus_urdf(),
            model,
            desc,
            ControllerSettings::default(),
            &terrain,
            (0.0, 0.0, 0.0),
            settings,
        )
        .unwrap();
        let mut xs = Vec::new();
        for k in 0..800 {
            let _ = cl.step(&ControlCommand::stop()).unwrap();
            // every 4th tick is a new report at 20 Hz; skip the tracker's first second
            if k >= 200 && k % 4 == 0 {
                let o = cl.perceived().obstacles().first().expect("seen");
                assert!(o
                    .world_from_box
                    .translation
                    .vector
                    .iter()
                    .all(|x| x.is_finite()));
                xs.push(o.world_from_box.translation.vector.x);
            }
        }
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        (var.sqrt(), mean)
    };
    let (raw, raw_mean) = scatter(0.0);
    let (tracked, tracked_mean) = scatter(0.25);
    println!("scatter of the reported x: raw {raw:.4} m, tracked {tracked:.4} m (means {raw_mean:.3}, {tracked_mean:.3})");
    assert!(raw > 0.7 * 0.02 && raw < 1.3 * 0.02, "raw {raw}");
    assert!(tracked < 0.45 * 0.02, "tracked {tracked}");
    assert!(
        (tracked_mean - 1.5).abs() < 0.02,
        "unbiased: {tracked_mean}"
    );
}

/// Settings out of range and a control period the physics step does not divide are refused.
#[test]
fn bad_closed_loop_settings_are_refused() {
    let model = common::pholus_model();
    let desc = description(&model);
    let build = |settings: ClosedLoopSettings, ctrl: ControllerSettings| {
        ClosedLoop::new(
            &common::pholus_urdf(),
            model.clone(),
            desc.clone(),
            ctrl,
            &Terrain::new(0.0, 16),
            (0.0, 0.0, 0.0),
            settings,
        )
        .err()
    };
    let mut s = ClosedLoopSettings::default();
    s.perception.range = f64::NAN;
    assert!(matches!(
        build(s, ControllerSettings::default()),
        Some(ClosedLoopError::Setting("perception.range"))
    ));
    let mut s = ClosedLoopSettings::default();
    s.perception.smoothing = -0.1;
    assert!(matches!(
        build(s, ControllerSettings::default()),
        Some(ClosedLoopError::Setting("perception.smoothing"))
    ));
    let ctrl = ControllerSettings {
        rate: 300.0, // 3.33 ms: not a multiple of 1 ms
        ..Default::default()
    };
    assert!(matches!(
        build(ClosedLoopSettings::default(), ctrl),
        Some(ClosedLoopError::Rates { .. })
    ));
}
