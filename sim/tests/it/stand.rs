//! Standing still on flat ground with the neutral pose held by the joint servos.

use crate::common;

use hylo_sim::{ContactPartner, Scene, SimSettings};

#[test]
fn model_loads_with_every_joint_and_four_wheels() {
    let sim = common::pholus(&Scene::flat(), &SimSettings::default());
    assert_eq!(sim.dof(), 41);
    assert_eq!(sim.wheel_count(), 4);
    for w in 0..4 {
        assert!((sim.wheel_radius(w) - 0.078).abs() < 1e-9);
        assert!(sim
            .joint_names()
            .nth(sim.wheel_joint(w))
            .unwrap()
            .starts_with("wheel_"));
    }
    assert!((sim.timestep() - 0.001).abs() < 1e-15);
}

#[test]
fn neutral_pose_stands_upright_for_five_seconds() {
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let z0 = sim.ground_truth().q[2];
    let mut worst = 0.0_f64;
    for _ in 0..5000 {
        sim.step();
        let (roll, pitch) = sim.ground_truth().roll_pitch();
        worst = worst.max(roll.abs()).max(pitch.abs());
    }
    let gt = sim.ground_truth();
    assert!(
        worst.to_degrees() < 2.0,
        "max |roll|, |pitch| = {:.3} deg",
        worst.to_degrees()
    );
    assert!(
        (gt.q[2] - z0).abs() < 0.02,
        "base height {} -> {}",
        z0,
        gt.q[2]
    );
    assert!(
        gt.q[0].hypot(gt.q[1]) < 0.01,
        "drifted to ({}, {})",
        gt.q[0],
        gt.q[1]
    );
    let wheels = sim.wheels().to_vec();
    for (k, w) in wheels.iter().enumerate() {
        assert!(w.in_contact, "wheel {k} lifted");
        assert_eq!(w.partner, Some(ContactPartner::Floor));
        // 92 kg on four wheels: about 225 N each.
        assert!(
            w.normal_force > 120.0 && w.normal_force < 330.0,
            "wheel {k} carries {} N",
            w.normal_force
        );
    }
    // Standing still, the centre of pressure lies under the centre of mass.
    let com = sim.ground_truth().com;
    let cop = sim
        .center_of_pressure()
        .expect("the wheels carry the robot");
    assert!(
        (cop.xy() - com.xy()).norm() < 0.01,
        "CoP {cop} vs CoM {com}"
    );
    assert!(cop.z.abs() < 2e-3);
    // Only the wheels touch anything.
    assert!(sim.contacts().iter().all(|c| c.wheel.is_some()));
}

#[test]
fn the_simulator_can_move_to_another_thread_and_its_mjcf_reloads() {
    fn assert_send<T: Send>(_: &T) {}
    let sim = common::pholus(&Scene::flat(), &SimSettings::default());
    assert_send(&sim);
    let handle = std::thread::spawn(move || {
        let mut sim = sim;
        sim.step_n(10);
        sim
    });
    let sim = handle.join().unwrap();
    let xml = sim.mjcf();
    assert!(
        xml.contains("hylo_root") && xml.contains("wheel_link_lf/0") && xml.contains("hylo_imu")
    );
    let reloaded =
        hylo_sim::mujoco_rs::prelude::MjModel::from_xml_string(xml).expect("the MJCF reloads");
    assert_eq!(reloaded.ffi().nq, sim.mj_model().ffi().nq);
    assert_eq!(reloaded.ffi().nu, sim.mj_model().ffi().nu);
}

#[test]
#[ignore = "prints the generated MJCF"]
fn print_mjcf() {
    let sim = common::pholus(&Scene::flat(), &SimSettings::default());
    println!("{}", sim.mjcf());
}

/// The joint torque feed-forward of `set_command_with_effort` acts on top of the servo: a stand
/// whose servos sag under the robot's weight holds its targets once each joint is given the
/// torque its servo was applying.
#[test]
fn a_torque_feed_forward_takes_the_sag_out_of_the_position_servos() {
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let dof = sim.dof();
    let wheel: Vec<bool> = (0..dof)
        .map(|j| (0..sim.wheel_count()).any(|w| sim.wheel_joint(w) == j))
        .collect();
    let hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let zero = vec![0.0; dof];
    let _ = sim.set_command(&hold, &zero).unwrap();
    sim.step_n(2000);
    let sag = |sim: &mut hylo_sim::Sim| {
        let q = &sim.sensors().joint_position;
        (0..dof)
            .filter(|&j| !wheel[j])
            .map(|j| (hold[j] - q[j]).abs())
            .fold(0.0, f64::max)
    };
    let before = sag(&mut sim);
    // the servos' own torque at the sagged stand: k_p (q_ref - q)
    let q: Vec<f64> = sim.sensors().joint_position.clone();
    let effort: Vec<f64> = (0..dof)
        .map(|j| {
            if wheel[j] {
                0.0
            } else {
                sim.servo_gains(j).0 * (hold[j] - q[j])
            }
        })
        .collect();
    let _ = sim.set_command_with_effort(&hold, &zero, &effort).unwrap();
    sim.step_n(2000);
    let after = sag(&mut sim);
    println!("largest joint sag: {before:.2e} rad, {after:.2e} rad with the feed-forward");
    assert!(before > 5e-4, "no sag to take out: {before}");
    assert!(after < 0.2 * before, "{before} -> {after} rad");
    // a non-finite or short effort is refused, the command in force stays
    let mut bad = effort.clone();
    bad[0] = f64::NAN;
    assert!(sim.set_command_with_effort(&hold, &zero, &bad).is_err());
    assert!(sim
        .set_command_with_effort(&hold, &zero, &effort[1..])
        .is_err());
}
