//! The dense ADMM method agrees with the active-set method; polishing makes it exact; it is the
//! fall-back when the active set gives up; both detect infeasible and unbounded problems.
use crate::common::*;
use hylo_solver::{AdmmSettings, QpMethod, QpSettings, QpSolver, SolveStatus};
use rand::Rng;

fn random_mixed(seed: u64, case: usize) -> DenseQp {
    let mut r = rng(seed + case as u64);
    let n = r.gen_range(2..=40);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(&mut r, n, n, 0.1);
    qp.g = rand_vec(&mut r, n).iter().map(|v| 3.0 * v).collect();
    let x0 = rand_vec(&mut r, n);
    let m_eq = r.gen_range(0..=n / 4);
    let eq: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(&mut r, n)).collect();
    let b: Vec<f64> = eq.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&eq, &b);
    let m = r.gen_range(0..=2 * n);
    let (rows, lo, hi) = random_rows(&mut r, n, m, &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(&mut r, n, &x0, 0.3);
    qp
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn admm_agrees_with_the_active_set_method() {
    let raw = QpSettings {
        method: QpMethod::Admm,
        admm: AdmmSettings {
            polish: false,
            ..Default::default()
        },
        ..Default::default()
    };
    let polished = QpSettings {
        method: QpMethod::Admm,
        ..Default::default()
    };
    let (mut n_polished, cases) = (0, 100);
    for case in 0..cases {
        let qp = random_mixed(100, case);
        let mut a = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
        assert_eq!(a.solve(), SolveStatus::Solved, "case {case}");
        let xa = a.solution().x.to_vec();
        let scale = xa.iter().fold(1.0f64, |m, v| m.max(v.abs()));

        let mut b = QpSolver::setup(&qp.problem(), raw).unwrap();
        let st = b.solve();
        assert!(st.is_usable(), "case {case}: ADMM {st:?} {:?}", b.info());
        assert_eq!(b.info().method, QpMethod::Admm);
        assert!(b.info().admm_iterations > 0 && !b.info().polished);
        let e = max_diff(b.solution().x, &xa);
        assert!(e <= 1e-4 * scale, "case {case}: ADMM differs by {e}");
        let (oa, ob) = (a.info().objective, b.info().objective);
        assert!(
            (oa - ob).abs() <= 1e-5 * oa.abs().max(1.0),
            "case {case}: objective {ob} vs {oa}"
        );

        let mut c = QpSolver::setup(&qp.problem(), polished).unwrap();
        assert_eq!(
            c.solve(),
            SolveStatus::Solved,
            "case {case}: {:?}",
            c.info()
        );
        if c.info().polished {
            n_polished += 1;
            let e = max_diff(c.solution().x, &xa);
            assert!(
                e <= 1e-8 * scale,
                "case {case}: polished ADMM differs by {e}"
            );
            let k = kkt(&qp, &c.solution());
            assert!(
                k.primal <= 1e-8 && k.dual <= 1e-8 && k.complementarity <= 1e-8,
                "case {case}: {k:?}"
            );
        }
    }
    assert!(
        n_polished >= cases * 9 / 10,
        "polished only {n_polished} of {cases}"
    );
}

#[test]
fn admm_is_the_fallback_when_the_active_set_gives_up() {
    // Two iterations cannot solve these cold: the active set stops at its cap, ADMM takes over.
    let settings = QpSettings {
        max_iter: 2,
        warm_start: false,
        ..Default::default()
    };
    for case in 0..40 {
        let qp = random_mixed(200, case);
        let mut reference = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
        assert_eq!(reference.solve(), SolveStatus::Solved);
        if reference.info().iterations <= 2 {
            continue;
        }
        let mut s = QpSolver::setup(&qp.problem(), settings).unwrap();
        let st = s.solve();
        let info = *s.info();
        assert!(info.fallback_used, "case {case}: {info:?}");
        assert_eq!(info.active_set_status, SolveStatus::MaxIterations);
        assert!(info.admm_iterations > 0);
        assert!(st.is_usable(), "case {case}: {st:?} {info:?}");
        let scale = reference
            .solution()
            .x
            .iter()
            .fold(1.0f64, |m, v| m.max(v.abs()));
        let e = max_diff(s.solution().x, reference.solution().x);
        let tol = if info.polished { 1e-8 } else { 1e-4 };
        assert!(
            e <= tol * scale,
            "case {case}: fall-back differs by {e} ({info:?})"
        );
    }
    // Without the fall-back the cap is reported, with finite numbers.
    let qp = random_mixed(200, 1);
    let mut s = QpSolver::setup(
        &qp.problem(),
        QpSettings {
            fallback_to_admm: false,
            ..settings
        },
    )
    .unwrap();
    assert_eq!(s.solve(), SolveStatus::MaxIterations);
    assert!(s.solution().x.iter().all(|v| v.is_finite()));
    assert!(!s.info().fallback_used);
}

#[test]
fn admm_detects_primal_infeasibility() {
    let mut r = rng(300);
    for case in 0..30 {
        let n = r.gen_range(2..=20);
        let mut qp = DenseQp::new(n);
        qp.h = random_psd(&mut r, n, n, 0.1);
        qp.g = rand_vec(&mut r, n);
        // c x ≤ -1 and c x ≥ 1 through two rows
        let c = rand_vec(&mut r, n);
        qp.set_c_rows(
            &[c.clone(), c.iter().map(|v| -v).collect()],
            &[-INF, -INF],
            &[-1.0, -1.0],
        );
        for settings in [
            QpSettings {
                method: QpMethod::Admm,
                ..Default::default()
            },
            QpSettings::default(),
        ] {
            let mut s = QpSolver::setup(&qp.problem(), settings).unwrap();
            assert_eq!(
                s.solve(),
                SolveStatus::PrimalInfeasible,
                "case {case}: {:?}",
                s.info()
            );
            assert!(s.solution().x.iter().all(|v| v.is_finite()));
            assert!(!s.solution().status.is_usable());
        }
    }
}

#[test]
fn unbounded_problems_are_dual_infeasible() {
    // min −x₀ + ½x₁², x₀ ≥ 0, x₁ free: H semidefinite, unbounded along x₀.
    let mut qp = DenseQp::new(2);
    qp.h = vec![0.0, 0.0, 0.0, 1.0];
    qp.g = vec![-1.0, 0.3];
    qp.lb = vec![0.0, -INF];
    qp.ub = vec![INF, INF];
    for method in [QpMethod::ActiveSet, QpMethod::Admm] {
        let mut s = QpSolver::setup(
            &qp.problem(),
            QpSettings {
                method,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(
            s.solve(),
            SolveStatus::DualInfeasible,
            "{method:?}: {:?}",
            s.info()
        );
        assert!(s.solution().x.iter().all(|v| v.is_finite()));
    }
    // A bound that stops the ray makes it solvable: x₀ = 2, x₁ = −0.3.
    qp.ub = vec![2.0, INF];
    let mut s = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(max_diff(s.solution().x, &[2.0, -0.3]) < 1e-8);
}
