//! Dual active-set method on the least-distance form of the QP (after Arnström, Bemporad &
//! Axehill 2022, "A dual active-set solver for embedded quadratic programming using recursive
//! LDLᵀ updates", the DAQP method; written anew).
//!
//! With $H + \varepsilon I = L L^\top$, $v = L^{-1} g$ and $u = L^\top x + v$, the QP becomes
//! $\min \frac12 \|u\|^2$ s.t. $\tilde m_i^\top u \le \tilde d_i$. Its dual is solved by an
//! active-set method whose iterate $\lambda \ge 0$ stays dual feasible: constraints enter when
//! they are violated at the current primal point $x = L^{-\top}(u - v)$, $u = -\tilde M_W^\top
//! \lambda$, and leave when the step to the equality-constrained optimum $\lambda^*$ of the
//! working set would make a multiplier negative. A linearly dependent constraint that must
//! enter makes the dual unbounded (the QP is infeasible) unless a step along the null direction
//! lets another constraint leave first. Equalities enter first and never leave; a semidefinite
//! $H$ is handled by proximal rounds $g \leftarrow g - \varepsilon x_k$ that reuse the
//! factorisation and the working set.
#![allow(non_snake_case)]
// Numeric kernels index several arrays in lockstep; iterator chains would hide the formulas.
#![allow(clippy::needless_range_loop)]

pub(crate) mod factor;
pub(crate) mod working_set;

use crate::linalg::aligned::AVec;
use crate::linalg::triangular::{backward_solve, forward_solve};
use crate::linalg::vecops::{dot, dot4, norm_inf, trmv};
use crate::linalg::Arch;
use crate::problem::{Con, Kind, ProblemData};
use crate::settings::QpSettings;
use crate::status::SolveStatus;
use factor::HessianFactor;
use std::time::Instant;
use working_set::{WorkingSet, NONE};

/// Iteration and time budget of one solve.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Budget {
    pub iter: usize,
    pub max: usize,
    pub deadline: Option<Instant>,
}

impl Budget {
    #[inline]
    fn timed_out(&self) -> bool {
        match self.deadline {
            Some(d) => Instant::now() >= d,
            None => false,
        }
    }
}

/// Workspace of the active-set method, sized at set-up.
#[derive(Clone, Debug)]
pub(crate) struct ActiveSetWorkspace {
    pub ws: WorkingSet,
    /// $v = L^{-1} g_{\mathrm{eff}}$.
    pub v: AVec,
    pub u: AVec,
    /// Current primal point.
    pub x: AVec,
    /// Proximal centre $x_k$.
    pub x_prox: AVec,
    pub dx_prev: AVec,
    pub q: AVec,
    /// $Cx$ (scratch of the scan, length $m$).
    pub cx: AVec,
    /// The working set's rows match the current factor and constraint rows.
    pub rows_valid: bool,
    /// A constraint changed between equality and inequality (or zero and non-zero): the
    /// working set must be rebuilt.
    pub structure_changed: bool,
    /// The working set holds the previous solve's final active set.
    pub have_warm: bool,
    /// `warm_*` hold a guess given by the caller (or by ADMM) for the next solve.
    pub guess_pending: bool,
    pub warm_con: Vec<usize>,
    pub warm_sign: Vec<f64>,
    pub warm_lambda: Vec<f64>,
    pub warm_len: usize,
    /// `x_prox` holds a point to start the proximal rounds from.
    pub have_x: bool,
    /// [`ProblemData::kind_epoch`] when the working set's sides were last checked against the
    /// constraint kinds (a warm solve skips the check while it is unchanged).
    pub kind_epoch: u64,
    /// After a `PrimalInfeasible` report: the Farkas multipliers that prove it, by constraint
    /// index (checked by the caller, [`crate::certificate`]).
    pub cert: AVec,
}

impl ActiveSetWorkspace {
    pub(crate) fn new(n: usize, m: usize, n_con: usize) -> Self {
        let cap = n.max(1);
        Self {
            ws: WorkingSet::new(n, n_con),
            cx: AVec::filled(0.0, m),
            v: AVec::filled(0.0, n),
            u: AVec::filled(0.0, n),
            x: AVec::filled(0.0, n),
            x_prox: AVec::filled(0.0, n),
            dx_prev: AVec::filled(0.0, n),
            q: AVec::filled(0.0, n),
            rows_valid: false,
            structure_changed: true,
            have_warm: false,
            guess_pending: false,
            warm_con: vec![0; cap],
            warm_sign: vec![0.0; cap],
            warm_lambda: vec![0.0; cap],
            warm_len: 0,
            have_x: false,
            kind_epoch: u64::MAX,
            cert: AVec::filled(0.0, n_con),
        }
    }

    /// Records a guess of the active set for the next solve (at most `n` entries are kept).
    pub(crate) fn push_guess(&mut self, idx: usize, sign: f64, lambda: f64) {
        if self.warm_len < self.warm_con.len() {
            self.warm_con[self.warm_len] = idx;
            self.warm_sign[self.warm_len] = sign;
            self.warm_lambda[self.warm_len] = lambda;
            self.warm_len += 1;
        }
    }
}

/// What [`solve`] found.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Report {
    pub status: SolveStatus,
    pub prox_rounds: usize,
    pub warm_started: bool,
    pub reused: bool,
    pub max_viol: f64,
}

enum Ldp {
    Optimal(f64),
    Infeasible,
    MaxIter,
    Cycling,
    TimeLimit,
    Numerical,
}

/// Zero rows whose bounds exclude zero make the problem infeasible before anything else (the
/// certificate, in `cert`, is that row alone).
fn trivially_infeasible(d: &ProblemData, s: &QpSettings, cert: &mut [f64]) -> bool {
    if d.n_zero_rows == 0 {
        return false;
    }
    for i in 0..d.m_eq {
        if d.eq_kind[i] == Kind::Zero && d.b_eq()[i].abs() > s.primal_tol {
            cert.fill(0.0);
            cert[i] = -d.b_eq()[i].signum();
            return true;
        }
    }
    for i in 0..d.m {
        if d.ineq_kind[i] == Kind::Zero && (d.lo()[i] > s.primal_tol || d.hi()[i] < -s.primal_tol) {
            cert.fill(0.0);
            cert[d.m_eq + i] = if d.lo()[i] > s.primal_tol { -1.0 } else { 1.0 };
            return true;
        }
    }
    false
}

/// The Farkas multipliers of a dependent constraint `idx` (side `sign`) that must enter while
/// no working-set multiplier blocks the null direction $p$: $y_{idx} = s$, $y_{W_i} = s_i p_i$
/// ($M̃_W^\top p = -m̃_j$ is $A^\top y = 0$).
fn record_certificate(w: &WorkingSet, idx: usize, sign: f64, cert: &mut [f64]) {
    cert.fill(0.0);
    for i in 0..w.k {
        let p = if w.fixed[i] { w.p[i] } else { w.p[i].max(0.0) };
        cert[w.con[i]] = w.sign[i] * p;
    }
    cert[idx] = sign;
}

/// Adds equality `idx` if it is independent of the working set (else it is redundant).
#[inline(always)]
fn add_equality<A: Arch>(
    arch: A,
    d: &ProblemData,
    f: &HessianFactor,
    s: &QpSettings,
    ws: &mut WorkingSet,
    idx: usize,
) {
    let slot = ws.take_slot();
    let norm2 = ws.compute_row(arch, d, f, idx, 1.0, slot);
    if !ws.try_append(arch, idx, 1.0, true, slot, norm2, s.singular_tol) {
        ws.give_slot(slot);
    }
}

/// Sets up the working set for this solve. Returns (warm started, factorisation reused).
#[inline(always)]
fn prepare<A: Arch>(
    arch: A,
    d: &ProblemData,
    f: &HessianFactor,
    s: &QpSettings,
    w: &mut ActiveSetWorkspace,
) -> (bool, bool) {
    let warm = w.guess_pending || (s.warm_start && w.have_warm);
    if warm && !w.guess_pending && w.rows_valid && !w.structure_changed {
        // Same rows, same factor: keep L D Lᵀ; drop entries whose active side became infinite.
        let ws = &mut w.ws;
        if w.kind_epoch != d.kind_epoch {
            let mut pos = ws.k;
            while pos > 0 {
                pos -= 1;
                if !d.kind(ws.con[pos]).has_side(ws.sign[pos]) {
                    ws.remove(pos);
                }
            }
            w.kind_epoch = d.kind_epoch;
        }
        for pos in 0..ws.k {
            if !ws.fixed[pos] {
                ws.lambda[pos] = ws.lambda[pos].max(0.0);
            }
        }
        w.have_warm = true;
        return (true, true);
    }
    if warm && !w.guess_pending {
        w.warm_len = 0;
        for pos in 0..w.ws.k {
            if !w.ws.fixed[pos] {
                let (c, sg, l) = (w.ws.con[pos], w.ws.sign[pos], w.ws.lambda[pos]);
                w.push_guess(c, sg, l);
            }
        }
    }
    let ws = &mut w.ws;
    ws.clear();
    if d.n_equalities > 0 {
        for i in 0..d.m_eq {
            if d.eq_kind[i] == Kind::Equality {
                add_equality(arch, d, f, s, ws, i);
            }
        }
        for i in 0..d.m {
            if d.ineq_kind[i] == Kind::Equality {
                add_equality(arch, d, f, s, ws, d.m_eq + i);
            }
        }
        for j in 0..d.n {
            if d.bound_kind[j] == Kind::Equality {
                add_equality(arch, d, f, s, ws, d.m_eq + d.m + j);
            }
        }
    }
    if warm {
        for e in 0..w.warm_len {
            let (idx, sign, lambda) = (w.warm_con[e], w.warm_sign[e], w.warm_lambda[e]);
            if idx >= d.n_con() {
                continue;
            }
            let kind = d.kind(idx);
            if !kind.has_side(sign) || kind == Kind::Equality || ws.pos_of[idx] != NONE {
                continue;
            }
            let slot = ws.take_slot();
            let norm2 = ws.compute_row(arch, d, f, idx, sign, slot);
            if ws.try_append(arch, idx, sign, false, slot, norm2, s.singular_tol) {
                ws.lambda[ws.k - 1] = lambda.max(0.0);
            } else {
                ws.give_slot(slot);
            }
        }
    }
    w.kind_epoch = d.kind_epoch;
    w.guess_pending = false;
    w.rows_valid = true;
    w.structure_changed = false;
    w.have_warm = true;
    (warm, false)
}

/// The most violated constraint outside the working set, and the largest violation overall.
struct Scan {
    max_viol: f64,
    cand: usize,
    sign: f64,
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn consider(
    sc: &mut Scan,
    best: &mut f64,
    in_ws: bool,
    viol: f64,
    bound: f64,
    inv_norm: f64,
    tol: f64,
    idx: usize,
    sign: f64,
) {
    if viol > sc.max_viol {
        sc.max_viol = viol;
    }
    if !in_ws && viol > tol * bound.abs().max(1.0) {
        let score = viol * inv_norm;
        if score > *best {
            *best = score;
            sc.cand = idx;
            sc.sign = sign;
        }
    }
}

#[inline(always)]
fn consider_row(
    sc: &mut Scan,
    best: &mut f64,
    d: &ProblemData,
    ws: &WorkingSet,
    tol: f64,
    i: usize,
    ax: f64,
) {
    let (lo, hi) = (d.lo()[i], d.hi()[i]);
    // Branch-free violation of the nearer side (an infinite side gives −∞); the rare
    // violated row takes the branch.
    let (vh, vl) = (ax - hi, lo - ax);
    let upper = vh > vl;
    let viol = if upper { vh } else { vl };
    sc.max_viol = if viol > sc.max_viol {
        viol
    } else {
        sc.max_viol
    };
    let bound = if upper { hi } else { lo };
    if viol > tol * bound.abs().max(1.0) {
        let idx = d.m_eq + i;
        if ws.pos_of[idx] == NONE {
            let score = viol * d.c_inv_norm[i];
            if score > *best {
                *best = score;
                sc.cand = idx;
                sc.sign = if upper { 1.0 } else { -1.0 };
            }
        }
    }
}

/// The candidate test of [`consider_row`] for a row already known to be violated beyond its
/// tolerance: `idx` enters if it is outside the working set and scores best so far.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn candidate(
    sc: &mut Scan,
    best: &mut f64,
    ws: &WorkingSet,
    idx: usize,
    viol: f64,
    inv_norm: f64,
    upper: bool,
) {
    if ws.pos_of[idx] == NONE {
        let score = viol * inv_norm;
        if score > *best {
            *best = score;
            sc.cand = idx;
            sc.sign = if upper { 1.0 } else { -1.0 };
        }
    }
}

/// [`consider_row`] for every row `i` of `ax` (values $a_i^\top x$, every row checkable: no
/// free or zero rows), constraint `base + i` with bounds `lo[i]`, `hi[i]` and inverse norm
/// `inv_norm[i]` (1 when `None`), four rows per step: the violations, their maximum and the
/// tolerance test are computed lane-wise, and only a step with a row over its tolerance looks
/// at the working set. Same results as the row-by-row form (same order, same ties). For a
/// simple bound ($a = e_j$) the formula is that of [`consider`] since `lo ≤ hi`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn scan_rows<A: Arch>(
    arch: A,
    sc: &mut Scan,
    best: &mut f64,
    ws: &WorkingSet,
    tol: f64,
    ax: &[f64],
    lo: &[f64],
    hi: &[f64],
    inv_norm: Option<&[f64]>,
    base: usize,
) {
    let m = ax.len();
    let (lo, hi) = (&lo[..m], &hi[..m]);
    let inv = |i: usize| inv_norm.map_or(1.0, |v| v[i]);
    let (one, tolv) = (arch.splat(1.0), arch.splat(tol));
    let mut mv = arch.splat(sc.max_viol);
    let mut i = 0;
    while i + 4 <= m {
        // SAFETY: i + 4 <= m and the three slices have length m.
        let (a, l, h) = unsafe {
            (
                arch.load_ptr(ax.as_ptr().add(i)),
                arch.load_ptr(lo.as_ptr().add(i)),
                arch.load_ptr(hi.as_ptr().add(i)),
            )
        };
        let (vh, vl) = (arch.vsub(a, h), arch.vsub(l, a));
        let viol = arch.vmax(vh, vl);
        mv = arch.vmax(viol, mv);
        // tol · max(|bound of the nearer side|, 1)
        let bound = arch.vsel_gt(vh, vl, h, l);
        let thr = arch.vmul(tolv, arch.vmax(arch.vabs(bound), one));
        let hit = arch.mask_gt(viol, thr);
        if hit != 0 {
            for q in 0..4 {
                if hit & (1 << q) != 0 {
                    let r = i + q;
                    let (vh, vl) = (ax[r] - hi[r], lo[r] - ax[r]);
                    let upper = vh > vl;
                    let viol = if upper { vh } else { vl };
                    candidate(sc, best, ws, base + r, viol, inv(r), upper);
                }
            }
        }
        i += 4;
    }
    sc.max_viol = arch.hmax(mv);
    while i < m {
        let (vh, vl) = (ax[i] - hi[i], lo[i] - ax[i]);
        let upper = vh > vl;
        let viol = if upper { vh } else { vl };
        if viol > sc.max_viol {
            sc.max_viol = viol;
        }
        let bound = if upper { hi[i] } else { lo[i] };
        if viol > tol * bound.abs().max(1.0) {
            candidate(sc, best, ws, base + i, viol, inv(i), upper);
        }
        i += 1;
    }
}

/// Scans every constraint at `x` (`cx`: scratch of length $m$). With `bland`, returns the first violated one (smallest
/// index) instead of the most violated (anti-cycling).
#[inline(always)]
fn primal_scan<A: Arch>(
    arch: A,
    d: &ProblemData,
    ws: &WorkingSet,
    x: &[f64],
    cx: &mut [f64],
    tol: f64,
    bland: bool,
) -> Scan {
    let n = d.n;
    let mut sc = Scan {
        max_viol: 0.0,
        cand: NONE,
        sign: 0.0,
    };
    let mut best = 0.0f64;
    for i in 0..d.m_eq {
        if d.eq_kind[i] == Kind::Zero {
            continue;
        }
        // r = a_iᵀx − b_i
        let r = dot(arch, &d.a_eq[i * n..(i + 1) * n], x) - d.b_eq()[i];
        let sign = if r > 0.0 { 1.0 } else { -1.0 };
        consider(
            &mut sc,
            &mut best,
            ws.pos_of[i] != NONE,
            r.abs(),
            d.b_eq()[i],
            d.eq_inv_norm[i],
            tol,
            i,
            sign,
        );
        if bland && sc.cand != NONE {
            return sc;
        }
    }
    let rows = d.ineq_check();
    if !bland && rows.len() == d.m {
        // Every row is checked: Cx in one column-major pass, then the vectorised test.
        crate::linalg::vecops::gemv_col_sched(arch, &d.c_col, &d.c_sched, &d.c_sched_ptr, x, cx);
        let inv = Some(&d.c_inv_norm[..]);
        scan_rows(
            arch,
            &mut sc,
            &mut best,
            ws,
            tol,
            cx,
            d.lo(),
            d.hi(),
            inv,
            d.m_eq,
        );
    } else if 2 * rows.len() >= d.m {
        // Most rows are checked: Cx for every row in one column-major pass.
        crate::linalg::vecops::gemv_col(arch, &d.c_col, x, cx);
        for &i in rows {
            consider_row(&mut sc, &mut best, d, ws, tol, i, cx[i]);
            if bland && sc.cand != NONE {
                return sc;
            }
        }
    } else {
        let mut t = 0;
        while t + 4 <= rows.len() {
            let (i0, i1, i2, i3) = (rows[t], rows[t + 1], rows[t + 2], rows[t + 3]);
            // Cx for four rows, sharing the loads of x
            let ax = dot4(
                arch,
                &d.c[i0 * n..(i0 + 1) * n],
                &d.c[i1 * n..(i1 + 1) * n],
                &d.c[i2 * n..(i2 + 1) * n],
                &d.c[i3 * n..(i3 + 1) * n],
                x,
            );
            consider_row(&mut sc, &mut best, d, ws, tol, i0, ax[0]);
            consider_row(&mut sc, &mut best, d, ws, tol, i1, ax[1]);
            consider_row(&mut sc, &mut best, d, ws, tol, i2, ax[2]);
            consider_row(&mut sc, &mut best, d, ws, tol, i3, ax[3]);
            if bland && sc.cand != NONE {
                return sc;
            }
            t += 4;
        }
        while t < rows.len() {
            let i = rows[t];
            let ax = dot(arch, &d.c[i * n..(i + 1) * n], x);
            consider_row(&mut sc, &mut best, d, ws, tol, i, ax);
            if bland && sc.cand != NONE {
                return sc;
            }
            t += 1;
        }
    }
    let base = d.m_eq + d.m;
    if !bland && d.bound_check().len() == n {
        scan_rows(
            arch,
            &mut sc,
            &mut best,
            ws,
            tol,
            x,
            d.lb(),
            d.ub(),
            None,
            base,
        );
        return sc;
    }
    for &j in d.bound_check() {
        let idx = base + j;
        let xj = x[j];
        if xj > d.ub()[j] {
            consider(
                &mut sc,
                &mut best,
                ws.pos_of[idx] != NONE,
                xj - d.ub()[j],
                d.ub()[j],
                1.0,
                tol,
                idx,
                1.0,
            );
        } else if xj < d.lb()[j] {
            consider(
                &mut sc,
                &mut best,
                ws.pos_of[idx] != NONE,
                d.lb()[j] - xj,
                d.lb()[j],
                1.0,
                tol,
                idx,
                -1.0,
            );
        }
        if bland && sc.cand != NONE {
            return sc;
        }
    }
    sc
}

/// $x = L^{-\top}(u - v)$ with $u = -\tilde M_W^\top \lambda$.
#[inline(always)]
fn primal_point<A: Arch>(arch: A, f: &HessianFactor, w: &mut ActiveSetWorkspace) {
    w.ws.primal_u(arch, &mut w.u);
    if f.inverse_valid {
        // x = L⁻ᵀ (u − v) as a product with the cached inverse
        for (u, v) in w.u.iter_mut().zip(&w.v) {
            *u -= v;
        }
        trmv(arch, &f.linv_t, f.ld, false, &w.u, &mut w.x);
        return;
    }
    for ((x, u), v) in w.x.iter_mut().zip(&w.u).zip(&w.v) {
        *x = u - v;
    }
    backward_solve(arch, &f.l, f.ld, f.n, &f.inv_diag, &mut w.x);
}

/// The dual active-set iterations for the current $v$ (and offsets $\tilde d$ of the working
/// set), from the current dual-feasible $\lambda$.
#[inline(always)]
fn ldp<A: Arch>(
    arch: A,
    d: &ProblemData,
    f: &HessianFactor,
    s: &QpSettings,
    w: &mut ActiveSetWorkspace,
    budget: &mut Budget,
) -> Ldp {
    let stall_limit = 2 * d.n + 20;
    let mut stall = 0usize;
    let mut bland = false;
    loop {
        if budget.iter >= budget.max {
            return if bland { Ldp::Cycling } else { Ldp::MaxIter };
        }
        if budget.timed_out() {
            return Ldp::TimeLimit;
        }
        budget.iter += 1;
        let ws = &mut w.ws;
        // λ* = −G⁻¹ d̃
        ws.trial_multipliers(arch);
        let k = ws.k;
        if !ws.lambda_star[..k].iter().all(|v| v.is_finite()) {
            return Ldp::Numerical;
        }
        // Ratio test: the first inequality multiplier to reach zero on the way to λ*.
        let mut alpha = f64::INFINITY;
        let mut blk = NONE;
        for i in 0..k {
            let ls = ws.lambda_star[i];
            if ws.fixed[i] || ls >= -s.multiplier_tol {
                continue;
            }
            let li = ws.lambda[i].max(0.0);
            let t = li / (li - ls);
            if t < alpha || (bland && t == alpha && ws.con[i] < ws.con[blk]) {
                alpha = t;
                blk = i;
            }
        }
        if blk != NONE {
            // λ ← λ + α (λ* − λ), then the blocking constraint leaves.
            for i in 0..k {
                ws.lambda[i] += alpha * (ws.lambda_star[i] - ws.lambda[i]);
            }
            ws.lambda[blk] = 0.0;
            stall = if alpha <= 1e-14 { stall + 1 } else { 0 };
            ws.remove(blk);
            continue;
        }
        ws.lambda[..k].copy_from_slice(&ws.lambda_star[..k]);
        primal_point(arch, f, w);
        let ws = &mut w.ws;
        let scan = primal_scan(arch, d, ws, &w.x, &mut w.cx, s.primal_tol, bland);
        if scan.cand == NONE {
            return Ldp::Optimal(scan.max_viol);
        }
        if stall > stall_limit {
            bland = true;
        }
        // The most violated constraint enters.
        let (idx, sign) = (scan.cand, scan.sign);
        let fixed = d.kind(idx) == Kind::Equality;
        let slot = ws.take_slot();
        let norm2 = ws.compute_row(arch, d, f, idx, sign, slot);
        let mut lambda_j = 0.0;
        while !ws.try_append(arch, idx, sign, fixed, slot, norm2, s.singular_tol) {
            // m̃_j is dependent on the working set: move along p (M̃ᵀp = −m̃_j, λ_j grows) until
            // an inequality multiplier reaches zero; none → the dual is unbounded.
            ws.singular_direction(arch);
            let k = ws.k;
            let mut t = f64::INFINITY;
            let mut blk = NONE;
            for i in 0..k {
                let p = ws.p[i];
                if ws.fixed[i] || p >= -1e-12 {
                    continue;
                }
                let r = ws.lambda[i].max(0.0) / -p;
                if r < t || (bland && r == t && ws.con[i] < ws.con[blk]) {
                    t = r;
                    blk = i;
                }
            }
            if blk == NONE {
                record_certificate(ws, idx, sign, &mut w.cert);
                ws.give_slot(slot);
                return Ldp::Infeasible;
            }
            for i in 0..k {
                ws.lambda[i] += t * ws.p[i];
            }
            ws.lambda[blk] = 0.0;
            lambda_j += t;
            stall = if t <= 1e-14 { stall + 1 } else { 0 };
            ws.remove(blk);
        }
        let pos = ws.k - 1;
        ws.lambda[pos] = lambda_j;
        ws.dt[pos] = ws.offset(arch, d, pos, &w.v);
    }
}

/// $v = L^{-1} g_{\mathrm{eff}}$ and the offsets $\tilde d$ of the whole working set.
#[inline(always)]
fn load_linear_term<A: Arch>(
    arch: A,
    d: &ProblemData,
    f: &HessianFactor,
    w: &mut ActiveSetWorkspace,
) {
    let eps = f.eps;
    if f.inverse_valid {
        // v = L⁻¹ g_eff as a product with the cached inverse
        let g = if eps > 0.0 {
            for ((q, g), xp) in w.q.iter_mut().zip(&d.g).zip(&w.x_prox) {
                *q = g - eps * xp;
            }
            &w.q
        } else {
            &d.g
        };
        trmv(arch, &f.linv, f.ld, true, g, &mut w.v);
    } else {
        if eps > 0.0 {
            // g_eff = g − ε x_k
            for ((v, g), xp) in w.v.iter_mut().zip(&d.g).zip(&w.x_prox) {
                *v = g - eps * xp;
            }
        } else {
            w.v.copy_from_slice(&d.g);
        }
        forward_solve(arch, &f.l, f.ld, f.n, &f.inv_diag, &mut w.v, 0);
    }
    w.ws.all_offsets(arch, d, &w.v);
}

/// Does `dir` certify unboundedness: $H\,dir \approx 0$, $g^\top dir < 0$, and $dir$ a
/// recession direction of every constraint?
#[inline(always)]
pub(crate) fn is_unbounded_ray<A: Arch>(
    arch: A,
    d: &ProblemData,
    dir: &[f64],
    hd: &mut [f64],
) -> bool {
    let n = d.n;
    let dn = norm_inf(dir);
    if !(dn > 0.0) {
        return false;
    }
    let hscale = d.h.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    crate::linalg::triangular::symv(arch, &d.h, n, dir, hd);
    if norm_inf(hd) > 1e-7 * hscale * dn {
        return false;
    }
    let gn = norm_inf(&d.g).max(1e-300);
    if !(dot(arch, &d.g, dir) < -1e-9 * gn * dn) {
        return false;
    }
    let tol = 1e-7 * dn;
    for i in 0..d.m_eq {
        let row = &d.a_eq[i * n..(i + 1) * n];
        if dot(arch, row, dir).abs() > tol * (1.0 + norm_inf(row)) {
            return false;
        }
    }
    for &i in d.ineq_check() {
        let row = &d.c[i * n..(i + 1) * n];
        let a = dot(arch, row, dir);
        let t = tol * (1.0 + norm_inf(row));
        if (d.hi()[i].is_finite() && a > t) || (d.lo()[i].is_finite() && a < -t) {
            return false;
        }
    }
    for &j in d.bound_check() {
        if (d.ub()[j].is_finite() && dir[j] > tol) || (d.lb()[j].is_finite() && dir[j] < -tol) {
            return false;
        }
    }
    true
}

/// Runs the active-set method (with proximal rounds when $\varepsilon > 0$). On `Solved`,
/// `w.x` and the working set hold the solution.
#[inline(always)]
pub(crate) fn solve<A: Arch>(
    arch: A,
    d: &ProblemData,
    f: &HessianFactor,
    s: &QpSettings,
    w: &mut ActiveSetWorkspace,
    budget: &mut Budget,
) -> Report {
    let mut rep = Report::default();
    if trivially_infeasible(d, s, &mut w.cert) {
        rep.status = SolveStatus::PrimalInfeasible;
        return rep;
    }
    let (warm, reused) = prepare(arch, d, f, s, w);
    rep.warm_started = warm;
    rep.reused = reused;
    let eps = f.eps;
    if eps > 0.0 && !(w.have_x && (s.warm_start || warm)) {
        w.x_prox.fill(0.0);
    }
    let gscale = d.g_scale;
    let mut same_step = 0usize;
    loop {
        rep.prox_rounds += 1;
        load_linear_term(arch, d, f, w);
        match ldp(arch, d, f, s, w, budget) {
            Ldp::Optimal(mv) => rep.max_viol = mv,
            other => {
                rep.status = match other {
                    Ldp::Infeasible => SolveStatus::PrimalInfeasible,
                    Ldp::MaxIter => SolveStatus::MaxIterations,
                    Ldp::Cycling => SolveStatus::Cycling,
                    Ldp::TimeLimit => SolveStatus::TimeLimit,
                    _ => SolveStatus::NumericalError,
                };
                return rep;
            }
        }
        if eps == 0.0 {
            break;
        }
        // The original problem's stationarity residual is ε (x_k − x).
        let mut step = 0.0f64;
        let mut change = 0.0f64;
        for j in 0..d.n {
            let dx = w.x[j] - w.x_prox[j];
            step = step.max(dx.abs());
            change = change.max((dx - w.dx_prev[j]).abs());
            w.dx_prev[j] = dx;
        }
        // A decade below the tolerance, so that the refined residual lands well inside it.
        if eps * step <= 0.1 * s.dual_target(gscale) {
            // x_prox stays the centre of the last subproblem (the refinement needs it).
            break;
        }
        w.x_prox.copy_from_slice(&w.x);
        w.have_x = true;
        // The same step again and again: test it as a ray of unboundedness.
        same_step = if change <= 1e-9 * step {
            same_step + 1
        } else {
            0
        };
        if same_step >= 2 && is_unbounded_ray(arch, d, &w.dx_prev, &mut w.q) {
            rep.status = SolveStatus::DualInfeasible;
            return rep;
        }
        if budget.iter >= budget.max {
            rep.status = SolveStatus::MaxIterations;
            return rep;
        }
        if budget.timed_out() {
            rep.status = SolveStatus::TimeLimit;
            return rep;
        }
    }
    w.have_x = true;
    rep.status = SolveStatus::Solved;
    rep
}

/// One step of iterative refinement of $(x, \lambda)$ on the working set's KKT system, for a
/// strictly convex $H$: with $r_x = Hx + g + A_W^\top y$ (in `r`), $q = L^{-1} r_x$,
/// $G\,\delta\lambda = s \circ (A_W x - b_W) - \tilde M_W q$ and
/// $\delta x = -L^{-\top}(q + \tilde M_W^\top \delta\lambda)$.
#[inline(always)]
pub(crate) fn refine<A: Arch>(
    arch: A,
    d: &ProblemData,
    f: &HessianFactor,
    w: &mut ActiveSetWorkspace,
    r: &[f64],
) {
    let n = d.n;
    w.q.copy_from_slice(&r[..n]);
    forward_solve(arch, &f.l, f.ld, n, &f.inv_diag, &mut w.q, 0);
    let ws = &mut w.ws;
    let k = ws.k;
    let mut z = std::mem::take(&mut ws.lambda_star);
    for pos in 0..k {
        let idx = ws.con[pos];
        let sgn = ws.sign[pos];
        let ax = match d.con(idx) {
            Con::Eq(i) => dot(arch, &d.a_eq[i * n..(i + 1) * n], &w.x),
            Con::Ineq(i) => dot(arch, &d.c[i * n..(i + 1) * n], &w.x),
            Con::Bound(j) => w.x[j],
        };
        let (row, st) = ws.row(pos);
        // rhs_i = s_i (a_iᵀx − b_i) − m̃_iᵀ q
        z[pos] = sgn * (ax - d.side_bound(idx, sgn)) - dot(arch, &row[st..], &w.q[st..]);
    }
    ws.solve_gram(arch, &mut z);
    // q ← q + M̃ᵀ δλ ; λ ← λ + δλ
    for pos in 0..k {
        let (row, st) = ws.row(pos);
        crate::linalg::vecops::axpy(arch, z[pos], &row[st..], &mut w.q[st..]);
        let l = ws.lambda[pos] + z[pos];
        ws.lambda[pos] = if ws.fixed[pos] { l } else { l.max(0.0) };
    }
    ws.lambda_star = z;
    backward_solve(arch, &f.l, f.ld, n, &f.inv_diag, &mut w.q);
    // x ← x − L⁻ᵀ(q + M̃ᵀδλ)
    for (x, dq) in w.x.iter_mut().zip(&w.q) {
        *x -= dq;
    }
}
