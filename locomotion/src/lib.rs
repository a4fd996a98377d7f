//! # hylo-locomotion
//!
//! The hybrid locomotion framework of Sun, You et al. (RA-L 2020): hybrid foot placement planning
//! (paper Sec. II-A), CoM trajectory optimisation (Sec. II-B) and whole-body control (Sec. III), tied
//! together by the allocation-free control tick.
#![warn(missing_docs)]

mod checks;
pub mod com_mpc;

pub mod estimator;

pub mod footstep;

pub mod controller;
pub mod description;
pub mod onboard;
pub mod perception;
pub mod wbik;
