//! Fixtures of the whole-body IK tests: the Pholus model and description, and clarabel as the
//! independent reference solver.
#![allow(dead_code)]

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
};
use hylo_locomotion::description::{ResolvedDescription, RobotDescription};
use hylo_locomotion::wbik::IkProblem;
use hylo_robot::RobotModel;

/// The Pholus URDF shipped with the project.
pub fn pholus_urdf() -> String {
    format!("{}/../robot/urdf/pholus.urdf", env!("CARGO_MANIFEST_DIR"))
}

/// The runtime Pholus model.
pub fn pholus() -> RobotModel {
    RobotModel::from_urdf_file(pholus_urdf()).expect("pholus.urdf loads")
}

/// Pholus's description: `robot/urdf/pholus.toml`, the one the front ends read.
pub fn pholus_description() -> RobotDescription {
    RobotDescription::pholus()
}

/// Model and resolved description.
pub fn pholus_resolved() -> (RobotModel, ResolvedDescription) {
    let model = pholus();
    let resolved = pholus_description()
        .resolve(&model)
        .expect("description fits");
    (model, resolved)
}

/// Solves the IK QP with clarabel at tolerances of 1e-10; returns (status ok, x).
pub fn clarabel_solve(p: &IkProblem) -> (bool, Vec<f64>) {
    let n = p.g.len();
    // P: upper triangle of H
    let (mut pi, mut pj, mut pv) = (vec![], vec![], vec![]);
    for j in 0..n {
        for i in 0..=j {
            let v = p.h[(i, j)];
            if v != 0.0 {
                pi.push(i);
                pj.push(j);
                pv.push(v);
            }
        }
    }
    let pm = CscMatrix::new_from_triplets(n, n, pi, pj, pv);
    let (mut ai, mut aj, mut av, mut b) = (vec![], vec![], vec![], vec![]);
    let mut row = 0;
    for r in 0..p.a_eq.nrows() {
        if !p.eq_active[r] {
            continue;
        }
        for c in 0..n {
            let v = p.a_eq[(r, c)];
            if v != 0.0 {
                ai.push(row);
                aj.push(c);
                av.push(v);
            }
        }
        b.push(p.b_eq[r]);
        row += 1;
    }
    let n_eq = row;
    for c in 0..n {
        if p.ub[c].is_finite() {
            ai.push(row);
            aj.push(c);
            av.push(1.0);
            b.push(p.ub[c]);
            row += 1;
        }
        if p.lb[c].is_finite() {
            ai.push(row);
            aj.push(c);
            av.push(-1.0);
            b.push(-p.lb[c]);
            row += 1;
        }
    }
    let am = CscMatrix::new_from_triplets(row, n, ai, aj, av);
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(1e-10)
        .tol_gap_rel(1e-10)
        .tol_feas(1e-10)
        .tol_ktratio(1e-10)
        .max_iter(500)
        .build()
        .unwrap();
    let cones = [ZeroConeT(n_eq), NonnegativeConeT(row - n_eq)];
    let mut solver = DefaultSolver::new(&pm, p.g.as_slice(), &am, &b, &cones, settings).unwrap();
    solver.solve();
    let ok = matches!(
        solver.solution.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    );
    (ok, solver.solution.x.clone())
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
