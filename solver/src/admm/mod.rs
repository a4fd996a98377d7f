//! Dense ADMM for the same QP (OSQP's iteration: Stellato, Banjac, Goulart, Bemporad & Boyd
//! 2020, Alg. 1), the fall-back of the active-set method and a method of its own.
//!
//! The constraints are stacked as $l \le A x \le u$ with $A = [A_{eq}; C; I]$ (the identity
//! block is never formed). Each iteration solves
//! $(H + \sigma I + A^\top R A)\,\tilde x = \sigma x - g + A^\top (R z - y)$ with the dense
//! Cholesky factor of the KKT matrix, relaxes, projects $z$ on $[l, u]$ and updates $y$. Rows
//! with both bounds infinite get $\rho = 0$ and cost nothing; equality rows get $10^3 \rho$.
//! $\rho$ adapts to balance the residuals (refactorising). Termination, primal and dual
//! infeasibility follow OSQP §3.3–3.4.
#![allow(non_snake_case)]
// Numeric kernels index several arrays in lockstep; iterator chains would hide the formulas.
#![allow(clippy::needless_range_loop)]

use crate::linalg::cholesky::{cholesky_in_place, padded_ld};
use crate::linalg::triangular::{backward_solve, forward_solve, symv};
use crate::linalg::vecops::{axpy, dot, norm_inf};
use crate::linalg::Arch;
use crate::problem::{Kind, ProblemData};
use crate::settings::AdmmSettings;
use crate::status::SolveStatus;
use std::time::Instant;

const RHO_EQ_SCALE: f64 = 1e3;
const RHO_MIN: f64 = 1e-6;
const RHO_MAX: f64 = 1e6;

/// Workspace of the ADMM method, sized at set-up.
#[derive(Clone, Debug)]
pub(crate) struct AdmmWorkspace {
    n: usize,
    ld: usize,
    kkt: Vec<f64>,
    inv_diag: Vec<f64>,
    /// The KKT factor matches the data and the ρ vectors.
    pub kkt_valid: bool,
    rho: f64,
    rho_eq: Vec<f64>,
    rho_c: Vec<f64>,
    rho_b: Vec<f64>,
    pub x: Vec<f64>,
    xt: Vec<f64>,
    x_prev: Vec<f64>,
    rhs: Vec<f64>,
    pub z_eq: Vec<f64>,
    pub z_c: Vec<f64>,
    pub z_b: Vec<f64>,
    pub y_eq: Vec<f64>,
    pub y_c: Vec<f64>,
    pub y_b: Vec<f64>,
    y_prev_eq: Vec<f64>,
    y_prev_c: Vec<f64>,
    y_prev_b: Vec<f64>,
    ax_eq: Vec<f64>,
    ax_c: Vec<f64>,
    hx: Vec<f64>,
    aty: Vec<f64>,
    /// `x`, `y` hold a starting point (previous ADMM solve or a warm start).
    pub have_warm: bool,
}

/// What [`solve`] found.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AdmmReport {
    pub status: SolveStatus,
    pub iterations: usize,
}

#[inline]
fn rho_of(kind: Kind, rho: f64) -> f64 {
    match kind {
        Kind::Free => 0.0,
        Kind::Equality => RHO_EQ_SCALE * rho,
        _ => rho,
    }
}

impl AdmmWorkspace {
    pub(crate) fn new(n: usize, m_eq: usize, m: usize) -> Self {
        let ld = padded_ld(n);
        Self {
            n,
            ld,
            kkt: vec![0.0; ld * n],
            inv_diag: vec![0.0; n],
            kkt_valid: false,
            rho: 0.0,
            rho_eq: vec![0.0; m_eq],
            rho_c: vec![0.0; m],
            rho_b: vec![0.0; n],
            x: vec![0.0; n],
            xt: vec![0.0; n],
            x_prev: vec![0.0; n],
            rhs: vec![0.0; n],
            z_eq: vec![0.0; m_eq],
            z_c: vec![0.0; m],
            z_b: vec![0.0; n],
            y_eq: vec![0.0; m_eq],
            y_c: vec![0.0; m],
            y_b: vec![0.0; n],
            y_prev_eq: vec![0.0; m_eq],
            y_prev_c: vec![0.0; m],
            y_prev_b: vec![0.0; n],
            ax_eq: vec![0.0; m_eq],
            ax_c: vec![0.0; m],
            hx: vec![0.0; n],
            aty: vec![0.0; n],
            have_warm: false,
        }
    }

    /// Sets ρ for every row from its kind; returns whether any changed.
    fn assign_rho(&mut self, d: &ProblemData, rho: f64) -> bool {
        let mut changed = rho != self.rho;
        self.rho = rho;
        for i in 0..d.m_eq {
            let r = RHO_EQ_SCALE * rho;
            changed |= self.rho_eq[i] != r;
            self.rho_eq[i] = r;
        }
        for i in 0..d.m {
            let r = rho_of(d.ineq_kind[i], rho);
            changed |= self.rho_c[i] != r;
            self.rho_c[i] = r;
        }
        for j in 0..d.n {
            let r = rho_of(d.bound_kind[j], rho);
            changed |= self.rho_b[j] != r;
            self.rho_b[j] = r;
        }
        changed
    }

    /// $K = H + \sigma I + A_{eq}^\top R_{eq} A_{eq} + C^\top R_c C + R_b$ and its Cholesky factor.
    #[inline(always)]
    fn factor_kkt<A: Arch>(&mut self, arch: A, d: &ProblemData, sigma: f64) -> bool {
        let (n, ld) = (self.n, self.ld);
        for j in 0..n {
            let col = &mut self.kkt[j * ld..j * ld + n];
            col.copy_from_slice(&d.h[j * n..(j + 1) * n]);
            col[j] += sigma + self.rho_b[j];
        }
        // K[j.., j] += ρ_i a_ij a_i[j..] for every row with ρ_i > 0
        for (rows, rho) in [(&d.a_eq, &self.rho_eq), (&d.c, &self.rho_c)] {
            for (i, &r) in rho.iter().enumerate() {
                if r == 0.0 {
                    continue;
                }
                let row = &rows[i * n..(i + 1) * n];
                for j in 0..n {
                    let a = r * row[j];
                    if a != 0.0 {
                        axpy(arch, a, &row[j..], &mut self.kkt[j * ld + j..j * ld + n]);
                    }
                }
            }
        }
        self.kkt_valid = cholesky_in_place(arch, &mut self.kkt, n, &mut self.inv_diag, 0.0).is_ok();
        self.kkt_valid
    }

    /// After a `PrimalInfeasible` report: the multiplier step $\delta y$ that certifies it, by
    /// constraint index (equality rows, rows of $C$, bounds) into `out`.
    pub(crate) fn primal_certificate(&self, out: &mut [f64]) {
        let (me, m) = (self.y_prev_eq.len(), self.y_prev_c.len());
        out[..me].copy_from_slice(&self.y_prev_eq);
        out[me..me + m].copy_from_slice(&self.y_prev_c);
        out[me + m..].copy_from_slice(&self.y_prev_b);
    }

    /// After a `DualInfeasible` report: the step $\delta x$ that certifies it.
    pub(crate) fn dual_certificate(&self) -> &[f64] {
        &self.x_prev
    }

    /// Starts from `x` and the given multipliers (missing ones zero).
    pub(crate) fn set_warm(&mut self, x: &[f64], y_eq: &[f64], y_c: &[f64], y_b: &[f64]) {
        self.x.copy_from_slice(x);
        fill_or_zero(&mut self.y_eq, y_eq);
        fill_or_zero(&mut self.y_c, y_c);
        fill_or_zero(&mut self.y_b, y_b);
        self.have_warm = true;
    }
}

fn fill_or_zero(dst: &mut [f64], src: &[f64]) {
    if src.len() == dst.len() {
        dst.copy_from_slice(src);
    } else {
        dst.fill(0.0);
    }
}

#[inline]
fn clamp(v: f64, lo: f64, hi: f64) -> f64 {
    v.max(lo).min(hi)
}

/// $a_{eq} = A_{eq} x$, $a_c = C x$ (free rows of $C$ skipped).
#[inline(always)]
fn constraint_values<A: Arch>(
    arch: A,
    d: &ProblemData,
    x: &[f64],
    ax_eq: &mut [f64],
    ax_c: &mut [f64],
) {
    let n = d.n;
    for i in 0..d.m_eq {
        ax_eq[i] = dot(arch, &d.a_eq[i * n..(i + 1) * n], x);
    }
    for i in 0..d.m {
        ax_c[i] = if d.ineq_kind[i] == Kind::Free {
            0.0
        } else {
            dot(arch, &d.c[i * n..(i + 1) * n], x)
        };
    }
}

/// $out = A_{eq}^\top y_{eq} + C^\top y_c + y_b$.
#[inline(always)]
fn transpose_product<A: Arch>(
    arch: A,
    d: &ProblemData,
    y_eq: &[f64],
    y_c: &[f64],
    y_b: &[f64],
    out: &mut [f64],
) {
    let n = d.n;
    out.copy_from_slice(y_b);
    for (i, &y) in y_eq.iter().enumerate() {
        if y != 0.0 {
            axpy(arch, y, &d.a_eq[i * n..(i + 1) * n], out);
        }
    }
    for (i, &y) in y_c.iter().enumerate() {
        if y != 0.0 {
            axpy(arch, y, &d.c[i * n..(i + 1) * n], out);
        }
    }
}

/// OSQP's primal infeasibility certificate on $\delta y$: $\|A^\top \delta y\|_\infty \le
/// \epsilon \|\delta y\|_\infty$ and $u^\top \max(\delta y, 0) + l^\top \min(\delta y, 0) <
/// -\epsilon \|\delta y\|_\infty$.
#[inline(always)]
fn primal_infeasible<A: Arch>(arch: A, d: &ProblemData, w: &mut AdmmWorkspace, eps: f64) -> bool {
    for (dy, y) in w.y_prev_eq.iter_mut().zip(&w.y_eq) {
        *dy = y - *dy;
    }
    for (dy, y) in w.y_prev_c.iter_mut().zip(&w.y_c) {
        *dy = y - *dy;
    }
    for (dy, y) in w.y_prev_b.iter_mut().zip(&w.y_b) {
        *dy = y - *dy;
    }
    let dn = norm_inf(&w.y_prev_eq)
        .max(norm_inf(&w.y_prev_c))
        .max(norm_inf(&w.y_prev_b));
    if !(dn > 1e-30) {
        return false;
    }
    let mut support = 0.0;
    let terms = [
        (&w.y_prev_eq, d.b_eq(), d.b_eq()),
        (&w.y_prev_c, d.lo(), d.hi()),
        (&w.y_prev_b, d.lb(), d.ub()),
    ];
    for (dy, lo, hi) in terms {
        for i in 0..dy.len() {
            let v = dy[i];
            if v > 0.0 {
                if hi[i] == f64::INFINITY {
                    if v > eps * dn {
                        return false;
                    }
                } else {
                    support += hi[i] * v;
                }
            } else if v < 0.0 {
                if lo[i] == f64::NEG_INFINITY {
                    if -v > eps * dn {
                        return false;
                    }
                } else {
                    support += lo[i] * v;
                }
            }
        }
    }
    if !(support < -eps * dn) {
        return false;
    }
    let (ye, yc, yb) = (&w.y_prev_eq, &w.y_prev_c, &w.y_prev_b);
    transpose_product(arch, d, ye, yc, yb, &mut w.aty);
    norm_inf(&w.aty) <= eps * dn
}

/// OSQP's dual infeasibility certificate on $\delta x$.
#[inline(always)]
fn dual_infeasible<A: Arch>(arch: A, d: &ProblemData, w: &mut AdmmWorkspace, eps: f64) -> bool {
    let n = d.n;
    for (dx, x) in w.x_prev.iter_mut().zip(&w.x) {
        *dx = x - *dx;
    }
    let dn = norm_inf(&w.x_prev);
    if !(dn > 1e-30) {
        return false;
    }
    if !(dot(arch, &d.g, &w.x_prev) < -eps * dn) {
        return false;
    }
    symv(arch, &d.h, n, &w.x_prev, &mut w.hx);
    if norm_inf(&w.hx) > eps * dn {
        return false;
    }
    let tol = eps * dn;
    for i in 0..d.m_eq {
        if dot(arch, &d.a_eq[i * n..(i + 1) * n], &w.x_prev).abs() > tol {
            return false;
        }
    }
    for i in 0..d.m {
        if d.ineq_kind[i] == Kind::Free {
            continue;
        }
        let a = dot(arch, &d.c[i * n..(i + 1) * n], &w.x_prev);
        if (d.hi()[i].is_finite() && a > tol) || (d.lo()[i].is_finite() && a < -tol) {
            return false;
        }
    }
    for j in 0..n {
        let a = w.x_prev[j];
        if (d.ub()[j].is_finite() && a > tol) || (d.lb()[j].is_finite() && a < -tol) {
            return false;
        }
    }
    true
}

/// Runs ADMM from the warm point (or from zero). On return `x`, `y_*` hold the iterate.
#[inline(always)]
pub(crate) fn solve<A: Arch>(
    arch: A,
    d: &ProblemData,
    s: &AdmmSettings,
    w: &mut AdmmWorkspace,
    deadline: Option<Instant>,
) -> AdmmReport {
    let n = d.n;
    let mut rep = AdmmReport {
        status: SolveStatus::MaxIterations,
        iterations: 0,
    };
    if !w.have_warm {
        w.x.fill(0.0);
        w.y_eq.fill(0.0);
        w.y_c.fill(0.0);
        w.y_b.fill(0.0);
    }
    let rho0 = if w.have_warm && w.rho > 0.0 {
        w.rho
    } else {
        s.rho
    };
    if (w.assign_rho(d, rho0) || !w.kkt_valid) && !w.factor_kkt(arch, d, s.sigma) {
        rep.status = SolveStatus::NumericalError;
        return rep;
    }
    // z = Π(A x)
    constraint_values(arch, d, &w.x, &mut w.ax_eq, &mut w.ax_c);
    w.z_eq.copy_from_slice(d.b_eq());
    for i in 0..d.m {
        w.z_c[i] = clamp(w.ax_c[i], d.lo()[i], d.hi()[i]);
    }
    for j in 0..n {
        w.z_b[j] = clamp(w.x[j], d.lb()[j], d.ub()[j]);
    }
    let (sigma, alpha) = (s.sigma, s.alpha);
    let adapt_every = 5 * s.check_interval;
    for it in 1..=s.max_iter {
        rep.iterations = it;
        let check = it % s.check_interval == 0 || it == s.max_iter;
        if check {
            w.x_prev.copy_from_slice(&w.x);
            w.y_prev_eq.copy_from_slice(&w.y_eq);
            w.y_prev_c.copy_from_slice(&w.y_c);
            w.y_prev_b.copy_from_slice(&w.y_b);
        }
        // rhs = σ x − g + A_eqᵀ(ρ z − y)_eq + Cᵀ(ρ z − y)_c + (ρ z − y)_b
        for j in 0..n {
            w.rhs[j] = sigma * w.x[j] - d.g[j] + w.rho_b[j] * w.z_b[j] - w.y_b[j];
        }
        for i in 0..d.m_eq {
            let t = w.rho_eq[i] * w.z_eq[i] - w.y_eq[i];
            if t != 0.0 {
                axpy(arch, t, &d.a_eq[i * n..(i + 1) * n], &mut w.rhs);
            }
        }
        for i in 0..d.m {
            if w.rho_c[i] == 0.0 {
                continue;
            }
            let t = w.rho_c[i] * w.z_c[i] - w.y_c[i];
            if t != 0.0 {
                axpy(arch, t, &d.c[i * n..(i + 1) * n], &mut w.rhs);
            }
        }
        // x̃ = K⁻¹ rhs
        w.xt.copy_from_slice(&w.rhs);
        forward_solve(arch, &w.kkt, w.ld, n, &w.inv_diag, &mut w.xt, 0);
        backward_solve(arch, &w.kkt, w.ld, n, &w.inv_diag, &mut w.xt);
        // z̃ = A x̃
        constraint_values(arch, d, &w.xt, &mut w.ax_eq, &mut w.ax_c);
        // x ← α x̃ + (1 − α) x
        for j in 0..n {
            w.x[j] = alpha * w.xt[j] + (1.0 - alpha) * w.x[j];
        }
        // ẑ = α z̃ + (1 − α) z ; z ← Π(ẑ + y/ρ) ; y ← y + ρ (ẑ − z)
        for i in 0..d.m_eq {
            let r = w.rho_eq[i];
            let zh = alpha * w.ax_eq[i] + (1.0 - alpha) * w.z_eq[i];
            let z = d.b_eq()[i];
            w.y_eq[i] += r * (zh - z);
            w.z_eq[i] = z;
        }
        for i in 0..d.m {
            let r = w.rho_c[i];
            if r == 0.0 {
                w.y_c[i] = 0.0;
                continue;
            }
            let zh = alpha * w.ax_c[i] + (1.0 - alpha) * w.z_c[i];
            let z = clamp(zh + w.y_c[i] / r, d.lo()[i], d.hi()[i]);
            w.y_c[i] += r * (zh - z);
            w.z_c[i] = z;
        }
        for j in 0..n {
            let r = w.rho_b[j];
            if r == 0.0 {
                w.y_b[j] = 0.0;
                w.z_b[j] = w.x[j];
                continue;
            }
            let zh = alpha * w.xt[j] + (1.0 - alpha) * w.z_b[j];
            let z = clamp(zh + w.y_b[j] / r, d.lb()[j], d.ub()[j]);
            w.y_b[j] += r * (zh - z);
            w.z_b[j] = z;
        }
        if !check {
            continue;
        }
        if !(norm_inf(&w.x).is_finite()
            && norm_inf(&w.y_c).is_finite()
            && norm_inf(&w.y_eq).is_finite())
        {
            rep.status = SolveStatus::NumericalError;
            w.have_warm = false;
            return rep;
        }
        // Residuals at the current iterate.
        constraint_values(arch, d, &w.x, &mut w.ax_eq, &mut w.ax_c);
        let mut prim = 0.0f64;
        let mut ax_n = 0.0f64;
        let mut z_n = 0.0f64;
        for i in 0..d.m_eq {
            prim = prim.max((w.ax_eq[i] - w.z_eq[i]).abs());
            ax_n = ax_n.max(w.ax_eq[i].abs());
            z_n = z_n.max(w.z_eq[i].abs());
        }
        for i in 0..d.m {
            if w.rho_c[i] == 0.0 {
                continue;
            }
            prim = prim.max((w.ax_c[i] - w.z_c[i]).abs());
            ax_n = ax_n.max(w.ax_c[i].abs());
            z_n = z_n.max(w.z_c[i].abs());
        }
        for j in 0..n {
            if w.rho_b[j] == 0.0 {
                continue;
            }
            prim = prim.max((w.x[j] - w.z_b[j]).abs());
            ax_n = ax_n.max(w.x[j].abs());
            z_n = z_n.max(w.z_b[j].abs());
        }
        symv(arch, &d.h, n, &w.x, &mut w.hx);
        transpose_product(arch, d, &w.y_eq, &w.y_c, &w.y_b, &mut w.aty);
        let mut dual = 0.0f64;
        for j in 0..n {
            dual = dual.max((w.hx[j] + d.g[j] + w.aty[j]).abs());
        }
        let eps_prim = s.eps_abs + s.eps_rel * ax_n.max(z_n);
        let dual_scale = norm_inf(&w.hx).max(norm_inf(&w.aty)).max(norm_inf(&d.g));
        let eps_dual = s.eps_abs + s.eps_rel * dual_scale;
        w.have_warm = true;
        if prim <= eps_prim && dual <= eps_dual {
            rep.status = SolveStatus::Solved;
            return rep;
        }
        if primal_infeasible(arch, d, w, s.eps_prim_inf) {
            rep.status = SolveStatus::PrimalInfeasible;
            return rep;
        }
        if dual_infeasible(arch, d, w, s.eps_dual_inf) {
            rep.status = SolveStatus::DualInfeasible;
            return rep;
        }
        if let Some(dl) = deadline {
            if Instant::now() >= dl {
                rep.status = SolveStatus::TimeLimit;
                return rep;
            }
        }
        if s.adaptive_rho && it % adapt_every == 0 {
            // ρ_new = ρ √((r_prim / max(‖Ax‖,‖z‖)) / (r_dual / max(‖Hx‖,‖Aᵀy‖,‖g‖)))
            let num = prim / ax_n.max(z_n).max(1e-30);
            let den = dual / dual_scale.max(1e-30);
            let rho_new = clamp(w.rho * (num / den.max(1e-30)).sqrt(), RHO_MIN, RHO_MAX);
            if rho_new.is_finite()
                && (rho_new > w.rho * s.adaptive_rho_tolerance
                    || rho_new < w.rho / s.adaptive_rho_tolerance)
            {
                w.assign_rho(d, rho_new);
                if !w.factor_kkt(arch, d, sigma) {
                    rep.status = SolveStatus::NumericalError;
                    return rep;
                }
            }
        }
    }
    rep
}
