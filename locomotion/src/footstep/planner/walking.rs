//! Walking (paper Eqs. 5-6) and the moonwalk's gait (Eq. 9).

use super::super::command::{LocomotionCommand, MotionMode, Twist};
use super::super::geometry::{ramp_distance, smooth_step, Move};
use super::super::lookahead::FLAT_TOLERANCE;
use super::super::output::ObstacleIssue;
use super::*;
use hylo_dynamics::terrain::Terrain;
use nalgebra::{Vector2, Vector3};
impl HybridPlanner {
    pub(super) fn gait_step(
        &mut self,
        t: f64,
        h: f64,
        xi_cmd: &Twist,
        command: &LocomotionCommand,
        winding_down: bool,
        terrain: &Terrain,
    ) {
        let s = self.settings;
        let period = s.swing_time + s.stance_time;
        let moon = self.active == MotionMode::Moonwalk;
        // Virtual centre: walks with the command (limited by the stride), stays in the moonwalk.
        let mut target = if winding_down || moon || self.barrier {
            Twist::ZERO
        } else {
            *xi_cmd
        };
        let v = (target.vx * target.vx + target.vy * target.vy).sqrt();
        let vmax = s.max_stride / period;
        if v > vmax {
            target.vx *= vmax / v;
            target.vy *= vmax / v;
            self.reactions.command_clamped = true;
        }
        if self.barrier && !winding_down {
            self.reactions.stopped_before_obstacle = Some(ObstacleIssue::ModeDoesNotCross);
        }
        let lam_target = target.speed(self.rho);
        if lam_target > 1e-9 {
            self.dir = target.scaled(1.0 / lam_target);
        }
        self.lambda_goal = lam_target;
        self.out.status.speed_scale = 1.0;
        self.xi = rate_limit(
            &self.xi,
            &target,
            self.model.max_linear_acceleration * h,
            self.model.max_angular_acceleration * h,
        );
        self.pose = self.pose.moved(&self.xi, h);
        self.sigma += self.xi.speed(self.rho) * h;

        let rf = self.footprint + s.horizontal_margin;
        let vz = self.model.max_vertical_speed;
        let step_h = s
            .step_height
            .min(vz * 0.5 * s.swing_time / super::super::geometry::SMOOTH_STEP_PEAK_SLOPE);
        let stride_w = {
            let sv = Vector2::new(command.twist.vx, command.twist.vy) * period;
            let sv = if sv.norm() > s.max_stride {
                sv * (s.max_stride / sv.norm())
            } else {
                sv
            };
            let (sn, cs) = self.pose.theta.sin_cos();
            Vector2::new(cs * sv.x - sn * sv.y, sn * sv.x + cs * sv.y)
        };
        let n = self.legs.len();
        let a_norm = self.accel_lambda(&self.dir.clone(), self.model.max_linear_acceleration);
        let at_rest = self.xi.speed(self.rho) < REST_SPEED && lam_target < 1e-9;
        for i in 0..n {
            let nominal = self.stance_target(i);
            // Foothold of a walking swing landing at t_td: nominal place at the virtual centre's
            // pose `foothold_phase` into the following stance (Eq. 6).
            let foothold = |planner: &Self, t_td: f64| -> Vector2<f64> {
                let dt = (t_td + s.foothold_phase * s.stance_time - t).max(0.0);
                let lam = planner.xi.speed(planner.rho);
                let d = ramp_distance(lam, lam_target, a_norm, dt);
                planner.pose.moved(&planner.dir, d).transform(&nominal)
            };
            let leg_swing = self.legs[i].swinging;
            if !leg_swing
                && !self.legs[i].step.rolling_back
                && t >= self.legs[i].step.next_lift - 1e-9
            {
                // Anchored to the gait clock, so swings follow one another exactly.
                let t_sched = self.legs[i].step.next_lift;
                self.legs[i].step.next_lift += period;
                if winding_down {
                    continue;
                }
                let xy = self.legs[i].pos.xy();
                let to = if moon {
                    xy + stride_w
                } else {
                    foothold(self, t + s.swing_time)
                };
                if (to - xy).norm() < 0.01 && (moon || at_rest) {
                    // Nothing to step for.
                    continue;
                }
                let to = self.eq2_foothold(i, xy, to);
                let leg = &mut self.legs[i];
                leg.swinging = true;
                leg.swing.t_lo = t_sched;
                leg.swing.t_td = t_sched + s.swing_time;
                leg.step.xy_lo = xy;
                leg.step.xy_to = to;
                leg.swing.z_lo = leg.support_z;
                leg.land_z = terrain.height_at(to.x, to.y);
                leg.swing.n_moves = 0;
                leg.swing.z_folded = 0.0;
            }
            let leg_swing = self.legs[i].swinging;
            if leg_swing {
                if !moon {
                    let t_td = self.legs[i].swing.t_td;
                    let to = foothold(self, t_td);
                    let to = self.eq2_foothold(i, self.legs[i].step.xy_lo, to);
                    // The landing may move, smoothly (at most the stance speed).
                    let old = self.legs[i].step.xy_to;
                    let dmax = self.model.max_stance_speed * h;
                    let d = to - old;
                    self.legs[i].step.xy_to = if d.norm() > dmax {
                        old + d * (dmax / d.norm())
                    } else {
                        to
                    };
                }
                // An obstacle in the way: shorten the step to stop before it.
                let (from, to, z_lo) = (
                    self.legs[i].step.xy_lo,
                    self.legs[i].step.xy_to,
                    self.legs[i].swing.z_lo,
                );
                if let Some((u, j)) =
                    terrain.first_obstacle_along(from, to, rf, z_lo + FLAT_TOLERANCE)
                {
                    let len = (to - from).norm();
                    let keep = (u * len - s.stop_margin).max(0.0);
                    self.legs[i].step.xy_to = if len > 1e-9 {
                        from + (to - from) * (keep / len)
                    } else {
                        from
                    };
                    self.barrier = true;
                    self.reactions.stopped_before_obstacle = Some(ObstacleIssue::ModeDoesNotCross);
                    self.reactions.obstacle = Some(j);
                }
                let leg = &mut self.legs[i];
                let apex = leg.swing.z_lo.max(leg.land_z) + step_h;
                let half = 0.5 * s.swing_time;
                if leg.swing.n_moves == 0 {
                    leg.swing.push_move(
                        t,
                        Move {
                            t0: leg.swing.t_lo,
                            duration: half,
                            dz: apex - leg.swing.z_lo,
                        },
                    );
                    leg.swing.push_move(
                        t,
                        Move {
                            t0: leg.swing.t_lo + half,
                            duration: half,
                            dz: leg.land_z - apex,
                        },
                    );
                    leg.swing.apex = apex;
                }
                // horizontal motion over the first `swing_xy_fraction` of the swing
                let t_xy = s.swing_time * s.swing_xy_fraction;
                let k = ((t - leg.swing.t_lo) / t_xy).clamp(0.0, 1.0);
                let (sk, dsk, _) = smooth_step(k);
                let d = leg.step.xy_to - leg.step.xy_lo;
                let (z, vzz) = leg.swing_z(t);
                let xy = leg.step.xy_lo + d * sk;
                let vxy = d * (dsk / t_xy);
                leg.pos = Vector3::new(xy.x, xy.y, z);
                leg.vel = Vector3::new(vxy.x, vxy.y, vzz);
                if t >= leg.swing.t_td - 1e-9 {
                    leg.swinging = false;
                    leg.swing.n_moves = 0;
                    leg.swing.z_folded = 0.0;
                    leg.support_z = leg.land_z;
                    leg.pos = Vector3::new(leg.step.xy_to.x, leg.step.xy_to.y, leg.land_z);
                    leg.vel = Vector3::zeros();
                    if moon {
                        leg.step.rolling_back = true;
                        leg.step.roll_back_t0 = t;
                    }
                }
            } else if self.legs[i].step.rolling_back {
                // Moonwalk support: roll back to the lift-off place over T_sw (Eq. 9).
                let leg = &mut self.legs[i];
                let k = ((t - leg.step.roll_back_t0) / s.swing_time).clamp(0.0, 1.0);
                let (sk, dsk, _) = smooth_step(k);
                let d = leg.step.xy_lo - leg.step.xy_to;
                let xy = leg.step.xy_to + d * sk;
                let vxy = d * (dsk / s.swing_time);
                leg.pos = Vector3::new(xy.x, xy.y, leg.support_z);
                leg.vel = Vector3::new(vxy.x, vxy.y, 0.0);
                if k >= 1.0 {
                    leg.step.rolling_back = false;
                    leg.pos = Vector3::new(leg.step.xy_lo.x, leg.step.xy_lo.y, leg.support_z);
                    leg.vel = Vector3::zeros();
                }
            } else {
                let leg = &mut self.legs[i];
                leg.vel = Vector3::zeros();
                leg.pos.z = leg.support_z;
            }
        }
        if winding_down
            && self
                .legs
                .iter()
                .all(|l| !l.swinging && !l.step.rolling_back)
        {
            self.barrier = false;
        }
        self.steer(h, &Twist::ZERO, false);
    }
}
