//! # hylo-dynamics
//!
//! The reduced models of the CoM trajectory optimisation (paper Sec. II-B): the cart-table model with
//! a predefined, terrain-decided CoM height (paper Eqs. 10-12), its ZMP, support polygons, and the
//! terrain the feet stand on.
//!
//! Each horizontal CoM axis is a triple integrator $\mathbf X = (C, \dot C, \ddot C)$ driven by its
//! jerk (paper Eq. 12, [`jerk_model`]); stacked over a horizon it gives the condensed prediction
//! matrices of [`prediction`]. With the height profile fixed beforehand, the ZMP
//! $Z = C - K \ddot C$, $K = C_z / (\ddot C_z + g)$ (paper Eq. 11, [`zmp`]) is linear in the jerks,
//! and must lie in the support polygon $\operatorname{conv}\{\mathbf r_i\}$ of the supporting
//! contacts ([`support_polygon`]).
//!
//! The planner hands its contacts over the horizon to the MPC as a [`ContactPlan`].
#![warn(missing_docs)]

pub mod contact_plan;
pub mod jerk_model;
pub mod prediction;
pub mod support_polygon;
pub mod terrain;
pub mod zmp;

pub use contact_plan::ContactPlan;
pub use jerk_model::{AxisState, JerkModel};
pub use prediction::Prediction;
pub use support_polygon::{
    HalfPlane, SupportKind, SupportPolygon, SupportUpdate, ZmpConstraintError, ZmpRow,
};
pub use terrain::{Obstacle, Prism, Terrain, TerrainError, WheelCylinder};
pub use zmp::{CartTable, CartTableK, STANDARD_GRAVITY};

/// Misuse of the dynamics models: a parameter out of its domain.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// A knot interval that is not finite and positive.
    #[error("knot interval dt = {dt} s must be finite and positive")]
    InvalidInterval {
        /// The interval given (s).
        dt: f64,
    },
    /// A parameter that must be finite and positive.
    #[error("parameter `{name}` = {value} must be finite and positive")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
}
