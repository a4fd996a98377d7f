//! What the simulator reports after a step: the robot's sensors, the ground truth, the contacts.

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

/// An IMU reading, in the IMU's own frame, as the robot's computer receives it.
#[derive(Clone, Debug, PartialEq)]
pub struct ImuReading {
    /// Orientation of the IMU in the world frame (`world_from_imu`), as the IMU's own attitude
    /// filter reports it (here: exact plus the configured noise).
    pub orientation: UnitQuaternion<f64>,
    /// Angular velocity of the IMU, IMU frame, rad/s (gyroscope).
    pub angular_velocity: Vector3<f64>,
    /// Specific force, IMU frame, m/s² (accelerometer): $R^T(\ddot p - g)$, about (0, 0, 9.80665) at
    /// rest; its mean over the physics steps since the previous reading (see
    /// [`Sim::sensors`](crate::Sim::sensors)).
    pub linear_acceleration: Vector3<f64>,
}

impl Default for ImuReading {
    fn default() -> Self {
        Self {
            orientation: UnitQuaternion::identity(),
            angular_velocity: Vector3::zeros(),
            linear_acceleration: Vector3::zeros(),
        }
    }
}

/// Everything the robot's computer would read: the IMU and the joint encoders (wheels included).
/// There is no base-position sensor.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SensorReading {
    /// Time of the state the reading was taken at, s.
    pub time: f64,
    /// The IMU.
    pub imu: ImuReading,
    /// Joint positions, rad, in the simulator's joint order (hylo-robot's). Wheel angles are
    /// continuous (not wrapped).
    pub joint_position: Vec<f64>,
    /// Joint velocities, rad/s, same order.
    pub joint_velocity: Vec<f64>,
}

/// The true state of the robot, for scoring only (the robot has no such sensor).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GroundTruth {
    /// Time of the state, s.
    pub time: f64,
    /// Configuration in hylo's convention: base position (3), base orientation as a unit quaternion
    /// (x, y, z, w), then one coordinate per joint in the joint order. Length `7 + dof`.
    pub q: Vec<f64>,
    /// Velocity in hylo's convention: base linear velocity (world frame, of the base origin) (3),
    /// base angular velocity (world frame) (3), joint rates. Length `6 + dof`.
    pub v: Vec<f64>,
    /// Base pose, `world_from_base`.
    pub base: Isometry3<f64>,
    /// Centre of mass of the whole robot, world frame, m.
    pub com: Vector3<f64>,
    /// Velocity of the centre of mass, world frame, m/s.
    pub com_velocity: Vector3<f64>,
    /// Wheel centres (on the spin axis), world frame, in wheel order, m.
    pub wheel_centers: Vec<Vector3<f64>>,
}

impl GroundTruth {
    /// Roll and pitch of the base, rad (from its z axis; independent of yaw).
    pub fn roll_pitch(&self) -> (f64, f64) {
        let (roll, pitch, _) = self.base.rotation.euler_angles();
        (roll, pitch)
    }
}

/// The other side of a contact with the robot.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ContactPartner {
    /// The ground plane.
    Floor,
    /// A scene obstacle, with the face the contact is on.
    Obstacle {
        /// Index into [`Scene::obstacles`](crate::Scene).
        index: usize,
        /// The face.
        face: ObstacleFace,
    },
    /// Another robot geom (only with `SimSettings::self_collision`).
    Robot {
        /// Its MuJoCo geom id.
        geom: usize,
    },
}

/// Which face of a box obstacle a contact is on, from the contact normal in the box frame: `Top`
/// when the normal is within 45° of the box's +z axis, `Bottom` within 45° of −z, else `Side`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ObstacleFace {
    /// The upper face.
    Top,
    /// A vertical face (or an edge between a side and the top, steeper than 45°).
    Side,
    /// The lower face.
    Bottom,
}

/// One contact between a robot geom and something else.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Contact {
    /// MuJoCo geom id of the robot geom ([`Sim::geom_name`](crate::Sim::geom_name)).
    pub geom: usize,
    /// Link of the robot geom ([`Sim::link_name`](crate::Sim::link_name)).
    pub link: usize,
    /// Wheel index when the robot geom is a wheel.
    pub wheel: Option<usize>,
    /// The other side.
    pub partner: ContactPartner,
    /// Contact point, world frame, m.
    pub position: Vector3<f64>,
    /// Unit contact normal, world frame, pointing from the partner into the robot geom.
    pub normal: Vector3<f64>,
    /// Penetration depth, m (≥ 0 when touching).
    pub depth: f64,
    /// Normal force, N.
    pub normal_force: f64,
}

/// Contact and slip state of one wheel.
///
/// A cylinder touches a plane or a box at up to two rim points; they are merged here: the point is
/// their normal-force-weighted mean (plain mean when all forces are 0), the normal likewise.
/// Slip is the velocity of the wheel's material point at that contact point (the ground being
/// static): along the rolling direction $\hat f = \hat a \times \hat n$ ($\hat a$ the spin axis) and
/// across it (along $\hat n \times \hat f$). Pure rolling gives zero for both.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct WheelContact {
    /// Whether the wheel touches anything.
    pub in_contact: bool,
    /// What it touches (the partner of its contact with the largest normal force).
    pub partner: Option<ContactPartner>,
    /// Number of merged contact points.
    pub points: usize,
    /// Merged contact point, world frame, m.
    pub position: Vector3<f64>,
    /// Merged unit normal, world frame.
    pub normal: Vector3<f64>,
    /// Total normal force, N.
    pub normal_force: f64,
    /// Contact-point speed along the rolling direction, m/s.
    pub slip_longitudinal: f64,
    /// Contact-point speed across the wheel, m/s.
    pub slip_lateral: f64,
    /// Rolling speed $\omega r$ (spin rate times radius), m/s.
    pub rolling_speed: f64,
}

impl Default for WheelContact {
    fn default() -> Self {
        Self {
            in_contact: false,
            partner: None,
            points: 0,
            position: Vector3::zeros(),
            normal: Vector3::z(),
            normal_force: 0.0,
            slip_longitudinal: 0.0,
            slip_lateral: 0.0,
            rolling_speed: 0.0,
        }
    }
}
