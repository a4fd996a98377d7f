//! Bad input gets a typed error and leaves the workspace as it was; degenerate supports (collapsed
//! polygon, segment, flight) get the documented fallbacks; feedback and sampling behave as
//! documented. Never a NaN in an output.

use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_dynamics::jerk_model::propagate;
use hylo_dynamics::{ContactPlan, SupportKind};
use hylo_locomotion::com_mpc::{
    CapturePoint, ComMpcError, ComMpcSettings, ComState, DropReason, FeedbackUsed, HardConstraints,
    StateFeedback, TrajectorySource,
};
use nalgebra::{Vector2, Vector3};

fn stand_plan(plan: &mut ContactPlan) {
    fill_plan(
        plan,
        &Stand {
            centre: Vector2::zeros(),
            feet: FEET,
        },
        0.0,
    );
}

fn rest() -> ComState {
    ComState::at_rest(Vector3::new(0.03, 0.01, 0.9))
}

#[test]
fn bad_input_is_refused_and_changes_nothing() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    stand_plan(&mut plan);
    mpc.step(0.0, &rest(), &plan).unwrap();
    let before = mpc.workspace().trajectory().clone();
    let report_before = mpc.workspace().report().clone();

    let mut bad = rest();
    bad.velocity.y = f64::NAN;
    assert_eq!(
        mpc.step(0.01, &bad, &plan).unwrap_err(),
        ComMpcError::NonFiniteState
    );
    bad = rest();
    bad.acceleration.z = f64::INFINITY;
    assert_eq!(
        mpc.step(0.01, &bad, &plan).unwrap_err(),
        ComMpcError::NonFiniteState
    );

    let mut nan_plan = plan.clone();
    nan_plan.set(7, 2, Vector3::new(0.0, f64::NAN, 0.0), true);
    assert_eq!(
        mpc.step(0.01, &rest(), &nan_plan).unwrap_err(),
        ComMpcError::NonFinitePlan
    );

    for wrong in [
        ContactPlan::new(3, 17, 0.1),
        ContactPlan::new(4, 16, 0.1),
        ContactPlan::new(4, 17, 0.05),
    ] {
        assert!(matches!(
            mpc.step(0.01, &rest(), &wrong).unwrap_err(),
            ComMpcError::PlanShape {
                expected_legs: 4,
                expected_knots: 17,
                ..
            }
        ));
    }

    assert_eq!(
        mpc.step(f64::NAN, &rest(), &plan).unwrap_err(),
        ComMpcError::NonFiniteTime
    );
    assert_eq!(
        mpc.step(f64::INFINITY, &rest(), &plan).unwrap_err(),
        ComMpcError::NonFiniteTime
    );
    assert!(matches!(
        mpc.step(-0.5, &rest(), &plan).unwrap_err(),
        ComMpcError::TimeWentBackwards { .. }
    ));

    let mut flying = plan.clone();
    for k in 0..flying.n_knots() {
        for leg in 0..4 {
            let p = flying.point(k, leg);
            flying.set(k, leg, p, false);
        }
    }
    assert_eq!(
        mpc.step(0.01, &rest(), &flying).unwrap_err(),
        ComMpcError::NoSupport
    );

    // nothing changed
    assert_eq!(*mpc.workspace().trajectory(), before);
    assert_eq!(*mpc.workspace().report(), report_before);
    // and the MPC goes on; after reset() an earlier time is accepted
    mpc.step(0.01, &rest(), &plan).unwrap();
    mpc.reset();
    let out = mpc.step(-0.5, &rest(), &plan).unwrap();
    assert_eq!(out.report.feedback, FeedbackUsed::Measured);
}

#[test]
fn settings_are_validated_at_construction() {
    use hylo_locomotion::com_mpc::{ComMpc, ComMpcRobot, ComMpcSetupError};
    let err = ComMpc::new(
        crate::com_mpc_common::QUADRUPED,
        ComMpcSettings {
            shrink_margin: -0.01,
            ..Default::default()
        },
    )
    .err()
    .unwrap();
    assert!(matches!(err, ComMpcSetupError::Settings(e) if e.name == "shrink_margin"));
    for (robot, name) in [
        (
            ComMpcRobot {
                n_legs: 0,
                nominal_height: 0.9,
            },
            "n_legs",
        ),
        (
            ComMpcRobot {
                n_legs: 4,
                nominal_height: f64::NAN,
            },
            "nominal_height",
        ),
    ] {
        let err = ComMpc::new(robot, ComMpcSettings::default()).err().unwrap();
        assert!(
            matches!(err, ComMpcSetupError::Settings(e) if e.name == name),
            "{name}"
        );
    }
}

#[test]
fn collapsed_polygon_falls_back_to_the_soft_problem() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    // a 3 cm square cannot hold a 2 cm shrink margin
    let tiny = [
        (0.015, 0.015),
        (0.015, -0.015),
        (-0.015, 0.015),
        (-0.015, -0.015),
    ];
    fill_plan(
        &mut plan,
        &Stand {
            centre: Vector2::new(0.2, 0.0),
            feet: tiny,
        },
        0.0,
    );
    let out = mpc.step(0.0, &rest(), &plan).unwrap();
    assert_eq!(
        out.report.hard_constraints,
        HardConstraints::Dropped(DropReason::CollapsedSupport { knot: 1 })
    );
    assert!(out.report.hard_dropped());
    assert!(out.report.status.is_usable());
    assert_eq!(out.report.source, TrajectorySource::Solved);
    assert!(out.trajectory.is_finite());
    assert!(out.report.margins().iter().all(|m| m.is_finite()));
    assert!(out
        .report
        .predicted_zmp()
        .iter()
        .all(|z| z.iter().all(|v| v.is_finite())));
}

/// LF and LH swing together for 1 s (pace-like, paper Fig. 3 b): the support is the segment RF–RH.
struct Pace;
impl Gait for Pace {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        let (x, y) = FEET[leg];
        let swing = y > 0.0 && (1.0..2.0).contains(&t);
        (Vector3::new(x, y, if swing { 0.05 } else { 0.0 }), !swing)
    }
}

#[test]
fn segment_support_keeps_the_zmp_in_the_band() {
    let band = 0.01;
    let (mut mpc, mut plan) = mpc(ComMpcSettings {
        band_tolerance: band,
        ..Default::default()
    });
    let log = run(
        &mut mpc,
        &mut plan,
        &Pace,
        ComState::at_rest(Vector3::new(0.0, 0.0, 0.9)),
        3.0,
    );
    let mut segment_knots = 0;
    for l in &log {
        assert_eq!(
            l.report.hard_constraints,
            HardConstraints::Enforced,
            "t = {}",
            l.t
        );
        for k in 1..l.report.support().len() {
            if l.report.support()[k] == SupportKind::Segment {
                segment_knots += 1;
                let z = l.report.predicted_zmp()[k];
                // within the band across the segment (y = −0.22) and along it
                assert!(
                    (z.y + 0.22).abs() <= band + 1e-9,
                    "t = {}, knot {k}: {z:?}",
                    l.t
                );
                assert!(z.x.abs() <= 0.25 + 1e-9);
                assert!(l.report.margins()[k] >= -band * 2f64.sqrt() - 1e-9);
            }
        }
    }
    assert!(segment_knots > 100);
    // the line is met from rest 0.22 m beside it: its capture point cannot be brought onto it
    // with the ZMP on the line, so those rows are dropped (and the ZMP rows kept, above)
    let dropped = log
        .iter()
        .filter(|l| l.report.capture_point == CapturePoint::Dropped)
        .count();
    assert!(dropped > 0, "the capture point was never out of reach");
}

#[test]
fn flight_knots_carry_no_constraint_and_no_nan() {
    /// All four feet off the ground for 0.3 s (a jump-like crossing, paper Fig. 3 d).
    struct Hop;
    impl Gait for Hop {
        fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
            let (x, y) = FEET[leg];
            let air = (0.5..0.8).contains(&t);
            (Vector3::new(x, y, 0.0), !air)
        }
    }
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    fill_plan(&mut plan, &Hop, 0.0);
    let out = mpc.step(0.0, &rest(), &plan).unwrap();
    assert_eq!(out.report.support()[6], SupportKind::None);
    assert_eq!(out.report.margins()[6], f64::NEG_INFINITY);
    assert!(out.report.status.is_usable());
    assert!(out.trajectory.is_finite());
    assert!(out.report.k().iter().all(|k| k.is_finite() && *k > 0.0));
    assert!(out.report.min_margin().is_finite());
}

#[test]
fn previous_plan_feedback_ignores_jitter_and_resets_on_drift() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    let (mut clean, _) = mpc_pair();
    stand_plan(&mut plan);
    let mut state = rest();
    for i in 0..100 {
        let t = i as f64 * TICK;
        // the "measurement" jitters by a millimetre around the reference
        let mut measured = state;
        measured.position.x += 1e-3 * if i % 2 == 0 { 1.0 } else { -1.0 };
        let out = mpc.step(t, &measured, &plan).unwrap();
        let expect = if i == 0 {
            FeedbackUsed::Measured
        } else {
            FeedbackUsed::PreviousPlan
        };
        assert_eq!(out.report.feedback, expect);
        let ours = out.trajectory.sample(t + TICK).state;
        let exact = clean
            .step(t, &state, &plan)
            .unwrap()
            .trajectory
            .sample(t + TICK)
            .state;
        if i > 0 {
            assert!((ours.position - exact.position).norm() < 1e-3 + 1e-12);
        }
        state = ours;
    }
    // a 10 cm push: restart from the measurement
    let t = 100.0 * TICK;
    let mut pushed = state;
    pushed.position.y += 0.1;
    let out = mpc.step(t, &pushed, &plan).unwrap();
    assert_eq!(out.report.feedback, FeedbackUsed::ResetToMeasured);
    assert!((out.trajectory.knots()[0].position - pushed.position).norm() < 1e-12);

    // Measured feedback: every tick starts from the measurement
    let (mut measured_mpc, _) = mpc_with(StateFeedback::Measured);
    for i in 0..3 {
        let s = ComState::at_rest(Vector3::new(0.01 * i as f64, 0.0, 0.9));
        let out = measured_mpc.step(i as f64 * TICK, &s, &plan).unwrap();
        assert_eq!(out.report.feedback, FeedbackUsed::Measured);
        assert_eq!(out.trajectory.knots()[0], s);
    }
}

fn mpc_pair() -> (hylo_locomotion::com_mpc::ComMpc, ContactPlan) {
    mpc(ComMpcSettings::default())
}

fn mpc_with(feedback: StateFeedback) -> (hylo_locomotion::com_mpc::ComMpc, ContactPlan) {
    mpc(ComMpcSettings {
        feedback,
        ..Default::default()
    })
}

#[test]
fn the_reference_between_knots_follows_the_jerk_model() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    fill_plan(
        &mut plan,
        &Drive {
            velocity: Vector2::new(0.4, 0.0),
        },
        0.0,
    );
    let out = mpc.step(2.0, &rest(), &plan).unwrap();
    let tr = out.trajectory;
    assert_eq!(tr.start_time(), 2.0);
    assert!((tr.end_time() - 3.6).abs() < 1e-12);
    for k in 0..16 {
        let knot = tr.knots()[k];
        let u = tr.jerks()[k];
        for tau in [0.0, 0.013, 0.05, 0.0999] {
            let r = tr.sample(2.0 + k as f64 * 0.1 + tau);
            for axis in 0..3 {
                let expect = propagate(&knot.axis(axis), u[axis], tau);
                assert!((r.state.axis(axis) - expect).amax() < 1e-12);
            }
        }
        // continuity at the next knot
        for axis in 0..3 {
            let end = propagate(&knot.axis(axis), u[axis], 0.1);
            assert!((tr.knots()[k + 1].axis(axis) - end).amax() < 1e-12);
        }
    }
    // not a linear interpolation: mid-interval position differs from the knots' mean
    let mid = tr.sample(2.05).state.position.x;
    let lin = 0.5 * (tr.knots()[0].position.x + tr.knots()[1].position.x);
    assert!((mid - lin).abs() > 1e-6);
}

#[test]
fn an_absurd_but_finite_state_gives_no_nan() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    stand_plan(&mut plan);
    let absurd = ComState {
        position: Vector3::new(1e300, -1e300, 1e300),
        velocity: Vector3::new(1e300, 1e300, -1e300),
        acceleration: Vector3::new(-1e300, 1e300, 1e300),
    };
    let out = mpc.step(0.0, &absurd, &plan).unwrap();
    assert!(out.trajectory.is_finite());
    assert!(out.report.margins().iter().all(|m| !m.is_nan()));
    assert!(out
        .report
        .predicted_zmp()
        .iter()
        .all(|z| z.iter().all(|v| !v.is_nan())));
    assert!(!out.report.cost.is_nan());
}
