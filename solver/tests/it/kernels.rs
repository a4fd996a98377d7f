//! The kernels dispatched on this CPU (AVX2 and FMA on x86-64 if present, NEON on aarch64)
//! against the portable ones, through the solver as it ships (the crate's unit tests run the
//! portable kernels only).

use hylo_solver::{QpProblem, QpSettings, QpSolver, SolveStatus};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The portable kernels (used on CPUs without AVX2/FMA) give the same solutions as the
/// detected ones, on random mixed problems, warm and cold.
#[test]
fn portable_and_detected_kernels_agree() {
    let mut r = ChaCha8Rng::seed_from_u64(9);
    for case in 0..60 {
        let n = r.gen_range(1..=30);
        let m = r.gen_range(0..=2 * n);
        let m_eq = r.gen_range(0..=n / 3);
        let b: Vec<f64> = (0..n * n).map(|_| r.gen_range(-1.0..1.0)).collect();
        let mut h = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                h[j * n + i] = (0..n).map(|k| b[k * n + i] * b[k * n + j]).sum::<f64>()
                    + if i == j { 0.1 } else { 0.0 };
            }
        }
        let g: Vec<f64> = (0..n).map(|_| r.gen_range(-5.0..5.0)).collect();
        let a_eq: Vec<f64> = (0..m_eq * n).map(|_| r.gen_range(-1.0..1.0)).collect();
        let b_eq = vec![0.0; m_eq];
        let c: Vec<f64> = (0..m * n).map(|_| r.gen_range(-1.0..1.0)).collect();
        let lo: Vec<f64> = (0..m).map(|_| -r.gen_range(0.1..1.0)).collect();
        let hi: Vec<f64> = (0..m).map(|_| r.gen_range(0.1..1.0)).collect();
        let lb = vec![-1.0; n];
        let ub = vec![1.0; n];
        let p = QpProblem {
            h: &h,
            g: &g,
            a_eq: &a_eq,
            b_eq: &b_eq,
            c: &c,
            lo: &lo,
            hi: &hi,
            lb: &lb,
            ub: &ub,
        };
        let mut fast = QpSolver::setup(&p, QpSettings::default()).unwrap();
        let mut portable = QpSolver::setup(&p, QpSettings::default()).unwrap();
        portable.use_portable_kernels();
        for round in 0..2 {
            let g2: Vec<f64> = g.iter().map(|v| v * (1.0 + 0.1 * round as f64)).collect();
            fast.update_linear_cost(&g2).unwrap();
            portable.update_linear_cost(&g2).unwrap();
            let (a, b) = (fast.solve(), portable.solve());
            assert_eq!(a, b, "case {case}");
            assert_eq!(a, SolveStatus::Solved, "case {case}");
            let e = fast
                .solution()
                .x
                .iter()
                .zip(portable.solution().x)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(e < 1e-9, "case {case}: {e}");
            assert_eq!(fast.solution().ineq_state, portable.solution().ineq_state);
        }
    }
}
