//! Hybrid obstacle crossing (paper Eqs. 7-8, Figs. 3-4): gates, lifts, swings and landings.

use super::super::geometry::{lift_time, ramp_distance, Move};
use super::super::lookahead::StretchKind;
use super::super::model::PlannerModel;
use super::super::output::{CrossingPattern, ObstacleIssue};
use super::*;
use nalgebra::Vector2;
/// A swing already in the air raises its apex only for a conflict at least this much higher (m):
/// obstacle heights re-reported by perception jitter by fractions of a millimetre, which must not
/// queue a new move each time.
pub(super) const APEX_RAISE_MIN: f64 = 2e-3;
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
    /// ahead (τ) and the robot at `lam_a`: zero once the notice is over, or if the robot can no
    /// longer stop before the gate at the braking limit (it then lifts by Eq. 7 regardless, the
    /// lesser evil than a wheel against the obstacle's side). A robot at rest before its gate
    /// (stopped there in a mode that does not cross, say) always waits out the notice.
    pub(super) fn notice_left(&self, i: usize, t: f64, d: f64, lam_a: f64) -> f64 {
        let Some((_, seen)) = self.gate_seen[i] else {
            return 0.0;
        };
        let left = self.settings.lift_notice - (t - seen);
        if left <= 0.0 {
            return 0.0;
        }
        let a_brake = self.accel_lambda(&self.dir, self.model.max_braking_deceleration);
        if lam_a * lam_a / (2.0 * a_brake) <= d {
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

    /// Whether legs `i` and `j` may be in the air together when their swings overlap only
    /// because of speed.
    pub(super) fn may_overlap(&self, i: usize, j: usize) -> bool {
        let n = self.legs.len();
        let together = (self.groups[i] | self.groups[j]).count_ones() as usize;
        let required = if self.settings.allow_pace {
            self.settings.min_support_legs_forced
        } else {
            self.settings.min_support_legs
        };
        n.saturating_sub(together) >= required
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

    #[allow(clippy::too_many_arguments)]
    pub(super) fn update_leg_vertical(
        &mut self,
        i: usize,
        t: f64,
        tau: f64,
        lam_now: f64,
        lam_goal: f64,
        a_norm: f64,
        crossing: bool,
        h: f64,
    ) {
        let vz = self.model.max_vertical_speed;
        let clearance = self.settings.clearance;
        if !self.look.valid {
            // No terrain in view: a swing lands where it is (an obstacle that vanished).
            let leg = &mut self.legs[i];
            if leg.swinging && !leg.swing.descending && t >= leg.swing.moves_end() {
                let (z, _) = leg.swing_z(t);
                let land = leg.land_z;
                leg.swing.push_move(
                    t,
                    Move {
                        t0: t,
                        duration: lift_time(z - land, vz).max(1e-3),
                        dz: land - z,
                    },
                );
                leg.swing.descending = true;
                leg.swing.t_td = leg.swing.moves_end();
            }
            if leg.swinging && leg.swing.descending && t >= leg.swing.t_td {
                leg.swinging = false;
                leg.support_z = leg.land_z;
                leg.swing.n_moves = 0;
                leg.swing.z_folded = 0.0;
            }
            return;
        }
        let gate = self.gate[i];
        let foot_rate = self.look.legs[i].foot_rate.max(1e-9);
        let margin_tau = self.settings.stop_margin / foot_rate;
        let path_idx = self.look.legs[i].index_at(tau);
        let st = self.look.legs[i].stretches[path_idx];
        let slack = self.lift_slack(i);
        let braking_for_gate = self.braking_for_gate;
        let a_brake = self.accel_lambda(&self.dir, self.model.max_braking_deceleration);
        let may_lift = self.may_lift(i)
            && self.lift_wait[i] <= 1e-9
            && (!self.lift_at_speed[i] || lam_now >= LINE_LIFT_SPEED_FRACTION * lam_goal);
        let leg = &mut self.legs[i];
        if leg.swinging {
            if leg.swing.descending {
                if t >= leg.swing.t_td {
                    leg.swinging = false;
                    leg.support_z = leg.land_z;
                    leg.swing.n_moves = 0;
                    leg.swing.z_folded = 0.0;
                }
                return;
            }
            if st.is_conflict() {
                leg.roll.cleared = true;
                leg.roll.task.1 = self.look.sigma0 + st.end;
            }
            // Stopping before the obstacle this swing lifted for: land where it is, on the level
            // stretch under the foot (mode changes land swinging legs first).
            if self.stopping && !leg.roll.cleared && t >= leg.swing.moves_end() {
                if let StretchKind::Level { z, .. } = st.kind {
                    let stop_tau = lam_now * lam_now / (2.0 * a_norm.max(1e-9));
                    let ahead = gate.map_or(f64::INFINITY, |g| g.start - tau);
                    if ahead > stop_tau + margin_tau {
                        let top = leg.swing.planned_top();
                        let t_down = lift_time(top - z, vz).max(1e-3);
                        leg.swing.push_move(
                            t,
                            Move {
                                t0: t,
                                duration: t_down,
                                dz: z - top,
                            },
                        );
                        leg.swing.descending = true;
                        leg.swing.t_td = t + t_down;
                        leg.land_z = z;
                        return;
                    }
                }
            }
            // Raise the apex if the conflict ahead (or under) needs it.
            if let StretchKind::Conflict { top, .. } = st.kind {
                let need = top + clearance;
                if need > leg.swing.planned_top() + APEX_RAISE_MIN {
                    let start = leg.swing.moves_end().max(t);
                    let dz = need - leg.swing.planned_top();
                    leg.swing.push_move(
                        t,
                        Move {
                            t0: start,
                            duration: lift_time(dz, vz),
                            dz,
                        },
                    );
                    leg.swing.apex = need;
                }
            } else if let Some(g) = gate {
                if !leg.roll.cleared && g.apex > leg.swing.planned_top() + APEX_RAISE_MIN {
                    let start = leg.swing.moves_end().max(t);
                    let dz = g.apex - leg.swing.planned_top();
                    leg.swing.push_move(
                        t,
                        Move {
                            t0: start,
                            duration: lift_time(dz, vz),
                            dz,
                        },
                    );
                    leg.swing.apex = g.apex;
                }
            }
            // Land once over a level stretch long enough for the descent.
            if let StretchKind::Level { z, .. } = st.kind {
                let nothing_ahead =
                    gate.is_none_or(|g| g.start - tau > lam_now * 2.0 + 4.0 * margin_tau);
                if (leg.roll.cleared || nothing_ahead) && t >= leg.swing.moves_end() {
                    let top = leg.swing.planned_top();
                    let t_down = lift_time(top - z, vz).max(1e-3);
                    let travel = ramp_distance(lam_now, lam_goal, a_norm, t_down + h);
                    if st.end - tau >= travel + margin_tau {
                        leg.swing.push_move(
                            t,
                            Move {
                                t0: t,
                                duration: t_down,
                                dz: z - top,
                            },
                        );
                        leg.swing.descending = true;
                        leg.swing.t_td = t + t_down;
                        leg.land_z = z;
                    }
                }
            }
            return;
        }
        // Supporting leg: keep its surface in step with the terrain's level under it.
        if let StretchKind::Level { z, .. } = st.kind {
            if (z - leg.support_z).abs() < 0.01 {
                leg.support_z = z;
            }
        }
        let Some(g) = gate else { return };
        if g.crossable.is_err() || !crossing || !may_lift {
            return;
        }
        let t_up = lift_time(g.apex - leg.support_z, vz);
        let d = g.start - tau;
        // Never lift while braking hard for a gate if the robot can still stop before this
        // obstacle on all its wheels: it slows (or stops) first, and lifts at the speed it
        // then has (from rest at the latest). Only a robot that cannot stop in time lifts while
        // braking, the lesser evil than driving the wheel into the obstacle's side.
        if braking_for_gate {
            let stopping = lam_now * lam_now / (2.0 * a_brake);
            if stopping + margin_tau < d {
                return;
            }
        }
        // Eq. 7: lift when the distance to the obstacle is what the foot covers while lifting
        // (a lift that leaves a line support with the slack of `LINE_LIFT_SLACK_STEPS`).
        if ramp_distance(lam_now, lam_goal, a_norm, t_up + 2.0 * h) + slack >= d {
            self.run_up[i] = false;
            leg.swinging = true;
            leg.swing.descending = false;
            leg.roll.cleared = false;
            leg.swing.t_lo = t;
            leg.swing.z_lo = leg.support_z;
            leg.swing.n_moves = 0;
            leg.swing.z_folded = 0.0;
            leg.swing.push_move(
                t,
                Move {
                    t0: t,
                    duration: t_up.max(1e-3),
                    dz: g.apex - leg.support_z,
                },
            );
            leg.swing.apex = g.apex;
            leg.land_z = g.z_after;
            leg.roll.task = (self.look.sigma0 + g.start, self.look.sigma0 + g.end);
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
