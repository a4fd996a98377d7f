//! The main job (`hylo run`, issue 7): a scenario run closed loop in MuJoCo (paper Sec. IV), its
//! trace, checks and figures.
//!
//! [`run_scenario`] builds the [`ClosedLoop`] (physics at 1 kHz, controller at 200 Hz, state
//! estimator, perception) for Pholus, plays the scenario's command timeline, and records per
//! control tick the three curves of paper Fig. 6 for the CoM and every wheel hub: *planned*
//! (the MPC's CoM and the planner's hubs, the IK's targets), *IK* (forward kinematics of the IK's
//! configuration) and *measured* (the simulator's ground truth). [`ScenarioResult`] then holds
//! every figure and check; [`output`] writes CSV, plots and `summary.json`.

mod capture;
pub mod output;
pub use crate::scenario::checks;
pub use capture::{ReplayCapture, ReplayFrame, ReplayScene, ReplaySettings, SupportSample};

use crate::robots::{load_robot, RobotChoice, RobotFileError};
use crate::scenario::disturbances::{PushPhase, PushSpec, PushStart, INTO_SWING, ROLLING_SPEED};
use crate::scenario::{Scenario, ScenarioError};
use checks::{CheckOutcome, Checks};
use hylo_locomotion::controller::{ControlMode, ControllerFault, ControllerSettings};
use hylo_locomotion::description::ResolvedDescription;
use hylo_locomotion::footstep::GaitGraph;
use hylo_robot::{Kinematics, PholusModel, Placements};
use hylo_sim::{ClosedLoop, ClosedLoopSettings, ContactPartner, ObstacleFace, StateSource};
use nalgebra::Vector3;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The project's Pholus URDF.
pub fn pholus_urdf() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("robot/urdf/pholus.urdf")
}

/// Why a run could not be made (a failed check is not an error: it is in the result).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The scenario file.
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// The robot description or a settings file.
    #[error("{file}: {message}")]
    File {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// The robot's description or URDF.
    #[error(transparent)]
    Robot(#[from] RobotFileError),
    /// The closed loop refused its set-up or a step.
    #[error("closed loop: {0}")]
    ClosedLoop(#[from] hylo_sim::ClosedLoopError),
}

/// How to run.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// The controller's settings (Table I weights, gains, MPC, planner, rate).
    pub controller: ControllerSettings,
    /// Physics, estimator, perception.
    pub closed_loop: ClosedLoopSettings,
    /// Disturbances over the scenario's `[disturbances]` (`hylo run --disturbances`, the
    /// disturbance set); `None`: the scenario's.
    pub disturbances: Option<crate::scenario::disturbances::Disturbances>,
    /// The robot; `None`: the scenario's `robot`, else Pholus ([`robot_for`]).
    pub robot: Option<RobotChoice>,
    /// Called with the fraction done, now and then.
    pub progress: Option<fn(&str, f64)>,
    /// The perception's sensing range (m), over the scenario's `sensing_range`; `None`: the
    /// scenario's, else `closed_loop.perception.range`.
    pub sensing_range: Option<f64>,
    /// Capture a 3D replay ([`ScenarioResult::replay`]; written by `hylo::replay` with the
    /// `rerun` feature); `None`: no capture.
    pub replay: Option<ReplaySettings>,
}

/// Reads a controller settings TOML file (fields of [`ControllerSettings`], documented defaults
/// for everything absent).
///
/// # Errors
/// [`RunError::File`] naming the file, and toml's line and field.
pub fn load_controller_settings(path: &Path) -> Result<ControllerSettings, RunError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| RunError::File {
        file: file.clone(),
        message: e.to_string(),
    })?;
    let s: ControllerSettings = toml::from_str(&text).map_err(|e| RunError::File {
        file: file.clone(),
        message: e.to_string(),
    })?;
    s.validate().map_err(|e| RunError::File {
        file,
        message: e.to_string(),
    })?;
    Ok(s)
}

/// One recorded control tick.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub time: f64,
    /// CoM: planned, IK, measured (m).
    pub com: [Vector3<f64>; 3],
    /// Per leg, wheel hub: planned, IK, measured (m).
    pub hubs: Vec<[Vector3<f64>; 3]>,
    /// Per leg, whether the plan has it supporting.
    pub support: Vec<bool>,
    /// Pelvis roll, pitch (rad), measured.
    pub roll_pitch: [f64; 2],
    /// Pelvis height above the ground (m), measured.
    pub base_height: f64,
    /// Estimated minus true base position (m).
    pub estimator_error: Vector3<f64>,
    /// Per leg, slip along and across the wheel (m/s), when the wheel is loaded; NaN otherwise.
    pub slip: Vec<[f64; 2]>,
    /// Per leg, the wheel's normal force (N).
    pub normal_force: Vec<f64>,
    /// The tick ended in a fault.
    pub fault: bool,
    /// The line-support balance's extra rolling speed across its segment (m/s), on ticks it
    /// acted (two wheels carrying the robot); NaN otherwise.
    pub balance_speed: f64,
    /// Pelvis (floating base) position (m), measured.
    pub base: Vector3<f64>,
}

/// RMS tracking errors (m) between the three curves of paper Fig. 6.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Tracking {
    /// IK vs planned.
    pub ik_vs_planned: f64,
    /// Measured vs planned.
    pub measured_vs_planned: f64,
    /// Measured vs IK.
    pub measured_vs_ik: f64,
}

/// Wheel slip statistics over the loaded wheels (m/s).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SlipFigures {
    /// RMS slip along the rolling direction.
    pub longitudinal_rms: f64,
    /// Largest |slip| along it.
    pub longitudinal_max: f64,
    /// RMS slip across the wheel.
    pub lateral_rms: f64,
    /// Largest |slip| across.
    pub lateral_max: f64,
}

/// Every figure of a run.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Figures {
    /// CoM tracking.
    pub com: Tracking,
    /// Wheel hub tracking over all legs.
    pub hubs: Tracking,
    /// Wheel hub tracking per leg (leg order).
    pub hubs_per_leg: Vec<Tracking>,
    /// Largest |roll| or |pitch| (deg).
    pub max_tilt_deg: f64,
    /// Lowest and highest pelvis height (m).
    pub base_height_range: [f64; 2],
    /// Pelvis height at the start (m): the robot standing at home.
    pub start_base_height: f64,
    /// Final base position (m).
    pub final_base: [f64; 3],
    /// Base displacement start to end (m).
    pub displacement: f64,
    /// Wheel slip.
    pub slip: SlipFigures,
    /// Estimator: final and largest horizontal error, largest vertical error (m).
    pub estimator_drift_final: f64,
    /// Largest horizontal estimator error (m).
    pub estimator_drift_max: f64,
    /// Largest vertical estimator error (m).
    pub estimator_height_error_max: f64,
    /// Ticks with a forbidden robot–obstacle contact.
    pub obstacle_contact_ticks: usize,
    /// First forbidden contact, described.
    pub first_obstacle_contact: Option<String>,
    /// Faulted controller ticks.
    pub fault_ticks: usize,
    /// First fault, described.
    pub first_fault: Option<String>,
    /// Ticks the IK solved its relaxed fallback.
    pub relaxed_ik_ticks: usize,
    /// Ticks the line-support balance acted (two wheels carrying the robot).
    pub balance_ticks: usize,
    /// Lift-offs per leg.
    pub swings: Vec<usize>,
    /// Crossing patterns the planner used.
    pub patterns: Vec<String>,
    /// Simulated time (s).
    pub sim_time: f64,
    /// Wall-clock time (s).
    pub wall_time: f64,
    /// Simulated seconds per wall-clock second.
    pub real_time_factor: f64,
    /// Wall-clock milliseconds per simulated second.
    pub ms_per_sim_second: f64,
    /// Mean controller tick time (µs), measured in the loop.
    pub mean_tick_us: f64,
    /// Why and when the run ended before the scenario's duration (the robot fell), if it did.
    pub cut_short: Option<String>,
    /// Each obstacle the planner refused to cross, with the reason, when first reported.
    pub refusals: Vec<String>,
    /// The refusal in force at the end of the run (stopped before an obstacle), if any; a `stop`
    /// command after it keeps it in force.
    pub final_refusal: Option<String>,
    /// The pushes applied, when and how hard (a push whose phase never came is not listed).
    pub pushes: Vec<String>,
    /// Measured horizontal speed of the base at the end (m/s).
    pub final_speed: f64,
    /// Per leg, whether the plan has the wheel supporting at the end.
    pub final_support: Vec<bool>,
    /// Per leg, the wheel's normal force at the end (N).
    pub final_wheel_load: Vec<f64>,
    /// When the base first stood beyond every `end_past` and `reach_past` line of the checks
    /// (s), if it did.
    pub time_past: Option<f64>,
    /// Per `reach_past` line of the checks, the farthest the base stood beyond it (m).
    pub reached_beyond: Vec<f64>,
}

/// Records the base's progress past the checks' `end_past` and `reach_past` lines at time `t`:
/// the farthest beyond each `reach_past` line, and the first time past all of them.
fn track_progress(figures: &mut Figures, checks: &Checks, base: [f64; 2], t: f64) {
    figures
        .reached_beyond
        .resize(checks.reach_past.len(), f64::NEG_INFINITY);
    for (far, e) in figures.reached_beyond.iter_mut().zip(&checks.reach_past) {
        *far = far.max(e.beyond(base));
    }
    let mut lines = checks.end_past.iter().chain(&checks.reach_past).peekable();
    if figures.time_past.is_none()
        && lines.peek().is_some()
        && lines.all(|e| e.beyond(base) >= e.distance)
    {
        figures.time_past = Some(t);
    }
}

/// The scenario's pushes, started when their time or phase comes ([`PushStart`]).
struct PushSchedule {
    pending: Vec<PushSpec>,
    /// When the first lift-off happened, the first rolling tick, the first line support.
    first_swing: Option<f64>,
    rolling: bool,
    line_support: bool,
}

impl PushSchedule {
    fn new(pushes: &[PushSpec]) -> Self {
        Self {
            pending: pushes.to_vec(),
            first_swing: None,
            rolling: false,
            line_support: false,
        }
    }

    /// Records this tick's phase: a lift-off, rolling, a line support.
    fn observe(
        &mut self,
        t: f64,
        report: &hylo_locomotion::controller::TickReport,
        targets: &hylo_locomotion::wbik::IkTargets,
    ) {
        if self.first_swing.is_none() && targets.feet.iter().any(|f| !f.support) {
            self.first_swing = Some(t);
        }
        let all_down = targets.feet.iter().all(|f| f.support);
        let speed = targets.com_velocity.xy().norm();
        self.rolling |= all_down && speed >= ROLLING_SPEED;
        self.line_support |= report.balance.is_some();
    }

    /// The pushes that start at `t` (force, duration), removed from the schedule.
    fn due(&mut self, t: f64) -> Vec<(Vector3<f64>, f64)> {
        let (first_swing, rolling, line) = (self.first_swing, self.rolling, self.line_support);
        let starts = |p: &PushSpec| match p.at {
            PushStart::Time(t0) => t + 1e-9 >= t0,
            PushStart::Phase(PushPhase::Rolling) => rolling,
            PushStart::Phase(PushPhase::Swing) => {
                first_swing.is_some_and(|t0| t >= t0 + INTO_SWING)
            }
            PushStart::Phase(PushPhase::LineSupport) => line,
        };
        let mut out = Vec::new();
        self.pending.retain(|p| {
            let go = starts(p);
            if go {
                out.push((Vector3::from(p.force), p.duration));
            }
            !go
        });
        out
    }
}

/// How long a run goes on after the controller detected a fall (s), to record it.
const AFTER_FALL: f64 = 0.5;

/// A tilt (rad) past which the run ends even without the controller's fall detection: the robot
/// is on its side.
const ON_ITS_SIDE: f64 = 1.047;

/// Least normal force (N) for a wheel to count as carrying load (its slip measured, loaded at the
/// end of a run, in contact in a replay).
pub const LOADED_WHEEL: f64 = 5.0;

/// The refusal a planner status reports, described.
fn refusal_text(status: &hylo_locomotion::footstep::PlannerStatus) -> Option<String> {
    let issue = status.reactions.stopped_before_obstacle?;
    let obstacle = status
        .reactions
        .obstacle
        .map_or_else(|| "an obstacle".to_owned(), |k| format!("obstacle {k}"));
    Some(format!("{obstacle}: {}", issue.describe()))
}

/// A finished run.
pub struct ScenarioResult {
    /// The scenario.
    pub scenario: Scenario,
    /// Leg names, leg order.
    pub legs: Vec<String>,
    /// The trace.
    pub samples: Vec<Sample>,
    /// The extended gait graph of the controller's plan (paper Fig. 2).
    pub gait_graph: GaitGraph,
    /// The figures.
    pub figures: Figures,
    /// The checks.
    pub checks: Vec<CheckOutcome>,
    /// The 3D replay's capture, when [`RunOptions::replay`] asked for one.
    pub replay: Option<ReplayCapture>,
}

impl ScenarioResult {
    /// Whether every check holds.
    pub fn passed(&self) -> bool {
        self.checks.iter().all(|c| c.passed)
    }
}

/// The robot a run drives: `options.robot` when it names one, else the scenario's `robot`
/// (relative to the scenario file), else Pholus.
///
/// # Errors
/// [`RunError::File`] for a robot name that is neither shipped nor a description file.
pub fn robot_for(scenario: &Scenario, options: &RunOptions) -> Result<RobotChoice, RunError> {
    if let Some(robot) = &options.robot {
        return Ok(robot.clone());
    }
    match scenario.robot() {
        Some(name) => Ok(RobotChoice::named(name, &scenario.directory(), None)?),
        None => Ok(RobotChoice::Pholus),
    }
}

/// Runs `scenario` closed loop on the robot of [`robot_for`].
///
/// # Errors
/// [`RunError`] when a file or the set-up is refused; failed checks are in the result.
pub fn run_scenario(scenario: &Scenario, options: &RunOptions) -> Result<ScenarioResult, RunError> {
    match robot_for(scenario, options)? {
        RobotChoice::Pholus => {
            let description =
                crate::open_loop::pholus_description().map_err(|message| RunError::File {
                    file: "robot/urdf/pholus.toml".into(),
                    message,
                })?;
            run_on(PholusModel, description, &pholus_urdf(), scenario, options)
        }
        RobotChoice::Described { description, urdf } => {
            let robot = load_robot(&description, urdf.as_deref())?;
            run_on(
                robot.model,
                robot.description,
                &robot.urdf,
                scenario,
                options,
            )
        }
    }
}

/// Runs `scenario` closed loop on the robot of kinematics `kin`, description `description` and
/// URDF `urdf` (the simulator's model).
fn run_on<K: Kinematics + Clone>(
    kin: K,
    description: ResolvedDescription,
    urdf: &Path,
    scenario: &Scenario,
    options: &RunOptions,
) -> Result<ScenarioResult, RunError> {
    let checks = scenario.checks();
    let terrain = scenario.build_terrain()?;
    let mut ws = kin.new_workspace();
    let fk_model = kin.clone();
    let legs: Vec<String> = description.legs.iter().map(|l| l.name.clone()).collect();
    let hub_frames: Vec<_> = description.legs.iter().map(|l| l.hub).collect();
    let wheel_joints: Vec<_> = description.legs.iter().map(|l| l.wheel).collect();
    let mut controller_settings = options.controller.clone();
    controller_settings.planner = scenario.planner_settings_over(&controller_settings.planner);
    let start = (scenario.start.x, scenario.start.y, scenario.start.yaw);
    let mut cl_settings = options.closed_loop.clone();
    if let Some(r) = options.sensing_range.or(scenario.sensing_range()) {
        cl_settings.perception.range = r;
    }
    let disturbances = options
        .disturbances
        .as_ref()
        .unwrap_or(&scenario.disturbances);
    disturbances.apply(&mut cl_settings);
    let mut pushes = PushSchedule::new(&disturbances.pushes);
    let mut cl = ClosedLoop::new(
        urdf,
        kin,
        description,
        controller_settings,
        &terrain,
        start,
        cl_settings,
    )?;
    let n_legs = legs.len();
    // Sim wheel index of each leg.
    let wheel_of_leg: Vec<Option<usize>> = wheel_joints
        .iter()
        .map(|j| (0..cl.sim().wheel_count()).find(|&w| cl.sim().wheel_joint(w) == j.index()))
        .collect();
    let mut gait_graph = GaitGraph::for_model(cl.controller().planner().model());
    let dt = cl.control_dt();
    let ticks = (scenario.duration() / dt).round() as usize;
    let mut samples = Vec::with_capacity(ticks);
    let mut figures = Figures::default();
    let start_base = cl.sim().ground_truth().q[..3].to_vec();
    let ground = terrain.ground_height();
    let wall = std::time::Instant::now();
    let mut tick_time = 0.0;
    let mut fall_at: Option<f64> = None;
    let mut replay = options
        .replay
        .map(|r| ReplayCapture::new(&mut cl, &r, ground, ticks));
    for k in 0..ticks {
        let t = k as f64 * dt;
        let command = scenario.control_command_at(t);
        for (force, duration) in pushes.due(t) {
            cl.push(force, duration)?;
            figures.pushes.push(format!(
                "t = {t:.3} s: ({:.0}, {:.0}, {:.0}) N for {duration} s",
                force.x, force.y, force.z
            ));
        }
        let t0 = std::time::Instant::now();
        let report = cl.step(&command)?.clone();
        pushes.observe(t, &report, cl.controller().ik_targets());
        tick_time += t0.elapsed().as_secs_f64();
        gait_graph.record(cl.controller().planner().output());
        if let Some(ik) = report.ik {
            if ik.relaxed {
                figures.relaxed_ik_ticks += 1;
            }
        }
        if report.balance.is_some() {
            figures.balance_ticks += 1;
        }
        if let Some(f) = &report.fault {
            figures.fault_ticks += 1;
            if figures.first_fault.is_none() {
                figures.first_fault = Some(format!("t = {t:.3} s: {f}"));
            }
            if matches!(f, ControllerFault::Fall { .. }) && fall_at.is_none() {
                fall_at = Some(t);
                figures.cut_short = Some(format!(
                    "t = {t:.3} s: the controller detected a fall ({f})"
                ));
            }
        }
        let refusal = report.planner.as_ref().and_then(refusal_text);
        if let Some(text) = &refusal {
            if !figures.refusals.iter().any(|r| r.ends_with(text.as_str())) {
                figures.refusals.push(format!("t = {t:.3} s: {text}"));
            }
        }
        // A `stop` command after a refusal leaves the robot where the refusal stopped it: the
        // refusal stays in force (the planner, commanded to stand, reports none).
        if refusal.is_some() || command.mode != ControlMode::Stop {
            figures.final_refusal = refusal;
        }
        // Planned and IK curves.
        let targets = cl.controller().ik_targets().clone();
        let q_ik = cl.controller().commanded_configuration().to_vec();
        let fk = fk_model
            .forward_kinematics(&mut ws, &q_ik)
            .map_err(|e| RunError::File {
                file: "IK configuration".into(),
                message: e.to_string(),
            })?;
        let ik_com = fk.com();
        let ik_hubs: Vec<Vector3<f64>> = hub_frames
            .iter()
            .map(|&f| fk.frame_pose(f).translation.vector)
            .collect();
        let gt = cl.sim().ground_truth().clone();
        let est = cl.estimate().q[..3].to_vec();
        track_progress(&mut figures, &checks, [gt.q[0], gt.q[1]], t);

        let wheels = cl.sim().wheels().to_vec();
        let (roll, pitch, _) = gt.base.rotation.euler_angles();
        let hubs = (0..n_legs)
            .map(|i| {
                let meas =
                    wheel_of_leg[i].map_or(Vector3::repeat(f64::NAN), |w| gt.wheel_centers[w]);
                [targets.feet[i].position, ik_hubs[i], meas]
            })
            .collect();
        let slip = (0..n_legs)
            .map(|i| match wheel_of_leg[i].map(|w| wheels[w]) {
                Some(w) if w.in_contact && w.normal_force > LOADED_WHEEL => {
                    [w.slip_longitudinal, w.slip_lateral]
                }
                _ => [f64::NAN; 2],
            })
            .collect();
        // Forbidden contacts: anything of the robot on an obstacle but a wheel on a top face.
        let forbidden = cl
            .sim()
            .contacts()
            .iter()
            .copied()
            .find(|c| match c.partner {
                ContactPartner::Obstacle { face, .. } => {
                    !(c.wheel.is_some() && face == ObstacleFace::Top)
                }
                _ => false,
            });
        if let Some(c) = forbidden {
            figures.obstacle_contact_ticks += 1;
            if figures.first_obstacle_contact.is_none() {
                let d = cl.sim().describe(&c);
                figures.first_obstacle_contact = Some(format!("t = {t:.3} s: {d}"));
            }
        }
        samples.push(Sample {
            time: cl.time(),
            com: [targets.com_position, ik_com, gt.com],
            hubs,
            support: targets.feet.iter().map(|f| f.support).collect(),
            roll_pitch: [roll, pitch],
            base_height: gt.q[2] - ground,
            estimator_error: Vector3::new(est[0] - gt.q[0], est[1] - gt.q[1], est[2] - gt.q[2]),
            slip,
            normal_force: (0..n_legs)
                .map(|i| wheel_of_leg[i].map_or(f64::NAN, |w| wheels[w].normal_force))
                .collect(),
            fault: report.fault.is_some(),
            balance_speed: report.balance.map_or(f64::NAN, |b| b.speed),
            base: Vector3::new(gt.q[0], gt.q[1], gt.q[2]),
        });
        if let Some(r) = replay.as_mut() {
            r.observe(k, &mut cl);
        }
        if let Some(p) = options.progress {
            if k % 200 == 0 || k + 1 == ticks {
                p(&scenario.name, (k + 1) as f64 / ticks as f64);
            }
        }
        // A fall ends the run (shortly after the controller detects it, or when the robot is on
        // its side): the rest would be noise.
        let tilt = roll.abs().max(pitch.abs());
        if tilt > ON_ITS_SIDE && figures.cut_short.is_none() {
            figures.cut_short = Some(format!(
                "t = {t:.3} s: the robot is on its side (tilt {:.0}°)",
                tilt.to_degrees()
            ));
        }
        if tilt > ON_ITS_SIDE || fall_at.is_some_and(|t0| t >= t0 + AFTER_FALL) {
            break;
        }
    }
    if let Some(last) = samples.last() {
        figures.final_support = last.support.clone();
        figures.final_wheel_load = last.normal_force.clone();
    }
    figures.final_speed = cl.sim().ground_truth().v[..2]
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt();
    let wall_time = wall.elapsed().as_secs_f64();
    let gt = cl.sim().ground_truth().clone();
    summarise(
        &mut figures,
        &samples,
        &gait_graph,
        &start_base,
        &gt.q[..3],
        wall_time,
        tick_time,
    );
    let checks = evaluate(&checks, &figures);
    Ok(ScenarioResult {
        scenario: scenario.clone(),
        legs,
        samples,
        gait_graph,
        figures,
        checks,
        replay,
    })
}

fn rms(sum_sq: f64, n: usize) -> f64 {
    if n == 0 {
        0.0
    } else {
        (sum_sq / n as f64).sqrt()
    }
}

fn tracking<'a>(curves: impl Iterator<Item = &'a [Vector3<f64>; 3]>) -> Tracking {
    let (mut a, mut b, mut c, mut n) = (0.0, 0.0, 0.0, 0);
    for [p, ik, m] in curves {
        if !m.iter().all(|v| v.is_finite()) {
            continue;
        }
        a += (ik - p).norm_squared();
        b += (m - p).norm_squared();
        c += (m - ik).norm_squared();
        n += 1;
    }
    Tracking {
        ik_vs_planned: rms(a, n),
        measured_vs_planned: rms(b, n),
        measured_vs_ik: rms(c, n),
    }
}

fn summarise(
    f: &mut Figures,
    samples: &[Sample],
    graph: &GaitGraph,
    start: &[f64],
    end: &[f64],
    wall_time: f64,
    tick_time: f64,
) {
    f.com = tracking(samples.iter().map(|s| &s.com));
    let n_legs = samples.first().map_or(0, |s| s.hubs.len());
    f.hubs = tracking(samples.iter().flat_map(|s| s.hubs.iter()));
    f.hubs_per_leg = (0..n_legs)
        .map(|i| tracking(samples.iter().map(|s| &s.hubs[i])))
        .collect();
    f.max_tilt_deg = samples
        .iter()
        .map(|s| s.roll_pitch[0].abs().max(s.roll_pitch[1].abs()))
        .fold(0.0, f64::max)
        .to_degrees();
    f.start_base_height = samples.first().map_or(0.0, |s| s.base_height);
    f.base_height_range = samples
        .iter()
        .fold([f64::INFINITY, f64::NEG_INFINITY], |r, s| {
            [r[0].min(s.base_height), r[1].max(s.base_height)]
        });
    f.final_base = [end[0], end[1], end[2]];
    f.displacement = ((end[0] - start[0]).powi(2) + (end[1] - start[1]).powi(2)).sqrt();
    let (mut l2, mut lmax, mut a2, mut amax, mut n) = (0.0, 0.0f64, 0.0, 0.0f64, 0);
    for s in samples {
        for [l, a] in &s.slip {
            if l.is_finite() && a.is_finite() {
                l2 += l * l;
                a2 += a * a;
                lmax = lmax.max(l.abs());
                amax = amax.max(a.abs());
                n += 1;
            }
        }
    }
    f.slip = SlipFigures {
        longitudinal_rms: rms(l2, n),
        longitudinal_max: lmax,
        lateral_rms: rms(a2, n),
        lateral_max: amax,
    };
    f.estimator_drift_final = samples
        .last()
        .map_or(0.0, |s| s.estimator_error.xy().norm());
    f.estimator_drift_max = samples
        .iter()
        .map(|s| s.estimator_error.xy().norm())
        .fold(0.0, f64::max);
    f.estimator_height_error_max = samples
        .iter()
        .map(|s| s.estimator_error.z.abs())
        .fold(0.0, f64::max);
    f.swings = (0..graph.leg_names().len())
        .map(|i| graph.swing_count(i))
        .collect();
    f.patterns = graph.patterns().iter().map(|p| format!("{p:?}")).collect();
    f.sim_time = samples.last().map_or(0.0, |s| s.time);
    f.wall_time = wall_time;
    f.real_time_factor = if wall_time > 0.0 {
        f.sim_time / wall_time
    } else {
        0.0
    };
    f.ms_per_sim_second = if f.sim_time > 0.0 {
        1e3 * wall_time / f.sim_time
    } else {
        0.0
    };
    f.mean_tick_us = if samples.is_empty() {
        0.0
    } else {
        1e6 * tick_time / samples.len() as f64
    };
}

fn evaluate(c: &Checks, f: &Figures) -> Vec<CheckOutcome> {
    let [lowest, highest] = c.base_height_band(f.start_base_height);
    let mut out = vec![
        CheckOutcome::at_most(
            "no fall: max |roll|, |pitch| (deg)",
            f.max_tilt_deg,
            c.max_tilt_deg,
        ),
        CheckOutcome::at_least(
            "no fall: lowest pelvis height (m)",
            f.base_height_range[0],
            lowest,
        ),
        CheckOutcome::at_most("highest pelvis height (m)", f.base_height_range[1], highest),
        CheckOutcome::at_most(
            "CoM measured vs planned (m RMS)",
            f.com.measured_vs_planned,
            c.com_rms_max,
        ),
        CheckOutcome::at_most(
            "hubs measured vs planned (m RMS)",
            f.hubs.measured_vs_planned,
            c.hub_rms_max,
        ),
        CheckOutcome::at_most(
            "ticks with a forbidden obstacle contact",
            f.obstacle_contact_ticks as f64,
            c.max_obstacle_contacts as f64,
        ),
        CheckOutcome::at_most(
            "faulted controller ticks",
            f.fault_ticks as f64,
            c.max_faults as f64,
        ),
    ];
    if let Some(x) = c.end_x_min {
        out.push(CheckOutcome::at_least(
            "final base x (m)",
            f.final_base[0],
            x,
        ));
    }
    if let Some(d) = c.max_displacement {
        out.push(CheckOutcome::at_most(
            "base displacement start to end (m)",
            f.displacement,
            d,
        ));
    }
    for e in &c.end_past {
        out.push(CheckOutcome::at_least(
            &format!(
                "final base beyond ({}, {}) along ({}, {}) (m)",
                e.point[0], e.point[1], e.direction[0], e.direction[1]
            ),
            e.beyond([f.final_base[0], f.final_base[1]]),
            e.distance,
        ));
    }
    for (k, e) in c.reach_past.iter().enumerate() {
        let far = f
            .reached_beyond
            .get(k)
            .copied()
            .unwrap_or(f64::NEG_INFINITY);
        out.push(CheckOutcome::at_least(
            &format!(
                "base reached beyond ({}, {}) along ({}, {}) (m)",
                e.point[0], e.point[1], e.direction[0], e.direction[1]
            ),
            far,
            e.distance,
        ));
    }
    if c.end_on_all_wheels {
        let down = f
            .final_support
            .iter()
            .zip(&f.final_wheel_load)
            .filter(|(s, w)| **s && **w >= LOADED_WHEEL)
            .count();
        out.push(CheckOutcome::at_least(
            "wheels down and loaded at the end",
            down as f64,
            f.final_support.len() as f64,
        ));
    }
    out.push(CheckOutcome::at_most(
        "run cut short by a fall",
        f64::from(u8::from(f.cut_short.is_some())),
        0.0,
    ));
    let swings: usize = f.swings.iter().sum();
    if let Some(n) = c.min_swings {
        out.push(CheckOutcome::at_least("lift-offs", swings as f64, n as f64));
    }
    if let Some(n) = c.max_swings {
        out.push(CheckOutcome::at_most("lift-offs", swings as f64, n as f64));
    }
    out
}

/// `ControlMode` names as scenario files spell them.
pub fn mode_name(m: ControlMode) -> &'static str {
    match m {
        ControlMode::Stop => "stop",
        ControlMode::Home => "home",
        ControlMode::Drive => "drive",
        ControlMode::Walk => "walk",
        ControlMode::Moonwalk => "moonwalk",
        ControlMode::HybridCrossing => "hybrid-crossing",
    }
}

/// Keeps the state source name for summaries.
pub fn state_source_name(s: StateSource) -> &'static str {
    match s {
        StateSource::Estimator => "estimator",
        StateSource::GroundTruth => "ground-truth",
    }
}
