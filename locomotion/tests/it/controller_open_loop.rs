//! The controller run open loop: the measured state is the commanded one, integrated kinematically
//! from the IK's velocities. The CoM and feet must track the planner's and MPC's references.

use crate::wbik_common;

use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{
    ControlCommand, ControlMode, Controller, ControllerSettings, MeasuredState,
};
use hylo_robot::{Kinematics, Placements};
use nalgebra::Vector3;
use wbik_common::pholus_resolved;

#[test]
fn driving_forward_tracks_the_plan() {
    let (kin, desc) = pholus_resolved();
    let mut ctrl =
        Controller::new(kin.clone(), desc.clone(), ControllerSettings::default()).unwrap();
    let terrain = Terrain::new(0.0, 16);
    // Stand on the ground: the wheels touch z = 0.
    let mut q = desc.home_on_ground(&kin, 0.0).unwrap();
    let mut ws = kin.new_workspace();
    let v = vec![0.0; kin.nv()];
    let dt = ctrl.dt();
    let mut t = 0.0;
    let cmd = ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0);
    let (mut com_err2, mut foot_err2, mut n) = (0.0, 0.0, 0usize);
    let mut max_rolling: f64 = 0.0;
    for k in 0..800 {
        let out = ctrl.tick(
            &MeasuredState {
                time: t,
                q: &q,
                v: &v,
            },
            &cmd,
            &terrain,
        );
        assert!(
            out.report.fault.is_none(),
            "tick {k}: {:?}",
            out.report.fault
        );
        let ik = out.report.ik.unwrap();
        max_rolling = max_rolling.max(ik.rolling_residual);
        q.copy_from_slice(ctrl.commanded_configuration());
        t += dt;
        // Tracking of the references the IK was given this tick, at the new configuration.
        let fk = kin.forward_kinematics(&mut ws, &q).unwrap();
        let targets = ctrl.ik_targets();
        com_err2 += (fk.com() - targets.com_position).norm_squared();
        for (i, leg) in desc.legs.iter().enumerate() {
            let hub = fk.frame_pose(leg.hub).translation.vector;
            foot_err2 += (hub - targets.feet[i].position).norm_squared();
        }
        n += 1;
    }
    let com_rms = (com_err2 / n as f64).sqrt();
    let foot_rms = (foot_err2 / (4 * n) as f64).sqrt();
    println!(
        "com rms {com_rms:.4} foot rms {foot_rms:.4} rolling {max_rolling:e} x {}",
        q[0]
    );
    assert!(com_rms < 0.01, "CoM RMS {com_rms}");
    assert!(foot_rms < 0.01, "foot RMS {foot_rms}");
    assert!(max_rolling < 1e-6);
    assert!(q[0] > 0.6, "drove {} m", q[0]);
    let _ = Vector3::<f64>::zeros();
}
