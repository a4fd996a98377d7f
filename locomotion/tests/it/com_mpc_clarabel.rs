//! The MPC's QP, solved by clarabel (an independent interior-point solver, tolerances tightened to
//! 1e-10), gives the same jerks and the same CoM trajectory as the in-house solver, to 1e-6.

use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_dynamics::AxisState;
use hylo_locomotion::com_mpc::{ComMpc, ComMpcSettings, ComState, HardConstraints, MpcQp};
use hylo_solver::QpProblem;
use hylo_testkit::clarabel::Reference;
use nalgebra::Vector3;

/// Solves min ½xᵀHx + gᵀx s.t. lo ≤ Cx ≤ hi with clarabel (`hylo_testkit::clarabel`).
fn clarabel_solve(qp: &MpcQp) -> Vec<f64> {
    let problem = QpProblem {
        h: qp.hessian,
        g: qp.gradient,
        a_eq: &[],
        b_eq: &[],
        c: qp.constraint_matrix,
        lo: qp.lower,
        hi: qp.upper,
        lb: &[],
        ub: &[],
    };
    match hylo_testkit::clarabel::solve(&problem) {
        Reference::Solved { x, exact: true, .. } => x,
        other => panic!("clarabel: {other:?}"),
    }
}

fn compare(mpc: &ComMpc, what: &str) -> (usize, f64) {
    let ws = mpc.workspace();
    let qp = ws.qp();
    let ours = ws.jerks();
    // clarabel's solution of the QP as posed (in the QP's frame), turned to world axes
    let in_frame = clarabel_solve(&qp);
    let mut theirs = vec![0.0; qp.n];
    qp.to_world(&in_frame, &mut theirs);
    let scale = 1.0 + theirs.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let dx = ours
        .iter()
        .zip(&theirs)
        .fold(0.0f64, |a, (p, q)| a.max((p - q).abs()));
    assert!(
        dx <= 1e-6 * scale,
        "{what}: jerks differ by {dx} (scale {scale})"
    );
    // same trajectory: roll both out from the tick's start state
    let n = mpc.model().n_intervals();
    let x0 = ws.trajectory().knots()[0];
    let pred = mpc.model().prediction();
    let mut a = vec![AxisState::zeros(); n + 1];
    let mut b = vec![AxisState::zeros(); n + 1];
    let mut worst: f64 = 0.0;
    for axis in 0..2 {
        pred.rollout(&x0.axis(axis), &ours[axis * n..(axis + 1) * n], &mut a);
        pred.rollout(&x0.axis(axis), &theirs[axis * n..(axis + 1) * n], &mut b);
        for k in 0..=n {
            worst = worst.max((a[k] - b[k]).amax());
            // and the trajectory handed out is the rollout of our jerks
            assert!((ws.trajectory().knots()[k].axis(axis) - a[k]).amax() < 1e-12);
        }
    }
    assert!(worst <= 1e-6, "{what}: trajectories differ by {worst}");
    // active rows: those clarabel's solution holds at a bound
    let active = (0..qp.m)
        .filter(|&r| {
            let cx: f64 = (0..qp.n)
                .map(|j| qp.constraint_matrix[r + j * qp.m] * in_frame[j])
                .sum();
            (cx - qp.upper[r]).abs() < 1e-7 || (cx - qp.lower[r]).abs() < 1e-7
        })
        .count();
    (active, worst)
}

#[test]
fn walking_and_brick_qps_match_clarabel() {
    let settings = ComMpcSettings {
        jerk_weight: 1e-2,
        ..Default::default()
    };
    let walk = Walk {
        step: 0.3,
        t_swing: 0.4,
        t_double: 0.2,
        start: 0.5,
    };
    let (mut walker, mut plan) = mpc(settings);
    let mut state = ComState::at_rest(Vector3::new(0.0, 0.0, 0.9));
    let mut checked = 0;
    let mut with_active = 0;
    for i in 0..1200 {
        let t = i as f64 * TICK;
        fill_plan(&mut plan, &walk, t);
        let out = walker.step(t, &state, &plan).unwrap();
        assert_eq!(out.report.hard_constraints, HardConstraints::Enforced);
        state = out.trajectory.sample(t + TICK).state;
        if i % 25 == 0 {
            let (active, _) = compare(&walker, &format!("walking tick {i}"));
            checked += 1;
            with_active += usize::from(active > 0);
        }
    }
    assert!(checked >= 40);
    assert!(
        with_active >= 5,
        "only {with_active} of the compared QPs had active constraints"
    );

    // driving on a circle: the QP is posed in a frame turned with the polygons
    let turn = Turn {
        speed: 0.4,
        radius: 1.2,
    };
    let (mut mpc_t, mut plan) = mpc(ComMpcSettings::default());
    let mut state = turn.start(0.9);
    let mut max_yaw: f64 = 0.0;
    for i in 0..1000 {
        let t = i as f64 * TICK;
        fill_plan(&mut plan, &turn, t);
        let out = mpc_t.step(t, &state, &plan).unwrap();
        assert_eq!(out.report.hard_constraints, HardConstraints::Enforced);
        state = out.trajectory.sample(t + TICK).state;
        if i % 50 == 0 {
            compare(&mpc_t, &format!("turning tick {i}"));
            max_yaw = max_yaw.max(mpc_t.workspace().qp().frame_yaw().abs());
        }
    }
    assert!(max_yaw > 1.0, "the QP's frame turned by {max_yaw} rad only");

    // soft problem with a varying K profile: stepping up a brick under all four feet
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    let mut state = ComState::at_rest(Vector3::new(0.0, 0.0, 0.9));
    for i in 0..200 {
        let t = i as f64 * TICK;
        for k in 0..plan.n_knots() {
            let tk = t + plan.knot_time(k);
            for (leg, (x, y)) in FEET.iter().enumerate() {
                let z = if tk > 0.4 + 0.1 * leg as f64 {
                    0.15
                } else {
                    0.0
                };
                plan.set(k, leg, Vector3::new(*x, *y, z), true);
            }
        }
        let out = mpc.step(t, &state, &plan).unwrap();
        state = out.trajectory.sample(t + TICK).state;
        if i % 10 == 0 {
            compare(&mpc, &format!("brick tick {i}"));
        }
    }
}
