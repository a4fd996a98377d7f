//! Hybrid obstacle crossing (paper Eqs. 7-8, Figs. 3-4): gates, lifts, swings and landings.

use super::super::geometry::{lift_time, ramp_distance, Move};
use super::super::lookahead::{Stretch, StretchKind};
use super::super::model::PlannerModel;
use super::super::output::{CrossingPattern, ObstacleIssue};
use super::*;
use nalgebra::Vector2;
/// A swing already in the air raises its apex only for a conflict at least this much higher (m):
/// obstacle heights re-reported by perception jitter by fractions of a millimetre, which must not
/// queue a new move each time.
pub(super) const APEX_RAISE_MIN: f64 = 2e-3;

/// A supporting leg whose surface differs from the terrain's level under it by less than this
/// (m) takes that level (perceived heights jitter); a larger step is an obstacle, not a level.
const SUPPORT_LEVEL_SNAP: f64 = 0.01;

/// A swing with no conflict it lifted for lands once the next gate is farther than this many
/// seconds of travel at the current speed ...
const LANDING_CLEAR_TIME: f64 = 2.0;
/// ... plus this many stop margins: far enough that it need not stay up for that gate.
const LANDING_CLEAR_MARGINS: f64 = 4.0;
/// Fraction of the governor's allowed speed a robot must have reached before lifting the legs
/// that leave it on a line support (two legs): with the ZMP on the line it cannot accelerate the
/// CoM along with the line.
pub(super) const LINE_LIFT_SPEED_FRACTION: f64 = 0.95;

/// Look-ahead steps by which a lift that leaves a line support comes before the distance of
/// paper Eq. 7: the obstacle's distance is known to one step, and a lift met one step late would
/// slow the robot on the line (the foot must reach its apex before the obstacle).
pub(super) const LINE_LIFT_SLACK_STEPS: f64 = 2.0;

/// A leg's next conflict as seen by the governor.
#[derive(Copy, Clone, Debug)]
pub(super) struct Gate {
    /// τ where the conflict starts and ends.
    pub(super) start: f64,
    pub(super) end: f64,
    pub(super) obstacle: usize,
    /// Surface after the conflict.
    pub(super) z_after: f64,
    /// Apex height needed.
    pub(super) apex: f64,
    pub(super) crossable: Result<(), ObstacleIssue>,
}

impl HybridPlanner {
    /// Whether a swing in the air must finish before the robot stops: its foot is over its
    /// obstacle or past it, or the robot cannot stop (at the braking limit, with the stop margin)
    /// before the foot meets it. Other swings land where they are when the robot stops.
    pub(super) fn swing_committed(&self) -> bool {
        if !self.look.valid {
            return false;
        }
        let tau = self.sigma - self.look.sigma0;
        let lam = self.xi.speed(self.rho);
        let brake = self.accel_lambda(&self.dir, self.model.max_braking_deceleration);
        let stopping = lam * lam / (2.0 * brake);
        self.legs.iter().enumerate().any(|(i, leg)| {
            if !leg.swinging || leg.swing.descending {
                return false;
            }
            if leg.roll.cleared {
                return true;
            }
            let path = &self.look.legs[i];
            let margin = self.settings.stop_margin / path.foot_rate.max(1e-9);
            match path.next_conflict(tau) {
                Some((_, st)) => st.start - tau <= stopping + margin,
                None => false,
            }
        })
    }

    /// The rest of leg `i`'s [`PlannerSettings::lift_notice`] at time `t` (s), with its gate `d`
    /// ahead (τ) and the robot at `lam_now`: zero once the notice is over, or if the robot can no
    /// longer stop before the gate at the braking limit `a_brake` (it then lifts by Eq. 7 regardless, the
    /// lesser evil than a wheel against the obstacle's side). A robot at rest before its gate
    /// (stopped there in a mode that does not cross, say) always waits out the notice.
    pub(super) fn notice_left(&self, i: usize, t: f64, d: f64, lam_now: f64, a_brake: f64) -> f64 {
        let Some((_, seen)) = self.gate_seen[i] else {
            return 0.0;
        };
        let left = self.settings.lift_notice - (t - seen);
        if left <= 0.0 {
            return 0.0;
        }
        if lam_now * lam_now / (2.0 * a_brake) <= d {
            left
        } else {
            0.0
        }
    }

    pub(super) fn gate_of(&self, i: usize, tau: f64, crossing: bool) -> Option<Gate> {
        let path = &self.look.legs[i];
        let leg = &self.legs[i];
        let (k, st) = path.next_conflict(tau)?;
        let StretchKind::Conflict { top, obstacle } = st.kind else {
            return None;
        };
        let z_after = match path.stretches.get(k + 1).filter(|_| k + 1 < path.len) {
            Some(s) => match s.kind {
                StretchKind::Level { z, .. } => z,
                StretchKind::Conflict { top, .. } => top,
            },
            None => leg.support_z,
        };
        let from = if leg.swinging {
            leg.swing.z_lo
        } else {
            leg.support_z
        };
        let apex = top.max(from).max(z_after) + self.settings.clearance;
        let crossable = if !crossing && !leg.swinging {
            Err(ObstacleIssue::ModeDoesNotCross)
        } else if apex - from.min(z_after) > self.model.max_lift_height + 1e-9 {
            Err(ObstacleIssue::TooTall)
        } else {
            Ok(())
        };
        Some(Gate {
            start: st.start,
            end: st.end,
            obstacle,
            z_after,
            apex,
            crossable,
        })
    }

    /// Whether leg `i` may lift now given the legs in the air.
    pub(super) fn may_lift(&self, i: usize) -> bool {
        let n = self.legs.len();
        let mut swinging = 0u64;
        for (j, l) in self.legs.iter().enumerate() {
            if l.swinging {
                swinging |= 1 << j;
            }
        }
        let after = n - swinging.count_ones() as usize - 1;
        let forced = swinging & !self.groups[i] == 0 || self.settings.allow_pace;
        let required = if forced {
            self.settings.min_support_legs_forced
        } else {
            self.settings.min_support_legs
        };
        after >= required
    }

    /// Leg `i`'s vertical motion in a rolling step: a swing lifts (paper Eq. 7), clears its
    /// obstacle, lands (Eq. 8) or, when the robot stops before the obstacle, lands where it is.
    pub(super) fn update_leg_vertical(
        &mut self,
        i: usize,
        t: f64,
        tau: f64,
        speeds: &StepSpeeds,
        crossing: bool,
    ) {
        let vz = self.model.max_vertical_speed;
        if !self.look.valid {
            // No terrain in view: a swing lands where it is (an obstacle that vanished).
            self.legs[i].land_without_view(t, vz);
            return;
        }
        let path = &self.look.legs[i];
        let foot_rate = path.foot_rate.max(1e-9);
        let view = SwingView {
            t,
            tau,
            stretch: path.stretches[path.index_at(tau)],
            gate: self.gate[i],
            margin_tau: self.settings.stop_margin / foot_rate,
            vz,
            clearance: self.settings.clearance,
            sigma0: self.look.sigma0,
        };
        if self.legs[i].swinging {
            let stopping = self.stopping;
            self.legs[i].advance_crossing_swing(&view, speeds, stopping);
        } else {
            self.lift_if_due(i, &view, speeds, crossing);
        }
    }

    /// A supporting leg: keeps its surface in step with the terrain's level under it, and lifts
    /// for its gate by paper Eq. 7 when it may.
    fn lift_if_due(&mut self, i: usize, view: &SwingView, speeds: &StepSpeeds, crossing: bool) {
        let slack = self.lift_slack(i);
        let braking_for_gate = self.braking_for_gate;
        let a_brake = speeds.a_brake;
        let lam_now = speeds.lam_now;
        let may_lift = self.may_lift(i)
            && self.lift_wait[i] <= 1e-9
            && (!self.lift_at_speed[i] || lam_now >= LINE_LIFT_SPEED_FRACTION * speeds.lam_goal);
        let leg = &mut self.legs[i];
        if let StretchKind::Level { z, .. } = view.stretch.kind {
            if (z - leg.support_z).abs() < SUPPORT_LEVEL_SNAP {
                leg.support_z = z;
            }
        }
        let Some(g) = view.gate else { return };
        if g.crossable.is_err() || !crossing || !may_lift {
            return;
        }
        let t_up = lift_time(g.apex - leg.support_z, view.vz);
        let d = g.start - view.tau;
        // Never lift while braking hard for a gate if the robot can still stop before this
        // obstacle on all its wheels: it slows (or stops) first, and lifts at the speed it
        // then has (from rest at the latest). Only a robot that cannot stop in time lifts while
        // braking, the lesser evil than driving the wheel into the obstacle's side.
        if braking_for_gate {
            let stopping = lam_now * lam_now / (2.0 * a_brake);
            if stopping + view.margin_tau < d {
                return;
            }
        }
        // Eq. 7: lift when the distance to the obstacle is what the foot covers while lifting
        // (a lift that leaves a line support with the slack of `LINE_LIFT_SLACK_STEPS`).
        let t = view.t;
        if ramp_distance(
            lam_now,
            speeds.lam_goal,
            speeds.a_norm,
            t_up + 2.0 * speeds.h,
        ) + slack
            >= d
        {
            self.run_up[i] = false;
            leg.lift_for(t, &g, t_up, view.sigma0);
            leg.roll.on_line = self.lift_at_speed[i];
        }
    }

    /// How far (path parameter τ) before the distance of paper Eq. 7 leg `i` lifts: the slack of
    /// [`LINE_LIFT_SLACK_STEPS`] after a run-up, none otherwise.
    pub(super) fn lift_slack(&self, i: usize) -> f64 {
        if self.run_up[i] {
            LINE_LIFT_SLACK_STEPS * self.look.dtau
        } else {
            0.0
        }
    }
}

/// The speeds of a rolling step, as the legs' vertical motion needs them.
#[derive(Copy, Clone, Debug)]
pub(super) struct StepSpeeds {
    /// Generalised speed λ after this step's update.
    pub(super) lam_now: f64,
    /// The governor's allowed speed.
    pub(super) lam_goal: f64,
    /// Generalised acceleration at the linear acceleration limit.
    pub(super) a_norm: f64,
    /// Generalised deceleration at the braking limit.
    pub(super) a_brake: f64,
    /// Step length (s).
    pub(super) h: f64,
}

/// What a leg's crossing swing sees of its path this step.
#[derive(Copy, Clone, Debug)]
pub(super) struct SwingView {
    /// Time (s).
    t: f64,
    /// Path parameter τ of the virtual centre.
    tau: f64,
    /// The stretch of the leg's path under the foot.
    stretch: Stretch,
    /// The leg's next conflict.
    gate: Option<Gate>,
    /// The stop margin, in τ.
    margin_tau: f64,
    /// Vertical speed limit (m/s).
    vz: f64,
    /// Clearance over obstacles (m).
    clearance: f64,
    /// Odometer at the look-ahead's origin (σ0).
    sigma0: f64,
}

impl Leg {
    /// With no terrain in view: a swing descends from where it is onto its landing surface,
    /// and lands.
    fn land_without_view(&mut self, t: f64, vz: f64) {
        if self.swinging && !self.swing.descending && t >= self.swing.moves_end() {
            let (z, _) = self.swing_z(t);
            let land = self.land_z;
            self.swing.push_move(
                t,
                Move {
                    t0: t,
                    duration: lift_time(z - land, vz).max(1e-3),
                    dz: land - z,
                },
            );
            self.swing.descending = true;
            self.swing.t_td = self.swing.moves_end();
        }
        if self.swinging && self.swing.descending && t >= self.swing.t_td {
            self.touch_down();
        }
    }

    /// Lifts for gate `g` at `t` (paper Eq. 7): up to the gate's apex in `t_up`, to land on
    /// the surface after it.
    fn lift_for(&mut self, t: f64, g: &Gate, t_up: f64, sigma0: f64) {
        self.swinging = true;
        self.swing.descending = false;
        self.roll.cleared = false;
        self.swing.restart(t, self.support_z);
        self.swing.push_move(
            t,
            Move {
                t0: t,
                duration: t_up.max(1e-3),
                dz: g.apex - self.support_z,
            },
        );
        self.swing.apex = g.apex;
        self.land_z = g.z_after;
        self.roll.task = (sigma0 + g.start, sigma0 + g.end);
    }

    /// Time to descend from the swing's planned top to `z` (s).
    fn descent_time(&self, z: f64, vz: f64) -> f64 {
        lift_time(self.swing.planned_top() - z, vz).max(1e-3)
    }

    /// Starts the descent onto `z` at `t`, lasting `t_down` (paper Eq. 8).
    fn descend_onto(&mut self, t: f64, z: f64, t_down: f64) {
        let top = self.swing.planned_top();
        self.swing.push_move(
            t,
            Move {
                t0: t,
                duration: t_down,
                dz: z - top,
            },
        );
        self.swing.descending = true;
        self.swing.t_td = t + t_down;
        self.land_z = z;
    }

    /// Queues a raise of the apex to `need`, after the moves queued.
    fn raise_apex(&mut self, t: f64, need: f64, vz: f64) {
        let start = self.swing.moves_end().max(t);
        let dz = need - self.swing.planned_top();
        self.swing.push_move(
            t,
            Move {
                t0: start,
                duration: lift_time(dz, vz),
                dz,
            },
        );
        self.swing.apex = need;
    }

    /// A crossing swing's step: lands when descended; clears its conflict; lands where it is
    /// when the robot stops before the obstacle (`stopping`); raises its apex for the conflict
    /// ahead or under it; descends once over a level stretch long enough (paper Eq. 8).
    fn advance_crossing_swing(&mut self, v: &SwingView, speeds: &StepSpeeds, stopping: bool) {
        let (t, tau, st) = (v.t, v.tau, v.stretch);
        if self.swing.descending {
            if t >= self.swing.t_td {
                self.touch_down();
            }
            return;
        }
        if st.is_conflict() {
            self.roll.cleared = true;
            self.roll.task.1 = v.sigma0 + st.end;
        }
        let lam_now = speeds.lam_now;
        // Stopping before the obstacle this swing lifted for: land where it is, on the level
        // stretch under the foot (mode changes land swinging legs first).
        if stopping && !self.roll.cleared && t >= self.swing.moves_end() {
            if let StretchKind::Level { z, .. } = st.kind {
                let stop_tau = lam_now * lam_now / (2.0 * speeds.a_norm.max(1e-9));
                let ahead = v.gate.map_or(f64::INFINITY, |g| g.start - tau);
                if ahead > stop_tau + v.margin_tau {
                    let t_down = self.descent_time(z, v.vz);
                    self.descend_onto(t, z, t_down);
                    return;
                }
            }
        }
        // Raise the apex if the conflict ahead (or under) needs it.
        if let StretchKind::Conflict { top, .. } = st.kind {
            let need = top + v.clearance;
            if need > self.swing.planned_top() + APEX_RAISE_MIN {
                self.raise_apex(t, need, v.vz);
            }
        } else if let Some(g) = v.gate {
            if !self.roll.cleared && g.apex > self.swing.planned_top() + APEX_RAISE_MIN {
                self.raise_apex(t, g.apex, v.vz);
            }
        }
        // Land once over a level stretch long enough for the descent.
        if let StretchKind::Level { z, .. } = st.kind {
            let nothing_ahead = v.gate.is_none_or(|g| {
                g.start - tau > lam_now * LANDING_CLEAR_TIME + LANDING_CLEAR_MARGINS * v.margin_tau
            });
            if (self.roll.cleared || nothing_ahead) && t >= self.swing.moves_end() {
                let t_down = self.descent_time(z, v.vz);
                let travel =
                    ramp_distance(lam_now, speeds.lam_goal, speeds.a_norm, t_down + speeds.h);
                if st.end - tau >= travel + v.margin_tau {
                    self.descend_onto(t, z, t_down);
                }
            }
        }
    }
}

/// Whether the legs outside `lifting` (a bit mask) keep feet on both sides of the heading's
/// centre line (nominal feet, heading frame): a support left on one side only (both left legs up,
/// say) is a line along that side, which the CoM cannot reach sideways.
pub(super) fn supports_straddle(nominal_feet: &[Vector2<f64>], lifting: u64) -> bool {
    let (mut left, mut right) = (false, false);
    for (j, f) in nominal_feet.iter().enumerate() {
        if lifting & (1 << j) == 0 {
            left |= f.y > 1e-6;
            right |= f.y < -1e-6;
        }
    }
    left && right
}

/// Crossing pattern of a set of swinging legs (bit mask), from the legs' nominal places: same
/// side (sign of y) is pace-like, same end (sign of x) bounding-like (paper Fig. 3).
pub(super) fn classify(model: &PlannerModel, swinging: u64) -> CrossingPattern {
    let n = model.n_legs();
    let count = swinging.count_ones() as usize;
    match count {
        0 => CrossingPattern::None,
        1 => CrossingPattern::Single,
        c if c == n => CrossingPattern::Jump,
        _ => {
            let legs = (0..n).filter(|i| swinging & (1 << i) != 0);
            let (mut ys, mut xs) = (0i32, 0i32);
            let mut total = 0;
            for i in legs {
                let l = model.nominal_feet[i];
                ys += l.y.signum() as i32;
                xs += l.x.signum() as i32;
                total += 1;
            }
            if ys.abs() == total {
                CrossingPattern::Pace
            } else if xs.abs() == total {
                CrossingPattern::Bound
            } else {
                CrossingPattern::Mixed
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lifting both legs of one side leaves a line along the other side, which the CoM cannot
    /// reach: such a group is not crossable. Pairs across (front, hind) and single legs are.
    #[test]
    fn a_support_on_one_side_only_is_refused() {
        let feet =
            &[(0.3, 0.2), (0.3, -0.2), (-0.3, 0.2), (-0.3, -0.2)].map(|(x, y)| Vector2::new(x, y));
        let left: u64 = (0..4)
            .filter(|&j| feet[j].y > 0.0)
            .fold(0, |m, j| m | 1 << j);
        let front: u64 = (0..4)
            .filter(|&j| feet[j].x > 0.0)
            .fold(0, |m, j| m | 1 << j);
        assert_eq!(left.count_ones(), 2);
        assert!(!supports_straddle(feet, left), "both left legs up");
        assert!(
            !supports_straddle(feet, 0b1111 & !left),
            "both right legs up"
        );
        assert!(supports_straddle(feet, front), "the front pair up");
        assert!(supports_straddle(feet, 0b1111 & !front), "the hind pair up");
        for j in 0..4 {
            assert!(supports_straddle(feet, 1 << j), "leg {j} up");
        }
    }
}
