//! Settings of the controller: its rate, the input checks, and the settings of its three layers.

use crate::checks::{first_not_positive, is_non_negative, is_positive};
use hylo_solver::QpSettings;

use super::{BalanceSettings, FallSettings, TouchdownSettings};
use crate::com_mpc::{ComMpcSettings, ZmpReference};
use crate::footstep::PlannerSettings;
use crate::wbik::WholeBodyIkSettings;

/// Where the whole-body IK's configuration comes from each tick.
#[derive(Copy, Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(tag = "kind", rename_all = "snake_case"))]
pub enum BaseFeedback {
    /// The IK integrates its own configuration from its commands, as position-controlled robots do
    /// (paper Sec. III); the measured state is used to start, to check the robot, and nothing else.
    /// The real robot then drifts from the plan by whatever its wheels slip and its servos lag (in
    /// the simulated thin-plane run: 3 cm RMS, a 1° heading error after the landings).
    OpenLoop,
    /// As `OpenLoop`, but the IK's base position (x, y) and yaw are pulled towards the measured
    /// (estimated) ones with a first-order filter of this time constant (s), so that the plan stays
    /// registered to the world the obstacles are perceived in when the wheels slip. The IK then
    /// rolls the supporting wheels back onto the plan through its foot tasks. In the rolling modes
    /// (drive, hybrid crossing); walking and the moonwalk hold their stance feet, which cannot roll
    /// a correction back: there the whole plan turns with the IK's base toward the measured yaw
    /// instead (position is left to the plan: the leg odometry cannot see a stance wheel creep).
    /// The default, with a time constant of 0.5 s.
    Estimated {
        /// Time constant (s).
        time_constant: f64,
    },
}

impl Default for BaseFeedback {
    fn default() -> Self {
        Self::Estimated { time_constant: 0.5 }
    }
}

/// Settings of the [`Controller`](super::Controller).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct ControllerSettings {
    /// Control rate (Hz, default 200; 1 kHz works). *Setup-only.*
    pub rate: f64,
    /// Oldest measured state the controller accepts, relative to its clock (s, default 0.05).
    pub max_state_age: f64,
    /// How far a measured joint may lie outside its URDF limits before the state is refused (rad or
    /// m, default 0.05).
    pub joint_limit_tolerance: f64,
    /// Base acceleration limit of the command (m/s², default 0.5).
    pub max_linear_acceleration: f64,
    /// Yaw acceleration limit of the command (rad/s², default 1.0).
    pub max_angular_acceleration: f64,
    /// Braking deceleration (m/s², default 1.0).
    pub max_braking_deceleration: f64,
    /// The nominal CoM height above the supporting feet (m); `None` (default): the model's, at the
    /// home posture. *Setup-only.*
    pub nominal_com_height: Option<f64>,
    /// Largest number of obstacles the terrain may hold (default 16). *Setup-only.*
    pub max_obstacles: usize,
    /// Where the IK's configuration comes from.
    pub base_feedback: BaseFeedback,
    /// The foot placement planner's settings (paper Sec. II-A).
    pub planner: PlannerSettings,
    /// The CoM MPC's settings (paper Sec. II-B; the robot's leg count and nominal CoM height come
    /// from the description and the model). *Setup-only.* Its `zmp_reference` (default
    /// the support's centroid, paper Eq. 13) holds in the rolling modes.
    pub mpc: ComMpcSettings,
    /// The MPC's ZMP reference in walking and the moonwalk. Default [`ZmpReference::Inset`] 5 cm
    /// (m) inside the support edge nearest the feet's centroid, which moves the CoM less than the
    /// centroid does when one leg lifts (why: `docs/scenarios.md`, "Settings and why"). The
    /// rolling modes keep `mpc.zmp_reference`.
    pub gait_zmp_reference: ZmpReference,
    /// The whole-body IK's weights and gains (paper Sec. III, Table I).
    pub ik: WholeBodyIkSettings,
    /// Capture-point feedback through the wheels while two wheels carry the robot (the bound).
    pub balance: BalanceSettings,
    /// The early-touchdown hold: a swing wheel measured on the ground before its planned
    /// touchdown descends the rest of the way slowly.
    pub touchdown: TouchdownSettings,
    /// Whether the joint command carries the torque feed-forward of the planned static load
    /// ([`JointCommand::effort`](super::JointCommand::effort)): the gravity of the robot against
    /// its weight shared by the supporting wheels at the plan's ZMP, so that the position servos
    /// hold their targets without sagging. Default true; off, the efforts are zero (for drives
    /// that take no torque input).
    pub load_feed_forward: bool,
    /// Fall detection from the estimated base tilt and its rate ([`FallSettings`]).
    pub fall: FallSettings,
    /// The IK's QP solver settings. *Setup-only.*
    #[cfg_attr(feature = "serde", serde(skip))]
    pub ik_solver: QpSettings,
}

impl Default for ControllerSettings {
    fn default() -> Self {
        Self {
            rate: 200.0,
            max_state_age: 0.05,
            joint_limit_tolerance: 0.05,
            max_linear_acceleration: 0.5,
            max_angular_acceleration: 1.0,
            max_braking_deceleration: 1.0,
            nominal_com_height: None,
            max_obstacles: 16,
            base_feedback: BaseFeedback::default(),
            planner: PlannerSettings::default(),
            mpc: ComMpcSettings::default(),
            gait_zmp_reference: ZmpReference::Inset { margin: 0.05 },
            ik: WholeBodyIkSettings::default(),
            balance: BalanceSettings::default(),
            touchdown: TouchdownSettings::default(),
            load_feed_forward: true,
            fall: FallSettings::default(),
            ik_solver: QpSettings::default(),
        }
    }
}

/// A controller setting out of range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControllerSettingsError {
    /// A scalar setting of the controller itself.
    #[error("controller setting `{name}` {reason}")]
    OutOfRange {
        /// The field.
        name: &'static str,
        /// What is wrong.
        reason: &'static str,
    },
    /// The IK's settings.
    #[error(transparent)]
    Ik(#[from] crate::wbik::WholeBodyIkSettingsError),
}

impl ControllerSettings {
    /// The control period 1/rate (s).
    pub fn dt(&self) -> f64 {
        1.0 / self.rate
    }

    /// Checks the controller's own fields and the IK's (the planner and MPC check theirs when they
    /// are built).
    ///
    /// # Errors
    /// The first field out of range.
    pub fn validate(&self) -> Result<(), ControllerSettingsError> {
        if let ZmpReference::Inset { margin } = self.gait_zmp_reference {
            if !is_non_negative(margin) {
                return Err(ControllerSettingsError::OutOfRange {
                    name: "gait_zmp_reference.margin",
                    reason: "must be a finite non-negative number",
                });
            }
        }
        let positive = [
            ("rate", self.rate),
            ("max_state_age", self.max_state_age),
            ("max_linear_acceleration", self.max_linear_acceleration),
            ("max_angular_acceleration", self.max_angular_acceleration),
            ("max_braking_deceleration", self.max_braking_deceleration),
        ];
        if let Some((name, _)) = first_not_positive(&positive) {
            return Err(ControllerSettingsError::OutOfRange {
                name,
                reason: "must be a finite positive number",
            });
        }
        if !(self.rate >= 20.0 && self.rate <= 10_000.0) {
            return Err(ControllerSettingsError::OutOfRange {
                name: "rate",
                reason: "must lie between 20 Hz and 10 kHz",
            });
        }
        if !is_non_negative(self.joint_limit_tolerance) {
            return Err(ControllerSettingsError::OutOfRange {
                name: "joint_limit_tolerance",
                reason: "must be a finite non-negative number",
            });
        }
        if let Some(h) = self.nominal_com_height {
            if !is_positive(h) {
                return Err(ControllerSettingsError::OutOfRange {
                    name: "nominal_com_height",
                    reason: "must be a finite positive number",
                });
            }
        }
        if let BaseFeedback::Estimated { time_constant } = self.base_feedback {
            if !is_positive(time_constant) {
                return Err(ControllerSettingsError::OutOfRange {
                    name: "base_feedback.time_constant",
                    reason: "must be a finite positive number",
                });
            }
        }
        let (b, t) = (self.balance, self.touchdown);
        let non_negative = [
            ("balance.gain", b.gain),
            ("balance.position_gain", b.position_gain),
            ("balance.lift_clearance", b.lift_clearance),
            ("touchdown.speed", t.speed),
            ("touchdown.clearance", t.clearance),
        ];
        for (name, v) in non_negative {
            if !is_non_negative(v) {
                return Err(ControllerSettingsError::OutOfRange {
                    name,
                    reason: "must be a finite non-negative number",
                });
            }
        }
        if !is_positive(b.max_speed) {
            return Err(ControllerSettingsError::OutOfRange {
                name: "balance.max_speed",
                reason: "must be a finite positive number",
            });
        }
        if let Err((name, reason)) = self.fall.check() {
            return Err(ControllerSettingsError::OutOfRange { name, reason });
        }
        self.ik.validate()?;
        Ok(())
    }
}
