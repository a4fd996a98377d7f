//! Dense primal-dual interior point with proximal regularisation: the fall-back of the
//! reliable preset for problems the active set cannot finish (dependent equality rows,
//! degenerate vertices, semidefinite $H$).
//!
//! The method is that of PIQP (Schwan, Jiang, Kuhn & Jones 2023, "PIQP: a proximal
//! interior-point quadratic programming solver"; written anew, dense): a proximal method of
//! multipliers whose every Newton step is an interior-point step, with the proximal centres at
//! the current iterate. With equality rows $a_i^\top x = b_i$ and inequality sides
//! $a_i^\top x + s_u = u_i$, $-a_i^\top x + s_l = -l_i$ ($s, z \ge 0$), one Newton step solves
//!
//! $$\begin{bmatrix} H + \rho I & A^\top & G^\top \\ A & -\delta I & \\ G & & -(Z^{-1}S + \delta I)
//! \end{bmatrix} \begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} = -r,$$
//!
//! reduced to the $n \times n$ positive definite matrix
//! $K = H + \rho I + \sum_{eq} a_i a_i^\top / \delta + \sum_{sides} a_i a_i^\top / (s_i / z_i + \delta)$
//! and factorised by dense Cholesky. The proximal terms $\rho$, $\delta$ make $K$ definite
//! whatever the rank of the equality rows or of $H$, and vanish from the residuals (the centres
//! move with the iterate), so that a converged point is a KKT point of the original problem.
//! Mehrotra's predictor-corrector picks the centring. The result is only a candidate: the
//! caller polishes it with the active-set method and checks whatever it returns.
#![allow(non_snake_case)]
// Numeric kernels index several arrays in lockstep; iterator chains would hide the formulas.
#![allow(clippy::needless_range_loop)]

use crate::linalg::aligned::AVec;
use crate::linalg::cholesky::{cholesky_in_place, padded_ld};
use crate::linalg::triangular::{backward_solve, forward_solve};
use crate::linalg::vecops::{axpy, dot, gemv_col, norm_inf};
use crate::linalg::Arch;
use crate::problem::{Kind, ProblemData};
use crate::settings::Tolerances;
use crate::status::SolveStatus;
use std::time::Instant;

/// Smallest proximal weights (relative to the scale of $H$ and of the rows).
const REG_MIN: f64 = 1e-10;
/// Fraction of the step to the boundary.
const TO_BOUNDARY: f64 = 0.995;

/// Workspace of the interior-point method, sized at set-up. Every per-constraint array is by
/// constraint index (equality rows, rows of $C$, simple bounds).
#[derive(Clone, Debug)]
pub(crate) struct IpmWorkspace {
    n: usize,
    ld: usize,
    k: AVec,
    inv_diag: AVec,
    pub x: AVec,
    dx: AVec,
    rhs: AVec,
    rd: AVec,
    hx: AVec,
    /// Multiplier of an equality ($y$), of the upper and lower sides ($z_u$, $z_l$), slacks.
    pub y: AVec,
    pub zu: AVec,
    pub zl: AVec,
    pub su: AVec,
    pub sl: AVec,
    dy: AVec,
    dzu: AVec,
    dzl: AVec,
    dsu: AVec,
    dsl: AVec,
    /// $a_i^\top x$, $a_i^\top \Delta x$, the reduced weights and constant terms, scratch.
    ax: AVec,
    dax: AVec,
    w: AVec,
    t: AVec,
    v: AVec,
}

/// What [`solve`] found.
#[derive(Clone, Copy, Debug)]
pub(crate) struct IpmReport {
    pub status: SolveStatus,
    pub iterations: usize,
}

/// The acceptance test of [`Tolerances`] with the primal scale already applied.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Targets {
    pub primal: f64,
    pub eps: Tolerances,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Skip,
    Equality,
    Sides { upper: bool, lower: bool },
}

#[inline(always)]
fn role(d: &ProblemData, idx: usize) -> Role {
    match d.kind(idx) {
        Kind::Free | Kind::Zero => Role::Skip,
        Kind::Equality => Role::Equality,
        Kind::Lower => Role::Sides {
            upper: false,
            lower: true,
        },
        Kind::Upper => Role::Sides {
            upper: true,
            lower: false,
        },
        Kind::Range => Role::Sides {
            upper: true,
            lower: true,
        },
    }
}

impl IpmWorkspace {
    pub(crate) fn new(n: usize, n_con: usize) -> Self {
        let ld = padded_ld(n);
        let v = |len: usize| AVec::filled(0.0, len);
        Self {
            n,
            ld,
            k: v(ld * n),
            inv_diag: v(n),
            x: v(n),
            dx: v(n),
            rhs: v(n),
            rd: v(n),
            hx: v(n),
            y: v(n_con),
            zu: v(n_con),
            zl: v(n_con),
            su: v(n_con),
            sl: v(n_con),
            dy: v(n_con),
            dzu: v(n_con),
            dzl: v(n_con),
            dsu: v(n_con),
            dsl: v(n_con),
            ax: v(n_con),
            dax: v(n_con),
            w: v(n_con),
            t: v(n_con),
            v: v(n_con),
        }
    }

    /// The multiplier of constraint `idx` in the solver's convention ($y \ge 0$ on the upper
    /// side).
    #[inline(always)]
    pub(crate) fn multiplier(&self, d: &ProblemData, idx: usize) -> f64 {
        match role(d, idx) {
            Role::Skip => 0.0,
            Role::Equality => self.y[idx],
            Role::Sides { .. } => self.zu[idx] - self.zl[idx],
        }
    }

    /// Whether the upper (`1`) or lower (`-1`) side of `idx` looks active at the end (its
    /// multiplier above its slack), or neither (`0`).
    pub(crate) fn active_side(&self, d: &ProblemData, idx: usize) -> f64 {
        match role(d, idx) {
            Role::Sides { upper, lower } => {
                if upper && self.zu[idx] > self.su[idx] {
                    1.0
                } else if lower && self.zl[idx] > self.sl[idx] {
                    -1.0
                } else {
                    0.0
                }
            }
            _ => 0.0,
        }
    }
}

/// $a_i^\top v$ for every constraint into `out` (by index).
#[inline(always)]
fn row_values<A: Arch>(arch: A, d: &ProblemData, v: &[f64], out: &mut [f64]) {
    let (n, m_eq, m) = (d.n, d.m_eq, d.m);
    for i in 0..m_eq {
        out[i] = dot(arch, &d.a_eq[i * n..(i + 1) * n], v);
    }
    if m > 0 {
        gemv_col(arch, &d.c_col, v, &mut out[m_eq..m_eq + m]);
    }
    out[m_eq + m..].copy_from_slice(v);
}

/// $out \mathrel{+}= \sum_i c_i a_i$ over every constraint (`c` by index).
#[inline(always)]
fn add_transpose<A: Arch>(arch: A, d: &ProblemData, c: &[f64], out: &mut [f64]) {
    let (n, m_eq, m) = (d.n, d.m_eq, d.m);
    for i in 0..m_eq {
        if c[i] != 0.0 {
            axpy(arch, c[i], &d.a_eq[i * n..(i + 1) * n], out);
        }
    }
    for i in 0..m {
        let ci = c[m_eq + i];
        if ci != 0.0 {
            axpy(arch, ci, &d.c[i * n..(i + 1) * n], out);
        }
    }
    for j in 0..n {
        out[j] += c[m_eq + m + j];
    }
}

/// Largest step in $[0, 1]$ that keeps every used slack and multiplier non-negative.
#[inline(always)]
fn max_step(d: &ProblemData, w: &IpmWorkspace) -> f64 {
    let mut a = 1.0f64;
    let lim = |v: f64, dv: f64, a: &mut f64| {
        if dv < 0.0 {
            *a = a.min(-v / dv);
        }
    };
    for idx in 0..d.n_con() {
        if let Role::Sides { upper, lower } = role(d, idx) {
            if upper {
                lim(w.su[idx], w.dsu[idx], &mut a);
                lim(w.zu[idx], w.dzu[idx], &mut a);
            }
            if lower {
                lim(w.sl[idx], w.dsl[idx], &mut a);
                lim(w.zl[idx], w.dzl[idx], &mut a);
            }
        }
    }
    a.max(0.0)
}

/// Residuals of the current iterate: `rd` $= Hx + g + A^\top y$, and returns
/// (primal violation of $x$, $\mu$, sides, gap terms $x^\top Hx + g^\top x$ and $\sum b y$,
/// $\|A^\top y\|_\infty$ scale parts).
struct State {
    primal: f64,
    mu: f64,
    dual: f64,
    gap: f64,
    dual_scale: f64,
    gap_scale: f64,
}

#[inline(always)]
fn evaluate<A: Arch>(arch: A, d: &ProblemData, w: &mut IpmWorkspace) -> State {
    let n = d.n;
    row_values(arch, d, &w.x, &mut w.ax);
    let mut primal = 0.0f64;
    let mut comp = 0.0f64;
    let mut sides = 0usize;
    let mut by = 0.0f64;
    for idx in 0..d.n_con() {
        let (lo, hi, ax) = (d.lo_all[idx], d.hi_all[idx], w.ax[idx]);
        w.v[idx] = 0.0;
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => {
                primal = primal.max((ax - hi).abs());
                w.v[idx] = w.y[idx];
                by += hi * w.y[idx];
            }
            Role::Sides { upper, lower } => {
                if upper {
                    primal = primal.max(ax - hi);
                    comp += w.su[idx] * w.zu[idx];
                    sides += 1;
                    by += hi * w.zu[idx];
                }
                if lower {
                    primal = primal.max(lo - ax);
                    comp += w.sl[idx] * w.zl[idx];
                    sides += 1;
                    by -= lo * w.zl[idx];
                }
                w.v[idx] = w.zu[idx] - w.zl[idx];
            }
        }
    }
    d.hessian_mul(arch, &w.x, &mut w.hx);
    w.rd.fill(0.0);
    add_transpose(arch, d, &w.v, &mut w.rd);
    let aty = norm_inf(&w.rd);
    for j in 0..n {
        w.rd[j] += w.hx[j] + d.g[j];
    }
    let (xhx, gx) = (dot(arch, &w.x, &w.hx), dot(arch, &d.g, &w.x));
    State {
        primal,
        mu: if sides > 0 { comp / sides as f64 } else { 0.0 },
        dual: norm_inf(&w.rd),
        gap: (xhx + gx + by).abs(),
        dual_scale: norm_inf(&w.hx).max(norm_inf(&d.g)).max(aty),
        gap_scale: xhx.abs().max(gx.abs()).max(by.abs()),
    }
}

/// Factorises $K$ for the current weights `w` (set by the caller) and $\rho$.
#[inline(always)]
fn factor<A: Arch>(arch: A, d: &ProblemData, w: &mut IpmWorkspace, rho: f64) -> bool {
    let (n, ld, m_eq, m) = (w.n, w.ld, d.m_eq, d.m);
    for j in 0..n {
        let col = &mut w.k[j * ld..(j + 1) * ld];
        col[..n].copy_from_slice(&d.h[j * n..(j + 1) * n]);
        col[n..].fill(0.0);
        col[j] += rho + w.w[m_eq + m + j];
    }
    // K[j.., j] += w_i a_ij a_i[j..]
    for (rows, base, count) in [(&d.a_eq, 0usize, m_eq), (&d.c, m_eq, m)] {
        for i in 0..count {
            let wi = w.w[base + i];
            if wi == 0.0 {
                continue;
            }
            let row = &rows[i * n..(i + 1) * n];
            for j in 0..n {
                let a = wi * row[j];
                if a != 0.0 {
                    axpy(arch, a, &row[j..], &mut w.k[j * ld + j..j * ld + n]);
                }
            }
        }
    }
    cholesky_in_place(arch, &mut w.k, n, &mut w.inv_diag, 0.0).is_ok()
}

/// One Newton direction for the complementarity targets `rc_u = s_u z_u - target_u`
/// (`corr`: add Mehrotra's second-order term from the current direction, `sigma_mu` the
/// centring target).
#[inline(always)]
fn direction<A: Arch>(
    arch: A,
    d: &ProblemData,
    w: &mut IpmWorkspace,
    delta: f64,
    sigma_mu: f64,
    corr: bool,
) {
    let n = d.n;
    // constant terms t_i of the reduced system
    for idx in 0..d.n_con() {
        let (lo, hi, ax) = (d.lo_all[idx], d.hi_all[idx], w.ax[idx]);
        w.t[idx] = 0.0;
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => w.t[idx] = (ax - hi) / delta,
            Role::Sides { upper, lower } => {
                let mut t = 0.0;
                if upper {
                    let (s, z) = (w.su[idx], w.zu[idx]);
                    let mut rc = s * z - sigma_mu;
                    if corr {
                        rc += w.dsu[idx] * w.dzu[idx];
                    }
                    let ru = ax + s - hi;
                    t += (ru - rc / z) / (s / z + delta);
                }
                if lower {
                    let (s, z) = (w.sl[idx], w.zl[idx]);
                    let mut rc = s * z - sigma_mu;
                    if corr {
                        rc += w.dsl[idx] * w.dzl[idx];
                    }
                    let rl = -ax + s + lo;
                    t -= (rl - rc / z) / (s / z + delta);
                }
                w.t[idx] = t;
            }
        }
    }
    // K dx = −r_d − Σ a_i t_i
    for j in 0..n {
        w.rhs[j] = -w.rd[j];
    }
    for v in w.t.iter_mut() {
        *v = -*v;
    }
    add_transpose(arch, d, &w.t, &mut w.rhs);
    w.dx.copy_from_slice(&w.rhs);
    forward_solve(arch, &w.k, w.ld, n, &w.inv_diag, &mut w.dx, 0);
    backward_solve(arch, &w.k, w.ld, n, &w.inv_diag, &mut w.dx);
    row_values(arch, d, &w.dx, &mut w.dax);
    for idx in 0..d.n_con() {
        let (lo, hi, ax, dax) = (d.lo_all[idx], d.hi_all[idx], w.ax[idx], w.dax[idx]);
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => w.dy[idx] = (dax + ax - hi) / delta,
            Role::Sides { upper, lower } => {
                if upper {
                    let (s, z) = (w.su[idx], w.zu[idx]);
                    let mut rc = s * z - sigma_mu;
                    if corr {
                        rc += w.dsu[idx] * w.dzu[idx];
                    }
                    let ru = ax + s - hi;
                    let dz = (dax + ru - rc / z) / (s / z + delta);
                    w.dzu[idx] = dz;
                    w.dsu[idx] = (-rc - s * dz) / z;
                }
                if lower {
                    let (s, z) = (w.sl[idx], w.zl[idx]);
                    let mut rc = s * z - sigma_mu;
                    if corr {
                        rc += w.dsl[idx] * w.dzl[idx];
                    }
                    let rl = -ax + s + lo;
                    let dz = (-dax + rl - rc / z) / (s / z + delta);
                    w.dzl[idx] = dz;
                    w.dsl[idx] = (-rc - s * dz) / z;
                }
            }
        }
    }
}

/// The reduced weights $1/\delta$ (equalities) and $\sum 1/(s/z + \delta)$ (sides).
#[inline(always)]
fn weights(d: &ProblemData, w: &mut IpmWorkspace, delta: f64) {
    for idx in 0..d.n_con() {
        w.w[idx] = match role(d, idx) {
            Role::Skip => 0.0,
            Role::Equality => 1.0 / delta,
            Role::Sides { upper, lower } => {
                let mut v = 0.0;
                if upper {
                    v += 1.0 / (w.su[idx] / w.zu[idx] + delta);
                }
                if lower {
                    v += 1.0 / (w.sl[idx] / w.zl[idx] + delta);
                }
                v
            }
        };
    }
}

/// Runs the interior-point method from $x = 0$ (clipped to the bounds). On return `x`, `y`,
/// `zu`, `zl` hold the last iterate; `Solved` means the iterate met `tgt` (the caller checks
/// again after the polish).
#[inline(always)]
pub(crate) fn solve<A: Arch>(
    arch: A,
    d: &ProblemData,
    w: &mut IpmWorkspace,
    tgt: Targets,
    max_iter: usize,
    deadline: Option<Instant>,
) -> IpmReport {
    let n = d.n;
    let mut rep = IpmReport {
        status: SolveStatus::MaxIterations,
        iterations: 0,
    };
    for j in 0..n {
        w.x[j] = 0.0f64.max(d.lb()[j]).min(d.ub()[j]);
    }
    row_values(arch, d, &w.x, &mut w.ax);
    for idx in 0..d.n_con() {
        let (lo, hi, ax) = (d.lo_all[idx], d.hi_all[idx], w.ax[idx]);
        w.y[idx] = 0.0;
        w.zu[idx] = 0.0;
        w.zl[idx] = 0.0;
        w.su[idx] = 0.0;
        w.sl[idx] = 0.0;
        w.dsu[idx] = 0.0;
        w.dsl[idx] = 0.0;
        w.dzu[idx] = 0.0;
        w.dzl[idx] = 0.0;
        if let Role::Sides { upper, lower } = role(d, idx) {
            if upper {
                w.su[idx] = (hi - ax).max(1.0);
                w.zu[idx] = 1.0;
            }
            if lower {
                w.sl[idx] = (ax - lo).max(1.0);
                w.zl[idx] = 1.0;
            }
        }
    }
    let hscale = (0..n).fold(1.0f64, |m, j| m.max(d.h[j * n + j].abs()));
    let mut rho = 1e-2 * hscale;
    let mut delta = 1e-2;
    for it in 1..=max_iter {
        rep.iterations = it;
        let st = evaluate(arch, d, w);
        if !(st.primal.is_finite() && st.dual.is_finite() && st.mu.is_finite()) {
            rep.status = SolveStatus::NumericalError;
            return rep;
        }
        let e = &tgt.eps;
        if st.primal <= tgt.primal
            && st.dual <= e.dual_abs + e.dual_rel * st.dual_scale
            && st.gap <= e.gap_abs + e.gap_rel * st.gap_scale
        {
            rep.status = SolveStatus::Solved;
            return rep;
        }
        if let Some(dl) = deadline {
            if Instant::now() >= dl {
                rep.status = SolveStatus::TimeLimit;
                return rep;
            }
        }
        weights(d, w, delta);
        if !factor(arch, d, w, rho) {
            rep.status = SolveStatus::NumericalError;
            return rep;
        }
        // predictor
        direction(arch, d, w, delta, 0.0, false);
        let a_aff = max_step(d, w);
        let mut comp = 0.0;
        let mut sides = 0usize;
        for idx in 0..d.n_con() {
            if let Role::Sides { upper, lower } = role(d, idx) {
                if upper {
                    comp += (w.su[idx] + a_aff * w.dsu[idx]) * (w.zu[idx] + a_aff * w.dzu[idx]);
                    sides += 1;
                }
                if lower {
                    comp += (w.sl[idx] + a_aff * w.dsl[idx]) * (w.zl[idx] + a_aff * w.dzl[idx]);
                    sides += 1;
                }
            }
        }
        let sigma_mu = if sides > 0 && st.mu > 0.0 {
            let mu_aff = comp / sides as f64;
            (mu_aff / st.mu).powi(3).min(1.0) * st.mu
        } else {
            0.0
        };
        // corrector
        direction(arch, d, w, delta, sigma_mu, true);
        let alpha = (TO_BOUNDARY * max_step(d, w)).min(1.0);
        for j in 0..n {
            w.x[j] += alpha * w.dx[j];
        }
        for idx in 0..d.n_con() {
            match role(d, idx) {
                Role::Skip => {}
                Role::Equality => w.y[idx] += alpha * w.dy[idx],
                Role::Sides { upper, lower } => {
                    if upper {
                        w.su[idx] += alpha * w.dsu[idx];
                        w.zu[idx] += alpha * w.dzu[idx];
                    }
                    if lower {
                        w.sl[idx] += alpha * w.dsl[idx];
                        w.zl[idx] += alpha * w.dzl[idx];
                    }
                }
            }
        }
        // The proximal weights follow μ down (PIQP's rule of thumb), never below REG_MIN.
        let mu = st.mu.max(1e-300);
        rho = (0.2 * rho).min(mu * hscale).max(REG_MIN * hscale);
        delta = (0.2 * delta).min(mu).max(REG_MIN);
        if alpha < 1e-10 {
            rep.status = SolveStatus::NumericalError;
            return rep;
        }
    }
    rep
}
