//! # hylo-robot
//!
//! Robot models and their kinematics.
#![warn(missing_docs)]
