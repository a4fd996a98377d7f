//! Settings of the whole-body IK: the task weights of paper Table I, feedback gains, limits.

use crate::checks::{first_not_non_negative, first_not_positive};

/// Weights, gains and limits of the whole-body IK (paper Eq. 14, Table I).
///
/// Weights are the $\omega_i$ of Eq. 14 (dimensionless, relative); gains are the feedback gains of
/// the task errors, `reference velocity + gain × position error` (1/s). All fields may be changed
/// between ticks except where marked *setup-only*.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct WholeBodyIkSettings {
    /// CoM tracking weight (Table I: 1).
    pub com_weight: f64,
    /// Foot (wheel hub) tracking weight (Table I: 1).
    pub foot_weight: f64,
    /// Pelvis orientation weight (Table I: 1).
    pub pelvis_weight: f64,
    /// Upper-body posture weight: torso, arms, neck (Table I: 0.1).
    pub posture_weight: f64,
    /// Leg posture weight (default 0.05; not in Table I): every joint that is neither upper body nor
    /// a wheel spin is drawn towards the home posture. It acts in the tasks' null space only (it is
    /// 10⁻⁵ of a task-space weight) and stops redundant leg joints from drifting: with the leg under
    /// the hip, hip yaw and steering turn about nearly the same axis.
    pub leg_posture_weight: f64,
    /// Joint-velocity minimisation weight on the leg joints (default 0.01; Table I's 0.1 is kept for
    /// the other joints, see [`Self::joint_velocity_weight`]). The legs must move whenever the base
    /// moves over supporting feet, so Table I's weight there costs the base's motion about as much as
    /// the CoM task gains (measured open loop: the base lags to a seventh of its reference speed and
    /// the CoM trails by 2-3 cm while walking). 0.01 still damps the legs' singular directions; the
    /// velocity limits bound them.
    pub leg_joint_velocity_weight: f64,
    /// Joint-velocity minimisation weight (Table I: 0.1) on the upper body and any joint that is
    /// neither a leg joint nor a wheel spin. Applied to every joint except the wheel
    /// spins, whose rates the rolling constraint sets (a wheel spins 1/r = 12.8 times faster than
    /// the hub moves, so penalising it would brake the robot).
    pub joint_velocity_weight: f64,
    /// Steering task weight: the wheel heading follows the planner's steering angle (default 1).
    pub steering_weight: f64,
    /// Wheel-upright task weight (default 1): the steering axis along the ground normal, so the spin
    /// axis stays parallel to the ground and steering is a pure change of heading.
    pub upright_weight: f64,
    /// Weight of matching each wheel's spin to its planned rolling speed (default 0.01): a swinging
    /// wheel touches down without slipping; for a supporting one it agrees with the rolling
    /// constraint and keeps the QP strictly convex.
    pub wheel_spin_weight: f64,
    /// Tikhonov regularisation on the base and joint velocities (not the wheel spins), keeps the QP
    /// strictly convex (default 1e-6).
    pub regularisation: f64,
    /// CoM feedback gain (1/s, default 40).
    pub com_gain: f64,
    /// Foot feedback gain (1/s, default 40).
    pub foot_gain: f64,
    /// Pelvis orientation feedback gain (1/s, default 20).
    pub pelvis_gain: f64,
    /// Upper-body posture gain (1/s, default 5).
    pub posture_gain: f64,
    /// Steering feedback gain (1/s, default 40).
    pub steering_gain: f64,
    /// Wheel-upright feedback gain (1/s, default 10).
    pub upright_gain: f64,
    /// Margin kept from every joint position limit (rad or m, default 0.01).
    pub joint_limit_margin: f64,
    /// Fraction of each joint's URDF velocity limit the IK may command (default 1).
    pub velocity_limit_scale: f64,
    /// Unit in which the task-space residuals (CoM, feet, pelvis, steering, wheel upright) are
    /// measured against the joint-space ones (posture, joint velocity, in rad/s): m for lengths,
    /// rad for angles (default 0.01, i.e. cm/s and 10 mrad/s).
    ///
    /// Table I's weights are relative, so they only mean something with the residuals' units. In SI
    /// units the joint-velocity weight of 0.1 would cost a 92 kg robot shifting its CoM over fixed
    /// feet about as much as it gains: the base moves at roughly a seventh of the commanded speed and
    /// the feedback has to catch up (measured open loop: 2-3 cm CoM RMS walking). With 1 cm the
    /// weights keep their ratios within each space, tracking is tight, and the joint-velocity term
    /// still damps singular directions.
    pub task_space_unit: f64,
    /// Velocity limit of the upper-body joints in the IK (rad/s, default 1.0), below their URDF limits:
    /// the CoM task may use the torso and arms as counterweights (paper Sec. III), but gently.
    pub upper_body_velocity_limit: f64,
    /// Lateral path-following gain of a rolling supporting wheel (1/s, default 1): the rolling
    /// constraint forbids side slip, so a hub off its planned path sideways (after a servo lag, a
    /// slip, or a base-feedback correction) can only return by steering; the wheel's heading target
    /// is turned by $\arcsin(k\,e_{lat}/v)$ toward the path, $v$ its rolling speed. 0 disables.
    pub lateral_gain: f64,
    /// Largest such steering correction (rad, default 0.15).
    pub max_lateral_correction: f64,
    /// Rolling speed below which no lateral correction is made (m/s, default 0.03); the correction
    /// fades in up to twice this speed.
    pub lateral_min_speed: f64,
    /// Bound on the magnitude of every base velocity coordinate (m/s and rad/s, default 5); keeps a
    /// degenerate task set from commanding an absurd base motion.
    pub max_base_velocity: f64,
}

impl Default for WholeBodyIkSettings {
    fn default() -> Self {
        Self {
            com_weight: 1.0,
            foot_weight: 1.0,
            pelvis_weight: 1.0,
            posture_weight: 0.1,
            leg_posture_weight: 0.05,
            joint_velocity_weight: 0.1,
            leg_joint_velocity_weight: 0.01,
            steering_weight: 1.0,
            upright_weight: 1.0,
            wheel_spin_weight: 0.01,
            regularisation: 1e-6,
            com_gain: 40.0,
            foot_gain: 40.0,
            pelvis_gain: 20.0,
            posture_gain: 5.0,
            steering_gain: 40.0,
            upright_gain: 10.0,
            joint_limit_margin: 0.01,
            velocity_limit_scale: 1.0,
            task_space_unit: 0.01,
            upper_body_velocity_limit: 1.0,
            max_base_velocity: 5.0,
            lateral_gain: 1.0,
            max_lateral_correction: 0.15,
            lateral_min_speed: 0.03,
        }
    }
}

/// A setting out of its range.
#[derive(Copy, Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("whole-body IK setting `{name}` {reason}")]
pub struct WholeBodyIkSettingsError {
    /// The field.
    pub name: &'static str,
    /// What is wrong.
    pub reason: &'static str,
}

impl WholeBodyIkSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// The first field that is NaN, negative, or (for the regularisation and velocity scale) not
    /// positive.
    pub fn validate(&self) -> Result<(), WholeBodyIkSettingsError> {
        let non_negative = [
            ("com_weight", self.com_weight),
            ("foot_weight", self.foot_weight),
            ("pelvis_weight", self.pelvis_weight),
            ("posture_weight", self.posture_weight),
            ("joint_velocity_weight", self.joint_velocity_weight),
            ("leg_joint_velocity_weight", self.leg_joint_velocity_weight),
            ("leg_posture_weight", self.leg_posture_weight),
            ("steering_weight", self.steering_weight),
            ("upright_weight", self.upright_weight),
            ("wheel_spin_weight", self.wheel_spin_weight),
            ("com_gain", self.com_gain),
            ("foot_gain", self.foot_gain),
            ("pelvis_gain", self.pelvis_gain),
            ("posture_gain", self.posture_gain),
            ("steering_gain", self.steering_gain),
            ("upright_gain", self.upright_gain),
            ("joint_limit_margin", self.joint_limit_margin),
            ("lateral_gain", self.lateral_gain),
            ("max_lateral_correction", self.max_lateral_correction),
        ];
        if let Some((name, _)) = first_not_non_negative(&non_negative) {
            return Err(WholeBodyIkSettingsError {
                name,
                reason: "must be a finite non-negative number",
            });
        }
        let positive = [
            ("regularisation", self.regularisation),
            ("velocity_limit_scale", self.velocity_limit_scale),
            ("max_base_velocity", self.max_base_velocity),
            ("task_space_unit", self.task_space_unit),
            ("upper_body_velocity_limit", self.upper_body_velocity_limit),
            ("lateral_min_speed", self.lateral_min_speed),
        ];
        if let Some((name, _)) = first_not_positive(&positive) {
            return Err(WholeBodyIkSettingsError {
                name,
                reason: "must be a finite positive number",
            });
        }
        Ok(())
    }
}
