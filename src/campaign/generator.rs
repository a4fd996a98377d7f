//! The seeded scenario generator of the campaign: terrains and commands nobody tuned for, drawn
//! from the documented distributions below, written as scenario files in the shipped format.
//!
//! # Distributions (each draw uniform in its range unless said otherwise)
//!
//! - **Start**: at the origin, heading ψ₀ ∈ [−π, π).
//! - **Command** (the first timeline segment), by mode: hybrid crossing 70 %, drive 10 %, walk 10 %,
//!   moonwalk 10 %.
//!   - crossing and drive: forward speed 0.05–0.6 m/s; with probability 0.3 a lateral speed of
//!     ±(0–0.1) m/s; with probability 0.4 a turn rate of ±(0–0.3) rad/s, at most speed / 1.5 m
//!     (a turning radius of at least 1.5 m, so the path meets the obstacles it is given);
//!   - walk and moonwalk: forward speed 0.02–0.08 m/s (the gait's stride allows 0.083 m/s).
//! - **Obstacles**, along the virtual centre's path under that command: the first 1.2–3 m from the
//!   start, one (60 %), two (25 %) or three (15 %), 1–3 m apart, each
//!   - a thin plane (35 %): 2–5 cm long, 20–50 cm wide, 4–15 cm high;
//!   - a brick (35 %): 0.3–1.2 m long, 20–50 cm wide, 4–12 cm high;
//!   - a box too tall to cross (15 %): 20–60 cm long and wide, 20–50 cm high;
//!   - placed under the left wheels, the right wheels, between them (centre) or across the whole
//!     width (1.2 m wide), a quarter each; yawed by ±45° from the path;
//!   - or (15 % of scenarios, instead of the above) a staircase across the whole width: 2–4 steps
//!     up of 5–10 cm each, treads 0.4–0.8 m, then as many down.
//! - **Mode changes**: with probability 0.3 the command switches at a random time (40 % of them
//!   inside a planned swing, found by running the planner open loop) to `stop` for 1–4 s, or to
//!   `drive`, then back.
//! - **Sensing range**: 0.5–2.5 m.
//! - Walk and moonwalk meet their first obstacle 0.8–1.6 m from the start (they are slow).
//! - The run ends with 4 s of `stop`; its duration covers the path at the commanded speed twice
//!   over, plus 10 s, at most 90 s; a moonwalk (in place) lasts 3–8 gait cycles after its start
//!   delay (12–30 s).
//!
//! The scenario's `[checks]` are `hylo run`'s defaults plus `end_past`: the base ends beyond the
//! last obstacle (its far side plus the robot's half length, along the path), or, on a turning
//! path (which curves back once past), `reach_past`: the base stood there at some time; for the
//! moonwalk, which stays in place, `max_displacement = 0.05` instead (plus the path of a mode
//! change to `drive`, which moves it).

use crate::scenario::checks::{Checks, EndPast};
use crate::scenario::Scenario;
use hylo_locomotion::footstep::{PlannerModel, PlannerSettings};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::fmt::Write as _;

/// Width of an obstacle "across the whole width" (m).
const ACROSS_WIDTH: f64 = 1.2;
/// Fewest and most gait cycles of a moonwalk (in place, it has no path to cover).
const MOONWALK_CYCLES: (u32, u32) = (3, 8);
/// How far a moonwalk, which stays in place, may end from its start (m).
const MOONWALK_DISPLACEMENT: f64 = 0.05;
/// Path integration step (s).
const PATH_DT: f64 = 0.01;

/// One timeline segment: mode name, velocity (vx, vy, ω) and duration (s).
type Segment = (&'static str, [f64; 3], f64);

/// What the generator needs to know of the robot: its nominal feet (heading frame, m) and wheel
/// radius (m).
#[derive(Clone, Debug)]
pub struct RobotFacts {
    /// Lateral offsets of the wheel lanes: the left (largest y) and right (smallest y) feet (m).
    pub lanes: [f64; 2],
    /// Half the robot's length over the wheels (m), from the centre to the farthest foot plus
    /// the wheel radius.
    pub half_length: f64,
}

impl RobotFacts {
    /// The facts of a planner model.
    pub fn of(model: &PlannerModel) -> Self {
        let ys = model.nominal_feet.iter().map(|f| f.y);
        let left = ys.clone().fold(f64::NEG_INFINITY, f64::max);
        let right = ys.fold(f64::INFINITY, f64::min);
        let reach = model
            .nominal_feet
            .iter()
            .map(|f| f.x.abs())
            .fold(0.0, f64::max);
        Self {
            lanes: [left, right],
            half_length: reach + model.wheel_radius,
        }
    }
}

/// The mode of a generated command.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Mode {
    Crossing,
    Drive,
    Walk,
    Moonwalk,
}

impl Mode {
    fn name(self) -> &'static str {
        match self {
            Mode::Crossing => "hybrid-crossing",
            Mode::Drive => "drive",
            Mode::Walk => "walk",
            Mode::Moonwalk => "moonwalk",
        }
    }
}

/// One box of the terrain, in the world frame.
#[derive(Clone, Debug)]
struct BoxSpec {
    name: String,
    centre: [f64; 2],
    size: [f64; 3],
    yaw: f64,
}

/// A point of the virtual centre's path: position, heading ψ and the unit tangent of travel.
#[derive(Copy, Clone, Debug)]
struct PathPoint {
    p: [f64; 2],
    heading: f64,
    tangent: [f64; 2],
}

/// The path of a constant twist from the start pose, sampled by arc length.
struct Path {
    points: Vec<(f64, PathPoint)>,
}

impl Path {
    fn new(yaw0: f64, twist: [f64; 3], length: f64) -> Self {
        let speed = twist[0].hypot(twist[1]).max(1e-6);
        let (mut x, mut y, mut psi, mut s) = (0.0, 0.0, yaw0, 0.0);
        let mut points = Vec::new();
        while s <= length + 1.0 {
            let (sn, cs) = psi.sin_cos();
            let v = [cs * twist[0] - sn * twist[1], sn * twist[0] + cs * twist[1]];
            points.push((
                s,
                PathPoint {
                    p: [x, y],
                    heading: psi,
                    tangent: [v[0] / speed, v[1] / speed],
                },
            ));
            x += v[0] * PATH_DT;
            y += v[1] * PATH_DT;
            psi += twist[2] * PATH_DT;
            s += speed * PATH_DT;
        }
        Self { points }
    }

    /// The point at arc length `s` (the nearest sample).
    fn at(&self, s: f64) -> PathPoint {
        let k = self.points.partition_point(|(sk, _)| *sk < s);
        self.points[k.min(self.points.len() - 1)].1
    }
}

/// A generated scenario: its file text and the scenario parsed from it.
#[derive(Clone, Debug)]
pub struct Generated {
    /// The seed.
    pub seed: u64,
    /// The scenario file (TOML), which re-runs it with `hylo run`.
    pub text: String,
    /// The scenario parsed from `text`.
    pub scenario: Scenario,
    /// The command's speed (m/s), for the speed reached.
    pub commanded_speed: f64,
    /// Path length from the start to beyond the last obstacle (m).
    pub path_length: f64,
}

/// Draws the scenario of `seed` for a robot with `facts`.
///
/// # Errors
/// A message if the generated file does not parse (a generator bug, reported, not hidden).
pub fn generate(seed: u64, facts: &RobotFacts, model: &PlannerModel) -> Result<Generated, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let yaw0 = rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI);
    let mode = match rng.gen_range(0.0..1.0) {
        u if u < 0.7 => Mode::Crossing,
        u if u < 0.8 => Mode::Drive,
        u if u < 0.9 => Mode::Walk,
        _ => Mode::Moonwalk,
    };
    let twist = draw_twist(&mut rng, mode);
    let speed = twist[0].hypot(twist[1]);
    let sensing_range = rng.gen_range(0.5..2.5);

    // Obstacles along the path.
    let first = match mode {
        Mode::Crossing | Mode::Drive => rng.gen_range(1.2..3.0),
        // the gaits are slow: the obstacle closer, so it is met within the run
        Mode::Walk | Mode::Moonwalk => rng.gen_range(0.8..1.6),
    };
    let count = match rng.gen_range(0.0..1.0) {
        u if u < 0.6 => 1,
        u if u < 0.85 => 2,
        _ => 3,
    };
    let stairs = rng.gen_bool(0.15);
    let mut along = vec![first];
    if !stairs {
        for _ in 1..count {
            let last = *along.last().unwrap_or(&first);
            along.push(last + rng.gen_range(1.0..3.0));
        }
    }
    let path = Path::new(yaw0, twist, along.last().copied().unwrap_or(first) + 6.0);
    let mut boxes = Vec::new();
    let mut far_side = 0.0f64;
    if stairs {
        far_side = staircase(&mut rng, &path, first, &mut boxes);
    } else {
        for (k, &s) in along.iter().enumerate() {
            far_side = far_side.max(obstacle(&mut rng, facts, &path, s, k, &mut boxes));
        }
    }
    let path_length = far_side + facts.half_length + 0.1;

    // The timeline: the command, perhaps a mode change, then a stop.
    let moving = if mode == Mode::Moonwalk {
        // in place: a number of gait cycles (T_sw + T_st each) after the start delay
        let p = PlannerSettings::default();
        let cycles = rng.gen_range(MOONWALK_CYCLES.0..=MOONWALK_CYCLES.1);
        p.gait_start_delay + cycles as f64 * (p.swing_time + p.stance_time)
    } else {
        (2.0 * path_length / speed.max(0.02) + 10.0).min(82.0)
    };
    let mut segments = vec![(mode.name(), twist, moving)];
    if rng.gen_bool(0.3) {
        segments = mode_change(&mut rng, seed, mode, twist, moving, model, &boxes, yaw0)?;
    }
    let duration = segments.iter().map(|s| s.2).sum::<f64>() + 4.0;
    segments.push(("stop", [0.0; 3], 4.0));

    let end = path.at(far_side);
    let last_tangent = end.tangent;
    let checks = if mode == Mode::Moonwalk {
        // the moonwalk stays in place (paper Sec. IV-C); a mode change to `drive` moves it by
        // the drive's path
        let driven: f64 = segments
            .iter()
            .filter(|s| s.0 == Mode::Drive.name())
            .map(|s| s.1[0].hypot(s.1[1]) * s.2)
            .sum();
        Checks {
            max_displacement: Some(MOONWALK_DISPLACEMENT + driven),
            ..Checks::default()
        }
    } else {
        let past = vec![EndPast {
            point: end.p,
            direction: last_tangent,
            distance: facts.half_length + 0.1,
        }];
        if twist[2] == 0.0 {
            Checks {
                end_past: past,
                ..Checks::default()
            }
        } else {
            // a turning path curves back once past: the base must have been past at some time
            Checks {
                reach_past: past,
                ..Checks::default()
            }
        }
    };
    let text = write_toml(
        seed,
        yaw0,
        mode,
        &boxes,
        &segments,
        duration,
        sensing_range,
        &checks,
    );
    let origin = format!("campaign/seed-{seed}.toml");
    let scenario = Scenario::parse(&text, &origin).map_err(|e| format!("seed {seed}: {e}"))?;
    Ok(Generated {
        seed,
        text,
        scenario,
        commanded_speed: speed,
        path_length,
    })
}

fn draw_twist(rng: &mut ChaCha8Rng, mode: Mode) -> [f64; 3] {
    match mode {
        Mode::Crossing | Mode::Drive => {
            let vx: f64 = rng.gen_range(0.05..0.6);
            let vy = if rng.gen_bool(0.3) {
                rng.gen_range(-0.1..0.1)
            } else {
                0.0
            };
            let omega = if rng.gen_bool(0.4) {
                let max = (vx / 1.5).min(0.3);
                rng.gen_range(-max..max)
            } else {
                0.0
            };
            [vx, vy, omega]
        }
        Mode::Walk | Mode::Moonwalk => [rng.gen_range(0.02..0.08), 0.0, 0.0],
    }
}

/// Places one obstacle at arc length `s`; returns the arc length of its far side.
fn obstacle(
    rng: &mut ChaCha8Rng,
    facts: &RobotFacts,
    path: &Path,
    s: f64,
    k: usize,
    boxes: &mut Vec<BoxSpec>,
) -> f64 {
    let (kind, size) = match rng.gen_range(0.0..1.0) {
        u if u < 0.35 / 0.85 => (
            "thin plane",
            [
                rng.gen_range(0.02..0.05),
                rng.gen_range(0.2..0.5),
                rng.gen_range(0.04..0.15),
            ],
        ),
        u if u < 0.70 / 0.85 => (
            "brick",
            [
                rng.gen_range(0.3..1.2),
                rng.gen_range(0.2..0.5),
                rng.gen_range(0.04..0.12),
            ],
        ),
        _ => (
            "tall box",
            [
                rng.gen_range(0.2..0.6),
                rng.gen_range(0.2..0.6),
                rng.gen_range(0.2..0.5),
            ],
        ),
    };
    let mut size = size;
    let (lane, place) = match rng.gen_range(0..4) {
        0 => (facts.lanes[0], "left"),
        1 => (facts.lanes[1], "right"),
        2 => (0.0, "centre"),
        _ => {
            size[1] = ACROSS_WIDTH;
            (0.0, "across")
        }
    };
    let yaw_off = rng.gen_range(-std::f64::consts::FRAC_PI_4..std::f64::consts::FRAC_PI_4);
    // The box's near side at `s`: its centre half its extent along the path further on.
    let extent = 0.5 * (size[0] * yaw_off.cos().abs() + size[1] * yaw_off.sin().abs());
    let c = path.at(s + extent);
    let (sn, cs) = c.heading.sin_cos();
    let centre = [c.p[0] - sn * lane, c.p[1] + cs * lane];
    let travel = c.tangent[1].atan2(c.tangent[0]);
    boxes.push(BoxSpec {
        name: format!("{kind} {k} ({place})"),
        centre,
        size,
        yaw: travel + yaw_off,
    });
    s + 2.0 * extent
}

/// A staircase across the whole width from arc length `s`; returns the arc length of its end.
fn staircase(rng: &mut ChaCha8Rng, path: &Path, s: f64, boxes: &mut Vec<BoxSpec>) -> f64 {
    let steps = rng.gen_range(2..=4);
    let rise = rng.gen_range(0.05..0.10);
    let tread = rng.gen_range(0.4..0.8);
    let mut at = s;
    for k in 0..2 * steps {
        // up: heights rise, rise·2, ...; down: back again
        let level = if k < steps { k + 1 } else { 2 * steps - k };
        let c = path.at(at + 0.5 * tread);
        let travel = c.tangent[1].atan2(c.tangent[0]);
        boxes.push(BoxSpec {
            name: format!("step {k}"),
            centre: c.p,
            size: [tread, ACROSS_WIDTH, rise * level as f64],
            yaw: travel,
        });
        at += tread;
    }
    at
}

/// A timeline with a mode change at a random time: half-way through a planned swing with
/// probability 0.4 (found by the planner run open loop on the scenario so far), else anywhere.
#[allow(clippy::too_many_arguments)]
fn mode_change(
    rng: &mut ChaCha8Rng,
    seed: u64,
    mode: Mode,
    twist: [f64; 3],
    moving: f64,
    model: &PlannerModel,
    boxes: &[BoxSpec],
    yaw0: f64,
) -> Result<Vec<Segment>, String> {
    let in_swing = rng.gen_bool(0.4);
    let mut at = rng.gen_range(0.2..0.8) * moving;
    if in_swing {
        let plain = vec![(mode.name(), twist, moving)];
        let text = write_toml(
            seed,
            yaw0,
            mode,
            boxes,
            &plain,
            moving,
            2.5,
            &Checks::default(),
        );
        let s = Scenario::parse(&text, "campaign").map_err(|e| format!("seed {seed}: {e}"))?;
        let mut swings = Vec::new();
        let mut was = false;
        s.run_planner(model, 50.0, |o| {
            let up = o.feet.iter().any(|f| !f.in_contact);
            if up && !was {
                swings.push(o.time);
            }
            was = up;
        })
        .map_err(|e| format!("seed {seed}: {e}"))?;
        if !swings.is_empty() {
            at = swings[rng.gen_range(0..swings.len())] + 0.3;
        }
    }
    let at = at.clamp(0.5, moving - 0.5);
    let (other, other_twist, pause) = if rng.gen_bool(0.5) {
        ("stop", [0.0; 3], rng.gen_range(1.0..4.0))
    } else {
        ("drive", twist, rng.gen_range(1.0..4.0))
    };
    Ok(vec![
        (mode.name(), twist, at),
        (other, other_twist, pause),
        (mode.name(), twist, moving - at),
    ])
}

#[allow(clippy::too_many_arguments)]
fn write_toml(
    seed: u64,
    yaw0: f64,
    mode: Mode,
    boxes: &[BoxSpec],
    segments: &[Segment],
    duration: f64,
    sensing_range: f64,
    checks: &Checks,
) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# Generated by `hylo campaign` (seed {seed}); re-run it with"
    );
    let _ = writeln!(t, "#   hylo run seed-{seed}.toml");
    let _ = writeln!(t, "name = \"seed-{seed}\"");
    let _ = writeln!(
        t,
        "description = \"campaign seed {seed}: {} past {} obstacle(s)\"",
        mode.name(),
        boxes.len()
    );
    let _ = writeln!(t, "duration = {duration:.3}");
    let _ = writeln!(t, "sensing_range = {sensing_range:.3}\n");
    let _ = writeln!(t, "[start]\nx = 0.0\ny = 0.0\nyaw = {yaw0:.6}\n");
    for b in boxes {
        let _ = writeln!(t, "[[terrain.obstacles]]");
        let _ = writeln!(t, "name = \"{}\"", b.name);
        let _ = writeln!(t, "position = [{:.4}, {:.4}]", b.centre[0], b.centre[1]);
        let _ = writeln!(
            t,
            "size = [{:.4}, {:.4}, {:.4}]",
            b.size[0], b.size[1], b.size[2]
        );
        let _ = writeln!(t, "yaw = {:.6}\n", b.yaw);
    }
    for (name, v, d) in segments {
        let _ = writeln!(t, "[[timeline]]\nmode = \"{name}\"");
        let _ = writeln!(t, "velocity = [{:.4}, {:.4}, {:.4}]", v[0], v[1], v[2]);
        let _ = writeln!(t, "duration = {d:.3}\n");
    }
    let _ = writeln!(t, "[checks]");
    if let Some(d) = checks.max_displacement {
        let _ = writeln!(t, "max_displacement = {d}");
    }
    for (name, lines) in [
        ("end_past", &checks.end_past),
        ("reach_past", &checks.reach_past),
    ] {
        for e in lines {
            let _ = writeln!(
                t,
                "{name} = [{{ point = [{:.4}, {:.4}], direction = [{:.6}, {:.6}], distance = {:.3} }}]",
                e.point[0], e.point[1], e.direction[0], e.direction[1], e.distance
            );
        }
    }
    t
}
