//! # hylo
//!
//! Hybrid locomotion for wheeled-legged robots: the command-line front end and the umbrella over the
//! core crates. The core ([`solver`], [`robot`], [`dynamics`], [`locomotion`]) builds on its own for
//! embedded targets; the front ends here (CLI, plots, and later the simulation) sit on top of it.
#![warn(missing_docs)]

pub use hylo_dynamics as dynamics;
pub use hylo_locomotion as locomotion;
pub use hylo_robot as robot;
pub use hylo_solver as solver;

#[cfg(feature = "sim")]
pub mod campaign;
pub mod cli;
#[cfg(feature = "sim")]
pub mod disturbance_set;
pub mod open_loop;
#[cfg(feature = "plots")]
pub mod plot;
#[cfg(feature = "rerun")]
pub mod replay;
pub mod robots;
#[cfg(feature = "sim")]
pub mod run;
pub mod scenario;
pub mod soak;
