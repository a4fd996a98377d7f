//! The MPC's contact plan: predicted contacts agree with what the planner then does, and filling it
//! has no side effects.
use crate::planner_support;

use hylo_dynamics::{ContactPlan, Terrain};
use hylo_locomotion::footstep::{HybridPlanner, LocomotionCommand, MotionMode, PlannerSettings};
use planner_support::*;

/// Runs `command` and at every `every`-th tick compares the plan's knots with the actual outputs
/// at those times; returns (knots compared, contact mismatches, worst position error of knots
/// whose contact status agrees).
fn compare(terrain: &Terrain, mode: MotionMode, v: f64, duration: f64) -> (usize, usize, f64) {
    let model = hylo_testkit::pholus::planner_model();
    let mut planner = HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, terrain);
    let cmd = LocomotionCommand::new(mode, v, 0.0, 0.0);
    let n = (duration / DT) as usize;
    let mut outs = Vec::with_capacity(n);
    let mut plans = Vec::new();
    for k in 1..=n {
        let out = planner.tick(k as f64 * DT, &cmd, terrain).unwrap().clone();
        if k % 100 == 0 && k as f64 * DT > 2.0 {
            let mut plan = ContactPlan::new(4, 17, 0.1);
            let before = planner.output().clone();
            planner.fill_contact_plan(&mut plan).unwrap();
            assert_eq!(&before, planner.output(), "no side effects");
            assert!(plan.is_finite());
            plans.push((k - 1, plan));
        }
        outs.push(out);
    }
    let (mut count, mut mism, mut worst) = (0, 0, 0.0f64);
    for (k0, plan) in &plans {
        for knot in 0..plan.n_knots() {
            let k = k0 + knot * 20;
            if k >= outs.len() {
                break;
            }
            for leg in 0..4 {
                count += 1;
                let actual = &outs[k].feet[leg];
                if actual.in_contact != plan.in_contact(knot, leg) {
                    mism += 1;
                } else if actual.in_contact {
                    // Contact points (what the MPC uses); a swinging foot's point is not used.
                    worst = worst.max((actual.position - plan.point(knot, leg)).norm());
                }
            }
        }
    }
    (count, mism, worst)
}

#[test]
fn drive_prediction_is_exact_at_constant_speed() {
    let (count, mism, worst) = compare(&Terrain::default(), MotionMode::Drive, 0.3, 12.0);
    assert!(count > 1000);
    assert_eq!(mism, 0);
    assert!(worst < 1e-9, "{worst}");
}

#[test]
fn crossing_prediction_matches_the_executed_swings() {
    let mut terrain = Terrain::default();
    terrain.push(block(1.5, 0.222, 0.03, 0.2, 0.10)).unwrap();
    let (count, mism, worst) = compare(&terrain, MotionMode::HybridCrossing, 0.1, 30.0);
    // Contact switches may fall a knot apart (predicted lift-off vs the tick it happens). The
    // prediction holds the currently allowed speed; when the planner later slows down to keep the
    // support gap before the next lift-off, supporting points predicted past that moment run
    // ahead of where the feet will be, by at most the speed lost over the horizon (1 cm here).
    assert!(count > 1000);
    assert!((mism as f64) < 0.01 * count as f64, "{mism} of {count}");
    assert!(worst < 0.015, "{worst}");
}

#[test]
fn walking_prediction_matches_the_gait_clock() {
    let (count, mism, worst) = compare(&Terrain::default(), MotionMode::Walk, 0.06, 20.0);
    assert!(count > 1000);
    assert!((mism as f64) < 0.01 * count as f64, "{mism} of {count}");
    assert!(worst < 0.01, "{worst}");
}

#[test]
fn plan_of_the_wrong_size_is_refused() {
    let model = hylo_testkit::pholus::planner_model();
    let mut planner = HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &Terrain::default());
    let mut plan = ContactPlan::new(3, 17, 0.1);
    assert!(planner.fill_contact_plan(&mut plan).is_err());
}
