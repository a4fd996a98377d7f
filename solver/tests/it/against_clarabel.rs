//! 2,050 random QPs of every class, n from 1 to 100, solved by hylo-solver and by clarabel
//! (tolerances 1e-10): bounds only, equalities only, mixed, degenerate (duplicated rows,
//! redundant and all-zero equalities, lo = hi, vertex solutions with many active constraints),
//! semidefinite H, and infeasible problems. Objectives agree to 1e-6 relative, our KKT
//! residuals (computed here, independently) are at most 1e-8, and both say "infeasible" on the
//! infeasible ones.
use crate::common::*;
use hylo_solver::{QpSettings, QpSolver, SolveStatus};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

const KKT_TOL: f64 = 1e-8;

enum Expect {
    /// Compare with clarabel.
    Feasible,
    /// Compare with clarabel and with the known unique solution.
    Known(Vec<f64>),
    /// Both solvers must report infeasibility.
    Infeasible,
}

fn size(r: &mut ChaCha8Rng, case: usize) -> usize {
    // Cover 1..=100, with small sizes more often (they are the most degenerate).
    if case % 4 == 0 {
        r.gen_range(1..=12)
    } else {
        r.gen_range(1..=100)
    }
}

fn check(class: &str, case: usize, qp: &DenseQp, expect: Expect) {
    let mut s = QpSolver::setup(&qp.problem(), QpSettings::default())
        .unwrap_or_else(|e| panic!("{class} #{case}: setup failed: {e}"));
    let status = s.solve();
    let reference = clarabel(qp);
    let sol = s.solution();
    assert!(sol
        .x
        .iter()
        .chain(sol.y_ineq)
        .chain(sol.y_eq)
        .chain(sol.y_bounds)
        .all(|v| v.is_finite()));
    match expect {
        Expect::Infeasible => {
            assert!(
                matches!(reference, Reference::Infeasible),
                "{class} #{case}: clarabel did not find the infeasible problem infeasible: {reference:?}"
            );
            assert_eq!(
                status,
                SolveStatus::PrimalInfeasible,
                "{class} #{case} (n={})",
                qp.n
            );
        }
        Expect::Feasible | Expect::Known(_) => {
            let Reference::Solved { objective, .. } = reference else {
                panic!("{class} #{case}: clarabel failed on a feasible problem: {reference:?}");
            };
            assert_eq!(
                status,
                SolveStatus::Solved,
                "{class} #{case} (n={}, info {:?})",
                qp.n,
                s.info()
            );
            let k = kkt(qp, &sol);
            assert!(
                k.primal <= KKT_TOL
                    && k.dual <= KKT_TOL
                    && k.complementarity <= KKT_TOL
                    && k.sign <= KKT_TOL,
                "{class} #{case} (n={}): KKT {k:?}",
                qp.n
            );
            let ours = qp.objective(sol.x);
            assert!(
                (ours - objective).abs() <= 1e-6 * objective.abs().max(1.0),
                "{class} #{case} (n={}): objective {ours} vs clarabel {objective}",
                qp.n
            );
            if let Expect::Known(xs) = expect {
                let err = xs
                    .iter()
                    .zip(sol.x)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                assert!(
                    err <= 1e-6,
                    "{class} #{case}: x differs from the constructed solution by {err}"
                );
            }
        }
    }
}

fn bounds_only(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    let n = size(r, case);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(r, n, n + 2, 0.1);
    qp.g = rand_vec(r, n).iter().map(|v| 3.0 * v).collect();
    let x0 = rand_vec(r, n);
    (qp.lb, qp.ub) = random_box(r, n, &x0, 0.2);
    (qp, Expect::Feasible)
}

fn equalities_only(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    let n = size(r, case);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(r, n, n, 0.05);
    qp.g = rand_vec(r, n);
    let m_eq = r.gen_range(1..=n);
    let x0 = rand_vec(r, n);
    let rows: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(r, n)).collect();
    let b: Vec<f64> = rows.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&rows, &b);
    (qp, Expect::Feasible)
}

fn mixed(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    let n = size(r, case);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(r, n, n + 1, 0.05);
    qp.g = rand_vec(r, n).iter().map(|v| 5.0 * v).collect();
    let x0 = rand_vec(r, n);
    let m_eq = r.gen_range(0..=n / 3);
    let rows: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(r, n)).collect();
    let b: Vec<f64> = rows.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&rows, &b);
    let m = r.gen_range(0..=2 * n);
    let (rows, lo, hi) = random_rows(r, n, m, &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(r, n, &x0, 0.3);
    (qp, Expect::Feasible)
}

/// Duplicated rows, redundant and zero equalities, lo = hi rows, fixed variables.
fn degenerate_rows(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    let n = size(r, case).max(2);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(r, n, n, 0.1);
    qp.g = rand_vec(r, n).iter().map(|v| 5.0 * v).collect();
    let x0 = rand_vec(r, n);
    // Equalities: independent rows, then linear combinations of them and zero rows.
    let k = r.gen_range(0..=n / 2);
    let mut eq: Vec<Vec<f64>> = (0..k).map(|_| rand_vec(r, n)).collect();
    for _ in 0..r.gen_range(0..=3) {
        if k == 0 {
            break;
        }
        let (a, b) = (r.gen_range(0..k), r.gen_range(0..k));
        let (u, v) = (randn(r), randn(r));
        eq.push((0..n).map(|j| u * eq[a][j] + v * eq[b][j]).collect());
    }
    for _ in 0..r.gen_range(0..=2) {
        eq.push(vec![0.0; n]);
    }
    let b: Vec<f64> = eq.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&eq, &b);
    // Inequalities: random rows, each possibly duplicated (same or a tighter bound), some lo = hi.
    let m = r.gen_range(1..=n + 5);
    let (mut rows, mut lo, mut hi) = random_rows(r, n, m, &x0);
    for i in 0..m {
        let t: f64 = r.gen();
        if t < 0.25 {
            rows.push(rows[i].clone());
            lo.push(lo[i]);
            hi.push(hi[i]);
        } else if t < 0.35 {
            rows.push(rows[i].iter().map(|v| 2.0 * v).collect());
            lo.push(2.0 * lo[i]);
            hi.push(2.0 * hi[i] - if hi[i].is_finite() { 0.001 } else { 0.0 });
        } else if t < 0.45 {
            let v = dot(&rows[i], &x0);
            lo[i] = v;
            hi[i] = v;
        }
    }
    qp.set_c_rows(&rows, &lo, &hi);
    (qp.lb, qp.ub) = random_box(r, n, &x0, 0.3);
    for j in 0..n {
        if r.gen::<f64>() < 0.05 {
            qp.lb[j] = x0[j];
            qp.ub[j] = x0[j];
        }
    }
    (qp, Expect::Feasible)
}

/// A known vertex solution: n independent constraints active with positive multipliers, plus
/// duplicates of active rows and weakly active rows (more than n active at the vertex).
fn vertex(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    let n = size(r, case);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(r, n, n, 0.2);
    let xs = rand_vec(r, n);
    let mut grad: Vec<f64> = (0..n)
        .map(|i| -(0..n).map(|j| qp.h[j * n + i] * xs[j]).sum::<f64>())
        .collect();
    let n_bounds = r.gen_range(0..=n);
    let (mut rows, mut lo, mut hi) = (vec![], vec![], vec![]);
    for j in 0..n {
        // g = −Hx* − Σ y a: active bound j at the lower or upper side with y ≠ 0.
        if j < n_bounds {
            let y = r.gen_range(0.1..2.0);
            if r.gen::<bool>() {
                qp.ub[j] = xs[j];
                qp.lb[j] = xs[j] - r.gen_range(0.1..1.0);
                grad[j] -= y;
            } else {
                qp.lb[j] = xs[j];
                qp.ub[j] = if r.gen::<bool>() { INF } else { xs[j] + 1.0 };
                grad[j] += y;
            }
        }
    }
    for _ in n_bounds..n {
        let row = rand_vec(r, n);
        let v = dot(&row, &xs);
        let y = r.gen_range(0.1..2.0);
        let upper = r.gen::<bool>();
        for j in 0..n {
            grad[j] -= if upper { y } else { -y } * row[j];
        }
        if upper {
            lo.push(if r.gen::<bool>() { -INF } else { v - 1.0 });
            hi.push(v);
        } else {
            lo.push(v);
            hi.push(INF);
        }
        rows.push(row);
    }
    // Duplicates of active rows and weakly active rows (multiplier zero).
    let active = rows.len();
    for i in 0..active {
        if r.gen::<f64>() < 0.3 {
            rows.push(rows[i].clone());
            lo.push(lo[i]);
            hi.push(hi[i]);
        }
    }
    for _ in 0..r.gen_range(0..=3) {
        let row = rand_vec(r, n);
        let v = dot(&row, &xs);
        rows.push(row);
        lo.push(-INF);
        hi.push(v);
    }
    // Inactive rows.
    let extra = r.gen_range(0..=n);
    let (more, mlo, mhi) = random_rows(r, n, extra, &xs);
    rows.extend(more);
    lo.extend(mlo);
    hi.extend(mhi);
    qp.set_c_rows(&rows, &lo, &hi);
    qp.g = grad;
    (qp, Expect::Known(xs))
}

fn degenerate(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    if case % 2 == 0 {
        degenerate_rows(r, case)
    } else {
        vertex(r, case)
    }
}

/// Semidefinite H (rank-deficient, or zero: an LP) with both bounds finite on every variable.
fn psd(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    let n = size(r, case);
    let mut qp = DenseQp::new(n);
    let rank = if case % 5 == 0 {
        0
    } else {
        r.gen_range(0..n.max(1))
    };
    qp.h = random_psd(r, n, rank, 0.0);
    qp.g = rand_vec(r, n);
    let x0 = rand_vec(r, n);
    (qp.lb, qp.ub) = random_box(r, n, &x0, 0.0);
    let m_eq = r.gen_range(0..=n / 4);
    let rows: Vec<Vec<f64>> = (0..m_eq).map(|_| rand_vec(r, n)).collect();
    let b: Vec<f64> = rows.iter().map(|a| dot(a, &x0)).collect();
    qp.set_eq_rows(&rows, &b);
    let m = r.gen_range(0..=n);
    let (rows, lo, hi) = random_rows(r, n, m, &x0);
    qp.set_c_rows(&rows, &lo, &hi);
    (qp, Expect::Feasible)
}

/// Infeasible by construction: a non-negative combination of rows contradicts its bounds,
/// equalities contradict the box, or a zero equality row has a non-zero right-hand side.
fn infeasible(r: &mut ChaCha8Rng, case: usize) -> (DenseQp, Expect) {
    let n = size(r, case);
    let mut qp = DenseQp::new(n);
    qp.h = random_psd(r, n, n, 0.1);
    qp.g = rand_vec(r, n);
    let x0 = rand_vec(r, n);
    match case % 4 {
        0 | 1 => {
            // Σ y_i c_i x ≤ Σ y_i hi_i and (−Σ y_i c_i) x ≤ −Σ y_i hi_i − gap.
            let k = r.gen_range(1..=n.min(6));
            let (mut rows, mut lo, mut hi) = (vec![], vec![], vec![]);
            let mut comb = vec![0.0; n];
            let mut rhs = 0.0;
            for _ in 0..k {
                let row = rand_vec(r, n);
                let h = dot(&row, &x0) + r.gen_range(0.0..1.0);
                let y = r.gen_range(0.2..1.0);
                for j in 0..n {
                    comb[j] += y * row[j];
                }
                rhs += y * h;
                rows.push(row);
                lo.push(if r.gen::<bool>() { -INF } else { h - 3.0 });
                hi.push(h);
            }
            rows.push(comb.iter().map(|v| -v).collect());
            lo.push(-INF);
            hi.push(-rhs - r.gen_range(0.01..1.0));
            let extra = r.gen_range(0..=n);
            let (more, mlo, mhi) = random_rows(r, n, extra, &x0);
            rows.extend(more);
            lo.extend(mlo);
            hi.extend(mhi);
            qp.set_c_rows(&rows, &lo, &hi);
            (qp.lb, qp.ub) = random_box(r, n, &x0, 0.5);
            // The box must not decide it alone: widen it to keep the certificate in the rows.
            for j in 0..n {
                qp.lb[j] -= 10.0;
                qp.ub[j] += 10.0;
            }
        }
        2 => {
            // a x = b with b beyond what the box allows.
            (qp.lb, qp.ub) = random_box(r, n, &x0, 0.0);
            let a = rand_vec(r, n);
            let reach: f64 = (0..n)
                .map(|j| a[j].abs() * (qp.ub[j] - qp.lb[j]).abs() + a[j] * qp.lb[j].min(qp.ub[j]))
                .sum();
            let max_ax: f64 = (0..n).map(|j| (a[j] * qp.lb[j]).max(a[j] * qp.ub[j])).sum();
            let _ = reach;
            let k = r.gen_range(0..=n / 3);
            let mut rows: Vec<Vec<f64>> = (0..k).map(|_| rand_vec(r, n)).collect();
            let mut b: Vec<f64> = rows.iter().map(|row| dot(row, &x0)).collect();
            rows.push(a);
            b.push(max_ax + r.gen_range(0.01..1.0));
            qp.set_eq_rows(&rows, &b);
        }
        _ => {
            // Inconsistent duplicate equalities, or a zero row with a non-zero right-hand side.
            let a = rand_vec(r, n);
            let v = dot(&a, &x0);
            if r.gen::<bool>() {
                qp.set_eq_rows(
                    &[a.clone(), a.iter().map(|t| 2.0 * t).collect()],
                    &[v, 2.0 * v + 0.5],
                );
            } else {
                qp.set_eq_rows(&[a, vec![0.0; n]], &[v, 0.3]);
            }
        }
    }
    (qp, Expect::Infeasible)
}

fn run(class: &str, seed: u64, count: usize, gen: fn(&mut ChaCha8Rng, usize) -> (DenseQp, Expect)) {
    let mut r = rng(seed);
    for case in 0..count {
        let (qp, expect) = gen(&mut r, case);
        check(class, case, &qp, expect);
    }
}

#[test]
fn bounds_only_350() {
    run("bounds_only", 1, 350, bounds_only);
}

#[test]
fn equalities_only_300() {
    run("equalities_only", 2, 300, equalities_only);
}

#[test]
fn mixed_450() {
    run("mixed", 3, 450, mixed);
}

#[test]
fn degenerate_400() {
    run("degenerate", 4, 400, degenerate);
}

#[test]
fn semidefinite_300() {
    run("semidefinite", 5, 300, psd);
}

#[test]
fn infeasible_250() {
    run("infeasible", 6, 250, infeasible);
}
