//! Static walking (paper Eqs. 5-6, lift sequence LF → RH → RF → LH): with one leg swinging the
//! support is a triangle. With hard constraints the predicted ZMP keeps a non-negative margin at
//! every knot of every tick; the soft-only problem with the same weights leaves the polygon.

use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_dynamics::SupportKind;
use hylo_locomotion::com_mpc::{ComMpcSettings, ComState, HardConstraints};
use nalgebra::Vector3;

const WALK: Walk = Walk {
    step: 0.3,
    t_swing: 0.4,
    t_double: 0.2,
    start: 0.5,
};

fn walk(settings: ComMpcSettings) -> Vec<Logged> {
    let (mut mpc, mut plan) = mpc(settings);
    run(
        &mut mpc,
        &mut plan,
        &WALK,
        ComState::at_rest(Vector3::new(0.0, 0.0, 0.9)),
        8.0,
    )
}

/// Smallest knot margin over the run, and the margin of the ZMP the robot actually follows (the
/// reference sampled at every tick, against the gait's support at that instant).
fn margins(log: &[Logged]) -> (f64, f64) {
    let knots = log
        .iter()
        .map(|l| l.report.min_margin())
        .fold(f64::INFINITY, f64::min);
    let followed = log
        .iter()
        .map(|l| {
            let z = l.state.position.xy() - l.state.acceleration.xy() * l.report.k()[0];
            polygon_at(&WALK, l.t).margin(&z)
        })
        .fold(f64::INFINITY, f64::min);
    (knots, followed)
}

#[test]
fn hard_constraints_keep_the_zmp_inside_at_every_knot() {
    let log = walk(ComMpcSettings::default());
    for l in &log {
        assert_eq!(
            l.report.hard_constraints,
            HardConstraints::Enforced,
            "t = {}",
            l.t
        );
        for (k, (m, s)) in l
            .report
            .margins()
            .iter()
            .zip(l.report.support())
            .enumerate()
            .skip(1)
        {
            assert_eq!(*s, SupportKind::Polygon);
            assert!(*m >= 0.0, "t = {}, knot {k}: margin {m}", l.t);
        }
    }
    // the gait does have triangle support at the knots
    let n_tri = log
        .iter()
        .filter(|l| {
            let p = polygon_at(&WALK, l.t + 0.1);
            p.vertices().len() == 3
        })
        .count();
    assert!(
        n_tri > log.len() / 3,
        "triangle support during {n_tri} of {} ticks",
        log.len()
    );
    // the robot walked forward: 8 s ≈ 7.5 s of gait, 0.3 m per cycle of 2.4 s
    let x = log.last().unwrap().state.position.x;
    assert!(x > 0.7 && x < 1.2, "CoM x = {x}");
    let (_, followed) = margins(&log);
    assert!(
        followed >= 0.0,
        "the followed ZMP leaves the support by {followed}"
    );
}

#[test]
fn soft_only_leaves_the_polygon_where_hard_does_not() {
    // A smoother (heavier jerk weight) plan lags behind the shifting support.
    let smooth = ComMpcSettings {
        jerk_weight: 1e-2,
        ..Default::default()
    };
    let soft = walk(ComMpcSettings {
        hard_constraints: false,
        ..smooth.clone()
    });
    let hard = walk(smooth);
    let (soft_knots, soft_followed) = margins(&soft);
    let (hard_knots, hard_followed) = margins(&hard);
    println!("soft: knots {soft_knots:.4} followed {soft_followed:.4}; hard: knots {hard_knots:.4} followed {hard_followed:.4}");
    assert!(
        soft_knots < -0.01,
        "soft-only should leave the polygon: {soft_knots}"
    );
    assert!(soft_followed < -0.01);
    assert!(hard_knots >= 0.0, "hard: {hard_knots}");
    assert!(hard_followed >= 0.0, "hard, followed: {hard_followed}");
    for l in &soft {
        assert_eq!(l.report.hard_constraints, HardConstraints::Disabled);
    }
    for l in &hard {
        assert_eq!(l.report.hard_constraints, HardConstraints::Enforced);
    }
}
