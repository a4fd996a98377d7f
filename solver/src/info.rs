//! What a solve did ([`SolveInfo`]).
use crate::settings::QpMethod;
use crate::status::SolveStatus;

/// Statistics and residuals of the last [`QpSolver::solve`](crate::QpSolver::solve).
///
/// Residuals are absolute, with the sign convention of [`Solution`](crate::Solution):
/// `primal_residual` $= \max$ violation of any constraint, `dual_residual`
/// $= \|Hx + g + A_{eq}^\top y_{eq} + C^\top y_{ineq} + y_{bounds}\|_\infty$,
/// `complementarity` $= \max_i |y_i| \cdot \mathrm{dist}(a_i^\top x, \text{active bound})$.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolveInfo {
    /// Final status (same as [`Solution::status`](crate::Solution::status)).
    pub status: SolveStatus,
    /// The method whose solution is returned.
    pub method: QpMethod,
    /// Active-set iterations (constraints added or removed), over all proximal rounds and the
    /// polish.
    pub iterations: usize,
    /// ADMM iterations (0 unless ADMM ran).
    pub admm_iterations: usize,
    /// Interior-point iterations (0 unless it ran).
    pub ipm_iterations: usize,
    /// Proximal rounds (1 for a strictly convex $H$).
    pub prox_rounds: usize,
    /// Iterative-refinement steps applied to the active-set solution (0 when the first
    /// solution already met the tolerances).
    pub refinement_steps: usize,
    /// Status of the active-set attempt when the ADMM fall-back ran (else `Unsolved`).
    pub active_set_status: SolveStatus,
    /// The active set failed and a fall-back (interior point or ADMM) ran.
    pub fallback_used: bool,
    /// The fall-back's (or the first method's) solution was polished by the active-set method.
    pub polished: bool,
    /// The solve started from the previous (or a given) active set.
    pub warm_started: bool,
    /// The working-set factorisation of the previous solve was reused as it was ($H$ and the
    /// working rows unchanged).
    pub factorization_reused: bool,
    /// $H$ is handled with a proximal term (semidefinite or ill-conditioned $H$).
    pub proximal: bool,
    /// Number of constraints in the final active set (equalities included).
    pub active_constraints: usize,
    /// Objective $\frac12 x^\top H x + g^\top x$.
    pub objective: f64,
    /// Largest constraint violation.
    pub primal_residual: f64,
    /// Stationarity residual $\|Hx + g + A^\top y\|_\infty$.
    pub dual_residual: f64,
    /// Largest $|y_i|$ times the distance of its row to the bound it is attached to.
    pub complementarity: f64,
    /// Duality gap $|x^\top H x + g^\top x + \sum_i b_i y_i|$ (see
    /// [`Tolerances`](crate::Tolerances)).
    pub duality_gap: f64,
}
