//! Bad dimensions and bad data are refused with typed errors, by set-up and by every
//! `update_*` call, and a refused update leaves the solver exactly as it was.
use crate::common::*;
use hylo_solver::{
    QpProblem, QpSettings, QpSolver, SettingsError, SetupError, SolveStatus, UpdateError,
};

fn base() -> DenseQp {
    let mut r = rng(7);
    let n = 6;
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(&mut r, n, n, 0.1);
    qp.g = rand_vec(&mut r, n);
    let x0 = vec![0.0; n];
    let eq: Vec<Vec<f64>> = (0..2).map(|_| rand_vec(&mut r, n)).collect();
    qp.set_eq_rows(&eq, &[0.0, 0.0]);
    let (rows, lo, hi) = random_rows(&mut r, n, 4, &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(&mut r, n, &x0, 0.0);
    qp
}

fn setup_err(p: QpProblem<'_>) -> SetupError {
    QpSolver::setup(&p, QpSettings::default()).expect_err("set-up must refuse this problem")
}

fn dim(name: &'static str) -> impl Fn(SetupError) -> bool {
    move |e| matches!(e, SetupError::Data(UpdateError::DimensionMismatch { name: n, .. }) if n == name)
}

#[test]
fn setup_refuses_bad_dimensions() {
    let qp = base();
    let p = qp.problem();
    let short = vec![0.0; 5];
    assert!(dim("h")(setup_err(QpProblem { h: &qp.h[1..], ..p })));
    assert!(dim("a_eq")(setup_err(QpProblem {
        a_eq: &qp.a_eq[1..],
        ..p
    })));
    // `b_eq` sets m_eq: a shorter `b_eq` makes `a_eq` the wrong size.
    assert!(dim("a_eq")(setup_err(QpProblem {
        b_eq: &qp.b_eq[..1],
        ..p
    })));
    assert!(dim("c")(setup_err(QpProblem { c: &qp.c[1..], ..p })));
    assert!(dim("hi")(setup_err(QpProblem {
        hi: &qp.hi[1..],
        ..p
    })));
    assert!(dim("lb")(setup_err(QpProblem { lb: &short, ..p })));
    assert!(dim("ub")(setup_err(QpProblem { ub: &short, ..p })));
    // `lo` sets m: a shorter `lo` makes `c` the wrong size.
    assert!(dim("c")(setup_err(QpProblem {
        lo: &qp.lo[1..],
        ..p
    })));
}

#[test]
fn setup_refuses_bad_data() {
    let qp = base();
    let p = qp.problem();
    let mut h = qp.h.clone();
    h[7] = f64::NAN;
    assert_eq!(
        setup_err(QpProblem { h: &h, ..p }),
        SetupError::Data(UpdateError::NotFinite {
            name: "h",
            index: 7
        })
    );
    let mut h = qp.h.clone();
    h[1] += 0.5; // H[1,0] ≠ H[0,1]
    assert_eq!(
        setup_err(QpProblem { h: &h, ..p }),
        SetupError::Data(UpdateError::NotSymmetric { row: 1, col: 0 })
    );
    let mut h = qp.h.clone();
    h[0] = -5.0;
    assert!(matches!(
        setup_err(QpProblem { h: &h, ..p }),
        SetupError::Data(UpdateError::NotPositiveSemidefinite { .. })
    ));
    let mut g = qp.g.clone();
    g[2] = f64::INFINITY;
    assert_eq!(
        setup_err(QpProblem { g: &g, ..p }),
        SetupError::Data(UpdateError::NotFinite {
            name: "g",
            index: 2
        })
    );
    let mut a = qp.a_eq.clone();
    a[3] = f64::NAN;
    assert_eq!(
        setup_err(QpProblem { a_eq: &a, ..p }),
        SetupError::Data(UpdateError::NotFinite {
            name: "a_eq",
            index: 3
        })
    );
    let b = [f64::NAN, 0.0];
    assert_eq!(
        setup_err(QpProblem { b_eq: &b, ..p }),
        SetupError::Data(UpdateError::NotFinite {
            name: "b_eq",
            index: 0
        })
    );
    let mut c = qp.c.clone();
    c[5] = f64::NEG_INFINITY;
    assert_eq!(
        setup_err(QpProblem { c: &c, ..p }),
        SetupError::Data(UpdateError::NotFinite {
            name: "c",
            index: 5
        })
    );
    let (lo, hi) = ([0.0, 1.0, -INF, 0.0], [1.0, 0.5, INF, 0.0]);
    assert_eq!(
        setup_err(QpProblem {
            lo: &lo,
            hi: &hi,
            ..p
        }),
        SetupError::Data(UpdateError::InvalidBounds {
            name: "lo/hi",
            index: 1
        })
    );
    let (lo, hi) = ([0.0, INF, -INF, 0.0], [1.0, INF, INF, 0.0]);
    assert_eq!(
        setup_err(QpProblem {
            lo: &lo,
            hi: &hi,
            ..p
        }),
        SetupError::Data(UpdateError::InvalidBounds {
            name: "lo/hi",
            index: 1
        })
    );
    let (lo, hi) = ([0.0, 0.0, f64::NAN, 0.0], [1.0, 1.0, INF, 0.0]);
    assert_eq!(
        setup_err(QpProblem {
            lo: &lo,
            hi: &hi,
            ..p
        }),
        SetupError::Data(UpdateError::NotFinite {
            name: "lo/hi",
            index: 2
        })
    );
    let mut lb = qp.lb.clone();
    lb[4] = qp.ub[4] + 1.0;
    assert_eq!(
        setup_err(QpProblem { lb: &lb, ..p }),
        SetupError::Data(UpdateError::InvalidBounds {
            name: "lb/ub",
            index: 4
        })
    );
}

#[test]
fn setup_refuses_bad_settings() {
    let qp = base();
    for (settings, name) in [
        (
            QpSettings {
                max_iter: 0,
                ..Default::default()
            },
            "max_iter",
        ),
        (
            QpSettings {
                primal_tol: 0.0,
                ..Default::default()
            },
            "primal_tol",
        ),
        (
            QpSettings {
                prox_eps: f64::NAN,
                ..Default::default()
            },
            "prox_eps",
        ),
        (
            QpSettings {
                singular_tol: 2.0,
                ..Default::default()
            },
            "singular_tol",
        ),
    ] {
        let e = QpSolver::setup(&qp.problem(), settings).expect_err("bad settings");
        assert_eq!(e, SetupError::Settings(SettingsError::OutOfRange { name }));
    }
    let mut s = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    let bad = QpSettings {
        admm: hylo_solver::AdmmSettings {
            rho: -1.0,
            ..Default::default()
        },
        ..Default::default()
    };
    assert_eq!(
        s.update_settings(bad),
        Err(SettingsError::OutOfRange { name: "admm.rho" })
    );
    assert_eq!(s.settings(), &QpSettings::default());
}

/// Solution and info of a solve, for bit-for-bit comparison.
fn snapshot(s: &mut QpSolver) -> (SolveStatus, Vec<f64>, Vec<f64>, Vec<f64>, usize) {
    let st = s.solve();
    let sol = s.solution();
    (
        st,
        sol.x.to_vec(),
        sol.y_ineq.to_vec(),
        sol.y_bounds.to_vec(),
        s.info().iterations,
    )
}

#[test]
fn refused_updates_leave_the_solver_unchanged() {
    let qp = base();
    let n = qp.n;
    let mut s = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    // The state a second (warm) solve starts from is the one every refused update must keep.
    let before = snapshot(&mut s);
    assert_eq!(before.0, SolveStatus::Solved);
    let nan = vec![f64::NAN; n * n];
    let mut asym = qp.h.clone();
    asym[2] += 1.0;
    let mut indefinite = qp.h.clone();
    for j in 0..n {
        indefinite[j * n + j] -= 100.0;
    }
    let errors = [
        s.update_hessian(&qp.h[1..]).unwrap_err(),
        s.update_hessian(&nan).unwrap_err(),
        s.update_hessian(&asym).unwrap_err(),
        s.update_hessian(&indefinite).unwrap_err(),
        s.update_linear_cost(&nan[..n]).unwrap_err(),
        s.update_linear_cost(&qp.g[1..]).unwrap_err(),
        s.update_eq(&qp.a_eq[1..], &qp.b_eq).unwrap_err(),
        s.update_eq(&nan[..qp.a_eq.len()], &qp.b_eq).unwrap_err(),
        s.update_eq_rhs(&[1.0]).unwrap_err(),
        s.update_ineq_matrix(&nan[..qp.c.len()]).unwrap_err(),
        s.update_ineq_bounds(&qp.hi, &qp.lo).unwrap_err(),
        s.update_ineq_bounds(&qp.lo[1..], &qp.hi[1..]).unwrap_err(),
        s.update_bounds(&qp.ub, &qp.lb).unwrap_err(),
        s.warm_start(&nan[..n], None).unwrap_err(),
        s.set_active_set(&[], &[]).unwrap_err(),
    ];
    assert!(matches!(
        errors[3],
        UpdateError::NotPositiveSemidefinite { .. }
    ));
    assert!(matches!(errors[2], UpdateError::NotSymmetric { .. }));
    for e in &errors {
        assert!(!format!("{e}").is_empty());
    }
    let after = snapshot(&mut s);
    assert_eq!(before, after, "a refused update changed the solver");
}

#[test]
fn empty_and_tiny_problems() {
    // n = 0
    let p = QpProblem::default();
    let mut s = QpSolver::setup(&p, QpSettings::default()).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!(s.solution().x.is_empty());
    // n = 1, unconstrained: x = −g/h
    let mut s = QpSolver::setup(
        &QpProblem {
            h: &[2.0],
            g: &[1.0],
            ..Default::default()
        },
        QpSettings::default(),
    )
    .unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!((s.solution().x[0] + 0.5).abs() < 1e-15);
    // Bounds left empty mean none.
    assert_eq!(s.dims().n, 1);
    s.update_bounds(&[0.0], &[1.0]).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert_eq!(s.solution().x[0], 0.0);
    s.update_bounds(&[], &[]).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    assert!((s.solution().x[0] + 0.5).abs() < 1e-15);
}
