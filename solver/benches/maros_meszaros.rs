//! hylo-solver on the dense Maros–Meszaros set (62 problems, `shared/qp/maros-meszaros/`),
//! scored qpbenchmark's way: a problem succeeds at accuracy ε (1e-3 low, 1e-6 mid, 1e-9 high)
//! when the solver returns a usable solution whose primal residual, dual residual and duality
//! gap are all at most ε, the solver asked for exactly that (`Tolerances::absolute(ε)`); run
//! times (set-up and solve, as a user pays them) are compared by the shifted geometric mean
//! with a shift of 10 s and a failure counted as 1000 s.
//!
//! Run from the workspace root: `cargo bench --bench maros_meszaros` (`-- --default` for the
//! default settings instead of the reliable preset, `-- --repeat N` for the best of N runs,
//! `-- --ipm` for the interior point first, `-- --only NAME`, `-- --accuracy low|mid|high`).
use hylo_solver::{QpSettings, QpSolver, SolveStatus, Tolerances};
use hylo_testkit::maros_meszaros as mm;
use std::time::{Duration, Instant};

const SHIFT_S: f64 = 10.0;
const FAILURE_S: f64 = 1000.0;

struct Run {
    status: SolveStatus,
    /// Method of the returned point, active-set status, polish (from `SolveInfo`).
    how: String,
    score: mm::Score,
    time: Duration,
    success: bool,
}

fn solve(p: &mm::MmProblem, s: QpSettings, eps: f64, repeat: usize) -> Run {
    let mut best: Option<Run> = None;
    for _ in 0..repeat {
        let t0 = Instant::now();
        let (status, score) = match QpSolver::setup(&p.problem(), s) {
            Ok(mut qp) => {
                let st = qp.solve();
                let time = t0.elapsed();
                let sc = p.score(&qp.solution());
                let i = qp.info();
                let how = format!(
                    "{:?}{}{} it {}/{}/{}",
                    i.method,
                    if i.fallback_used {
                        format!(" after {:?}", i.active_set_status)
                    } else {
                        String::new()
                    },
                    if i.polished { " polished" } else { "" },
                    i.iterations,
                    i.ipm_iterations,
                    i.admm_iterations
                );
                let r = Run {
                    status: st,
                    how,
                    score: sc,
                    time,
                    success: st.is_usable() && sc.meets(eps),
                };
                if best.as_ref().is_none_or(|b| r.time < b.time) {
                    best = Some(r);
                }
                continue;
            }
            Err(_) => (SolveStatus::Unsolved, mm::Score::default()),
        };
        best = Some(Run {
            status,
            how: String::new(),
            score,
            time: t0.elapsed(),
            success: false,
        });
    }
    best.expect("repeat >= 1")
}

/// qpbenchmark's shifted geometric mean (seconds) of the run times, a failure as 1000 s.
fn shifted_geometric_mean(runs: &[Run]) -> f64 {
    let logs: f64 = runs
        .iter()
        .map(|r| {
            let t = if r.success {
                r.time.as_secs_f64()
            } else {
                FAILURE_S
            };
            (t + SHIFT_S).ln()
        })
        .sum();
    (logs / runs.len() as f64).exp() - SHIFT_S
}

fn median_us(mut t: Vec<f64>) -> f64 {
    if t.is_empty() {
        return f64::NAN;
    }
    t.sort_by(f64::total_cmp);
    let k = t.len();
    if k % 2 == 1 {
        t[k / 2]
    } else {
        0.5 * (t[k / 2 - 1] + t[k / 2])
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let default = args.iter().any(|a| a == "--default");
    let repeat = args
        .iter()
        .position(|a| a == "--repeat")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(1usize)
        .max(1);
    let verbose = args.iter().any(|a| a == "--verbose");
    let ipm_first = args.iter().any(|a| a == "--ipm");
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let only = value("--only");
    let accuracy = value("--accuracy");
    // `cargo bench` passes `--bench`; any other filter is ignored (one benchmark here).
    let base = if default {
        QpSettings::default()
    } else {
        QpSettings::reliable()
    };
    let base = if ipm_first {
        QpSettings {
            method: hylo_solver::QpMethod::InteriorPoint,
            ..base
        }
    } else {
        base
    };
    let mut problems = mm::load_all();
    if let Some(name) = &only {
        problems.retain(|p| &p.name == name);
    }
    let preset = if default { "default" } else { "reliable" };
    println!(
        "hylo-solver, {preset} settings, on the {} dense Maros–Meszaros problems (best of {repeat})",
        problems.len()
    );
    println!(
        "{:<6} {:>9} {:>9} {:>12} {:>14} {:>12} {:>16}",
        "accuracy",
        "success",
        "small 33",
        "SGM (s)",
        "median (us)",
        "med. 33 (us)",
        "total time (s)"
    );
    let mut failures = Vec::new();
    for (label, eps) in [("low", 1e-3), ("mid", 1e-6), ("high", 1e-9)] {
        if accuracy.as_ref().is_some_and(|a| a != label) {
            continue;
        }
        let s = QpSettings {
            eps: Tolerances::absolute(eps),
            ..base
        };
        let runs: Vec<Run> = problems.iter().map(|p| solve(p, s, eps, repeat)).collect();
        let ok = runs.iter().filter(|r| r.success).count();
        let small: Vec<usize> = (0..problems.len())
            .filter(|&i| problems[i].is_small())
            .collect();
        let ok_small = small.iter().filter(|&&i| runs[i].success).count();
        let total: f64 = runs.iter().map(|r| r.time.as_secs_f64()).sum();
        let med = median_us(runs.iter().map(|r| r.time.as_secs_f64() * 1e6).collect());
        let med_small = median_us(
            small
                .iter()
                .map(|&i| runs[i].time.as_secs_f64() * 1e6)
                .collect(),
        );
        println!(
            "{label:<8} {:>8.1}% {:>8.1}% {:>12.3} {:>14.0} {:>12.0} {:>16.2}",
            100.0 * ok as f64 / runs.len() as f64,
            100.0 * ok_small as f64 / small.len() as f64,
            shifted_geometric_mean(&runs),
            med,
            med_small,
            total
        );
        for (p, r) in problems.iter().zip(&runs) {
            if verbose || !r.success {
                failures.push(format!(
                    "{label:<5} {:<9} n {:>3} rows {:>3} {:<16} primal {:.1e} dual {:.1e} gap {:.1e} {:>10.0} us  {}",
                    p.name,
                    p.qp.n,
                    p.rows,
                    format!("{:?}", r.status),
                    r.score.primal,
                    r.score.dual,
                    r.score.gap,
                    r.time.as_secs_f64() * 1e6,
                    r.how
                ));
            }
        }
    }
    println!("\nNot successful (or all with --verbose):");
    for f in failures {
        println!("{f}");
    }
}
