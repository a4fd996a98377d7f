//! The planner's safe behaviour off the script: refused obstacles predicted as stops, obstacles
//! across both sides stepped on, late obstacles, mode changes mid-swing (Pholus's planner model,
//! from its description file).

use hylo_dynamics::terrain::{wheel_footprint_radius, WheelCylinder};
use hylo_dynamics::{ContactPlan, Obstacle, Terrain};
use hylo_locomotion::footstep::{
    HybridPlanner, LocomotionCommand, MotionMode, ObstacleIssue, PlannerModel, PlannerOutput,
    PlannerSettings,
};
use nalgebra::Vector3;

const DT: f64 = 0.005;
const LF: usize = 0;

fn block(x: f64, y: f64, lx: f64, ly: f64, h: f64) -> Obstacle {
    Obstacle::resting(x, y, 0.0, 0.0, Vector3::new(lx, ly, h))
}

fn terrain_of(obstacles: &[Obstacle]) -> Terrain {
    let mut t = Terrain::default();
    for o in obstacles {
        t.push(*o).unwrap();
    }
    t
}

fn crossing(v: f64) -> LocomotionCommand {
    LocomotionCommand::new(MotionMode::HybridCrossing, v, 0.0, 0.0)
}

/// A planner at the origin, its contact plan template (20 knots of 0.1 s) and the model.
fn planner(terrain: &Terrain) -> (HybridPlanner, ContactPlan, PlannerModel) {
    let model = hylo_testkit::pholus::planner_model();
    let mut p = HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
    p.reset_nominal(0.0, 0.0, 0.0, 0.0, terrain);
    let plan = ContactPlan::new(4, 20, 0.1);
    (p, plan, model)
}

/// Deepest penetration of any wheel into the terrain in this output (m).
fn penetration(out: &PlannerOutput, model: &PlannerModel, terrain: &Terrain) -> f64 {
    out.feet
        .iter()
        .map(|f| {
            terrain.wheel_penetration(&WheelCylinder {
                contact: f.position,
                heading: f.steering_yaw,
                radius: model.wheel_radius,
                width: model.wheel_width,
            })
        })
        .fold(0.0, f64::max)
}

/// Paper Eqs. 7-8 refused (too tall): the planner stops before the box and its contact plan, on
/// every tick of the approach, predicts every wheel down and the robot stopping short of it
/// (it predicted the lift before, and the MPC then moved the CoM back over the hind axle).
#[test]
fn a_refused_obstacle_is_predicted_as_a_stop_on_all_wheels() {
    let terrain = terrain_of(&[block(1.5, 0.222, 0.3, 0.3, 0.4)]);
    let (mut p, mut plan, model) = planner(&terrain);
    let mut refused = 0;
    for k in 1..=(25.0 / DT) as usize {
        let out = p.tick(k as f64 * DT, &crossing(0.3), &terrain).unwrap();
        assert!(out.feet.iter().all(|f| f.in_contact), "a leg lifted");
        if out.status.reactions.stopped_before_obstacle == Some(ObstacleIssue::TooTall) {
            refused += 1;
            p.fill_contact_plan(&mut plan).unwrap();
            for knot in 0..plan.n_knots() {
                for leg in 0..4 {
                    assert!(
                        plan.in_contact(knot, leg),
                        "knot {knot} leg {leg} predicted up"
                    );
                }
                // the front wheels are predicted to stop short of the box (x 1.35..1.65)
                let front = plan.point(knot, LF);
                let reach = wheel_footprint_radius(model.wheel_radius, model.wheel_width);
                assert!(
                    front.x + reach < 1.35,
                    "knot {knot}: front wheel at {}",
                    front.x
                );
            }
        }
    }
    assert!(refused > 100, "the refusal was reported on {refused} ticks");
    let out = p.output();
    assert!(out.centre.twist.vx.abs() < 1e-9, "stopped");
    assert!(out.centre.position.x < 1.35 - 0.25, "before the box");
}

/// Bricks across both sides are crossed by the pairs one after the other (paper Fig. 3 c), the
/// pairs landing on the bricks when they are long enough to roll on (Fig. 4); bricks whose length
/// puts the front pair's step down where the hind pair's step up is (all four legs up at once)
/// are refused, the robot stopping before them on all wheels with no lift predicted.
#[test]
fn bricks_across_both_sides_are_crossed_by_pairs_or_refused() {
    for (length, crossed) in [(0.9, true), (0.45, false)] {
        let terrain = terrain_of(&[block(1.6, 0.0, length, 1.2, 0.08)]);
        let (mut p, mut plan, model) = planner(&terrain);
        let mut max_up = 0;
        let mut deepest: f64 = 0.0;
        for k in 1..=(60.0 / DT) as usize {
            let out = p.tick(k as f64 * DT, &crossing(0.1), &terrain).unwrap();
            max_up = max_up.max(out.feet.iter().filter(|f| !f.in_contact).count());
            deepest = deepest.max(penetration(out, &model, &terrain));
            if out.status.reactions.stopped_before_obstacle.is_some() {
                p.fill_contact_plan(&mut plan).unwrap();
                assert!(plan.contacts_at(plan.n_knots() - 1).iter().all(|&c| c));
            }
        }
        let out = p.output();
        let past = out.centre.position.x > 1.6 + 0.5 * length + 0.4;
        assert!(max_up <= 2, "{length} m: {max_up} legs up at once");
        assert!(deepest < 1e-9, "{length} m: penetration {deepest}");
        assert!(
            out.feet.iter().all(|f| f.in_contact),
            "{length} m: a leg up"
        );
        assert_eq!(past, crossed, "{length} m: at {}", out.centre.position.x);
        if !crossed {
            assert_eq!(
                out.status.reactions.stopped_before_obstacle,
                Some(ObstacleIssue::TooManyLegsAtOnce)
            );
            assert!(max_up == 0);
        }
    }
}

/// An obstacle first seen 0.3 m ahead of the front wheel at 0.5 m/s: the planner either lifts at
/// the speed it has or slows on all wheels first; it never lifts while braking at the braking
/// limit when it could still stop, and no wheel enters the obstacle.
#[test]
fn a_late_obstacle_is_not_lifted_for_while_braking_hard() {
    let late = terrain_of(&[block(2.5, 0.222, 0.03, 0.3, 0.10)]);
    let empty = Terrain::default();
    let (mut p, _, model) = planner(&empty);
    let mut seen = false;
    let mut lifted_while_braking = false;
    let mut deepest: f64 = 0.0;
    let mut was_up = [false; 4];
    let mut v_prev = 0.0;
    for k in 1..=(20.0 / DT) as usize {
        let t = k as f64 * DT;
        let front = p.output().feet[LF].position.x + model.wheel_radius;
        seen |= 2.5 - 0.015 - front <= 0.3;
        let terrain = if seen { &late } else { &empty };
        let out = p.tick(t, &crossing(0.5), terrain).unwrap();
        let v = out.centre.twist.vx;
        let decel = (v_prev - v) / DT;
        for (i, f) in out.feet.iter().enumerate() {
            let up = !f.in_contact;
            if up && !was_up[i] && decel > model.max_linear_acceleration + 1e-6 {
                lifted_while_braking = true;
            }
            was_up[i] = up;
        }
        v_prev = v;
        deepest = deepest.max(penetration(out, &model, &late));
    }
    assert!(seen);
    assert!(!lifted_while_braking, "a leg lifted while braking hard");
    assert!(deepest < 1e-9, "penetration {deepest}");
    assert!(p.output().centre.position.x > 3.0, "crossed");
}

/// Runs the thin plane at 0.1 m/s and commands `stop` at `t_stop`; returns the planner after 15 s
/// and the leg that was in the air at the stop.
fn stop_at(t_stop: f64) -> (HybridPlanner, Vec<bool>) {
    let terrain = terrain_of(&[block(1.5, 0.222, 0.03, 0.3, 0.10)]);
    let (mut p, _, _) = planner(&terrain);
    let mut up_at_stop = vec![false; 4];
    for k in 1..=((t_stop + 15.0) / DT) as usize {
        let t = k as f64 * DT;
        let cmd = if t < t_stop {
            crossing(0.1)
        } else {
            LocomotionCommand::stop()
        };
        let out = p.tick(t, &cmd, &terrain).unwrap();
        if (t - t_stop).abs() < 0.5 * DT {
            up_at_stop = out.feet.iter().map(|f| !f.in_contact).collect();
        }
    }
    (p, up_at_stop)
}

/// `stop` while a leg is in the air: the leg lands (back where it was, before the obstacle, or
/// beyond it after finishing the crossing), then the robot stands on all wheels at rest. Before,
/// a swing that had not passed its obstacle stayed in the air for good.
#[test]
fn stop_mid_swing_lands_the_leg_then_stops() {
    // When does LF lift and land without a stop?
    let terrain = terrain_of(&[block(1.5, 0.222, 0.03, 0.3, 0.10)]);
    let (mut p, _, _) = planner(&terrain);
    let (mut lift, mut land) = (None, None);
    for k in 1..=(20.0 / DT) as usize {
        let t = k as f64 * DT;
        let out = p.tick(t, &crossing(0.1), &terrain).unwrap();
        let up = !out.feet[LF].in_contact;
        if up && lift.is_none() {
            lift = Some(t);
        }
        if !up && lift.is_some() && land.is_none() {
            land = Some(t);
        }
    }
    let (lift, land) = (lift.unwrap(), land.unwrap());
    // just after the lift-off (before the plane), and late in the swing (over or past it)
    for t_stop in [lift + 0.1, lift + 0.8 * (land - lift)] {
        let (p, up) = stop_at(t_stop);
        assert!(up[LF], "LF was up at {t_stop}");
        let out = p.output();
        assert!(
            out.feet.iter().all(|f| f.in_contact),
            "stop at {t_stop}: a leg is still up"
        );
        assert!(out.centre.twist.vx.abs() < 1e-9, "stop at {t_stop}: moving");
        assert!(
            out.feet.iter().all(|f| (f.position.z).abs() < 1e-9),
            "stop at {t_stop}: a wheel stands off the ground"
        );
    }
}

/// Runs the crossing at `v` toward a thin plane under the left wheels that appears when the front
/// wheel is `ahead` (m) from it; returns when it appeared and when LF lifted (s), and the deepest
/// penetration of any wheel (m).
fn lift_after_perception(settings: &PlannerSettings, v: f64, ahead: f64) -> (f64, f64, f64) {
    let plane = terrain_of(&[block(2.5, 0.222, 0.03, 0.3, 0.10)]);
    let empty = Terrain::default();
    let model = hylo_testkit::pholus::planner_model();
    let mut p = HybridPlanner::new(&model, settings).unwrap();
    p.reset_nominal(0.0, 0.0, 0.0, 0.0, &empty);
    let (mut seen, mut lift) = (None, None);
    let mut deepest: f64 = 0.0;
    for k in 1..=(20.0 / DT) as usize {
        let t = k as f64 * DT;
        let front = p.output().feet[LF].position.x + model.wheel_radius;
        if seen.is_none() && 2.5 - 0.015 - front <= ahead {
            seen = Some(t);
        }
        let terrain = if seen.is_some() { &plane } else { &empty };
        let out = p.tick(t, &crossing(v), terrain).unwrap();
        if lift.is_none() && !out.feet[LF].in_contact {
            lift = Some(t);
        }
        deepest = deepest.max(penetration(out, &model, &plane));
    }
    (seen.expect("perceived"), lift.expect("LF lifts"), deepest)
}

/// An obstacle perceived 0.2 m ahead of the front wheel at 0.3 m/s, which the robot can still
/// stop before: LF lifts no sooner than `lift_notice` after the lift first entered the plan (the
/// MPC's time to move the CoM), without touching the obstacle. Without the notice it lifts
/// sooner (so the check can fail).
#[test]
fn a_lift_comes_with_the_notice_when_the_robot_can_stop() {
    let settings = PlannerSettings::default();
    let (seen, lift, deepest) = lift_after_perception(&settings, 0.3, 0.2);
    assert!(
        lift - seen >= settings.lift_notice - DT,
        "lifted {:.3} s after perception",
        lift - seen
    );
    assert!(deepest < 1e-9, "penetration {deepest}");
    let none = PlannerSettings {
        lift_notice: 0.0,
        ..PlannerSettings::default()
    };
    let (seen0, lift0, _) = lift_after_perception(&none, 0.3, 0.2);
    println!(
        "lift after perception: {:.3} s, without the notice {:.3} s",
        lift - seen,
        lift0 - seen0
    );
    assert!(
        lift0 - seen0 < settings.lift_notice - DT,
        "without the notice LF lifted {:.3} s after perception",
        lift0 - seen0
    );
}

/// A brick under the left wheels, yawed 27° from the path, whose crossing by LF and by LH
/// overlap: never both left legs in the air at once, no wheel into the brick; the planner
/// crosses or stops before it with `TooManyLegsAtOnce`.
#[test]
fn a_yawed_brick_on_one_side_never_lifts_both_legs_of_that_side() {
    let brick = Obstacle::resting(2.914, 0.223, 0.0, -0.464, Vector3::new(0.39, 0.23, 0.075));
    let terrain = terrain_of(&[brick]);
    let (mut p, _, model) = planner(&terrain);
    let left: Vec<usize> = (0..4).filter(|&j| model.nominal_feet[j].y > 0.0).collect();
    let mut deepest: f64 = 0.0;
    let mut refused = false;
    for k in 1..=(40.0 / DT) as usize {
        let t = k as f64 * DT;
        let out = p.tick(t, &crossing(0.35), &terrain).unwrap();
        let up = left.iter().filter(|&&j| !out.feet[j].in_contact).count();
        assert!(up < 2, "t = {t:.3}: both left legs in the air");
        deepest = deepest.max(penetration(out, &model, &terrain));
        refused |=
            out.status.reactions.stopped_before_obstacle == Some(ObstacleIssue::TooManyLegsAtOnce);
    }
    assert!(deepest < 1e-9, "penetration {deepest}");
    let x = p.output().centre.position.x;
    assert!(
        x > 3.5 || refused,
        "neither crossed (x = {x:.2}) nor refused"
    );
}

/// A thin plane under both front wheels, yawed so that the front pair's conflicts end where the
/// hind pair's begin (campaign seed 57): no pattern lands one pair before the other lifts, and
/// the legs waited for each other for good, the robot standing still far before the plane. The
/// crossing is now refused before any leg lifts (all four would be in the air at once), and the
/// robot stops short of the plane.
#[test]
fn a_plane_that_leaves_no_room_between_the_pairs_is_refused_before_any_lift() {
    let plane = Obstacle::resting(1.718, 0.0, 0.0, -0.456, Vector3::new(0.048, 0.478, 0.113));
    let terrain = terrain_of(&[plane]);
    let (mut p, _, model) = planner(&terrain);
    let mut deepest: f64 = 0.0;
    for k in 1..=(20.0 / DT) as usize {
        let out = p.tick(k as f64 * DT, &crossing(0.19), &terrain).unwrap();
        assert!(out.feet.iter().all(|f| f.in_contact), "a leg lifted");
        deepest = deepest.max(penetration(out, &model, &terrain));
    }
    let out = p.output();
    // (refused as a group: all four would be up at once, or a pair on a skewed line support)
    assert!(
        matches!(
            out.status.reactions.stopped_before_obstacle,
            Some(ObstacleIssue::TooManyLegsAtOnce | ObstacleIssue::LineSupportEnvelope)
        ),
        "{:?}",
        out.status.reactions.stopped_before_obstacle
    );
    assert!(deepest < 1e-9, "penetration {deepest}");
    // it drove up to the plane, not stood at the start
    assert!(out.centre.position.x > 0.8, "at {}", out.centre.position.x);
    let speed = out.centre.velocity.norm();
    assert!(speed < 1e-3, "still moving at {speed}");
}

/// A plane under the right wheels, yawed 40°, leaving 0.1 m between the front and hind legs'
/// conflicts (campaign seed 316): the hind leg waits for the front leg's landing, and before
/// the robot paced the whole approach for it, crawling at a tenth of the command and never
/// getting there. Now it approaches at speed and keeps the pace only from before the front
/// lift to the hind lift; both right legs cross one after the other.
#[test]
fn a_pattern_wait_paces_only_the_stretch_between_the_conflicts() {
    let plane = Obstacle::resting(1.386, -0.222, 0.0, -0.706, Vector3::new(0.05, 0.304, 0.147));
    let terrain = terrain_of(&[plane]);
    let (mut p, _, model) = planner(&terrain);
    let mut deepest: f64 = 0.0;
    let mut swings = [0usize; 4];
    let mut was_up = [false; 4];
    let mut past_at = None;
    for k in 1..=(40.0 / DT) as usize {
        let t = k as f64 * DT;
        let out = p.tick(t, &crossing(0.36), &terrain).unwrap();
        let up = out.feet.iter().filter(|f| !f.in_contact).count();
        assert!(up <= 1, "t = {t}: {up} legs up");
        for (i, f) in out.feet.iter().enumerate() {
            if !f.in_contact && !was_up[i] {
                swings[i] += 1;
            }
            was_up[i] = !f.in_contact;
        }
        deepest = deepest.max(penetration(out, &model, &terrain));
        if past_at.is_none() && out.centre.position.x > 2.0 {
            past_at = Some(t);
        }
    }
    assert!(deepest < 1e-9, "penetration {deepest}");
    assert_eq!(swings, [0, 1, 0, 1]);
    // The pace binds from before the front lift to the hind lift: 0.043 m/s over the front
    // leg's conflict and the 0.1 m after it (12 s with the front leg up), then on at 0.36 m/s:
    // past at 22 s. Pacing from the start, it would take 55 s.
    let x_end = p.output().centre.position.x;
    let past_at = past_at
        .unwrap_or_else(|| panic!("never got past the plane: at {x_end}, swings {swings:?}"));
    assert!(past_at < 26.0, "past the plane at {past_at} s");
}

/// Walking up to a box it does not cross, then `stop` (campaign seed 160): the stop resets the
/// stance the gait left to the nominal one by rolling the feet, and rolled the front wheel
/// into the box's side. A foot that would touch an obstacle now stays where it is.
#[test]
fn stopping_after_a_walk_rolls_no_wheel_into_the_obstacle_it_stood_at() {
    let bx = Obstacle::resting(1.666, 0.222, 0.0, 0.239, Vector3::new(0.416, 0.597, 0.293));
    let terrain = terrain_of(&[bx]);
    let (mut p, _, model) = planner(&terrain);
    let walk = LocomotionCommand::new(MotionMode::Walk, 0.028, 0.0, 0.0);
    let stop = LocomotionCommand::new(MotionMode::Stop, 0.0, 0.0, 0.0);
    let mut deepest: f64 = 0.0;
    let mut held = false;
    for k in 1..=(86.0 / DT) as usize {
        let t = k as f64 * DT;
        let cmd = if t < 82.0 { &walk } else { &stop };
        let out = p.tick(t, cmd, &terrain).unwrap();
        deepest = deepest.max(penetration(out, &model, &terrain));
        held |= t >= 82.0 && out.status.reactions.held_to_avoid_contact;
    }
    assert!(deepest < 1e-9, "penetration {deepest}");
    assert!(held, "no foot was held back");
    let out = p.output();
    assert!(out.feet.iter().all(|f| f.in_contact));
}

/// A plane across both sides (paper Sec. IV-D), outside and inside the line-support envelope:
/// yawed by 0.1 rad (4 cm of skew between the legs of a pair) or 14 cm high, it is refused
/// before any lift (both fell in closed loop); square and 5 cm high with 0.3 m/s commanded, it is
/// crossed a pair at a time at no more than `line_support_speed` while a pair is up (at 0.3 m/s
/// it fell).
#[test]
fn a_line_support_crossing_stays_within_its_envelope() {
    let settings = PlannerSettings::default();
    let v_line = settings.line_support_speed;
    for (yaw, height, crossed) in [(0.1, 0.05, false), (0.0, 0.14, false), (0.0, 0.05, true)] {
        let plane = Obstacle::resting(1.5, 0.0, 0.0, yaw, Vector3::new(0.05, 1.2, height));
        let terrain = terrain_of(&[plane]);
        let (mut p, _, model) = planner(&terrain);
        let mut deepest: f64 = 0.0;
        let mut max_up = 0;
        let mut fastest_on_line: f64 = 0.0;
        for k in 1..=(40.0 / DT) as usize {
            let out = p.tick(k as f64 * DT, &crossing(0.3), &terrain).unwrap();
            let up = out.feet.iter().filter(|f| !f.in_contact).count();
            max_up = max_up.max(up);
            if up == 2 {
                fastest_on_line = fastest_on_line.max(out.centre.velocity.norm());
            }
            deepest = deepest.max(penetration(out, &model, &terrain));
        }
        let out = p.output();
        let case = format!("yaw {yaw}, {height} m");
        assert!(deepest < 1e-9, "{case}: penetration {deepest}");
        assert!(out.feet.iter().all(|f| f.in_contact), "{case}: a leg up");
        if crossed {
            assert!(
                out.centre.position.x > 2.5,
                "{case}: at {}",
                out.centre.position.x
            );
            assert_eq!(max_up, 2, "{case}");
            assert!(
                fastest_on_line <= v_line + 1e-9,
                "{case}: {fastest_on_line} m/s"
            );
        } else {
            assert_eq!(max_up, 0, "{case}: a leg lifted");
            assert_eq!(
                out.status.reactions.stopped_before_obstacle,
                Some(ObstacleIssue::LineSupportEnvelope),
                "{case}"
            );
        }
    }
}
