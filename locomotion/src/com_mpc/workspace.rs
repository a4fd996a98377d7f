//! The mutable part of the CoM MPC, allocated once from the model, and the per-tick step.
#![allow(non_snake_case)]

use hylo_dynamics::jerk_model::{propagate, AxisState};
use hylo_dynamics::support_polygon::mean_support_height;
use hylo_dynamics::{ContactPlan, SupportKind, SupportPolygon, SupportUpdate, ZmpRow};
use nalgebra::{DMatrix, DVector, Vector2, Vector3};

use super::error::{ComMpcError, ComMpcSetupError};
use super::model::ComMpcModel;
use super::report::{
    CapturePoint, DropReason, FeedbackUsed, HardConstraints, MpcReport, TrajectorySource,
};
use super::settings::{StateFeedback, ZmpReference};
use super::trajectory::{ComState, ComTrajectory};
use hylo_solver::{QpProblem, QpSolver, SolveStatus};

/// The QP of the last tick, as handed to the solver (column-major dense matrices):
/// minimise $\tfrac12 \mathbf U^T \mathbf H \mathbf U + \mathbf g^T \mathbf U$ subject to
/// $\mathbf l \le \mathbf C \mathbf U \le \mathbf u$ (rows with infinite bounds are switched off).
///
/// $\mathbf U$ = (jerks x over intervals `0..N`, jerks y over `0..N`) in the QP's frame, the
/// world's horizontal axes turned by [`MpcQp::frame_yaw`] about $z$ (see
/// [`MpcQp::to_world`]). Useful for logging, for recording benchmark problems and for checking
/// against an independent solver.
#[derive(Copy, Clone, Debug)]
pub struct MpcQp<'a> {
    /// Number of variables $2N$.
    pub n: usize,
    /// Number of constraint rows (0 without hard constraints).
    pub m: usize,
    /// $\mathbf H$, $n \times n$.
    pub hessian: &'a [f64],
    /// $\mathbf g$, length $n$.
    pub gradient: &'a [f64],
    /// $\mathbf C$, $m \times n$.
    pub constraint_matrix: &'a [f64],
    /// $\mathbf l$, length $m$.
    pub lower: &'a [f64],
    /// $\mathbf u$, length $m$.
    pub upper: &'a [f64],
    /// $(\cos\psi, \sin\psi)$ of the QP's frame: a world jerk is $R(\psi)$ times the QP's.
    pub frame: Vector2<f64>,
}

impl MpcQp<'_> {
    /// Yaw $\psi$ of the QP's frame (rad).
    pub fn frame_yaw(&self) -> f64 {
        self.frame.y.atan2(self.frame.x)
    }

    /// World jerks (x then y, as [`ComMpcWorkspace::jerks`]) from a solution `u` of this QP.
    ///
    /// # Panics
    /// If `u` or `out` is not of length `n`.
    pub fn to_world(&self, u: &[f64], out: &mut [f64]) {
        assert!(u.len() == self.n && out.len() == self.n, "length n");
        let h = self.n / 2;
        for j in 0..h {
            let w = rotate(self.frame, Vector2::new(u[j], u[h + j]));
            out[j] = w.x;
            out[h + j] = w.y;
        }
    }
}

/// $R(\psi)\,v$ for `frame` = $(\cos\psi, \sin\psi)$.
fn rotate(frame: Vector2<f64>, v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(frame.x * v.x - frame.y * v.y, frame.y * v.x + frame.x * v.y)
}

/// $R(\psi)^T v$ for `frame` = $(\cos\psi, \sin\psi)$.
fn unrotate(frame: Vector2<f64>, v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(
        frame.x * v.x + frame.y * v.y,
        -frame.y * v.x + frame.x * v.y,
    )
}

/// A constraint row keeps its coefficients while its normal, seen in the QP's frame, moves by
/// less than this (per component): $10^{-9}$ rad of a direction, $10^{-9}$ m of a bound per metre
/// of ZMP offset, far below anything the MPC resolves.
const FRAME_NORMAL_TOLERANCE: f64 = 1e-9;

/// What the solves of one tick did.
struct SolveOutcome {
    iterations: usize,
    /// Whether the hard problem's constraint matrix was updated.
    matrix_updated: bool,
    hard_outcome: HardConstraints,
    /// Whether a solve gave usable jerks (then in `jerks`, world axes).
    solved: bool,
    status: SolveStatus,
    capture: CapturePoint,
}

/// One tick's result, borrowed from the workspace.
#[derive(Copy, Clone, Debug)]
pub struct MpcOutput<'w> {
    /// The CoM trajectory to track: sample it at the controller's time with
    /// [`ComTrajectory::sample`].
    pub trajectory: &'w ComTrajectory,
    /// What the tick did.
    pub report: &'w MpcReport,
}

/// Buffers, solver workspaces and the last plan of the CoM MPC, sized once from a
/// [`ComMpcModel`]. Nothing is allocated by [`com_mpc_step`](super::com_mpc_step).
pub struct ComMpcWorkspace {
    n: usize,
    n_legs: usize,
    rpk: usize,
    hard: bool,
    // ---- geometry per knot 0..=N
    /// Support polygon of the knot's own contacts (margins, report).
    polygons: Vec<SupportPolygon>,
    /// Support polygon for the hard constraint and the reference (switch guard applied).
    guarded: Vec<SupportPolygon>,
    guard_scratch: Vec<bool>,
    /// Whether the guard left the knot's contacts as they are (then `polygons[k]` is used).
    guard_same: Vec<bool>,
    /// Hard rows of knots 1..=N: knot k at (k-1)*rpk; counts and collapse per knot.
    rows: Vec<ZmpRow>,
    row_count: Vec<usize>,
    collapsed: Vec<bool>,
    /// Row normals as written into the constraint matrix (in the QP's frame).
    normal_in_c: Vec<Vector2<f64>>,
    /// Whether the row's coefficients in the matrix are those of a capture-point row.
    capture_in_c: Vec<bool>,
    /// Knots 1..=N that end a line phase: their capture-point row (written after the ZMP rows).
    capture_at: Vec<bool>,
    capture_rows: Vec<ZmpRow>,
    /// $(\cos\psi, \sin\psi)$ of the QP's frame. The cost of Eq. 13 is the same for x and y, so
    /// the QP may be posed in horizontal axes turned by any $\psi$; $\psi$ follows the rotation of
    /// the support polygons from tick to tick, so that while the robot turns at a steady rate the
    /// constraint matrix stays as it is (as it does for a translation) and the solver keeps its
    /// factorisations; only the gradient and the bounds change.
    frame: Vector2<f64>,
    // ---- height profile
    support_height: Vec<f64>,
    height_residual: DVector<f64>,
    z_jerk: DVector<f64>,
    z_states: Vec<AxisState>,
    // ---- K and ZMP prediction
    k_new: Vec<f64>,
    k_used: Vec<f64>,
    k0: f64,
    k_clamped: bool,
    weight_new: Vec<f64>,
    weight_used: Vec<f64>,
    zmp_ref: Vec<Vector2<f64>>,
    /// Replaces `settings.zmp_reference` from the next tick on ([`ComMpcWorkspace::set_zmp_reference`]).
    zmp_reference: Option<ZmpReference>,
    zmp_from_state: DMatrix<f64>,
    zmp_from_jerk: DMatrix<f64>,
    /// Capture point $\mathbf C + \sqrt{K}\,\dot{\mathbf C}$ of knots 1..=N from the start state and
    /// the jerks (hard problem only).
    capture_from_state: DMatrix<f64>,
    capture_from_jerk: DMatrix<f64>,
    free_capture: [DVector<f64>; 2],
    weighted_zmp_from_jerk: DMatrix<f64>,
    hessian_block: DMatrix<f64>,
    free_zmp: [DVector<f64>; 2],
    residual: DVector<f64>,
    grad_axis: DVector<f64>,
    // ---- QP data
    hessian: Vec<f64>,
    gradient: Vec<f64>,
    ineq: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    hard_solver: Option<QpSolver>,
    soft_solver: QpSolver,
    hard_hessian_stale: bool,
    hard_matrix_stale: bool,
    soft_hessian_stale: bool,
    // ---- solution
    jerks: Vec<f64>,
    trajectory: ComTrajectory,
    has_trajectory: bool,
    report: MpcReport,
    last_time: Option<f64>,
}

impl ComMpcWorkspace {
    /// Where the soft ZMP reference lies from the next tick on, replacing the model's
    /// `zmp_reference` (`None`: the model's again). A tick-time setting: the controller uses the
    /// inset reference in the gait modes and the centroid while rolling. Allocation: none.
    pub fn set_zmp_reference(&mut self, reference: Option<ZmpReference>) {
        self.zmp_reference = reference;
    }

    /// Moves the last plan rigidly in the horizontal plane ([`ComTrajectory::move_world`]); a
    /// no-op for non-finite input. Allocation: none.
    pub fn move_world(&mut self, pivot: Vector2<f64>, delta: Vector2<f64>, dpsi: f64) {
        let finite = pivot.iter().chain(delta.iter()).all(|v| v.is_finite()) && dpsi.is_finite();
        if finite {
            self.trajectory.move_world(pivot, delta, dpsi);
        }
    }

    /// Allocates everything the MPC needs for `model` and sets up the QP solver(s).
    ///
    /// # Errors
    /// [`ComMpcSetupError::Solver`] if the solver refuses the problem's shape (a bug, reported
    /// rather than hidden).
    ///
    /// # Allocation
    /// Allocates here, once; the per-tick step does not.
    pub fn new(model: &ComMpcModel) -> Result<Self, ComMpcSetupError> {
        let n = model.n;
        let s = &model.settings;
        let n_legs = model.robot.n_legs;
        let rpk = model.rows_per_knot;
        let hard = s.hard_constraints;
        let m = model.n_constraints();
        let nv = 2 * n;
        let k_static = s.cart_table.static_k(model.robot.nominal_height);
        let mut ws = Self {
            n,
            n_legs,
            rpk,
            hard,
            polygons: (0..=n)
                .map(|_| SupportPolygon::with_capacity(n_legs))
                .collect(),
            guarded: (0..=n)
                .map(|_| SupportPolygon::with_capacity(n_legs))
                .collect(),
            guard_scratch: vec![false; n_legs],
            guard_same: vec![false; n + 1],
            rows: vec![ZmpRow::FREE; n * rpk],
            row_count: vec![0; n + 1],
            collapsed: vec![false; n + 1],
            normal_in_c: vec![Vector2::zeros(); n * rpk],
            capture_in_c: vec![false; n * rpk],
            capture_at: vec![false; n + 1],
            capture_rows: vec![ZmpRow::FREE; n + 1],
            frame: Vector2::new(1.0, 0.0),
            support_height: vec![0.0; n + 1],
            height_residual: DVector::zeros(n),
            z_jerk: DVector::zeros(n),
            z_states: vec![AxisState::zeros(); n + 1],
            k_new: vec![k_static; n],
            k_used: vec![k_static; n],
            k0: k_static,
            k_clamped: false,
            weight_new: vec![s.zmp_weight; n],
            weight_used: vec![s.zmp_weight; n],
            zmp_ref: vec![Vector2::zeros(); n + 1],
            zmp_reference: None,
            zmp_from_state: DMatrix::zeros(n, 3),
            zmp_from_jerk: DMatrix::zeros(n, n),
            capture_from_state: DMatrix::zeros(n, 3),
            capture_from_jerk: DMatrix::zeros(n, n),
            free_capture: [DVector::zeros(n), DVector::zeros(n)],
            weighted_zmp_from_jerk: DMatrix::zeros(n, n),
            hessian_block: DMatrix::zeros(n, n),
            free_zmp: [DVector::zeros(n), DVector::zeros(n)],
            residual: DVector::zeros(n),
            grad_axis: DVector::zeros(n),
            hessian: vec![0.0; nv * nv],
            gradient: vec![0.0; nv],
            ineq: vec![0.0; m * nv],
            lower: vec![f64::NEG_INFINITY; m],
            upper: vec![f64::INFINITY; m],
            hard_solver: None,
            soft_solver: QpSolver::setup(
                &QpProblem {
                    h: &identity(nv),
                    g: &vec![0.0; nv],
                    ..Default::default()
                },
                s.solver,
            )?,
            hard_hessian_stale: false,
            hard_matrix_stale: false,
            soft_hessian_stale: false,
            jerks: vec![0.0; nv],
            trajectory: ComTrajectory::new(n, s.dt),
            has_trajectory: false,
            report: MpcReport::new(n + 1),
            last_time: None,
        };
        ws.setup_solvers(model)?;
        Ok(ws)
    }

    /// Sets the solvers up on the matrices of the nominal K profile (at construction).
    fn setup_solvers(&mut self, model: &ComMpcModel) -> Result<(), ComMpcSetupError> {
        let s = &model.settings;
        let m = model.n_constraints();
        // Matrices of the nominal K profile, so that the solvers start from a valid Hessian.
        self.rebuild_zmp_prediction(model);
        self.build_hessian(model);
        self.soft_solver = QpSolver::setup(&self.problem(0), s.solver)?;
        if self.hard {
            self.hard_solver = Some(QpSolver::setup(&self.problem(m), s.solver)?);
        }
        Ok(())
    }

    fn problem(&self, m: usize) -> QpProblem<'_> {
        QpProblem {
            h: &self.hessian,
            g: &self.gradient,
            c: &self.ineq[..m * 2 * self.n],
            lo: &self.lower[..m],
            hi: &self.upper[..m],
            ..Default::default()
        }
    }

    /// Whether this workspace was sized for `model`.
    pub fn fits(&self, model: &ComMpcModel) -> bool {
        self.n == model.n
            && self.n_legs == model.robot.n_legs
            && self.hard == model.settings.hard_constraints
    }

    /// Forgets the previous plan and the previous tick's time: the next tick starts from the
    /// measured state and accepts any time. The solver keeps its warm start.
    pub fn reset(&mut self) {
        self.has_trajectory = false;
        self.last_time = None;
    }

    /// The trajectory of the last successful tick (at rest at the origin before the first).
    pub fn trajectory(&self) -> &ComTrajectory {
        &self.trajectory
    }

    /// Whether a tick has produced a trajectory since construction or [`Self::reset`].
    pub fn has_trajectory(&self) -> bool {
        self.has_trajectory
    }

    /// The report of the last successful tick.
    pub fn report(&self) -> &MpcReport {
        &self.report
    }

    /// The support polygon of knot `k` (`0..=N`) of the last tick: the hull of the legs the plan
    /// has in contact at that knot (the margins of the report are measured in it).
    ///
    /// # Panics
    /// If `k > N`.
    pub fn support_polygon(&self, k: usize) -> &SupportPolygon {
        &self.polygons[k]
    }

    /// The polygon the hard constraint and the ZMP reference of knot `k` use: as
    /// [`Self::support_polygon`], less the legs that lift or land next to the knot when
    /// [`ComMpcSettings::guard_contact_switches`](super::ComMpcSettings::guard_contact_switches)
    /// is on (before the shrink margin).
    ///
    /// # Panics
    /// If `k > N`.
    pub fn constraint_polygon(&self, k: usize) -> &SupportPolygon {
        if self.guard_same[k] {
            &self.polygons[k]
        } else {
            &self.guarded[k]
        }
    }

    /// The hard-constrained QP of the last tick (the soft one has the same $\mathbf H$ and
    /// $\mathbf g$ and no rows).
    pub fn qp(&self) -> MpcQp<'_> {
        let m = self.lower.len();
        MpcQp {
            n: 2 * self.n,
            m,
            hessian: &self.hessian,
            gradient: &self.gradient,
            constraint_matrix: &self.ineq,
            lower: &self.lower,
            upper: &self.upper,
            frame: self.frame,
        }
    }

    /// The QP solution of the last tick in world axes (jerks x then y, m/s³).
    pub fn jerks(&self) -> &[f64] {
        &self.jerks
    }

    // ------------------------------------------------------------------ the tick

    /// Refuses bad input before anything changes.
    fn check_input(
        &self,
        model: &ComMpcModel,
        time: f64,
        measured: &ComState,
        plan: &ContactPlan,
    ) -> Result<(), ComMpcError> {
        if !time.is_finite() {
            return Err(ComMpcError::NonFiniteTime);
        }
        if let Some(previous) = self.last_time {
            if time < previous {
                return Err(ComMpcError::TimeWentBackwards {
                    previous,
                    now: time,
                });
            }
        }
        if !measured.is_finite() {
            return Err(ComMpcError::NonFiniteState);
        }
        if !model.fits(plan) {
            return Err(ComMpcError::PlanShape {
                legs: plan.n_legs(),
                knots: plan.n_knots(),
                dt: plan.dt(),
                expected_legs: model.n_legs(),
                expected_knots: model.n_knots(),
                expected_dt: model.dt(),
            });
        }
        if !plan.is_finite() {
            return Err(ComMpcError::NonFinitePlan);
        }
        if !(0..plan.n_knots()).any(|k| plan.contacts_at(k).iter().any(|&c| c)) {
            return Err(ComMpcError::NoSupport);
        }
        Ok(())
    }

    /// Start state per the feedback setting.
    fn start_state(
        &self,
        model: &ComMpcModel,
        time: f64,
        measured: &ComState,
    ) -> (ComState, FeedbackUsed) {
        let s = &model.settings;
        match s.feedback {
            StateFeedback::Measured => (*measured, FeedbackUsed::Measured),
            StateFeedback::PreviousPlan => {
                let tr = &self.trajectory;
                if !self.has_trajectory || time > tr.end_time() || time < tr.start_time() {
                    return (*measured, FeedbackUsed::Measured);
                }
                let predicted = tr.sample(time).state;
                let dp = (predicted.position - measured.position).norm();
                let dv = (predicted.velocity - measured.velocity).norm();
                if dp > s.reset_position || dv > s.reset_velocity {
                    (*measured, FeedbackUsed::ResetToMeasured)
                } else {
                    (predicted, FeedbackUsed::PreviousPlan)
                }
            }
        }
    }

    /// Support polygon, hard rows and centroid of every knot; a hull is recomputed only where the
    /// contacts changed other than by a common translation (rolling feet), which also keeps the
    /// row normals, and so the QP's constraint matrix, bit for bit.
    ///
    /// With the switch guard on, a leg counts for the constraint polygon of knot `k` only if it
    /// supports at knots `k - 1`, `k` and `k + 1`: the ZMP between two knots is close to the
    /// segment joining the knots' ZMPs, so both ends must lie in every support that holds during
    /// the interval, also when a foot lifts or lands between knots.
    fn update_geometry(&mut self, model: &ComMpcModel, plan: &ContactPlan) {
        self.update_polygons(model, plan);
        self.update_capture_rows(model);
        self.update_zmp_reference(model, plan);
    }

    /// The support and constraint polygons of every knot and, with hard constraints, the hard
    /// rows of knots 1..=N (see [`Self::update_geometry`]).
    fn update_polygons(&mut self, model: &ComMpcModel, plan: &ContactPlan) {
        let s = &model.settings;
        let n = self.n;
        for k in 0..=n {
            let pts = plan.points_at(k);
            let cts = plan.contacts_at(k);
            let before = plan.contacts_at(k.saturating_sub(1));
            let after = plan.contacts_at((k + 1).min(n));
            for (leg, g) in self.guard_scratch.iter_mut().enumerate() {
                *g = cts[leg] && (!s.guard_contact_switches || (before[leg] && after[leg]));
            }
            let mut update = self.polygons[k].update_contacts(pts, cts);
            // the constraint polygon is the support polygon unless the guard removed a leg
            let same = self.guard_scratch[..] == *cts;
            if !same {
                update = self.guarded[k].update_contacts(pts, &self.guard_scratch);
            }
            if same != self.guard_same[k] {
                self.guard_same[k] = same;
                update = SupportUpdate::Rebuilt;
            }
            if k == 0 || !self.hard {
                continue;
            }
            let poly = if same {
                &self.polygons[k]
            } else {
                &self.guarded[k]
            };
            let rows = &mut self.rows[(k - 1) * self.rpk..k * self.rpk];
            match update {
                SupportUpdate::Unchanged => {}
                // a rigid motion keeps the shape: still (or still not) surviving the shrink
                SupportUpdate::Translated | SupportUpdate::Turned => {
                    if !self.collapsed[k] {
                        self.row_count[k] = poly.zmp_rows(s.shrink_margin, s.band_tolerance, rows);
                    }
                }
                SupportUpdate::Rebuilt => {
                    match poly.zmp_constraints(s.shrink_margin, s.band_tolerance, rows) {
                        Ok(c) => {
                            self.row_count[k] = c;
                            self.collapsed[k] = false;
                        }
                        Err(_) => {
                            self.row_count[k] = 0;
                            self.collapsed[k] = true;
                        }
                    }
                }
            }
        }
    }

    /// The ZMP reference of every knot, from the constraint polygons.
    fn update_zmp_reference(&mut self, model: &ComMpcModel, plan: &ContactPlan) {
        let s = &model.settings;
        let n = self.n;
        // ZMP reference: the centroid (or the inset point), held over knots without support
        // (they carry no weight).
        let mut last = None;
        for k in 0..=n {
            if let Some(c) = self.constraint_polygon(k).centroid() {
                let c = match self.zmp_reference.unwrap_or(s.zmp_reference) {
                    ZmpReference::Centroid => c,
                    ZmpReference::Inset { margin } => {
                        inset_reference(self.constraint_polygon(k), c, plan.points_at(k), margin)
                    }
                };
                last = Some(c);
                self.zmp_ref[k] = c;
            } else if let Some(c) = last {
                self.zmp_ref[k] = c;
            }
        }
        // A line support later in the horizon: the knots before it move toward its centre.
        if s.preview_line_support {
            let mut line = None;
            for k in (0..=n).rev() {
                let poly = self.constraint_polygon(k);
                match poly.kind() {
                    SupportKind::Segment | SupportKind::Point => line = poly.centroid(),
                    SupportKind::Polygon => {
                        if let Some(c) = line {
                            if poly.margin(&c) >= -1e-6 {
                                self.zmp_ref[k] = c;
                            } else {
                                line = None;
                            }
                        }
                    }
                    SupportKind::None => {}
                }
            }
        }
        let first = (0..=n).find_map(|k| self.constraint_polygon(k).centroid());
        if let Some(c) = first {
            for k in 0..=n {
                if self.constraint_polygon(k).kind() != SupportKind::None {
                    break;
                }
                self.zmp_ref[k] = c;
            }
        }
    }

    /// The capture-point rows of [`ComMpcSettings::line_capture_point`]: at each knot that ends a
    /// line phase (its contacts make a segment, the next knot's do not, or it is the horizon's
    /// last; a segment the switch guard leaves of a polygon is no line phase), $\mathbf a\cdot\boldsymbol\xi$ within `capture_point_band` of the line, with
    /// $\mathbf a$ the normal across the segment (the ZMP band's first row), the band's centre moved
    /// `capture_point_lead` toward the next knot's support.
    fn update_capture_rows(&mut self, model: &ComMpcModel) {
        let s = &model.settings;
        let n = self.n;
        let rpk = self.rpk;
        for k in 1..=n {
            // a line of the plan's own contacts, not one the switch guard made of a polygon
            let segment = |k: usize| self.polygons[k].kind() == SupportKind::Segment;
            let ends_line = segment(k)
                && self.constraint_polygon(k).kind() == SupportKind::Segment
                && (k == n || !segment(k + 1));
            let on = self.hard
                && s.line_capture_point
                && ends_line
                && !self.collapsed[k]
                && self.row_count[k] >= 1
                && self.row_count[k] < rpk;
            self.capture_at[k] = on;
            if on {
                let across = self.rows[(k - 1) * rpk];
                let mut line = 0.5 * (across.lower + across.upper);
                // a line that moves (driving on it) holds the capture point relative to it:
                // (C − p) + (Ċ − ṗ)/ω on the line is ξ = C + Ċ/ω at p + ṗ/ω
                if self.polygons[k - 1].kind() == SupportKind::Segment {
                    if let (Some(c0), Some(c1)) =
                        (self.polygons[k - 1].centroid(), self.polygons[k].centroid())
                    {
                        let speed = across.normal.dot(&(c1 - c0)) / s.dt;
                        let tau = self.k_used[k - 1].max(0.0).sqrt();
                        if (speed * tau).is_finite() {
                            line += speed * tau;
                        }
                    }
                }
                // toward the support that follows the line: the CoM then goes on to it
                if k < n {
                    if let Some(c) = self.polygons[k + 1].centroid() {
                        let side = across.normal.dot(&c) - line;
                        if side.abs() > 1e-9 {
                            line += s.capture_point_lead.min(side.abs()) * side.signum();
                        }
                    }
                }
                self.capture_rows[k] = ZmpRow {
                    normal: across.normal,
                    lower: line - s.capture_point_band,
                    upper: line + s.capture_point_band,
                };
            }
        }
    }

    /// Height profile (paper Sec. IV-B): nominal height above the mean support height, smoothed by
    /// a jerk model; then $K$ per knot (paper Eq. 11).
    fn update_height(&mut self, model: &ComMpcModel, plan: &ContactPlan, x0z: &AxisState) {
        let s = &model.settings;
        let n = self.n;
        // h_k: mean height of the supporting contacts, held over knots without support
        let mut last = None;
        let mut leading = 0;
        for k in 0..=n {
            if let Some(h) = mean_support_height(plan.points_at(k), plan.contacts_at(k)) {
                if last.is_none() {
                    leading = k;
                }
                last = Some(h);
                self.support_height[k] = h;
            } else if let Some(h) = last {
                self.support_height[k] = h;
            }
        }
        // knots before the first support take its height (check_input ensured there is one)
        for k in 0..leading {
            self.support_height[k] = self.support_height[leading];
        }
        // r − P_ps X⁰_z for knots 1..=N, with r_k = h_k + nominal height
        let pps = model.prediction.pos_from_state();
        for i in 0..n {
            let free = pps[(i, 0)] * x0z[0] + pps[(i, 1)] * x0z[1] + pps[(i, 2)] * x0z[2];
            self.height_residual[i] =
                self.support_height[i + 1] + model.robot.nominal_height - free;
        }
        // U_z = G (r − P_ps X⁰_z)
        self.z_jerk
            .gemv(1.0, &model.height_gain, &self.height_residual, 0.0);
        model
            .prediction
            .rollout(x0z, self.z_jerk.as_slice(), &mut self.z_states);
        // K_k = (C_z,k − h_k) / (C̈_z,k + g), guarded
        let mut clamped = false;
        for k in 0..=n {
            let z = &self.z_states[k];
            let kk = s.cart_table.k(z[0] - self.support_height[k], z[2]);
            clamped |= kk.clamped;
            if k == 0 {
                self.k0 = kk.k;
            } else {
                self.k_new[k - 1] = kk.k;
            }
        }
        self.k_clamped = clamped;
        for k in 1..=n {
            self.weight_new[k - 1] = if self.constraint_polygon(k).kind() == SupportKind::None {
                0.0
            } else {
                s.zmp_weight
            };
        }
    }

    fn rebuild_zmp_prediction(&mut self, model: &ComMpcModel) {
        model.prediction.zmp_into(
            &self.k_used,
            &mut self.zmp_from_state,
            &mut self.zmp_from_jerk,
        );
        if !self.hard {
            return;
        }
        // ξ = C + Ċ/ω with 1/ω = √K (K > 0: the cart-table guards keep it in its band)
        let p = &model.prediction;
        for i in 0..self.n {
            let tau = self.k_used[i].max(0.0).sqrt();
            for c in 0..3 {
                self.capture_from_state[(i, c)] =
                    p.pos_from_state()[(i, c)] + tau * p.vel_from_state()[(i, c)];
            }
            for j in 0..=i {
                self.capture_from_jerk[(i, j)] =
                    p.pos_from_jerk()[(i, j)] + tau * p.vel_from_jerk()[(i, j)];
            }
        }
    }

    /// $\mathbf H = \operatorname{blkdiag}(\mathbf H_b, \mathbf H_b)$,
    /// $\mathbf H_b = 2(\alpha \mathbf I + \mathbf P_{zu}^T \mathbf W \mathbf P_{zu})$ (paper Eq. 13).
    fn build_hessian(&mut self, model: &ComMpcModel) {
        let n = self.n;
        let alpha = model.settings.jerk_weight;
        // W P_zu
        self.weighted_zmp_from_jerk.copy_from(&self.zmp_from_jerk);
        for i in 0..n {
            let w = self.weight_used[i];
            self.weighted_zmp_from_jerk.row_mut(i).scale_mut(w);
        }
        // H_b = P_zuᵀ (W P_zu)
        self.zmp_from_jerk
            .tr_mul_to(&self.weighted_zmp_from_jerk, &mut self.hessian_block);
        let nv = 2 * n;
        for c in 0..n {
            for r in c..n {
                // H_b = 2(α I + P_zuᵀ W P_zu), from its lower triangle: exactly symmetric
                let v = 2.0 * (self.hessian_block[(r, c)] + if r == c { alpha } else { 0.0 });
                self.hessian[r + c * nv] = v;
                self.hessian[c + r * nv] = v;
                self.hessian[(n + r) + (n + c) * nv] = v;
                self.hessian[(n + c) + (n + r) * nv] = v;
            }
        }
    }

    /// Gradient, constraint rows and bounds for the start state, in the QP's frame.
    fn build_linear_terms(&mut self, x0: &ComState) {
        let n = self.n;
        self.build_world_gradient(x0);
        if !self.hard {
            return;
        }
        // the capture point's free response, for the ticks that have a capture-point row
        if self.capture_at.iter().any(|&c| c) {
            for axis in 0..2 {
                self.free_capture[axis].gemv(1.0, &self.capture_from_state, &x0.axis(axis), 0.0);
            }
        }
        self.follow_frame();
        // g in the QP's frame: U_world = R(ψ) U, so g = R(ψ)ᵀ g_world per interval
        for j in 0..n {
            let g = unrotate(
                self.frame,
                Vector2::new(self.gradient[j], self.gradient[n + j]),
            );
            self.gradient[j] = g.x;
            self.gradient[n + j] = g.y;
        }
        self.build_constraint_rows();
    }

    /// The gradient for the start state `x0`, in world axes (paper Eq. 13).
    fn build_world_gradient(&mut self, x0: &ComState) {
        let n = self.n;
        for axis in 0..2 {
            let xa = x0.axis(axis);
            // free ZMP response P_zs X⁰
            self.free_zmp[axis].gemv(1.0, &self.zmp_from_state, &xa, 0.0);
            for i in 0..n {
                // W (P_zs X⁰ − Z_ref)
                self.residual[i] =
                    self.weight_used[i] * (self.free_zmp[axis][i] - self.zmp_ref[i + 1][axis]);
            }
            // g = 2 P_zuᵀ W (P_zs X⁰ − Z_ref)
            self.grad_axis
                .gemv_tr(2.0, &self.zmp_from_jerk, &self.residual, 0.0);
            self.gradient[axis * n..(axis + 1) * n].copy_from_slice(self.grad_axis.as_slice());
        }
    }

    /// The hard rows' coefficients in the QP's frame (rewritten only where a row's normal moved)
    /// and their bounds less the free response.
    fn build_constraint_rows(&mut self) {
        let n = self.n;
        let nv = 2 * n;
        let m = self.lower.len();
        let rpk = self.rpk;
        for k in 1..=n {
            let i = k - 1;
            let zs = Vector2::new(self.free_zmp[0][i], self.free_zmp[1][i]);
            let xs = Vector2::new(self.free_capture[0][i], self.free_capture[1][i]);
            for j in 0..rpk {
                let r = i * rpk + j;
                let capture = self.capture_at[k] && j == self.row_count[k];
                if j >= self.row_count[k] && !capture {
                    self.lower[r] = f64::NEG_INFINITY;
                    self.upper[r] = f64::INFINITY;
                    continue;
                }
                let row = if capture {
                    self.capture_rows[k]
                } else {
                    self.rows[r]
                };
                let normal = unrotate(self.frame, row.normal);
                let kept = self.normal_in_c[r];
                if (normal - kept).amax() > FRAME_NORMAL_TOLERANCE
                    || !kept.x.is_finite()
                    || self.capture_in_c[r] != capture
                {
                    self.normal_in_c[r] = normal;
                    self.capture_in_c[r] = capture;
                    self.hard_matrix_stale = true;
                    let from_jerk = if capture {
                        &self.capture_from_jerk
                    } else {
                        &self.zmp_from_jerk
                    };
                    for u in 0..n {
                        let pz = from_jerk[(i, u)];
                        self.ineq[r + u * m] = normal.x * pz;
                        self.ineq[r + (n + u) * m] = normal.y * pz;
                    }
                }
                // a·(P_zs X⁰ + P_zu R U) ∈ [l, u] with a the row's normal as held in C, in world
                // axes:  ⇒  (Rᵀa)·P_zu U ∈ [l − a·P_zs X⁰, u − a·P_zs X⁰]; likewise for ξ
                let start = if capture { xs } else { zs };
                let free = rotate(self.frame, self.normal_in_c[r]).dot(&start);
                self.lower[r] = row.lower - free;
                self.upper[r] = row.upper - free;
            }
        }
        debug_assert_eq!(self.ineq.len(), m * nv);
    }

    /// Turns the QP's frame with the support polygons: $\psi$ such that the first live row's
    /// normal, seen in the frame, is the one held in $\mathbf C$. Kept when there is no such row
    /// (first tick, or all rows stale).
    fn follow_frame(&mut self) {
        let rpk = self.rpk;
        let live = (1..=self.n).find_map(|k| (self.row_count[k] > 0).then_some((k - 1) * rpk));
        let Some(r) = live else { return };
        let (world, held) = (self.rows[r].normal, self.normal_in_c[r]);
        // R(ψ) held = world: (cos ψ, sin ψ) = world / held as complex numbers (both unit)
        let c = world.x * held.x + world.y * held.y;
        let s = world.y * held.x - world.x * held.y;
        let norm = (c * c + s * s).sqrt();
        if norm.is_finite() && norm > 0.5 {
            self.frame = Vector2::new(c / norm, s / norm);
        }
    }

    /// One MPC tick; see [`com_mpc_step`](super::com_mpc_step).
    pub(crate) fn step(
        &mut self,
        model: &ComMpcModel,
        time: f64,
        measured: &ComState,
        plan: &ContactPlan,
    ) -> Result<MpcOutput<'_>, ComMpcError> {
        debug_assert!(self.fits(model), "workspace built for another model");
        self.check_input(model, time, measured, plan)?;
        let (x0, feedback) = self.start_state(model, time, measured);

        self.update_geometry(model, plan);
        self.update_height(model, plan, &x0.axis(2));
        let matrices_changed = self.update_matrices(model);
        self.build_linear_terms(&x0);

        // ---- solve: hard problem first (if requested and formable), else / then the soft one
        let mut o = SolveOutcome {
            iterations: 0,
            matrix_updated: false,
            hard_outcome: HardConstraints::Disabled,
            solved: false,
            status: SolveStatus::Unsolved,
            capture: CapturePoint::None,
        };
        self.solve_hard(&mut o);
        if !o.solved {
            self.solve_soft(&mut o);
        }
        let SolveOutcome {
            iterations,
            matrix_updated,
            hard_outcome,
            solved,
            mut status,
            capture,
        } = o;

        // ---- trajectory
        let source = if solved {
            self.write_trajectory(model, time, &x0);
            if self.trajectory.is_finite() {
                TrajectorySource::Solved
            } else {
                status = SolveStatus::NumericalError;
                self.fallback_trajectory(model, time, &x0)
            }
        } else {
            self.fallback_trajectory(model, time, &x0)
        };
        self.has_trajectory = true;
        self.last_time = Some(time);
        self.fill_report(model, time, &x0, source != TrajectorySource::HeldPrevious);
        let r = &mut self.report;
        r.status = status;
        r.hard_constraints = hard_outcome;
        r.feedback = feedback;
        r.source = source;
        r.iterations = iterations;
        r.hessian_updated = matrices_changed;
        r.constraint_matrix_updated = matrix_updated;
        r.capture_point = if hard_outcome == HardConstraints::Enforced {
            capture
        } else {
            CapturePoint::None
        };
        Ok(MpcOutput {
            trajectory: &self.trajectory,
            report: &self.report,
        })
    }

    /// Keeps K (and the matrices) unless some knot's K moved beyond the tolerance; rebuilds the
    /// ZMP prediction and the Hessian when K or the weights moved. Returns whether the matrices
    /// changed.
    fn update_matrices(&mut self, model: &ComMpcModel) -> bool {
        let s = &model.settings;
        // Keep K (and the matrices) unless some knot's K moved beyond the tolerance.
        let k_moved = self
            .k_new
            .iter()
            .zip(&self.k_used)
            .any(|(a, b)| (a - b).abs() > s.k_tolerance);
        let w_moved = self.weight_new != self.weight_used;
        let matrices_changed = k_moved || w_moved;
        if k_moved {
            self.k_used.copy_from_slice(&self.k_new);
            self.rebuild_zmp_prediction(model);
            // every row's coefficients are stale now, also those of rows switched off this tick
            self.normal_in_c
                .iter_mut()
                .for_each(|v| *v = Vector2::new(f64::NAN, f64::NAN));
        }
        if matrices_changed {
            self.weight_used.copy_from_slice(&self.weight_new);
            self.build_hessian(model);
            self.hard_hessian_stale = true;
            self.soft_hessian_stale = true;
        }
        matrices_changed
    }

    /// The hard problem's solve, when requested and formable (the capture-point rows dropped
    /// when they leave it infeasible), into `o`.
    fn solve_hard(&mut self, o: &mut SolveOutcome) {
        let n = self.n;
        if let Some(solver) = self.hard_solver.as_mut() {
            if let Some(knot) = (1..=n).find(|&k| self.collapsed[k]) {
                o.hard_outcome = HardConstraints::Dropped(DropReason::CollapsedSupport { knot });
            } else {
                let mut ok = true;
                o.matrix_updated = self.hard_matrix_stale;
                if self.hard_hessian_stale {
                    ok &= solver.update_hessian(&self.hessian).is_ok();
                }
                if self.hard_matrix_stale {
                    ok &= solver.update_ineq_matrix(&self.ineq).is_ok();
                }
                ok &= solver.update_linear_cost(&self.gradient).is_ok();
                ok &= solver.update_ineq_bounds(&self.lower, &self.upper).is_ok();
                self.hard_hessian_stale = false;
                self.hard_matrix_stale = false;
                o.status = if ok {
                    solver.solve()
                } else {
                    SolveStatus::NumericalError
                };
                o.iterations += solver.solution().iterations;
                let any_capture = self.capture_at.iter().any(|&c| c);
                o.capture = if any_capture {
                    CapturePoint::Held
                } else {
                    CapturePoint::None
                };
                if ok && any_capture && !o.status.is_usable() {
                    // the line's capture point out of reach: the ZMP rows alone
                    for k in 1..=n {
                        if std::mem::take(&mut self.capture_at[k]) {
                            let r = (k - 1) * self.rpk + self.row_count[k];
                            self.lower[r] = f64::NEG_INFINITY;
                            self.upper[r] = f64::INFINITY;
                        }
                    }
                    o.capture = CapturePoint::Dropped;
                    o.status = if solver.update_ineq_bounds(&self.lower, &self.upper).is_ok() {
                        solver.solve()
                    } else {
                        SolveStatus::NumericalError
                    };
                    o.iterations += solver.solution().iterations;
                }
                let sol = solver.solution();
                if o.status.is_usable() && sol.x.iter().all(|v| v.is_finite()) {
                    self.jerks.copy_from_slice(sol.x);
                    self.jerks_to_world();
                    o.hard_outcome = HardConstraints::Enforced;
                    o.solved = true;
                } else {
                    o.hard_outcome = HardConstraints::Dropped(DropReason::Solver(o.status));
                }
            }
        }
    }

    /// The soft problem's solve (no rows), into `o`.
    fn solve_soft(&mut self, o: &mut SolveOutcome) {
        let solver = &mut self.soft_solver;
        let mut ok = true;
        if self.soft_hessian_stale {
            ok &= solver.update_hessian(&self.hessian).is_ok();
            self.soft_hessian_stale = false;
        }
        ok &= solver.update_linear_cost(&self.gradient).is_ok();
        o.status = if ok {
            solver.solve()
        } else {
            SolveStatus::NumericalError
        };
        let sol = solver.solution();
        o.iterations += sol.iterations;
        if o.status.is_usable() && sol.x.iter().all(|v| v.is_finite()) {
            self.jerks.copy_from_slice(sol.x);
            self.jerks_to_world();
            o.solved = true;
        }
    }

    /// The solution's jerks, in the QP's frame, turned to world axes.
    fn jerks_to_world(&mut self) {
        let n = self.n;
        for j in 0..n {
            let w = rotate(self.frame, Vector2::new(self.jerks[j], self.jerks[n + j]));
            self.jerks[j] = w.x;
            self.jerks[n + j] = w.y;
        }
    }

    /// Knot states of x and y from the jerks, z from the height profile.
    fn write_trajectory(&mut self, model: &ComMpcModel, time: f64, x0: &ComState) {
        let n = self.n;
        let dt = model.dt();
        let (jx, jy) = self.jerks.split_at(n);
        self.trajectory.set_start_time(time);
        let (knots, jerks) = self.trajectory.parts_mut();
        knots[0] = *x0;
        knots[0].set_axis(2, &self.z_states[0]);
        for j in 0..n {
            let u = Vector3::new(jx[j], jy[j], self.z_jerk[j]);
            jerks[j] = u;
            let prev = knots[j];
            // X^{j+1} = A X^j + B u_j per axis (paper Eq. 12); z from the height profile
            let mut next = ComState::default();
            for axis in 0..2 {
                next.set_axis(axis, &propagate(&prev.axis(axis), u[axis], dt));
            }
            next.set_axis(2, &self.z_states[j + 1]);
            knots[j + 1] = next;
        }
    }

    /// Nothing solved: keep the previous trajectory if there is one, else zero jerk from `x0`.
    fn fallback_trajectory(
        &mut self,
        model: &ComMpcModel,
        time: f64,
        x0: &ComState,
    ) -> TrajectorySource {
        if self.has_trajectory && self.trajectory.is_finite() {
            return TrajectorySource::HeldPrevious;
        }
        self.jerks.iter_mut().for_each(|u| *u = 0.0);
        self.write_trajectory(model, time, x0);
        if !self.trajectory.is_finite() {
            // Only a start state near overflow gets here: hold it still.
            let hold = ComState::at_rest(measured_or_zero(x0));
            let (knots, jerks) = self.trajectory.parts_mut();
            knots.iter_mut().for_each(|k| *k = hold);
            jerks.iter_mut().for_each(|j| *j = Vector3::zeros());
        }
        TrajectorySource::ZeroJerk
    }

    fn fill_report(&mut self, model: &ComMpcModel, time: f64, x0: &ComState, exact_knots: bool) {
        let n = self.n;
        let alpha = model.settings.jerk_weight;
        let dt = model.dt();
        let mut cost = 0.0;
        for k in 0..=n {
            let kk = if k == 0 { self.k0 } else { self.k_used[k - 1] };
            let st = if k == 0 {
                *x0
            } else if exact_knots {
                self.trajectory.knots()[k]
            } else {
                // a held trajectory: its state at this tick's knot times
                self.trajectory.sample(time + k as f64 * dt).state
            };
            // Z = C − K C̈ (paper Eq. 11)
            let z = Vector2::new(
                st.position.x - kk * st.acceleration.x,
                st.position.y - kk * st.acceleration.y,
            );
            let r = &mut self.report;
            r.support[k] = self.polygons[k].kind();
            r.margins[k] = self.polygons[k].margin(&z);
            r.zmp[k] = z;
            r.zmp_reference[k] = self.zmp_ref[k];
            r.k[k] = kk;
            r.support_height[k] = self.support_height[k];
            if k >= 1 {
                cost += self.weight_used[k - 1] * (z - self.zmp_ref[k]).norm_squared();
            }
        }
        for u in &self.jerks {
            cost += alpha * u * u;
        }
        self.report.cost = cost;
        self.report.k_clamped = self.k_clamped;
    }
}

/// The identity, column-major.
fn identity(n: usize) -> Vec<f64> {
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        h[i + i * n] = 1.0;
    }
    h
}

fn measured_or_zero(x: &ComState) -> Vector3<f64> {
    if x.position.iter().all(|v| v.is_finite()) {
        x.position
    } else {
        Vector3::zeros()
    }
}

/// The point of the segment from the support centroid `c` toward the centroid of all feet that
/// lies farthest along it while keeping `margin` inside every edge of `poly` ([`ZmpReference::Inset`]).
fn inset_reference(
    poly: &SupportPolygon,
    c: Vector2<f64>,
    feet: &[Vector3<f64>],
    margin: f64,
) -> Vector2<f64> {
    if poly.kind() != SupportKind::Polygon || feet.is_empty() {
        return c;
    }
    let mut neutral = Vector2::zeros();
    for f in feet {
        neutral += f.xy();
    }
    neutral /= feet.len() as f64;
    let d = neutral - c;
    let mut lambda: f64 = 1.0;
    for e in poly.edges() {
        let room = e.distance(&c) - margin;
        if room <= 0.0 {
            return c;
        }
        let rate = e.normal.dot(&d);
        if rate > 0.0 {
            lambda = lambda.min(room / rate);
        }
    }
    c + lambda * d
}
