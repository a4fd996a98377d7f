//! # hylo-dynamics
//!
//! The reduced models of the CoM trajectory optimisation (paper Sec. II-B): the cart-table model with
//! a predefined, terrain-decided CoM height (paper Eqs. 10-12), its ZMP, support polygons, and the
//! terrain the feet stand on.
#![warn(missing_docs)]

pub mod contact_plan;

pub use contact_plan::ContactPlan;
