//! Bad input to the controller: a typed fault in the report and the safe command (hold the last
//! safe posture, wheels braking), never NaN; the next good tick recovers.

use crate::controller_common;

use controller_common::pholus_resolved;
use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{
    ControlCommand, ControlMode, Controller, ControllerFault, ControllerSettings, MeasuredState,
};

struct Rig {
    ctrl: Controller<hylo_robot::RobotModel>,
    q: Vec<f64>,
    v: Vec<f64>,
    t: f64,
    terrain: Terrain,
}

impl Rig {
    fn new() -> Self {
        let (kin, desc) = pholus_resolved();
        let q = desc.home_on_ground(&kin, 0.0).unwrap();
        let v = vec![0.0; kin.nv()];
        let ctrl = Controller::new(kin, desc, ControllerSettings::default()).unwrap();
        Self {
            ctrl,
            q,
            v,
            t: 0.0,
            terrain: Terrain::new(0.0, 16),
        }
    }

    /// Ticks with the commanded state fed back (open loop); returns the fault, if any.
    fn tick(&mut self, cmd: &ControlCommand) -> Option<ControllerFault> {
        let out = self.ctrl.tick(
            &MeasuredState {
                time: self.t,
                q: &self.q,
                v: &self.v,
            },
            cmd,
            &self.terrain,
        );
        assert!(out.command.is_finite(), "NaN in a command");
        let fault = out.report.fault.clone();
        assert_eq!(out.command.safe, fault.is_some());
        if fault.is_some() {
            assert!(
                out.command.wheel_velocity.iter().all(|w| *w == 0.0),
                "wheels must brake"
            );
        }
        self.q.copy_from_slice(self.ctrl.commanded_configuration());
        self.t += self.ctrl.dt();
        fault
    }

    fn drive(&mut self, ticks: usize) {
        let cmd = ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0);
        for _ in 0..ticks {
            assert!(self.tick(&cmd).is_none());
        }
    }

    /// One tick with a corrupted measured state; returns the fault and the command's positions.
    fn tick_with(
        &mut self,
        q: &[f64],
        v: &[f64],
        time: f64,
    ) -> (Option<ControllerFault>, Vec<f64>, bool) {
        let cmd = ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0);
        let out = self
            .ctrl
            .tick(&MeasuredState { time, q, v }, &cmd, &self.terrain);
        assert!(out.command.is_finite());
        (
            out.report.fault.clone(),
            out.command.position.clone(),
            out.command.safe,
        )
    }
}

#[test]
fn nan_in_the_state_gives_the_safe_command_and_recovers() {
    let mut rig = Rig::new();
    rig.drive(100);
    let held = rig.ctrl.command().position.clone();
    let mut q = rig.q.clone();
    q[7 + 3] = f64::NAN;
    let (fault, pos, safe) = rig.tick_with(&q, &rig.v.clone(), rig.t);
    assert!(
        matches!(fault, Some(ControllerFault::State(_))),
        "{fault:?}"
    );
    assert!(safe);
    assert_eq!(pos, held, "the safe command holds the last safe posture");
    let mut v = rig.v.clone();
    v[2] = f64::INFINITY;
    let (fault, _, _) = rig.tick_with(&rig.q.clone(), &v, rig.t);
    assert!(
        matches!(fault, Some(ControllerFault::NonFiniteVelocity { index: 2 })),
        "{fault:?}"
    );
    // Recovery: the next good state restarts the layers and drives on.
    rig.t += rig.ctrl.dt();
    let first = rig.tick(&ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0));
    assert!(first.is_none());
    assert!(rig.ctrl.report().initialised);
    rig.drive(100);
}

#[test]
fn a_bad_quaternion_an_out_of_range_joint_and_a_wrong_length_are_refused() {
    let mut rig = Rig::new();
    rig.drive(20);
    let mut q = rig.q.clone();
    q[3..7].copy_from_slice(&[0.0, 0.0, 0.0, 2.0]);
    let (fault, _, _) = rig.tick_with(&q, &rig.v.clone(), rig.t);
    assert!(
        matches!(
            fault,
            Some(ControllerFault::State(
                hylo_robot::StateError::QuaternionNorm { .. }
            ))
        ),
        "{fault:?}"
    );
    let mut q = rig.q.clone();
    q[7] = 10.0; // hip yaw far beyond its limits
    let (fault, _, _) = rig.tick_with(&q, &rig.v.clone(), rig.t);
    assert!(
        matches!(
            fault,
            Some(ControllerFault::JointOutOfRange { joint: 0, .. })
        ),
        "{fault:?}"
    );
    let (fault, _, _) = rig.tick_with(&rig.q.clone()[..10], &rig.v.clone(), rig.t);
    assert!(
        matches!(fault, Some(ControllerFault::StateDimension { .. })),
        "{fault:?}"
    );
}

#[test]
fn a_stale_state_is_refused() {
    let mut rig = Rig::new();
    rig.drive(20);
    // The estimator stopped: the same time stamp for 0.2 s of ticks.
    let stamp = rig.t;
    let mut saw_stale = false;
    for _ in 0..40 {
        let (fault, _, _) = rig.tick_with(&rig.q.clone(), &rig.v.clone(), stamp);
        if let Some(ControllerFault::StaleState { age }) = fault {
            assert!(age > rig.ctrl.settings().max_state_age);
            saw_stale = true;
        }
        rig.t += rig.ctrl.dt();
    }
    assert!(saw_stale);
    let (fault, _, _) = rig.tick_with(&rig.q.clone(), &rig.v.clone(), f64::NAN);
    assert!(
        matches!(fault, Some(ControllerFault::StaleState { .. })),
        "{fault:?}"
    );
}

#[test]
fn a_non_finite_command_is_refused_and_an_excessive_one_clamped() {
    let mut rig = Rig::new();
    rig.drive(20);
    let fault = rig.tick(&ControlCommand::new(ControlMode::Drive, f64::NAN, 0.0, 0.0));
    assert_eq!(fault, Some(ControllerFault::NonFiniteCommand));
    rig.t += rig.ctrl.dt();
    // 20 m/s: beyond the robot's limits: clamped, reported, not a fault.
    for _ in 0..400 {
        assert!(rig
            .tick(&ControlCommand::new(ControlMode::Drive, 20.0, 0.0, 0.0))
            .is_none());
    }
    let status = rig.ctrl.report().planner.unwrap();
    assert!(status.reactions.command_clamped);
    let limit = rig.ctrl.description().limits.max_linear_speed;
    let v = rig.ctrl.commanded_velocity()[0];
    assert!(v <= limit + 1e-6, "base speed {v} above the limit {limit}");
}

#[test]
fn stop_brakes_and_holds_the_posture() {
    let mut rig = Rig::new();
    rig.drive(600);
    let stop = ControlCommand::stop();
    for _ in 0..600 {
        assert!(rig.tick(&stop).is_none());
    }
    let v = rig.ctrl.commanded_velocity();
    assert!(
        v.iter().all(|x| x.abs() < 1e-2),
        "still moving: {:?}",
        v.iter()
            .enumerate()
            .filter(|(_, x)| x.abs() >= 1e-3)
            .collect::<Vec<_>>()
    );
    assert!(rig
        .ctrl
        .command()
        .wheel_velocity
        .iter()
        .all(|w| w.abs() < 1e-3));
}
