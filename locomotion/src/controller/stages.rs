//! One tick by its stages ([`TickStage`], in the order they run): input, planner, kinematics,
//! MPC, IK build, IK solve, output.
//!
//! The kinematics at the IK's configuration, computed by the kinematics stage, borrow the
//! controller's model and its workspace and are read up to the output stage; the stages after
//! the input are therefore methods of [`ControllerState`] (the rest of the controller), given
//! the model and those kinematics as arguments.

use hylo_dynamics::Terrain;
use hylo_robot::{Kinematics, Placements};
use nalgebra::Vector3;

use super::balance::BalanceInputs;
use super::load::LoadInputs;
use super::{
    ControlCommand, ControlMode, Controller, ControllerFault, ControllerState, MeasuredState,
    MpcSummary, TickStage,
};
use crate::com_mpc::{ComReference, ComState};
use crate::footstep::{LocomotionCommand, MotionMode, Stance, Twist};

impl<K: Kinematics> Controller<K> {
    /// One tick's stages in tick order, calling `observer` after each; the first fault ends the
    /// tick.
    pub(super) fn run(
        &mut self,
        measured: &MeasuredState<'_>,
        command: &ControlCommand,
        terrain: &Terrain,
        observer: &mut impl FnMut(TickStage),
    ) -> Result<(), ControllerFault> {
        let time = self.stage_input(measured, command, terrain)?;
        observer(TickStage::Input);
        let (kin, kin_ws, state) = (&self.kin, &mut self.kin_ws, &mut self.state);
        state.stage_planner(time, command, terrain)?;
        observer(TickStage::Planner);
        let (fk, com_velocity) = state.stage_kinematics(kin, kin_ws)?;
        observer(TickStage::Kinematics);
        let com_ref = state.stage_mpc(time, &fk, com_velocity)?;
        observer(TickStage::Mpc);
        state.stage_ik_build(kin, &fk, measured, terrain, &com_ref)?;
        observer(TickStage::IkBuild);
        state.stage_ik_solve()?;
        observer(TickStage::IkSolve);
        state.stage_output(kin, &fk, &com_ref, time)?;
        observer(TickStage::Output);
        Ok(())
    }

    /// [`TickStage::Input`]: checks the measured state and the command, advances the clock,
    /// (re)starts the layers when needed and applies the base feedback. Returns the tick's time.
    fn stage_input(
        &mut self,
        measured: &MeasuredState<'_>,
        command: &ControlCommand,
        terrain: &Terrain,
    ) -> Result<f64, ControllerFault> {
        if let Some(fall) = &self.state.fallen {
            return Err(fall.clone());
        }
        self.check_measured(measured)?;
        self.check_fall(measured)?;
        if !(command.velocity.is_finite()
            && command.stance.length_scale.is_finite()
            && command.stance.width_scale.is_finite())
        {
            return Err(ControllerFault::NonFiniteCommand);
        }
        // The clock: started by the first good state, then 1/rate per tick.
        let time = match self.state.clock {
            Some(c) if !self.state.faulted => c + self.state.dt,
            _ => measured.time,
        };
        let age = time - measured.time;
        if !(age.is_finite() && age <= self.state.settings.max_state_age) {
            return Err(ControllerFault::StaleState { age });
        }
        if self.state.clock.is_none() || self.state.faulted {
            self.start(time, measured, terrain)?;
        } else {
            self.state.clock = Some(time);
        }
        self.apply_base_feedback(measured);
        Ok(time)
    }
}

impl<K: Kinematics> ControllerState<K> {
    /// [`TickStage::Planner`]: the planner's tick (paper Sec. II-A) on the user's command, and
    /// its contact plan over the horizon.
    fn stage_planner(
        &mut self,
        time: f64,
        command: &ControlCommand,
        terrain: &Terrain,
    ) -> Result<(), ControllerFault> {
        // --- Planner (paper Sec. II-A)
        let (mode, twist, stance) = match command.mode {
            ControlMode::Stop => (MotionMode::Stop, Twist::ZERO, self.last_stance),
            ControlMode::Home => (MotionMode::Stop, Twist::ZERO, Stance::NOMINAL),
            ControlMode::Drive => (MotionMode::Drive, command.velocity, command.stance),
            ControlMode::Walk => (MotionMode::Walk, command.velocity, command.stance),
            ControlMode::Moonwalk => (MotionMode::Moonwalk, command.velocity, command.stance),
            ControlMode::HybridCrossing => {
                (MotionMode::HybridCrossing, command.velocity, command.stance)
            }
        };
        if command.mode != ControlMode::Stop {
            self.last_stance = stance;
        }
        let loco = LocomotionCommand {
            mode,
            twist,
            stance,
        };
        let out = self
            .planner
            .tick(time, &loco, terrain)
            .map_err(ControllerFault::Planner)?;
        self.report.planner = Some(out.status);
        self.planner
            .fill_contact_plan(&mut self.plan)
            .map_err(ControllerFault::Planner)?;
        Ok(())
    }

    /// [`TickStage::Kinematics`]: forward kinematics at the IK's configuration, its CoM Jacobian
    /// (kept for the output stage's feed-forward) and the CoM velocity of the IK's last velocity.
    fn stage_kinematics<'w>(
        &mut self,
        kin: &'w K,
        kin_ws: &'w mut K::Workspace,
    ) -> Result<(K::Placements<'w>, Vector3<f64>), ControllerFault> {
        // --- Kinematics at the IK's configuration
        let fk = kin
            .forward_kinematics(kin_ws, &self.q_ref)
            .map_err(ControllerFault::Kinematics)?;

        // --- CoM MPC (paper Sec. II-B), from the CoM the IK realises
        fk.com_jacobian(self.com_jacobian.as_view_mut());
        // ċ = J_c v, without a temporary
        let mut com_velocity = Vector3::zeros();
        for (c, vc) in self.v_ref.iter().enumerate() {
            for r in 0..3 {
                com_velocity[r] += self.com_jacobian[(r, c)] * vc;
            }
        }
        Ok((fk, com_velocity))
    }

    /// [`TickStage::Mpc`]: the MPC's tick (paper Sec. II-B) from the CoM the IK realises (`fk`'s
    /// CoM, `com_velocity`); returns its reference at the tick's time.
    fn stage_mpc(
        &mut self,
        time: f64,
        fk: &impl Placements,
        com_velocity: Vector3<f64>,
    ) -> Result<ComReference, ControllerFault> {
        let com_state = ComState {
            position: fk.com(),
            velocity: com_velocity,
            acceleration: self
                .mpc
                .workspace()
                .trajectory()
                .sample(time)
                .state
                .acceleration,
        };
        let gait = matches!(self.planner.mode(), MotionMode::Walk | MotionMode::Moonwalk);
        self.mpc
            .set_zmp_reference(gait.then_some(self.settings.gait_zmp_reference));
        let mpc_out = self
            .mpc
            .step(time, &com_state, &self.plan)
            .map_err(ControllerFault::Mpc)?;
        let com_ref = mpc_out.trajectory.sample(time);
        self.report.mpc = Some(MpcSummary {
            status: mpc_out.report.status,
            hard_constraints: mpc_out.report.hard_constraints,
            source: mpc_out.report.source,
            min_margin: mpc_out.report.min_margin(),
            iterations: mpc_out.report.iterations,
        });
        Ok(com_ref)
    }

    /// [`TickStage::IkBuild`]: the IK targets (paper Table I), the early-touchdown hold and the
    /// line-support balance (both from the kinematics at the measured configuration, on the ticks
    /// that look at the wheels), then the IK QP's assembly (paper Eq. 14) at `fk`.
    fn stage_ik_build(
        &mut self,
        kin: &K,
        fk: &impl Placements,
        measured: &MeasuredState<'_>,
        terrain: &Terrain,
        com_ref: &ComReference,
    ) -> Result<(), ControllerFault> {
        self.targets.update(
            self.planner.output(),
            com_ref,
            &self.description,
            &self.settings.ik,
            fk,
        );
        let r = self.description.wheel_radius;

        // --- Kinematics at the measured configuration, on the ticks that look at the wheels
        let feet_in_contact = self
            .planner
            .output()
            .feet
            .iter()
            .filter(|f| f.in_contact)
            .count();
        let balance_inputs = BalanceInputs {
            description: &self.description,
            settings: &self.settings.balance,
            measured,
            v_ik: &self.v_ref,
        };
        let balance_looks = self.balance.looks(&balance_inputs, feet_in_contact);
        let td = &self.settings.touchdown;
        let touchdown_looks = (0..self.targets.feet.len()).any(|i| {
            self.touchdown
                .needs_measurement(td, i, &self.targets.feet[i])
        });
        let fk_m = if balance_looks || touchdown_looks {
            Some(
                kin.forward_kinematics(&mut self.measured_ws, measured.q)
                    .map_err(ControllerFault::Kinematics)?,
            )
        } else {
            None
        };

        // --- Early touchdown: a wheel down before its plan stops pressing the body up
        for (i, (t, leg)) in self
            .targets
            .feet
            .iter_mut()
            .zip(&self.description.legs)
            .enumerate()
        {
            let clearance = fk_m.as_ref().map(|fk| {
                let hub = fk.frame_pose(leg.hub).translation.vector;
                hub.z - r - terrain.height_at(hub.x, hub.y)
            });
            self.touchdown.apply(td, i, t, clearance, self.dt);
        }

        // --- Balance on a line support: the robot rolls off the plan under its capture point
        self.report.balance = self.balance.tick(
            &balance_inputs,
            fk_m.as_ref().filter(|_| balance_looks),
            &com_ref.state,
            terrain,
            &self.targets,
        );
        // --- Whole-body IK (paper Sec. III, Eq. 14)
        self.ik
            .assemble(&self.ik_model, fk, &self.targets, self.dt)
            .map_err(ControllerFault::Ik)?;
        Ok(())
    }

    /// [`TickStage::IkSolve`]: the assembled IK QP's warm-started solve; the IK's velocity.
    fn stage_ik_solve(&mut self) -> Result<(), ControllerFault> {
        let ik_report = *self
            .ik
            .solve_assembled(&self.ik_model)
            .map_err(ControllerFault::Ik)?;
        self.report.ik = Some(ik_report);
        self.v_ref.copy_from_slice(self.ik.velocity());
        Ok(())
    }

    /// [`TickStage::Output`]: the torque feed-forward of the planned load at `fk` (the
    /// configuration the IK linearised at), the integration of the IK's velocity with the
    /// balance's extra wheel rates, and the joint command.
    fn stage_output(
        &mut self,
        kin: &K,
        fk: &impl Placements,
        com_ref: &ComReference,
        time: f64,
    ) -> Result<(), ControllerFault> {
        // --- Torque feed-forward of the planned load, at the configuration the IK linearised at
        let (bv, mass) = (kin.base().nv(), kin.total_mass());
        if self.settings.load_feed_forward {
            // (the CoM Jacobian at this configuration is the MPC's, above)
            self.load.torques(
                LoadInputs {
                    fk,
                    com_jacobian: &self.com_jacobian,
                    description: &self.description,
                    targets: &self.targets,
                    com: &com_ref.state,
                    cart_table: &self.mpc.model().settings().cart_table,
                    mass,
                    base_nv: bv,
                },
                &mut self.command.effort,
            );
        } else {
            self.command.effort.fill(0.0);
        }

        // --- Integrate and command
        hylo_robot::integrate(kin, &self.q_ref, &self.v_ref, self.dt, &mut self.q_next)
            .map_err(ControllerFault::Kinematics)?;
        std::mem::swap(&mut self.q_ref, &mut self.q_next);
        // the balance's rolling: the wheels turn further than the IK's plan
        for (leg, rate) in self.description.legs.iter().zip(self.balance.wheel_rates()) {
            self.q_ref[leg.wheel_q] += rate * self.dt;
        }
        let (bq, bv, dof) = (kin.base().nq(), kin.base().nv(), kin.dof());
        self.command
            .position
            .copy_from_slice(&self.q_ref[bq..bq + dof]);
        self.command
            .velocity
            .copy_from_slice(&self.v_ref[bv..bv + dof]);
        for (w, leg) in self
            .command
            .wheel_velocity
            .iter_mut()
            .zip(&self.description.legs)
        {
            *w = self.v_ref[leg.wheel_v];
        }
        for (i, (leg, rate)) in self
            .description
            .legs
            .iter()
            .zip(self.balance.wheel_rates())
            .enumerate()
        {
            self.command.wheel_velocity[i] += rate;
            self.command.velocity[leg.wheel_v - bv] += rate;
        }
        self.report.time = time;
        Ok(())
    }
}
