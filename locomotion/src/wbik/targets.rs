//! What the whole-body IK tracks at one tick: the planner's foot references and the MPC's CoM
//! reference, with the pelvis orientation.

use nalgebra::{UnitQuaternion, Vector3};

/// Reference of one wheel (paper Sec. II-A output, turned into hub terms by the controller).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct FootTarget {
    /// Reference position of the wheel hub centre, world frame, m (contact point + r·n).
    pub position: Vector3<f64>,
    /// Reference velocity of the hub centre, world frame, m/s.
    pub velocity: Vector3<f64>,
    /// Whether the wheel supports ($c_i = 1$): the rolling constraint applies.
    pub support: bool,
    /// Steering angle: the world-frame yaw of the wheel's rolling direction (rad).
    pub heading: f64,
    /// Rate of the steering angle (rad/s).
    pub heading_rate: f64,
    /// Signed planned rolling speed along the heading (m/s); a swinging wheel is spun up to it
    /// before touch-down.
    pub rolling_speed: f64,
    /// Unit normal of the ground under the wheel (world frame).
    pub ground_normal: Vector3<f64>,
}

impl Default for FootTarget {
    fn default() -> Self {
        Self {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            support: true,
            heading: 0.0,
            heading_rate: 0.0,
            rolling_speed: 0.0,
            ground_normal: Vector3::z(),
        }
    }
}

impl FootTarget {
    /// Whether every number is finite and the normal is a unit vector.
    pub fn is_valid(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && self.velocity.iter().all(|v| v.is_finite())
            && self.heading.is_finite()
            && self.heading_rate.is_finite()
            && self.rolling_speed.is_finite()
            && (self.ground_normal.norm() - 1.0).abs() < 1e-6
    }
}

/// Everything the IK tracks at one tick (paper Table I).
#[derive(Clone, Debug, PartialEq)]
pub struct IkTargets {
    /// CoM reference position, world frame, m (from the CoM MPC).
    pub com_position: Vector3<f64>,
    /// CoM reference velocity, world frame, m/s.
    pub com_velocity: Vector3<f64>,
    /// Pelvis reference orientation, `world_from_pelvis`.
    pub pelvis_orientation: UnitQuaternion<f64>,
    /// Pelvis reference angular velocity, world frame, rad/s.
    pub pelvis_angular_velocity: Vector3<f64>,
    /// One target per leg, in the description's leg order.
    pub feet: Vec<FootTarget>,
}

impl IkTargets {
    /// Targets for `n_legs` legs, all at rest at the origin.
    ///
    /// # Allocation
    /// Allocates the foot array, once.
    pub fn new(n_legs: usize) -> Self {
        Self {
            com_position: Vector3::zeros(),
            com_velocity: Vector3::zeros(),
            pelvis_orientation: UnitQuaternion::identity(),
            pelvis_angular_velocity: Vector3::zeros(),
            feet: vec![FootTarget::default(); n_legs],
        }
    }

    /// Whether every number is finite.
    pub fn is_valid(&self) -> bool {
        self.com_position.iter().all(|v| v.is_finite())
            && self.com_velocity.iter().all(|v| v.is_finite())
            && self.pelvis_orientation.coords.iter().all(|v| v.is_finite())
            && self.pelvis_angular_velocity.iter().all(|v| v.is_finite())
            && self.feet.iter().all(FootTarget::is_valid)
    }
}
