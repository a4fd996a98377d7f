//! # hylo-sim
//!
//! MuJoCo physics simulation of wheeled-legged robots for hylo (issue 7): the robot's URDF in a
//! scene of flat ground and box obstacles, driven like the real robot (position servos with
//! velocity feed-forward on every joint, velocity servos on the wheels), observed like the real
//! robot (IMU and joint encoders, with optional seeded noise), and scored from MuJoCo's ground
//! truth (base pose and velocity in hylo's conventions, contacts with named geoms, wheel slip).
//!
//! See [`Sim`] for an example.
//!
//! The MuJoCo library itself is fetched by the build script (see the README's "MuJoCo" section).
//! Without the default `mujoco` feature the crate is empty.
#![warn(missing_docs)]

#[cfg(feature = "mujoco")]
mod closed_loop;
#[cfg(feature = "mujoco")]
mod error;
#[cfg(feature = "mujoco")]
mod geometry;
#[cfg(feature = "mujoco")]
mod mismatch;
#[cfg(feature = "mujoco")]
mod model;
#[cfg(feature = "mujoco")]
mod noise;
#[cfg(feature = "mujoco")]
mod observation;
#[cfg(feature = "mujoco")]
mod primitives;
#[cfg(feature = "mujoco")]
mod scene;
#[cfg(feature = "mujoco")]
mod settings;
#[cfg(feature = "mujoco")]
mod sim;
#[cfg(feature = "mujoco")]
mod timing;

#[cfg(feature = "mujoco")]
pub use closed_loop::{
    ClosedLoop, ClosedLoopError, ClosedLoopSettings, PerceptionSettings, StateSource, MAX_PUSHES,
};
#[cfg(feature = "mujoco")]
pub use error::{InputError, SettingsError, SimError};
#[cfg(feature = "mujoco")]
pub use geometry::{GeomShape, RobotGeom, RobotPoser};
#[cfg(feature = "mujoco")]
pub use observation::{
    Contact, ContactPartner, GroundTruth, ImuReading, ObstacleFace, SensorReading, WheelContact,
};
#[cfg(feature = "mujoco")]
pub use scene::{BoxObstacle, Scene};
#[cfg(feature = "mujoco")]
pub use settings::{
    Integrator, JointServo, JointServoOverride, ModelMismatch, SensorNoise, SimSettings,
    WheelCollision, WheelServo,
};
#[cfg(feature = "mujoco")]
pub use sim::{CommandStatus, Sim};
#[cfg(feature = "mujoco")]
pub use timing::CommandTiming;

/// The MuJoCo bindings, for what this API does not cover.
#[cfg(feature = "mujoco")]
pub use mujoco_rs;
