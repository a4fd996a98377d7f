//! # hylo-robot-model
//!
//! URDF to kinematic tree.
#![warn(missing_docs)]
