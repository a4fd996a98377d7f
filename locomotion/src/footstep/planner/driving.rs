//! Driving (paper Eq. 4), and the rolling step shared by driving, hybrid crossing and stop.

use super::super::command::{MotionMode, Twist};
use super::super::geometry::{lift_time, point_velocity, steering_goal, Pose2};
use super::super::lookahead::FLAT_TOLERANCE;
use super::super::output::ObstacleIssue;
use super::crossing::{supports_straddle, APEX_RAISE_MIN};
use super::*;
use hylo_dynamics::terrain::Terrain;
use nalgebra::{Vector2, Vector3};
impl HybridPlanner {
    pub(super) fn rolling_step(
        &mut self,
        t: f64,
        h: f64,
        xi_cmd: &Twist,
        winding_down: bool,
        terrain: &Terrain,
    ) {
        let stop = self.active == MotionMode::Stop || winding_down;
        self.stopping = stop;
        let target = if !stop {
            *xi_cmd
        } else if self.swing_committed() {
            // A swing over its obstacle (or unable to stop before it) finishes before the robot
            // stops: on at no more than the finishing speed until it has landed.
            self.dir.scaled(self.settings.finish_speed)
        } else {
            Twist::ZERO
        };
        let lam_target = target.speed(self.rho);
        self.lambda_target = lam_target;
        let lam_a = self.xi.speed(self.rho);
        if lam_target > 1e-9 {
            self.dir = target.scaled(1.0 / lam_target);
        } else if lam_a > 1e-9 {
            self.dir = self.xi.scaled(1.0 / lam_a);
        }
        let dir = self.dir;
        let a_norm = self.accel_lambda(&dir, self.model.max_linear_acceleration);

        // Support shape: l_i toward the stance target (paper Eq. 4's l̇_i).
        for i in 0..self.legs.len() {
            let tgt = self.stance_target(i);
            let leg = &mut self.legs[i];
            let (vmax, amax) = (
                self.model.max_stance_speed,
                self.model.max_stance_acceleration,
            );
            let e = tgt - leg.roll.l;
            let dist = e.norm();
            let v_des = if dist > 1e-9 {
                e * (vmax.min((2.0 * amax * dist).sqrt()) / dist)
            } else {
                Vector2::zeros()
            };
            let dv = v_des - leg.roll.l_dot;
            let dvn = dv.norm();
            leg.roll.l_dot += if dvn > amax * h {
                dv * (amax * h / dvn)
            } else {
                dv
            };
            let step = leg.roll.l_dot * h;
            if step.norm() >= dist {
                // Arrive; the rate handed on is that of this last step.
                leg.roll.l_dot = if h > 0.0 { e / h } else { Vector2::zeros() };
                leg.roll.l = tgt;
            } else {
                leg.roll.l += step;
            }
            self.offsets[i] = leg.roll.l;
        }

        // Look-ahead.
        let need_look = !terrain.is_empty() || self.legs.iter().any(|l| l.swinging);
        if need_look && self.look.stale(terrain, &dir, self.sigma, &self.offsets) {
            self.look.build(
                &self.model,
                &self.settings,
                terrain,
                self.pose,
                dir,
                self.sigma,
                &self.offsets,
            );
        }
        let tau = self.sigma - self.look.sigma0;
        let crossing = self.active == MotionMode::HybridCrossing && !winding_down;

        // Gates and crossing groups.
        let mut cap = f64::INFINITY;
        let mut cap_is_gate = false;
        // the cap of the hold that binds, and when that hold ends
        let mut hold_cap: Option<(f64, f64)> = None;
        self.stop_distance = f64::INFINITY;
        let n = self.legs.len();
        for i in 0..n {
            self.gate[i] = None;
            self.groups[i] = 1 << i;
            self.lift_wait[i] = 0.0;
            self.lift_at_speed[i] = false;
        }
        if need_look && self.look.valid {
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
            // Legs whose conflicts overlap in τ must swing together.
            for i in 0..n {
                for j in 0..n {
                    if i != j {
                        if let (Some(a), Some(b)) = (self.gate[i], self.gate[j]) {
                            if a.start < b.end && b.start < a.end {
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
            // Caps.
            for i in 0..n {
                let Some(g) = self.gate[i] else { continue };
                let leg = &self.legs[i];
                let d = (g.start - tau).max(0.0);
                let ready = if leg.swinging {
                    if leg.roll.cleared {
                        continue;
                    }
                    let extra = if g.apex > leg.swing.planned_top() + APEX_RAISE_MIN {
                        lift_time(
                            g.apex - leg.swing.planned_top(),
                            self.model.max_vertical_speed,
                        )
                    } else {
                        0.0
                    };
                    (leg.swing.moves_end() - t).max(0.0) + extra
                } else {
                    match g.crossable {
                        Ok(()) => lift_time(g.apex - leg.support_z, self.model.max_vertical_speed),
                        Err(issue) => {
                            // Stop before it at the normal deceleration.
                            let stop_tau = (self.settings.stop_margin
                                / self.look.legs[i].foot_rate.max(1e-9))
                            .min(d);
                            self.stop_distance = self.stop_distance.min((d - stop_tau).max(0.0));
                            let c = (2.0 * a_norm * (d - stop_tau).max(0.0)).sqrt();
                            if c < cap {
                                cap = c;
                                cap_is_gate = true;
                            }
                            if c < lam_target {
                                self.reactions.stopped_before_obstacle = Some(issue);
                                self.reactions.obstacle = Some(g.obstacle);
                            }
                            continue;
                        }
                    }
                };
                // Wait for another leg's swing if this one may not lift with it (pattern cap).
                // `wait` paces the approach with the support gap; `hold` is the time before the
                // lift may start, with the longer gap of a lift that leaves a line support (two
                // legs): the CoM must cross the quadrilateral from the line just landed on to the
                // next one, so the leg stops at its gate for the rest.
                let lifting = (self.groups[i] | 1 << i).count_ones() as usize;
                let leaves_line = n.saturating_sub(lifting) <= 2;
                self.lift_at_speed[i] = leaves_line;
                let line_gap = if leaves_line {
                    self.settings
                        .line_support_gap
                        .max(self.settings.support_gap)
                } else {
                    self.settings.support_gap
                };
                let extra = line_gap - self.settings.support_gap;
                let gap = self.settings.support_gap;
                let mut wait = 0.0;
                let mut hold = 0.0;
                // the part of the hold that counts from landings, done or under way (its end is
                // known, and no swing waits for the robot to drive on to land)
                let mut landed_hold: f64 = 0.0;
                let mut wait_dist = 0.0;
                for j in 0..n {
                    if j == i || self.groups[i] & (1 << j) != 0 {
                        continue;
                    }
                    let other = &self.legs[j];
                    let Some(go) = self.gate[j] else {
                        if other.swinging {
                            // Already past its conflict: its landing time, then the support gap.
                            let rem = if other.swing.descending {
                                other.swing.t_td - t
                            } else {
                                lift_time(
                                    other.swing.planned_top() - other.land_z,
                                    self.model.max_vertical_speed,
                                )
                            };
                            if !self.may_overlap(i, j) {
                                wait = f64::max(wait, rem.max(0.0) + gap);
                                hold = f64::max(hold, rem.max(0.0) + line_gap);
                                if other.swing.descending {
                                    // (landing where it is: the robot need not drive on)
                                    landed_hold = f64::max(landed_hold, rem.max(0.0) + line_gap);
                                }
                            }
                        } else if !self.may_overlap(i, j) && other.swing.t_td > 0.0 {
                            // Landed a moment ago: the rest of the support gap.
                            wait = f64::max(wait, gap - (t - other.swing.t_td));
                            hold = f64::max(hold, line_gap - (t - other.swing.t_td));
                            landed_hold = f64::max(landed_hold, line_gap - (t - other.swing.t_td));
                        }
                        continue;
                    };
                    // Only legs that meet their conflict first.
                    if go.start > g.start || self.may_overlap(i, j) {
                        continue;
                    }
                    let rem = if other.swing.descending {
                        (other.swing.t_td - t).max(0.0)
                    } else {
                        lift_time(go.apex - go.z_after, self.model.max_vertical_speed)
                    } + gap;
                    let d_other = (go.end - tau).max(0.0);
                    if rem + 0.0 > wait || d_other > wait_dist {
                        wait = wait.max(rem);
                        wait_dist = wait_dist.max(d_other);
                    }
                    hold = f64::max(hold, rem + extra);
                }
                if !leg.swinging {
                    hold = hold.max(self.notice_left(i, t, d, lam_a));
                }
                if !leg.swinging && hold > 1e-9 {
                    // May not lift before the hold is over: able to stop short of the gate. A
                    // lift that leaves a line support stops further back, by the run-up in
                    // which the robot gets to the commanded speed and then lifts (paper Eq. 7)
                    // at it: on the line the ZMP stays on the line, and a line that
                    // accelerates away from the CoM balanced over it leaves the CoM behind.
                    self.lift_wait[i] = hold;
                    let margin = self.settings.stop_margin / self.look.legs[i].foot_rate.max(1e-9);
                    // The run-up: the robot stops where, starting `run_up_time` before the
                    // hold ends, it meets the lift point of Eq. 7 at the commanded speed just
                    // as the hold ends. Only once the hold counts from landings alone: a hold
                    // that waits for a swing to land must not stop the robot that far back (the
                    // swing may need it to drive on to land at all).
                    self.run_up[i] = leaves_line && lam_target > 1e-9 && landed_hold >= hold - 1e-9;
                    // Safety: stop short of the gate while the hold lasts.
                    let stop_cap = (2.0 * a_norm * (d - margin.min(d))).sqrt();
                    let (c, release) = if self.run_up[i] {
                        let t_up = lift_time(g.apex - leg.support_z, self.model.max_vertical_speed);
                        let v = lam_target;
                        // distance to the lift point, and the ramp from rest to the speed
                        let e = d - (v * (t_up + 2.0 * h) + self.lift_slack(i));
                        let ramp = v * v / (2.0 * a_norm);
                        // The run-up starts one look-ahead step further back than the ramp
                        // needs: `d` is known to a step, and jumps by one as the look-ahead
                        // moves on. Still able to stop there (within that step), or stopped
                        // near it:
                        let dtau = self.look.dtau;
                        let can_stop = lam_a * lam_a <= 2.0 * a_norm * (e - ramp).max(0.0) + 1e-12
                            || lam_a < 0.2 * v;
                        if v * hold > e && can_stop {
                            // it would get there before the hold ends: stop at the run-up's
                            // start, and start as late as the ramp allows
                            let run_up_time = v / a_norm + (e - ramp).max(0.0) / v;
                            let c = if hold > run_up_time {
                                (2.0 * a_norm * (e - ramp - dtau).max(0.0)).sqrt()
                            } else {
                                f64::INFINITY
                            };
                            (c.min(stop_cap), (hold - run_up_time).max(0.0))
                        } else {
                            // it gets there after the hold anyway, or comes too fast to stop
                            // for a run-up: on at the commanded speed, lifting as the hold ends
                            (stop_cap, hold)
                        }
                    } else {
                        (stop_cap, hold)
                    };
                    if c < cap {
                        cap = c;
                        cap_is_gate = true;
                        hold_cap = Some((c, release));
                    }
                }
                let c_time = if ready + wait > 1e-9 {
                    (d - wait_dist).max(0.0) / (ready + wait)
                } else {
                    f64::INFINITY
                };
                if c_time < cap {
                    cap = c_time;
                    cap_is_gate = true;
                }
                if c_time < lam_target {
                    if wait > 0.0 {
                        self.reactions.slowed_for_pattern = true;
                    } else {
                        self.reactions.slowed_to_lift = true;
                    }
                    self.reactions.obstacle = Some(g.obstacle);
                }
            }
            // Landing feet: stay over their landing stretch until they touch down.
            for i in 0..n {
                let leg = &self.legs[i];
                if leg.swinging && leg.swing.descending {
                    let path = &self.look.legs[i];
                    let st = path.stretches[path.index_at(tau)];
                    if !st.is_conflict() && st.end.is_finite() {
                        let rem = (leg.swing.t_td - t).max(1e-6);
                        cap = cap.min((st.end - tau).max(0.0) / rem);
                    }
                }
            }
        } else {
            self.gate_seen.fill(None);
        }

        // Wheels turn first (steering alignment).
        let align = self.alignment(&target, lam_target);
        if align < 1.0 - 1e-12 && lam_target > 0.0 {
            self.reactions.waiting_for_steering = true;
        }
        let lam_goal = (lam_target * align).min(cap).max(0.0);
        self.lambda_goal = lam_goal;
        self.hold_release = match hold_cap {
            Some((c, release)) if c <= cap + 1e-12 => release,
            _ => f64::INFINITY,
        };
        if lam_target > 0.0 {
            self.out.status.speed_scale = lam_goal / lam_target;
        } else {
            self.out.status.speed_scale = 1.0;
        }
        let goal = if lam_target > 1e-12 {
            target.scaled(lam_goal / lam_target)
        } else {
            Twist::ZERO
        };

        // Twist update under acceleration limits; the braking limit to stop, or to respect a gate.
        let over_gate = cap_is_gate && lam_a > cap * 1.001 + 1e-6;
        let brake = self.active == MotionMode::Stop || over_gate;
        let (lin, ang) = if brake {
            let r = self.model.max_braking_deceleration / self.model.max_linear_acceleration;
            (
                self.model.max_braking_deceleration,
                self.model.max_angular_acceleration * r,
            )
        } else {
            (
                self.model.max_linear_acceleration,
                self.model.max_angular_acceleration,
            )
        };
        if over_gate && lam_a > cap + a_norm * h {
            self.reactions.emergency_brake = true;
        }
        self.braking_for_gate = over_gate;
        self.xi = rate_limit(&self.xi, &goal, lin * h, ang * h);

        // Integrate the virtual centre and check that no foot would touch an obstacle.
        let new_pose = self.pose.moved(&self.xi, h);
        let new_sigma = self.sigma + self.xi.speed(self.rho) * h;
        if !terrain.is_empty() && self.would_touch(&new_pose, t, terrain) {
            self.reactions.held_to_avoid_contact = true;
            self.xi = Twist::ZERO;
        } else {
            self.pose = new_pose;
            self.sigma = new_sigma;
        }

        // Vertical motion of each leg: lift (Eq. 7), clear, land (Eq. 8).
        let tau = self.sigma - self.look.sigma0;
        let lam_now = self.xi.speed(self.rho);
        for i in 0..n {
            self.update_leg_vertical(i, t, tau, lam_now, lam_goal, a_norm, crossing, h);
        }

        // Foot positions and velocities (Eq. 4 / Eq. 8).
        for i in 0..n {
            let leg = &mut self.legs[i];
            let q = self.pose.transform(&leg.roll.l);
            let v = point_velocity(self.pose.theta, &self.xi, &leg.roll.l, &leg.roll.l_dot);
            let (z, vz) = if leg.swinging {
                leg.swing_z(t)
            } else {
                (leg.support_z, 0.0)
            };
            leg.pos = Vector3::new(q.x, q.y, z);
            leg.vel = Vector3::new(v.x, v.y, vz);
        }
        self.steer(h, &target, true);
    }

    /// Whether moving the virtual centre to `pose` makes a foot touch an obstacle.
    pub(super) fn would_touch(&self, pose: &Pose2, t: f64, terrain: &Terrain) -> bool {
        let rf = self.footprint;
        for leg in &self.legs {
            let q = pose.transform(&leg.roll.l);
            let z = if leg.swinging {
                leg.swing_z(t).0
            } else {
                leg.support_z
            };
            for pr in terrain.prisms() {
                if pr.top <= z + FLAT_TOLERANCE {
                    continue;
                }
                let d = pr.signed_distance(&q);
                if d < rf {
                    // Standing inside a level top at its height is fine.
                    if pr.level && !leg.swinging && d <= -rf && (pr.top - z).abs() < FLAT_TOLERANCE
                    {
                        continue;
                    }
                    // Was it already touching before the move? Then moving away is allowed.
                    let q0 = self.pose.transform(&leg.roll.l);
                    if pr.signed_distance(&q0) < rf && d >= pr.signed_distance(&q0) {
                        continue;
                    }
                    return true;
                }
            }
        }
        false
    }

    /// Factor in [0, 1] on the speed while wheels are misaligned with the commanded direction.
    pub(super) fn alignment(&self, target: &Twist, lam_target: f64) -> f64 {
        if lam_target <= 1e-12 {
            return 1.0;
        }
        let s = &self.settings;
        let mut worst: f64 = 0.0;
        for leg in &self.legs {
            if leg.swinging {
                continue;
            }
            let v = point_velocity(self.pose.theta, target, &leg.roll.l, &Vector2::zeros());
            if v.norm() < s.steering_speed_threshold {
                continue;
            }
            let dir = v.y.atan2(v.x);
            let e = (steering_goal(leg.heading, dir, self.pose.theta) - leg.heading).abs();
            worst = worst.max(e);
        }
        ((s.steering_wait_angle - worst) / (s.steering_wait_angle - s.steering_ok_angle))
            .clamp(0.0, 1.0)
    }

    /// Steering: each wheel toward its foot velocity (or the commanded direction when slow),
    /// rate-limited, never turning by more than 90° (reverse spin instead).
    pub(super) fn steer(&mut self, h: f64, target: &Twist, rolling: bool) {
        let rate = self.model.max_steering_rate;
        let thr = self.settings.steering_speed_threshold;
        let theta = self.pose.theta;
        for leg in self.legs.iter_mut() {
            let v = leg.vel.xy();
            let want = if (rolling || !leg.swinging) && v.norm() >= thr {
                Some(v.y.atan2(v.x))
            } else if rolling {
                let vt = point_velocity(theta, target, &leg.roll.l, &Vector2::zeros());
                (vt.norm() >= thr).then(|| vt.y.atan2(vt.x))
            } else {
                None
            };
            let old = leg.heading;
            if let Some(d) = want {
                let goal = steering_goal(old, d, theta);
                let step = (goal - old).clamp(-rate * h, rate * h);
                leg.heading = old + step;
            }
            leg.heading_rate = if h > 0.0 {
                (leg.heading - old) / h
            } else {
                0.0
            };
        }
    }
}
