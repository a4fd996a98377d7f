//! The controller a user runs on the robot: one allocation-free tick of planner → CoM MPC →
//! whole-body IK (paper Fig. 1), with input checks and a safe command on every fault.
//!
//! ```text
//!  measured state ─┐        terrain ─┐
//!  command ────────┤                 ▼
//!                  ├─► HybridPlanner (Sec. II-A) ─► feet (r_i, ṙ_i, c_i, steering), virtual centre
//!                  │          │ ContactPlan over the horizon
//!                  │          ▼
//!                  ├─► ComMpc (Sec. II-B) ─► CoM reference at the tick's time
//!                  ▼
//!             WholeBodyIk (Sec. III, Eq. 14) ─► q̇ ─► integrated joint positions, wheel velocities
//! ```
//!
//! # The IK's configuration
//! The IK linearises at its own configuration, integrated from its commands ([`BaseFeedback`]):
//! position-controlled joints track it, so integrating from the measured joints would leave a
//! steady sag under load. The measured state starts the controller, is checked every tick, and,
//! with [`BaseFeedback::Estimated`], keeps the IK's base registered to the estimated base.
//!
//! # Faults
//! A measured state with NaN/inf, a bad quaternion, joints beyond their limits, or a stale time
//! stamp; a non-finite command; a planner, MPC or IK failure: the tick sends the **safe command**
//! (the last safe posture, wheels braking to zero speed), says why in [`TickReport::fault`], and the
//! next good tick restarts the layers from the measured state. A command is never NaN.

mod balance;
mod command;
mod load;
mod report;
mod settings;
mod touchdown;

use balance::LineBalance;
pub use balance::{BalanceReport, BalanceSettings};
pub use command::{ControlCommand, ControlMode, JointCommand, MeasuredState};
use load::StaticLoad;
pub use report::{ControllerFault, MpcSummary, TickReport};
pub use settings::{BaseFeedback, ControllerSettings, ControllerSettingsError};
use touchdown::EarlyTouchdown;
pub use touchdown::TouchdownSettings;

use hylo_dynamics::{ContactPlan, Terrain};
use hylo_robot::{Kinematics, Placements};
use nalgebra::{DMatrix, UnitQuaternion, Vector2, Vector3};

use crate::com_mpc::{ComMpc, ComMpcSetupError, ComState};
use crate::description::ResolvedDescription;
use crate::footstep::{
    HybridPlanner, LocomotionCommand, MotionMode, PlannerError, PlannerInit, PlannerModel, Stance,
    Twist,
};
use crate::wbik::{wheel_forward, IkTargets, WholeBodyIk, WholeBodyIkModel};

/// Why a controller could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ControllerSetupError {
    /// The controller's settings.
    #[error(transparent)]
    Settings(#[from] ControllerSettingsError),
    /// The planner's model or settings.
    #[error("planner: {0}")]
    Planner(#[from] PlannerError),
    /// The MPC's settings.
    #[error("CoM MPC: {0}")]
    Mpc(#[from] ComMpcSetupError),
    /// The IK's solver.
    #[error("whole-body IK solver: {0}")]
    Solver(#[from] hylo_solver::SetupError),
    /// The home configuration is refused by the kinematics.
    #[error("home configuration: {0}")]
    Home(#[from] hylo_robot::StateError),
}

/// The output of one tick: the command to send and what happened.
#[derive(Debug)]
pub struct TickOutput<'a> {
    /// The joint command (the safe one on a fault).
    pub command: &'a JointCommand,
    /// Each stage's status.
    pub report: &'a TickReport,
}

/// The stages of one tick, in the order they run, as [`Controller::tick_observed`] reports them.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum TickStage {
    /// Input checks of the measured state and the command, the clock, and (on the first tick or
    /// after a fault) the restart of every layer from the measured state.
    Input,
    /// The foot placement planner's tick (paper Sec. II-A) and its contact plan over the horizon.
    Planner,
    /// Forward kinematics at the IK's configuration, the CoM Jacobian and the CoM velocity.
    Kinematics,
    /// The CoM MPC's tick (paper Sec. II-B) and its reference at the tick's time.
    Mpc,
    /// The IK targets (paper Table I) and the assembly of the IK QP (paper Eq. 14).
    IkBuild,
    /// The IK QP's solve (data update, warm-started solve, checks).
    IkSolve,
    /// Integration of the IK's velocity and the joint command.
    Output,
}

impl TickStage {
    /// Every stage, in tick order.
    pub const ALL: [TickStage; 7] = [
        TickStage::Input,
        TickStage::Planner,
        TickStage::Kinematics,
        TickStage::Mpc,
        TickStage::IkBuild,
        TickStage::IkSolve,
        TickStage::Output,
    ];

    /// A short lower-case name (`input`, `planner`, `kinematics`, `mpc`, `ik_build`, `ik_solve`,
    /// `output`).
    pub fn name(self) -> &'static str {
        match self {
            TickStage::Input => "input",
            TickStage::Planner => "planner",
            TickStage::Kinematics => "kinematics",
            TickStage::Mpc => "mpc",
            TickStage::IkBuild => "ik_build",
            TickStage::IkSolve => "ik_solve",
            TickStage::Output => "output",
        }
    }
}

/// The hybrid locomotion controller (paper Fig. 1) for a robot with kinematics `K`.
///
/// [`Controller::new`] allocates everything; [`Controller::tick`] never allocates.
pub struct Controller<K: Kinematics> {
    kin: K,
    kin_ws: K::Workspace,
    /// The line-support balance's state and buffers.
    balance: LineBalance,
    /// The early-touchdown hold.
    touchdown: EarlyTouchdown,
    /// Kinematics at the measured configuration (the balance's and the touchdown hold's, once a
    /// tick).
    measured_ws: K::Workspace,
    description: ResolvedDescription,
    settings: ControllerSettings,
    dt: f64,
    planner: HybridPlanner,
    mpc: ComMpc,
    plan: ContactPlan,
    ik_model: WholeBodyIkModel,
    ik: WholeBodyIk,
    targets: IkTargets,
    /// The IK's configuration (nq) and its last velocity (nv).
    q_ref: Vec<f64>,
    q_next: Vec<f64>,
    v_ref: Vec<f64>,
    /// The last configuration that produced a good command.
    q_safe: Vec<f64>,
    com_jacobian: DMatrix<f64>,
    load: StaticLoad,
    feet_buf: Vec<Vector3<f64>>,
    heading_buf: Vec<f64>,
    command: JointCommand,
    report: TickReport,
    /// The controller's clock (s) once started.
    clock: Option<f64>,
    /// Whether the previous tick faulted (the next good one restarts the layers).
    faulted: bool,
    last_stance: Stance,
    tick_count: u64,
}

impl<K: Kinematics> Controller<K> {
    /// Builds the controller: planner, MPC and IK models and workspaces, all buffers.
    ///
    /// # Errors
    /// [`ControllerSetupError`] when a setting is out of range or a layer refuses its model.
    ///
    /// # Allocation
    /// Allocates everything the ticks use.
    pub fn new(
        kin: K,
        description: ResolvedDescription,
        settings: ControllerSettings,
    ) -> Result<Self, ControllerSetupError> {
        settings.validate()?;
        let dt = settings.dt();
        let n_legs = description.n_legs();
        let mut kin_ws = kin.new_workspace();
        let r = description.wheel_radius;

        // Nominal CoM height above the feet at the home posture.
        let nominal_height = match settings.nominal_com_height {
            Some(h) => h,
            None => {
                let fk = kin.forward_kinematics(&mut kin_ws, &description.home)?;
                let ground = description
                    .legs
                    .iter()
                    .map(|l| fk.frame_pose(l.hub).translation.vector.z - r)
                    .sum::<f64>()
                    / n_legs as f64;
                fk.com().z - ground
            }
        };

        let pm = PlannerModel::from_description(&description).map_err(PlannerError::from)?;
        let planner = HybridPlanner::with_capacity(&pm, &settings.planner, settings.max_obstacles)?;

        let mut mpc_settings = settings.mpc.clone();
        mpc_settings.n_legs = n_legs;
        mpc_settings.nominal_height = nominal_height;
        let mpc = ComMpc::new(mpc_settings)?;
        let plan = mpc.model().contact_plan_template();

        let ik_model = WholeBodyIkModel::new(&kin, &description, settings.ik.clone())
            .map_err(ControllerSettingsError::from)?;
        let ik = WholeBodyIk::new(&ik_model, settings.ik_solver)?;
        let (nq, nv, dof) = (kin.nq(), kin.nv(), kin.dof());
        let home = description.home.clone();
        Ok(Self {
            kin_ws,
            balance: LineBalance::new(n_legs, nv),
            touchdown: EarlyTouchdown::new(n_legs),
            measured_ws: kin.new_workspace(),
            dt,
            planner,
            mpc,
            plan,
            targets: IkTargets::new(n_legs),
            ik_model,
            ik,
            q_ref: home.clone(),
            q_next: vec![0.0; nq],
            v_ref: vec![0.0; nv],
            q_safe: home,
            com_jacobian: DMatrix::zeros(3, nv),
            load: StaticLoad::new(n_legs, nv),
            feet_buf: vec![Vector3::zeros(); n_legs],
            heading_buf: vec![0.0; n_legs],
            command: JointCommand::new(dof, n_legs),
            report: TickReport::default(),
            clock: None,
            faulted: false,
            last_stance: Stance::NOMINAL,
            tick_count: 0,
            kin,
            description,
            settings,
        })
    }

    /// The kinematic model.
    pub fn kinematics(&self) -> &K {
        &self.kin
    }

    /// The resolved robot description.
    pub fn description(&self) -> &ResolvedDescription {
        &self.description
    }

    /// The settings.
    pub fn settings(&self) -> &ControllerSettings {
        &self.settings
    }

    /// The control period (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The planner (its last output, gait state).
    pub fn planner(&self) -> &HybridPlanner {
        &self.planner
    }

    /// The CoM MPC (its last trajectory and report).
    pub fn mpc(&self) -> &ComMpc {
        &self.mpc
    }

    /// The whole-body IK (its last QP and solution).
    pub fn ik(&self) -> &WholeBodyIk {
        &self.ik
    }

    /// The whole-body IK's model (tasks, weights, limits) the ticks build their QPs from.
    pub fn ik_model(&self) -> &WholeBodyIkModel {
        &self.ik_model
    }

    /// The targets the IK tracked in the last tick.
    pub fn ik_targets(&self) -> &IkTargets {
        &self.targets
    }

    /// The IK's configuration after the last tick (the commanded robot, base included), length nq.
    pub fn commanded_configuration(&self) -> &[f64] {
        &self.q_ref
    }

    /// The IK's generalised velocity of the last tick, length nv.
    pub fn commanded_velocity(&self) -> &[f64] {
        &self.v_ref
    }

    /// Which legs the last tick's plan has supporting (for the state estimator), leg order.
    pub fn contacts(&self) -> impl Iterator<Item = bool> + '_ {
        self.planner.output().feet.iter().map(|f| f.in_contact)
    }

    /// The last command.
    pub fn command(&self) -> &JointCommand {
        &self.command
    }

    /// The last report.
    pub fn report(&self) -> &TickReport {
        &self.report
    }

    /// Forgets the running state: the next tick starts again from the measured state.
    pub fn reset(&mut self) {
        self.clock = None;
        self.faulted = false;
    }

    /// One control tick (paper Fig. 1): planner → MPC → IK.
    ///
    /// `measured` is the robot's state (base from the state estimator, joints from the encoders)
    /// with its time stamp; `command` the user's; `terrain` the perceived obstacles. The first tick
    /// (and the first after a fault) starts every layer from `measured`. The controller's clock
    /// then advances by 1/rate per tick.
    ///
    /// Always returns a command: the planned one, or on a fault the safe one (last safe posture,
    /// wheels braking) with the fault in the report. Never NaN.
    ///
    /// # Allocation
    /// None.
    pub fn tick(
        &mut self,
        measured: &MeasuredState<'_>,
        command: &ControlCommand,
        terrain: &Terrain,
    ) -> TickOutput<'_> {
        self.tick_observed(measured, command, terrain, |_| {})
    }

    /// [`Controller::tick`], calling `observer` each time a stage has finished, with that stage
    /// ([`TickStage`], in tick order). For timing the stages of real ticks (benchmarks, latency
    /// measurements): e.g. read a clock in `observer`. A tick that faults stops calling it at the
    /// failing stage; `tick` itself is this with an observer that does nothing.
    ///
    /// # Allocation
    /// None (unless `observer` allocates).
    pub fn tick_observed(
        &mut self,
        measured: &MeasuredState<'_>,
        command: &ControlCommand,
        terrain: &Terrain,
        mut observer: impl FnMut(TickStage),
    ) -> TickOutput<'_> {
        self.tick_count += 1;
        self.report.tick = self.tick_count;
        self.report.mode = command.mode;
        self.report.fault = None;
        self.report.initialised = false;
        self.report.planner = None;
        self.report.mpc = None;
        self.report.ik = None;
        match self.run(measured, command, terrain, &mut observer) {
            Ok(()) if self.command_is_finite() => {
                self.faulted = false;
                self.q_safe.copy_from_slice(&self.q_ref);
                self.command.safe = false;
            }
            Ok(()) => self.fault(ControllerFault::NonFiniteOutput),
            Err(fault) => self.fault(fault),
        }
        TickOutput {
            command: &self.command,
            report: &self.report,
        }
    }

    fn command_is_finite(&self) -> bool {
        self.command.is_finite() && self.q_ref.iter().all(|v| v.is_finite())
    }

    /// The safe command: hold the last safe posture, brake the wheels.
    fn fault(&mut self, fault: ControllerFault) {
        self.report.fault = Some(fault);
        self.faulted = true;
        self.q_ref.copy_from_slice(&self.q_safe);
        self.v_ref.fill(0.0);
        let base = self.kin.base().nq();
        self.command
            .position
            .copy_from_slice(&self.q_safe[base..base + self.kin.dof()]);
        self.command.velocity.fill(0.0);
        self.command.wheel_velocity.fill(0.0);
        self.command.safe = true;
    }

    fn run(
        &mut self,
        measured: &MeasuredState<'_>,
        command: &ControlCommand,
        terrain: &Terrain,
        observer: &mut impl FnMut(TickStage),
    ) -> Result<(), ControllerFault> {
        self.check_measured(measured)?;
        if !(command.velocity.is_finite()
            && command.stance.length_scale.is_finite()
            && command.stance.width_scale.is_finite())
        {
            return Err(ControllerFault::NonFiniteCommand);
        }
        // The clock: started by the first good state, then 1/rate per tick.
        let time = match self.clock {
            Some(c) if !self.faulted => c + self.dt,
            _ => measured.time,
        };
        let age = time - measured.time;
        if !(age.is_finite() && age <= self.settings.max_state_age) {
            return Err(ControllerFault::StaleState { age });
        }
        if self.clock.is_none() || self.faulted {
            self.start(time, measured, terrain)?;
        } else {
            self.clock = Some(time);
        }
        self.apply_base_feedback(measured);
        observer(TickStage::Input);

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
        observer(TickStage::Planner);

        // --- Kinematics at the IK's configuration
        let fk = self
            .kin
            .forward_kinematics(&mut self.kin_ws, &self.q_ref)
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
        observer(TickStage::Kinematics);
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
        observer(TickStage::Mpc);

        // --- IK targets (paper Table I)
        let out = self.planner.output();
        let r = self.description.wheel_radius;
        self.targets.com_position = com_ref.state.position;
        self.targets.com_velocity = com_ref.state.velocity;
        self.targets.pelvis_orientation =
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), out.centre.yaw);
        self.targets.pelvis_angular_velocity = Vector3::new(0.0, 0.0, out.centre.yaw_rate);
        for ((t, f), leg) in self
            .targets
            .feet
            .iter_mut()
            .zip(&out.feet)
            .zip(&self.description.legs)
        {
            let n = Vector3::z();
            t.position = f.position + r * n;
            t.velocity = f.velocity;
            t.support = f.in_contact;
            t.heading = f.steering_yaw;
            t.heading_rate = f.steering_rate;
            // Lateral path following: a rolling supporting wheel steers back onto its path.
            let ik = &self.settings.ik;
            if f.in_contact
                && ik.lateral_gain > 0.0
                && f.rolling_speed.abs() >= ik.lateral_min_speed
            {
                let hub = fk.frame_pose(leg.hub).translation.vector;
                let e = t.position - hub;
                let (sh, ch) = f.steering_yaw.sin_cos();
                let lateral = -e.x * sh + e.y * ch;
                let s = (ik.lateral_gain * lateral / f.rolling_speed).clamp(-1.0, 1.0);
                let max = ik.max_lateral_correction;
                // Faded in between the minimum speed and twice it: no jump of the target.
                let fade = (f.rolling_speed.abs() / ik.lateral_min_speed - 1.0).clamp(0.0, 1.0);
                t.heading += fade * s.asin().clamp(-max, max);
            }
            t.rolling_speed = f.rolling_speed;
            t.ground_normal = n;
        }

        // --- Kinematics at the measured configuration, on the ticks that look at the wheels
        let feet_in_contact = self
            .planner
            .output()
            .feet
            .iter()
            .filter(|f| f.in_contact)
            .count();
        let balance_looks = self.balance.looks(
            &self.description,
            &self.settings.balance,
            feet_in_contact,
            measured,
            &self.v_ref,
        );
        let td = &self.settings.touchdown;
        let touchdown_looks = (0..self.targets.feet.len()).any(|i| {
            self.touchdown
                .needs_measurement(td, i, &self.targets.feet[i])
        });
        let fk_m = if balance_looks || touchdown_looks {
            Some(
                self.kin
                    .forward_kinematics(&mut self.measured_ws, measured.q)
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
            fk_m.as_ref().filter(|_| balance_looks),
            &self.description,
            &self.settings.balance,
            measured,
            &com_ref.state,
            &self.v_ref,
            terrain,
            &self.targets,
        );
        // --- Whole-body IK (paper Sec. III, Eq. 14)
        self.ik
            .assemble(&self.ik_model, &fk, &self.targets, self.dt)
            .map_err(ControllerFault::Ik)?;
        observer(TickStage::IkBuild);
        let ik_report = *self
            .ik
            .solve_assembled(&self.ik_model)
            .map_err(ControllerFault::Ik)?;
        self.report.ik = Some(ik_report);
        self.v_ref.copy_from_slice(self.ik.velocity());
        observer(TickStage::IkSolve);

        // --- Torque feed-forward of the planned load, at the configuration the IK linearised at
        let (bv, mass) = (self.kin.base().nv(), self.kin.total_mass());
        if self.settings.load_feed_forward {
            // (the CoM Jacobian at this configuration is the MPC's, above)
            self.load.torques(
                &fk,
                &self.com_jacobian,
                &self.description,
                &self.targets,
                &com_ref.state,
                &self.mpc.model().settings().cart_table,
                mass,
                bv,
                &mut self.command.effort,
            );
        } else {
            self.command.effort.fill(0.0);
        }

        // --- Integrate and command
        hylo_robot::integrate(
            &self.kin,
            &self.q_ref,
            &self.v_ref,
            self.dt,
            &mut self.q_next,
        )
        .map_err(ControllerFault::Kinematics)?;
        std::mem::swap(&mut self.q_ref, &mut self.q_next);
        // the balance's rolling: the wheels turn further than the IK's plan
        for (leg, rate) in self.description.legs.iter().zip(self.balance.wheel_rates()) {
            self.q_ref[leg.wheel_q] += rate * self.dt;
        }
        let (bq, bv, dof) = (self.kin.base().nq(), self.kin.base().nv(), self.kin.dof());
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
        observer(TickStage::Output);
        Ok(())
    }

    /// Refuses a measured state that cannot be trusted.
    fn check_measured(&self, m: &MeasuredState<'_>) -> Result<(), ControllerFault> {
        let (nq, nv) = (self.kin.nq(), self.kin.nv());
        if m.q.len() != nq || m.v.len() != nv {
            return Err(ControllerFault::StateDimension {
                q_len: m.q.len(),
                v_len: m.v.len(),
                nq,
                nv,
            });
        }
        if !m.time.is_finite() {
            return Err(ControllerFault::StaleState { age: f64::NAN });
        }
        if let Some(index) = m.q.iter().position(|x| !x.is_finite()) {
            return Err(ControllerFault::State(hylo_robot::StateError::NonFinite {
                index,
            }));
        }
        if let Some(index) = m.v.iter().position(|x| !x.is_finite()) {
            return Err(ControllerFault::NonFiniteVelocity { index });
        }
        let norm = (m.q[3] * m.q[3] + m.q[4] * m.q[4] + m.q[5] * m.q[5] + m.q[6] * m.q[6]).sqrt();
        if (norm - 1.0).abs() > hylo_robot::QUATERNION_NORM_TOLERANCE {
            return Err(ControllerFault::State(
                hylo_robot::StateError::QuaternionNorm { norm },
            ));
        }
        let tol = self.settings.joint_limit_tolerance;
        let bq = self.kin.base().nq();
        for j in 0..self.kin.dof() {
            let lim = self.kin.joint_limits(hylo_robot::JointId::new(j));
            let x = m.q[bq + j];
            if x < lim.lower - tol || x > lim.upper + tol {
                return Err(ControllerFault::JointOutOfRange {
                    joint: j,
                    position: x,
                    lower: lim.lower,
                    upper: lim.upper,
                });
            }
        }
        Ok(())
    }

    /// (Re)starts every layer from the measured state.
    fn start(
        &mut self,
        time: f64,
        m: &MeasuredState<'_>,
        terrain: &Terrain,
    ) -> Result<(), ControllerFault> {
        self.q_ref.copy_from_slice(m.q);
        // Joints into their limits (the IK's bounds assume it).
        let bq = self.kin.base().nq();
        for j in 0..self.kin.dof() {
            let lim = self.kin.joint_limits(hylo_robot::JointId::new(j));
            let x = &mut self.q_ref[bq + j];
            *x = x.clamp(lim.lower, lim.upper);
        }
        self.v_ref.fill(0.0);
        let r = self.description.wheel_radius;
        let fk = self
            .kin
            .forward_kinematics(&mut self.kin_ws, &self.q_ref)
            .map_err(ControllerFault::Kinematics)?;
        for (i, leg) in self.description.legs.iter().enumerate() {
            let hub = fk.frame_pose(leg.hub).translation.vector;
            self.feet_buf[i] = hub - r * Vector3::z();
            let spin = fk.joint_axis(leg.wheel).into_inner();
            self.heading_buf[i] =
                wheel_forward(&spin, &Vector3::z()).map_or(0.0, |f| f.y.atan2(f.x));
        }
        let pelvis = fk.frame_pose(self.description.pelvis);
        let yaw = {
            let x = pelvis.rotation * Vector3::x();
            x.y.atan2(x.x)
        };
        let base_xy = pelvis.translation.vector.xy();
        self.planner
            .reset(
                &PlannerInit {
                    time: time - self.dt,
                    base_xy,
                    base_yaw: yaw,
                    feet: &self.feet_buf,
                    wheel_headings: Some(&self.heading_buf),
                    twist: Twist::ZERO,
                },
                terrain,
            )
            .map_err(ControllerFault::Planner)?;
        self.mpc.reset();
        self.ik.reset();
        self.balance.reset();
        self.touchdown.reset();
        self.clock = Some(time);
        self.faulted = false;
        self.report.initialised = true;
        Ok(())
    }

    /// Pulls the IK's base (x, y, yaw) towards the measured one ([`BaseFeedback::Estimated`]).
    ///
    /// While the wheels roll the robot along (driving, crossing) only the IK's base moves: the
    /// rolling feet then carry the correction back onto the plan. Walking and the moonwalk hold
    /// their stance feet on the ground, where moving the base alone would push them against it;
    /// there the whole plan turns with the base about it, rigidly (planner, MPC trajectory and IK
    /// base: the stance feet stay where they are relative to the base), toward the measured yaw
    /// only: the plan's heading is re-registered to the robot's, and the next footholds are placed
    /// from there (without it the walk scenario veered 6° off in 12 s). Standing still (stop,
    /// home) nothing moves.
    fn apply_base_feedback(&mut self, m: &MeasuredState<'_>) {
        let BaseFeedback::Estimated { time_constant } = self.settings.base_feedback else {
            return;
        };
        let whole_plan = match self.planner.mode() {
            MotionMode::Drive | MotionMode::HybridCrossing => false,
            MotionMode::Walk | MotionMode::Moonwalk => true,
            _ => return,
        };
        let a = (self.dt / time_constant).min(1.0);
        let pivot = Vector2::new(self.q_ref[0], self.q_ref[1]);
        // the gaits take the heading only: the IMU's yaw does not drift with the steps, the leg
        // odometry's position does (it cannot see stance wheels creeping), and re-registering to it
        // made the moonwalk's tracking 2.4 times worse (8 -> 19 mm RMS) for a 15 % gain in the walk
        // on a line support the balance rolls the wheels under the robot, and registering the IK's
        // base to the robot there would roll them back (the base feedback resumes once more
        // wheels are down)
        let balancing = self.report.balance.is_some();
        let delta = if whole_plan || balancing {
            Vector2::zeros()
        } else {
            a * (Vector2::new(m.q[0], m.q[1]) - pivot)
        };
        self.q_ref[0] += delta.x;
        self.q_ref[1] += delta.y;
        let qr = quat(&self.q_ref);
        let qm = quat(m.q);
        let dpsi = a * crate::wbik::wrap_angle(yaw_of(&qm) - yaw_of(&qr));
        let corrected = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), dpsi) * qr;
        let c = corrected.coords;
        self.q_ref[3..7].copy_from_slice(&[c.x, c.y, c.z, c.w]);
        if whole_plan {
            self.planner.move_world(pivot, delta, dpsi);
            self.mpc.move_world(pivot, delta, dpsi);
        }
    }
}

fn quat(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[6], q[3], q[4], q[5]))
}

fn yaw_of(q: &UnitQuaternion<f64>) -> f64 {
    let x = q * Vector3::x();
    x.y.atan2(x.x)
}
