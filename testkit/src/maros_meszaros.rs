//! The dense Maros–Meszaros test set (62 problems, `shared/qp/maros-meszaros/`, format in its
//! README) read into the solver's form, and qpbenchmark's scoring of a solution: primal residual,
//! dual residual and duality gap, all absolute (qpsolvers' `Solution` formulas). Shared by the
//! solver's test `maros_meszaros` and the benchmark of the same name.
// The scoring indexes several arrays in lockstep, as the formulas are written.
#![allow(clippy::needless_range_loop)]
#![allow(missing_docs)]

use crate::DenseQp;
use hylo_solver::{QpProblem, Solution};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Rows with $u - l$ below this are equalities (qpbenchmark's reading of the set).
const EQUALITY_GAP: f64 = 1e-10;

/// One problem in the solver's form: $\min \frac12 x^\top H x + g^\top x$ s.t.
/// $A_{eq} x = b_{eq}$, $lo \le C x \le hi$, $lb \le x \le ub$ (dense, column-major).
#[derive(Clone, Debug)]
pub struct MmProblem {
    pub name: String,
    /// Rows of $A$ in the file (equalities and inequalities).
    pub rows: usize,
    pub qp: DenseQp,
}

/// qpbenchmark's three figures of a solution.
#[derive(Clone, Copy, Debug, Default)]
pub struct Score {
    pub primal: f64,
    pub dual: f64,
    pub gap: f64,
    /// The scales of the relative tolerances, as `hylo_solver::Tolerances` states them:
    /// largest finite bound, $\max(\|Hx\|, \|g\|, \|A^\top y\|)$,
    /// $\max(|x^\top Hx|, |g^\top x|, |\sum b_i y_i|)$.
    pub primal_scale: f64,
    pub dual_scale: f64,
    pub gap_scale: f64,
}

impl Score {
    /// qpbenchmark's success at accuracy `eps`: all three at most `eps` (NaN fails).
    pub fn meets(&self, eps: f64) -> bool {
        self.primal <= eps && self.dual <= eps && self.gap <= eps
    }
}

/// The set's folder: `$CARGO_MANIFEST_DIR/../../shared/qp/maros-meszaros` (the repository is
/// cloned beside a copy of `shared/`), or `HYLO_MAROS_MESZAROS` if set.
pub fn data_dir() -> PathBuf {
    if let Some(p) = std::env::var_os("HYLO_MAROS_MESZAROS") {
        return PathBuf::from(p);
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/qp/maros-meszaros")
}

/// Every problem of `index.tsv`, in its order.
///
/// # Panics
/// With a message naming the folder when the set is missing or a file does not parse: a
/// missing set must fail the test, not pass it.
pub fn load_all() -> Vec<MmProblem> {
    let dir = data_dir();
    let index = std::fs::read_to_string(dir.join("index.tsv")).unwrap_or_else(|e| {
        panic!(
            "the Maros–Meszaros set is missing: cannot read {}: {e} (clone the repository \
             beside `shared/`, or set HYLO_MAROS_MESZAROS to the folder)",
            dir.join("index.tsv").display()
        )
    });
    let names: Vec<&str> = index
        .lines()
        .skip(1)
        .filter_map(|l| l.split('\t').next())
        .filter(|s| !s.is_empty())
        .collect();
    assert_eq!(names.len(), 62, "index.tsv should list 62 problems");
    names.iter().map(|n| load(&dir, n)).collect()
}

fn num(v: &Value, inf: f64) -> f64 {
    v.as_f64().unwrap_or(inf)
}

fn array(v: &Value, key: &str, inf: f64, name: &str) -> Vec<f64> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("{name}: `{key}` missing"))
        .iter()
        .map(|e| num(e, inf))
        .collect()
}

fn triplets(v: &Value, key: &str, name: &str) -> Vec<(usize, usize, f64)> {
    let t = &v[key];
    let col = |k: &str| -> Vec<f64> {
        t[k].as_array()
            .unwrap_or_else(|| panic!("{name}: `{key}.{k}` missing"))
            .iter()
            .map(|e| e.as_f64().expect("numeric triplet"))
            .collect()
    };
    let (i, j, x) = (col("i"), col("j"), col("v"));
    (0..x.len())
        .map(|k| (i[k] as usize, j[k] as usize, x[k]))
        .collect()
}

/// Reads `dir/name.json`.
pub fn load(dir: &Path, name: &str) -> MmProblem {
    let path = dir.join(format!("{name}.json"));
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let v: Value = serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("{} does not parse: {e}", path.display()));
    let n = v["n"].as_u64().expect("n") as usize;
    let m = v["m"].as_u64().expect("m") as usize;
    let mut h = vec![0.0; n * n];
    for (i, j, x) in triplets(&v, "P_upper", name) {
        h[j * n + i] += x;
        if i != j {
            h[i * n + j] += x;
        }
    }
    let mut a = vec![0.0; m * n]; // row-major while reading
    for (i, j, x) in triplets(&v, "A", name) {
        a[i * n + j] += x;
    }
    let g = array(&v, "q", 0.0, name);
    let l = array(&v, "l", f64::NEG_INFINITY, name);
    let u = array(&v, "u", f64::INFINITY, name);
    let lb = array(&v, "lb", f64::NEG_INFINITY, name);
    let ub = array(&v, "ub", f64::INFINITY, name);
    let is_eq: Vec<bool> = (0..m).map(|i| u[i] - l[i] < EQUALITY_GAP).collect();
    let eq_rows: Vec<usize> = (0..m).filter(|&i| is_eq[i]).collect();
    let in_rows: Vec<usize> = (0..m).filter(|&i| !is_eq[i]).collect();
    let column_major = |rows: &[usize]| {
        let k = rows.len();
        let mut out = vec![0.0; k * n];
        for (r, &i) in rows.iter().enumerate() {
            for j in 0..n {
                out[j * k + r] = a[i * n + j];
            }
        }
        out
    };
    MmProblem {
        name: name.to_string(),
        rows: m,
        qp: DenseQp {
            n,
            h,
            g,
            a_eq: column_major(&eq_rows),
            b_eq: eq_rows.iter().map(|&i| u[i]).collect(),
            c: column_major(&in_rows),
            lo: in_rows.iter().map(|&i| l[i]).collect(),
            hi: in_rows.iter().map(|&i| u[i]).collect(),
            lb,
            ub,
        },
    }
}

impl MmProblem {
    pub fn problem(&self) -> QpProblem<'_> {
        self.qp.problem()
    }

    /// The size the solver is built for: $n \le 150$ and at most 400 rows of $A$.
    pub fn is_small(&self) -> bool {
        self.qp.n <= 150 && self.rows <= 400
    }

    /// qpbenchmark's primal residual, dual residual and duality gap of `(x, y)` (the solver's
    /// sign convention, $Hx + g + A_{eq}^\top y_{eq} + C^\top y + y_b = 0$ with $y \ge 0$ on an
    /// upper side, which is qpsolvers' for the split form). A multiplier on an infinite side
    /// makes the gap infinite.
    pub fn score(&self, s: &Solution<'_>) -> Score {
        self.score_parts(s.x, s.y_eq, s.y_ineq, s.y_bounds)
    }

    pub fn score_parts(&self, x: &[f64], y_eq: &[f64], y: &[f64], y_b: &[f64]) -> Score {
        let q = &self.qp;
        let n = q.n;
        let (me, m) = (q.b_eq.len(), q.lo.len());
        let row =
            |a: &[f64], k: usize, i: usize| -> f64 { (0..n).map(|j| a[j * k + i] * x[j]).sum() };
        let mut primal = 0.0f64;
        let mut side = 0.0f64; // hᵀz + bᵀy + bound terms
        let mut bad = false;
        let mut add_side = |yv: f64, lo: f64, hi: f64, side: &mut f64| {
            if yv > 0.0 {
                if hi.is_finite() {
                    *side += hi * yv;
                } else {
                    bad = true;
                }
            } else if yv < 0.0 {
                if lo.is_finite() {
                    *side += lo * yv;
                } else {
                    bad = true;
                }
            }
        };
        for i in 0..me {
            primal = primal.max((row(&q.a_eq, me, i) - q.b_eq[i]).abs());
            add_side(y_eq[i], q.b_eq[i], q.b_eq[i], &mut side);
        }
        for i in 0..m {
            let ax = row(&q.c, m, i);
            primal = primal.max(ax - q.hi[i]).max(q.lo[i] - ax);
            add_side(y[i], q.lo[i], q.hi[i], &mut side);
        }
        for j in 0..n {
            primal = primal.max(x[j] - q.ub[j]).max(q.lb[j] - x[j]);
            add_side(y_b[j], q.lb[j], q.ub[j], &mut side);
        }
        // r = Hx + g + Aᵀy
        let mut xhx = 0.0;
        let mut gx = 0.0;
        let mut dual = 0.0f64;
        let mut dual_scale = 0.0f64;
        for j in 0..n {
            let hxj: f64 = (0..n).map(|k| q.h[k * n + j] * x[k]).sum();
            xhx += x[j] * hxj;
            gx += q.g[j] * x[j];
            let mut aty = y_b[j];
            for i in 0..me {
                aty += q.a_eq[j * me + i] * y_eq[i];
            }
            for i in 0..m {
                aty += q.c[j * m + i] * y[i];
            }
            dual = dual.max((hxj + q.g[j] + aty).abs());
            dual_scale = dual_scale.max(hxj.abs()).max(q.g[j].abs()).max(aty.abs());
        }
        let primal_scale = q
            .b_eq
            .iter()
            .chain(&q.lo)
            .chain(&q.hi)
            .chain(&q.lb)
            .chain(&q.ub)
            .filter(|b| b.is_finite())
            .fold(1.0f64, |a, b| a.max(b.abs()));
        let gap = if bad {
            f64::INFINITY
        } else {
            (xhx + gx + side).abs()
        };
        let nan = |v: f64| if v.is_nan() { f64::INFINITY } else { v };
        Score {
            primal: nan(primal),
            dual: nan(dual),
            gap: nan(gap),
            primal_scale,
            dual_scale,
            gap_scale: xhx.abs().max(gx.abs()).max(side.abs()),
        }
    }
}
