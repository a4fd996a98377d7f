//! The solution borrowed from the solver ([`Solution`]) and the per-constraint state.
use crate::status::SolveStatus;

/// State of one constraint (row of $A_{eq}$, row of $C$, or simple bound) in the final active
/// set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ConstraintState {
    /// Not active (multiplier zero).
    #[default]
    Inactive,
    /// Active at its lower bound ($y_i \le 0$).
    AtLower,
    /// Active at its upper bound ($y_i \ge 0$).
    AtUpper,
    /// An equality (row of $A_{eq}$, `lo == hi`, or `lb == ub`) in the working set; $y_i$ of
    /// either sign.
    Equality,
    /// An equality that is linearly dependent on the other active ones and consistent with
    /// them (for instance an all-zero row with zero right-hand side); multiplier zero.
    Redundant,
}

impl ConstraintState {
    /// `true` for every state but [`Inactive`](Self::Inactive) and
    /// [`Redundant`](Self::Redundant).
    pub fn is_active(self) -> bool {
        matches!(
            self,
            ConstraintState::AtLower | ConstraintState::AtUpper | ConstraintState::Equality
        )
    }
}

/// The last solve's result, borrowed from the solver.
///
/// Sign convention (OSQP's): the multipliers satisfy
/// $$H x + g + A_{eq}^\top y_{eq} + C^\top y_{ineq} + y_{bounds} = 0,$$
/// with $y_i \ge 0$ when the upper bound of row $i$ is active, $y_i \le 0$ when the lower bound
/// is, and $y_i = 0$ when neither is. Every number is finite whatever the status; when the
/// status is not [usable](SolveStatus::is_usable), `x` is the best point the solver has (the
/// warm start, the last iterate, or the origin clipped to the bounds).
#[derive(Clone, Copy, Debug)]
pub struct Solution<'a> {
    /// How the solve turned out.
    pub status: SolveStatus,
    /// Primal solution $x$ (length $n$).
    pub x: &'a [f64],
    /// Multipliers of the equality rows (length $m_{eq}$).
    pub y_eq: &'a [f64],
    /// Multipliers of the inequality rows (length $m$).
    pub y_ineq: &'a [f64],
    /// Multipliers of the simple bounds (length $n$).
    pub y_bounds: &'a [f64],
    /// State of each equality row (length $m_{eq}$).
    pub eq_state: &'a [ConstraintState],
    /// State of each inequality row (length $m$).
    pub ineq_state: &'a [ConstraintState],
    /// State of each simple bound (length $n$).
    pub bound_state: &'a [ConstraintState],
    /// Active-set iterations plus ADMM iterations of the solve.
    pub iterations: usize,
    /// Objective $\frac12 x^\top H x + g^\top x$.
    pub objective: f64,
}
