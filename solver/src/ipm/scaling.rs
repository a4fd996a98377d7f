//! Ruiz equilibration of the interior point's copy of the problem (as OSQP and PIQP scale
//! theirs): with $x = D\tilde x$, rows scaled by $E$ and the cost by $c$, the scaled problem is
//! $\min \tfrac12 \tilde x^\top (cDHD) \tilde x + (cDg)^\top \tilde x$ s.t.
//! $E A D \tilde x$ within $E\,[lo, hi]$ and $\tilde x$ within $[lb, ub] / D$. Its multipliers
//! map back as $y = E\tilde y / c$ (rows) and $y_b = \tilde y_b / (cD)$ (bounds), its
//! residuals as $r_d = \tilde r_d / (cD)$, $r_{row} = \tilde r / E$, $r_{bound} = D \tilde r$.
// Numeric kernels index several arrays in lockstep; iterator chains would hide the formulas.
#![allow(clippy::needless_range_loop)]

use crate::linalg::aligned::AVec;
use crate::problem::ProblemData;

/// Ruiz passes (each halves the log-spread of the column and row norms).
const RUIZ_PASSES: usize = 25;
/// Norms below this are treated as empty (no scaling of that column or row).
const EMPTY_NORM: f64 = 1e-12;
/// Bound on any single scale factor (and on the cost scale).
const MAX_SCALE: f64 = 1e4;

/// The scaled copy and its scale factors. Sized at set-up; filled by [`ScaledQp::scale`].
#[derive(Clone, Debug)]
pub(crate) struct ScaledQp {
    pub n: usize,
    /// Rows of $A$: equality rows then rows of $C$.
    pub rows: usize,
    /// $cDHD$, full (both triangles), column-major `n×n`.
    pub h: AVec,
    pub g: AVec,
    /// $EAD$, row-major `rows×n`.
    pub a: AVec,
    /// Sides of every constraint by index, scaled (rows by $E$, bounds by $1/D$).
    pub lo: AVec,
    pub hi: AVec,
    /// $D$, $E$, $c$.
    pub d: AVec,
    pub e: AVec,
    pub cost: f64,
    col_norm: AVec,
    row_norm: AVec,
}

impl ScaledQp {
    pub(crate) fn new(n: usize, rows: usize) -> Self {
        let v = |len: usize| AVec::filled(0.0, len);
        Self {
            n,
            rows,
            h: v(n * n),
            g: v(n),
            a: v(rows * n),
            lo: v(rows + n),
            hi: v(rows + n),
            d: AVec::filled(1.0, n),
            e: AVec::filled(1.0, rows),
            cost: 1.0,
            col_norm: v(n),
            row_norm: v(rows),
        }
    }

    /// Copies `p` and equilibrates the copy. Allocation: none.
    pub(crate) fn scale(&mut self, p: &ProblemData) {
        let (n, m_eq) = (self.n, p.m_eq);
        for j in 0..n {
            for i in j..n {
                let v = p.h[j * n + i];
                self.h[j * n + i] = v;
                self.h[i * n + j] = v;
            }
        }
        self.g.copy_from_slice(&p.g);
        self.a[..m_eq * n].copy_from_slice(&p.a_eq[..m_eq * n]);
        self.a[m_eq * n..].copy_from_slice(&p.c[..p.m * n]);
        self.d.fill(1.0);
        self.e.fill(1.0);
        for _ in 0..RUIZ_PASSES {
            if !self.ruiz_pass() {
                break;
            }
        }
        self.scale_cost();
        let rows = self.rows;
        for i in 0..rows + n {
            let f = if i < rows {
                self.e[i]
            } else {
                1.0 / self.d[i - rows]
            };
            self.lo[i] = p.lo_all[i] * f;
            self.hi[i] = p.hi_all[i] * f;
        }
    }

    /// One Ruiz pass over the KKT matrix $[H\ A^\top; A\ 0]$; false once every norm is within
    /// 10 % of one.
    fn ruiz_pass(&mut self) -> bool {
        let (n, rows) = (self.n, self.rows);
        for j in 0..n {
            let col = &self.h[j * n..(j + 1) * n];
            self.col_norm[j] = col.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        }
        for i in 0..rows {
            let row = &self.a[i * n..(i + 1) * n];
            let mut rn = 0.0f64;
            for j in 0..n {
                let v = row[j].abs();
                rn = rn.max(v);
                self.col_norm[j] = self.col_norm[j].max(v);
            }
            self.row_norm[i] = rn;
        }
        let factor = |norm: f64| {
            if norm > EMPTY_NORM {
                (1.0 / norm.sqrt()).clamp(1.0 / MAX_SCALE, MAX_SCALE)
            } else {
                1.0
            }
        };
        let spread = self
            .col_norm
            .iter()
            .chain(self.row_norm.iter())
            .filter(|&&v| v > EMPTY_NORM)
            .any(|&v| (v - 1.0).abs() > 0.1);
        if !spread {
            return false;
        }
        for j in 0..n {
            self.col_norm[j] = factor(self.col_norm[j]);
        }
        for i in 0..rows {
            self.row_norm[i] = factor(self.row_norm[i]);
        }
        for j in 0..n {
            let dj = self.col_norm[j];
            for i in 0..n {
                self.h[j * n + i] *= dj * self.col_norm[i];
            }
            self.g[j] *= dj;
            self.d[j] = (self.d[j] * dj).clamp(1.0 / MAX_SCALE, MAX_SCALE);
        }
        for i in 0..rows {
            let ei = self.row_norm[i];
            for j in 0..n {
                self.a[i * n + j] *= ei * self.col_norm[j];
            }
            self.e[i] = (self.e[i] * ei).clamp(1.0 / MAX_SCALE, MAX_SCALE);
        }
        true
    }

    /// $c = 1 / \max(\text{mean column norm of } H, \|g\|_\infty)$ (OSQP's cost scaling).
    fn scale_cost(&mut self) {
        let n = self.n;
        let mut mean = 0.0;
        for j in 0..n {
            mean += self.h[j * n..(j + 1) * n]
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()));
        }
        mean /= n.max(1) as f64;
        let gmax = self.g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let s = mean.max(gmax);
        self.cost = if s > EMPTY_NORM {
            (1.0 / s).clamp(1.0 / MAX_SCALE, MAX_SCALE)
        } else {
            1.0
        };
        for v in self.h.iter_mut() {
            *v *= self.cost;
        }
        for v in self.g.iter_mut() {
            *v *= self.cost;
        }
    }

    /// Scale from a scaled constraint residual to the original one ($1/E$ for rows, $D$ for
    /// bounds).
    #[inline(always)]
    pub(crate) fn unscale_residual(&self, idx: usize) -> f64 {
        if idx < self.rows {
            1.0 / self.e[idx]
        } else {
            self.d[idx - self.rows]
        }
    }

    /// Scale from a scaled multiplier to the original one ($E/c$ rows, $1/(cD)$ bounds).
    #[inline(always)]
    pub(crate) fn unscale_multiplier(&self, idx: usize) -> f64 {
        if idx < self.rows {
            self.e[idx] / self.cost
        } else {
            1.0 / (self.cost * self.d[idx - self.rows])
        }
    }
}
