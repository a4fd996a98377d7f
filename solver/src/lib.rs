//! # hylo-solver
//!
//! Dense convex quadratic programming for the controller's two QPs per tick (paper Eqs. 13 and 14).
#![warn(missing_docs)]
