//! # hylo-solver
//!
//! Dense convex quadratic programming for the controller's two QPs per tick: the CoM MPC
//! (paper Eq. 13) and the whole-body IK (paper Eq. 14). It knows nothing about robots.
//!
//! ## Problem
//!
//! $$
//! \begin{aligned}
//! \min_{x \in \mathbb{R}^n} \quad & \tfrac12 x^\top H x + g^\top x \\\\
//! \text{s.t.} \quad & A_{eq} x = b_{eq} && (m_{eq} \text{ rows}) \\\\
//! & lo \le C x \le hi && (m \text{ rows, } \pm\infty \text{ allowed, } lo_i = hi_i \text{ an equality}) \\\\
//! & lb \le x \le ub && (\text{simple bounds, } \pm\infty \text{ allowed})
//! \end{aligned}
//! $$
//!
//! with $H \succeq 0$ (the strictly convex case is the main one; a semidefinite $H$ is handled
//! by proximal rounds on $H + \varepsilon I$), dense, $n \lesssim 150$, $m \lesssim 400$.
//!
//! ## Methods
//!
//! * **Dual active set** (default, [`QpMethod::ActiveSet`]): with $H + \varepsilon I = L L^\top$
//!   the QP becomes the least-distance problem $\min \frac12\|u\|^2$ s.t.
//!   $\tilde M u \le \tilde d$, $u = L^\top x + L^{-1} g$, whose dual is solved by adding
//!   violated and removing blocking constraints (DAQP's method). The working set's Gram matrix
//!   $\tilde M_W \tilde M_W^\top = L_W D_W L_W^\top$ is updated when a constraint enters or
//!   leaves, never refactorised per iteration. Simple bounds are rows $L^{-1} e_j$ that start
//!   at $j$; rows with both bounds infinite are never touched. Linearly dependent equalities
//!   (zero rows of unused slots included) are detected and skipped, dependent inequalities are
//!   handled by a step along the null direction (or prove infeasibility), and Bland's rule takes
//!   over after a run of degenerate steps.
//! * **Warm start** (on by default): the next solve starts from the previous active set and
//!   multipliers; if $H$ and the working rows did not change, from its $L_W D_W L_W^\top$ too, so
//!   a tick where only $g$ and the bounds move costs a few triangular solves and one scan of the
//!   constraints.
//! * **Proximal interior point** ([`QpMethod::InteriorPoint`], PIQP's method, dense) on a
//!   Ruiz-equilibrated copy: in [`QpSettings::reliable`] it gives a second opinion on every
//!   active-set answer that is not `Solved` (dependent equalities, degenerate vertices,
//!   semidefinite or badly scaled problems), and its answer is kept only if it is better.
//! * **Dense ADMM** ([`QpMethod::Admm`], OSQP's iteration) in the same workspace: the last
//!   fall-back when the active set hits its iteration cap, cycles or meets numerical trouble,
//!   polished by the active-set method from the active set its multipliers imply.
//!
//! Statuses are decided on the returned point against [`QpSettings::eps`] (absolute and
//! relative primal, dual and duality-gap tolerances, OSQP's convention), and infeasibility
//! only with a checked certificate; `docs/solver.md` gives the details and the figures on the
//! Maros–Meszaros set.
//!
//! ## Use
//!
//! [`QpSolver::setup`] validates and allocates (the only allocation), the `update_*` calls
//! replace data in place (and refuse bad data with an [`UpdateError`], leaving the solver
//! unchanged), [`QpSolver::solve`] returns a [`SolveStatus`] and [`QpSolver::solution`] borrows
//! $x$, the multipliers and the active set. All matrices are column-major `&[f64]`
//! (nalgebra's `DMatrix::as_slice()`).
//!
//! The kernels ([`linalg`]) are compiled for AVX2+FMA and selected at run time on x86-64; on
//! aarch64 they use NEON and FMA, which the baseline target has.
#![warn(missing_docs)]
// `!(a > b)` is deliberate throughout: it is also true when NaN is involved, which must take
// the failure branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod active_set;
mod admm;
mod certificate;
mod info;
mod ipm;
pub mod linalg;
mod problem;
mod residuals;
mod settings;
mod solution;
mod solver;
mod status;

pub use info::SolveInfo;
pub use problem::{QpDims, QpProblem};
pub use settings::{AdmmSettings, QpMethod, QpSettings, Tolerances};
pub use solution::{ConstraintState, Solution};
pub use solver::{QpSolver, WarmDuals};
pub use status::{SettingsError, SetupError, SolveStatus, UpdateError};
