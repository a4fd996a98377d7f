//! INTERIM stand-in for `hylo-solver` (issue 3), with the agreed API shape, so that the MPC can be
//! built and tested before the in-house solver lands. It allocates and is slow; it is replaced by a
//! re-export of `hylo_solver` as soon as that crate exists.
#![allow(missing_docs, clippy::needless_range_loop)]

use nalgebra::{DMatrix, DVector};

#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum SolveStatus {
    #[default]
    Unsolved,
    Solved,
    SolvedInaccurate,
    PrimalInfeasible,
    DualInfeasible,
    MaxIterations,
    TimeLimit,
    Cycling,
    NumericalError,
}

impl SolveStatus {
    pub fn is_usable(&self) -> bool {
        matches!(self, SolveStatus::Solved | SolveStatus::SolvedInaccurate)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QpSettings {
    pub max_iter: usize,
}

impl Default for QpSettings {
    fn default() -> Self {
        Self { max_iter: 1000 }
    }
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SetupError {
    #[error("bad dimension {0}")]
    Dimension(&'static str),
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum UpdateError {
    #[error("bad dimension {0}")]
    Dimension(&'static str),
}

#[derive(Default)]
pub struct QpProblem<'a> {
    pub h: &'a [f64],
    pub g: &'a [f64],
    pub a_eq: &'a [f64],
    pub b_eq: &'a [f64],
    pub c: &'a [f64],
    pub lo: &'a [f64],
    pub hi: &'a [f64],
    pub lb: &'a [f64],
    pub ub: &'a [f64],
}

pub struct SolutionRef<'a> {
    pub x: &'a [f64],
    pub iterations: usize,
}

pub struct QpSolver {
    n: usize,
    m: usize,
    h: DMatrix<f64>,
    g: DVector<f64>,
    c: DMatrix<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    x: Vec<f64>,
    iter: usize,
    max_iter: usize,
}

impl QpSolver {
    pub fn setup(p: &QpProblem, s: QpSettings) -> Result<Self, SetupError> {
        let n = p.g.len();
        let m = p.lo.len();
        if p.h.len() != n * n || p.g.len() != n || p.c.len() != m * n || p.hi.len() != m {
            return Err(SetupError::Dimension("setup"));
        }
        Ok(Self {
            n,
            m,
            h: DMatrix::from_column_slice(n, n, p.h),
            g: DVector::from_column_slice(p.g),
            c: DMatrix::from_column_slice(m, n, p.c),
            lo: p.lo.to_vec(),
            hi: p.hi.to_vec(),
            x: vec![0.0; n],
            iter: 0,
            max_iter: s.max_iter,
        })
    }
    pub fn update_hessian(&mut self, h: &[f64]) -> Result<(), UpdateError> {
        self.h.copy_from_slice(h);
        Ok(())
    }
    pub fn update_linear_cost(&mut self, g: &[f64]) -> Result<(), UpdateError> {
        self.g.copy_from_slice(g);
        Ok(())
    }
    pub fn update_ineq_matrix(&mut self, c: &[f64]) -> Result<(), UpdateError> {
        self.c.copy_from_slice(c);
        Ok(())
    }
    pub fn update_ineq_bounds(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), UpdateError> {
        self.lo.copy_from_slice(lo);
        self.hi.copy_from_slice(hi);
        Ok(())
    }
    pub fn solution(&self) -> SolutionRef<'_> {
        SolutionRef {
            x: &self.x,
            iterations: self.iter,
        }
    }

    /// Naive dual active set: add the most violated row, re-solve the equality QP, drop rows with
    /// wrong-signed multipliers.
    pub fn solve(&mut self) -> SolveStatus {
        let n = self.n;
        let mut active: Vec<(usize, f64, f64)> = Vec::new(); // (row, bound, sign: +1 upper, -1 lower)
        let mut x;
        self.iter = 0;
        loop {
            self.iter += 1;
            if self.iter > self.max_iter {
                return SolveStatus::MaxIterations;
            }
            // solve the KKT system of the active rows
            let na = active.len();
            let mut kkt = DMatrix::zeros(n + na, n + na);
            let mut rhs = DVector::zeros(n + na);
            kkt.view_mut((0, 0), (n, n)).copy_from(&self.h);
            for i in 0..n {
                rhs[i] = -self.g[i];
            }
            for (a, &(r, b, _)) in active.iter().enumerate() {
                for j in 0..n {
                    kkt[(n + a, j)] = self.c[(r, j)];
                    kkt[(j, n + a)] = self.c[(r, j)];
                }
                rhs[n + a] = b;
            }
            let Some(sol) = kkt.lu().solve(&rhs) else {
                // dependent rows: drop the last one added
                active.pop();
                continue;
            };
            x = sol.rows(0, n).into_owned();
            // multipliers: H x + g + C_aᵀ ν = 0 with ν = sol[n..]; ν ≥ 0 on an upper row, ≤ 0 on a lower one
            let mut worst = None;
            let mut worst_val = -1e-12;
            for (a, &(_, _, sign)) in active.iter().enumerate() {
                let lam = sol[n + a] * sign;
                if lam < worst_val {
                    worst_val = lam;
                    worst = Some(a);
                }
            }
            if let Some(a) = worst {
                active.remove(a);
                continue;
            }
            let cx = &self.c * &x;
            let mut viol = 1e-9;
            let mut add = None;
            for r in 0..self.m {
                if active.iter().any(|&(ar, _, _)| ar == r) {
                    continue;
                }
                if cx[r] - self.hi[r] > viol {
                    viol = cx[r] - self.hi[r];
                    add = Some((r, self.hi[r], 1.0));
                }
                if self.lo[r] - cx[r] > viol {
                    viol = self.lo[r] - cx[r];
                    add = Some((r, self.lo[r], -1.0));
                }
            }
            match add {
                Some(a) => active.push(a),
                None => break,
            }
        }
        if x.iter().any(|v| !v.is_finite()) {
            return SolveStatus::NumericalError;
        }
        self.x.copy_from_slice(x.as_slice());
        SolveStatus::Solved
    }
}
