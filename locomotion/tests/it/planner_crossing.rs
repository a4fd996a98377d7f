//! Hybrid obstacle crossing (paper Eqs. 7-8, Figs. 3-4).
use crate::planner_support;

use hylo_dynamics::terrain::wheel_footprint_radius;
use hylo_dynamics::Terrain;
use hylo_locomotion::footstep::{
    lift_time, CrossingPattern, LocomotionCommand, MotionMode, ObstacleIssue, PlannerSettings,
};
use planner_support::*;

const LF: usize = 0;
const RF: usize = 1;
const LH: usize = 2;
const RH: usize = 3;

fn cross(v: f64) -> impl Fn(f64) -> LocomotionCommand {
    move |_| LocomotionCommand::new(MotionMode::HybridCrossing, v, 0.0, 0.0)
}

fn terrain_with(o: hylo_dynamics::Obstacle) -> Terrain {
    let mut t = Terrain::default();
    t.push(o).unwrap();
    t
}

/// The thin plane of paper Sec. IV-A: 10 cm high, on the left side (under the left wheels only).
fn thin_plane() -> Terrain {
    terrain_with(block(1.5, 0.222, 0.03, 0.2, 0.10))
}

/// Speed above which the swings of LF and LH must overlap (Eq. 7 and the wheelbase): LF's swing
/// takes T_up + T_down plus the time to pass the obstacle; LH reaches the obstacle one wheelbase
/// later. The footprint conflict length is the obstacle's depth plus twice the footprint radius
/// and margin, plus the planner's sample spacing on each side.
fn overlap_speed(depth: f64, height: f64) -> f64 {
    let m = hylo_testkit::pholus::planner_model();
    let s = PlannerSettings::default();
    let rf = wheel_footprint_radius(m.wheel_radius, m.wheel_width);
    let conflict = depth + 2.0 * (rf + s.horizontal_margin) + 3.0 * s.preview_step;
    let t_up = lift_time(height + s.clearance, m.max_vertical_speed);
    let wheelbase = 0.5;
    (wheelbase - conflict) / (2.0 * t_up)
}

/// Speed below which LH lifts at least `support_gap` after LF lands, so the planner need not slow
/// down at all (the overlap speed with the support gap added to LF's time in the air).
fn gap_free_speed(depth: f64, height: f64) -> f64 {
    let m = hylo_testkit::pholus::planner_model();
    let s = PlannerSettings::default();
    let rf = wheel_footprint_radius(m.wheel_radius, m.wheel_width);
    let conflict = depth + 2.0 * (rf + s.horizontal_margin) + 3.0 * s.preview_step;
    let t_up = lift_time(height + s.clearance, m.max_vertical_speed);
    (0.5 - conflict) / (2.0 * t_up + s.support_gap)
}

fn min_speed_after(r: &Run, t0: f64) -> f64 {
    r.outputs
        .iter()
        .filter(|o| o.time > t0)
        .map(|o| o.centre.twist.vx)
        .fold(f64::INFINITY, f64::min)
}

fn overlaps(a: &[(f64, f64)], b: &[(f64, f64)]) -> bool {
    a.iter().any(|x| b.iter().any(|y| x.0 < y.1 && y.0 < x.1))
}

/// No wheel ever penetrates the terrain and the kinematic limits always held.
fn assert_clean(r: &Run) {
    assert!(
        r.max_penetration < 1e-9,
        "penetration {}",
        r.max_penetration
    );
    assert!(r.kinematics_ok);
}

#[test]
fn thin_plane_at_slow_speed_gives_pattern_a_without_stopping() {
    let v = 0.8 * gap_free_speed(0.03, 0.10);
    assert!(v > 0.06, "a slow but useful speed: {v}");
    let r = run(&thin_plane(), 40.0, cross(v));
    assert_eq!(swings(&r, LF).len(), 1);
    assert_eq!(swings(&r, LH).len(), 1);
    assert!(swings(&r, RF).is_empty() && swings(&r, RH).is_empty());
    assert!(
        swings(&r, LF)[0].1 < swings(&r, LH)[0].0,
        "LF lands before LH lifts"
    );
    assert_eq!(r.graph.patterns(), vec![CrossingPattern::Single]);
    assert!((min_speed_after(&r, 1.0) - v).abs() < 1e-9, "kept driving");
    assert_clean(&r);
    // Swing clearance: 5 cm above the plane while over it.
    let apex = r
        .outputs
        .iter()
        .map(|o| o.feet[LF].position.z)
        .fold(0.0, f64::max);
    assert!((apex - 0.15).abs() < 1e-6);
    // Eq. 7: the lift starts T_lf before the foot reaches the obstacle's conflict zone.
    let vz = hylo_testkit::pholus::planner_model().max_vertical_speed;
    for o in &r.outputs {
        assert!(o.feet.iter().all(|f| f.velocity.z.abs() <= vz + 1e-9));
    }
}

#[test]
fn thin_plane_at_overlap_speed_slows_down_to_pattern_a() {
    let v = 1.4 * overlap_speed(0.03, 0.10);
    let r = run(&thin_plane(), 30.0, cross(v));
    assert_eq!(max_swinging(&r), 1);
    assert!(!overlaps(&swings(&r, LF), &swings(&r, LH)));
    assert!(r
        .outputs
        .iter()
        .any(|o| o.status.reactions.slowed_for_pattern));
    assert!(min_speed_after(&r, 2.0) < v - 0.01);
    assert!(r.outputs.last().unwrap().centre.position.x > 2.5, "crossed");
    assert_clean(&r);
}

#[test]
fn thin_plane_at_overlap_speed_with_pace_allowed_gives_pattern_b() {
    let v = 1.4 * overlap_speed(0.03, 0.10);
    let s = PlannerSettings {
        allow_pace: true,
        ..Default::default()
    };
    let r = run_with(&s, &thin_plane(), 14.0, cross(v));
    assert!(overlaps(&swings(&r, LF), &swings(&r, LH)), "swings overlap");
    assert!(r.graph.patterns().contains(&CrossingPattern::Pace));
    assert!((min_speed_after(&r, 1.0) - v).abs() < 1e-9, "no slow-down");
    assert_clean(&r);
    // Below the overlap speed the same settings still give (a).
    let r = run_with(
        &s,
        &thin_plane(),
        30.0,
        cross(0.7 * overlap_speed(0.03, 0.10)),
    );
    assert!(!overlaps(&swings(&r, LF), &swings(&r, LH)));
}

/// The hind pair's lift-off follows the front pair's touchdown by at least the line support gap:
/// the robot stops at the hind pair's gate for the rest of it (at 0.1 m/s it comes there about a
/// second after the front pair lands), lifts as soon as the gap is over, and drives on.
#[test]
fn plane_across_both_sides_waits_the_line_support_gap_at_the_hind_gate() {
    let terrain = terrain_with(block(1.5, 0.0, 0.05, 1.2, 0.05));
    let s = PlannerSettings::default();
    let r = run(&terrain, 40.0, cross(0.1));
    let (lf, lh) = (swings(&r, LF), swings(&r, LH));
    assert_eq!((lf.len(), lh.len()), (1, 1));
    let gap = lh[0].0 - lf[0].1;
    println!(
        "front pair down at {:.3} s, hind pair up at {:.3} s: {gap:.3} s",
        lf[0].1, lh[0].0
    );
    assert!(gap >= s.line_support_gap - 0.02, "gap {gap} s");
    assert!(gap <= s.line_support_gap + 0.2, "waited {gap} s");
    // stopped for the gap, run up again, and lifted at the commanded speed, which the line
    // support then keeps (the run-up: the ZMP stays on the line, which must not accelerate)
    let stopped = r
        .outputs
        .iter()
        .filter(|o| o.time > lf[0].1 && o.time < lh[0].0)
        .any(|o| o.centre.velocity.x.abs() < 1e-3);
    assert!(stopped, "never stopped for the gap");
    let at_lift = speed_at(&r, lh[0].0);
    assert!(at_lift > 0.095, "lifted at {at_lift} m/s");
    assert!((min_speed_after(&r, lh[0].0) - 0.1).abs() < 1e-9);
    assert!(r.outputs.last().unwrap().centre.position.x > 2.0);
    assert_eq!(r.graph.patterns(), vec![CrossingPattern::Bound]);
    assert_clean(&r);
}

/// A lift-off that may not start yet is not planned as starting: the contact plan the MPC gets
/// keeps the hind pair down until the gap is over, then lifts it at once.
#[test]
fn the_contact_plan_shows_the_held_lift_off_when_the_gap_ends() {
    use hylo_dynamics::ContactPlan;
    let terrain = terrain_with(block(1.5, 0.0, 0.05, 1.2, 0.05));
    let r = run(&terrain, 40.0, cross(0.1));
    let lift = swings(&r, LH)[0].0;
    let model = hylo_testkit::pholus::planner_model();
    let mut planner =
        hylo_locomotion::footstep::HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let mut plan = ContactPlan::new(4, 17, 0.1);
    let mut k = 1;
    // tick to one second before the hind pair's lift-off
    while (k as f64) * DT < lift - 1.0 - 1e-9 {
        planner
            .tick(k as f64 * DT, &cross(0.1)(0.0), &terrain)
            .unwrap();
        k += 1;
    }
    planner.fill_contact_plan(&mut plan).unwrap();
    let first_up = (0..plan.n_knots()).find(|&j| !plan.in_contact(j, LH));
    println!("hind lift predicted at knot {first_up:?} (0.1 s each), 1.0 s ahead");
    let j = first_up.expect("the held lift-off is in the horizon");
    assert!((9..=12).contains(&j), "predicted at knot {j}");
    // standing for the gap now, the robot is predicted to run up and lift at the commanded
    // speed, which the line support then keeps
    let x = |k: usize| plan.point(k, LH).x;
    println!(
        "hind wheel: {:.3} m now, {:.3} m at the lift-off, then {:.4} m per knot",
        x(0),
        x(j),
        x(j + 1) - x(j)
    );
    assert!(x(1) - x(0) < 1e-3, "standing for the gap");
    assert!(x(j) - x(0) > 0.01, "the run-up is predicted");
    for k in j..plan.n_knots() - 1 {
        let step = x(k + 1) - x(k);
        assert!(
            (step - 0.1 * 0.1).abs() < 1e-3,
            "knot {k}: {step} m per 0.1 s"
        );
    }
}

/// Speed (path rate) of the virtual centre at time `t`.
fn speed_at(r: &Run, t: f64) -> f64 {
    r.outputs
        .iter()
        .find(|o| o.time >= t - 1e-9)
        .map_or(f64::NAN, |o| o.centre.twist.vx)
}

/// Pattern c with the short support gap: the hind pair may lift 0.3 s after the front pair
/// landed, so the robot slows for a moment during the front pair's descent, runs up again, and
/// lifts the hind pair at the commanded speed, which it keeps through the hind swing (on a line
/// support the ZMP stays on the line: a line accelerating away leaves the CoM behind).
#[test]
fn plane_across_both_sides_gives_bounding_pattern_c() {
    let terrain = terrain_with(block(1.5, 0.0, 0.05, 1.2, 0.05));
    // no longer gap for the line
    let s = PlannerSettings {
        line_support_gap: PlannerSettings::default().support_gap,
        ..Default::default()
    };
    let r = run_with(&s, &terrain, 30.0, cross(0.1));
    let (lf, rf, lh, rh) = (
        swings(&r, LF),
        swings(&r, RF),
        swings(&r, LH),
        swings(&r, RH),
    );
    assert_eq!((lf.len(), rf.len(), lh.len(), rh.len()), (1, 1, 1, 1));
    assert!((lf[0].0 - rf[0].0).abs() < 1e-9, "front pair together");
    assert!((lh[0].0 - rh[0].0).abs() < 1e-9, "hind pair together");
    assert!(
        lf[0].1 < lh[0].0,
        "front pair lands before the hind pair lifts"
    );
    assert_eq!(r.graph.patterns(), vec![CrossingPattern::Bound]);
    let at_lift = speed_at(&r, lh[0].0);
    println!("hind pair up at {:.3} s at {at_lift:.4} m/s", lh[0].0);
    assert!(at_lift > 0.095, "lifted at {at_lift} m/s");
    assert!((min_speed_after(&r, lh[0].0) - 0.1).abs() < 1e-9);
    let before = r
        .outputs
        .iter()
        .filter(|o| o.time > 1.0 && o.time < lf[0].1 - 0.5)
        .map(|o| o.centre.twist.vx)
        .fold(f64::INFINITY, f64::min);
    assert!(
        (before - 0.1).abs() < 1e-9,
        "slowed to {before} before the front landing"
    );
    assert_clean(&r);
}

#[test]
fn deep_plane_at_high_speed_slows_down_instead_of_jumping() {
    let terrain = terrain_with(block(1.8, 0.0, 0.12, 1.2, 0.05));
    let v = 0.4;
    assert!(v > overlap_speed(0.12, 0.05));
    let r = run(&terrain, 30.0, cross(v));
    assert!(max_swinging(&r) <= 2, "never all four in the air");
    assert!(!r.graph.patterns().contains(&CrossingPattern::Jump));
    assert!(r.graph.patterns().contains(&CrossingPattern::Bound));
    assert!(r
        .outputs
        .iter()
        .any(|o| o.status.reactions.slowed_for_pattern));
    assert!(min_speed_after(&r, 1.0) < v - 0.05);
    assert!(r.outputs.last().unwrap().centre.position.x > 2.8);
    assert_clean(&r);
}

#[test]
fn long_bricks_are_stepped_on_rolled_on_and_stepped_off() {
    // Paper Sec. IV-B: 15 cm high, 120 cm long bricks blocking the left half.
    let terrain = terrain_with(block(2.0, 0.222, 1.2, 0.3, 0.15));
    let r = run(&terrain, 45.0, cross(0.1));
    for leg in [LF, LH] {
        let sw = swings(&r, leg);
        assert_eq!(sw.len(), 2, "step on and step off");
        assert!(r.graph.stood_on_obstacle(leg));
        // While on top: supporting at the brick's height, rolling with the virtual centre.
        let on_top: Vec<_> = r
            .outputs
            .iter()
            .filter(|o| o.time > sw[0].1 + 0.01 && o.time < sw[1].0 - 0.01)
            .collect();
        assert!(on_top.len() > 400);
        for o in on_top {
            let f = &o.feet[leg];
            assert!(f.in_contact && (f.position.z - 0.15).abs() < 1e-12);
            assert!((f.velocity.x - 0.1).abs() < 1e-9);
        }
    }
    assert!(swings(&r, RF).is_empty() && swings(&r, RH).is_empty());
    assert!(
        (min_speed_after(&r, 1.0) - 0.1).abs() < 1e-9,
        "kept driving"
    );
    assert!(r.outputs.last().unwrap().centre.position.x > 3.5);
    assert_clean(&r);
    // The virtual centre's height follows the supports.
    let zmax = r
        .outputs
        .iter()
        .map(|o| o.centre.position.z)
        .fold(0.0, f64::max);
    assert!((zmax - 0.075).abs() < 1e-9, "zmax {zmax}");
}

#[test]
fn obstacle_too_tall_stops_the_robot_before_it() {
    let terrain = terrain_with(block(1.5, 0.222, 0.1, 0.3, 0.30));
    let r = run(&terrain, 20.0, cross(0.3));
    let last = r.outputs.last().unwrap();
    assert!(last.centre.velocity.norm() < 1e-9);
    assert_eq!(
        last.status.reactions.stopped_before_obstacle,
        Some(ObstacleIssue::TooTall)
    );
    assert_eq!(max_swinging(&r), 0);
    assert!(
        r.max_penetration < 1e-9,
        "penetration {}",
        r.max_penetration
    );
}

#[test]
fn driving_mode_stops_before_an_obstacle() {
    let terrain = thin_plane();
    let r = run(&terrain, 20.0, |_| {
        LocomotionCommand::new(MotionMode::Drive, 0.3, 0.0, 0.0)
    });
    let last = r.outputs.last().unwrap();
    assert!(last.centre.velocity.norm() < 1e-9);
    assert_eq!(
        last.status.reactions.stopped_before_obstacle,
        Some(ObstacleIssue::ModeDoesNotCross)
    );
    assert_eq!(max_swinging(&r), 0);
    assert!(
        r.max_penetration < 1e-9,
        "penetration {}",
        r.max_penetration
    );
    // Switching to hybrid crossing carries on over it.
    let r = run(&terrain, 40.0, |t| {
        let m = if t < 15.0 {
            MotionMode::Drive
        } else {
            MotionMode::HybridCrossing
        };
        LocomotionCommand::new(m, 0.1, 0.0, 0.0)
    });
    assert!(r.outputs.last().unwrap().centre.position.x > 2.3);
    assert!(
        r.max_penetration < 1e-9,
        "penetration {}",
        r.max_penetration
    );
}

#[test]
fn obstacle_appearing_too_close_is_handled_without_contact() {
    // Perceived only when the left front wheel is 12 cm from it, at 0.4 m/s: Eq. 7 cannot hold.
    let model = hylo_testkit::pholus::planner_model();
    let mut planner =
        hylo_locomotion::footstep::HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    let mut terrain = Terrain::default();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let cmd = LocomotionCommand::new(MotionMode::HybridCrossing, 0.4, 0.0, 0.0);
    let mut seen = false;
    let mut max_pen: f64 = 0.0;
    let mut reacted = false;
    for k in 1..4000 {
        let t = k as f64 * DT;
        let x = planner.output().feet[LF].position.x;
        if !seen && x > 1.0 {
            terrain
                .push(block(x + 0.2, 0.222, 0.03, 0.2, 0.10))
                .unwrap();
            seen = true;
        }
        let out = planner.tick(t, &cmd, &terrain).unwrap();
        let re = out.status.reactions;
        reacted |= re.emergency_brake || re.held_to_avoid_contact || re.slowed_to_lift;
        for f in &out.feet {
            let w = hylo_dynamics::WheelCylinder {
                contact: f.position,
                heading: f.steering_yaw,
                radius: model.wheel_radius,
                width: model.wheel_width,
            };
            max_pen = max_pen.max(terrain.wheel_penetration(&w));
        }
    }
    assert!(seen && reacted);
    assert!(max_pen < 1e-9);
    assert!(
        planner.output().centre.position.x > 2.0,
        "crossed after all"
    );
}

#[test]
fn started_swings_are_committed_and_land_when_the_obstacle_vanishes() {
    let model = hylo_testkit::pholus::planner_model();
    let mut planner =
        hylo_locomotion::footstep::HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    let mut terrain = thin_plane();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let cmd = LocomotionCommand::new(MotionMode::HybridCrossing, 0.1, 0.0, 0.0);
    let mut lifted_at = None;
    let mut lifts = 0;
    let mut was_in_air = false;
    for k in 1..6000 {
        let t = k as f64 * DT;
        let out = planner.tick(t, &cmd, &terrain).unwrap();
        let in_air = !out.feet[LF].in_contact;
        if in_air && !was_in_air {
            lifts += 1;
            lifted_at.get_or_insert(t);
        }
        was_in_air = in_air;
        // Half a second into the swing the plane is moved 10 cm further: landing moves.
        if lifted_at.is_some_and(|t0| (t - t0 - 0.5).abs() < 1e-9) {
            terrain
                .replace(0, block(1.6, 0.222, 0.03, 0.2, 0.10))
                .unwrap();
        }
        // Later it vanishes while the foot is in the air.
        if lifted_at.is_some_and(|t0| (t - t0 - 1.5).abs() < 1e-9) {
            terrain.clear();
        }
    }
    assert_eq!(lifts, 1, "the lift-off never repeats");
    assert!(planner.output().feet[LF].in_contact);
}

/// Perception re-reports the obstacle every 50 ms with its height creeping up (as an estimated
/// base height drifts): the swing foot's height must stay continuous (no jump larger than the
/// vertical speed limit allows in one tick), however many small raises arrive while it is in the
/// air, and the foot still clears the final top.
#[test]
fn creeping_obstacle_height_keeps_the_swing_continuous() {
    let model = hylo_testkit::pholus::planner_model();
    let mut planner =
        hylo_locomotion::footstep::HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    let mut terrain = thin_plane();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let cmd = LocomotionCommand::new(MotionMode::HybridCrossing, 0.1, 0.0, 0.0);
    let mut last_z = [0.0f64; 4];
    let mut first = true;
    let mut height = 0.10;
    let mut max_jump: f64 = 0.0;
    let mut top_in_swing: f64 = 0.0;
    let mut lifted = false;
    for k in 1..=4000 {
        let t = k as f64 * DT;
        if lifted && k % 10 == 0 && height < 0.12 {
            height += 0.0004;
            terrain
                .set_obstacles(&[block(1.5, 0.222, 0.03, 0.2, height)])
                .unwrap();
        }
        let out = planner.tick(t, &cmd, &terrain).unwrap();
        for (i, f) in out.feet.iter().enumerate() {
            if !first {
                max_jump = max_jump.max((f.position.z - last_z[i]).abs());
            }
            last_z[i] = f.position.z;
            if i == LF && !f.in_contact {
                lifted = true;
                top_in_swing = top_in_swing.max(f.position.z);
            }
        }
        first = false;
    }
    let step_limit = model.max_vertical_speed * DT * 1.6;
    assert!(
        max_jump <= step_limit,
        "swing height jumped {max_jump} m in one tick"
    );
    assert!(
        lifted && height > 0.1199,
        "the height crept while LF was in the air"
    );
    assert!(
        top_in_swing > 0.12 + 0.5 * PlannerSettings::default().clearance,
        "the swing cleared the final top: {top_in_swing}"
    );
}
