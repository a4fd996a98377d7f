//! The MPC's contact plan: the plan predicted over the horizon.

use super::super::command::MotionMode;
use super::super::error::PlannerError;
use super::super::geometry::{lift_time, ramp_distance, ramp_speed, ramp_time, smooth_step};
use super::super::lookahead::StretchKind;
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
        let s = &self.settings;
        let period = s.swing_time + s.stance_time;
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
                    self.predict_gait_leg(i, t_abs, period)
                } else {
                    let xy = pose.transform(&leg.roll.l);
                    let (z, c) = self.predict_rolling_z(i, tk, t_abs, lam0, lam1, a_norm, vz);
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

    #[allow(clippy::too_many_arguments)]
    pub(super) fn predict_rolling_z(
        &self,
        i: usize,
        tk: f64,
        t_abs: f64,
        lam0: f64,
        lam1: f64,
        a: f64,
        vz: f64,
    ) -> (f64, bool) {
        let leg = &self.legs[i];
        if leg.swinging {
            if leg.swing.descending || t_abs <= leg.swing.moves_end() {
                let (z, _) = leg.swing_z(t_abs);
                if leg.swing.descending && t_abs >= leg.swing.t_td {
                    return (leg.land_z, true);
                }
                if !leg.swing.descending {
                    return (z, false);
                }
                return (z, false);
            }
            // Holding: descent once past the conflict.
            let tau = self.sigma - self.look.sigma0;
            let end = leg.roll.task.1 - self.look.sigma0;
            let t_desc = ramp_time(lam0, lam1, a, (end - tau).max(0.0))
                .max(leg.swing.moves_end() - self.time);
            let top = leg.swing.planned_top();
            let t_down = lift_time(top - leg.land_z, vz);
            if tk < t_desc {
                return (top, false);
            }
            if tk < t_desc + t_down {
                let (sk, _, _) = smooth_step((tk - t_desc) / t_down);
                return (top + (leg.land_z - top) * sk, false);
            }
            return (leg.land_z, true);
        }
        // Supporting: the next conflicts ahead, in turn.
        if !self.look.valid || self.active != MotionMode::HybridCrossing {
            return (leg.support_z, true);
        }
        let tau = self.sigma - self.look.sigma0;
        let path = &self.look.legs[i];
        let mut z = leg.support_z;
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
            let t_up = lift_time(apex - z, vz);
            // (a lift after a run-up comes that much before Eq. 7's distance)
            let slack = if first { self.lift_slack(i) } else { 0.0 };
            let t_in = ramp_time(lam0, lam1, a, (st.start - tau - slack).max(0.0));
            // (stopped at the gate by the hold itself, it would never get there otherwise; a
            // run-up is timed to meet the lift point as the hold ends)
            if first && wait > 1e-9 && (self.run_up[i] || !t_in.is_finite() || t_in - t_up < wait) {
                held = true;
            }
            first = false;
            let from_hold = |dist: f64| wait + ramp_time(0.0, self.lambda_target, a, dist.max(0.0));
            let t_lo = if held { wait } else { (t_in - t_up).max(0.0) };
            if tk < t_lo {
                return (z, true);
            }
            let t_out = if held {
                from_hold(st.end - tau)
            } else {
                ramp_time(lam0, lam1, a, (st.end - tau).max(0.0))
            };
            // Landing level: the stretch after.
            let z_after = path
                .as_slice()
                .iter()
                .find(|s| s.start >= st.end - 1e-9 && !s.is_conflict())
                .map_or(z, |s| match s.kind {
                    StretchKind::Level { z, .. } => z,
                    _ => z,
                });
            let t_down = lift_time(apex - z_after, vz);
            if tk < t_lo + t_up {
                let (sk, _, _) = smooth_step((tk - t_lo) / t_up);
                return (z + (apex - z) * sk, false);
            }
            if tk < t_out {
                return (apex, false);
            }
            if tk < t_out + t_down {
                let (sk, _, _) = smooth_step((tk - t_out) / t_down);
                return (apex + (z_after - apex) * sk, false);
            }
            z = z_after;
        }
        (z, true)
    }

    pub(super) fn predict_gait_leg(
        &self,
        i: usize,
        t_abs: f64,
        _period: f64,
    ) -> (Vector3<f64>, bool) {
        let s = &self.settings;
        let leg = &self.legs[i];
        let moon = self.active == MotionMode::Moonwalk;
        let swing_xy = |from: Vector2<f64>, to: Vector2<f64>, t0: f64, fraction: f64| {
            let (sk, _, _) =
                smooth_step(((t_abs - t0) / (s.swing_time * fraction)).clamp(0.0, 1.0));
            from + (to - from) * sk
        };
        let xy_fraction = s.swing_xy_fraction;
        let z = |t0: f64, z0: f64, z1: f64| {
            let apex = z0.max(z1)
                + s.step_height.min(
                    self.model.max_vertical_speed * 0.5 * s.swing_time
                        / super::super::geometry::SMOOTH_STEP_PEAK_SLOPE,
                );
            let u = (t_abs - t0) / s.swing_time;
            let (a, _, _) = smooth_step(2.0 * u);
            let (b, _, _) = smooth_step(2.0 * u - 1.0);
            z0 + (apex - z0) * a + (z1 - apex) * b
        };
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
        // The next swing (one per leg within any horizon shorter than a period).
        let t_lo = leg.step.next_lift;
        let t_td = t_lo + s.swing_time;
        let to = if moon {
            let sv = Vector2::new(self.requested_twist.vx, self.requested_twist.vy)
                * (s.swing_time + s.stance_time);
            let sv = if sv.norm() > s.max_stride {
                sv * (s.max_stride / sv.norm())
            } else {
                sv
            };
            let (sn, cs) = self.pose.theta.sin_cos();
            rest + Vector2::new(cs * sv.x - sn * sv.y, sn * sv.x + cs * sv.y)
        } else {
            let lam0 = self.xi.speed(self.rho);
            let a = self.accel_lambda(&self.dir, self.model.max_linear_acceleration);
            let dt = t_td + s.foothold_phase * s.stance_time - self.time;
            let d = ramp_distance(lam0, self.lambda_goal, a, dt);
            self.pose
                .moved(&self.dir, d)
                .transform(&self.stance_target(i))
        };
        if t_abs < t_td {
            let xy = swing_xy(rest, to, t_lo, xy_fraction);
            return (
                Vector3::new(xy.x, xy.y, z(t_lo, leg.support_z, leg.support_z)),
                false,
            );
        }
        let xy = if moon {
            swing_xy(to, rest, t_td, 1.0)
        } else {
            to
        };
        (Vector3::new(xy.x, xy.y, leg.support_z), true)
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
