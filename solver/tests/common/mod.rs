//! Fixtures shared by the integration tests: random QPs of every class, the clarabel reference
//! (tolerances tightened to 1e-10) and an independent KKT check.
// Test fixtures index several arrays in lockstep.
#![allow(clippy::needless_range_loop)]
#![allow(dead_code)]

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use hylo_solver::{QpProblem, Solution};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub const INF: f64 = f64::INFINITY;

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// An owned dense QP (column-major matrices), in the solver's form.
#[derive(Clone, Debug)]
pub struct Qp {
    pub n: usize,
    pub h: Vec<f64>,
    pub g: Vec<f64>,
    pub a_eq: Vec<f64>,
    pub b_eq: Vec<f64>,
    pub c: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
    pub lb: Vec<f64>,
    pub ub: Vec<f64>,
}

impl Qp {
    pub fn new(n: usize) -> Self {
        let mut h = vec![0.0; n * n];
        for j in 0..n {
            h[j * n + j] = 1.0;
        }
        Qp {
            n,
            h,
            g: vec![0.0; n],
            a_eq: vec![],
            b_eq: vec![],
            c: vec![],
            lo: vec![],
            hi: vec![],
            lb: vec![-INF; n],
            ub: vec![INF; n],
        }
    }

    pub fn m_eq(&self) -> usize {
        self.b_eq.len()
    }

    pub fn m(&self) -> usize {
        self.lo.len()
    }

    pub fn problem(&self) -> QpProblem<'_> {
        QpProblem {
            h: &self.h,
            g: &self.g,
            a_eq: &self.a_eq,
            b_eq: &self.b_eq,
            c: &self.c,
            lo: &self.lo,
            hi: &self.hi,
            lb: &self.lb,
            ub: &self.ub,
        }
    }

    pub fn eq_row(&self, i: usize) -> Vec<f64> {
        let m = self.m_eq();
        (0..self.n).map(|j| self.a_eq[j * m + i]).collect()
    }

    pub fn c_row(&self, i: usize) -> Vec<f64> {
        let m = self.m();
        (0..self.n).map(|j| self.c[j * m + i]).collect()
    }

    /// Rebuilds `a_eq` from rows.
    pub fn set_eq_rows(&mut self, rows: &[Vec<f64>], b: &[f64]) {
        let (m, n) = (rows.len(), self.n);
        self.a_eq = vec![0.0; m * n];
        for (i, r) in rows.iter().enumerate() {
            for j in 0..n {
                self.a_eq[j * m + i] = r[j];
            }
        }
        self.b_eq = b.to_vec();
    }

    /// Rebuilds `c` from rows.
    pub fn set_c_rows(&mut self, rows: &[Vec<f64>], lo: &[f64], hi: &[f64]) {
        let (m, n) = (rows.len(), self.n);
        self.c = vec![0.0; m * n];
        for (i, r) in rows.iter().enumerate() {
            for j in 0..n {
                self.c[j * m + i] = r[j];
            }
        }
        self.lo = lo.to_vec();
        self.hi = hi.to_vec();
    }

    pub fn objective(&self, x: &[f64]) -> f64 {
        let n = self.n;
        let mut f = 0.0;
        for i in 0..n {
            let mut hx = 0.0;
            for j in 0..n {
                hx += self.h[j * n + i] * x[j];
            }
            f += 0.5 * x[i] * hx + self.g[i] * x[i];
        }
        f
    }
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

/// Reference solution from clarabel with tolerances 1e-10.
#[derive(Clone, Debug)]
pub enum Reference {
    Solved { x: Vec<f64>, objective: f64 },
    Infeasible,
    Failed(SolverStatus),
}

pub fn clarabel(qp: &Qp) -> Reference {
    let n = qp.n;
    // Rows: equalities (zero cone) first, then inequalities (nonnegative cone): A x + s = b.
    let mut eq_rows: Vec<(Vec<f64>, f64)> = vec![];
    let mut in_rows: Vec<(Vec<f64>, f64)> = vec![];
    for i in 0..qp.m_eq() {
        eq_rows.push((qp.eq_row(i), qp.b_eq[i]));
    }
    for i in 0..qp.m() {
        let row = qp.c_row(i);
        if qp.lo[i] == qp.hi[i] {
            eq_rows.push((row, qp.hi[i]));
            continue;
        }
        if qp.hi[i].is_finite() {
            in_rows.push((row.clone(), qp.hi[i]));
        }
        if qp.lo[i].is_finite() {
            in_rows.push((row.iter().map(|v| -v).collect(), -qp.lo[i]));
        }
    }
    for j in 0..n {
        let mut e = vec![0.0; n];
        if qp.lb[j] == qp.ub[j] {
            e[j] = 1.0;
            eq_rows.push((e, qp.ub[j]));
            continue;
        }
        if qp.ub[j].is_finite() {
            e[j] = 1.0;
            in_rows.push((e.clone(), qp.ub[j]));
        }
        if qp.lb[j].is_finite() {
            e[j] = -1.0;
            in_rows.push((e, -qp.lb[j]));
        }
    }
    let (meq, min) = (eq_rows.len(), in_rows.len());
    let rows: Vec<&(Vec<f64>, f64)> = eq_rows.iter().chain(in_rows.iter()).collect();
    let m = rows.len();
    let mut colptr = vec![0usize];
    let (mut rowval, mut nzval) = (vec![], vec![]);
    for j in 0..n {
        for (i, r) in rows.iter().enumerate() {
            if r.0[j] != 0.0 {
                rowval.push(i);
                nzval.push(r.0[j]);
            }
        }
        colptr.push(rowval.len());
    }
    let a = CscMatrix::new(m, n, colptr, rowval, nzval);
    let b: Vec<f64> = rows.iter().map(|r| r.1).collect();
    let mut pcol = vec![0usize];
    let (mut prow, mut pval) = (vec![], vec![]);
    for j in 0..n {
        for i in 0..=j {
            let v = qp.h[j * n + i];
            if v != 0.0 {
                prow.push(i);
                pval.push(v);
            }
        }
        pcol.push(prow.len());
    }
    let p = CscMatrix::new(n, n, pcol, prow, pval);
    let mut cones: Vec<SupportedConeT<f64>> = vec![];
    if meq > 0 {
        cones.push(SupportedConeT::ZeroConeT(meq));
    }
    if min > 0 {
        cones.push(SupportedConeT::NonnegativeConeT(min));
    }
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: 1e-10,
        tol_gap_rel: 1e-10,
        tol_feas: 1e-10,
        tol_ktratio: 1e-8,
        max_iter: 300,
        ..DefaultSettings::default()
    };
    let mut solver = match DefaultSolver::new(&p, &qp.g, &a, &b, &cones, settings) {
        Ok(s) => s,
        Err(_) => return Reference::Failed(SolverStatus::NumericalError),
    };
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let x = solver.solution.x.clone();
            Reference::Solved {
                objective: qp.objective(&x),
                x,
            }
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            Reference::Infeasible
        }
        other => Reference::Failed(other),
    }
}

/// KKT residuals of a solution, computed here from the problem, independently of the solver.
#[derive(Clone, Copy, Debug)]
pub struct Kkt {
    pub primal: f64,
    pub dual: f64,
    pub complementarity: f64,
    pub sign: f64,
}

pub fn kkt(qp: &Qp, s: &Solution<'_>) -> Kkt {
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
