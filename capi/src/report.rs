//! One tick's report as a flat C struct: the fault (why the safe command was sent) and each stage's
//! status, copied from the controller's `TickReport`.

use hylo_locomotion::com_mpc::{HardConstraints, SolveStatus, TrajectorySource};
use hylo_locomotion::controller::{ControllerFault, TickReport};
use hylo_locomotion::footstep::{CrossingPattern, MotionMode};

use crate::types::{HyloMode, HyloSolveStatus};

/// Why a tick sent the safe command, for [`HyloTickReport::fault`] (the controller's
/// `ControllerFault`; `hylo_controller_fault_message` gives the full message).
#[repr(u32)]
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum HyloFault {
    /// No fault: the planned command was sent.
    None = 0,
    /// The measured q or v has the wrong length.
    StateDimension = 1,
    /// The measured configuration holds NaN/inf or a bad quaternion.
    State = 2,
    /// The measured velocity holds NaN/inf.
    NonFiniteVelocity = 3,
    /// A measured joint lies beyond its limits.
    JointOutOfRange = 4,
    /// The measured state is older than `max_state_age`, or its time is not finite.
    StaleState = 5,
    /// The command holds NaN/inf.
    NonFiniteCommand = 6,
    /// The planner refused the tick.
    Planner = 7,
    /// The CoM MPC refused the tick.
    Mpc = 8,
    /// The whole-body IK found no solution.
    Ik = 9,
    /// The kinematics refused the IK's own configuration.
    Kinematics = 10,
    /// The computed command was not finite and was replaced by the safe command.
    NonFiniteOutput = 11,
    /// The base tipped past the fall thresholds (tilt and tilt rate from the measured state):
    /// latched until `hylo_controller_reset`; the safe command then also drops the torque
    /// feed-forward.
    Fall = 12,
}

impl HyloFault {
    /// The code of a controller fault (a new fault breaks this match until it gets a code).
    fn of(fault: Option<&ControllerFault>) -> HyloFault {
        match fault {
            None => HyloFault::None,
            Some(ControllerFault::StateDimension { .. }) => HyloFault::StateDimension,
            Some(ControllerFault::State(_)) => HyloFault::State,
            Some(ControllerFault::NonFiniteVelocity { .. }) => HyloFault::NonFiniteVelocity,
            Some(ControllerFault::JointOutOfRange { .. }) => HyloFault::JointOutOfRange,
            Some(ControllerFault::StaleState { .. }) => HyloFault::StaleState,
            Some(ControllerFault::NonFiniteCommand) => HyloFault::NonFiniteCommand,
            Some(ControllerFault::Planner(_)) => HyloFault::Planner,
            Some(ControllerFault::Mpc(_)) => HyloFault::Mpc,
            Some(ControllerFault::Ik(_)) => HyloFault::Ik,
            Some(ControllerFault::Kinematics(_)) => HyloFault::Kinematics,
            Some(ControllerFault::NonFiniteOutput) => HyloFault::NonFiniteOutput,
            Some(ControllerFault::Fall { .. }) => HyloFault::Fall,
        }
    }
}

/// One tick's report (the controller's `TickReport`, flattened). Enumerations are `uint32_t`
/// fields holding the named enum's values. The fields of a stage that did not run this tick are 0
/// and its `*_ran` flag is false.
#[repr(C)]
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct HyloTickReport {
    /// Tick number since the controller was made (the first is 1).
    pub tick: u64,
    /// The controller's time (s).
    pub time: f64,
    /// The mode in force: a [`HyloMode`].
    pub mode: u32,
    /// Why the safe command was sent: a [`HyloFault`], `HYLO_FAULT_NONE` when it was not.
    pub fault: u32,
    /// Whether the controller (re)started from the measured state this tick.
    pub initialised: bool,
    /// Whether the planner ran (paper Sec. II-A).
    pub planner_ran: bool,
    /// The motion mode the planner executes: 0 stop, 1 drive, 2 walk, 3 hybrid crossing,
    /// 4 moonwalk.
    pub planner_mode: u32,
    /// The crossing pattern of the legs swinging now (paper Fig. 3): 0 none, 1 single, 2 pace,
    /// 3 bound, 4 mixed, 5 jump.
    pub crossing_pattern: u32,
    /// Number of supporting legs.
    pub n_support: u32,
    /// Fraction of the (clamped) commanded speed the planner allows now (1 = no slow-down).
    pub speed_scale: f64,
    /// Whether the CoM MPC ran (paper Sec. II-B).
    pub mpc_ran: bool,
    /// The MPC QP's status: a [`HyloSolveStatus`].
    pub mpc_status: u32,
    /// The MPC's hard ZMP constraints: 0 disabled, 1 enforced, 2 dropped for the soft problem.
    pub mpc_hard_constraints: u32,
    /// Where the CoM trajectory came from: 0 this tick's QP, 1 the previous trajectory held,
    /// 2 zero jerk.
    pub mpc_source: u32,
    /// Smallest signed ZMP stability margin over the horizon (m; negative: outside).
    pub mpc_min_margin: f64,
    /// The MPC solver's iterations.
    pub mpc_iterations: u32,
    /// Whether the whole-body IK ran (paper Eq. 14).
    pub ik_ran: bool,
    /// The IK QP's status: a [`HyloSolveStatus`].
    pub ik_status: u32,
    /// Whether the rolling constraints had to be relaxed into weighted tasks.
    pub ik_relaxed: bool,
    /// The IK solver's iterations (both attempts).
    pub ik_iterations: u32,
    /// Largest residual of the active rolling constraints (m/s).
    pub ik_rolling_residual: f64,
    /// Number of supporting wheels (rolling constraints in force).
    pub ik_n_rolling: u32,
    /// Whether the line-support balance ran (two wheels on the ground).
    pub balance_active: bool,
}

impl HyloTickReport {
    /// The flat copy of `r`. Allocation: none.
    pub(crate) fn of(r: &TickReport) -> Self {
        let mut out = HyloTickReport {
            tick: r.tick,
            time: r.time,
            mode: HyloMode::of(r.mode) as u32,
            fault: HyloFault::of(r.fault.as_ref()) as u32,
            initialised: r.initialised,
            balance_active: r.balance.is_some(),
            ..Default::default()
        };
        if let Some(p) = &r.planner {
            out.planner_ran = true;
            out.planner_mode = motion_mode(p.mode);
            out.crossing_pattern = crossing_pattern(p.pattern);
            out.n_support = count(p.n_support);
            out.speed_scale = p.speed_scale;
        }
        if let Some(m) = &r.mpc {
            out.mpc_ran = true;
            out.mpc_status = solve_status(m.status) as u32;
            out.mpc_hard_constraints = match m.hard_constraints {
                HardConstraints::Disabled => 0,
                HardConstraints::Enforced => 1,
                HardConstraints::Dropped(_) => 2,
            };
            out.mpc_source = match m.source {
                TrajectorySource::Solved => 0,
                TrajectorySource::HeldPrevious => 1,
                TrajectorySource::ZeroJerk => 2,
            };
            out.mpc_min_margin = m.min_margin;
            out.mpc_iterations = count(m.iterations);
        }
        if let Some(ik) = &r.ik {
            out.ik_ran = true;
            out.ik_status = solve_status(ik.status) as u32;
            out.ik_relaxed = ik.relaxed;
            out.ik_iterations = count(ik.iterations);
            out.ik_rolling_residual = ik.rolling_residual;
            out.ik_n_rolling = count(ik.n_rolling);
        }
        out
    }
}

/// A count as `uint32_t` (saturating; counts here are iterations and legs).
fn count(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

fn motion_mode(m: MotionMode) -> u32 {
    match m {
        MotionMode::Stop => 0,
        MotionMode::Drive => 1,
        MotionMode::Walk => 2,
        MotionMode::HybridCrossing => 3,
        MotionMode::Moonwalk => 4,
    }
}

fn crossing_pattern(p: CrossingPattern) -> u32 {
    match p {
        CrossingPattern::None => 0,
        CrossingPattern::Single => 1,
        CrossingPattern::Pace => 2,
        CrossingPattern::Bound => 3,
        CrossingPattern::Mixed => 4,
        CrossingPattern::Jump => 5,
    }
}

fn solve_status(s: SolveStatus) -> HyloSolveStatus {
    match s {
        SolveStatus::Unsolved => HyloSolveStatus::Unsolved,
        SolveStatus::Solved => HyloSolveStatus::Solved,
        SolveStatus::SolvedInaccurate => HyloSolveStatus::SolvedInaccurate,
        SolveStatus::PrimalInfeasible => HyloSolveStatus::PrimalInfeasible,
        SolveStatus::DualInfeasible => HyloSolveStatus::DualInfeasible,
        SolveStatus::MaxIterations => HyloSolveStatus::MaxIterations,
        SolveStatus::TimeLimit => HyloSolveStatus::TimeLimit,
        SolveStatus::Cycling => HyloSolveStatus::Cycling,
        SolveStatus::NumericalError => HyloSolveStatus::NumericalError,
    }
}
