//! Fixtures of the solver's tests: random QPs of every class, the clarabel reference (tolerances
//! tightened to 1e-10, `hylo_testkit::clarabel`) and an independent KKT check.
#![allow(dead_code)]

use hylo_solver::Solution;
pub use hylo_testkit::clarabel::{Reference, Tolerances};
pub use hylo_testkit::DenseQp;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub const INF: f64 = f64::INFINITY;

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub fn randn(r: &mut ChaCha8Rng) -> f64 {
    // Box–Muller
    let u1: f64 = r.gen_range(1e-12..1.0);
    let u2: f64 = r.gen_range(0.0..1.0);
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

pub fn rand_vec(r: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    (0..n).map(|_| randn(r)).collect()
}

/// $H = B^\top B / k + \delta I$ with $B$ `k×n`: positive definite for δ > 0, semidefinite of
/// rank `k` for δ = 0.
pub fn random_psd(r: &mut ChaCha8Rng, n: usize, k: usize, delta: f64) -> Vec<f64> {
    let b: Vec<f64> = (0..k * n).map(|_| randn(r)).collect();
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..=i {
            let mut s = 0.0;
            for t in 0..k {
                s += b[t * n + i] * b[t * n + j];
            }
            s /= k.max(1) as f64;
            if i == j {
                s += delta;
            }
            h[j * n + i] = s;
            h[i * n + j] = s;
        }
    }
    h
}

/// Reference solution from clarabel: gap and feasibility 1e-10, κ/τ 1e-8, 300 iterations.
pub fn clarabel(qp: &DenseQp) -> Reference {
    hylo_testkit::clarabel::solve_with(
        &qp.problem(),
        Tolerances {
            gap_and_feasibility: 1e-10,
            kt_ratio: 1e-8,
            max_iter: 300,
        },
    )
}

/// KKT residuals of a solution, computed here from the problem, independently of the solver.
#[derive(Clone, Copy, Debug)]
pub struct Kkt {
    pub primal: f64,
    pub dual: f64,
    pub complementarity: f64,
    pub sign: f64,
}

pub fn kkt(qp: &DenseQp, s: &Solution<'_>) -> Kkt {
    let n = qp.n;
    let x = s.x;
    let mut primal = 0.0f64;
    let mut compl = 0.0f64;
    let mut sign = 0.0f64;
    let mut r: Vec<f64> = (0..n)
        .map(|i| qp.g[i] + (0..n).map(|j| qp.h[j * n + i] * x[j]).sum::<f64>())
        .collect();
    for i in 0..qp.m_eq() {
        let a = qp.eq_row(i);
        primal = primal.max((dot(&a, x) - qp.b_eq[i]).abs());
        for j in 0..n {
            r[j] += a[j] * s.y_eq[i];
        }
    }
    let side =
        |v: f64, lo: f64, hi: f64, y: f64, compl: &mut f64, sign: &mut f64, primal: &mut f64| {
            *primal = primal.max(lo - v).max(v - hi);
            if y > 0.0 {
                *compl = compl.max(if hi.is_finite() {
                    (y * (v - hi)).abs()
                } else {
                    y.abs()
                });
                if lo != hi && !hi.is_finite() {
                    *sign = sign.max(y);
                }
            } else if y < 0.0 {
                *compl = compl.max(if lo.is_finite() {
                    (y * (v - lo)).abs()
                } else {
                    y.abs()
                });
                if lo != hi && !lo.is_finite() {
                    *sign = sign.max(-y);
                }
            }
        };
    for i in 0..qp.m() {
        let c = qp.c_row(i);
        let v = dot(&c, x);
        side(
            v,
            qp.lo[i],
            qp.hi[i],
            s.y_ineq[i],
            &mut compl,
            &mut sign,
            &mut primal,
        );
        for j in 0..n {
            r[j] += c[j] * s.y_ineq[i];
        }
    }
    for j in 0..n {
        side(
            x[j],
            qp.lb[j],
            qp.ub[j],
            s.y_bounds[j],
            &mut compl,
            &mut sign,
            &mut primal,
        );
        r[j] += s.y_bounds[j];
    }
    let dual = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    Kkt {
        primal,
        dual,
        complementarity: compl,
        sign,
    }
}

/// A point strictly inside the simple bounds and a random constraint set around it.
pub fn random_box(r: &mut ChaCha8Rng, n: usize, x0: &[f64], p_inf: f64) -> (Vec<f64>, Vec<f64>) {
    let mut lb = vec![-INF; n];
    let mut ub = vec![INF; n];
    for j in 0..n {
        if r.gen::<f64>() > p_inf {
            lb[j] = x0[j] - r.gen_range(0.05..1.0);
        }
        if r.gen::<f64>() > p_inf {
            ub[j] = x0[j] + r.gen_range(0.05..1.0);
        }
    }
    (lb, ub)
}

/// Random inequality rows around a feasible `x0` (slack in `[0.01, 1)`, some sides infinite,
/// some rows two-sided).
pub fn random_rows(
    r: &mut ChaCha8Rng,
    n: usize,
    m: usize,
    x0: &[f64],
) -> (Vec<Vec<f64>>, Vec<f64>, Vec<f64>) {
    let mut rows = vec![];
    let (mut lo, mut hi) = (vec![], vec![]);
    for _ in 0..m {
        let row = rand_vec(r, n);
        let v = dot(&row, x0);
        let kind: f64 = r.gen();
        let (l, h) = if kind < 0.3 {
            (-INF, v + r.gen_range(0.01..1.0))
        } else if kind < 0.6 {
            (v - r.gen_range(0.01..1.0), INF)
        } else if kind < 0.95 {
            (v - r.gen_range(0.01..1.0), v + r.gen_range(0.01..1.0))
        } else {
            (-INF, INF)
        };
        rows.push(row);
        lo.push(l);
        hi.push(h);
    }
    (rows, lo, hi)
}
