//! The dense Maros–Meszaros set (62 hard convex QPs, `shared/qp/maros-meszaros/`): no solve
//! may answer wrongly. All 62 problems are feasible and bounded (PIQP and Clarabel solve each
//! to 1e-9), so a wrong status is:
//! * `PrimalInfeasible` or `DualInfeasible`, or a set-up refusal;
//! * `Solved` with a residual above the tolerance the settings state (judged here with
//!   qpbenchmark's formulas, computed independently of the solver);
//! * `SolvedInaccurate` with a residual above `inaccurate_tol · (1 + scale)`;
//! * a non-finite number in the solution.
//!
//! A failure status (`MaxIterations`, `NumericalError`, ...) is not wrong. Run at qpbenchmark's
//! mid and high accuracy (`Tolerances::absolute(1e-6)`, `1e-9`) with the reliable preset and
//! at mid with the default settings, each problem once, with iteration caps that bound the run
//! time.
use hylo_solver::{QpSettings, QpSolver, SolveStatus, Tolerances};
use hylo_testkit::maros_meszaros::{self as mm, MmProblem, Score};
use std::cmp::Ordering;

/// Why `(status, score)` is a wrong answer under `s`, if it is.
fn wrong(s: &QpSettings, st: SolveStatus, sc: &Score, finite: bool) -> Option<String> {
    let e = &s.eps;
    if !finite {
        return Some("non-finite solution".into());
    }
    let solved_limits = [
        (
            "primal",
            sc.primal,
            e.primal_abs + e.primal_rel * sc.primal_scale,
        ),
        ("dual", sc.dual, e.dual_abs + e.dual_rel * sc.dual_scale),
        ("gap", sc.gap, e.gap_abs + e.gap_rel * sc.gap_scale),
    ];
    let i = s.inaccurate_tol;
    let inaccurate_limits = [
        ("primal", sc.primal, i * (1.0 + sc.primal_scale)),
        ("dual", sc.dual, i * (1.0 + sc.dual_scale)),
        ("gap", sc.gap, i * (1.0 + sc.gap_scale)),
    ];
    let over = |limits: &[(&str, f64, f64); 3]| {
        limits
            .iter()
            .filter(|(_, v, lim)| {
                !matches!(v.partial_cmp(lim), Some(Ordering::Less | Ordering::Equal))
            })
            .map(|(name, v, lim)| format!("{name} {v:.2e} > {lim:.2e}"))
            .collect::<Vec<_>>()
    };
    match st {
        SolveStatus::PrimalInfeasible | SolveStatus::DualInfeasible => {
            Some(format!("{st:?} on a feasible, bounded problem"))
        }
        SolveStatus::Solved => {
            let o = over(&solved_limits);
            (!o.is_empty()).then(|| format!("Solved with {}", o.join(", ")))
        }
        SolveStatus::SolvedInaccurate => {
            let o = over(&inaccurate_limits);
            (!o.is_empty()).then(|| format!("SolvedInaccurate with {}", o.join(", ")))
        }
        _ => None,
    }
}

/// Solves every problem under `s`; returns the wrong answers and prints one line per problem.
fn run(problems: &[MmProblem], label: &str, s: QpSettings) -> Vec<String> {
    let mut bad = Vec::new();
    let mut solved = 0;
    for p in problems {
        let mut qp = match QpSolver::setup(&p.problem(), s) {
            Ok(q) => q,
            Err(e) => {
                bad.push(format!("{label} {}: set-up refused: {e}", p.name));
                continue;
            }
        };
        let st = qp.solve();
        let sol = qp.solution();
        let finite = sol
            .x
            .iter()
            .chain(sol.y_eq)
            .chain(sol.y_ineq)
            .chain(sol.y_bounds)
            .all(|v| v.is_finite());
        let sc = p.score(&sol);
        solved += (st == SolveStatus::Solved) as usize;
        println!(
            "{label:>8} {:<9} n {:>3} rows {:>3}  {:<16} primal {:.1e} dual {:.1e} gap {:.1e}",
            p.name,
            p.qp.n,
            p.rows,
            format!("{st:?}"),
            sc.primal,
            sc.dual,
            sc.gap
        );
        if let Some(why) = wrong(&s, st, &sc, finite) {
            bad.push(format!("{label} {}: {why}", p.name));
        }
    }
    println!("{label}: {solved} of {} solved", problems.len());
    bad
}

/// The reliable preset at mid accuracy, with caps that keep the run short (a capped solve may
/// fail; it may not answer wrongly).
fn capped_mid() -> QpSettings {
    let reliable = QpSettings::reliable();
    QpSettings {
        eps: Tolerances::absolute(1e-6),
        max_iter: 2000,
        ipm_max_iter: 60,
        admm: capped_admm(),
        ..reliable
    }
}

fn capped_admm() -> hylo_solver::AdmmSettings {
    hylo_solver::AdmmSettings {
        max_iter: 200,
        ..QpSettings::reliable().admm
    }
}

/// Runs the whole set under `s` and fails on any wrong status. (One test per setting, so that
/// the test threads share the three runs.)
fn no_wrong_status(label: &str, s: QpSettings) {
    let bad = run(&mm::load_all(), label, s);
    assert!(bad.is_empty(), "wrong statuses:\n{}", bad.join("\n"));
}

#[test]
fn no_wrong_status_at_mid_accuracy_with_the_reliable_preset() {
    no_wrong_status("mid", capped_mid());
}

#[test]
fn no_wrong_status_at_high_accuracy_with_the_reliable_preset() {
    let high = QpSettings {
        eps: Tolerances::absolute(1e-9),
        ..capped_mid()
    };
    no_wrong_status("high", high);
}

#[test]
fn no_wrong_status_with_the_default_settings() {
    let default = QpSettings {
        admm: capped_admm(),
        ..QpSettings::default()
    };
    no_wrong_status("default", default);
}
