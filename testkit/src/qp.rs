//! [`DenseQp`]: an owned dense QP in hylo-solver's form, for fixtures that build, change and keep
//! problems ([`hylo_solver::QpProblem`] is its borrowed view).

use hylo_solver::QpProblem;

/// An owned dense QP, $\min \tfrac12 x^\top H x + g^\top x$ s.t. $A_{eq} x = b_{eq}$,
/// $lo \le C x \le hi$, $lb \le x \le ub$; matrices column-major, as [`QpProblem`] takes them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DenseQp {
    /// Number of variables $n$.
    pub n: usize,
    /// $H$, $n \times n$.
    pub h: Vec<f64>,
    /// $g$, length $n$.
    pub g: Vec<f64>,
    /// $A_{eq}$, $m_{eq} \times n$.
    pub a_eq: Vec<f64>,
    /// $b_{eq}$, length $m_{eq}$.
    pub b_eq: Vec<f64>,
    /// $C$, $m \times n$.
    pub c: Vec<f64>,
    /// $lo$, length $m$.
    pub lo: Vec<f64>,
    /// $hi$, length $m$.
    pub hi: Vec<f64>,
    /// $lb$, length $n$ or empty.
    pub lb: Vec<f64>,
    /// $ub$, length $n$ or empty.
    pub ub: Vec<f64>,
}

impl DenseQp {
    /// $\min \tfrac12\|x\|^2$ over $n$ free variables: $H = I$, no rows, infinite bounds.
    pub fn new(n: usize) -> Self {
        let mut h = vec![0.0; n * n];
        for j in 0..n {
            h[j * n + j] = 1.0;
        }
        Self {
            n,
            h,
            g: vec![0.0; n],
            lb: vec![f64::NEG_INFINITY; n],
            ub: vec![f64::INFINITY; n],
            ..Self::default()
        }
    }

    /// An owned copy of `p`.
    pub fn from_problem(p: &QpProblem<'_>) -> Self {
        Self {
            n: p.g.len(),
            h: p.h.to_vec(),
            g: p.g.to_vec(),
            a_eq: p.a_eq.to_vec(),
            b_eq: p.b_eq.to_vec(),
            c: p.c.to_vec(),
            lo: p.lo.to_vec(),
            hi: p.hi.to_vec(),
            lb: p.lb.to_vec(),
            ub: p.ub.to_vec(),
        }
    }

    /// The borrowed view that hylo-solver takes.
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

    /// Number of equality rows $m_{eq}$.
    pub fn m_eq(&self) -> usize {
        self.b_eq.len()
    }

    /// Number of inequality rows $m$.
    pub fn m(&self) -> usize {
        self.lo.len()
    }

    /// Row `i` of $A_{eq}$.
    pub fn eq_row(&self, i: usize) -> Vec<f64> {
        row(&self.a_eq, self.m_eq(), self.n, i)
    }

    /// Row `i` of $C$.
    pub fn c_row(&self, i: usize) -> Vec<f64> {
        row(&self.c, self.m(), self.n, i)
    }

    /// Replaces $A_{eq}, b_{eq}$ by `rows` (each of length $n$) and `b`.
    pub fn set_eq_rows(&mut self, rows: &[Vec<f64>], b: &[f64]) {
        self.a_eq = column_major(rows, self.n);
        self.b_eq = b.to_vec();
    }

    /// Replaces $C, lo, hi$ by `rows` (each of length $n$), `lo` and `hi`.
    pub fn set_c_rows(&mut self, rows: &[Vec<f64>], lo: &[f64], hi: &[f64]) {
        self.c = column_major(rows, self.n);
        self.lo = lo.to_vec();
        self.hi = hi.to_vec();
    }

    /// The objective $\tfrac12 x^\top H x + g^\top x$ at `x`.
    pub fn objective(&self, x: &[f64]) -> f64 {
        objective(&self.problem(), x)
    }
}

/// The objective $\tfrac12 x^\top H x + g^\top x$ of `p` at `x`.
pub fn objective(p: &QpProblem<'_>, x: &[f64]) -> f64 {
    let n = p.g.len();
    (0..n)
        .map(|i| {
            // (Hx)_i
            let hx: f64 = (0..n).map(|j| p.h[j * n + i] * x[j]).sum();
            0.5 * x[i] * hx + p.g[i] * x[i]
        })
        .sum()
}

/// Row `i` of the column-major `m × n` matrix `a`.
fn row(a: &[f64], m: usize, n: usize, i: usize) -> Vec<f64> {
    (0..n).map(|j| a[j * m + i]).collect()
}

/// The column-major matrix whose rows are `rows`, each of length `n`.
fn column_major(rows: &[Vec<f64>], n: usize) -> Vec<f64> {
    let m = rows.len();
    let mut a = vec![0.0; m * n];
    for (i, r) in rows.iter().enumerate() {
        for (j, v) in r.iter().enumerate().take(n) {
            a[j * m + i] = *v;
        }
    }
    a
}
