//! Every `update_*` call leads to the same solution as a fresh set-up with the new data
//! (Clarabel `tests/data_updating.rs`), alone and all together, warm or cold.
use crate::common::*;
use hylo_solver::{QpSettings, QpSolver, SolveStatus};
use rand::Rng;

fn random(seed: u64) -> DenseQp {
    let mut r = rng(seed);
    let n = r.gen_range(3..=35);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(&mut r, n, n, 0.1);
    qp.g = rand_vec(&mut r, n).iter().map(|v| 4.0 * v).collect();
    let x0 = rand_vec(&mut r, n);
    let m_eq = r.gen_range(1..=n / 3 + 1);
    let eq: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(&mut r, n)).collect();
    let b: Vec<f64> = eq.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&eq, &b);
    let m = r.gen_range(1..=2 * n);
    let (rows, lo, hi) = random_rows(&mut r, n, m, &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(&mut r, n, &x0, 0.3);
    qp
}

/// Same dimensions, different data (the rows of `other` resized to `base`'s counts).
fn variant(base: &DenseQp, seed: u64) -> DenseQp {
    let mut r = rng(seed);
    let n = base.n;
    let mut qp = base.clone();
    qp.h = random_psd(&mut r, n, n, 0.2);
    qp.g = rand_vec(&mut r, n).iter().map(|v| 4.0 * v).collect();
    let x0 = rand_vec(&mut r, n);
    let eq: Vec<Vec<f64>> = (0..base.m_eq()).map(|_| rand_vec(&mut r, n)).collect();
    let b: Vec<f64> = eq.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&eq, &b);
    let (rows, lo, hi) = random_rows(&mut r, n, base.m(), &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(&mut r, n, &x0, 0.3);
    qp
}

fn fresh(qp: &DenseQp) -> QpSolver {
    let mut s = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    s
}

fn assert_same(updated: &mut QpSolver, reference: &QpSolver, what: &str) {
    assert_eq!(
        updated.solve(),
        SolveStatus::Solved,
        "{what}: {:?}",
        updated.info()
    );
    let (a, b) = (updated.solution(), reference.solution());
    let scale = b.x.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let e =
        a.x.iter()
            .zip(b.x)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    assert!(e <= 1e-9 * scale, "{what}: x differs by {e}");
    assert_eq!(a.ineq_state, b.ineq_state, "{what}");
    assert_eq!(a.bound_state, b.bound_state, "{what}");
    let ye = a
        .y_ineq
        .iter()
        .zip(b.y_ineq)
        .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    assert!(
        ye <= 1e-7 * scale.max(1.0),
        "{what}: multipliers differ by {ye}"
    );
}

/// A named update, and the same change applied to the problem data.
type Step = (
    &'static str,
    fn(&mut QpSolver, &DenseQp),
    fn(&mut DenseQp, &DenseQp),
);

#[test]
fn each_update_matches_a_fresh_setup() {
    for case in 0..40 {
        let a = random(1000 + case);
        let b = variant(&a, 2000 + case);
        // One part of the data at a time, from a solved (warm) workspace.
        let steps: [Step; 7] = [
            (
                "h",
                |s, q| s.update_hessian(&q.h).unwrap(),
                |t, q| t.h = q.h.clone(),
            ),
            (
                "g",
                |s, q| s.update_linear_cost(&q.g).unwrap(),
                |t, q| t.g = q.g.clone(),
            ),
            (
                "eq",
                |s, q| s.update_eq(&q.a_eq, &q.b_eq).unwrap(),
                |t, q| {
                    t.a_eq = q.a_eq.clone();
                    t.b_eq = q.b_eq.clone()
                },
            ),
            (
                "eq_rhs",
                |s, q| s.update_eq_rhs(&q.b_eq).unwrap(),
                |t, q| t.b_eq = q.b_eq.clone(),
            ),
            (
                "c",
                |s, q| s.update_ineq_matrix(&q.c).unwrap(),
                |t, q| t.c = q.c.clone(),
            ),
            (
                "lo/hi",
                |s, q| s.update_ineq_bounds(&q.lo, &q.hi).unwrap(),
                |t, q| {
                    t.lo = q.lo.clone();
                    t.hi = q.hi.clone()
                },
            ),
            (
                "lb/ub",
                |s, q| s.update_bounds(&q.lb, &q.ub).unwrap(),
                |t, q| {
                    t.lb = q.lb.clone();
                    t.ub = q.ub.clone()
                },
            ),
        ];
        for (name, update, copy) in steps {
            let mut target = a.clone();
            copy(&mut target, &b);
            let mut reference = QpSolver::setup(&target.problem(), QpSettings::default()).unwrap();
            let st = reference.solve();
            if st != SolveStatus::Solved {
                // Mixing parts of two problems can make it infeasible: both must agree.
                let mut s = fresh(&a);
                update(&mut s, &b);
                assert_eq!(s.solve(), st, "case {case} {name}");
                continue;
            }
            let mut s = fresh(&a);
            update(&mut s, &b);
            assert_eq!(
                s.solution().status,
                SolveStatus::Unsolved,
                "an update marks the solution stale"
            );
            assert_same(&mut s, &reference, &format!("case {case} update {name}"));
        }
        // Everything at once, warm.
        let mut s = fresh(&a);
        s.update_hessian(&b.h).unwrap();
        s.update_linear_cost(&b.g).unwrap();
        s.update_eq(&b.a_eq, &b.b_eq).unwrap();
        s.update_ineq_matrix(&b.c).unwrap();
        s.update_ineq_bounds(&b.lo, &b.hi).unwrap();
        s.update_bounds(&b.lb, &b.ub).unwrap();
        assert_same(&mut s, &fresh(&b), &format!("case {case} all updates"));
        // And back again.
        s.update_hessian(&a.h).unwrap();
        s.update_linear_cost(&a.g).unwrap();
        s.update_eq(&a.a_eq, &a.b_eq).unwrap();
        s.update_ineq_matrix(&a.c).unwrap();
        s.update_ineq_bounds(&a.lo, &a.hi).unwrap();
        s.update_bounds(&a.lb, &a.ub).unwrap();
        assert_same(&mut s, &fresh(&a), &format!("case {case} back"));
    }
}

#[test]
fn with_dims_then_updates_matches_setup() {
    let qp = random(3000);
    let dims = qp.problem().dims();
    let mut s = QpSolver::with_dims(dims, QpSettings::default()).unwrap();
    assert_eq!(s.dims(), dims);
    // H = I, g = 0, no constraints: x = 0.
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(s.solution().x.iter().all(|v| *v == 0.0));
    s.update_hessian(&qp.h).unwrap();
    s.update_linear_cost(&qp.g).unwrap();
    s.update_eq(&qp.a_eq, &qp.b_eq).unwrap();
    s.update_ineq_matrix(&qp.c).unwrap();
    s.update_ineq_bounds(&qp.lo, &qp.hi).unwrap();
    s.update_bounds(&qp.lb, &qp.ub).unwrap();
    assert_same(&mut s, &fresh(&qp), "with_dims");
}

#[test]
fn an_unchanged_hessian_keeps_the_factorisation() {
    let qp = random(3001);
    let mut s = fresh(&qp);
    s.update_hessian(&qp.h).unwrap();
    s.update_linear_cost(&qp.g.iter().map(|v| v * 1.001).collect::<Vec<_>>())
        .unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(s.info().factorization_reused);
    let mut h = qp.h.clone();
    h[0] += 1e-3;
    s.update_hessian(&h).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(!s.info().factorization_reused);
}
