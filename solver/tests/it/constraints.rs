//! What the callers do from tick to tick: rows switched off with infinite bounds, equalities as
//! `lo = hi` rows, unused all-zero equality slots, fixed variables, and many constraints active
//! at a vertex; plus the multipliers' sign convention.
use crate::common::*;
use hylo_solver::{ConstraintState, QpSettings, QpSolver, SolveStatus};

fn small() -> DenseQp {
    let mut r = rng(42);
    let n = 12;
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(&mut r, n, n, 0.1);
    qp.g = rand_vec(&mut r, n).iter().map(|v| 5.0 * v).collect();
    let x0 = vec![0.0; n];
    let (rows, lo, hi) = random_rows(&mut r, n, 16, &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(&mut r, n, &x0, 0.0);
    qp
}

fn solve(qp: &DenseQp) -> QpSolver {
    let mut s = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved, "{:?}", s.info());
    s
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn rows_switched_off_are_ignored_and_switch_back_on() {
    let qp = small();
    let m = qp.m();
    let mut s = solve(&qp);
    let all_on = s.solution().x.to_vec();
    // Switch every other row off: same as a problem without those rows.
    let mut lo = qp.lo.clone();
    let mut hi = qp.hi.clone();
    let mut kept = vec![];
    for i in 0..m {
        if i % 2 == 0 {
            lo[i] = -INF;
            hi[i] = INF;
        } else {
            kept.push(i);
        }
    }
    s.update_ineq_bounds(&lo, &hi).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    let mut reduced = qp.clone();
    let rows: Vec<Vec<f64>> = kept.iter().map(|&i| qp.c_row(i)).collect();
    let (rlo, rhi): (Vec<f64>, Vec<f64>) = kept.iter().map(|&i| (qp.lo[i], qp.hi[i])).unzip();
    reduced.set_c_rows(&rows, &rlo, &rhi);
    let r = solve(&reduced);
    assert!(max_diff(s.solution().x, r.solution().x) < 1e-10);
    for i in (0..m).step_by(2) {
        assert_eq!(s.solution().ineq_state[i], ConstraintState::Inactive);
        assert_eq!(s.solution().y_ineq[i], 0.0);
    }
    // And on again: back to the first solution.
    s.update_ineq_bounds(&qp.lo, &qp.hi).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(max_diff(s.solution().x, &all_on) < 1e-10);
}

#[test]
fn lo_equal_hi_rows_are_equalities_with_free_multipliers() {
    let mut qp = small();
    let x = solve(&qp).solution().x.to_vec();
    // Pin two rows at their value at x = 0 (feasible by construction), away from the optimum.
    for i in 0..2 {
        assert!(dot(&qp.c_row(i), &x).abs() > 1e-3);
        qp.lo[i] = 0.0;
        qp.hi[i] = 0.0;
    }
    let s = solve(&qp);
    let sol = s.solution();
    for i in 0..2 {
        assert_eq!(sol.ineq_state[i], ConstraintState::Equality);
        assert!((dot(&qp.c_row(i), sol.x) - qp.lo[i]).abs() < 1e-10);
    }
    let k = kkt(&qp, &sol);
    assert!(
        k.primal < 1e-9 && k.dual < 1e-9 && k.complementarity < 1e-9,
        "{k:?}"
    );
}

#[test]
fn unused_zero_equality_slots_are_redundant_not_failures() {
    let mut qp = small();
    let n = qp.n;
    let mut r = rng(43);
    let a = rand_vec(&mut r, n);
    // Slots 0 and 2 unused (zero rows, b = 0), slot 1 a real equality, slot 3 its duplicate.
    qp.set_eq_rows(
        &[
            vec![0.0; n],
            a.clone(),
            vec![0.0; n],
            a.iter().map(|v| 3.0 * v).collect(),
        ],
        &[0.0, 0.2, 0.0, 0.6],
    );
    let s = solve(&qp);
    let sol = s.solution();
    assert_eq!(sol.eq_state[0], ConstraintState::Redundant);
    assert_eq!(sol.eq_state[2], ConstraintState::Redundant);
    assert_eq!(sol.eq_state[1], ConstraintState::Equality);
    assert_eq!(sol.eq_state[3], ConstraintState::Redundant);
    assert_eq!(sol.y_eq[0], 0.0);
    let k = kkt(&qp, &sol);
    assert!(k.primal < 1e-9 && k.dual < 1e-9, "{k:?}");
    // Same as the problem with only the real equality.
    let mut one = qp.clone();
    one.set_eq_rows(&[a], &[0.2]);
    assert!(max_diff(s.solution().x, solve(&one).solution().x) < 1e-10);
    // Switching a slot on and off between ticks.
    let mut s = s;
    let mut b = qp.b_eq.clone();
    b[0] = 0.0;
    let mut a_eq = qp.a_eq.clone();
    let m_eq = qp.m_eq();
    a_eq[m_eq * 2] = 1.0; // slot 0 now constrains x₂ = 0
    s.update_eq(&a_eq, &b).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(s.solution().x[2].abs() < 1e-12);
    assert_eq!(s.solution().eq_state[0], ConstraintState::Equality);
    s.update_eq(&qp.a_eq, &qp.b_eq).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(max_diff(s.solution().x, solve(&qp).solution().x) < 1e-10);
    // A zero row with a non-zero right-hand side is infeasible.
    b[2] = 0.1;
    s.update_eq(&qp.a_eq, &b).unwrap();
    assert_eq!(s.solve(), SolveStatus::PrimalInfeasible);
}

#[test]
fn fixed_variables_and_many_active_at_a_vertex() {
    let mut qp = small();
    let n = qp.n;
    qp.lb[3] = 0.25;
    qp.ub[3] = 0.25;
    let s = solve(&qp);
    assert_eq!(s.solution().x[3], 0.25);
    assert_eq!(s.solution().bound_state[3], ConstraintState::Equality);
    // A vertex with all bounds active plus duplicated and weakly active rows.
    let mut v = DenseQp::new(n);
    v.h = qp.h.clone();
    v.g = vec![-100.0; n];
    v.lb = vec![-1.0; n];
    v.ub = vec![1.0; n];
    let ones = vec![1.0; n];
    let e0: Vec<f64> = (0..n).map(|j| if j == 0 { 1.0 } else { 0.0 }).collect();
    // Σx ≤ n (active at the vertex), twice; x₀ ≤ 1 as a row (duplicate of the bound).
    v.set_c_rows(
        &[ones.clone(), ones, e0],
        &[-INF, -INF, -INF],
        &[n as f64, n as f64, 1.0],
    );
    let s = solve(&v);
    assert!(max_diff(s.solution().x, &vec![1.0; n]) < 1e-12);
    let k = kkt(&v, &s.solution());
    assert!(
        k.primal < 1e-9 && k.dual < 1e-9 && k.complementarity < 1e-9 && k.sign < 1e-12,
        "{k:?}"
    );
}

#[test]
fn multipliers_follow_the_documented_sign_convention() {
    // min ½x² − 2x, x ≤ 1 (row) → x = 1, y = +1 (upper); min ½x² + 2x, x ≥ −1 → y = −1.
    let mut qp = DenseQp::new(1);
    qp.g = vec![-2.0];
    qp.set_c_rows(&[vec![1.0]], &[-INF], &[1.0]);
    let s = solve(&qp);
    assert_eq!(s.solution().ineq_state[0], ConstraintState::AtUpper);
    assert!((s.solution().y_ineq[0] - 1.0).abs() < 1e-14);
    qp.g = vec![2.0];
    qp.set_c_rows(&[vec![1.0]], &[-1.0], &[INF]);
    let s = solve(&qp);
    assert_eq!(s.solution().ineq_state[0], ConstraintState::AtLower);
    assert!((s.solution().y_ineq[0] + 1.0).abs() < 1e-14);
    // As a bound, the same.
    let mut qp = DenseQp::new(1);
    qp.g = vec![2.0];
    qp.lb = vec![-1.0];
    let s = solve(&qp);
    assert_eq!(s.solution().bound_state[0], ConstraintState::AtLower);
    assert!((s.solution().y_bounds[0] + 1.0).abs() < 1e-14);
    assert!((s.solution().objective - (0.5 - 2.0)).abs() < 1e-14);
}
