//! What the user asks of the controller each tick, and what the controller is given about the
//! robot's state.

use crate::footstep::{Stance, Twist};

/// The controller's modes: the motion modes of paper Sec. II-A plus `Home` and `Stop`.
///
/// Bounding (paper Fig. 3 c, Sec. IV-D) is not a mode: it is the crossing pattern the planner picks
/// in `HybridCrossing` when an obstacle blocks both sides.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub enum ControlMode {
    /// Brake at the planner's braking limit (swings that have started land), then hold the
    /// posture and the current support shape.
    #[default]
    Stop,
    /// Bring the robot from any posture to the nominal stance: brake, roll the feet back to the
    /// nominal configuration $\mathbf L_i$, level the pelvis, and return the upper body to its
    /// reference posture.
    Home,
    /// Omnidirectional driving (paper Eq. 4); stops before obstacles.
    Drive,
    /// Periodic walking (paper Eqs. 5-6).
    Walk,
    /// Moonwalk (paper Eq. 9).
    Moonwalk,
    /// Hybrid obstacle crossing (paper Eqs. 7-8), bounding included.
    HybridCrossing,
}

/// One tick's command.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct ControlCommand {
    /// The requested mode.
    pub mode: ControlMode,
    /// Requested base velocity in the heading frame: forward `vx`, leftward `vy` (m/s), yaw rate
    /// `omega` (rad/s). Limited by the controller's speed and acceleration limits; a command beyond
    /// them is clamped and the report says so.
    pub velocity: Twist,
    /// Requested support shape while driving (paper Eq. 4's $\dot{\mathbf l}_i$); nominal by default.
    pub stance: Stance,
}

impl ControlCommand {
    /// A command in `mode` at `(vx, vy, ω)` with the nominal stance.
    pub fn new(mode: ControlMode, vx: f64, vy: f64, omega: f64) -> Self {
        Self {
            mode,
            velocity: Twist::new(vx, vy, omega),
            stance: Stance::NOMINAL,
        }
    }

    /// Stop.
    pub fn stop() -> Self {
        Self::default()
    }

    /// Home.
    pub fn home() -> Self {
        Self::new(ControlMode::Home, 0.0, 0.0, 0.0)
    }
}

/// The robot's state as the controller receives it: from the state estimator (base) and the
/// joint encoders (joints), in the hylo-robot conventions.
#[derive(Copy, Clone, Debug)]
pub struct MeasuredState<'a> {
    /// When the state was measured (s, the controller's clock).
    pub time: f64,
    /// Configuration, length nq: base position, base quaternion (x, y, z, w), joint positions.
    pub q: &'a [f64],
    /// Generalised velocity, length nv: world-frame base linear and angular velocity, joint rates.
    pub v: &'a [f64],
}

/// The controller's output to the robot: one position per joint and one velocity per wheel, with
/// the joints' velocity and torque feed-forwards (a joint-impedance drive's
/// $\tau = k_p (q_{ref} - q) + k_d (\dot q_{ref} - \dot q) + \tau_{ff}$).
#[derive(Clone, Debug, PartialEq)]
pub struct JointCommand {
    /// Joint position commands (rad or m), one per actuated joint in the model's joint order. For a
    /// wheel this is its integrated angle (informational; wheels take `wheel_velocity`).
    pub position: Vec<f64>,
    /// Joint velocity feed-forward (rad/s), one per actuated joint, joint order.
    pub velocity: Vec<f64>,
    /// Joint torque feed-forward (N m), one per actuated joint, joint order: the planned static
    /// load ([`ControllerSettings::load_feed_forward`](super::ControllerSettings)); zero for the
    /// wheels.
    pub effort: Vec<f64>,
    /// Wheel spin velocity commands (rad/s), one per leg in the description's leg order.
    pub wheel_velocity: Vec<f64>,
    /// Whether this is the safe command (hold the last safe posture, wheels braking) because a
    /// stage failed; the report says which.
    pub safe: bool,
}

impl JointCommand {
    /// A command for `dof` joints and `n_legs` wheels, all zero.
    pub fn new(dof: usize, n_legs: usize) -> Self {
        Self {
            position: vec![0.0; dof],
            velocity: vec![0.0; dof],
            effort: vec![0.0; dof],
            wheel_velocity: vec![0.0; n_legs],
            safe: true,
        }
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && self.velocity.iter().all(|v| v.is_finite())
            && self.effort.iter().all(|v| v.is_finite())
            && self.wheel_velocity.iter().all(|v| v.is_finite())
    }
}
