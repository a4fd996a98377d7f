//! # hylo-robot-codegen
//!
//! Straight-line Rust kinematics generated from a kinematic tree.
#![warn(missing_docs)]
