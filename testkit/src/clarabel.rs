//! The independent reference solver: a [`QpProblem`] solved by clarabel, an interior-point
//! method that shares no code with hylo-solver's active-set and ADMM methods.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use hylo_solver::QpProblem;

pub use clarabel::solver::SolverStatus as ClarabelStatus;

/// How a reference solve turned out.
#[derive(Clone, Debug, PartialEq)]
pub enum Reference {
    /// Solved (clarabel's `Solved` or `AlmostSolved`): the minimiser and its objective.
    Solved {
        /// The minimiser.
        x: Vec<f64>,
        /// $\tfrac12 x^\top H x + g^\top x$ at `x`.
        objective: f64,
        /// Whether clarabel reached the full tolerances (`Solved`, not `AlmostSolved`).
        exact: bool,
    },
    /// Clarabel found the constraints infeasible.
    Infeasible,
    /// Any other outcome.
    Failed(SolverStatus),
}

impl Reference {
    /// The minimiser, if solved.
    pub fn x(&self) -> Option<&[f64]> {
        match self {
            Reference::Solved { x, .. } => Some(x),
            _ => None,
        }
    }
}

/// The reference's tolerances.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Absolute and relative duality gap and feasibility tolerance.
    pub gap_and_feasibility: f64,
    /// Tolerance on the κ/τ ratio (infeasibility detection).
    pub kt_ratio: f64,
    /// Iteration limit.
    pub max_iter: u32,
}

impl Default for Tolerances {
    /// Gap and feasibility 1e-10, κ/τ 1e-10, 500 iterations.
    fn default() -> Self {
        Self {
            gap_and_feasibility: 1e-10,
            kt_ratio: 1e-10,
            max_iter: 500,
        }
    }
}

/// Solves `p` with clarabel at the default [`Tolerances`].
pub fn solve(p: &QpProblem<'_>) -> Reference {
    solve_with(p, Tolerances::default())
}

/// Solves `p` with clarabel at tolerances `tol`.
///
/// Equalities (the rows of $A_{eq}$, rows of $C$ with $lo = hi$, variables with $lb = ub$) go to
/// clarabel's zero cone; every finite side of the other rows and bounds becomes a row of its
/// nonnegative cone, $a^\top x \le hi$ or $-a^\top x \le -lo$.
pub fn solve_with(p: &QpProblem<'_>, tol: Tolerances) -> Reference {
    let n = p.g.len();
    let (m_eq, m) = (p.b_eq.len(), p.lo.len());
    let mut eq_rows: Vec<(Vec<f64>, f64)> = vec![];
    let mut in_rows: Vec<(Vec<f64>, f64)> = vec![];
    let column_major_row = |a: &[f64], rows: usize, i: usize| -> Vec<f64> {
        (0..n).map(|j| a[j * rows + i]).collect()
    };
    for (i, &b) in p.b_eq.iter().enumerate() {
        eq_rows.push((column_major_row(p.a_eq, m_eq, i), b));
    }
    for (i, (&lo, &hi)) in p.lo.iter().zip(p.hi).enumerate() {
        let row = column_major_row(p.c, m, i);
        push_two_sided(&mut eq_rows, &mut in_rows, row, lo, hi);
    }
    // Simple bounds (none when lb and ub are empty).
    for (j, (&lb, &ub)) in p.lb.iter().zip(p.ub).enumerate() {
        let mut e = vec![0.0; n];
        e[j] = 1.0;
        push_two_sided(&mut eq_rows, &mut in_rows, e, lb, ub);
    }
    let (n_zero, n_nonneg) = (eq_rows.len(), in_rows.len());
    let rows: Vec<&(Vec<f64>, f64)> = eq_rows.iter().chain(in_rows.iter()).collect();
    // A, column by column (CSC).
    let mut colptr = vec![0usize];
    let (mut rowval, mut nzval) = (vec![], vec![]);
    for j in 0..n {
        for (i, r) in rows.iter().enumerate() {
            if r.0[j] != 0.0 {
                rowval.push(i);
                nzval.push(r.0[j]);
            }
        }
        colptr.push(rowval.len());
    }
    let a = CscMatrix::new(rows.len(), n, colptr, rowval, nzval);
    let b: Vec<f64> = rows.iter().map(|r| r.1).collect();
    // P: the upper triangle of H.
    let mut pcol = vec![0usize];
    let (mut prow, mut pval) = (vec![], vec![]);
    for j in 0..n {
        for i in 0..=j {
            let v = p.h[j * n + i];
            if v != 0.0 {
                prow.push(i);
                pval.push(v);
            }
        }
        pcol.push(prow.len());
    }
    let pm = CscMatrix::new(n, n, pcol, prow, pval);
    let mut cones: Vec<SupportedConeT<f64>> = vec![];
    if n_zero > 0 {
        cones.push(SupportedConeT::ZeroConeT(n_zero));
    }
    if n_nonneg > 0 {
        cones.push(SupportedConeT::NonnegativeConeT(n_nonneg));
    }
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: tol.gap_and_feasibility,
        tol_gap_rel: tol.gap_and_feasibility,
        tol_feas: tol.gap_and_feasibility,
        tol_ktratio: tol.kt_ratio,
        max_iter: tol.max_iter,
        ..DefaultSettings::default()
    };
    let mut solver = match DefaultSolver::new(&pm, p.g, &a, &b, &cones, settings) {
        Ok(s) => s,
        Err(_) => return Reference::Failed(SolverStatus::NumericalError),
    };
    solver.solve();
    match solver.solution.status {
        status @ (SolverStatus::Solved | SolverStatus::AlmostSolved) => {
            let x = solver.solution.x.clone();
            Reference::Solved {
                objective: crate::qp::objective(p, &x),
                x,
                exact: status == SolverStatus::Solved,
            }
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            Reference::Infeasible
        }
        other => Reference::Failed(other),
    }
}

/// Adds $lo \le a^\top x \le hi$: one equality if $lo = hi$, else a row per finite side.
fn push_two_sided(
    eq_rows: &mut Vec<(Vec<f64>, f64)>,
    in_rows: &mut Vec<(Vec<f64>, f64)>,
    a: Vec<f64>,
    lo: f64,
    hi: f64,
) {
    if lo == hi {
        eq_rows.push((a, hi));
        return;
    }
    if hi.is_finite() {
        in_rows.push((a.clone(), hi));
    }
    if lo.is_finite() {
        in_rows.push((a.iter().map(|v| -v).collect(), -lo));
    }
}
