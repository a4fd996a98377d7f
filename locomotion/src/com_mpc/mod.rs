//! The CoM MPC (paper Sec. II-B, Eqs. 11-13): from the planner's contacts over the horizon to a CoM
//! trajectory whose ZMP stays in the support polygon, also while the feet roll.
//!
//! Every control tick (200 Hz to 1 kHz, independent of the knot interval $dt$):
//!
//! 1. the support polygon of every knot `0..=N` is the convex hull of the supporting contacts of the
//!    [`ContactPlan`]; its centroid is the ZMP reference ${}^{ref}\mathbf Z$. With
//!    [`ComMpcSettings::guard_contact_switches`] (default on) the polygon used for the reference and
//!    the hard constraint of knot $k$ keeps only the legs that support at knots $k-1$, $k$ and
//!    $k+1$, so that a foot lifting or landing between two knots does not leave the ZMP of the
//!    interval outside the remaining support. Feet that only roll (a common translation of the
//!    contacts) move the polygon without recomputing its hull, and keep the QP's matrices;
//! 2. the CoM height profile is the nominal height above the mean height of the supporting contacts,
//!    smoothed by a jerk model (it rises when stepping onto a brick and falls when stepping off,
//!    paper Sec. IV-B); with it, $K_k = (C_{z,k} - h_k) / (\ddot C_{z,k} + g)$ is known per knot
//!    (paper Eq. 11; $h_k$ the mean support height, the plane the ZMP is taken on);
//! 3. one QP in the jerks of x and y over the $N$ intervals minimises paper Eq. 13,
//!    $$\alpha \|\dddot{\mathbf C}_{x,y}\|^2 + \beta \|\mathbf Z_{x,y} - {}^{ref}\mathbf Z_{x,y}\|^2,
//!    \quad \mathbf Z = \mathbf P_{zs} \mathbf X^0 + \mathbf P_{zu} \mathbf U,$$
//!    optionally subject to $\mathbf Z_k$ in the support polygon shrunk by a margin at every knot
//!    `1..=N` (a band around a segment or point support); x and y are coupled by the polygon edges.
//!    It is solved by `hylo-solver`, warm-started from the previous tick. If the hard problem is
//!    infeasible (a polygon that collapses under the margin, or the solver fails), the soft problem
//!    is solved instead and the report says so;
//! 4. the CoM reference at the controller's time comes from the jerk model between knots
//!    ([`ComTrajectory::sample`]), not from a linear interpolation.
//!
//! # Sizing the contact plan
//! The plan has $N + 1$ knots (knot 0 at the tick's time, knot $k$ at $t + k\,dt$), one entry per
//! leg, and the model's $dt$: take it from [`ComMpcModel::contact_plan_template`]. Contact points are
//! wheel hub − r·n in the world frame; only supporting legs count.
//!
//! # Cost of a tick
//! Only $\mathbf g$ and the bounds change while the robot drives straight on flat ground. $\mathbf
//! H$ changes when the $K$ profile moves by more than [`ComMpcSettings::k_tolerance`] or a knot
//! gains or loses all support; the constraint matrix changes when an edge direction changes (a foot
//! lifts or lands, the support turns). The report says which happened
//! ([`MpcReport::hessian_updated`], [`MpcReport::constraint_matrix_updated`]).
//!
//! # State feedback
//! See [`StateFeedback`]: by default the horizon starts from the previous plan's prediction at the
//! tick's time (smooth, jitter-free references), and from the measured state on the first tick and
//! whenever the measurement drifts from the prediction beyond the reset thresholds.
//!
//! # Examples
//! ```
//! use hylo_locomotion::com_mpc::{ComMpc, ComMpcRobot, ComMpcSettings, ComState};
//! use nalgebra::Vector3;
//!
//! let robot = ComMpcRobot { n_legs: 4, nominal_height: 0.9 };
//! let mut mpc = ComMpc::new(robot, ComMpcSettings::default()).unwrap();
//! let mut plan = mpc.model().contact_plan_template();
//! let feet = [(0.25, 0.22), (0.25, -0.22), (-0.25, 0.22), (-0.25, -0.22)];
//! for k in 0..plan.n_knots() {
//!     for (leg, (x, y)) in feet.iter().enumerate() {
//!         plan.set(k, leg, Vector3::new(*x, *y, 0.0), true);
//!     }
//! }
//! let com = ComState::at_rest(Vector3::new(0.05, 0.0, 0.9));
//! let out = mpc.step(0.0, &com, &plan).unwrap();
//! assert!(out.report.status.is_usable());
//! let reference = out.trajectory.sample(0.005); // the next 200 Hz tick
//! assert!(reference.state.position.x < 0.05);
//! ```

mod error;
mod model;
mod report;
mod settings;
mod trajectory;
mod workspace;

pub use error::{ComMpcError, ComMpcSetupError};
pub use hylo_solver::{QpSettings, SolveStatus};
pub use model::{ComMpcModel, ComMpcRobot};
pub use report::{
    CapturePoint, DropReason, FeedbackUsed, HardConstraints, MpcReport, TrajectorySource,
};
pub use settings::{ComMpcSettings, SettingsError, StateFeedback, ZmpReference};
pub use trajectory::{ComReference, ComState, ComTrajectory};
pub use workspace::{ComMpcWorkspace, MpcOutput, MpcQp};

use hylo_dynamics::ContactPlan;
use nalgebra::Vector2;

/// One MPC tick at time `time` (s): plans the CoM over the horizon from the CoM state `measured`
/// (world frame) and the contact plan `plan` (knot 0 at `time`), and returns the trajectory and
/// the report, borrowed from the workspace.
///
/// Which state the horizon starts from is the setting [`ComMpcSettings::feedback`].
///
/// # Errors
/// [`ComMpcError`] for a non-finite time, state or plan, a plan not sized for the model, a time
/// earlier than the previous tick's, or a plan without any support; the workspace is then left as
/// it was. A QP that cannot be solved is not an error: see [`MpcReport::status`],
/// [`MpcReport::hard_constraints`] and [`MpcReport::source`].
///
/// # Panics
/// In debug builds, if `ws` was not built for `model`.
///
/// # Allocation
/// None.
pub fn com_mpc_step<'w>(
    model: &ComMpcModel,
    ws: &'w mut ComMpcWorkspace,
    time: f64,
    measured: &ComState,
    plan: &ContactPlan,
) -> Result<MpcOutput<'w>, ComMpcError> {
    ws.step(model, time, measured, plan)
}

/// A [`ComMpcModel`] with its [`ComMpcWorkspace`], for callers that do not share the model.
pub struct ComMpc {
    model: ComMpcModel,
    workspace: ComMpcWorkspace,
}

impl ComMpc {
    /// Builds the model for `robot` with `settings` and allocates the workspace.
    ///
    /// # Errors
    /// [`ComMpcSetupError`] if the robot's facts or the settings do not validate, or the solver
    /// refuses the problem.
    pub fn new(robot: ComMpcRobot, settings: ComMpcSettings) -> Result<Self, ComMpcSetupError> {
        let model = ComMpcModel::new(robot, settings)?;
        let workspace = ComMpcWorkspace::new(&model)?;
        Ok(Self { model, workspace })
    }

    /// The model.
    pub fn model(&self) -> &ComMpcModel {
        &self.model
    }

    /// The workspace (last trajectory, report, QP).
    pub fn workspace(&self) -> &ComMpcWorkspace {
        &self.workspace
    }

    /// One tick: [`com_mpc_step`].
    ///
    /// # Errors
    /// As [`com_mpc_step`]. Allocation: none.
    pub fn step(
        &mut self,
        time: f64,
        measured: &ComState,
        plan: &ContactPlan,
    ) -> Result<MpcOutput<'_>, ComMpcError> {
        self.workspace.step(&self.model, time, measured, plan)
    }

    /// The ZMP reference from the next tick on: [`ComMpcWorkspace::set_zmp_reference`].
    pub fn set_zmp_reference(&mut self, reference: Option<ZmpReference>) {
        self.workspace.set_zmp_reference(reference);
    }

    /// Moves the last plan rigidly in the horizontal plane ([`ComTrajectory::move_world`]), with
    /// the rest of the controller's world (see `HybridPlanner::move_world`): the next tick starts
    /// from the moved plan. A no-op for non-finite input. Allocation: none.
    pub fn move_world(&mut self, pivot: Vector2<f64>, delta: Vector2<f64>, dpsi: f64) {
        self.workspace.move_world(pivot, delta, dpsi);
    }

    /// Forgets the previous plan: [`ComMpcWorkspace::reset`].
    pub fn reset(&mut self) {
        self.workspace.reset();
    }
}
