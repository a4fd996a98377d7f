//! `ClosedLoop`: the controller on MuJoCo, fed by the estimator or by ground truth. (The paper's
//! scenarios run through it in the root package's `tests/scenarios.rs`.)

mod common;

use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{ControlCommand, ControlMode, ControllerSettings};
use hylo_locomotion::description::RobotDescription;
use hylo_robot::{Kinematics, Placements, RobotModel};
use hylo_sim::{ClosedLoop, ClosedLoopError, ClosedLoopSettings, StateSource};

fn description(model: &RobotModel) -> hylo_locomotion::description::ResolvedDescription {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robot/urdf/pholus.toml"
    ))
    .unwrap();
    let d: RobotDescription = toml::from_str(&text).unwrap();
    d.resolve(model).unwrap()
}

fn closed_loop(source: StateSource) -> ClosedLoop<RobotModel> {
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
        ControllerSettings::default(),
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
    let ctrl = ControllerSettings {
        rate: 300.0, // 3.33 ms: not a multiple of 1 ms
        ..Default::default()
    };
    assert!(matches!(
        build(ClosedLoopSettings::default(), ctrl),
        Some(ClosedLoopError::Rates { .. })
    ));
}
