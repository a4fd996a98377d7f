//! The controller in the loop with the physics: a first look.

mod common;

use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{ControlCommand, ControlMode, ControllerSettings};
use hylo_locomotion::description::RobotDescription;
use hylo_robot::{Kinematics, Placements, RobotModel};
use hylo_sim::{ClosedLoop, ClosedLoopSettings, StateSource};

fn description(model: &RobotModel) -> hylo_locomotion::description::ResolvedDescription {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robot/urdf/pholus.toml"
    ))
    .unwrap();
    let d: RobotDescription = toml::from_str(&text).unwrap();
    d.resolve(model).unwrap()
}

#[test]
fn drive_forward() {
    let model = common::pholus_model();
    let desc = description(&model);
    let urdf = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robot/urdf/pholus.urdf"
    ));
    let terrain = Terrain::new(0.0, 16);
    for source in [StateSource::GroundTruth, StateSource::Estimator] {
        let settings = ClosedLoopSettings {
            state_source: source,
            ..Default::default()
        };
        let mut cl = ClosedLoop::new(
            &urdf,
            model.clone(),
            desc.clone(),
            ControllerSettings::default(),
            &terrain,
            (0.0, 0.0, 0.0),
            settings,
        )
        .unwrap();
        let mut ws = model.new_workspace();
        let mut worst_tilt: f64 = 0.0;
        let (mut com2, mut n) = (0.0, 0);
        for k in 0..1600 {
            let cmd = if k < 200 {
                ControlCommand::stop()
            } else {
                ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0)
            };
            let rep = cl.step(&cmd).unwrap().clone();
            if rep.fault.is_some() {
                println!("fault at {k}: {:?}", rep.fault);
            }
            let gt = cl.sim().ground_truth().clone();
            let (r, p, _) = gt.base.rotation.euler_angles();
            worst_tilt = worst_tilt.max(r.abs()).max(p.abs());
            let q_ik = cl.controller().commanded_configuration().to_vec();
            let fk = model.forward_kinematics(&mut ws, &q_ik).unwrap();
            let e = gt.com - fk.com();
            com2 += e.norm_squared();
            n += 1;
            if k % 200 == 0 {
                println!("{source:?} t {:.2} base {:.3} {:.3} {:.3} ik base {:.3} {:.3} {:.3} com err {:+.3} {:+.3} {:+.3} tilt {:.2}deg", cl.time(), gt.q[0], gt.q[1], gt.q[2], q_ik[0], q_ik[1], q_ik[2], e.x, e.y, e.z, worst_tilt.to_degrees());
            }
        }
        println!(
            "{source:?}: CoM (measured vs IK) RMS {:.4} worst tilt {:.2} deg",
            (com2 / n as f64).sqrt(),
            worst_tilt.to_degrees()
        );
    }
}

fn run_case(
    name: &str,
    terrain: &Terrain,
    timeline: &[(f64, ControlCommand)],
    source: StateSource,
) {
    let model = common::pholus_model();
    let desc = description(&model);
    let urdf = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robot/urdf/pholus.urdf"
    ));
    let settings = ClosedLoopSettings {
        state_source: source,
        ..Default::default()
    };
    let mut cl = ClosedLoop::new(
        &urdf,
        model.clone(),
        desc.clone(),
        ControllerSettings::default(),
        terrain,
        (0.0, 0.0, 0.0),
        settings,
    )
    .unwrap();
    let mut ws = model.new_workspace();
    let mut worst_tilt: f64 = 0.0;
    let (mut com2, mut hub2, mut n) = (0.0, 0.0, 0);
    let mut bad_contacts = 0;
    let mut k = 0;
    let wall = std::time::Instant::now();
    for (d, cmd) in timeline {
        for _ in 0..(d / 0.005) as usize {
            let rep = cl.step(cmd).unwrap().clone();
            if rep.fault.is_some() {
                println!("fault at {k}: {:?}", rep.fault);
            }
            let gt = cl.sim().ground_truth().clone();
            let (r, p, _) = gt.base.rotation.euler_angles();
            worst_tilt = worst_tilt.max(r.abs()).max(p.abs());
            let targets = cl.controller().ik_targets().clone();
            let e = gt.com - targets.com_position;
            com2 += e.norm_squared();
            for i in 0..4 {
                hub2 += (gt.wheel_centers[i] - targets.feet[i].position).norm_squared();
            }
            n += 1;
            let contacts: Vec<String> = cl
                .sim()
                .contacts()
                .to_vec()
                .iter()
                .filter(|c| {
                    c.wheel.is_none() && !matches!(c.partner, hylo_sim::ContactPartner::Floor)
                })
                .map(|c| cl.sim().describe(c))
                .collect();
            if !contacts.is_empty() {
                bad_contacts += 1;
                if bad_contacts < 3 {
                    println!("  contact: {contacts:?}");
                }
            }
            if k % 400 == 0 {
                let q_ik = cl.controller().commanded_configuration().to_vec();
                let _ = model.forward_kinematics(&mut ws, &q_ik).unwrap();
                println!("{name} t {:.2} base {:.3} {:.3} {:.3} com err {:+.3} {:+.3} {:+.3} tilt {:.2}deg sup {:?}", cl.time(), gt.q[0], gt.q[1], gt.q[2], e.x, e.y, e.z, worst_tilt.to_degrees(), targets.feet.iter().map(|f| f.support).collect::<Vec<_>>());
            }
            k += 1;
        }
    }
    let sim_t = cl.time();
    println!("{name} {source:?}: CoM RMS {:.4} hub RMS {:.4} worst tilt {:.2} deg, bad contact ticks {bad_contacts}, final x {:.3}, RTF {:.1}", (com2 / n as f64).sqrt(), (hub2 / (4 * n) as f64).sqrt(), worst_tilt.to_degrees(), cl.sim().ground_truth().q[0], sim_t / wall.elapsed().as_secs_f64());
}

#[test]
fn scenarios_first_look() {
    use hylo_dynamics::terrain::Obstacle;
    use nalgebra::Vector3;
    let c = ControlCommand::new;
    let mut plane = Terrain::new(0.0, 16);
    plane
        .push(Obstacle::resting(
            1.5,
            0.25,
            0.0,
            0.0,
            Vector3::new(0.03, 0.30, 0.10),
        ))
        .unwrap();
    run_case(
        "thin-plane",
        &plane,
        &[
            (1.0, ControlCommand::stop()),
            (28.0, c(ControlMode::HybridCrossing, 0.1, 0.0, 0.0)),
            (2.0, ControlCommand::stop()),
        ],
        StateSource::Estimator,
    );
    let flat = Terrain::new(0.0, 16);
    run_case(
        "walk",
        &flat,
        &[
            (1.0, ControlCommand::stop()),
            (16.0, c(ControlMode::Walk, 0.08, 0.0, 0.0)),
            (2.0, ControlCommand::stop()),
        ],
        StateSource::Estimator,
    );
    run_case(
        "moonwalk",
        &flat,
        &[
            (1.0, ControlCommand::stop()),
            (16.0, c(ControlMode::Moonwalk, 0.06, 0.0, 0.0)),
            (2.0, ControlCommand::stop()),
        ],
        StateSource::Estimator,
    );
}

#[test]
fn thin_plane_lift_detail() {
    use hylo_dynamics::terrain::Obstacle;
    use nalgebra::Vector3;
    let model = common::pholus_model();
    let desc = description(&model);
    let urdf = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../robot/urdf/pholus.urdf"
    ));
    let mut plane = Terrain::new(0.0, 16);
    plane
        .push(Obstacle::resting(
            1.5,
            0.25,
            0.0,
            0.0,
            Vector3::new(0.03, 0.30, 0.10),
        ))
        .unwrap();
    let mut settings = ClosedLoopSettings {
        state_source: if std::env::var("HYLO_GT").is_ok() {
            StateSource::GroundTruth
        } else {
            StateSource::Estimator
        },
        ..Default::default()
    };
    if let Ok(n) = std::env::var("HYLO_PNOISE") {
        settings.perception.position_noise = n.parse().unwrap();
    }
    let mut cl = ClosedLoop::new(
        &urdf,
        model.clone(),
        desc.clone(),
        ControllerSettings::default(),
        &plane,
        (0.0, 0.0, 0.0),
        settings,
    )
    .unwrap();
    let mut ws = model.new_workspace();
    let cmd = ControlCommand::new(ControlMode::HybridCrossing, 0.1, 0.0, 0.0);
    for k in 0..2500 {
        let rep = cl.step(&cmd).unwrap().clone();
        if rep.fault.is_some() || rep.initialised {
            println!(
                "tick {k} fault {:?} init {} ik {:?}",
                rep.fault,
                rep.initialised,
                rep.ik.map(|i| (i.status, i.relaxed))
            );
        }
        if let Some(ik) = rep.ik {
            if ik.relaxed {
                println!("tick {k} relaxed IK {:?}", ik.status);
            }
        }
        let t = cl.time();
        if (t > 9.0 && k % 10 == 0) || (t > 10.27 && t < 10.37) {
            let gt = cl.sim().ground_truth().clone();
            let (r, p, _) = gt.base.rotation.euler_angles();
            let targets = cl.controller().ik_targets().clone();
            let q_ik = cl.controller().commanded_configuration().to_vec();
            let fk = model.forward_kinematics(&mut ws, &q_ik).unwrap();
            let ik_com = fk.com();
            let forces: Vec<String> = cl
                .sim()
                .wheels()
                .iter()
                .map(|w| format!("{:.0}", w.normal_force))
                .collect();
            let cop = cl.sim().center_of_pressure();
            let est = cl.estimate().clone();
            let qd = cl.controller().commanded_velocity();
            let big: Vec<String> = qd[6..]
                .iter()
                .enumerate()
                .filter(|(_, v)| v.abs() > 1.0)
                .map(|(j, v)| {
                    format!(
                        "{}={:+.2}",
                        model.joint_name(hylo_robot::JointId::new(j)),
                        v
                    )
                })
                .collect();
            if t > 10.33 && t < 10.36 {
                for f in &targets.feet {
                    println!("      foot p {:+.4} {:+.4} {:+.4} v {:+.3} {:+.3} {:+.3} sup {} head {:+.3} rate {:+.3} roll {:+.3}", f.position.x, f.position.y, f.position.z, f.velocity.x, f.velocity.y, f.velocity.z, f.support, f.heading, f.heading_rate, f.rolling_speed);
                }
                println!(
                    "      pelvis {:?} com v {:?}",
                    targets.pelvis_orientation.euler_angles(),
                    targets.com_velocity
                );
            }
            println!(
                "   base qd {:?} ik {:?} mpc {:?}",
                &qd[..6],
                rep.ik,
                rep.mpc
            );
            println!(
                "   estv {:+.3} {:+.3} {:+.3} gtv {:+.3} {:+.3} {:+.3} big {:?}",
                est.v[0], est.v[1], est.v[2], gt.v[0], gt.v[1], gt.v[2], big
            );
            println!("   est base {:+.3} {:+.3} {:+.3} gt {:+.3} {:+.3} {:+.3} fused {} rej {} perceived {:?}", est.q[0], est.q[1], est.q[2], gt.q[0], gt.q[1], gt.q[2], est.legs_fused, est.legs_rejected, cl.perceived().obstacles().first().map(|o| o.world_from_box.translation.vector));
            println!("t {t:.2} roll {:+.2} pitch {:+.2} | com gt {:+.3} {:+.3} {:+.3} ik {:+.3} {:+.3} {:+.3} ref {:+.3} {:+.3} | sup {:?} F {:?} cop {:?}",
                r.to_degrees(), p.to_degrees(), gt.com.x, gt.com.y, gt.com.z, ik_com.x, ik_com.y, ik_com.z, targets.com_position.x, targets.com_position.y,
                targets.feet.iter().map(|f| f.support as u8).collect::<Vec<_>>(), forces, cop.map(|c| (c.x * 1000.0).round() / 1000.0));
        }
        if cl.time() > 12.5 {
            break;
        }
    }
}
