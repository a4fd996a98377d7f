//! Fixtures of the whole-body IK tests: the Pholus model and description (from the shipped files), and clarabel as the
//! independent reference solver.
#![allow(dead_code)]

use hylo_locomotion::description::{ResolvedDescription, RobotDescription};
use hylo_locomotion::wbik::IkProblem;
use hylo_robot::RobotModel;
use hylo_testkit::clarabel::Reference;
use hylo_testkit::DenseQp;

/// The Pholus URDF shipped with the project.
pub fn pholus_urdf() -> String {
    hylo_testkit::pholus::urdf_path()
}

/// The runtime Pholus model.
pub fn pholus() -> RobotModel {
    hylo_testkit::pholus::robot_model()
}

/// Pholus's description, read from `robot/urdf/pholus.toml`.
pub fn pholus_description() -> RobotDescription {
    hylo_testkit::pholus::description()
}

/// Model and resolved description.
pub fn pholus_resolved() -> (RobotModel, ResolvedDescription) {
    hylo_testkit::pholus::resolved()
}

/// The IK QP as an owned dense QP: the equality rows in use this tick, the velocity bounds.
pub fn dense_qp(p: &IkProblem) -> DenseQp {
    let n = p.g.len();
    let mut qp = DenseQp::new(n);
    qp.h = p.h.as_slice().to_vec();
    qp.g = p.g.as_slice().to_vec();
    let rows: Vec<usize> = (0..p.a_eq.nrows()).filter(|&r| p.eq_active[r]).collect();
    let a: Vec<Vec<f64>> = rows
        .iter()
        .map(|&r| (0..n).map(|c| p.a_eq[(r, c)]).collect())
        .collect();
    let b: Vec<f64> = rows.iter().map(|&r| p.b_eq[r]).collect();
    qp.set_eq_rows(&a, &b);
    qp.lb = p.lb.as_slice().to_vec();
    qp.ub = p.ub.as_slice().to_vec();
    qp
}

/// Solves the IK QP with clarabel at tolerances of 1e-10; returns (solved, x).
pub fn clarabel_solve(p: &IkProblem) -> (bool, Vec<f64>) {
    match hylo_testkit::clarabel::solve(&dense_qp(p).problem()) {
        Reference::Solved { x, .. } => (true, x),
        _ => (false, vec![0.0; p.g.len()]),
    }
}

/// Polishes an interior-point solution: takes the simple bounds that `x` holds within `tol` as
/// active, fixes those variables at their bounds, and solves the remaining equality-constrained QP
/// exactly (KKT system by LU). Interior-point solvers stop a little inside active bounds (by up to
/// ~1e-5 here, where a weakly active bound's multiplier is tiny); the polished point is the exact
/// optimum for the active set clarabel identified, independently of hylo-solver. Returns `None` if
/// the KKT system is singular or the polished point violates a bound.
pub fn polish(p: &IkProblem, x: &[f64], tol: f64) -> Option<Vec<f64>> {
    use nalgebra::{DMatrix, DVector};
    let n = x.len();
    let mut fixed: Vec<Option<f64>> = vec![None; n];
    for i in 0..n {
        if (x[i] - p.lb[i]).abs() < tol {
            fixed[i] = Some(p.lb[i]);
        } else if (x[i] - p.ub[i]).abs() < tol {
            fixed[i] = Some(p.ub[i]);
        }
    }
    let free: Vec<usize> = (0..n).filter(|&i| fixed[i].is_none()).collect();
    let rows: Vec<usize> = (0..p.a_eq.nrows()).filter(|&r| p.eq_active[r]).collect();
    let (nf, m) = (free.len(), rows.len());
    let mut k = DMatrix::zeros(nf + m, nf + m);
    let mut rhs = DVector::zeros(nf + m);
    for (a, &i) in free.iter().enumerate() {
        let mut r = -p.g[i];
        for (j, f) in fixed.iter().enumerate() {
            if let Some(v) = f {
                r -= p.h[(i, j)] * v;
            }
        }
        rhs[a] = r;
        for (b, &j) in free.iter().enumerate() {
            k[(a, b)] = p.h[(i, j)];
        }
        for (c, &row) in rows.iter().enumerate() {
            k[(a, nf + c)] = p.a_eq[(row, i)];
            k[(nf + c, a)] = p.a_eq[(row, i)];
        }
    }
    for (c, &row) in rows.iter().enumerate() {
        let mut r = p.b_eq[row];
        for (j, f) in fixed.iter().enumerate() {
            if let Some(v) = f {
                r -= p.a_eq[(row, j)] * v;
            }
        }
        rhs[nf + c] = r;
    }
    let sol = k.lu().solve(&rhs)?;
    let mut out = x.to_vec();
    for (a, &i) in free.iter().enumerate() {
        out[i] = sol[a];
    }
    for i in 0..n {
        if let Some(v) = fixed[i] {
            out[i] = v;
        }
        if out[i] < p.lb[i] - 1e-9 || out[i] > p.ub[i] + 1e-9 {
            return None;
        }
    }
    Some(out)
}
