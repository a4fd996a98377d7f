//! Walking (paper Eqs. 5-6): a periodic gait with stationary supporting feet, the virtual
//! centre walking with the command, and footholds at its nominal places. The moonwalk (Eq. 9)
//! runs on the same gait clock (see `moonwalk.rs`).

use super::super::command::{LocomotionCommand, MotionMode, Twist};
use super::super::geometry::{ramp_distance, smooth_step, Move};
use super::super::lookahead::FLAT_TOLERANCE;
use super::super::output::ObstacleIssue;
use super::*;
use hylo_dynamics::terrain::Terrain;
use nalgebra::{Vector2, Vector3};

/// A scheduled step shorter than this (m) is skipped when the virtual centre is at rest (or in
/// the moonwalk): there is nothing to step for.
const MIN_STEP: f64 = 0.01;

/// What every leg's step of a periodic gait shares in one planner step.
#[derive(Copy, Clone, Debug)]
struct GaitFrame {
    /// Time (s) and step length (s).
    t: f64,
    h: f64,
    /// Gait period $T_{sw} + T_{st}$ (s).
    period: f64,
    /// Moonwalk (Eq. 9) rather than walking.
    moon: bool,
    /// Winding down to a mode change: no new swings.
    winding_down: bool,
    /// The virtual centre's commanded generalised speed, and its acceleration limit.
    lam_target: f64,
    a_norm: f64,
    /// The virtual centre is at rest, and commanded to stay.
    at_rest: bool,
    /// Step height over the higher of lift-off and landing (m).
    step_h: f64,
    /// Moonwalk stride in the world frame (m).
    stride_w: Vector2<f64>,
    /// Footprint radius with the horizontal margin (m).
    rf: f64,
}

impl HybridPlanner {
    /// One step of the periodic gaits (walk, moonwalk): the virtual centre, then each leg's
    /// scheduled lift, swing, roll back (moonwalk) or stance.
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
        let moon = self.active == MotionMode::Moonwalk;
        let lam_target = self.gait_centre(h, xi_cmd, winding_down, moon);
        let vz = self.model.max_vertical_speed;
        let frame = GaitFrame {
            t,
            h,
            period: s.swing_time + s.stance_time,
            moon,
            winding_down,
            lam_target,
            a_norm: self.accel_lambda(&self.dir.clone(), self.model.max_linear_acceleration),
            at_rest: self.xi.speed(self.rho) < REST_SPEED && lam_target < 1e-9,
            step_h: s
                .step_height
                .min(vz * 0.5 * s.swing_time / super::super::geometry::SMOOTH_STEP_PEAK_SLOPE),
            stride_w: self.moonwalk_stride(&command.twist),
            rf: self.footprint + s.horizontal_margin,
        };
        for i in 0..self.legs.len() {
            if self.start_scheduled_step(i, &frame, terrain) {
                continue;
            }
            if self.legs[i].swinging {
                self.advance_gait_swing(i, &frame, terrain);
            } else if self.legs[i].step.rolling_back {
                self.legs[i].roll_back(t, s.swing_time);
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

    /// The virtual centre of a periodic gait: walks with the command (limited by the stride),
    /// stays in the moonwalk, stops before an obstacle in the way. Returns its commanded
    /// generalised speed.
    fn gait_centre(&mut self, h: f64, xi_cmd: &Twist, winding_down: bool, moon: bool) -> f64 {
        let s = &self.settings;
        let period = s.swing_time + s.stance_time;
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
        lam_target
    }

    /// Foothold of leg `i`'s walking swing landing at `t_td` (paper Eq. 6): its nominal place at
    /// the virtual centre's pose `foothold_phase` into the following stance.
    fn walking_foothold(&self, i: usize, f: &GaitFrame, t_td: f64) -> Vector2<f64> {
        let s = &self.settings;
        let nominal = self.stance_target(i);
        let dt = (t_td + s.foothold_phase * s.stance_time - f.t).max(0.0);
        let lam = self.xi.speed(self.rho);
        let d = ramp_distance(lam, f.lam_target, f.a_norm, dt);
        self.pose.moved(&self.dir, d).transform(&nominal)
    }

    /// Starts leg `i`'s swing when the gait clock says (anchored to the clock, so swings follow
    /// one another exactly), to its foothold kept to paper Eq. 2. Returns whether the leg is
    /// left alone this step: its lift came while winding down, or there is nothing to step for.
    fn start_scheduled_step(&mut self, i: usize, f: &GaitFrame, terrain: &Terrain) -> bool {
        let s = self.settings;
        let leg = &self.legs[i];
        if leg.swinging || leg.step.rolling_back || f.t < leg.step.next_lift - 1e-9 {
            return false;
        }
        let t_sched = leg.step.next_lift;
        self.legs[i].step.next_lift += f.period;
        if f.winding_down {
            return true;
        }
        let xy = self.legs[i].pos.xy();
        let to = if f.moon {
            xy + f.stride_w
        } else {
            self.walking_foothold(i, f, f.t + s.swing_time)
        };
        if (to - xy).norm() < MIN_STEP && (f.moon || f.at_rest) {
            // Nothing to step for.
            return true;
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
        false
    }

    /// Leg `i`'s gait swing: a walking foothold follows the virtual centre (smoothly, at most
    /// the stance speed, kept to Eq. 2); a step shortens to stop before an obstacle in its way;
    /// the foot moves up, over and down, and lands (in the moonwalk, to roll back).
    fn advance_gait_swing(&mut self, i: usize, f: &GaitFrame, terrain: &Terrain) {
        let s = self.settings;
        if !f.moon {
            let to = self.walking_foothold(i, f, self.legs[i].swing.t_td);
            let to = self.eq2_foothold(i, self.legs[i].step.xy_lo, to);
            // The landing may move, smoothly (at most the stance speed).
            let old = self.legs[i].step.xy_to;
            let dmax = self.model.max_stance_speed * f.h;
            let d = to - old;
            self.legs[i].step.xy_to = if d.norm() > dmax {
                old + d * (dmax / d.norm())
            } else {
                to
            };
        }
        self.shorten_step_before_obstacle(i, f.rf, terrain);
        let leg = &mut self.legs[i];
        leg.queue_gait_swing(f.t, f.step_h, s.swing_time);
        // horizontal motion over the first `swing_xy_fraction` of the swing
        let t = f.t;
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
            leg.touch_down();
            leg.pos = Vector3::new(leg.step.xy_to.x, leg.step.xy_to.y, leg.land_z);
            leg.vel = Vector3::zeros();
            if f.moon {
                leg.step.rolling_back = true;
                leg.step.roll_back_t0 = t;
            }
        }
    }

    /// An obstacle in the way of leg `i`'s step (footprint radius `rf`): the step shortens to
    /// stop the stop margin before it, and the gait stops there (the barrier).
    fn shorten_step_before_obstacle(&mut self, i: usize, rf: f64, terrain: &Terrain) {
        let leg = &self.legs[i];
        let (from, to, z_lo) = (leg.step.xy_lo, leg.step.xy_to, leg.swing.z_lo);
        if let Some((u, j)) = terrain.first_obstacle_along(from, to, rf, z_lo + FLAT_TOLERANCE) {
            let len = (to - from).norm();
            let keep = (u * len - self.settings.stop_margin).max(0.0);
            self.legs[i].step.xy_to = if len > 1e-9 {
                from + (to - from) * (keep / len)
            } else {
                from
            };
            self.barrier = true;
            self.reactions.stopped_before_obstacle = Some(ObstacleIssue::ModeDoesNotCross);
            self.reactions.obstacle = Some(j);
        }
    }
}

impl Leg {
    /// Queues a gait swing's vertical profile once, at its start: up to `step_h` over the
    /// higher of lift-off and landing in half the swing time, down in the other half.
    fn queue_gait_swing(&mut self, t: f64, step_h: f64, swing_time: f64) {
        let apex = self.swing.z_lo.max(self.land_z) + step_h;
        let half = 0.5 * swing_time;
        if self.swing.n_moves == 0 {
            self.swing.push_move(
                t,
                Move {
                    t0: self.swing.t_lo,
                    duration: half,
                    dz: apex - self.swing.z_lo,
                },
            );
            self.swing.push_move(
                t,
                Move {
                    t0: self.swing.t_lo + half,
                    duration: half,
                    dz: self.land_z - apex,
                },
            );
            self.swing.apex = apex;
        }
    }
}
