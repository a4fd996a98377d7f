//! # hylo-sim
//!
//! MuJoCo physics simulation of wheeled-legged robots for hylo.
#![warn(missing_docs)]

#[cfg(feature = "mujoco")]
pub use mujoco_rs;
