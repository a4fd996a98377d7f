//! The recorded controller QPs (`benches/data/*.qp`, `examples/record_qps.rs`) that the solver
//! benchmark replays: every file parses, has the controller's shapes (IK: 47 variables, rolling
//! equalities, bounds; MPC: 32 jerks, 64 rows), and every tick solves warm-started in order.

use hylo_solver::QpProblem;
use hylo_solver::{QpSettings, QpSolver};
use hylo_testkit::qp_record::{QpSequence, QpSequenceWriter};

fn check(name: &str, ticks: usize, n: usize) {
    let path = format!("{}/benches/data/{name}.qp", env!("CARGO_MANIFEST_DIR"));
    let seq = QpSequence::parse(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(seq.name, name);
    assert_eq!(seq.ticks.len(), ticks, "{name}");
    assert_eq!(seq.n, n, "{name}");
    let mut s = QpSolver::setup(&seq.ticks[0].qp.problem(), QpSettings::default()).unwrap();
    for (i, t) in seq.ticks.iter().enumerate() {
        if t.h_changed {
            s.update_hessian(&t.qp.h).unwrap();
        }
        s.update_linear_cost(&t.qp.g).unwrap();
        if seq.m_eq > 0 {
            s.update_eq(&t.qp.a_eq, &t.qp.b_eq).unwrap();
        }
        if seq.m > 0 {
            if t.c_changed {
                s.update_ineq_matrix(&t.qp.c).unwrap();
            }
            s.update_ineq_bounds(&t.qp.lo, &t.qp.hi).unwrap();
        }
        if !t.qp.lb.is_empty() {
            s.update_bounds(&t.qp.lb, &t.qp.ub).unwrap();
        }
        let status = s.solve();
        assert!(status.is_usable(), "{name}: tick {i}: {status:?}");
        assert!(s.solution().x.iter().all(|v| v.is_finite()));
    }
}

#[test]
fn mpc_recordings_solve() {
    for mode in ["drive", "walk", "crossing"] {
        check(&format!("mpc_{mode}"), 200, 32);
    }
}

#[test]
fn ik_recordings_solve() {
    for mode in ["drive", "walk", "crossing"] {
        check(&format!("ik_{mode}"), 50, 47);
    }
}

/// The format round trip (`hylo_testkit::qp_record`).
#[test]
fn a_written_sequence_reads_back() {
    let (n, m_eq, m) = (3, 1, 2);
    let h1 = [4.0, 1.0, 0.0, 1.0, 3.0, 0.0, 0.0, 0.0, 2.0];
    let h2 = [4.0, 1.5, 0.0, 1.5, 3.0, 0.0, 0.0, 0.0, 2.0];
    let a = [1.0, 0.0, -1.0];
    let c = [1.0, 0.0, 0.0, 1.0, 0.5, 0.0];
    let g1 = [0.1, -0.123456789123, 1e-300];
    let mut w = QpSequenceWriter::new("test", n, m_eq, m, "two ticks\nfor a test");
    for h in [&h1, &h2] {
        w.push(&QpProblem {
            h,
            g: &g1,
            a_eq: &a,
            b_eq: &[0.5],
            c: &c,
            lo: &[f64::NEG_INFINITY, -1.0],
            hi: &[1.0, f64::INFINITY],
            lb: &[],
            ub: &[],
        });
    }
    let text = w.finish();
    assert!(
        text.contains("\nA_eq =\n") && text.contains("\nC =\n"),
        "{text}"
    );
    let s = QpSequence::parse(&text).unwrap();
    assert_eq!((s.name.as_str(), s.n, s.m_eq, s.m), ("test", n, m_eq, m));
    assert_eq!(s.ticks.len(), 2);
    assert_eq!(s.ticks[0].qp.h, h1);
    assert_eq!(s.ticks[1].qp.h, h2);
    assert!(s.ticks[1].h_changed && !s.ticks[1].a_eq_changed && !s.ticks[1].c_changed);
    assert!(s.ticks[0].h_changed && s.ticks[0].a_eq_changed && s.ticks[0].c_changed);
    assert_eq!(s.ticks[1].qp.a_eq, a);
    assert_eq!(s.ticks[1].qp.c, c);
    assert_eq!(s.ticks[0].qp.lo, [f64::NEG_INFINITY, -1.0]);
    assert!((s.ticks[0].qp.g[1] + 0.1234568).abs() < 1e-15);
    assert_eq!(s.ticks[0].qp.g[2], 1e-300);
    assert!(s.ticks[0].qp.lb.is_empty());
}

#[test]
fn empty_matrices_are_unchanged_after_the_first_tick() {
    let mut w = QpSequenceWriter::new("empty", 1, 0, 0, "");
    for _ in 0..2 {
        w.push(&QpProblem {
            h: &[1.0],
            g: &[0.0],
            ..Default::default()
        });
    }
    let s = QpSequence::parse(&w.finish()).unwrap();
    assert!(s.ticks[0].a_eq_changed && s.ticks[0].c_changed);
    assert!(!s.ticks[1].h_changed && !s.ticks[1].a_eq_changed && !s.ticks[1].c_changed);
}

#[test]
fn errors_name_the_line() {
    let e = QpSequence::parse("hylo-qp-sequence 1\nname x\nn 1 m_eq 0 m 0\nticks 1\ntick 0\nH =\n")
        .unwrap_err();
    assert_eq!(e.line, 6);
    assert!(QpSequence::parse("something else").is_err());
}
