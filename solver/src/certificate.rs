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
// The rows of A and the entries of y are indexed in lockstep, as the formulas are written.
#![allow(clippy::needless_range_loop)]
use crate::linalg::vecops::{axpy, norm_inf};
use crate::linalg::Arch;
use crate::problem::ProblemData;
use crate::settings::QpSettings;

/// Whether `y` (length $m_{eq} + m + n$, by constraint index) certifies that no point meets
/// the primal tolerance. `exact` (the active set's direction): the residual of $A^\top y$ on
/// bounded columns is absorbed by their bounds' multipliers ([`absorb_into_bounds`]) and
/// $\sigma$ must stay negative by more than its rounding and what is left of $A^\top y$
/// can move it; otherwise (ADMM's iterate difference) OSQP's relative test. Both need
/// $\|A^\top y\|_\infty \le$ `aty_rel` $\|y\|_\infty \max(1, \max|A_{ij}|)$ (`1e-9` for the active set's exact direction, ADMM's
/// `eps_prim_inf` for its iterate difference). `aty` is scratch of length $n$.
#[inline(always)]
pub(crate) fn is_farkas_certificate<A: Arch>(
    arch: A,
    d: &ProblemData,
    s: &QpSettings,
    y: &[f64],
    aty: &mut [f64],
    aty_rel: f64,
    exact: bool,
) -> bool {
    let n = d.n;
    let (m_eq, m) = (d.m_eq, d.m);
    let y_inf = norm_inf(y);
    if !(y_inf > 0.0 && y_inf.is_finite()) {
        return false;
    }
    let mut sigma = 0.0f64;
    let mut sigma_terms = 0.0f64;
    let mut y_one = 0.0f64;
    let mut a_max = 1.0f64;
    for (i, &v) in y.iter().enumerate() {
        y_one += v.abs();
        if v == 0.0 {
            continue;
        }
        let b = if v > 0.0 { d.hi_all[i] } else { d.lo_all[i] };
        if !b.is_finite() {
            // An iterate difference may carry noise of its own tolerance there (OSQP's
            // test); an exact direction may not.
            if !exact && v.abs() <= aty_rel * y_inf {
                continue;
            }
            return false;
        }
        sigma += b * v;
        sigma_terms += (b * v).abs();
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
    let tol = s.eps.primal_abs + s.eps.primal_rel * d.rhs_scale();
    if !exact {
        // An iterate difference (ADMM's): OSQP's relative test.
        return norm_inf(aty) <= aty_rel * y_inf * a_max && -sigma / y_one > tol;
    }
    let (sigma, y_one) = absorb_into_bounds(d, y, aty, sigma, y_one);
    if !(norm_inf(aty) <= aty_rel * y_inf * a_max) {
        return false;
    }
    // What is left of Aᵀy moves Σ yᵢ(aᵢᵀx − bᵢ) by at most ‖Aᵀy‖₁‖x‖∞ at points of the
    // size of the data, and σ itself is a sum of cancelling terms known to a few ulps.
    let x_size = d.rhs_scale();
    let margin = aty.iter().map(|v| v.abs()).sum::<f64>() * x_size + SIGMA_ROUNDING * sigma_terms;
    (-sigma - margin) / y_one > tol
}

/// Rounding uncertainty of $\sigma$ relative to the sum of its terms' sizes.
const SIGMA_ROUNDING: f64 = 32.0 * f64::EPSILON;

/// Moves the part of $A^\top y$ on a column with a finite bound into that bound's multiplier
/// ($y_{b,j} \leftarrow y_{b,j} - (A^\top y)_j$, attached to the side its new sign names), so
/// that $A^\top y$ is exactly zero there and $\sigma$, $\|y\|_1$ pay for it: a certificate
/// whose rows almost cancel only because the tolerance on $A^\top y$ is loose (badly scaled
/// columns) loses its $\sigma < 0$. Returns the new $\sigma$ and $\|y\|_1$; `aty` keeps only
/// the columns that could not be absorbed.
fn absorb_into_bounds(
    d: &ProblemData,
    y: &[f64],
    aty: &mut [f64],
    mut sigma: f64,
    mut y_one: f64,
) -> (f64, f64) {
    let base = d.m_eq + d.m;
    let side = |idx: usize, v: f64| {
        if v > 0.0 {
            d.hi_all[idx]
        } else {
            d.lo_all[idx]
        }
    };
    let term = |idx: usize, v: f64| if v == 0.0 { 0.0 } else { side(idx, v) * v };
    for (j, r) in aty.iter_mut().enumerate() {
        if *r == 0.0 {
            continue;
        }
        let idx = base + j;
        let (old, new) = (y[idx], y[idx] - *r);
        if new != 0.0 && !side(idx, new).is_finite() {
            continue;
        }
        sigma += term(idx, new) - term(idx, old);
        y_one += new.abs() - old.abs();
        *r = 0.0;
    }
    (sigma, y_one)
}
