//! How a solve turned out ([`SolveStatus`]) and how the API was misused (the error enums).
use thiserror::Error;

/// Outcome of [`QpSolver::solve`](crate::QpSolver::solve).
///
/// A status is not an error: every status comes with a solution that holds finite numbers
/// (never NaN). Only [`is_usable`](Self::is_usable) statuses carry a solution worth applying.
#[must_use]
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum SolveStatus {
    /// `solve` has not run since set-up or since the last `update_*` call.
    #[default]
    Unsolved,
    /// The returned $x$ and multipliers meet [`QpSettings::eps`](crate::QpSettings::eps): the
    /// primal residual, the dual residual and the duality gap, each checked on the returned
    /// numbers before `solve` returns, whichever method produced them.
    Solved,
    /// A solution was found, but a residual is above [`QpSettings::eps`](crate::QpSettings::eps)
    /// (each still within [`QpSettings::inaccurate_tol`](crate::QpSettings::inaccurate_tol)
    /// $\cdot (1 + \text{scale})$).
    SolvedInaccurate,
    /// The constraints cannot all hold: a Farkas certificate was found and checked (no point
    /// can meet the primal tolerance; see the `certificate` module).
    PrimalInfeasible,
    /// The objective is unbounded below on the feasible set (only possible when $H$ is
    /// singular): a ray with $Hd \approx 0$, $g^\top d < 0$ that every constraint allows was
    /// found and checked.
    DualInfeasible,
    /// The iteration cap was reached (active set, and ADMM if it ran as the fall-back).
    MaxIterations,
    /// [`QpSettings::time_limit`](crate::QpSettings::time_limit) ran out.
    TimeLimit,
    /// The active-set method kept stepping without progress (degenerate cycling) and no
    /// fall-back recovered.
    Cycling,
    /// A factorisation broke down or produced non-finite numbers and no fall-back recovered.
    NumericalError,
}

impl SolveStatus {
    /// `true` for [`Solved`](Self::Solved) and [`SolvedInaccurate`](Self::SolvedInaccurate): the
    /// solution may be applied.
    pub fn is_usable(self) -> bool {
        matches!(self, SolveStatus::Solved | SolveStatus::SolvedInaccurate)
    }

    /// `true` for [`PrimalInfeasible`](Self::PrimalInfeasible) and
    /// [`DualInfeasible`](Self::DualInfeasible) (Clarabel `SolverStatus::is_infeasible`).
    pub fn is_infeasible(self) -> bool {
        matches!(
            self,
            SolveStatus::PrimalInfeasible | SolveStatus::DualInfeasible
        )
    }

    /// `true` when the solver gave up (iteration cap, time limit, cycling, numerical trouble):
    /// the problem itself may be fine.
    pub fn is_failure(self) -> bool {
        matches!(
            self,
            SolveStatus::MaxIterations
                | SolveStatus::TimeLimit
                | SolveStatus::Cycling
                | SolveStatus::NumericalError
        )
    }
}

/// Invalid problem data, refused by set-up and by the `update_*` calls (which then leave the
/// solver exactly as it was).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Error)]
pub enum UpdateError {
    /// A slice has the wrong length for the dimensions fixed at set-up.
    #[error("`{name}` has length {found}, expected {expected}")]
    DimensionMismatch {
        /// Name of the argument (`"h"`, `"a_eq"`, `"lo"`, ...).
        name: &'static str,
        /// Length required by the dimensions.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// An entry that must be finite is NaN or infinite (matrices, `g`, `b_eq`), or a bound is
    /// NaN.
    #[error("`{name}[{index}]` is not finite")]
    NotFinite {
        /// Name of the argument.
        name: &'static str,
        /// Index into the slice as given (column-major for matrices).
        index: usize,
    },
    /// A lower bound is above its upper bound, or a lower bound is $+\infty$ or an upper bound
    /// $-\infty$.
    #[error("`{name}` bounds are inconsistent at index {index} (lower > upper, or an infinite bound on the wrong side)")]
    InvalidBounds {
        /// `"lo/hi"` or `"lb/ub"`.
        name: &'static str,
        /// Row (or variable) index.
        index: usize,
    },
    /// $H$ is not symmetric within [`QpSettings::symmetry_tol`](crate::QpSettings::symmetry_tol).
    #[error("`h` is not symmetric at ({row}, {col})")]
    NotSymmetric {
        /// Row of the offending entry.
        row: usize,
        /// Column of the offending entry.
        col: usize,
    },
    /// $H$ is not positive semidefinite within [`QpSettings::psd_tol`](crate::QpSettings::psd_tol):
    /// the Cholesky factorisation of $H + \varepsilon I$ failed at `pivot`.
    #[error("`h` is not positive semidefinite (factorisation failed at pivot {pivot})")]
    NotPositiveSemidefinite {
        /// Column where the factorisation failed.
        pivot: usize,
    },
}

/// Invalid settings, refused by set-up and by
/// [`QpSolver::update_settings`](crate::QpSolver::update_settings).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Error)]
pub enum SettingsError {
    /// A numeric setting is out of its documented range (or NaN).
    #[error("setting `{name}` is out of range")]
    OutOfRange {
        /// Field name, e.g. `"primal_tol"` or `"admm.rho"`.
        name: &'static str,
    },
}

/// Set-up failed: bad settings or bad data.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Error)]
pub enum SetupError {
    /// The settings do not validate.
    #[error("invalid settings: {0}")]
    Settings(#[from] SettingsError),
    /// The problem data are refused (dimensions, NaN, bounds, symmetry, definiteness).
    #[error("invalid problem data: {0}")]
    Data(#[from] UpdateError),
}
