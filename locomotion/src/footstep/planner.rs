//! [`HybridPlanner`]: the workspace of the hybrid foot placement planner and its tick.

use super::command::{LocomotionCommand, MotionMode, Stance, Twist};
use super::error::PlannerError;
use super::geometry::{
    lift_time, point_velocity, ramp_distance, ramp_speed, ramp_time, smooth_step, steering_goal,
    Move, Pose2,
};
use super::lookahead::{Lookahead, StretchKind, FLAT_TOLERANCE};
use super::model::PlannerModel;
use super::output::{
    CrossingPattern, FootReference, KinematicCheck, LegPhase, ObstacleIssue, PlannerOutput,
    Reactions, VirtualCentre,
};
use super::settings::PlannerSettings;
use hylo_dynamics::terrain::{wheel_footprint_radius, Terrain};
use hylo_dynamics::ContactPlan;
use nalgebra::{Vector2, Vector3};

/// Most vertical moves queued in one swing.
const MAX_MOVES: usize = 4;
/// A swing already in the air raises its apex only for a conflict at least this much higher (m):
/// obstacle heights re-reported by perception jitter by fractions of a millimetre, which must not
/// queue a new move each time.
const APEX_RAISE_MIN: f64 = 2e-3;
/// Speed below which the virtual centre counts as at rest (generalised, m/s).
const REST_SPEED: f64 = 1e-4;

/// Fraction of the governor's allowed speed a robot must have reached before lifting the legs
/// that leave it on a line support (two legs): with the ZMP on the line it cannot accelerate the
/// CoM along with the line.
const LINE_LIFT_SPEED_FRACTION: f64 = 0.95;

/// Look-ahead steps by which a lift that leaves a line support comes before the distance of
/// paper Eq. 7: the obstacle's distance is known to one step, and a lift met one step late would
/// slow the robot on the line (the foot must reach its apex before the obstacle).
const LINE_LIFT_SLACK_STEPS: f64 = 2.0;

/// How the robot was standing when the planner starts: measured feet and base pose.
#[derive(Copy, Clone, Debug)]
pub struct PlannerInit<'a> {
    /// Time (s).
    pub time: f64,
    /// Base (pelvis) position x, y in the world (m): the virtual centre's position.
    pub base_xy: Vector2<f64>,
    /// Base yaw (rad): the virtual centre's heading.
    pub base_yaw: f64,
    /// Measured contact points of the wheels (world frame, m), leg order. All are taken as
    /// supporting.
    pub feet: &'a [Vector3<f64>],
    /// Measured wheel headings in the world frame (rad), leg order; `None`: the base yaw.
    pub wheel_headings: Option<&'a [f64]>,
    /// Current base velocity in the heading frame (usually zero).
    pub twist: Twist,
}

#[derive(Copy, Clone, Debug, Default)]
struct Leg {
    swing: bool,
    /// Support: surface under the foot. Swing: surface it left.
    support_z: f64,
    /// Swing: surface it will land on.
    land_z: f64,
    /// Height at lift-off.
    z_lo: f64,
    /// Swing: the summed `dz` of the finished moves dropped from the queue.
    z_folded: f64,
    moves: [Move; MAX_MOVES],
    n_moves: usize,
    /// Swing: planned apex height.
    apex: f64,
    descending: bool,
    t_td: f64,
    /// Swing: the foot has been over the conflict it lifted for.
    cleared: bool,
    /// Odometer interval of the conflict this swing crosses.
    task: (f64, f64),
    // Periodic gaits.
    t_lo: f64,
    xy_lo: Vector2<f64>,
    xy_to: Vector2<f64>,
    next_lift: f64,
    rolling_back: bool,
    rb_t0: f64,
    // Rolling modes: offset from the virtual centre (heading frame) and its rate.
    l: Vector2<f64>,
    l_dot: Vector2<f64>,
    heading: f64,
    heading_rate: f64,
    pos: Vector3<f64>,
    vel: Vector3<f64>,
}

impl Leg {
    /// Swing height and vertical velocity at `t` from the queued moves.
    fn swing_z(&self, t: f64) -> (f64, f64) {
        let mut z = self.z_lo + self.z_folded;
        let mut vz = 0.0;
        for m in &self.moves[..self.n_moves] {
            let (dz, v) = m.eval(t);
            z += dz;
            vz += v;
        }
        (z, vz)
    }

    fn moves_end(&self) -> f64 {
        self.moves[..self.n_moves]
            .iter()
            .map(|m| m.t1())
            .fold(self.t_lo, f64::max)
    }

    /// Height the swing reaches once its queued moves are done.
    fn planned_top(&self) -> f64 {
        self.z_lo + self.z_folded + self.moves[..self.n_moves].iter().map(|m| m.dz).sum::<f64>()
    }

    /// Queues a vertical move. The moves finished by `t` are folded into `z_folded` first (exactly: a
    /// finished move contributes its whole `dz`); if the queue is still full, `m` is merged into
    /// the last move (one smooth move to the combined height, ending when `m` would), which
    /// shifts the height in progress only by the size of the raise, never by a whole move.
    fn push_move(&mut self, t: f64, m: Move) {
        let finished = self.moves[..self.n_moves]
            .iter()
            .take_while(|mv| mv.t1() <= t)
            .count();
        if finished > 0 {
            self.z_folded += self.moves[..finished].iter().map(|mv| mv.dz).sum::<f64>();
            self.moves.copy_within(finished..self.n_moves, 0);
            self.n_moves -= finished;
        }
        if self.n_moves < MAX_MOVES {
            self.moves[self.n_moves] = m;
            self.n_moves += 1;
        } else {
            let last = &mut self.moves[MAX_MOVES - 1];
            let end = last.t1().max(m.t1());
            *last = Move {
                t0: last.t0,
                duration: end - last.t0,
                dz: last.dz + m.dz,
            };
        }
    }
}

/// The hybrid foot placement planner (paper Sec. II-A): a workspace sized by [`HybridPlanner::new`],
/// advanced by [`HybridPlanner::tick`] at the controller rate, never allocating after `new`.
///
/// # Examples
/// ```
/// use hylo_dynamics::Terrain;
/// use hylo_locomotion::footstep::{HybridPlanner, LocomotionCommand, MotionMode, PlannerModel,
///     PlannerSettings};
/// let model = PlannerModel::pholus();
/// let mut planner = HybridPlanner::new(&model, &PlannerSettings::default()).unwrap();
/// let terrain = Terrain::default();
/// planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
/// let cmd = LocomotionCommand::new(MotionMode::Drive, 0.3, 0.0, 0.0);
/// for k in 1..=400 {
///     let out = planner.tick(k as f64 * 0.005, &cmd, &terrain).unwrap();
///     assert!(out.feet.iter().all(|f| f.in_contact));
/// }
/// assert!((planner.output().centre.twist.vx - 0.3).abs() < 1e-9);
/// ```
#[derive(Clone, Debug)]
pub struct HybridPlanner {
    model: PlannerModel,
    settings: PlannerSettings,
    rho: f64,
    footprint: f64,
    max_obstacles: usize,
    initialised: bool,
    time: f64,
    active: MotionMode,
    requested: MotionMode,
    requested_twist: Twist,
    pose: Pose2,
    xi: Twist,
    /// Direction of motion (unit generalised speed).
    dir: Twist,
    /// Odometer: generalised distance travelled.
    sigma: f64,
    /// Last valid stance target.
    stance: Stance,
    legs: Vec<Leg>,
    look: Lookahead,
    /// Governor result of the last step: allowed generalised speed and its acceleration.
    lambda_goal: f64,
    /// The commanded speed λ of the last tick (before the caps).
    lambda_target: f64,
    gait_t0: f64,
    /// Periodic gaits: an obstacle blocks the way ahead.
    barrier: bool,
    out: PlannerOutput,
    reactions: Reactions,
    // Scratch.
    offsets: Vec<Vector2<f64>>,
    groups: Vec<u64>,
    gate: Vec<Option<Gate>>,
    /// Time (s) each supporting leg must still wait before it may lift for its gate: another
    /// leg's swing it may not overlap, then the support gap. Zero when free to lift.
    lift_wait: Vec<f64>,
    /// Per leg, the obstacle of its crossable gate and when the contact plan first had the lift
    /// for it (s): the start of [`PlannerSettings::lift_notice`].
    gate_seen: Vec<Option<(usize, f64)>>,
    /// Whether each leg's next lift leaves a line support (two legs down): it lifts only at the
    /// speed the governor allows, not while the robot still accelerates (see
    /// [`LINE_LIFT_SPEED_FRACTION`]).
    lift_at_speed: Vec<bool>,
    /// Whether each leg's next lift was held at its gate with a run-up (see `rolling_step`): it
    /// comes with the slack of [`LINE_LIFT_SLACK_STEPS`]. Kept until the leg lifts or has no gate.
    run_up: Vec<bool>,
    /// Time (s, from this tick) at which the robot, held short of a gate by a lift's hold, drives
    /// on; infinite when no hold holds it. The contact plan predicts the run-up from it.
    hold_release: f64,
    /// Path distance (τ, from this tick) within which the robot will have stopped before an
    /// obstacle it does not cross; infinite when none. The contact plan predicts the stop.
    stop_distance: f64,
    /// Whether this step stops the robot (`Stop`, or winding down to a gait): a swing not yet
    /// over its obstacle lands where it is, one over it finishes first (see [`PlannerSettings::finish_speed`]).
    stopping: bool,
    /// Whether this step brakes at the braking limit to respect a gate: no leg lifts then while
    /// the robot can still stop before its obstacle (it stops, or slows, on all wheels first).
    braking_for_gate: bool,
}

/// A leg's next conflict as seen by the governor.
#[derive(Copy, Clone, Debug)]
struct Gate {
    /// τ where the conflict starts and ends.
    start: f64,
    end: f64,
    obstacle: usize,
    /// Surface after the conflict.
    z_after: f64,
    /// Apex height needed.
    apex: f64,
    crossable: Result<(), ObstacleIssue>,
}

impl HybridPlanner {
    /// Builds the workspace for `model` and `settings`, with room for `16` obstacles (see
    /// [`HybridPlanner::with_capacity`]).
    ///
    /// # Errors
    /// [`PlannerError::Model`] or [`PlannerError::Settings`].
    ///
    /// # Allocation
    /// All buffers are allocated here; nothing allocates afterwards.
    pub fn new(model: &PlannerModel, settings: &PlannerSettings) -> Result<Self, PlannerError> {
        Self::with_capacity(
            model,
            settings,
            hylo_dynamics::terrain::DEFAULT_MAX_OBSTACLES,
        )
    }

    /// As [`HybridPlanner::new`], for terrains of up to `max_obstacles` obstacles.
    ///
    /// # Errors
    /// As [`HybridPlanner::new`].
    pub fn with_capacity(
        model: &PlannerModel,
        settings: &PlannerSettings,
        max_obstacles: usize,
    ) -> Result<Self, PlannerError> {
        model.validate()?;
        settings.validate()?;
        let n = model.n_legs();
        if n > 64 {
            return Err(PlannerError::Dimension {
                name: "legs",
                len: n,
                expected: 64,
            });
        }
        Ok(Self {
            rho: model.characteristic_radius(),
            footprint: wheel_footprint_radius(model.wheel_radius, model.wheel_width),
            max_obstacles,
            initialised: false,
            time: 0.0,
            active: MotionMode::Stop,
            requested: MotionMode::Stop,
            requested_twist: Twist::ZERO,
            pose: Pose2::default(),
            xi: Twist::ZERO,
            dir: Twist::new(1.0, 0.0, 0.0),
            sigma: 0.0,
            stance: Stance::NOMINAL,
            legs: vec![Leg::default(); n],
            look: Lookahead::new(model, settings, max_obstacles),
            lambda_goal: 0.0,
            lambda_target: 0.0,
            gait_t0: 0.0,
            barrier: false,
            out: PlannerOutput::new(n),
            reactions: Reactions::default(),
            offsets: vec![Vector2::zeros(); n],
            groups: vec![0; n],
            gate: vec![None; n],
            lift_wait: vec![0.0; n],
            gate_seen: vec![None; n],
            lift_at_speed: vec![false; n],
            run_up: vec![false; n],
            hold_release: f64::INFINITY,
            stop_distance: f64::INFINITY,
            stopping: false,
            braking_for_gate: false,
            model: model.clone(),
            settings: *settings,
        })
    }

    /// The model.
    pub fn model(&self) -> &PlannerModel {
        &self.model
    }

    /// The settings.
    pub fn settings(&self) -> &PlannerSettings {
        &self.settings
    }

    /// Replaces the settings (e.g. `allow_pace`) between ticks.
    ///
    /// # Errors
    /// [`PlannerError::Settings`]; the old settings are then kept. Changing `preview_distance` or
    /// `preview_step` here is refused (they size the workspace).
    pub fn set_settings(&mut self, settings: &PlannerSettings) -> Result<(), PlannerError> {
        settings.validate()?;
        if (settings.preview_distance / settings.preview_step).ceil()
            != (self.settings.preview_distance / self.settings.preview_step).ceil()
        {
            return Err(PlannerError::Settings(
                super::settings::SettingsError::OutOfRange {
                    name: "preview_distance",
                    value: settings.preview_distance,
                    expected: "unchanged sample count after set-up",
                },
            ));
        }
        self.settings = *settings;
        self.look.valid = false;
        Ok(())
    }

    /// The last tick's output.
    pub fn output(&self) -> &PlannerOutput {
        &self.out
    }

    /// The mode being executed.
    pub fn mode(&self) -> MotionMode {
        self.active
    }

    /// Initialises the planner from the robot's measured state, so that a start or restart does
    /// not jump: the virtual centre at the base pose, every foot supporting where it is measured,
    /// the mode `Stop`.
    ///
    /// # Errors
    /// [`PlannerError::Dimension`] for slices of the wrong length, [`PlannerError::NonFiniteState`].
    pub fn reset(&mut self, init: &PlannerInit<'_>, terrain: &Terrain) -> Result<(), PlannerError> {
        let n = self.model.n_legs();
        if init.feet.len() != n {
            return Err(PlannerError::Dimension {
                name: "feet",
                len: init.feet.len(),
                expected: n,
            });
        }
        if let Some(h) = init.wheel_headings {
            if h.len() != n {
                return Err(PlannerError::Dimension {
                    name: "wheel_headings",
                    len: h.len(),
                    expected: n,
                });
            }
            if !h.iter().all(|v| v.is_finite()) {
                return Err(PlannerError::NonFiniteState("wheel_headings"));
            }
        }
        if !init.time.is_finite() {
            return Err(PlannerError::NonFiniteState("time"));
        }
        if !(init.base_xy.iter().all(|v| v.is_finite()) && init.base_yaw.is_finite()) {
            return Err(PlannerError::NonFiniteState("base"));
        }
        if !init.feet.iter().all(|f| f.iter().all(|v| v.is_finite())) {
            return Err(PlannerError::NonFiniteState("feet"));
        }
        if !init.twist.is_finite() {
            return Err(PlannerError::NonFiniteState("twist"));
        }
        self.time = init.time;
        self.pose = Pose2 {
            p: init.base_xy,
            theta: init.base_yaw,
        };
        self.xi = init.twist;
        self.sigma = 0.0;
        self.active = MotionMode::Stop;
        self.requested = MotionMode::Stop;
        self.stance = Stance::NOMINAL;
        self.lambda_goal = 0.0;
        self.barrier = false;
        self.look.valid = false;
        self.gate_seen.fill(None);
        for (i, leg) in self.legs.iter_mut().enumerate() {
            let f = init.feet[i];
            let surf = terrain.height_at(f.x, f.y);
            *leg = Leg {
                support_z: if (surf - f.z).abs() <= 0.02 {
                    surf
                } else {
                    f.z
                },
                l: self.pose.inverse_transform(&f.xy()),
                heading: init.wheel_headings.map_or(init.base_yaw, |h| h[i]),
                pos: f,
                ..Leg::default()
            };
            leg.land_z = leg.support_z;
            leg.pos.z = leg.support_z;
        }
        self.initialised = true;
        self.reactions = Reactions::default();
        self.write_output(terrain);
        Ok(())
    }

    /// Initialises the planner with the virtual centre at `(x, y)`, heading `yaw`, and every foot
    /// at its nominal place on the terrain.
    pub fn reset_nominal(&mut self, time: f64, x: f64, y: f64, yaw: f64, terrain: &Terrain) {
        let pose = Pose2 {
            p: Vector2::new(x, y),
            theta: yaw,
        };
        let n = self.model.n_legs();
        // Stack buffer for the feet: up to 64 legs.
        let mut feet = [Vector3::zeros(); 64];
        for (i, f) in feet.iter_mut().enumerate().take(n) {
            let q = pose.transform(&self.model.nominal_feet[i]);
            *f = Vector3::new(q.x, q.y, terrain.height_at(q.x, q.y));
        }
        let init = PlannerInit {
            time,
            base_xy: pose.p,
            base_yaw: yaw,
            feet: &feet[..n],
            wheel_headings: None,
            twist: Twist::ZERO,
        };
        // Finite by construction.
        let _ = self.reset(&init, terrain);
    }

    /// Moves the whole plan rigidly in the horizontal plane: every world point $\mathbf x$ goes to
    /// $R(\delta\psi)(\mathbf x - \mathbf c) + \mathbf c + \boldsymbol\delta$ (virtual centre,
    /// feet in support and in swing, their lift-off and landing points, velocities and headings;
    /// heights and everything relative to the body stay). For re-registering the plan to the
    /// estimated base, as a walking robot must: its stance feet are where they are on the ground,
    /// not where the plan put them. The preview of obstacles is rebuilt on the next tick.
    /// A no-op for non-finite input or before the first reset. Allocation: none.
    pub fn move_world(&mut self, pivot: Vector2<f64>, delta: Vector2<f64>, dpsi: f64) {
        let finite = pivot.iter().chain(delta.iter()).all(|v| v.is_finite()) && dpsi.is_finite();
        if !finite || !self.initialised {
            return;
        }
        let (s, c) = dpsi.sin_cos();
        let rot = |v: Vector2<f64>| Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y);
        let point = |v: Vector2<f64>| rot(v - pivot) + pivot + delta;
        let point3 = |v: &mut Vector3<f64>| {
            let q = point(v.xy());
            v.x = q.x;
            v.y = q.y;
        };
        let vec3 = |v: &mut Vector3<f64>| {
            let q = rot(v.xy());
            v.x = q.x;
            v.y = q.y;
        };
        self.pose.p = point(self.pose.p);
        self.pose.theta += dpsi;
        for leg in &mut self.legs {
            leg.xy_lo = point(leg.xy_lo);
            leg.xy_to = point(leg.xy_to);
            point3(&mut leg.pos);
            vec3(&mut leg.vel);
            leg.heading += dpsi;
        }
        for f in &mut self.out.feet {
            point3(&mut f.position);
            vec3(&mut f.velocity);
            f.steering_yaw += dpsi;
        }
        let centre = &mut self.out.centre;
        point3(&mut centre.position);
        vec3(&mut centre.velocity);
        centre.yaw += dpsi;
        self.look.valid = false;
    }

    /// Advances the plan to time `t` (s) under `command` and `terrain`, and returns the references.
    ///
    /// Mode changes land swinging legs first, then act. Between `Drive`, `HybridCrossing` and
    /// `Stop` the new mode holds at once for the legs on the ground; a leg in the air lands first:
    /// where it is, on the surface under it, if the robot can stop before the obstacle it lifted
    /// for; otherwise (its foot over the obstacle or too close to stop) it finishes the crossing
    /// with the robot at no more than [`PlannerSettings::finish_speed`], and the robot stops
    /// after it has landed. To or from `Walk` and `Moonwalk` once the robot has come to rest with
    /// all feet supporting (it decelerates and lands its swings the same way, reported as
    /// `mode_change_pending`). Nothing jumps.
    ///
    /// Obstacles it does not cross ([`ObstacleIssue`]) it stops before, on all wheels, reporting
    /// the reason in [`Reactions::stopped_before_obstacle`]; the contact plan
    /// ([`HybridPlanner::fill_contact_plan`]) then predicts that stop and no lift.
    ///
    /// # Errors
    /// [`PlannerError`] for a non-finite command, a time that does not advance or a stale gap, a
    /// terrain larger than the planner's capacity, or a tick before `reset`; the planner is then
    /// unchanged and [`HybridPlanner::output`] still holds the last valid output.
    ///
    /// # Allocation
    /// None.
    pub fn tick(
        &mut self,
        t: f64,
        command: &LocomotionCommand,
        terrain: &Terrain,
    ) -> Result<&PlannerOutput, PlannerError> {
        if !self.initialised {
            return Err(PlannerError::NotInitialised);
        }
        if !command.twist.is_finite()
            || !command.stance.length_scale.is_finite()
            || !command.stance.width_scale.is_finite()
        {
            return Err(PlannerError::NonFiniteCommand);
        }
        if command.stance.length_scale <= 0.0 || command.stance.width_scale <= 0.0 {
            return Err(PlannerError::InvalidStance);
        }
        if !t.is_finite() || t <= self.time {
            return Err(PlannerError::TimeNotAdvancing {
                time: t,
                previous: self.time,
            });
        }
        let gap = t - self.time;
        if gap > self.settings.max_time_gap {
            return Err(PlannerError::StaleTime {
                gap,
                max: self.settings.max_time_gap,
            });
        }
        if terrain.len() > self.max_obstacles {
            return Err(PlannerError::TooManyObstacles {
                len: terrain.len(),
                max: self.max_obstacles,
            });
        }
        self.reactions = Reactions::default();
        let n_steps = (gap / self.settings.max_time_step).ceil().max(1.0) as usize;
        self.reactions.time_substepped = n_steps > 1;
        let h = gap / n_steps as f64;
        for k in 0..n_steps {
            let t_k = if k + 1 == n_steps { t } else { self.time + h };
            self.step(t_k, command, terrain);
        }
        self.write_output(terrain);
        Ok(&self.out)
    }

    // ---------------------------------------------------------------------------------------
    // One integration step.

    fn step(&mut self, t: f64, command: &LocomotionCommand, terrain: &Terrain) {
        let h = t - self.time;
        self.requested = command.mode;
        self.requested_twist = command.twist;
        let xi_cmd = self.clamp_command(&command.twist);
        self.update_stance(&command.stance);

        // Mode transitions.
        let winding_down = if self.requested != self.active {
            if is_rolling(self.active) && is_rolling(self.requested) {
                self.active = self.requested;
                false
            } else if self.quiescent() {
                self.enter(self.requested, t);
                false
            } else {
                self.reactions.mode_change_pending = true;
                true
            }
        } else {
            false
        };
        match self.active {
            MotionMode::Walk | MotionMode::Moonwalk => {
                self.gait_step(t, h, &xi_cmd, command, winding_down, terrain)
            }
            _ => self.rolling_step(t, h, &xi_cmd, winding_down, terrain),
        }
        self.time = t;
    }

    fn clamp_command(&mut self, xi: &Twist) -> Twist {
        let m = &self.model;
        let mut out = *xi;
        let v = (xi.vx * xi.vx + xi.vy * xi.vy).sqrt();
        if v > m.max_linear_speed {
            let k = m.max_linear_speed / v;
            out.vx *= k;
            out.vy *= k;
            self.reactions.command_clamped = true;
        }
        if out.omega.abs() > m.max_angular_speed {
            out.omega = m.max_angular_speed.copysign(out.omega);
            self.reactions.command_clamped = true;
        }
        out
    }

    fn update_stance(&mut self, s: &Stance) {
        if *s == self.stance {
            return;
        }
        let n = self.model.n_legs();
        let target = |l: &Vector2<f64>| Vector2::new(l.x * s.length_scale, l.y * s.width_scale);
        for i in 0..n {
            for j in (i + 1)..n {
                let d = (target(&self.model.nominal_feet[i]) - target(&self.model.nominal_feet[j]))
                    .norm();
                if d <= self.model.min_distance(i, j) || d >= self.model.max_distance(i, j) {
                    self.reactions.stance_rejected = true;
                    return;
                }
            }
        }
        self.stance = *s;
    }

    fn stance_target(&self, i: usize) -> Vector2<f64> {
        let l = self.model.nominal_feet[i];
        Vector2::new(
            l.x * self.stance.length_scale,
            l.y * self.stance.width_scale,
        )
    }

    fn quiescent(&self) -> bool {
        self.xi.speed(self.rho) < REST_SPEED
            && self.legs.iter().all(|l| !l.swing && !l.rolling_back)
    }

    fn enter(&mut self, mode: MotionMode, t: f64) {
        self.active = mode;
        self.barrier = false;
        self.look.valid = false;
        let pose = self.pose;
        let n = self.model.n_legs();
        let period = self.settings.swing_time + self.settings.stance_time;
        self.gait_t0 = t + self.settings.gait_start_delay;
        for (i, leg) in self.legs.iter_mut().enumerate() {
            leg.l = pose.inverse_transform(&leg.pos.xy());
            leg.l_dot = Vector2::zeros();
            leg.xy_lo = leg.pos.xy();
            leg.xy_to = leg.pos.xy();
            leg.rolling_back = false;
            let k = self
                .model
                .lift_sequence
                .iter()
                .position(|&j| j == i)
                .unwrap_or(i);
            leg.next_lift = self.gait_t0 + period * k as f64 / n as f64;
        }
    }

    // ---------------------------------------------------------------------------------------
    // Driving, hybrid crossing and stop (paper Eqs. 4, 7, 8).

    fn accel_lambda(&self, dir: &Twist, lin: f64) -> f64 {
        let v = (dir.vx * dir.vx + dir.vy * dir.vy).sqrt();
        let ang = lin * self.model.max_angular_acceleration / self.model.max_linear_acceleration;
        let a = if v > 1e-9 { lin / v } else { f64::INFINITY };
        let b = if dir.omega.abs() > 1e-9 {
            ang / dir.omega.abs()
        } else {
            f64::INFINITY
        };
        a.min(b)
    }

    fn rolling_step(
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
            let e = tgt - leg.l;
            let dist = e.norm();
            let v_des = if dist > 1e-9 {
                e * (vmax.min((2.0 * amax * dist).sqrt()) / dist)
            } else {
                Vector2::zeros()
            };
            let dv = v_des - leg.l_dot;
            let dvn = dv.norm();
            leg.l_dot += if dvn > amax * h {
                dv * (amax * h / dvn)
            } else {
                dv
            };
            let step = leg.l_dot * h;
            if step.norm() >= dist {
                // Arrive; the rate handed on is that of this last step.
                leg.l_dot = if h > 0.0 { e / h } else { Vector2::zeros() };
                leg.l = tgt;
            } else {
                leg.l += step;
            }
            self.offsets[i] = leg.l;
        }

        // Look-ahead.
        let need_look = !terrain.is_empty() || self.legs.iter().any(|l| l.swing);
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
                let ready = if leg.swing {
                    if leg.cleared {
                        continue;
                    }
                    let extra = if g.apex > leg.planned_top() + APEX_RAISE_MIN {
                        lift_time(g.apex - leg.planned_top(), self.model.max_vertical_speed)
                    } else {
                        0.0
                    };
                    (leg.moves_end() - t).max(0.0) + extra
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
                        if other.swing {
                            // Already past its conflict: its landing time, then the support gap.
                            let rem = if other.descending {
                                other.t_td - t
                            } else {
                                lift_time(
                                    other.planned_top() - other.land_z,
                                    self.model.max_vertical_speed,
                                )
                            };
                            if !self.may_overlap(i, j) {
                                wait = f64::max(wait, rem.max(0.0) + gap);
                                hold = f64::max(hold, rem.max(0.0) + line_gap);
                                if other.descending {
                                    // (landing where it is: the robot need not drive on)
                                    landed_hold = f64::max(landed_hold, rem.max(0.0) + line_gap);
                                }
                            }
                        } else if !self.may_overlap(i, j) && other.t_td > 0.0 {
                            // Landed a moment ago: the rest of the support gap.
                            wait = f64::max(wait, gap - (t - other.t_td));
                            hold = f64::max(hold, line_gap - (t - other.t_td));
                            landed_hold = f64::max(landed_hold, line_gap - (t - other.t_td));
                        }
                        continue;
                    };
                    // Only legs that meet their conflict first.
                    if go.start > g.start || self.may_overlap(i, j) {
                        continue;
                    }
                    let rem = if other.descending {
                        (other.t_td - t).max(0.0)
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
                if !leg.swing {
                    hold = hold.max(self.notice_left(i, t, d, lam_a));
                }
                if !leg.swing && hold > 1e-9 {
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
                if leg.swing && leg.descending {
                    let path = &self.look.legs[i];
                    let st = path.stretches[path.index_at(tau)];
                    if !st.is_conflict() && st.end.is_finite() {
                        let rem = (leg.t_td - t).max(1e-6);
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
            let q = self.pose.transform(&leg.l);
            let v = point_velocity(self.pose.theta, &self.xi, &leg.l, &leg.l_dot);
            let (z, vz) = if leg.swing {
                leg.swing_z(t)
            } else {
                (leg.support_z, 0.0)
            };
            leg.pos = Vector3::new(q.x, q.y, z);
            leg.vel = Vector3::new(v.x, v.y, vz);
        }
        self.steer(h, &target, true);
    }

    /// Whether a swing in the air must finish before the robot stops: its foot is over its
    /// obstacle or past it, or the robot cannot stop (at the braking limit, with the stop margin)
    /// before the foot meets it. Other swings land where they are when the robot stops.
    fn swing_committed(&self) -> bool {
        if !self.look.valid {
            return false;
        }
        let tau = self.sigma - self.look.sigma0;
        let lam = self.xi.speed(self.rho);
        let brake = self.accel_lambda(&self.dir, self.model.max_braking_deceleration);
        let stopping = lam * lam / (2.0 * brake);
        self.legs.iter().enumerate().any(|(i, leg)| {
            if !leg.swing || leg.descending {
                return false;
            }
            if leg.cleared {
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
    fn notice_left(&self, i: usize, t: f64, d: f64, lam_a: f64) -> f64 {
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

    fn gate_of(&self, i: usize, tau: f64, crossing: bool) -> Option<Gate> {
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
        let from = if leg.swing { leg.z_lo } else { leg.support_z };
        let apex = top.max(from).max(z_after) + self.settings.clearance;
        let crossable = if !crossing && !leg.swing {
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
    fn may_overlap(&self, i: usize, j: usize) -> bool {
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
    fn may_lift(&self, i: usize) -> bool {
        let n = self.legs.len();
        let mut swinging = 0u64;
        for (j, l) in self.legs.iter().enumerate() {
            if l.swing {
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
    fn update_leg_vertical(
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
            if leg.swing && !leg.descending && t >= leg.moves_end() {
                let (z, _) = leg.swing_z(t);
                let land = leg.land_z;
                leg.push_move(
                    t,
                    Move {
                        t0: t,
                        duration: lift_time(z - land, vz).max(1e-3),
                        dz: land - z,
                    },
                );
                leg.descending = true;
                leg.t_td = leg.moves_end();
            }
            if leg.swing && leg.descending && t >= leg.t_td {
                leg.swing = false;
                leg.support_z = leg.land_z;
                leg.n_moves = 0;
                leg.z_folded = 0.0;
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
        if leg.swing {
            if leg.descending {
                if t >= leg.t_td {
                    leg.swing = false;
                    leg.support_z = leg.land_z;
                    leg.n_moves = 0;
                    leg.z_folded = 0.0;
                }
                return;
            }
            if st.is_conflict() {
                leg.cleared = true;
                leg.task.1 = self.look.sigma0 + st.end;
            }
            // Stopping before the obstacle this swing lifted for: land where it is, on the level
            // stretch under the foot (mode changes land swinging legs first).
            if self.stopping && !leg.cleared && t >= leg.moves_end() {
                if let StretchKind::Level { z, .. } = st.kind {
                    let stop_tau = lam_now * lam_now / (2.0 * a_norm.max(1e-9));
                    let ahead = gate.map_or(f64::INFINITY, |g| g.start - tau);
                    if ahead > stop_tau + margin_tau {
                        let top = leg.planned_top();
                        let t_down = lift_time(top - z, vz).max(1e-3);
                        leg.push_move(
                            t,
                            Move {
                                t0: t,
                                duration: t_down,
                                dz: z - top,
                            },
                        );
                        leg.descending = true;
                        leg.t_td = t + t_down;
                        leg.land_z = z;
                        return;
                    }
                }
            }
            // Raise the apex if the conflict ahead (or under) needs it.
            if let StretchKind::Conflict { top, .. } = st.kind {
                let need = top + clearance;
                if need > leg.planned_top() + APEX_RAISE_MIN {
                    let start = leg.moves_end().max(t);
                    let dz = need - leg.planned_top();
                    leg.push_move(
                        t,
                        Move {
                            t0: start,
                            duration: lift_time(dz, vz),
                            dz,
                        },
                    );
                    leg.apex = need;
                }
            } else if let Some(g) = gate {
                if !leg.cleared && g.apex > leg.planned_top() + APEX_RAISE_MIN {
                    let start = leg.moves_end().max(t);
                    let dz = g.apex - leg.planned_top();
                    leg.push_move(
                        t,
                        Move {
                            t0: start,
                            duration: lift_time(dz, vz),
                            dz,
                        },
                    );
                    leg.apex = g.apex;
                }
            }
            // Land once over a level stretch long enough for the descent.
            if let StretchKind::Level { z, .. } = st.kind {
                let nothing_ahead =
                    gate.is_none_or(|g| g.start - tau > lam_now * 2.0 + 4.0 * margin_tau);
                if (leg.cleared || nothing_ahead) && t >= leg.moves_end() {
                    let top = leg.planned_top();
                    let t_down = lift_time(top - z, vz).max(1e-3);
                    let travel = ramp_distance(lam_now, lam_goal, a_norm, t_down + h);
                    if st.end - tau >= travel + margin_tau {
                        leg.push_move(
                            t,
                            Move {
                                t0: t,
                                duration: t_down,
                                dz: z - top,
                            },
                        );
                        leg.descending = true;
                        leg.t_td = t + t_down;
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
            leg.swing = true;
            leg.descending = false;
            leg.cleared = false;
            leg.t_lo = t;
            leg.z_lo = leg.support_z;
            leg.n_moves = 0;
            leg.z_folded = 0.0;
            leg.push_move(
                t,
                Move {
                    t0: t,
                    duration: t_up.max(1e-3),
                    dz: g.apex - leg.support_z,
                },
            );
            leg.apex = g.apex;
            leg.land_z = g.z_after;
            leg.task = (self.look.sigma0 + g.start, self.look.sigma0 + g.end);
        }
    }

    /// Whether moving the virtual centre to `pose` makes a foot touch an obstacle.
    fn would_touch(&self, pose: &Pose2, t: f64, terrain: &Terrain) -> bool {
        let rf = self.footprint;
        for leg in &self.legs {
            let q = pose.transform(&leg.l);
            let z = if leg.swing {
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
                    if pr.level && !leg.swing && d <= -rf && (pr.top - z).abs() < FLAT_TOLERANCE {
                        continue;
                    }
                    // Was it already touching before the move? Then moving away is allowed.
                    let q0 = self.pose.transform(&leg.l);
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
    fn alignment(&self, target: &Twist, lam_target: f64) -> f64 {
        if lam_target <= 1e-12 {
            return 1.0;
        }
        let s = &self.settings;
        let mut worst: f64 = 0.0;
        for leg in &self.legs {
            if leg.swing {
                continue;
            }
            let v = point_velocity(self.pose.theta, target, &leg.l, &Vector2::zeros());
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
    fn steer(&mut self, h: f64, target: &Twist, rolling: bool) {
        let rate = self.model.max_steering_rate;
        let thr = self.settings.steering_speed_threshold;
        let theta = self.pose.theta;
        for leg in self.legs.iter_mut() {
            let v = leg.vel.xy();
            let want = if (rolling || !leg.swing) && v.norm() >= thr {
                Some(v.y.atan2(v.x))
            } else if rolling {
                let vt = point_velocity(theta, target, &leg.l, &Vector2::zeros());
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

    // ---------------------------------------------------------------------------------------
    // Walking (Eqs. 5-6) and moonwalk (Eq. 9).

    fn gait_step(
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
            .min(vz * 0.5 * s.swing_time / super::geometry::SMOOTH_STEP_PEAK_SLOPE);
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
            let leg_swing = self.legs[i].swing;
            if !leg_swing && !self.legs[i].rolling_back && t >= self.legs[i].next_lift - 1e-9 {
                // Anchored to the gait clock, so swings follow one another exactly.
                let t_sched = self.legs[i].next_lift;
                self.legs[i].next_lift += period;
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
                leg.swing = true;
                leg.t_lo = t_sched;
                leg.t_td = t_sched + s.swing_time;
                leg.xy_lo = xy;
                leg.xy_to = to;
                leg.z_lo = leg.support_z;
                leg.land_z = terrain.height_at(to.x, to.y);
                leg.n_moves = 0;
                leg.z_folded = 0.0;
            }
            let leg_swing = self.legs[i].swing;
            if leg_swing {
                if !moon {
                    let t_td = self.legs[i].t_td;
                    let to = foothold(self, t_td);
                    let to = self.eq2_foothold(i, self.legs[i].xy_lo, to);
                    // The landing may move, smoothly (at most the stance speed).
                    let old = self.legs[i].xy_to;
                    let dmax = self.model.max_stance_speed * h;
                    let d = to - old;
                    self.legs[i].xy_to = if d.norm() > dmax {
                        old + d * (dmax / d.norm())
                    } else {
                        to
                    };
                }
                // An obstacle in the way: shorten the step to stop before it.
                let (from, to, z_lo) = (self.legs[i].xy_lo, self.legs[i].xy_to, self.legs[i].z_lo);
                if let Some((u, j)) =
                    terrain.first_obstacle_along(from, to, rf, z_lo + FLAT_TOLERANCE)
                {
                    let len = (to - from).norm();
                    let keep = (u * len - s.stop_margin).max(0.0);
                    self.legs[i].xy_to = if len > 1e-9 {
                        from + (to - from) * (keep / len)
                    } else {
                        from
                    };
                    self.barrier = true;
                    self.reactions.stopped_before_obstacle = Some(ObstacleIssue::ModeDoesNotCross);
                    self.reactions.obstacle = Some(j);
                }
                let leg = &mut self.legs[i];
                let apex = leg.z_lo.max(leg.land_z) + step_h;
                let half = 0.5 * s.swing_time;
                if leg.n_moves == 0 {
                    leg.push_move(
                        t,
                        Move {
                            t0: leg.t_lo,
                            duration: half,
                            dz: apex - leg.z_lo,
                        },
                    );
                    leg.push_move(
                        t,
                        Move {
                            t0: leg.t_lo + half,
                            duration: half,
                            dz: leg.land_z - apex,
                        },
                    );
                    leg.apex = apex;
                }
                // horizontal motion over the first `swing_xy_fraction` of the swing
                let t_xy = s.swing_time * s.swing_xy_fraction;
                let k = ((t - leg.t_lo) / t_xy).clamp(0.0, 1.0);
                let (sk, dsk, _) = smooth_step(k);
                let d = leg.xy_to - leg.xy_lo;
                let (z, vzz) = leg.swing_z(t);
                let xy = leg.xy_lo + d * sk;
                let vxy = d * (dsk / t_xy);
                leg.pos = Vector3::new(xy.x, xy.y, z);
                leg.vel = Vector3::new(vxy.x, vxy.y, vzz);
                if t >= leg.t_td - 1e-9 {
                    leg.swing = false;
                    leg.n_moves = 0;
                    leg.z_folded = 0.0;
                    leg.support_z = leg.land_z;
                    leg.pos = Vector3::new(leg.xy_to.x, leg.xy_to.y, leg.land_z);
                    leg.vel = Vector3::zeros();
                    if moon {
                        leg.rolling_back = true;
                        leg.rb_t0 = t;
                    }
                }
            } else if self.legs[i].rolling_back {
                // Moonwalk support: roll back to the lift-off place over T_sw (Eq. 9).
                let leg = &mut self.legs[i];
                let k = ((t - leg.rb_t0) / s.swing_time).clamp(0.0, 1.0);
                let (sk, dsk, _) = smooth_step(k);
                let d = leg.xy_lo - leg.xy_to;
                let xy = leg.xy_to + d * sk;
                let vxy = d * (dsk / s.swing_time);
                leg.pos = Vector3::new(xy.x, xy.y, leg.support_z);
                leg.vel = Vector3::new(vxy.x, vxy.y, 0.0);
                if k >= 1.0 {
                    leg.rolling_back = false;
                    leg.pos = Vector3::new(leg.xy_lo.x, leg.xy_lo.y, leg.support_z);
                    leg.vel = Vector3::zeros();
                }
            } else {
                let leg = &mut self.legs[i];
                leg.vel = Vector3::zeros();
                leg.pos.z = leg.support_z;
            }
        }
        if winding_down && self.legs.iter().all(|l| !l.swing && !l.rolling_back) {
            self.barrier = false;
        }
        self.steer(h, &Twist::ZERO, false);
    }

    /// The foothold `to` of leg `i`, pulled back toward `from` until it keeps paper Eq. 2 with the
    /// other feet (their current places, or the landing places of swinging ones).
    fn eq2_foothold(&mut self, i: usize, from: Vector2<f64>, to: Vector2<f64>) -> Vector2<f64> {
        let ok = |p: &Vector2<f64>, planner: &Self| {
            planner.legs.iter().enumerate().all(|(j, o)| {
                if j == i {
                    return true;
                }
                let q = if o.swing { o.xy_to } else { o.pos.xy() };
                let d = (p - q).norm();
                d > planner.model.min_distance(i, j) && d < planner.model.max_distance(i, j)
            })
        };
        if ok(&to, self) || !ok(&from, self) {
            return to;
        }
        let (mut good, mut bad) = (0.0, 1.0);
        for _ in 0..20 {
            let m = 0.5 * (good + bad);
            if ok(&(from + (to - from) * m), self) {
                good = m;
            } else {
                bad = m;
            }
        }
        self.reactions.stance_rejected = true;
        from + (to - from) * good
    }

    // ---------------------------------------------------------------------------------------
    // Output, checks and the MPC's contact plan.

    fn write_output(&mut self, terrain: &Terrain) {
        let n = self.legs.len();
        let mut zsum = 0.0;
        let mut swinging = 0u64;
        for (i, leg) in self.legs.iter().enumerate() {
            let f = &mut self.out.feet[i];
            let (c, s) = (leg.heading.cos(), leg.heading.sin());
            let gait_swing =
                leg.swing && matches!(self.active, MotionMode::Walk | MotionMode::Moonwalk);
            *f = FootReference {
                position: leg.pos,
                velocity: leg.vel,
                in_contact: !leg.swing,
                phase: if leg.swing {
                    LegPhase::Swing
                } else {
                    LegPhase::Support
                },
                steering_yaw: leg.heading,
                steering_rate: leg.heading_rate,
                rolling_speed: if gait_swing {
                    0.0
                } else {
                    leg.vel.x * c + leg.vel.y * s
                },
                surface_height: if leg.swing { leg.land_z } else { leg.support_z },
            };
            if leg.swing {
                swinging |= 1 << i;
                let k = ((self.time - leg.t_lo) / (leg.t_td - leg.t_lo).max(1e-6)).clamp(0.0, 1.0);
                zsum += leg.z_lo + (leg.land_z - leg.z_lo) * k;
            } else {
                zsum += leg.support_z;
            }
        }
        let (sn, cs) = self.pose.theta.sin_cos();
        self.out.time = self.time;
        self.out.centre = VirtualCentre {
            position: Vector3::new(self.pose.p.x, self.pose.p.y, zsum / n as f64),
            yaw: self.pose.theta,
            velocity: Vector3::new(
                cs * self.xi.vx - sn * self.xi.vy,
                sn * self.xi.vx + cs * self.xi.vy,
                0.0,
            ),
            yaw_rate: self.xi.omega,
            twist: self.xi,
        };
        let st = &mut self.out.status;
        st.mode = self.active;
        st.requested_mode = self.requested;
        st.n_support = n - swinging.count_ones() as usize;
        st.pattern = classify(&self.model, swinging);
        st.reactions = self.reactions;
        st.kinematics = check_kinematics(&self.model, &self.settings, &self.out.feet, terrain);
    }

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
                    plan.set(0, i, leg.pos, !leg.swing);
                    continue;
                }
                let (p, c) = if gait {
                    self.predict_gait_leg(i, t_abs, period)
                } else {
                    let xy = pose.transform(&leg.l);
                    let (z, c) = self.predict_rolling_z(i, tk, t_abs, lam0, lam1, a_norm, vz);
                    (Vector3::new(xy.x, xy.y, z), c)
                };
                plan.set(k, i, p, c);
            }
        }
        Ok(())
    }

    /// How far (path parameter τ) before the distance of paper Eq. 7 leg `i` lifts: the slack of
    /// [`LINE_LIFT_SLACK_STEPS`] after a run-up, none otherwise.
    fn lift_slack(&self, i: usize) -> f64 {
        if self.run_up[i] {
            LINE_LIFT_SLACK_STEPS * self.look.dtau
        } else {
            0.0
        }
    }

    /// Path distance the robot is predicted to cover in `tk`: the speed ramps from `lam0` to the
    /// governor's `lam1`, and, when a lift's hold holds it short of a gate, on to the commanded
    /// speed once the hold is over.
    fn predicted_distance(&self, lam0: f64, lam1: f64, a: f64, tk: f64) -> f64 {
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
    fn predict_rolling_z(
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
        if leg.swing {
            if leg.descending || t_abs <= leg.moves_end() {
                let (z, _) = leg.swing_z(t_abs);
                if leg.descending && t_abs >= leg.t_td {
                    return (leg.land_z, true);
                }
                if !leg.descending {
                    return (z, false);
                }
                return (z, false);
            }
            // Holding: descent once past the conflict.
            let tau = self.sigma - self.look.sigma0;
            let end = leg.task.1 - self.look.sigma0;
            let t_desc =
                ramp_time(lam0, lam1, a, (end - tau).max(0.0)).max(leg.moves_end() - self.time);
            let top = leg.planned_top();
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

    fn predict_gait_leg(&self, i: usize, t_abs: f64, _period: f64) -> (Vector3<f64>, bool) {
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
                        / super::geometry::SMOOTH_STEP_PEAK_SLOPE,
                );
            let u = (t_abs - t0) / s.swing_time;
            let (a, _, _) = smooth_step(2.0 * u);
            let (b, _, _) = smooth_step(2.0 * u - 1.0);
            z0 + (apex - z0) * a + (z1 - apex) * b
        };
        // The current swing.
        if leg.swing && t_abs < leg.t_td {
            let xy = swing_xy(leg.xy_lo, leg.xy_to, leg.t_lo, xy_fraction);
            return (Vector3::new(xy.x, xy.y, leg.swing_z(t_abs).0), false);
        }
        // Where the foot rests (or rolls back) before its next lift.
        let (mut rest, rb) = if leg.swing {
            (leg.xy_to, moon.then_some((leg.t_td, leg.xy_to, leg.xy_lo)))
        } else if leg.rolling_back {
            (leg.pos.xy(), Some((leg.rb_t0, leg.xy_to, leg.xy_lo)))
        } else {
            (leg.pos.xy(), None)
        };
        if let Some((t0, from, to)) = rb {
            rest = swing_xy(from, to, t0, 1.0);
            if t_abs < leg.next_lift || self.reactions.mode_change_pending {
                return (Vector3::new(rest.x, rest.y, leg.support_z), true);
            }
            rest = to;
        }
        if self.reactions.mode_change_pending || t_abs < leg.next_lift {
            return (Vector3::new(rest.x, rest.y, leg.support_z), true);
        }
        // The next swing (one per leg within any horizon shorter than a period).
        let t_lo = leg.next_lift;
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

/// Whether the legs outside `lifting` (a bit mask) keep feet on both sides of the heading's
/// centre line (nominal feet, heading frame): a support left on one side only (both left legs up,
/// say) is a line along that side, which the CoM cannot reach sideways.
fn supports_straddle(nominal_feet: &[Vector2<f64>], lifting: u64) -> bool {
    let (mut left, mut right) = (false, false);
    for (j, f) in nominal_feet.iter().enumerate() {
        if lifting & (1 << j) == 0 {
            left |= f.y > 1e-6;
            right |= f.y < -1e-6;
        }
    }
    left && right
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

fn is_rolling(m: MotionMode) -> bool {
    matches!(
        m,
        MotionMode::Drive | MotionMode::HybridCrossing | MotionMode::Stop
    )
}

fn rate_limit(cur: &Twist, goal: &Twist, dv: f64, dw: f64) -> Twist {
    let ex = goal.vx - cur.vx;
    let ey = goal.vy - cur.vy;
    let ew = goal.omega - cur.omega;
    let ev = (ex * ex + ey * ey).sqrt();
    let mut k: f64 = 1.0;
    if ev > dv {
        k = k.min(dv / ev);
    }
    if ew.abs() > dw {
        k = k.min(dw / ew.abs());
    }
    Twist::new(cur.vx + k * ex, cur.vy + k * ey, cur.omega + k * ew)
}

/// Crossing pattern of a set of swinging legs (bit mask), from the legs' nominal places: same
/// side (sign of y) is pace-like, same end (sign of x) bounding-like (paper Fig. 3).
pub(crate) fn classify(model: &PlannerModel, swinging: u64) -> CrossingPattern {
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

/// Checks paper Eq. 2 on every pair of feet and Eq. 3 on every supporting foot.
pub fn check_kinematics(
    model: &PlannerModel,
    settings: &PlannerSettings,
    feet: &[FootReference],
    terrain: &Terrain,
) -> KinematicCheck {
    let mut out = KinematicCheck::default();
    let n = feet.len();
    'eq2: for i in 0..n {
        for j in (i + 1)..n {
            let d = (feet[i].position - feet[j].position).norm();
            if d <= model.min_distance(i, j) || d >= model.max_distance(i, j) {
                out.eq2_violation = Some((i, j));
                break 'eq2;
            }
        }
    }
    for (i, f) in feet.iter().enumerate() {
        if f.in_contact {
            let z = terrain.height_at(f.position.x, f.position.y);
            if (z - f.position.z).abs() > settings.surface_tolerance {
                out.eq3_violation = Some(i);
                break;
            }
        }
    }
    out
}

#[cfg(test)]
#[path = "planner_tests.rs"]
mod tests;
