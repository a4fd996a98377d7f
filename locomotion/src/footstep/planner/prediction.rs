//! The MPC's contact plan: the plan predicted over the horizon.

use super::super::command::MotionMode;
use super::super::error::PlannerError;
use super::super::geometry::{lift_time, ramp_distance, ramp_speed, ramp_time, smooth_step};
use super::super::lookahead::{Stretch, StretchKind};
use super::*;
use hylo_dynamics::ContactPlan;
use nalgebra::{Vector2, Vector3};
impl HybridPlanner {
    /// Fills `plan` with every leg's contact point and status at each of its knots (knot k at
    /// t + k·dt of the last tick), predicted from the committed schedule assuming the current
    /// command is held: the virtual centre moves along its current direction with its speed
    /// ramping to the allowed speed; swings that have started keep their lift-off and land as
    /// planned; swings not yet started lift where Eq. 7 says; the periodic gaits follow their
    /// clocks. A pure function of the planner's state (no side effects).
    ///
    /// # Errors
    /// [`PlannerError::Dimension`] if the plan is not sized for this model's legs.
    ///
    /// # Allocation
    /// None.
    pub fn fill_contact_plan(&self, plan: &mut ContactPlan) -> Result<(), PlannerError> {
        let n = self.legs.len();
        if plan.n_legs() != n {
            return Err(PlannerError::Dimension {
                name: "ContactPlan legs",
                len: plan.n_legs(),
                expected: n,
            });
        }
        let dt = plan.dt();
        let lam0 = self.xi.speed(self.rho);
        let dir = self.dir;
        let a_norm = self.accel_lambda(&dir, self.model.max_linear_acceleration);
        let lam1 = self.lambda_goal;
        let vz = self.model.max_vertical_speed;
        let gait = matches!(self.active, MotionMode::Walk | MotionMode::Moonwalk);
        let ramp = SpeedRamp {
            lam0,
            lam1,
            a: a_norm,
            vz,
        };
        for k in 0..plan.n_knots() {
            let tk = k as f64 * dt;
            let t_abs = self.time + tk;
            let d = self.predicted_distance(lam0, lam1, a_norm, tk);
            let pose = self.pose.moved(&dir, d);
            for i in 0..n {
                let leg = &self.legs[i];
                if k == 0 {
                    plan.set(0, i, leg.pos, !leg.swinging);
                    continue;
                }
                let (p, c) = if gait {
                    self.predict_gait_leg(i, t_abs)
                } else {
                    let xy = pose.transform(&leg.roll.l);
                    let (z, c) = self.predict_rolling_z(i, tk, t_abs, &ramp);
                    (Vector3::new(xy.x, xy.y, z), c)
                };
                plan.set(k, i, p, c);
            }
        }
        Ok(())
    }

    /// Path distance the robot is predicted to cover in `tk`: the speed ramps from `lam0` to the
    /// governor's `lam1`, and, when a lift's hold holds it short of a gate, on to the commanded
    /// speed once the hold is over.
    pub(super) fn predicted_distance(&self, lam0: f64, lam1: f64, a: f64, tk: f64) -> f64 {
        let release = self.hold_release;
        if self.stop_distance.is_finite() {
            return ramp_distance(lam0, lam1, a, tk).min(braking_distance(
                lam0,
                a,
                self.stop_distance,
                tk,
            ));
        }
        if tk <= release {
            return ramp_distance(lam0, lam1, a, tk);
        }
        let v = ramp_speed(lam0, lam1, a, release);
        ramp_distance(lam0, lam1, a, release)
            + ramp_distance(v, self.lambda_target.max(lam1), a, tk - release)
    }

    /// Leg `i`'s height and contact at `tk` after the last tick (`t_abs` absolute) in a rolling
    /// mode, the speed ramping as `r` says: a swing in progress keeps its plan; a supporting
    /// leg in the hybrid crossing lifts for the conflicts ahead, in turn (Eqs. 7-8).
    fn predict_rolling_z(&self, i: usize, tk: f64, t_abs: f64, r: &SpeedRamp) -> (f64, bool) {
        let leg = &self.legs[i];
        if leg.swinging {
            return self.predict_swing_z(leg, tk, t_abs, r);
        }
        if !self.look.valid || self.active != MotionMode::HybridCrossing {
            return (leg.support_z, true);
        }
        self.predict_support_z(i, tk, r)
    }

    /// A swing in progress: its queued moves, then (holding at its apex) the descent once past
    /// its conflict.
    fn predict_swing_z(&self, leg: &Leg, tk: f64, t_abs: f64, r: &SpeedRamp) -> (f64, bool) {
        if leg.swing.descending || t_abs <= leg.swing.moves_end() {
            let (z, _) = leg.swing_z(t_abs);
            if leg.swing.descending && t_abs >= leg.swing.t_td {
                return (leg.land_z, true);
            }
            return (z, false);
        }
        // Holding: descent once past the conflict.
        let tau = self.sigma - self.look.sigma0;
        let end = leg.roll.task.1 - self.look.sigma0;
        let t_desc = ramp_time(r.lam0, r.lam1, r.a, (end - tau).max(0.0))
            .max(leg.swing.moves_end() - self.time);
        let top = leg.swing.planned_top();
        let t_down = lift_time(top - leg.land_z, r.vz);
        if tk < t_desc {
            return (top, false);
        }
        if tk < t_desc + t_down {
            let (sk, _, _) = smooth_step((tk - t_desc) / t_down);
            return (top + (leg.land_z - top) * sk, false);
        }
        (leg.land_z, true)
    }

    /// A supporting leg in the hybrid crossing: the next conflicts ahead, in turn, each lifted
    /// for where Eq. 7 says (or when its hold is over), crossed and landed after; a conflict the
    /// planner does not cross keeps the leg down.
    fn predict_support_z(&self, i: usize, tk: f64, r: &SpeedRamp) -> (f64, bool) {
        let tau = self.sigma - self.look.sigma0;
        let path = &self.look.legs[i];
        let mut z = self.legs[i].support_z;
        // A lift held at its gate (the support gap) starts when the hold is over, from rest at
        // the gate, and the robot then goes on at the commanded speed.
        let wait = self.lift_wait[i];
        let mut held = false;
        let mut first = true;
        for st in path.as_slice() {
            if !st.is_conflict() || st.end <= tau {
                continue;
            }
            let StretchKind::Conflict { top, .. } = st.kind else {
                continue;
            };
            let apex = top.max(z) + self.settings.clearance;
            // A conflict the planner does not cross (its gate refused, or too tall from here):
            // the leg stays down, the robot stops before it.
            let refused = if first {
                self.gate[i].is_some_and(|g| g.crossable.is_err())
            } else {
                apex - z > self.model.max_lift_height + 1e-9
            };
            if refused {
                return (z, true);
            }
            let t_up = lift_time(apex - z, r.vz);
            // (a lift after a run-up comes that much before Eq. 7's distance)
            let slack = if first { self.lift_slack(i) } else { 0.0 };
            let t_in = ramp_time(r.lam0, r.lam1, r.a, (st.start - tau - slack).max(0.0));
            // (stopped at the gate by the hold itself, it would never get there otherwise; a
            // run-up is timed to meet the lift point as the hold ends)
            if first && wait > 1e-9 && (self.run_up[i] || !t_in.is_finite() || t_in - t_up < wait) {
                held = true;
            }
            first = false;
            let t_lo = if held { wait } else { (t_in - t_up).max(0.0) };
            if tk < t_lo {
                return (z, true);
            }
            let t_out = if held {
                wait + ramp_time(0.0, self.lambda_target, r.a, (st.end - tau).max(0.0))
            } else {
                ramp_time(r.lam0, r.lam1, r.a, (st.end - tau).max(0.0))
            };
            let z_after = level_after(path.as_slice(), st.end, z);
            let times = LiftTimes {
                t_lo,
                t_up,
                t_out,
                t_down: lift_time(apex - z_after, r.vz),
            };
            if let Some(p) = times.profile(tk, z, apex, z_after) {
                return p;
            }
            z = z_after;
        }
        (z, true)
    }

    /// Leg `i`'s contact point and status at `t_abs` in a periodic gait: the swing in progress,
    /// then where the foot rests (or rolls back, moonwalk) until its next lift, then the next
    /// swing (one per leg within any horizon shorter than a period).
    pub(super) fn predict_gait_leg(&self, i: usize, t_abs: f64) -> (Vector3<f64>, bool) {
        let s = &self.settings;
        let leg = &self.legs[i];
        let moon = self.active == MotionMode::Moonwalk;
        let swing_xy = |from: Vector2<f64>, to: Vector2<f64>, t0: f64, fraction: f64| {
            let (sk, _, _) =
                smooth_step(((t_abs - t0) / (s.swing_time * fraction)).clamp(0.0, 1.0));
            from + (to - from) * sk
        };
        let xy_fraction = s.swing_xy_fraction;
        // The current swing.
        if leg.swinging && t_abs < leg.swing.t_td {
            let xy = swing_xy(leg.step.xy_lo, leg.step.xy_to, leg.swing.t_lo, xy_fraction);
            return (Vector3::new(xy.x, xy.y, leg.swing_z(t_abs).0), false);
        }
        // Where the foot rests (or rolls back) before its next lift.
        let (mut rest, rb) = if leg.swinging {
            (
                leg.step.xy_to,
                moon.then_some((leg.swing.t_td, leg.step.xy_to, leg.step.xy_lo)),
            )
        } else if leg.step.rolling_back {
            (
                leg.pos.xy(),
                Some((leg.step.roll_back_t0, leg.step.xy_to, leg.step.xy_lo)),
            )
        } else {
            (leg.pos.xy(), None)
        };
        if let Some((t0, from, to)) = rb {
            rest = swing_xy(from, to, t0, 1.0);
            if t_abs < leg.step.next_lift || self.reactions.mode_change_pending {
                return (Vector3::new(rest.x, rest.y, leg.support_z), true);
            }
            rest = to;
        }
        if self.reactions.mode_change_pending || t_abs < leg.step.next_lift {
            return (Vector3::new(rest.x, rest.y, leg.support_z), true);
        }
        // The next swing.
        let t_lo = leg.step.next_lift;
        let t_td = t_lo + s.swing_time;
        let to = if moon {
            rest + self.moonwalk_stride(&self.requested_twist)
        } else {
            self.predicted_walking_foothold(i, t_td)
        };
        if t_abs < t_td {
            let xy = swing_xy(rest, to, t_lo, xy_fraction);
            let z = self.gait_swing_z(t_abs, t_lo, leg.support_z, leg.support_z);
            return (Vector3::new(xy.x, xy.y, z), false);
        }
        let xy = if moon {
            swing_xy(to, rest, t_td, 1.0)
        } else {
            to
        };
        (Vector3::new(xy.x, xy.y, leg.support_z), true)
    }

    /// Height at `t_abs` of a gait swing lifting off at `t0` from `z0` to land at `z1`.
    fn gait_swing_z(&self, t_abs: f64, t0: f64, z0: f64, z1: f64) -> f64 {
        let s = &self.settings;
        let apex = z0.max(z1)
            + s.step_height.min(
                self.model.max_vertical_speed * 0.5 * s.swing_time
                    / super::super::geometry::SMOOTH_STEP_PEAK_SLOPE,
            );
        let u = (t_abs - t0) / s.swing_time;
        let (a, _, _) = smooth_step(2.0 * u);
        let (b, _, _) = smooth_step(2.0 * u - 1.0);
        z0 + (apex - z0) * a + (z1 - apex) * b
    }

    /// Foothold of leg `i`'s next walking swing, landing at `t_td` (Eq. 6), as the prediction
    /// assumes: the virtual centre's speed ramping to the governor's.
    fn predicted_walking_foothold(&self, i: usize, t_td: f64) -> Vector2<f64> {
        let s = &self.settings;
        let lam0 = self.xi.speed(self.rho);
        let a = self.accel_lambda(&self.dir, self.model.max_linear_acceleration);
        let dt = t_td + s.foothold_phase * s.stance_time - self.time;
        let d = ramp_distance(lam0, self.lambda_goal, a, dt);
        self.pose
            .moved(&self.dir, d)
            .transform(&self.stance_target(i))
    }
}

/// Distance covered in `t` by a robot at speed `v0` that stops within `stop` at deceleration `a`
/// as the governor brakes it: on at `v0` (no faster than it can still stop from) until the braking
/// point, then braking at `a` to rest at `stop`.
fn braking_distance(v0: f64, a: f64, stop: f64, t: f64) -> f64 {
    let v = v0.min((2.0 * a * stop.max(0.0)).sqrt());
    if v <= 1e-12 {
        return 0.0;
    }
    let coast = (stop - v * v / (2.0 * a)).max(0.0);
    let t1 = coast / v;
    if t <= t1 {
        return v * t;
    }
    let tb = (t - t1).min(v / a);
    coast + v * tb - 0.5 * a * tb * tb
}

/// The speed ramp a prediction assumes: from `lam0` to the governor's `lam1` at generalised
/// acceleration `a`; `vz` is the vertical speed limit (m/s).
#[derive(Copy, Clone, Debug)]
pub(super) struct SpeedRamp {
    lam0: f64,
    lam1: f64,
    a: f64,
    vz: f64,
}

/// A predicted crossing of one conflict: lift-off at `t_lo` lasting `t_up`, descent at `t_out`
/// lasting `t_down` (s after the tick).
#[derive(Copy, Clone, Debug)]
struct LiftTimes {
    t_lo: f64,
    t_up: f64,
    t_out: f64,
    t_down: f64,
}

impl LiftTimes {
    /// Height and contact at `tk` from `z` up to `apex` and down to `z_after`; `None` once
    /// landed (from `t_out + t_down` on).
    fn profile(&self, tk: f64, z: f64, apex: f64, z_after: f64) -> Option<(f64, bool)> {
        if tk < self.t_lo + self.t_up {
            let (sk, _, _) = smooth_step((tk - self.t_lo) / self.t_up);
            return Some((z + (apex - z) * sk, false));
        }
        if tk < self.t_out {
            return Some((apex, false));
        }
        if tk < self.t_out + self.t_down {
            let (sk, _, _) = smooth_step((tk - self.t_out) / self.t_down);
            return Some((apex + (z_after - apex) * sk, false));
        }
        None
    }
}

/// The level of the first level stretch from `end` on (`z` if none): where a crossing lands.
fn level_after(stretches: &[Stretch], end: f64, z: f64) -> f64 {
    stretches
        .iter()
        .find(|s| s.start >= end - 1e-9 && !s.is_conflict())
        .map_or(z, |s| match s.kind {
            StretchKind::Level { z, .. } => z,
            _ => z,
        })
}
