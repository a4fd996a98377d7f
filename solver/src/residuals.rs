//! KKT residuals of a candidate solution, shared by both methods (Clarabel `residuals.rs`).
// Numeric kernels index several arrays in lockstep; iterator chains would hide the formulas.
#![allow(clippy::needless_range_loop)]
use crate::linalg::vecops::{axpy, axpy4, dot, dot4, norm_inf_v};
use crate::linalg::Arch;
use crate::problem::{Kind, ProblemData};

/// Residuals and objective of $(x, y)$.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Residuals {
    pub objective: f64,
    pub primal: f64,
    pub dual: f64,
    pub complementarity: f64,
    /// $x^\top H x$, $g^\top x$ and $\sum_i b_i(y_i) y_i$ (the side each multiplier's sign
    /// attaches to; infinite for a multiplier on an infinite side): the duality gap's terms.
    pub xhx: f64,
    pub gx: f64,
    pub by: f64,
}

impl Residuals {
    /// qpsolvers' duality gap $|x^\top H x + g^\top x + \sum_i b_i y_i|$ (NaN counts as
    /// infinite).
    #[inline(always)]
    pub(crate) fn gap(&self) -> f64 {
        let g = (self.xhx + self.gx + self.by).abs();
        if g.is_nan() {
            f64::INFINITY
        } else {
            g
        }
    }

    /// Scale of the gap's relative tolerance: $\max(|x^\top H x|, |g^\top x|, |\sum b_i y_i|)$.
    pub(crate) fn gap_scale(&self) -> f64 {
        self.xhx.abs().max(self.gx.abs()).max(self.by.abs())
    }
}

/// $b \cdot y$ for the side `b` that $y$'s sign attaches to (0 for $y = 0$, infinite for a
/// non-zero $y$ on an infinite side).
#[inline(always)]
fn side_term(y: f64, b: f64) -> f64 {
    if y == 0.0 {
        0.0
    } else if b.is_finite() {
        b * y
    } else {
        f64::INFINITY
    }
}

/// Largest violation of any constraint at `x`.
#[inline(always)]
pub(crate) fn primal_residual<A: Arch>(arch: A, d: &ProblemData, x: &[f64]) -> f64 {
    let n = d.n;
    let mut r = 0.0f64;
    for i in 0..d.m_eq {
        // |a_iᵀx − b_i|
        let v = (dot(arch, &d.a_eq[i * n..(i + 1) * n], x) - d.b_eq()[i]).abs();
        r = r.max(v);
    }
    for i in 0..d.m {
        if d.ineq_kind[i] == Kind::Free {
            continue;
        }
        let ax = dot(arch, &d.c[i * n..(i + 1) * n], x);
        r = r.max(d.lo()[i] - ax).max(ax - d.hi()[i]);
    }
    for &j in d.bound_check() {
        r = r.max(d.lb()[j] - x[j]).max(x[j] - d.ub()[j]);
    }
    r
}

/// Objective, stationarity $\|Hx + g + A_{eq}^\top y_{eq} + C^\top y_{ineq} + y_b\|_\infty$ and
/// complementarity; the primal residual is taken from `primal` when the caller has it, else
/// computed. `hx` and `r` are scratch of length `n`. Allocation: none.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn kkt_residuals<A: Arch>(
    arch: A,
    d: &ProblemData,
    x: &[f64],
    y_eq: &[f64],
    y_ineq: &[f64],
    y_b: &[f64],
    hx: &mut [f64],
    r: &mut [f64],
    primal: Option<f64>,
) -> Residuals {
    let n = d.n;
    // hx = H x
    d.hessian_mul(arch, x, hx);
    // objective = ½ xᵀHx + gᵀx
    let (xhx, gx) = (dot(arch, x, hx), dot(arch, &d.g, x));
    let objective = 0.5 * xhx + gx;
    // r = Hx + g + Aᵀy
    for j in 0..n {
        r[j] = hx[j] + d.g[j] + y_b[j];
    }
    let mut compl = 0.0f64;
    let mut by = 0.0f64;
    for i in 0..d.m_eq {
        if y_eq[i] != 0.0 {
            let row = &d.a_eq[i * n..(i + 1) * n];
            axpy(arch, y_eq[i], row, r);
            compl = compl.max((y_eq[i] * (dot(arch, row, x) - d.b_eq()[i])).abs());
            by += side_term(y_eq[i], d.b_eq()[i]);
        }
    }
    for i in 0..d.m {
        let y = y_ineq[i];
        if y != 0.0 {
            let row = &d.c[i * n..(i + 1) * n];
            axpy(arch, y, row, r);
            let b = if y > 0.0 { d.hi()[i] } else { d.lo()[i] };
            by += side_term(y, b);
            let gap = if b.is_finite() {
                dot(arch, row, x) - b
            } else {
                // a multiplier on an infinite side should be zero: count |y| itself
                1.0
            };
            compl = compl.max((y * gap).abs());
        }
    }
    for j in 0..n {
        let y = y_b[j];
        if y != 0.0 {
            let b = if y > 0.0 { d.ub()[j] } else { d.lb()[j] };
            by += side_term(y, b);
            let gap = if b.is_finite() {
                x[j] - b
            } else {
                // a multiplier on an infinite side should be zero: count |y| itself
                1.0
            };
            compl = compl.max((y * gap).abs());
        }
    }
    let primal = match primal {
        Some(p) => p,
        None => primal_residual(arch, d, x),
    };
    Residuals {
        objective,
        primal,
        dual: norm_inf_v(arch, r),
        complementarity: compl,
        xhx,
        gx,
        by,
    }
}

/// `m.max(v)` for a non-NaN `m` (the result keeps `m` when `v` is NaN, as `f64::max` does) in
/// one compare-select, without `f64::max`'s test of `m` for NaN.
#[inline(always)]
fn max_nan_keeps(m: f64, v: f64) -> f64 {
    if v > m {
        v
    } else {
        m
    }
}

/// As [`kkt_residuals`] for a solution whose only non-zero multipliers are those of the
/// working set (`cons[p]` with multiplier `ys[p]`; `bound_pos` lists the positions that are
/// simple bounds, `row_pos` the others): costs $n^2 + k n$ instead of a pass over every
/// constraint.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn kkt_residuals_active<A: Arch>(
    arch: A,
    d: &ProblemData,
    x: &[f64],
    cons: &[usize],
    ys: &[f64],
    bound_pos: &[usize],
    row_pos: &[usize],
    hx: &mut [f64],
    r: &mut [f64],
    primal: f64,
) -> Residuals {
    let n = d.n;
    let (x, hx, r, g) = (&x[..n], &mut hx[..n], &mut r[..n], &d.g[..n]);
    // hx = H x ; objective = ½ xᵀHx + gᵀx
    d.hessian_mul(arch, x, hx);
    let (xhx, gx) = (dot(arch, x, hx), dot(arch, g, x));
    let objective = 0.5 * xhx + gx;
    // r = Hx + g + Σ_W y_i a_i
    for ((r, h), g) in r.iter_mut().zip(hx.iter()).zip(g) {
        *r = h + g;
    }
    let mut compl = 0.0f64;
    let mut by = 0.0f64;
    let base = d.m_eq + d.m;
    for &pos in bound_pos {
        let idx = cons[pos];
        let y = ys[pos];
        let j = idx - base;
        r[j] += y;
        // the side y's sign is attached to (a zero y adds nothing)
        let (lo, hi) = (d.lo_all[idx], d.hi_all[idx]);
        let b = if y > 0.0 { hi } else { lo };
        if y != 0.0 {
            compl = max_nan_keeps(compl, (y * (x[j] - b)).abs());
            by += side_term(y, b);
        }
    }
    // Rows of A_eq and C go four at a time (one pass over r and x for four rows).
    let row = |idx: usize| -> &[f64] {
        if idx < d.m_eq {
            &d.a_eq[idx * n..(idx + 1) * n]
        } else {
            let i = idx - d.m_eq;
            &d.c[i * n..(i + 1) * n]
        }
    };
    let side = |idx: usize, y: f64| {
        let (lo, hi) = (d.lo_all[idx], d.hi_all[idx]);
        if y > 0.0 {
            hi
        } else {
            lo
        }
    };
    let mut chunks = row_pos.chunks_exact(4);
    for p in &mut chunks {
        let idx = [cons[p[0]], cons[p[1]], cons[p[2]], cons[p[3]]];
        let yq = [ys[p[0]], ys[p[1]], ys[p[2]], ys[p[3]]];
        let rows = [row(idx[0]), row(idx[1]), row(idx[2]), row(idx[3])];
        axpy4(arch, yq, rows[0], rows[1], rows[2], rows[3], r);
        let ax = dot4(arch, rows[0], rows[1], rows[2], rows[3], x);
        for q in 0..4 {
            if yq[q] != 0.0 {
                let b = side(idx[q], yq[q]);
                compl = max_nan_keeps(compl, (yq[q] * (ax[q] - b)).abs());
                by += side_term(yq[q], b);
            }
        }
    }
    for &pos in chunks.remainder() {
        let (idx, y) = (cons[pos], ys[pos]);
        let rw = row(idx);
        axpy(arch, y, rw, r);
        if y != 0.0 {
            let b = side(idx, y);
            compl = max_nan_keeps(compl, (y * (dot(arch, rw, x) - b)).abs());
            by += side_term(y, b);
        }
    }
    Residuals {
        objective,
        primal,
        dual: norm_inf_v(arch, r),
        complementarity: compl,
        xhx,
        gx,
        by,
    }
}
