//! Zero heap allocations in every `update_*` call and in `solve` (warm and cold, active set,
//! proximal rounds, infeasible problems, the ADMM method and the ADMM fall-back) after set-up.
//!
//! The binary's counting global allocator (`hylo_testkit::CountingAllocator`) counts the test's
//! own thread and fills fresh memory with 0x7F (as faer's tests do), so that a buffer read before
//! it is written shows up as garbage rather than as a lucky zero.
use crate::common::*;
use hylo_solver::{QpMethod, QpSettings, QpSolver, SolveStatus};
use hylo_testkit::allocations_during as count;

/// A drifting sequence of QPs of one shape, built before counting.
fn sequence(seed: u64, n: usize, m_eq: usize, m: usize, psd: bool) -> Vec<DenseQp> {
    let mut r = rng(seed);
    let base_h = if psd {
        random_psd(&mut r, n, n / 2, 0.0)
    } else {
        random_psd(&mut r, n, n, 0.1)
    };
    let x0 = rand_vec(&mut r, n);
    let eq: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(&mut r, n)).collect();
    let (rows, lo, hi) = random_rows(&mut r, n, m, &x0);
    let (lb, ub) = random_box(&mut r, n, &x0, 0.0);
    let g0 = rand_vec(&mut r, n);
    (0..60)
        .map(|t| {
            let s = (t as f64 * 0.1).sin();
            let mut qp = DenseQp::new(n);
            // H(t) = (1 + 0.05 s) H₀: changes every tick, stays (semi)definite
            qp.h = base_h.iter().map(|v| v * (1.0 + 0.05 * s)).collect();
            qp.g = g0.iter().map(|v| 4.0 * v * (1.0 + 0.2 * s)).collect();
            let b: Vec<f64> = eq.iter().map(|a| dot(a, &x0) + 0.01 * s).collect();
            qp.set_eq_rows(&eq, &b);
            qp.set_c_rows(&rows, &lo, &hi);
            qp.lb = lb.clone();
            qp.ub = ub.clone();
            qp
        })
        .collect()
}

fn run(name: &str, seq: &[DenseQp], settings: QpSettings, warm: bool) -> usize {
    let mut s = QpSolver::setup(&seq[0].problem(), settings).expect("setup");
    let mut total = 0;
    let mut usable = 0;
    let mut admm_iterations = 0;
    for qp in seq {
        let (res, a) = count(|| {
            s.update_hessian(&qp.h).unwrap();
            s.update_linear_cost(&qp.g).unwrap();
            s.update_eq(&qp.a_eq, &qp.b_eq).unwrap();
            s.update_eq_rhs(&qp.b_eq).unwrap();
            s.update_ineq_matrix(&qp.c).unwrap();
            s.update_ineq_bounds(&qp.lo, &qp.hi).unwrap();
            s.update_bounds(&qp.lb, &qp.ub).unwrap();
            if !warm {
                s.reset_warm_start();
            }
            let st = s.solve();
            let _ = s.solution();
            let _ = s.info();
            st
        });
        usable += res.is_usable() as usize;
        total += a;
        // The path under test really ran.
        let info = s.info();
        admm_iterations += info.admm_iterations;
        if settings.method == QpMethod::Admm || settings.max_iter == 1 {
            assert!(info.admm_iterations > 0, "{name}: ADMM did not run");
        }
        if settings.max_iter == 1 {
            assert!(info.fallback_used, "{name}: the fall-back did not run");
        }
    }
    // Refused updates must not allocate either.
    let bad = vec![f64::NAN; seq[0].n];
    let (_, a) = count(|| {
        let _ = s.update_linear_cost(&[]);
        let _ = s.update_bounds(&[1.0], &[0.0]);
        let _ = s.update_linear_cost(&bad);
        let _ = s.update_hessian(&bad);
    });
    total += a;
    println!(
        "{name}: {usable}/{} usable, {admm_iterations} ADMM iterations, {total} allocations",
        seq.len()
    );
    total
}

/// The sequences and settings of the update-and-solve test.
fn sequences() -> [(&'static str, Vec<DenseQp>); 4] {
    [
        ("ik", sequence(1, 47, 3, 0, false)),
        ("mpc", sequence(2, 32, 0, 64, false)),
        ("mixed", sequence(3, 40, 5, 60, false)),
        ("psd", sequence(4, 30, 2, 20, true)),
    ]
}

fn admm() -> QpSettings {
    QpSettings {
        method: QpMethod::Admm,
        ..Default::default()
    }
}

#[test]
fn updates_and_solves_allocate_nothing_warm_cold_admm_and_fallback() {
    let active = QpSettings::default();
    // ADMM capped at 200 iterations: some ticks converge, the others stop at the cap, and both
    // are polished (the cap keeps the test short under qemu; uncapped it ran 440,000 iterations).
    let capped = hylo_solver::AdmmSettings {
        max_iter: 200,
        ..Default::default()
    };
    let admm = QpSettings {
        admm: capped,
        ..admm()
    };
    let admm_raw = QpSettings {
        method: QpMethod::Admm,
        admm: hylo_solver::AdmmSettings {
            polish: false,
            ..capped
        },
        ..Default::default()
    };
    // max_iter = 1: the active set gives up at once and ADMM runs as the fall-back.
    let fallback = QpSettings {
        max_iter: 1,
        admm: capped,
        ..Default::default()
    };
    let mut failures = vec![];
    for (name, seq) in &sequences() {
        for (what, settings, warm) in [
            ("warm", active, true),
            ("cold", active, false),
            ("admm", admm, true),
            ("admm raw", admm_raw, false),
            ("fallback", fallback, false),
        ] {
            let name = format!("{name} {what}");
            let allocations = run(&name, seq, settings, warm);
            if allocations != 0 {
                failures.push(format!("{name}: {allocations} allocations"));
            }
        }
    }
    assert!(failures.is_empty(), "allocated: {failures:?}");
}

#[test]
fn infeasible_problems_are_detected_without_allocating() {
    // Infeasible problems: the active set and ADMM both say so without allocating.
    let mut inf = sequence(3, 40, 5, 60, false).swap_remove(0);
    let m = inf.m_eq();
    let row = inf.eq_row(0);
    let mut rows: Vec<Vec<f64>> = (0..m).map(|i| inf.eq_row(i)).collect();
    rows.push(row.iter().map(|v| 2.0 * v).collect());
    let mut b = inf.b_eq.clone();
    b.push(2.0 * b[0] + 1.0);
    inf.set_eq_rows(&rows, &b);
    for (name, settings) in [
        ("infeasible active set", QpSettings::default()),
        ("infeasible admm", admm()),
    ] {
        let mut s = QpSolver::setup(&inf.problem(), settings).unwrap();
        let (st, a) = count(|| s.solve());
        println!("{name}: {st:?}, {a} allocations");
        assert_eq!(a, 0, "{name}: allocated");
        assert_eq!(st, SolveStatus::PrimalInfeasible, "{name}");
    }
}

#[test]
fn warm_start_and_active_set_guesses_allocate_nothing() {
    let mpc = sequence(2, 32, 0, 64, false);
    let mut s = QpSolver::setup(&mpc[0].problem(), QpSettings::default()).unwrap();
    let _ = s.solve();
    let x = s.solution().x.to_vec();
    let states = (
        s.solution().ineq_state.to_vec(),
        s.solution().bound_state.to_vec(),
    );
    let (_, a) = count(|| {
        s.warm_start(&x, None).unwrap();
        let _ = s.solve();
        s.set_active_set(&states.0, &states.1).unwrap();
        let _ = s.solve();
        s.reset_warm_start();
        let _ = s.solve();
    });
    assert_eq!(a, 0, "warm_start/set_active_set/reset allocated");
}
