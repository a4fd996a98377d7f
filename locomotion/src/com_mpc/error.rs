//! Misuse of the CoM MPC: bad input is refused before anything in the workspace changes.

use super::settings::SettingsError;
use hylo_solver::SetupError;

/// Input the MPC refuses; the workspace is left as it was (its trajectory is the previous tick's).
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum ComMpcError {
    /// The tick's time is NaN or infinite.
    #[error("the tick's time is not finite")]
    NonFiniteTime,
    /// The tick's time is earlier than the previous tick's; call `reset()` to restart the clock.
    #[error("time went backwards: {now} s after {previous} s")]
    TimeWentBackwards {
        /// Time of the previous tick (s).
        previous: f64,
        /// Time of this tick (s).
        now: f64,
    },
    /// The measured CoM state holds a NaN or an infinity.
    #[error("the CoM state is not finite")]
    NonFiniteState,
    /// The contact plan holds a NaN or an infinity.
    #[error("the contact plan is not finite")]
    NonFinitePlan,
    /// The contact plan is not sized for this model (see `ComMpcModel::contact_plan_template`).
    #[error("contact plan has {legs} legs x {knots} knots at dt = {dt} s; the MPC needs {expected_legs} x {expected_knots} at {expected_dt} s")]
    PlanShape {
        /// Legs in the plan.
        legs: usize,
        /// Knots in the plan.
        knots: usize,
        /// Knot interval of the plan (s).
        dt: f64,
        /// Legs of the model.
        expected_legs: usize,
        /// Knots of the model ($N + 1$).
        expected_knots: usize,
        /// Knot interval of the model (s).
        expected_dt: f64,
    },
    /// No leg supports at any knot of the horizon: there is no ZMP to plan.
    #[error("no leg supports anywhere in the horizon")]
    NoSupport,
}

/// Why a CoM MPC could not be set up.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum ComMpcSetupError {
    /// The settings do not validate.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// The QP solver refused the problem's shape.
    #[error("QP solver set-up failed: {0}")]
    Solver(#[from] SetupError),
}
