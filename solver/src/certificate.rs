//! Checks of the infeasibility certificates before a status says "infeasible".
//!
//! * Primal infeasibility (Farkas): multipliers $y$ of every constraint (equality rows, rows of
//!   $C$, simple bounds; each sign attached to a finite side, $y_i > 0$ to $u_i$, $y_i < 0$ to
//!   $l_i$) with $A^\top y = 0$ and $\sigma = \sum_i b_i(y_i)\,y_i < 0$. For any $x$,
//!   $\sum_i y_i (a_i^\top x - b_i(y_i)) = (A^\top y)^\top x - \sigma$, each term at most
//!   $|y_i|$ times the violation of row $i$: with $A^\top y = 0$ every $x$ violates some
//!   constraint by at least $|\sigma| / \|y\|_1$. The certificate is accepted when
//!   $\|A^\top y\|_\infty \le \epsilon \|y\|_\infty \max(1, \max|A_{ij}|)$ ($\epsilon = 10^{-9}$
//!   for the active set, ADMM's `eps_prim_inf` for ADMM) and that lower bound
//!   exceeds the primal acceptance tolerance ([`Tolerances`](crate::Tolerances)): then no point
//!   can be reported solved.
//! * Dual infeasibility (an unbounded ray): [`crate::active_set::is_unbounded_ray`].
use crate::linalg::vecops::{axpy, norm_inf};
use crate::linalg::Arch;
use crate::problem::ProblemData;
use crate::settings::QpSettings;

/// Whether `y` (length $m_{eq} + m + n$, by constraint index) certifies that no point meets
/// the primal tolerance, with $\|A^\top y\|_\infty \le$ `aty_rel` $\|y\|_\infty
/// \max(1, \max|A_{ij}|)$ (`1e-9` for the active set's exact direction, ADMM's
/// `eps_prim_inf` for its iterate difference). `aty` is scratch of length $n$.
#[inline(always)]
pub(crate) fn is_farkas_certificate<A: Arch>(
    arch: A,
    d: &ProblemData,
    s: &QpSettings,
    y: &[f64],
    aty: &mut [f64],
    aty_rel: f64,
) -> bool {
    let n = d.n;
    let (m_eq, m) = (d.m_eq, d.m);
    let y_inf = norm_inf(y);
    if !(y_inf > 0.0 && y_inf.is_finite()) {
        return false;
    }
    let mut sigma = 0.0f64;
    let mut y_one = 0.0f64;
    let mut a_max = 1.0f64;
    for (i, &v) in y.iter().enumerate() {
        y_one += v.abs();
        if v == 0.0 {
            continue;
        }
        let b = if v > 0.0 { d.hi_all[i] } else { d.lo_all[i] };
        if !b.is_finite() {
            return false;
        }
        sigma += b * v;
    }
    // Aᵀy
    aty.copy_from_slice(&y[m_eq + m..]);
    for i in 0..m_eq {
        if y[i] != 0.0 {
            let row = &d.a_eq[i * n..(i + 1) * n];
            a_max = a_max.max(norm_inf(row));
            axpy(arch, y[i], row, aty);
        }
    }
    for i in 0..m {
        if y[m_eq + i] != 0.0 {
            let row = &d.c[i * n..(i + 1) * n];
            a_max = a_max.max(norm_inf(row));
            axpy(arch, y[m_eq + i], row, aty);
        }
    }
    if !(norm_inf(aty) <= aty_rel * y_inf * a_max) {
        return false;
    }
    let tol = s.eps.primal_abs + s.eps.primal_rel * d.rhs_scale();
    -sigma / y_one > tol
}
