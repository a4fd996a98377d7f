//! Dense primal-dual interior point with proximal regularisation: the fall-back of the
//! reliable preset for problems the active set cannot finish (dependent equality rows,
//! degenerate vertices, semidefinite $H$, bad scaling).
//!
//! The method is that of PIQP (Schwan, Jiang, Kuhn & Jones 2023, "PIQP: a proximal
//! interior-point quadratic programming solver"; written anew, dense): a proximal method of
//! multipliers whose every Newton step is an interior-point step, with the proximal centres at
//! the current iterate. It runs on a Ruiz-equilibrated copy of the problem ([`scaling`]). With
//! equality rows $a_i^\top x = b_i$ and inequality sides $a_i^\top x + s_u = u_i$,
//! $-a_i^\top x + s_l = -l_i$ ($s, z \ge 0$), one Newton step solves
//!
//! $$\begin{bmatrix} H + \rho I & A^\top & G^\top \\ A & -\delta I & \\ G & & -(Z^{-1}S + \delta I)
//! \end{bmatrix} \begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} = -r,$$
//!
//! reduced to the $n \times n$ positive definite matrix
//! $K = H + \rho I + \sum_{eq} a_i a_i^\top / \delta + \sum_{sides} a_i a_i^\top / (s_i / z_i + \delta)$,
//! factorised by dense Cholesky and solved with two steps of iterative refinement. The
//! proximal terms $\rho$, $\delta$ make $K$ definite whatever the rank of the equality rows or
//! of $H$, and vanish from the residuals (the centres move with the iterate), so that a
//! converged point is a KKT point of the original problem. Mehrotra's predictor-corrector
//! picks the centring; primal and dual step lengths are separate. Convergence is judged on the
//! original (unscaled) residuals. The caller checks whatever it returns.
#![allow(non_snake_case)]
// Numeric kernels index several arrays in lockstep; iterator chains would hide the formulas.
#![allow(clippy::needless_range_loop)]

mod scaling;

use crate::linalg::aligned::AVec;
use crate::linalg::cholesky::{cholesky_in_place, padded_ld};
use crate::linalg::triangular::{backward_solve, forward_solve};
use crate::linalg::vecops::{axpy, dot};
use crate::linalg::Arch;
use crate::problem::{Kind, ProblemData};
use crate::settings::Tolerances;
use crate::status::SolveStatus;
use scaling::ScaledQp;
use std::time::Instant;

/// Smallest proximal weights $\rho$, $\delta$ (on the scaled problem).
const RHO_MIN: f64 = 1e-10;
const DELTA_MIN: f64 = 1e-8;
/// Initial proximal weights $\rho$ (primal) and $\delta$ (dual), PIQP's defaults.
const RHO_INIT: f64 = 1e-6;
const DELTA_INIT: f64 = 1e-4;
/// Growth of both weights when $K$ is not numerically positive definite, and how often.
const REG_GROWTH: f64 = 100.0;
const REG_RETRIES: usize = 10;
/// Fraction of the step to the boundary.
const TO_BOUNDARY: f64 = 0.99;
/// Iterative-refinement steps on the reduced system, and on the whole Newton system.
const REFINEMENT_STEPS: usize = 1;
const FULL_REFINEMENT_STEPS: usize = 2;
/// Consecutive iterations with both step lengths below `TINY_STEP` that end the method.
const TINY_STEP: f64 = 1e-10;
const STALL_LIMIT: usize = 5;
/// Smallest initial slack and multiplier (after Mehrotra's shift).
const INITIAL_FLOOR: f64 = 1e-4;

/// Workspace of the interior-point method, sized at set-up. Every per-constraint array is by
/// constraint index (equality rows, rows of $C$, simple bounds). Iterates are on the scaled
/// problem; `x` and [`Self::multiplier`] are the original problem's.
#[derive(Clone, Debug)]
pub(crate) struct IpmWorkspace {
    n: usize,
    ld: usize,
    q: ScaledQp,
    k: AVec,
    inv_diag: AVec,
    /// The last iterate's $x$ on the original problem.
    pub x: AVec,
    /// Its multipliers on the original problem (solver's sign: $\ge 0$ on an upper side).
    mult: AVec,
    xs: AVec,
    dx: AVec,
    dx_kept: AVec,
    rhs: AVec,
    res: AVec,
    kv: AVec,
    rd: AVec,
    hx: AVec,
    y: AVec,
    zu: AVec,
    zl: AVec,
    su: AVec,
    sl: AVec,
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
            q: ScaledQp::new(n, n_con - n),
            k: v(ld * n),
            inv_diag: v(n),
            x: v(n),
            mult: v(n_con),
            xs: v(n),
            dx: v(n),
            dx_kept: v(n),
            rhs: v(n),
            res: v(n),
            kv: v(n),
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
    /// side), on the original problem.
    #[inline(always)]
    pub(crate) fn multiplier(&self, _d: &ProblemData, idx: usize) -> f64 {
        self.mult[idx]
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

    /// The iterate on the original problem into `x` and `mult`.
    fn unscale(&mut self, d: &ProblemData) {
        for j in 0..self.n {
            self.x[j] = self.q.d[j] * self.xs[j];
        }
        for idx in 0..d.n_con() {
            let v = match role(d, idx) {
                Role::Skip => 0.0,
                Role::Equality => self.y[idx],
                Role::Sides { .. } => self.zu[idx] - self.zl[idx],
            };
            self.mult[idx] = v * self.q.unscale_multiplier(idx);
        }
    }
}

/// $a_i^\top v$ for every constraint of the scaled problem into `out` (by index).
#[inline(always)]
fn row_values<A: Arch>(arch: A, q: &ScaledQp, v: &[f64], out: &mut [f64]) {
    let n = q.n;
    for i in 0..q.rows {
        out[i] = dot(arch, &q.a[i * n..(i + 1) * n], v);
    }
    out[q.rows..q.rows + n].copy_from_slice(v);
}

/// $out \mathrel{+}= \sum_i c_i a_i$ over every constraint of the scaled problem.
#[inline(always)]
fn add_transpose<A: Arch>(arch: A, q: &ScaledQp, c: &[f64], out: &mut [f64]) {
    let n = q.n;
    for i in 0..q.rows {
        if c[i] != 0.0 {
            axpy(arch, c[i], &q.a[i * n..(i + 1) * n], out);
        }
    }
    for j in 0..n {
        out[j] += c[q.rows + j];
    }
}

/// $y = Hv$ with the scaled (full) $H$.
#[inline(always)]
fn hessian_mul<A: Arch>(arch: A, q: &ScaledQp, v: &[f64], y: &mut [f64]) {
    let n = q.n;
    y[..n].fill(0.0);
    for j in 0..n {
        if v[j] != 0.0 {
            axpy(arch, v[j], &q.h[j * n..(j + 1) * n], &mut y[..n]);
        }
    }
}

/// Largest steps in $[0, 1]$ that keep every used slack (primal) and multiplier (dual)
/// non-negative.
#[inline(always)]
fn max_steps(d: &ProblemData, w: &IpmWorkspace) -> (f64, f64) {
    let (mut ap, mut ad) = (1.0f64, 1.0f64);
    let lim = |v: f64, dv: f64, a: &mut f64| {
        if dv < 0.0 {
            *a = a.min(-v / dv);
        }
    };
    for idx in 0..d.n_con() {
        if let Role::Sides { upper, lower } = role(d, idx) {
            if upper {
                lim(w.su[idx], w.dsu[idx], &mut ap);
                lim(w.zu[idx], w.dzu[idx], &mut ad);
            }
            if lower {
                lim(w.sl[idx], w.dsl[idx], &mut ap);
                lim(w.zl[idx], w.dzl[idx], &mut ad);
            }
        }
    }
    (ap.max(0.0), ad.max(0.0))
}

/// The current iterate's measures on the original problem, and $\mu$.
struct State {
    primal: f64,
    mu: f64,
    dual: f64,
    gap: f64,
    dual_scale: f64,
    gap_scale: f64,
}

/// Residuals of the current iterate: `rd` $= \tilde H\tilde x + \tilde g + \tilde A^\top v$
/// (scaled); the measures returned are unscaled.
#[inline(always)]
fn evaluate<A: Arch>(arch: A, d: &ProblemData, w: &mut IpmWorkspace) -> State {
    let n = d.n;
    row_values(arch, &w.q, &w.xs, &mut w.ax);
    let (mut primal, mut comp, mut sides, mut by) = (0.0f64, 0.0f64, 0usize, 0.0f64);
    for idx in 0..d.n_con() {
        let (lo, hi, ax) = (w.q.lo[idx], w.q.hi[idx], w.ax[idx]);
        let back = w.q.unscale_residual(idx);
        w.v[idx] = 0.0;
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => {
                primal = primal.max((ax - hi).abs() * back);
                w.v[idx] = w.y[idx];
                by += hi * w.y[idx];
            }
            Role::Sides { upper, lower } => {
                if upper {
                    primal = primal.max((ax - hi) * back);
                    comp += w.su[idx] * w.zu[idx];
                    sides += 1;
                    by += hi * w.zu[idx];
                }
                if lower {
                    primal = primal.max((lo - ax) * back);
                    comp += w.sl[idx] * w.zl[idx];
                    sides += 1;
                    by -= lo * w.zl[idx];
                }
                w.v[idx] = w.zu[idx] - w.zl[idx];
            }
        }
    }
    hessian_mul(arch, &w.q, &w.xs, &mut w.hx);
    w.rd.fill(0.0);
    add_transpose(arch, &w.q, &w.v, &mut w.rd);
    let (mut dual, mut dual_scale) = (0.0f64, 0.0f64);
    for j in 0..n {
        let back = 1.0 / (w.q.cost * w.q.d[j]);
        let (hx, g, aty) = (w.hx[j], w.q.g[j], w.rd[j]);
        w.rd[j] = hx + g + aty;
        dual = dual.max(w.rd[j].abs() * back);
        dual_scale = dual_scale
            .max(hx.abs() * back)
            .max(g.abs() * back)
            .max(aty.abs() * back);
    }
    let c = w.q.cost;
    let (xhx, gx) = (dot(arch, &w.xs, &w.hx) / c, dot(arch, &w.q.g, &w.xs) / c);
    let by = by / c;
    State {
        primal,
        mu: if sides > 0 { comp / sides as f64 } else { 0.0 },
        dual,
        gap: (xhx + gx + by).abs(),
        dual_scale,
        gap_scale: xhx.abs().max(gx.abs()).max(by.abs()),
    }
}

/// $K v$ for the current weights `w` and $\rho$ (without the factor), into `out`.
#[inline(always)]
fn k_mul<A: Arch>(
    arch: A,
    q: &ScaledQp,
    wts: &[f64],
    rho: f64,
    v: &[f64],
    ax: &mut [f64],
    out: &mut [f64],
) {
    let n = q.n;
    hessian_mul(arch, q, v, out);
    for i in 0..q.rows {
        ax[i] = wts[i] * dot(arch, &q.a[i * n..(i + 1) * n], v);
    }
    for j in 0..n {
        ax[q.rows + j] = wts[q.rows + j] * v[j];
        out[j] += rho * v[j];
    }
    add_transpose(arch, q, ax, out);
}

/// Factorises $K$ for the current weights `w` (set by the caller) and $\rho$.
#[inline(always)]
fn factor<A: Arch>(arch: A, w: &mut IpmWorkspace, rho: f64) -> bool {
    let (n, ld, rows) = (w.n, w.ld, w.q.rows);
    for j in 0..n {
        let col = &mut w.k[j * ld..(j + 1) * ld];
        col[..n].copy_from_slice(&w.q.h[j * n..(j + 1) * n]);
        col[n..].fill(0.0);
        col[j] += rho + w.w[rows + j];
    }
    // K[j.., j] += w_i a_ij a_i[j..]
    for i in 0..rows {
        let wi = w.w[i];
        if wi == 0.0 {
            continue;
        }
        let row = &w.q.a[i * n..(i + 1) * n];
        for j in 0..n {
            let a = wi * row[j];
            if a != 0.0 {
                axpy(arch, a, &row[j..], &mut w.k[j * ld + j..j * ld + n]);
            }
        }
    }
    cholesky_in_place(arch, &mut w.k, n, &mut w.inv_diag, 0.0).is_ok()
}

/// Solves $K\,dx = rhs$ with the factor and [`REFINEMENT_STEPS`] of iterative refinement
/// against $K$ itself.
#[inline(always)]
fn solve_reduced<A: Arch>(arch: A, w: &mut IpmWorkspace, rho: f64) {
    let (n, ld) = (w.n, w.ld);
    w.dx.copy_from_slice(&w.rhs);
    forward_solve(arch, &w.k, ld, n, &w.inv_diag, &mut w.dx, 0);
    backward_solve(arch, &w.k, ld, n, &w.inv_diag, &mut w.dx);
    for _ in 0..REFINEMENT_STEPS {
        k_mul(arch, &w.q, &w.w, rho, &w.dx, &mut w.t, &mut w.kv);
        for j in 0..n {
            w.res[j] = w.rhs[j] - w.kv[j];
        }
        forward_solve(arch, &w.k, ld, n, &w.inv_diag, &mut w.res, 0);
        backward_solve(arch, &w.k, ld, n, &w.inv_diag, &mut w.res);
        for j in 0..n {
            w.dx[j] += w.res[j];
        }
    }
}

/// The complementarity residual of a side: $s z - \sigma\mu$ (plus Mehrotra's second-order
/// term $\Delta s \Delta z$ of the predictor when `corr`).
#[inline(always)]
fn comp_residual(s: f64, z: f64, ds: f64, dz: f64, sigma_mu: f64, corr: bool) -> f64 {
    let rc = s * z - sigma_mu;
    if corr {
        rc + ds * dz
    } else {
        rc
    }
}

/// One Newton direction for the complementarity target `sigma_mu` (`corr`: with Mehrotra's
/// second-order term from the current direction).
#[inline(always)]
fn direction<A: Arch>(
    arch: A,
    d: &ProblemData,
    w: &mut IpmWorkspace,
    rho: f64,
    delta: f64,
    sigma_mu: f64,
    corr: bool,
) {
    let n = d.n;
    // constant terms t_i of the reduced system
    for idx in 0..d.n_con() {
        let (lo, hi, ax) = (w.q.lo[idx], w.q.hi[idx], w.ax[idx]);
        w.t[idx] = 0.0;
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => w.t[idx] = (ax - hi) / delta,
            Role::Sides { upper, lower } => {
                let mut t = 0.0;
                if upper {
                    let (s, z) = (w.su[idx], w.zu[idx]);
                    let rc = comp_residual(s, z, w.dsu[idx], w.dzu[idx], sigma_mu, corr);
                    t += (ax + s - hi - rc / z) / (s / z + delta);
                }
                if lower {
                    let (s, z) = (w.sl[idx], w.zl[idx]);
                    let rc = comp_residual(s, z, w.dsl[idx], w.dzl[idx], sigma_mu, corr);
                    t -= (-ax + s + lo - rc / z) / (s / z + delta);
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
    add_transpose(arch, &w.q, &w.t, &mut w.rhs);
    solve_reduced(arch, w, rho);
    row_values(arch, &w.q, &w.dx, &mut w.dax);
    back_substitute(d, w, delta, sigma_mu, corr);
    for _ in 0..FULL_REFINEMENT_STEPS {
        refine_direction(arch, d, w, rho, delta);
    }
}

/// $\Delta y$, $\Delta z$, $\Delta s$ from $\Delta x$ (`dax` $= a_i^\top \Delta x$).
#[inline(always)]
fn back_substitute(d: &ProblemData, w: &mut IpmWorkspace, delta: f64, sigma_mu: f64, corr: bool) {
    for idx in 0..d.n_con() {
        let (lo, hi, ax, dax) = (w.q.lo[idx], w.q.hi[idx], w.ax[idx], w.dax[idx]);
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => w.dy[idx] = (dax + ax - hi) / delta,
            Role::Sides { upper, lower } => {
                if upper {
                    let (s, z) = (w.su[idx], w.zu[idx]);
                    let rc = comp_residual(s, z, w.dsu[idx], w.dzu[idx], sigma_mu, corr);
                    let dz = (dax + ax + s - hi - rc / z) / (s / z + delta);
                    w.dzu[idx] = dz;
                    w.dsu[idx] = (-rc - s * dz) / z;
                }
                if lower {
                    let (s, z) = (w.sl[idx], w.zl[idx]);
                    let rc = comp_residual(s, z, w.dsl[idx], w.dzl[idx], sigma_mu, corr);
                    let dz = (-dax - ax + s + lo - rc / z) / (s / z + delta);
                    w.dzl[idx] = dz;
                    w.dsl[idx] = (-rc - s * dz) / z;
                }
            }
        }
    }
}

/// One step of iterative refinement of the whole Newton system: the stationarity row's
/// residual $-r_d - (H + \rho I)\Delta x - A^\top \Delta v$ (the constraint rows hold by
/// construction) is solved for a correction of $\Delta x$, carried to $\Delta v$, $\Delta s$.
/// The back-substitution multiplies by weights up to $1/\delta$, so its rounding errors
/// reach the stationarity row; this removes them.
#[inline(always)]
fn refine_direction<A: Arch>(arch: A, d: &ProblemData, w: &mut IpmWorkspace, rho: f64, delta: f64) {
    let n = d.n;
    for idx in 0..d.n_con() {
        w.t[idx] = match role(d, idx) {
            Role::Skip => 0.0,
            Role::Equality => w.dy[idx],
            Role::Sides { .. } => w.dzu[idx] - w.dzl[idx],
        };
    }
    hessian_mul(arch, &w.q, &w.dx, &mut w.rhs);
    for j in 0..n {
        w.rhs[j] += rho * w.dx[j];
    }
    add_transpose(arch, &w.q, &w.t, &mut w.rhs);
    for j in 0..n {
        w.rhs[j] = -w.rd[j] - w.rhs[j];
    }
    w.dx_kept.copy_from_slice(&w.dx);
    solve_reduced(arch, w, rho);
    // w.dx is now the correction
    row_values(arch, &w.q, &w.dx, &mut w.dax);
    for j in 0..n {
        w.dx[j] += w.dx_kept[j];
    }
    for idx in 0..d.n_con() {
        let dax = w.dax[idx];
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => w.dy[idx] += dax / delta,
            Role::Sides { upper, lower } => {
                if upper {
                    let (s, z) = (w.su[idx], w.zu[idx]);
                    let dz = dax / (s / z + delta);
                    w.dzu[idx] += dz;
                    w.dsu[idx] -= s * dz / z;
                }
                if lower {
                    let (s, z) = (w.sl[idx], w.zl[idx]);
                    let dz = -dax / (s / z + delta);
                    w.dzl[idx] += dz;
                    w.dsl[idx] -= s * dz / z;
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

/// The starting point: $x$ the regularised least-squares point of every equality and every
/// finite side held as an equality (with the cost), slacks from it and multipliers one,
/// shifted positive by Mehrotra's rule.
#[inline(always)]
fn initial_point<A: Arch>(arch: A, d: &ProblemData, w: &mut IpmWorkspace) -> bool {
    let n = d.n;
    for idx in 0..d.n_con() {
        let (lo, hi) = (w.q.lo[idx], w.q.hi[idx]);
        let (wt, target) = match role(d, idx) {
            Role::Skip => (0.0, 0.0),
            Role::Equality => (1.0, hi),
            Role::Sides { upper, lower } => match (upper, lower) {
                (true, true) => (2.0, lo + hi),
                (true, false) => (1.0, hi),
                _ => (1.0, lo),
            },
        };
        w.w[idx] = wt;
        w.t[idx] = target;
    }
    if !factor(arch, w, 1.0) {
        return false;
    }
    for j in 0..n {
        w.rhs[j] = -w.q.g[j];
    }
    add_transpose(arch, &w.q, &w.t, &mut w.rhs);
    solve_reduced(arch, w, 1.0);
    w.xs.copy_from_slice(&w.dx);
    row_values(arch, &w.q, &w.xs, &mut w.ax);
    let mut s_min = f64::INFINITY;
    for idx in 0..d.n_con() {
        let (lo, hi, ax) = (w.q.lo[idx], w.q.hi[idx], w.ax[idx]);
        w.y[idx] = 0.0;
        for a in [
            &mut w.zu, &mut w.zl, &mut w.su, &mut w.sl, &mut w.dsu, &mut w.dsl, &mut w.dzu,
            &mut w.dzl,
        ] {
            a[idx] = 0.0;
        }
        if let Role::Sides { upper, lower } = role(d, idx) {
            if upper {
                w.su[idx] = hi - ax;
                w.zu[idx] = 1.0;
                s_min = s_min.min(w.su[idx]);
            }
            if lower {
                w.sl[idx] = ax - lo;
                w.zl[idx] = 1.0;
                s_min = s_min.min(w.sl[idx]);
            }
        }
    }
    let shift = if s_min.is_finite() {
        (-1.5 * s_min).max(0.0)
    } else {
        0.0
    };
    let (mut sz, mut sum_s, mut sum_z) = (0.0, 0.0, 0.0);
    for idx in 0..d.n_con() {
        if let Role::Sides { upper, lower } = role(d, idx) {
            for (on, s) in [(upper, &mut w.su[idx]), (lower, &mut w.sl[idx])] {
                if on {
                    *s += shift;
                    sz += *s;
                    sum_s += *s;
                    sum_z += 1.0;
                }
            }
        }
    }
    let (ds, dz) = if sum_z > 0.0 {
        (0.5 * sz / sum_z, 0.5 * sz / sum_s.max(1e-300))
    } else {
        (0.0, 0.0)
    };
    for idx in 0..d.n_con() {
        if let Role::Sides { upper, lower } = role(d, idx) {
            if upper {
                w.su[idx] = (w.su[idx] + ds).max(INITIAL_FLOOR);
                w.zu[idx] = (1.0 + dz).max(INITIAL_FLOOR);
            }
            if lower {
                w.sl[idx] = (w.sl[idx] + ds).max(INITIAL_FLOOR);
                w.zl[idx] = (1.0 + dz).max(INITIAL_FLOOR);
            }
        }
    }
    w.xs.iter().all(|v| v.is_finite())
}

/// Mehrotra's centring target $\sigma\mu$ from the predictor's step lengths.
#[inline(always)]
fn centring(d: &ProblemData, w: &IpmWorkspace, mu: f64) -> f64 {
    let (ap, ad) = max_steps(d, w);
    let (mut comp, mut sides) = (0.0, 0usize);
    for idx in 0..d.n_con() {
        if let Role::Sides { upper, lower } = role(d, idx) {
            if upper {
                comp += (w.su[idx] + ap * w.dsu[idx]) * (w.zu[idx] + ad * w.dzu[idx]);
                sides += 1;
            }
            if lower {
                comp += (w.sl[idx] + ap * w.dsl[idx]) * (w.zl[idx] + ad * w.dzl[idx]);
                sides += 1;
            }
        }
    }
    if sides > 0 && mu > 0.0 {
        let mu_aff = (comp / sides as f64).max(0.0);
        (mu_aff / mu).powi(3).min(1.0) * mu
    } else {
        0.0
    }
}

/// Takes the step: primal parts by `ap`, dual parts by `ad`.
#[inline(always)]
fn step(d: &ProblemData, w: &mut IpmWorkspace, ap: f64, ad: f64) {
    for j in 0..d.n {
        w.xs[j] += ap * w.dx[j];
    }
    for idx in 0..d.n_con() {
        match role(d, idx) {
            Role::Skip => {}
            Role::Equality => w.y[idx] += ad * w.dy[idx],
            Role::Sides { upper, lower } => {
                if upper {
                    w.su[idx] += ap * w.dsu[idx];
                    w.zu[idx] += ad * w.dzu[idx];
                }
                if lower {
                    w.sl[idx] += ap * w.dsl[idx];
                    w.zl[idx] += ad * w.dzl[idx];
                }
            }
        }
    }
}

/// Runs the interior-point method on the scaled copy of `d`. On return `x` and the
/// multipliers hold the last iterate on the original problem; `Solved` means that iterate met
/// `tgt` (the caller checks again).
#[inline(always)]
pub(crate) fn solve<A: Arch>(
    arch: A,
    d: &ProblemData,
    w: &mut IpmWorkspace,
    tgt: Targets,
    max_iter: usize,
    deadline: Option<Instant>,
) -> IpmReport {
    let mut rep = IpmReport {
        status: SolveStatus::MaxIterations,
        iterations: 0,
    };
    w.q.scale(d);
    if !initial_point(arch, d, w) {
        rep.status = SolveStatus::NumericalError;
        w.unscale(d);
        return rep;
    }
    let (mut rho, mut delta) = (RHO_INIT, DELTA_INIT);
    let mut stalls = 0;
    for it in 1..=max_iter {
        rep.iterations = it;
        let st = evaluate(arch, d, w);
        if !(st.primal.is_finite() && st.dual.is_finite() && st.mu.is_finite()) {
            rep.status = SolveStatus::NumericalError;
            break;
        }
        let e = &tgt.eps;
        if st.primal <= tgt.primal
            && st.dual <= e.dual_abs + e.dual_rel * st.dual_scale
            && st.gap <= e.gap_abs + e.gap_rel * st.gap_scale
        {
            rep.status = SolveStatus::Solved;
            break;
        }
        if deadline.is_some_and(|dl| Instant::now() >= dl) {
            rep.status = SolveStatus::TimeLimit;
            break;
        }
        let mut factored = false;
        for _ in 0..REG_RETRIES {
            weights(d, w, delta);
            if factor(arch, w, rho) {
                factored = true;
                break;
            }
            rho *= REG_GROWTH;
            delta *= REG_GROWTH;
        }
        if !factored {
            rep.status = SolveStatus::NumericalError;
            break;
        }
        direction(arch, d, w, rho, delta, 0.0, false);
        let sigma_mu = centring(d, w, st.mu);
        direction(arch, d, w, rho, delta, sigma_mu, true);
        let (ap, ad) = max_steps(d, w);
        let (ap, ad) = ((TO_BOUNDARY * ap).min(1.0), (TO_BOUNDARY * ad).min(1.0));
        step(d, w, ap, ad);
        // The proximal weights follow μ down (PIQP's rule), never below RHO_MIN, DELTA_MIN.
        let mu = st.mu.max(0.0);
        let decay = 1.0 - 0.95 * ap.min(ad);
        rho = (rho * decay).min(mu).max(RHO_MIN);
        delta = (delta * decay).min(mu).max(DELTA_MIN);
        stalls = if ap.max(ad) < TINY_STEP {
            stalls + 1
        } else {
            0
        };
        if stalls >= STALL_LIMIT {
            rep.status = SolveStatus::NumericalError;
            break;
        }
    }
    w.unscale(d);
    rep
}
