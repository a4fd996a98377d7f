//! What one MPC tick did: the solver's status, the fate of the hard constraints, the predicted ZMP
//! and its stability margins.

use hylo_dynamics::SupportKind;
use nalgebra::Vector2;

use hylo_solver::SolveStatus;

/// What became of the hard ZMP constraints this tick.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum HardConstraints {
    /// Switched off in the settings: the soft problem of paper Eq. 13 was solved.
    #[default]
    Disabled,
    /// Enforced: the ZMP of every supported knot lies in its shrunk support polygon (or band).
    Enforced,
    /// Requested but dropped for the soft problem this tick.
    Dropped(DropReason),
}

/// Why the hard constraints were dropped for the soft problem.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum DropReason {
    /// The support polygon at this knot collapses under the shrink margin.
    CollapsedSupport {
        /// The first such knot.
        knot: usize,
    },
    /// The solver did not solve the hard problem (infeasible, iteration cap, numerical trouble).
    Solver(SolveStatus),
}

/// Which CoM state the horizon started from.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum FeedbackUsed {
    /// The measured state.
    #[default]
    Measured,
    /// The previous plan's prediction at the tick's time.
    PreviousPlan,
    /// The measured state, because it had drifted from the previous plan beyond the reset thresholds.
    ResetToMeasured,
}

/// Where the trajectory handed out this tick came from.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum TrajectorySource {
    /// Solved this tick.
    #[default]
    Solved,
    /// Neither the hard nor the soft problem was solved: the previous tick's trajectory is kept
    /// (sampled at the current time it goes on from where it was).
    HeldPrevious,
    /// Nothing was solved and there is no previous trajectory: zero jerk from the start state.
    ZeroJerk,
}

/// The capture point held on a line support at the end of its phase
/// ([`ComMpcSettings::line_capture_point`](super::ComMpcSettings::line_capture_point)).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum CapturePoint {
    /// No line phase in the horizon (or the setting is off, or the hard problem was not posed).
    #[default]
    None,
    /// Held at the end of each line phase in the horizon.
    Held,
    /// Not reachable from the start state (a line support met with the capture point off it: with
    /// the ZMP on the line the capture point only moves away from it): the hard problem was solved
    /// without the capture-point rows.
    Dropped,
}

/// The report of one MPC tick. Sized once with the workspace; the per-knot slices have one entry
/// per knot `0..=N` (knot 0 is the tick's time).
#[derive(Clone, Debug, PartialEq)]
pub struct MpcReport {
    /// Status of the solve whose solution is in the trajectory (or of the last attempted solve if
    /// none succeeded).
    pub status: SolveStatus,
    /// What became of the hard constraints.
    pub hard_constraints: HardConstraints,
    /// Which start state was used.
    pub feedback: FeedbackUsed,
    /// Where the trajectory came from.
    pub source: TrajectorySource,
    /// Solver iterations of the solve(s) this tick.
    pub iterations: usize,
    /// Value of the cost of paper Eq. 13 at the solution.
    pub cost: f64,
    /// Whether a guard of $K$ (height or support acceleration) was active at some knot.
    pub k_clamped: bool,
    /// Whether the QP's Hessian changed this tick (the $K$ profile or the supported knots
    /// changed), so that the solver refactorised it.
    pub hessian_updated: bool,
    /// Whether the hard constraints' matrix changed this tick (the $K$ profile or an edge
    /// direction changed: a foot lifted or landed, the support turned). A support that only
    /// translates (rolling feet) changes the bounds, not the matrix.
    pub constraint_matrix_updated: bool,
    /// What became of the capture-point rows of
    /// [`ComMpcSettings::line_capture_point`](super::ComMpcSettings::line_capture_point).
    pub capture_point: CapturePoint,
    pub(crate) support: Vec<SupportKind>,
    pub(crate) margins: Vec<f64>,
    pub(crate) zmp: Vec<Vector2<f64>>,
    pub(crate) zmp_reference: Vec<Vector2<f64>>,
    pub(crate) k: Vec<f64>,
    pub(crate) support_height: Vec<f64>,
}

impl MpcReport {
    pub(crate) fn new(n_knots: usize) -> Self {
        Self {
            status: SolveStatus::default(),
            hard_constraints: HardConstraints::Disabled,
            feedback: FeedbackUsed::Measured,
            source: TrajectorySource::Solved,
            iterations: 0,
            cost: 0.0,
            k_clamped: false,
            hessian_updated: false,
            constraint_matrix_updated: false,
            capture_point: CapturePoint::None,
            support: vec![SupportKind::None; n_knots],
            margins: vec![0.0; n_knots],
            zmp: vec![Vector2::zeros(); n_knots],
            zmp_reference: vec![Vector2::zeros(); n_knots],
            k: vec![0.0; n_knots],
            support_height: vec![0.0; n_knots],
        }
    }

    /// Whether the hard constraints were requested but dropped for the soft problem.
    pub fn hard_dropped(&self) -> bool {
        matches!(self.hard_constraints, HardConstraints::Dropped(_))
    }

    /// Shape of the support at every knot.
    pub fn support(&self) -> &[SupportKind] {
        &self.support
    }

    /// Signed stability margin (m) of the predicted ZMP in the (unshrunk) support polygon at every
    /// knot: positive inside, negative outside; never positive for a segment or point support;
    /// $-\infty$ at knots without support. See
    /// [`SupportPolygon::margin`](hylo_dynamics::SupportPolygon::margin).
    pub fn margins(&self) -> &[f64] {
        &self.margins
    }

    /// Smallest margin over the knots `1..=N` that have a support (the knots the MPC controls);
    /// $+\infty$ if none has.
    pub fn min_margin(&self) -> f64 {
        self.margins[1..]
            .iter()
            .zip(&self.support[1..])
            .filter(|(_, s)| **s != SupportKind::None)
            .map(|(m, _)| *m)
            .fold(f64::INFINITY, f64::min)
    }

    /// Predicted ZMP at every knot (world frame, m), with the $K$ of [`Self::k`] (paper Eq. 11).
    pub fn predicted_zmp(&self) -> &[Vector2<f64>] {
        &self.zmp
    }

    /// ZMP reference at every knot: the centroid of the support polygon (paper Eq. 13).
    pub fn zmp_reference(&self) -> &[Vector2<f64>] {
        &self.zmp_reference
    }

    /// Cart-table parameter $K$ at every knot (s², paper Eq. 11).
    pub fn k(&self) -> &[f64] {
        &self.k
    }

    /// Mean height of the supporting contacts at every knot (m): the ZMP plane, and the ground the
    /// nominal CoM height is kept above (held over knots without support).
    pub fn support_height(&self) -> &[f64] {
        &self.support_height
    }
}
