//! `HybridPlanner::move_world`: moving the plan rigidly is the same as having planned from the
//! moved pose all along. On flat ground the planner is equivariant under planar rigid motions (its
//! commands are in the heading frame), so a planner moved mid-walk must keep producing the moved
//! references of an unmoved twin, tick after tick, in every mode.
use crate::planner_support;

use hylo_dynamics::{ContactPlan, Terrain};
use hylo_locomotion::footstep::{HybridPlanner, LocomotionCommand, MotionMode, PlannerSettings};
use nalgebra::{Vector2, Vector3};
use planner_support::DT;

struct Rigid {
    pivot: Vector2<f64>,
    delta: Vector2<f64>,
    dpsi: f64,
}

impl Rigid {
    fn point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let (s, c) = self.dpsi.sin_cos();
        let d = p.xy() - self.pivot;
        Vector3::new(
            c * d.x - s * d.y + self.pivot.x + self.delta.x,
            s * d.x + c * d.y + self.pivot.y + self.delta.y,
            p.z,
        )
    }

    fn vector(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let (s, c) = self.dpsi.sin_cos();
        Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
    }
}

fn wrap(a: f64) -> f64 {
    a.sin().atan2(a.cos())
}

fn equivariant(mode: MotionMode, twist: (f64, f64, f64)) {
    let model = hylo_testkit::pholus::planner_model();
    let settings = PlannerSettings::default();
    let terrain = Terrain::default();
    let mut a = HybridPlanner::new(&model, &settings).unwrap();
    let mut b = HybridPlanner::new(&model, &settings).unwrap();
    a.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    b.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let cmd = LocomotionCommand::new(mode, twist.0, twist.1, twist.2);
    let mut plan_a: ContactPlan = ContactPlan::new(4, 17, 0.1);
    let mut plan_b = plan_a.clone();
    let moves = [
        Rigid {
            pivot: Vector2::new(0.1, -0.05),
            delta: Vector2::new(0.03, -0.02),
            dpsi: 0.05,
        },
        Rigid {
            pivot: Vector2::new(0.4, 0.1),
            delta: Vector2::new(-0.01, 0.04),
            dpsi: -0.12,
        },
    ];
    let mut applied: Vec<&Rigid> = Vec::new();
    let mut swings = 0;
    for k in 1..=2400 {
        let t = k as f64 * DT;
        // move b at 3 s and 6 s (mid-stride in the gaits)
        if k == 600 || k == 1200 {
            let m = &moves[applied.len()];
            // the moves compose: b's world is the composition of all so far
            b.move_world(m.pivot, m.delta, m.dpsi);
            applied.push(m);
        }
        let oa = a.tick(t, &cmd, &terrain).unwrap().clone();
        let ob = b.tick(t, &cmd, &terrain).unwrap().clone();
        swings += oa.feet.iter().filter(|f| !f.in_contact).count();
        let map_p = |p: &Vector3<f64>| applied.iter().fold(*p, |q, m| m.point(&q));
        let map_v = |v: &Vector3<f64>| applied.iter().fold(*v, |q, m| m.vector(&q));
        let turn: f64 = applied.iter().map(|m| m.dpsi).sum();
        for (fa, fb) in oa.feet.iter().zip(&ob.feet) {
            assert_eq!(fa.in_contact, fb.in_contact, "{mode:?} t = {t}");
            let dp = (map_p(&fa.position) - fb.position).amax();
            assert!(dp < 1e-9, "{mode:?} t = {t}: foot off by {dp}");
            let dv = (map_v(&fa.velocity) - fb.velocity).amax();
            assert!(dv < 1e-9, "{mode:?} t = {t}: foot velocity off by {dv}");
            let dy = wrap(fa.steering_yaw + turn - fb.steering_yaw).abs();
            assert!(dy < 1e-9, "{mode:?} t = {t}: steering off by {dy}");
        }
        let dc = (map_p(&oa.centre.position) - ob.centre.position).amax();
        assert!(dc < 1e-9, "{mode:?} t = {t}: centre off by {dc}");
        assert!(wrap(oa.centre.yaw + turn - ob.centre.yaw).abs() < 1e-9);
        // and the contact plans over the horizon
        if k % 50 == 0 {
            a.fill_contact_plan(&mut plan_a).unwrap();
            b.fill_contact_plan(&mut plan_b).unwrap();
            for kk in 0..plan_a.n_knots() {
                for leg in 0..4 {
                    assert_eq!(plan_a.contacts_at(kk)[leg], plan_b.contacts_at(kk)[leg]);
                    let d = (map_p(&plan_a.points_at(kk)[leg]) - plan_b.points_at(kk)[leg]).amax();
                    assert!(d < 1e-9, "{mode:?} t = {t} knot {kk}: plan off by {d}");
                }
            }
        }
    }
    assert_eq!(applied.len(), 2);
    if matches!(mode, MotionMode::Walk | MotionMode::Moonwalk) {
        assert!(swings > 0, "{mode:?}: no swing in 12 s");
    }
}

#[test]
fn a_moved_plan_is_the_plan_of_the_moved_pose() {
    equivariant(MotionMode::Walk, (0.08, 0.0, 0.0));
    equivariant(MotionMode::Walk, (0.05, 0.02, 0.1));
    equivariant(MotionMode::Moonwalk, (0.06, 0.0, 0.0));
    equivariant(MotionMode::Drive, (0.4, 0.1, 0.3));
}

#[test]
fn non_finite_moves_are_ignored() {
    let model = hylo_testkit::pholus::planner_model();
    let terrain = Terrain::default();
    let mut p = HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    p.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let before = p.output().clone();
    p.move_world(Vector2::new(f64::NAN, 0.0), Vector2::zeros(), 0.1);
    p.move_world(Vector2::zeros(), Vector2::zeros(), f64::INFINITY);
    assert_eq!(*p.output(), before);
}
