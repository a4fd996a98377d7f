//! What happened in one tick: each stage's status and, on a fault, why the safe command was sent.

use hylo_robot::StateError;

use super::command::ControlMode;
use crate::com_mpc::{ComMpcError, HardConstraints, SolveStatus, TrajectorySource};
use crate::footstep::{PlannerError, PlannerStatus};
use crate::wbik::{IkError, IkReport};

/// Why a tick sent the safe command (hold the last safe posture, wheels braking).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControllerFault {
    /// The measured q or v has the wrong length.
    #[error(
        "measured state has q of length {q_len} and v of length {v_len}; expected {nq} and {nv}"
    )]
    StateDimension {
        /// Length of the measured q.
        q_len: usize,
        /// Length of the measured v.
        v_len: usize,
        /// Expected nq.
        nq: usize,
        /// Expected nv.
        nv: usize,
    },
    /// The measured state holds NaN/inf, or a bad quaternion.
    #[error("measured state refused: {0}")]
    State(StateError),
    /// The measured velocity holds NaN/inf at this index.
    #[error("measured velocity v[{index}] is not finite")]
    NonFiniteVelocity {
        /// Index into v.
        index: usize,
    },
    /// A measured joint lies beyond its limits by more than the tolerance.
    #[error("measured joint {joint} at {position} lies outside its limits [{lower}, {upper}]")]
    JointOutOfRange {
        /// Joint index (model joint order).
        joint: usize,
        /// Its measured position.
        position: f64,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// The measured state is older than `max_state_age`, or its time is not finite.
    #[error("measured state is stale: {age} s old")]
    StaleState {
        /// Age relative to the controller's clock (s).
        age: f64,
    },
    /// The command holds NaN/inf.
    #[error("command is not finite")]
    NonFiniteCommand,
    /// The planner refused the tick.
    #[error("planner: {0}")]
    Planner(PlannerError),
    /// The MPC refused the tick.
    #[error("CoM MPC: {0}")]
    Mpc(ComMpcError),
    /// The whole-body IK found no solution.
    #[error("whole-body IK: {0}")]
    Ik(IkError),
    /// The kinematics refused the IK's own configuration (cannot happen unless the robot model is
    /// broken; reported rather than trusted).
    #[error("kinematics: {0}")]
    Kinematics(StateError),
    /// The command came out non-finite and was replaced by the safe command.
    #[error("the computed command was not finite")]
    NonFiniteOutput,
    /// The robot is falling: its estimated tilt, or its tilt and tilt rate, passed the thresholds
    /// of [`FallSettings`](super::FallSettings). Latched until
    /// [`Controller::reset`](super::Controller::reset).
    #[error("fall detected: tilt {:.1}° at {:.2} rad/s", tilt.to_degrees(), tilt_rate)]
    Fall {
        /// Tilt of the base from upright when the fall was detected (rad).
        tilt: f64,
        /// Its rate away from upright (rad/s).
        tilt_rate: f64,
    },
}

/// The MPC's part of the report (paper Sec. II-B).
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct MpcSummary {
    /// The QP's status.
    pub status: SolveStatus,
    /// Whether the hard ZMP constraints were on, dropped, or off.
    pub hard_constraints: HardConstraints,
    /// Where the CoM trajectory came from (this tick's QP, or a fallback).
    pub source: TrajectorySource,
    /// Smallest signed ZMP stability margin over the horizon (m; negative: outside).
    pub min_margin: f64,
    /// Solver iterations.
    pub iterations: usize,
}

/// One tick's report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TickReport {
    /// Tick number since the controller was made.
    pub tick: u64,
    /// The controller's time (s).
    pub time: f64,
    /// The mode in force.
    pub mode: ControlMode,
    /// Why the safe command was sent, if it was.
    pub fault: Option<ControllerFault>,
    /// Whether the controller (re)started from the measured state this tick.
    pub initialised: bool,
    /// The planner's status (paper Sec. II-A): mode, crossing pattern, reactions, Eqs. 2-3.
    pub planner: Option<PlannerStatus>,
    /// The MPC's summary.
    pub mpc: Option<MpcSummary>,
    /// The IK's report.
    pub ik: Option<IkReport>,
    /// The line-support balance, on ticks with two wheels on the ground.
    pub balance: Option<super::BalanceReport>,
}

impl TickReport {
    /// Whether the tick sent a planned command (no fault).
    pub fn is_ok(&self) -> bool {
        self.fault.is_none()
    }
}
