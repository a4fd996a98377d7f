//! Warm starts: sequences of 200 slowly drifting problems solved warm (the previous active
//! set) and cold agree; warm starts take fewer iterations; the working-set factorisation is
//! reused when only g and the bounds move; explicit warm starts and resets behave.
use crate::common::*;
use hylo_solver::{QpSettings, QpSolver, SolveStatus, WarmDuals};

#[derive(Clone, Copy)]
enum Drift {
    /// Everything drifts: H, g, A_eq, b_eq, C, lo, hi, bounds.
    All,
    /// MPC-like: fixed H and C, g and the bounds drift.
    LinearAndBounds,
    /// IK-like: H and the equalities drift, bounds fixed.
    HessianAndEqualities,
}

fn drifting(seed: u64, n: usize, m_eq: usize, m: usize, psd: bool, drift: Drift) -> Vec<DenseQp> {
    let mut r = rng(seed);
    let h0 = if psd {
        random_psd(&mut r, n, n / 2, 0.0)
    } else {
        random_psd(&mut r, n, n, 0.1)
    };
    let h1 = random_psd(&mut r, n, 2, 0.0);
    let x0 = rand_vec(&mut r, n);
    let eq0: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(&mut r, n)).collect();
    let eq1: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(&mut r, n)).collect();
    let (rows0, lo0, hi0) = random_rows(&mut r, n, m, &x0);
    let rows1: Vec<Vec<f64>> = (0..m).map(|_| rand_vec(&mut r, n)).collect();
    let (lb0, ub0) = random_box(&mut r, n, &x0, if psd { 0.0 } else { 0.3 });
    let g0: Vec<f64> = rand_vec(&mut r, n).iter().map(|v| 5.0 * v).collect();
    let g1 = rand_vec(&mut r, n);
    (0..200)
        .map(|t| {
            let s = 0.02 * t as f64;
            let (a, b) = (s.sin(), (1.3 * s).cos());
            let mut qp = DenseQp::new(n);
            let moves_h = matches!(drift, Drift::All | Drift::HessianAndEqualities);
            qp.h = h0
                .iter()
                .zip(&h1)
                .map(|(u, v)| u + if moves_h { 0.2 * (1.0 + a) * v } else { 0.0 })
                .collect();
            let moves_g = matches!(drift, Drift::All | Drift::LinearAndBounds);
            qp.g = g0
                .iter()
                .zip(&g1)
                .map(|(u, v)| u + if moves_g { 2.0 * a * v } else { 0.0 })
                .collect();
            let moves_eq = matches!(drift, Drift::All | Drift::HessianAndEqualities);
            let eq: Vec<Vec<f64>> = eq0
                .iter()
                .zip(&eq1)
                .map(|(u, v)| {
                    u.iter()
                        .zip(v)
                        .map(|(p, q)| p + if moves_eq { 0.1 * b * q } else { 0.0 })
                        .collect()
                })
                .collect();
            let be: Vec<f64> = eq.iter().map(|row| dot(row, &x0)).collect();
            qp.set_eq_rows(&eq, &be);
            let moves_c = matches!(drift, Drift::All);
            let rows: Vec<Vec<f64>> = rows0
                .iter()
                .zip(&rows1)
                .map(|(u, v)| {
                    u.iter()
                        .zip(v)
                        .map(|(p, q)| p + if moves_c { 0.05 * a * q } else { 0.0 })
                        .collect()
                })
                .collect();
            let shift = if matches!(drift, Drift::HessianAndEqualities) {
                0.0
            } else {
                0.1 * b
            };
            let lo: Vec<f64> = lo0.iter().map(|v| v + shift).collect();
            let hi: Vec<f64> = hi0.iter().map(|v| v + shift).collect();
            // x0 stays feasible for the rows after the shift: re-centre the bounds on it.
            let centre: Vec<f64> = rows.iter().map(|row| dot(row, &x0)).collect();
            let lo: Vec<f64> = lo
                .iter()
                .zip(&centre)
                .map(|(l, c)| if l.is_finite() { l.min(*c - 0.01) } else { *l })
                .collect();
            let hi: Vec<f64> = hi
                .iter()
                .zip(&centre)
                .map(|(h, c)| if h.is_finite() { h.max(*c + 0.01) } else { *h })
                .collect();
            qp.set_c_rows(&rows, &lo, &hi);
            qp.lb = lb0.iter().map(|v| v - shift.abs()).collect();
            qp.ub = ub0.iter().map(|v| v + shift.abs()).collect();
            qp
        })
        .collect()
}

fn apply(s: &mut QpSolver, qp: &DenseQp) {
    s.update_hessian(&qp.h).unwrap();
    s.update_linear_cost(&qp.g).unwrap();
    s.update_eq(&qp.a_eq, &qp.b_eq).unwrap();
    s.update_ineq_matrix(&qp.c).unwrap();
    s.update_ineq_bounds(&qp.lo, &qp.hi).unwrap();
    s.update_bounds(&qp.lb, &qp.ub).unwrap();
}

/// Solves the sequence warm and cold; returns (warm iterations, cold iterations, ticks where
/// the working-set factorisation was reused).
fn compare(name: &str, seq: &[DenseQp]) -> (usize, usize, usize) {
    let mut warm = QpSolver::setup(&seq[0].problem(), QpSettings::default()).unwrap();
    let cold_settings = QpSettings {
        warm_start: false,
        ..Default::default()
    };
    let mut cold = QpSolver::setup(&seq[0].problem(), cold_settings).unwrap();
    let (mut iw, mut ic, mut reused) = (0, 0, 0);
    for (t, qp) in seq.iter().enumerate() {
        apply(&mut warm, qp);
        apply(&mut cold, qp);
        let (sw, sc) = (warm.solve(), cold.solve());
        assert_eq!(
            sw,
            SolveStatus::Solved,
            "{name} tick {t}: warm {:?}",
            warm.info()
        );
        assert_eq!(
            sc,
            SolveStatus::Solved,
            "{name} tick {t}: cold {:?}",
            cold.info()
        );
        if t > 0 {
            assert!(warm.info().warm_started, "{name} tick {t}");
        }
        assert!(!cold.info().warm_started, "{name} tick {t}");
        let (xw, xc) = (warm.solution().x, cold.solution().x);
        let scale = xc.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        let err = xw
            .iter()
            .zip(xc)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let psd = warm.info().proximal;
        let tol = if psd { 1e-5 } else { 1e-8 };
        let (ow, oc) = (warm.info().objective, cold.info().objective);
        assert!(
            (ow - oc).abs() <= 1e-8 * oc.abs().max(1.0),
            "{name} tick {t}: objective {ow} vs {oc}"
        );
        assert!(
            err <= tol * scale,
            "{name} tick {t}: warm and cold differ by {err}"
        );
        let k = kkt(qp, &warm.solution());
        assert!(
            k.primal <= 1e-8 && k.dual <= 1e-8 && k.complementarity <= 1e-8,
            "{name} tick {t}: {k:?}"
        );
        iw += warm.info().iterations;
        ic += cold.info().iterations;
        reused += warm.info().factorization_reused as usize;
    }
    println!("{name}: {iw} warm vs {ic} cold iterations, factorisation reused on {reused} ticks");
    (iw, ic, reused)
}

#[test]
fn drifting_mixed_problems_agree_warm_and_cold() {
    let (iw, ic, _) = compare("mixed", &drifting(10, 40, 4, 60, false, Drift::All));
    assert!(2 * iw < ic, "warm {iw} vs cold {ic}");
}

#[test]
fn drifting_mpc_like_problems_reuse_the_factorisation() {
    let (iw, ic, reused) = compare(
        "mpc-like",
        &drifting(11, 32, 0, 64, false, Drift::LinearAndBounds),
    );
    assert!(2 * iw < ic, "warm {iw} vs cold {ic}");
    // H and C never change: every warm tick after the first keeps L_W D_W L_Wᵀ.
    assert_eq!(reused, 199);
}

#[test]
fn drifting_ik_like_problems_agree_warm_and_cold() {
    let (iw, ic, reused) = compare(
        "ik-like",
        &drifting(12, 47, 3, 0, false, Drift::HessianAndEqualities),
    );
    assert!(iw < ic, "warm {iw} vs cold {ic}");
    assert_eq!(
        reused, 0,
        "H changes every tick: the working set must be refactorised"
    );
}

#[test]
fn drifting_semidefinite_problems_agree_warm_and_cold() {
    let (iw, ic, _) = compare("semidefinite", &drifting(13, 30, 2, 20, true, Drift::All));
    assert!(iw < ic, "warm {iw} vs cold {ic}");
}

/// DAQP `05_warmstart.cpp`: solve, perturb, solve again warm and cold.
#[test]
fn a_warm_start_takes_fewer_iterations_than_a_cold_start() {
    let mut r = rng(20);
    let mut fewer = 0;
    let cases = 50;
    for case in 0..cases {
        let n = 10 + case;
        let mut qp = DenseQp::new(n);
        qp.h = random_psd(&mut r, n, n, 0.1);
        qp.g = rand_vec(&mut r, n).iter().map(|v| 10.0 * v).collect();
        let x0 = rand_vec(&mut r, n);
        let (rows, lo, hi) = random_rows(&mut r, n, 2 * n, &x0);
        qp.set_c_rows(&rows, &lo, &hi);
        (qp.lb, qp.ub) = random_box(&mut r, n, &x0, 0.0);
        let mut warm = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
        assert_eq!(warm.solve(), SolveStatus::Solved);
        let g: Vec<f64> = qp.g.iter().map(|v| v * 1.01 + 0.001).collect();
        warm.update_linear_cost(&g).unwrap();
        let mut cold = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
        cold.update_linear_cost(&g).unwrap();
        assert_eq!(warm.solve(), SolveStatus::Solved);
        assert_eq!(cold.solve(), SolveStatus::Solved);
        let (iw, ic) = (warm.info().iterations, cold.info().iterations);
        assert!(iw <= ic, "case {case}: warm {iw} > cold {ic}");
        fewer += (iw < ic) as usize;
    }
    assert!(
        fewer >= cases - 2,
        "warm strictly fewer on only {fewer} of {cases}"
    );
}

fn solved_mixed(seed: u64, n: usize) -> (DenseQp, QpSolver) {
    let mut r = rng(seed);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(&mut r, n, n, 0.1);
    qp.g = rand_vec(&mut r, n).iter().map(|v| 10.0 * v).collect();
    let x0 = rand_vec(&mut r, n);
    let eq: Vec<Vec<f64>> = (0..3).map(|_| rand_vec(&mut r, n)).collect();
    let b: Vec<f64> = eq.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&eq, &b);
    let (rows, lo, hi) = random_rows(&mut r, n, 2 * n, &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(&mut r, n, &x0, 0.0);
    let mut s = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    assert_eq!(s.solve(), SolveStatus::Solved);
    (qp, s)
}

#[test]
fn explicit_warm_start_from_the_solution_needs_one_iteration() {
    let (qp, s) = solved_mixed(30, 30);
    let sol = s.solution();
    let (x, ye, yi, yb) = (
        sol.x.to_vec(),
        sol.y_eq.to_vec(),
        sol.y_ineq.to_vec(),
        sol.y_bounds.to_vec(),
    );
    let active = sol
        .ineq_state
        .iter()
        .chain(sol.bound_state)
        .filter(|s| s.is_active())
        .count();
    assert!(active > 3, "the fixture must have active inequalities");
    let mut fresh = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    fresh
        .warm_start(
            &x,
            Some(WarmDuals {
                y_eq: &ye,
                y_ineq: &yi,
                y_bounds: &yb,
            }),
        )
        .unwrap();
    assert_eq!(fresh.solve(), SolveStatus::Solved);
    assert!(fresh.info().warm_started);
    assert_eq!(fresh.info().iterations, 1, "{:?}", fresh.info());
    // From x alone the active set is read off the constraints x meets.
    let mut fresh = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    fresh.warm_start(&x, None).unwrap();
    assert_eq!(fresh.solve(), SolveStatus::Solved);
    assert!(fresh.info().iterations <= 2, "{:?}", fresh.info());
    let err = fresh
        .solution()
        .x
        .iter()
        .zip(&x)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(err < 1e-9);
}

#[test]
fn set_active_set_and_reset_warm_start() {
    let (qp, s) = solved_mixed(31, 25);
    let (ineq, bounds) = (
        s.solution().ineq_state.to_vec(),
        s.solution().bound_state.to_vec(),
    );
    let mut fresh = QpSolver::setup(&qp.problem(), QpSettings::default()).unwrap();
    fresh.set_active_set(&ineq, &bounds).unwrap();
    assert_eq!(fresh.solve(), SolveStatus::Solved);
    assert!(fresh.info().warm_started);
    assert!(fresh.info().iterations <= 2, "{:?}", fresh.info());
    fresh.reset_warm_start();
    assert_eq!(fresh.solve(), SolveStatus::Solved);
    assert!(!fresh.info().warm_started);
    assert!(fresh.info().iterations > 2);
    // Warm start off: every solve is cold, but a given guess still applies once.
    let mut off = QpSolver::setup(
        &qp.problem(),
        QpSettings {
            warm_start: false,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(off.solve(), SolveStatus::Solved);
    assert_eq!(off.solve(), SolveStatus::Solved);
    assert!(!off.info().warm_started);
    off.set_active_set(&ineq, &bounds).unwrap();
    assert_eq!(off.solve(), SolveStatus::Solved);
    assert!(off.info().warm_started);
}
