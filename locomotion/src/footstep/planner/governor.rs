//! The speed governor of the rolling modes: each leg's next conflict (its gate), the legs that
//! must swing together (paper Fig. 3), and the speed caps that let every lift come at the
//! distance of paper Eq. 7, keep the support pattern, or stop before what is not crossed.

use super::super::command::Twist;
use super::super::geometry::lift_time;
use super::super::output::ObstacleIssue;
use super::super::settings::PlannerSettings;
use super::crossing::{supports_straddle, Gate, APEX_RAISE_MIN, LINE_LIFT_SLACK_STEPS};
use super::leg::Leg;
use super::HybridPlanner;

/// A robot slower than this fraction of the commanded speed counts as stopped near the start
/// of a run-up: it runs up from where it is.
const RUN_UP_NEAR_REST: f64 = 0.2;

/// Look-ahead steps of room, beyond the stop margin, that two legs' conflicts must leave between
/// them to be crossed one after the other ([`HybridPlanner::pattern_room`]); closer, they swing
/// together.
const PATTERN_ROOM_STEPS: f64 = 2.0;

/// The speeds and times of a rolling step, as the governor sees them before its update.
#[derive(Copy, Clone, Debug)]
pub(super) struct GovernorSpeeds {
    /// Time (s).
    pub(super) t: f64,
    /// Step length (s).
    pub(super) h: f64,
    /// Path parameter τ of the virtual centre.
    pub(super) tau: f64,
    /// The commanded generalised speed λ (before the caps).
    pub(super) lam_target: f64,
    /// The generalised speed now.
    pub(super) lam_now: f64,
    /// Generalised acceleration at the linear acceleration limit.
    pub(super) a_norm: f64,
    /// Generalised deceleration at the braking limit.
    pub(super) a_brake: f64,
}

/// The governor's cap on the generalised speed: the least of the caps the legs ask for.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(super) struct SpeedCap {
    /// Allowed generalised speed (infinite: no cap).
    pub(super) cap: f64,
    /// Whether a gate sets the cap: the robot then brakes at the braking limit to respect it.
    pub(super) from_gate: bool,
    /// The cap of the lift hold that binds, and when that hold ends (s from now).
    pub(super) hold: Option<(f64, f64)>,
}

impl SpeedCap {
    /// No cap.
    pub(super) const NONE: Self = Self {
        cap: f64::INFINITY,
        from_gate: false,
        hold: None,
    };

    /// Lowers the cap to `c` if it is lower (a gate's cap).
    fn offer(&mut self, c: f64) {
        if c < self.cap {
            self.cap = c;
            self.from_gate = true;
        }
    }

    /// Lowers the cap to `c` if it is lower, the cap of a hold that ends at `release`.
    fn offer_hold(&mut self, c: f64, release: f64) {
        if c < self.cap {
            self.cap = c;
            self.from_gate = true;
            self.hold = Some((c, release));
        }
    }
}

/// What one leg's gate asks of the governor ([`gate_speed_cap`]).
#[derive(Copy, Clone, Debug, PartialEq)]
pub(super) struct LegCap {
    /// A gate not crossed: the cap that stops the robot before it, the path distance (τ) within
    /// which it stops, and why it is not crossed. The other fields are then unused.
    pub(super) refused: Option<(f64, f64, ObstacleIssue)>,
    /// The cap that holds the robot short of the gate while the lift may not start, and when
    /// the hold ends (s from now).
    pub(super) hold: Option<(f64, f64)>,
    /// The cap at which the foot is up by the time it reaches the gate, after the other legs'
    /// swings it waits for (infinite: none).
    pub(super) time_cap: f64,
    /// Whether the time cap waits for other legs' swings (the support pattern), not only for
    /// the lift itself.
    pub(super) waits_for_pattern: bool,
    /// Whether the lift leaves a line support (two legs down): it comes only at the speed the
    /// governor allows.
    pub(super) lift_at_speed: bool,
    /// Time (s) the leg must still wait before it may lift.
    pub(super) lift_wait: f64,
    /// Whether the hold comes with a run-up (`None`: no hold, unchanged).
    pub(super) run_up: Option<bool>,
}

impl LegCap {
    fn refused(cap: f64, stop_distance: f64, issue: ObstacleIssue) -> Self {
        Self {
            refused: Some((cap, stop_distance, issue)),
            ..Self::free()
        }
    }

    fn free() -> Self {
        Self {
            refused: None,
            hold: None,
            time_cap: f64::INFINITY,
            waits_for_pattern: false,
            lift_at_speed: false,
            lift_wait: 0.0,
            run_up: None,
        }
    }
}

/// The planner state the governor reads to cap the speed for one leg's gate.
#[derive(Copy, Clone, Debug)]
pub(super) struct GateCapInputs<'a> {
    pub(super) legs: &'a [Leg],
    pub(super) gates: &'a [Option<Gate>],
    /// Per leg, the legs (bit mask, itself included) whose conflicts overlap its own in τ.
    pub(super) groups: &'a [u64],
    pub(super) settings: &'a PlannerSettings,
    /// Vertical speed limit (m/s).
    pub(super) max_vertical_speed: f64,
    /// The look-ahead's step in τ.
    pub(super) dtau: f64,
    pub(super) speeds: GovernorSpeeds,
}

/// Whether legs `i` and `j` may be in the air together when their swings overlap only
/// because of speed.
pub(super) fn may_overlap(groups: &[u64], settings: &PlannerSettings, i: usize, j: usize) -> bool {
    let n = groups.len();
    let together = (groups[i] | groups[j]).count_ones() as usize;
    let required = if settings.allow_pace {
        settings.min_support_legs_forced
    } else {
        settings.min_support_legs
    };
    n.saturating_sub(together) >= required
}

/// The speed cap leg `i` asks for its gate `g`, a pure function of the planner's state `c`,
/// the leg's foot rate on its path (m per unit τ) and the rest of its lift notice `notice` (s):
/// - a gate not crossed: stop before it, the stop margin short of it, at the normal
///   deceleration;
/// - a lift that may not start yet (the support gap after other legs' landings, the longer gap
///   of a lift that leaves a line support, the lift notice): stop short of the gate while the
///   hold lasts, or, for a lift that leaves a line support, stop at the start of a run-up that
///   meets the lift point of Eq. 7 at the commanded speed as the hold ends;
/// - the time cap: reach the gate no sooner than the foot is up, after the swings of the legs
///   it may not be in the air with (paper Fig. 3's pattern).
///
/// `None` for a swing already over its conflict.
pub(super) fn gate_speed_cap(
    c: &GateCapInputs<'_>,
    i: usize,
    g: Gate,
    foot_rate: f64,
    notice: f64,
) -> Option<LegCap> {
    let s = c.settings;
    let sp = &c.speeds;
    let leg = &c.legs[i];
    let d = (g.start - sp.tau).max(0.0);
    let ready = if leg.swinging {
        if leg.roll.cleared {
            return None;
        }
        let extra = if g.apex > leg.swing.planned_top() + APEX_RAISE_MIN {
            lift_time(g.apex - leg.swing.planned_top(), c.max_vertical_speed)
        } else {
            0.0
        };
        (leg.swing.moves_end() - sp.t).max(0.0) + extra
    } else {
        match g.crossable {
            Ok(()) => lift_time(g.apex - leg.support_z, c.max_vertical_speed),
            Err(issue) => {
                // Stop before it at the normal deceleration.
                let stop_tau = (s.stop_margin / foot_rate.max(1e-9)).min(d);
                let cap = (2.0 * sp.a_norm * (d - stop_tau).max(0.0)).sqrt();
                return Some(LegCap::refused(cap, (d - stop_tau).max(0.0), issue));
            }
        }
    };
    let waits = pattern_waits(c, i, &g);
    let mut out = LegCap {
        lift_at_speed: waits.leaves_line,
        ..LegCap::free()
    };
    let hold = if leg.swinging {
        waits.hold
    } else {
        waits.hold.max(notice)
    };
    if !leg.swinging && hold > 1e-9 {
        // May not lift before the hold is over: able to stop short of the gate. A lift that
        // leaves a line support stops further back, by the run-up in which the robot gets to
        // the commanded speed and then lifts (paper Eq. 7) at it: on the line the ZMP stays on
        // the line, and a line that accelerates away from the CoM balanced over it leaves the
        // CoM behind.
        out.lift_wait = hold;
        let margin = s.stop_margin / foot_rate.max(1e-9);
        // The run-up: only once the hold counts from landings alone: a hold that waits for a
        // swing to land must not stop the robot that far back (the swing may need it to drive
        // on to land at all).
        let run_up = waits.leaves_line && sp.lam_target > 1e-9 && waits.landed_hold >= hold - 1e-9;
        out.run_up = Some(run_up);
        // Safety: stop short of the gate while the hold lasts.
        let stop_cap = (2.0 * sp.a_norm * (d - margin.min(d))).sqrt();
        out.hold = Some(if run_up {
            let t_up = lift_time(g.apex - leg.support_z, c.max_vertical_speed);
            run_up_cap(
                sp,
                d,
                t_up,
                hold,
                LINE_LIFT_SLACK_STEPS * c.dtau,
                c.dtau,
                stop_cap,
            )
        } else {
            (stop_cap, hold)
        });
    }
    out.time_cap = time_cap(sp.a_norm, d, ready, &waits);
    out.waits_for_pattern = waits.wait > 0.0;
    Some(out)
}

/// The time cap of a lift `d` (τ) ahead that takes `ready` (s) and waits for `waits`: the pace
/// that covers the last stretch, from the end of the conflicts it waits for to the gate, in the
/// waits and the lift; held from before the first lift of the legs it waits for enters the
/// contact plan (the speed does not change while the CoM moves over the other legs and a leg
/// is in the air), and before that, no faster than the robot can brake from to that pace at
/// the normal deceleration `a_norm`.
fn time_cap(a_norm: f64, d: f64, ready: f64, waits: &PatternWaits) -> f64 {
    let t = ready + waits.wait;
    if t <= 1e-9 {
        return f64::INFINITY;
    }
    let pace = (d - waits.wait_dist).max(0.0) / t;
    let brake_dist = if waits.brake_dist.is_finite() {
        waits.brake_dist.min(waits.wait_dist)
    } else {
        0.0
    };
    (pace * pace + 2.0 * a_norm * brake_dist).sqrt()
}

/// What leg `i`'s lift waits for in the other legs' swings ([`pattern_waits`]).
#[derive(Copy, Clone, Debug)]
struct PatternWaits {
    /// Whether the lift leaves a line support (two legs down).
    leaves_line: bool,
    /// Time (s) to wait before the foot may be up at the gate: the other swings' landings and
    /// the support gap (paces the approach).
    wait: f64,
    /// Path distance (τ) to the end of the conflicts of the legs it waits for.
    wait_dist: f64,
    /// Path distance (τ) within which the pace of the pattern is reached: before the first lift
    /// of the legs it waits for enters the contact plan, at the speed now (0 when one is in the
    /// air or landed a moment ago).
    brake_dist: f64,
    /// Time (s) before the lift may start, with the longer gap of a lift that leaves a line
    /// support: the CoM must cross the quadrilateral from the line just landed on to the next
    /// one, so the leg stops at its gate for the rest.
    hold: f64,
    /// The part of `hold` that counts from landings done or under way (its end is known, and no
    /// swing waits for the robot to drive on to land).
    landed_hold: f64,
}

/// The waits leg `i`'s lift for gate `g` has for the legs it may not be in the air with.
fn pattern_waits(c: &GateCapInputs<'_>, i: usize, g: &Gate) -> PatternWaits {
    let s = c.settings;
    let t = c.speeds.t;
    let tau = c.speeds.tau;
    let n = c.legs.len();
    let lifting = (c.groups[i] | 1 << i).count_ones() as usize;
    let leaves_line = n.saturating_sub(lifting) <= 2;
    let line_gap = if leaves_line {
        s.line_support_gap.max(s.support_gap)
    } else {
        s.support_gap
    };
    let extra = line_gap - s.support_gap;
    let gap = s.support_gap;
    let mut w = PatternWaits {
        leaves_line,
        wait: 0.0,
        wait_dist: 0.0,
        brake_dist: f64::INFINITY,
        hold: 0.0,
        landed_hold: 0.0,
    };
    for j in 0..n {
        if j == i || c.groups[i] & (1 << j) != 0 {
            continue;
        }
        let other = &c.legs[j];
        let overlap_ok = may_overlap(c.groups, s, i, j);
        let Some(other_gate) = c.gates[j] else {
            if other.swinging {
                // Already past its conflict: its landing time, then the support gap.
                let to_land = if other.swing.descending {
                    other.swing.t_td - t
                } else {
                    lift_time(
                        other.swing.planned_top() - other.land_z,
                        c.max_vertical_speed,
                    )
                };
                if !overlap_ok {
                    w.brake_dist = 0.0;
                    w.wait = f64::max(w.wait, to_land.max(0.0) + gap);
                    w.hold = f64::max(w.hold, to_land.max(0.0) + line_gap);
                    if other.swing.descending {
                        // (landing where it is: the robot need not drive on)
                        w.landed_hold = f64::max(w.landed_hold, to_land.max(0.0) + line_gap);
                    }
                }
            } else if !overlap_ok && other.swing.t_td > 0.0 {
                // Landed a moment ago: the rest of the support gap.
                let since = t - other.swing.t_td;
                w.brake_dist = 0.0;
                w.wait = f64::max(w.wait, gap - since);
                w.hold = f64::max(w.hold, line_gap - since);
                w.landed_hold = f64::max(w.landed_hold, line_gap - since);
            }
            continue;
        };
        // Only legs that meet their conflict first.
        if other_gate.start > g.start || overlap_ok {
            continue;
        }
        let to_land = if other.swing.descending {
            (other.swing.t_td - t).max(0.0)
        } else {
            lift_time(other_gate.apex - other_gate.z_after, c.max_vertical_speed)
        } + gap;
        let d_other = (other_gate.end - tau).max(0.0);
        let t_up = lift_time(other_gate.apex - other.support_z, c.max_vertical_speed);
        let lift_ahead = c.speeds.lam_now * (t_up + s.lift_notice);
        w.brake_dist = w
            .brake_dist
            .min((other_gate.start - tau - lift_ahead).max(0.0));
        if to_land + 0.0 > w.wait || d_other > w.wait_dist {
            w.wait = w.wait.max(to_land);
            w.wait_dist = w.wait_dist.max(d_other);
        }
        w.hold = f64::max(w.hold, to_land + extra);
    }
    w
}

/// The cap and hold release of a lift held with a run-up: the robot stops where, starting the
/// run-up's time before the hold ends, it meets the lift point of Eq. 7 (`slack` before it) at
/// the commanded speed just as the hold ends. `d` is the gate's distance (τ), `t_up` the lift
/// time, `hold` the hold (s), `dtau` the look-ahead's step, `stop_cap` the cap that stops short
/// of the gate.
fn run_up_cap(
    sp: &GovernorSpeeds,
    d: f64,
    t_up: f64,
    hold: f64,
    slack: f64,
    dtau: f64,
    stop_cap: f64,
) -> (f64, f64) {
    let v = sp.lam_target;
    let a_norm = sp.a_norm;
    let lam_now = sp.lam_now;
    // distance to the lift point, and the ramp from rest to the speed
    let e = d - (v * (t_up + 2.0 * sp.h) + slack);
    let ramp = v * v / (2.0 * a_norm);
    // The run-up starts one look-ahead step further back than the ramp needs: `d` is known to a
    // step, and jumps by one as the look-ahead moves on. Still able to stop there (within that
    // step), or stopped near it:
    let can_stop = lam_now * lam_now <= 2.0 * a_norm * (e - ramp).max(0.0) + 1e-12
        || lam_now < RUN_UP_NEAR_REST * v;
    if v * hold > e && can_stop {
        // it would get there before the hold ends: stop at the run-up's start, and start as
        // late as the ramp allows
        let run_up_time = v / a_norm + (e - ramp).max(0.0) / v;
        let c = if hold > run_up_time {
            (2.0 * a_norm * (e - ramp - dtau).max(0.0)).sqrt()
        } else {
            f64::INFINITY
        };
        (c.min(stop_cap), (hold - run_up_time).max(0.0))
    } else {
        // it gets there after the hold anyway, or comes too fast to stop for a run-up: on at
        // the commanded speed, lifting as the hold ends
        (stop_cap, hold)
    }
}

impl HybridPlanner {
    /// The governor of a rolling step: finds each leg's gate and the crossing groups, and caps
    /// the speed for them ([`gate_speed_cap`]) and for the landing feet, which stay over their
    /// landing stretch until they touch down. Records the lift waits, the run-ups, the stop
    /// distance and the reactions.
    pub(super) fn speed_cap(
        &mut self,
        sp: &GovernorSpeeds,
        need_look: bool,
        crossing: bool,
    ) -> SpeedCap {
        let mut cap = SpeedCap::NONE;
        self.stop_distance = f64::INFINITY;
        let n = self.legs.len();
        for i in 0..n {
            self.gate[i] = None;
            self.groups[i] = 1 << i;
            self.lift_wait[i] = 0.0;
            self.lift_at_speed[i] = false;
        }
        if !(need_look && self.look.valid) {
            self.gate_seen.fill(None);
            return cap;
        }
        self.find_gates(sp.t, sp.tau, crossing);
        let line = self.cap_for_line_support(sp, &mut cap);
        // A crossing on a line support runs up to the line-support speed, not the command's, and
        // the contact plan predicts no faster once a hold is over.
        if line {
            self.lambda_target = self.lambda_target.min(self.settings.line_support_speed);
        }
        let sp = &GovernorSpeeds {
            lam_target: if line {
                sp.lam_target.min(self.settings.line_support_speed)
            } else {
                sp.lam_target
            },
            ..*sp
        };
        for i in 0..n {
            let Some(g) = self.gate[i] else { continue };
            let notice = if self.legs[i].swinging || g.crossable.is_err() {
                0.0
            } else {
                self.notice_left(i, sp.t, (g.start - sp.tau).max(0.0), sp.lam_now, sp.a_brake)
            };
            let inputs = GateCapInputs {
                legs: &self.legs,
                gates: &self.gate,
                groups: &self.groups,
                settings: &self.settings,
                max_vertical_speed: self.model.max_vertical_speed,
                dtau: self.look.dtau,
                speeds: *sp,
            };
            let foot_rate = self.look.legs[i].foot_rate;
            if let Some(leg_cap) = gate_speed_cap(&inputs, i, g, foot_rate, notice) {
                self.take_leg_cap(i, &g, &leg_cap, sp.lam_target, &mut cap);
            }
        }
        self.cap_for_landings(sp.t, sp.tau, &mut cap);
        cap
    }

    /// Each leg's gate (its next conflict), when the contact plan first had a lift for it, and
    /// the crossing groups: legs whose conflicts overlap in τ swing together, and a group that
    /// leaves too few legs down, or a support on one side only, is refused.
    fn find_gates(&mut self, t: f64, tau: f64, crossing: bool) {
        let n = self.legs.len();
        for i in 0..n {
            self.gate[i] = self.gate_of(i, tau, crossing);
            if self.gate[i].is_none() {
                self.run_up[i] = false;
            }
            self.gate_seen[i] = match (self.gate[i], self.gate_seen[i]) {
                (Some(g), Some((k, seen))) if g.crossable.is_ok() && g.obstacle == k => {
                    Some((k, seen))
                }
                (Some(g), _) if g.crossable.is_ok() => Some((g.obstacle, t)),
                _ => None,
            };
        }
        // Legs whose conflicts overlap in τ, or leave too little room between them for one leg
        // to land before the other lifts, must swing together.
        for i in 0..n {
            for j in 0..n {
                if i != j {
                    if let (Some(a), Some(b)) = (self.gate[i], self.gate[j]) {
                        let room = self.pattern_room(i, j);
                        if a.start < b.end + room && b.start < a.end + room {
                            self.groups[i] |= 1 << j;
                        }
                    }
                }
            }
        }
        for i in 0..n {
            if let Some(g) = &mut self.gate[i] {
                let size = self.groups[i].count_ones() as usize;
                let too_many = n - size < self.settings.min_support_legs_forced
                    || !supports_straddle(&self.model.nominal_feet, self.groups[i]);
                if g.crossable.is_ok() && too_many {
                    g.crossable = Err(ObstacleIssue::TooManyLegsAtOnce);
                }
            }
        }
        self.refuse_outside_line_envelope();
        self.spread_group_refusals();
    }

    /// Whether leg `i`'s crossing group leaves a line support (two legs down or fewer, the group
    /// more than one leg).
    fn leaves_line(&self, i: usize) -> bool {
        let size = self.groups[i].count_ones() as usize;
        size >= 2 && self.legs.len() - size <= 2
    }

    /// Refuses a crossing that leaves a line support outside the envelope it holds in
    /// ([`ObstacleIssue::LineSupportEnvelope`]): the conflicts of the group's legs skewed by more
    /// than `line_support_max_skew`, or a step higher than `line_support_max_height`.
    fn refuse_outside_line_envelope(&mut self) {
        let n = self.legs.len();
        for i in 0..n {
            let Some(g) = self.gate[i] else { continue };
            if g.crossable.is_err() || self.legs[i].swinging || !self.leaves_line(i) {
                continue;
            }
            let (mut first, mut last) = (f64::INFINITY, f64::NEG_INFINITY);
            for j in (0..n).filter(|&j| self.groups[i] & (1 << j) != 0) {
                if let Some(o) = self.gate[j] {
                    first = first.min(o.start);
                    last = last.max(o.start);
                }
            }
            let skew = (last - first) * self.look.legs[i].foot_rate;
            let step = g.apex - self.settings.clearance - self.legs[i].support_z;
            if skew > self.settings.line_support_max_skew + 1e-9
                || step > self.settings.line_support_max_height + 1e-9
            {
                if let Some(g) = &mut self.gate[i] {
                    g.crossable = Err(ObstacleIssue::LineSupportEnvelope);
                }
            }
        }
    }

    /// A group refused as a group (too many legs at once, a line support outside its envelope)
    /// refuses the crossing of every leg it swings with, and theirs of every leg they swing with
    /// (a group need not be symmetric: a leg overlapping two others that do not overlap each
    /// other groups with both): the robot then stops before the first of their gates instead
    /// of lifting a leg it could not land. Legs already in the air keep their swing.
    fn spread_group_refusals(&mut self) {
        let n = self.legs.len();
        for _ in 1..n {
            for i in 0..n {
                let issue = match self.gate[i] {
                    Some(Gate {
                        crossable:
                            Err(
                                issue @ (ObstacleIssue::TooManyLegsAtOnce
                                | ObstacleIssue::LineSupportEnvelope),
                            ),
                        ..
                    }) => issue,
                    _ => continue,
                };
                for j in 0..n {
                    if self.groups[i] & (1 << j) == 0 || self.legs[j].swinging {
                        continue;
                    }
                    if let Some(g) = &mut self.gate[j] {
                        if g.crossable.is_ok() {
                            g.crossable = Err(issue);
                        }
                    }
                }
            }
        }
    }

    /// The speed of a crossing that leaves a line support: no faster than
    /// `line_support_speed` while a pair lifted for it is in the air, and, before a lift
    /// that leaves one, no faster than the robot can brake from to that speed by the time the
    /// lift enters the contact plan (its lift time and the lift notice at the speed now).
    /// Returns whether such a crossing is in view.
    fn cap_for_line_support(&mut self, sp: &GovernorSpeeds, cap: &mut SpeedCap) -> bool {
        let v = self.settings.line_support_speed;
        let mut in_view = false;
        if self.legs.iter().any(|l| l.swinging && l.roll.on_line) {
            cap.offer(v);
            in_view = true;
        }
        for i in 0..self.legs.len() {
            let Some(g) = self.gate[i] else { continue };
            if g.crossable.is_err() || self.legs[i].swinging || !self.leaves_line(i) {
                continue;
            }
            let t_up = lift_time(
                g.apex - self.legs[i].support_z,
                self.model.max_vertical_speed,
            );
            let room = (g.start - sp.tau) - sp.lam_now * (t_up + self.settings.lift_notice);
            cap.offer((v * v + 2.0 * sp.a_norm * room.max(0.0)).sqrt());
            in_view = true;
        }
        if in_view && cap.cap < sp.lam_target {
            self.reactions.slowed_to_lift = true;
        }
        in_view
    }

    /// The least room (τ) between the conflicts of legs `i` and `j` for one of them to land
    /// after its conflict and the other to lift before its own, one after the other: the stop
    /// margin at the slower foot (the waiting leg's hold stops the robot that far short of its
    /// gate) and [`PATTERN_ROOM_STEPS`] look-ahead steps (a conflict is known to a step).
    fn pattern_room(&self, i: usize, j: usize) -> f64 {
        let rate = self.look.legs[i]
            .foot_rate
            .min(self.look.legs[j].foot_rate)
            .max(1e-9);
        self.settings.stop_margin / rate + PATTERN_ROOM_STEPS * self.look.dtau
    }

    /// Applies leg `i`'s cap for gate `g` to `cap`, and records what it says: the stop
    /// distance and reason of a refusal, the lift wait, the run-up, and why the robot slows.
    fn take_leg_cap(
        &mut self,
        i: usize,
        g: &Gate,
        leg_cap: &LegCap,
        lam_target: f64,
        cap: &mut SpeedCap,
    ) {
        if let Some((c, stop_distance, issue)) = leg_cap.refused {
            self.stop_distance = self.stop_distance.min(stop_distance);
            cap.offer(c);
            if c < lam_target {
                self.reactions.stopped_before_obstacle = Some(issue);
                self.reactions.obstacle = Some(g.obstacle);
            }
            return;
        }
        self.lift_at_speed[i] = leg_cap.lift_at_speed;
        if let Some(run_up) = leg_cap.run_up {
            self.lift_wait[i] = leg_cap.lift_wait;
            self.run_up[i] = run_up;
        }
        if let Some((c, release)) = leg_cap.hold {
            cap.offer_hold(c, release);
        }
        cap.offer(leg_cap.time_cap);
        if leg_cap.time_cap < lam_target {
            if leg_cap.waits_for_pattern {
                self.reactions.slowed_for_pattern = true;
            } else {
                self.reactions.slowed_to_lift = true;
            }
            self.reactions.obstacle = Some(g.obstacle);
        }
    }

    /// Landing feet stay over their landing stretch until they touch down: caps the speed so
    /// that the virtual centre covers no more than the rest of the stretch before then.
    fn cap_for_landings(&self, t: f64, tau: f64, cap: &mut SpeedCap) {
        for (leg, path) in self.legs.iter().zip(&self.look.legs) {
            if leg.swinging && leg.swing.descending {
                let st = path.stretches[path.index_at(tau)];
                if !st.is_conflict() && st.end.is_finite() {
                    let to_touch_down = (leg.swing.t_td - t).max(1e-6);
                    cap.cap = cap.cap.min((st.end - tau).max(0.0) / to_touch_down);
                }
            }
        }
    }

    /// The goal twist under the governor's cap and the wheels' steering alignment; records the
    /// allowed speed, the hold's release and the speed scale.
    pub(super) fn governed_goal(
        &mut self,
        target: &Twist,
        lam_target: f64,
        cap: &SpeedCap,
    ) -> Twist {
        let align = self.alignment(target, lam_target);
        if align < 1.0 - 1e-12 && lam_target > 0.0 {
            self.reactions.waiting_for_steering = true;
        }
        let lam_goal = (lam_target * align).min(cap.cap).max(0.0);
        self.lambda_goal = lam_goal;
        self.hold_release = match cap.hold {
            Some((c, release)) if c <= cap.cap + 1e-12 => release,
            _ => f64::INFINITY,
        };
        if lam_target > 0.0 {
            self.out.status.speed_scale = lam_goal / lam_target;
        } else {
            self.out.status.speed_scale = 1.0;
        }
        if lam_target > 1e-12 {
            target.scaled(lam_goal / lam_target)
        } else {
            Twist::ZERO
        }
    }
}

#[cfg(test)]
mod tests {
    //! The speed cap of one leg's gate, on hand-made planner states (four legs, leg 0 the one
    //! asked about).
    use super::*;

    const VZ: f64 = 0.5;

    fn speeds() -> GovernorSpeeds {
        GovernorSpeeds {
            t: 10.0,
            h: 0.005,
            tau: 1.0,
            lam_target: 0.3,
            lam_now: 0.3,
            a_norm: 0.5,
            a_brake: 1.0,
        }
    }

    fn gate(start: f64, apex: f64, crossable: Result<(), ObstacleIssue>) -> Gate {
        Gate {
            start,
            end: start + 0.1,
            obstacle: 0,
            z_after: 0.0,
            apex,
            crossable,
        }
    }

    struct State {
        legs: [Leg; 4],
        gates: [Option<Gate>; 4],
        groups: [u64; 4],
        settings: PlannerSettings,
    }

    impl State {
        fn new() -> Self {
            Self {
                legs: [Leg::default(); 4],
                gates: [None; 4],
                groups: [1, 2, 4, 8],
                settings: PlannerSettings::default(),
            }
        }

        fn cap(&self, g: Gate, notice: f64) -> Option<LegCap> {
            let inputs = GateCapInputs {
                legs: &self.legs,
                gates: &self.gates,
                groups: &self.groups,
                settings: &self.settings,
                max_vertical_speed: VZ,
                dtau: 0.01,
                speeds: speeds(),
            };
            gate_speed_cap(&inputs, 0, g, 1.0, notice)
        }
    }

    #[test]
    fn a_refused_gate_stops_the_robot_the_stop_margin_short_of_it() {
        let s = State::new();
        let g = gate(2.0, 0.5, Err(ObstacleIssue::TooTall));
        let cap = s.cap(g, 0.0).unwrap();
        let (c, stop, issue) = cap.refused.unwrap();
        let room = 1.0 - s.settings.stop_margin;
        assert!((stop - room).abs() < 1e-12);
        assert!((c - (2.0 * 0.5 * room).sqrt()).abs() < 1e-12);
        assert_eq!(issue, ObstacleIssue::TooTall);
        assert_eq!((cap.hold, cap.time_cap), (None, f64::INFINITY));
    }

    #[test]
    fn a_free_lift_caps_the_speed_at_the_gate_distance_over_the_lift_time() {
        let s = State::new();
        let cap = s.cap(gate(1.6, 0.1, Ok(())), 0.0).unwrap();
        let t_up = lift_time(0.1, VZ);
        assert!((cap.time_cap - 0.6 / t_up).abs() < 1e-12);
        assert!(cap.hold.is_none() && cap.refused.is_none());
        assert!(!cap.waits_for_pattern && !cap.lift_at_speed);
        assert_eq!(cap.run_up, None);
    }

    #[test]
    fn the_lift_notice_holds_the_robot_short_of_the_gate() {
        let s = State::new();
        let cap = s.cap(gate(1.6, 0.1, Ok(())), 0.4).unwrap();
        let (c, release) = cap.hold.unwrap();
        let room = 0.6 - s.settings.stop_margin;
        assert!((c - (2.0 * 0.5 * room).sqrt()).abs() < 1e-12);
        assert_eq!(
            (release, cap.lift_wait, cap.run_up),
            (0.4, 0.4, Some(false))
        );
    }

    #[test]
    fn a_leg_landing_that_may_not_overlap_paces_the_approach() {
        let mut s = State::new();
        s.settings.allow_pace = false;
        // Leg 1 descends, landing in 0.1 s: with it in the air leg 0 may not lift (3 supports
        // required, two left).
        s.legs[1].swinging = true;
        s.legs[1].swing.descending = true;
        s.legs[1].swing.t_td = 10.1;
        let cap = s.cap(gate(1.6, 0.1, Ok(())), 0.0).unwrap();
        let wait = 0.1 + s.settings.support_gap;
        let t_up = lift_time(0.1, VZ);
        assert!((cap.time_cap - 0.6 / (t_up + wait)).abs() < 1e-9);
        assert!(cap.waits_for_pattern);
        // With two supports enough, they may be in the air together.
        s.settings.min_support_legs = 2;
        let free = s.cap(gate(1.6, 0.1, Ok(())), 0.0).unwrap();
        assert!((free.time_cap - 0.6 / t_up).abs() < 1e-12);
        assert!(!free.waits_for_pattern);
    }

    #[test]
    fn a_lift_waiting_for_a_leg_still_to_cross_paces_only_the_last_stretch() {
        let mut s = State::new();
        s.settings.allow_pace = false;
        // Leg 1 meets its conflict first (2.4..2.9) and may not be in the air with leg 0, whose
        // gate is at 3.0: over the 0.1 between them, leg 1 lands, the support gap passes and
        // leg 0 lifts. That pace holds from before leg 1's lift enters the contact plan (its
        // lift time and the notice at the speed now); before, the robot may go as fast as it
        // can brake to the pace from.
        s.gates[1] = Some(Gate {
            end: 2.9,
            ..gate(2.4, 0.1, Ok(()))
        });
        let cap = s.cap(gate(3.0, 0.1, Ok(())), 0.0).unwrap();
        let t_up = lift_time(0.1, VZ);
        let pace = 0.1 / (t_up + t_up + s.settings.support_gap);
        let lift_ahead = 0.3 * (t_up + s.settings.lift_notice);
        let expected = (pace * pace + 2.0 * 0.5 * (1.4 - lift_ahead)).sqrt();
        assert!((cap.time_cap - expected).abs() < 1e-12, "{}", cap.time_cap);
        assert!(cap.waits_for_pattern);
        // The pace alone is much slower: it used to cap the whole approach.
        assert!(cap.time_cap > 3.0 * pace, "{} vs {pace}", cap.time_cap);
        // Once leg 1's lift is near, the pace binds.
        s.gates[1] = Some(Gate {
            end: 1.5,
            ..gate(1.2, 0.1, Ok(()))
        });
        let near = s.cap(gate(1.6, 0.1, Ok(())), 0.0).unwrap();
        assert!((near.time_cap - pace).abs() < 1e-12, "{}", near.time_cap);
    }

    #[test]
    fn a_lift_that_leaves_a_line_support_waits_for_the_speed_and_runs_up() {
        let mut s = State::new();
        // Legs 0 and 1 lift together (a line support is left); leg 2 landed 0.1 s ago.
        s.groups[0] = 0b0011;
        s.groups[1] = 0b0011;
        s.legs[2].swing.t_td = 9.9;
        let g = gate(1.8, 0.1, Ok(()));
        let cap = s.cap(g, 0.0).unwrap();
        assert!(cap.lift_at_speed);
        let hold = s.settings.line_support_gap - 0.1;
        assert!((cap.lift_wait - hold).abs() < 1e-12);
        assert_eq!(cap.run_up, Some(true));
        // The run-up stops the robot further back than the plain hold does, and it starts
        // before the hold is over.
        let (c, release) = cap.hold.unwrap();
        let plain = (2.0 * 0.5 * (0.8 - s.settings.stop_margin)).sqrt();
        assert!(c < plain - 0.05, "{c} vs {plain}");
        assert!(release > 0.0 && release < hold, "{release}");
        // A hold that waits for the notice rather than for landings comes without a run-up.
        s.legs[2].swing.t_td = 0.0;
        let notice = s.cap(g, hold).unwrap();
        assert_eq!(notice.run_up, Some(false));
        assert_eq!(notice.hold.unwrap().0, plain);
    }

    #[test]
    fn a_swing_already_over_its_conflict_asks_nothing() {
        let mut s = State::new();
        s.legs[0].swinging = true;
        s.legs[0].roll.cleared = true;
        assert_eq!(s.cap(gate(1.6, 0.1, Ok(())), 0.0), None);
    }

    #[test]
    fn the_least_cap_binds_and_a_hold_is_kept_only_while_it_binds() {
        let mut cap = SpeedCap::NONE;
        cap.offer(0.5);
        cap.offer_hold(0.6, 1.0);
        assert_eq!((cap.cap, cap.hold), (0.5, None));
        cap.offer_hold(0.2, 1.5);
        cap.offer(0.3);
        assert_eq!(
            (cap.cap, cap.from_gate, cap.hold),
            (0.2, true, Some((0.2, 1.5)))
        );
    }
}
