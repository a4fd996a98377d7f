//! The recorded controller QPs (`benches/data/*.qp`, `examples/record_qps.rs`) that the solver
//! benchmark replays: every file parses, has the controller's shapes (IK: 47 variables, rolling
//! equalities, bounds; MPC: 32 jerks, 64 rows), and every tick solves warm-started in order.

use hylo::qp_record::QpSequence;
use hylo_solver::{QpSettings, QpSolver};

fn check(name: &str, ticks: usize, n: usize) {
    let path = format!("{}/benches/data/{name}.qp", env!("CARGO_MANIFEST_DIR"));
    let seq = QpSequence::parse(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(seq.name, name);
    assert_eq!(seq.ticks.len(), ticks, "{name}");
    assert_eq!(seq.n, n, "{name}");
    let mut s = QpSolver::setup(&seq.ticks[0].problem(), QpSettings::default()).unwrap();
    for (i, t) in seq.ticks.iter().enumerate() {
        if t.h_changed {
            s.update_hessian(&t.h).unwrap();
        }
        s.update_linear_cost(&t.g).unwrap();
        if seq.m_eq > 0 {
            s.update_eq(&t.a_eq, &t.b_eq).unwrap();
        }
        if seq.m > 0 {
            if t.c_changed {
                s.update_ineq_matrix(&t.c).unwrap();
            }
            s.update_ineq_bounds(&t.lo, &t.hi).unwrap();
        }
        if !t.lb.is_empty() {
            s.update_bounds(&t.lb, &t.ub).unwrap();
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
