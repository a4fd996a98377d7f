//! The whole-body IK's QP (paper Eq. 14) at sampled ticks of real runs (driving, walking, crossing,
//! moonwalk), solved by clarabel with tolerances of 1e-10 and polished on the active set clarabel
//! finds (interior points stop a little inside active bounds): hylo-solver's q̇ agrees to 1e-6.

use crate::controller_common;

use controller_common::{clarabel_solve, pholus_resolved, polish};
use hylo_dynamics::terrain::Obstacle;
use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{
    ControlCommand, ControlMode, Controller, ControllerSettings, MeasuredState,
};
use nalgebra::Vector3;

fn compare(mode: ControlMode, vx: f64, terrain: &Terrain, seconds: f64) -> (usize, f64, usize) {
    let (kin, desc) = pholus_resolved();
    let mut ctrl =
        Controller::new(kin.clone(), desc.clone(), ControllerSettings::default()).unwrap();
    let mut q = desc.home_on_ground(&kin, 0.0).unwrap();
    let v = vec![0.0; kin.nv()];
    let cmd = ControlCommand::new(mode, vx, 0.0, 0.0);
    let (mut samples, mut worst, mut with_active_bounds) = (0, 0.0f64, 0);
    let n = (seconds / ctrl.dt()) as usize;
    for k in 0..n {
        let t = k as f64 * ctrl.dt();
        let out = ctrl.tick(
            &MeasuredState {
                time: t,
                q: &q,
                v: &v,
            },
            &cmd,
            terrain,
        );
        assert!(out.report.fault.is_none(), "{:?}", out.report.fault);
        if k % 97 == 13 {
            let p = ctrl.ik().problem();
            let (ok, raw) = clarabel_solve(p);
            assert!(ok, "clarabel failed at tick {k}");
            let theirs = polish(p, &raw, 1e-4).expect("clarabel's active set polishes");
            let ours = ctrl.commanded_velocity();
            // The report's objective is the weighted task residual at the IK's velocity.
            let ik = ctrl.ik();
            let direct = p.objective(ik.velocity());
            let reported = ik.report().objective;
            assert!(
                (reported - direct).abs() <= 1e-9 * direct.abs().max(1.0),
                "tick {k}: objective {reported} reported, {direct} at the velocity"
            );
            let d = ours
                .iter()
                .zip(&theirs)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            worst = worst.max(d);
            samples += 1;
            if ours
                .iter()
                .enumerate()
                .any(|(i, x)| (x - p.lb[i]).abs() < 1e-9 || (x - p.ub[i]).abs() < 1e-9)
            {
                with_active_bounds += 1;
            }
        }
        q.copy_from_slice(ctrl.commanded_configuration());
    }
    (samples, worst, with_active_bounds)
}

#[test]
fn ik_qps_of_real_ticks_match_clarabel() {
    let flat = Terrain::new(0.0, 16);
    let mut plane = Terrain::new(0.0, 16);
    plane
        .push(Obstacle::resting(
            1.0,
            0.3,
            0.0,
            0.0,
            Vector3::new(0.05, 0.4, 0.10),
        ))
        .unwrap();
    let mut total = 0;
    for (name, mode, vx, terrain, secs) in [
        ("drive", ControlMode::Drive, 0.4, &flat, 6.0),
        ("walk", ControlMode::Walk, 0.08, &flat, 10.0),
        ("crossing", ControlMode::HybridCrossing, 0.12, &plane, 14.0),
        ("moonwalk", ControlMode::Moonwalk, 0.06, &flat, 10.0),
    ] {
        let (n, worst, active) = compare(mode, vx, terrain, secs);
        println!("{name}: {n} QPs, worst |Δq̇| {worst:.2e}, {active} with active bounds");
        assert!(worst < 1e-6, "{name}: q̇ differs by {worst}");
        total += n;
    }
    assert!(total >= 40);
}
