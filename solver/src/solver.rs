//! [`QpSolver`]: set-up (the only allocation), `update_*`, `solve`, and the borrowed solution.
use crate::active_set::factor::HessianFactor;
use crate::active_set::working_set::NONE;
use crate::active_set::{self, ActiveSetWorkspace, Budget};
use crate::admm::{self, AdmmWorkspace};
use crate::info::SolveInfo;
use crate::ipm::{self, IpmWorkspace};
use crate::linalg::aligned::AVec;
use crate::linalg::{dispatch, Arch, Isa};
use crate::problem::{check_finite, check_len, Kind, ProblemData, QpDims, QpProblem};
use crate::residuals::{kkt_residuals, Residuals};
use crate::settings::{QpMethod, QpSettings, Tolerances};
use crate::solution::{ConstraintState, Solution};
use crate::status::{SettingsError, SetupError, SolveStatus, UpdateError};
use std::time::Instant;

/// The rounding uncertainty of the duality gap, relative to its largest term (a few tens of
/// ulps: the terms are sums over every row and column).
const GAP_ROUNDING: f64 = 32.0 * f64::EPSILON;

/// The interior point's own targets as a fraction of the tolerances.
const IPM_TARGET_FRACTION: f64 = 0.1;

/// Which method's iterate a failed solve returns.
#[derive(Clone, Copy)]
enum Iterate {
    ActiveSet,
    Admm,
    InteriorPoint,
}

/// Multipliers given to [`QpSolver::warm_start`]; an empty slice means "unknown".
#[derive(Clone, Copy, Debug, Default)]
pub struct WarmDuals<'a> {
    /// Multipliers of the equality rows (length $m_{eq}$ or empty).
    pub y_eq: &'a [f64],
    /// Multipliers of the inequality rows (length $m$ or empty).
    pub y_ineq: &'a [f64],
    /// Multipliers of the simple bounds (length $n$ or empty).
    pub y_bounds: &'a [f64],
}

#[derive(Clone, Debug)]
struct Output {
    status: SolveStatus,
    x: AVec,
    /// Multipliers and states of every constraint by index (`0..m_eq` the equality rows, then
    /// the `m` inequality rows, then the `n` bounds; [`Solution`] borrows the three parts), so
    /// that a working-set entry writes its own without asking which kind it is.
    y: AVec,
    state: Vec<ConstraintState>,
    m_eq: usize,
    m: usize,
    iterations: usize,
    objective: f64,
    /// Inequality rows and bounds whose multiplier or state may be non-zero (so that clearing
    /// costs what the active set costs, not $m + n$), unless `all_dirty`.
    touched: Vec<usize>,
    n_touched: usize,
    all_dirty: bool,
}

/// The active set's answer kept while the interior point of the reliable preset looks for a
/// better one (a `SolvedInaccurate` point, or an infeasibility certificate's iterate), so that
/// the fall-back never makes the answer worse.
#[derive(Clone, Debug)]
struct KeptAnswer {
    x: AVec,
    y: AVec,
    state: Vec<ConstraintState>,
    info: SolveInfo,
}

impl KeptAnswer {
    fn new(d: QpDims) -> Self {
        let n_con = d.m_eq + d.m + d.n;
        Self {
            x: AVec::filled(0.0, d.n),
            y: AVec::filled(0.0, n_con),
            state: vec![ConstraintState::Inactive; n_con],
            info: SolveInfo::default(),
        }
    }

    fn keep(&mut self, o: &Output, info: &SolveInfo) {
        self.x.copy_from_slice(&o.x);
        self.y.copy_from_slice(&o.y);
        self.state.copy_from_slice(&o.state);
        self.info = *info;
    }

    /// Puts the kept answer back (the fall-back's iteration count stays in `info`).
    fn restore(&self, o: &mut Output, info: &mut SolveInfo) {
        o.x.copy_from_slice(&self.x);
        o.y.copy_from_slice(&self.y);
        o.state.copy_from_slice(&self.state);
        o.all_dirty = true;
        let ipm_iterations = info.ipm_iterations;
        *info = self.info;
        info.ipm_iterations = ipm_iterations;
    }
}

impl Output {
    fn new(d: QpDims) -> Self {
        let n_con = d.m_eq + d.m + d.n;
        Self {
            status: SolveStatus::Unsolved,
            x: AVec::filled(0.0, d.n),
            y: AVec::filled(0.0, n_con),
            state: vec![ConstraintState::Inactive; n_con],
            m_eq: d.m_eq,
            m: d.m,
            iterations: 0,
            objective: 0.0,
            touched: vec![0; n_con + d.n],
            n_touched: 0,
            all_dirty: false,
        }
    }

    fn y_eq(&self) -> &[f64] {
        &self.y[..self.m_eq]
    }

    fn y_ineq(&self) -> &[f64] {
        &self.y[self.m_eq..self.m_eq + self.m]
    }

    fn y_bounds(&self) -> &[f64] {
        &self.y[self.m_eq + self.m..]
    }

    fn eq_state(&self) -> &[ConstraintState] {
        &self.state[..self.m_eq]
    }

    fn ineq_state(&self) -> &[ConstraintState] {
        &self.state[self.m_eq..self.m_eq + self.m]
    }

    fn bound_state(&self) -> &[ConstraintState] {
        &self.state[self.m_eq + self.m..]
    }

    /// Sets the multiplier and state of constraint `idx` (any kind).
    #[inline(always)]
    fn set(&mut self, idx: usize, y: f64, state: ConstraintState) {
        self.y[idx] = y;
        self.state[idx] = state;
        if self.n_touched < self.touched.len() {
            self.touched[self.n_touched] = idx;
            self.n_touched += 1;
        } else {
            self.all_dirty = true;
        }
    }

    /// Every multiplier zero, every state `Inactive`.
    #[inline(always)]
    fn clear_duals(&mut self) {
        if self.all_dirty {
            self.y.fill(0.0);
            self.state.fill(ConstraintState::Inactive);
            self.all_dirty = false;
        } else {
            self.y[..self.m_eq].fill(0.0);
            self.state[..self.m_eq].fill(ConstraintState::Inactive);
            for &i in &self.touched[..self.n_touched] {
                self.y[i] = 0.0;
                self.state[i] = ConstraintState::Inactive;
            }
        }
        self.n_touched = 0;
    }
}

/// Dense convex QP solver: workspace sized at set-up, data updated in place, warm-started.
///
/// $$\min_x \tfrac12 x^\top H x + g^\top x \quad\text{s.t.}\quad A_{eq} x = b_{eq},\;
///   lo \le C x \le hi,\; lb \le x \le ub$$
///
/// # Examples
/// ```
/// use hylo_solver::{QpProblem, QpSettings, QpSolver, SolveStatus};
/// // min ½‖x‖² − x₀ − x₁  s.t.  x₀ + x₁ ≤ 1,  0 ≤ x ≤ 0.8
/// let h = [1.0, 0.0, 0.0, 1.0];
/// let g = [-1.0, -1.0];
/// let c = [1.0, 1.0]; // 1×2, column-major
/// let p = QpProblem {
///     h: &h, g: &g, c: &c, lo: &[f64::NEG_INFINITY], hi: &[1.0],
///     lb: &[0.0, 0.0], ub: &[0.8, 0.8], ..Default::default()
/// };
/// let mut qp = QpSolver::setup(&p, QpSettings::default()).unwrap();
/// assert_eq!(qp.solve(), SolveStatus::Solved);
/// let sol = qp.solution();
/// assert!((sol.x[0] - 0.5).abs() < 1e-12 && (sol.x[1] - 0.5).abs() < 1e-12);
/// assert!((sol.y_ineq[0] - 0.5).abs() < 1e-12); // Hx + g + Cᵀy = 0
/// ```
#[derive(Clone, Debug)]
pub struct QpSolver {
    settings: QpSettings,
    isa: Isa,
    data: ProblemData,
    factor: HessianFactor,
    asw: ActiveSetWorkspace,
    admm: AdmmWorkspace,
    ipm: IpmWorkspace,
    out: Output,
    kept: KeptAnswer,
    info: SolveInfo,
    hx: AVec,
    r: AVec,
    /// Multipliers of the working set by position (scratch of the residuals).
    y_ws: AVec,
    /// Working-set positions that are simple bounds (the first `n_ws_bounds`) and rows (the
    /// first `n_ws_rows`), split once per solve so that the write-out and the residuals loop
    /// over each without asking every entry its kind.
    ws_bound_pos: Vec<usize>,
    n_ws_bounds: usize,
    ws_row_pos: Vec<usize>,
    n_ws_rows: usize,
}

fn factorize(
    isa: Isa,
    f: &mut HessianFactor,
    h: &[f64],
    s: &QpSettings,
) -> Result<(), UpdateError> {
    dispatch!(isa, (f: &mut HessianFactor, h: &[f64], s: &QpSettings) -> Result<(), UpdateError>, |arch| {
        f.factorize(arch, h, s)
    })
}

/// Validates `h` and, unless it equals the stored $H$, factorises it; returns whether it
/// changed. Compiled for the detected instruction set as one unit.
fn check_and_factorize(
    isa: Isa,
    d: &ProblemData,
    f: &mut HessianFactor,
    h: &[f64],
    s: &QpSettings,
) -> Result<bool, UpdateError> {
    dispatch!(isa, (d: &ProblemData, f: &mut HessianFactor, h: &[f64], s: &QpSettings) -> Result<bool, UpdateError>, |arch| {
        d.check_hessian(arch, h, s.symmetry_tol)?;
        if d.same_hessian(h) {
            return Ok(false);
        }
        f.factorize(arch, h, s)?;
        Ok(true)
    })
}

fn check_hessian(isa: Isa, d: &ProblemData, h: &[f64], tol: f64) -> Result<(), UpdateError> {
    dispatch!(isa, (d: &ProblemData, h: &[f64], tol: f64) -> Result<(), UpdateError>, |arch| {
        d.check_hessian(arch, h, tol)
    })
}

impl QpSolver {
    /// Validates the settings and the data, allocates every buffer for the dimensions of `p`
    /// (see [`QpProblem::dims`]) and factorises $H$. This is the only call that allocates.
    ///
    /// # Errors
    /// [`SetupError::Settings`] for settings out of range; [`SetupError::Data`] for a length
    /// that does not match the dimensions, a NaN or infinite entry, `lo > hi`, an asymmetric
    /// $H$, or an $H$ that is not positive semidefinite within tolerance.
    pub fn setup(p: &QpProblem<'_>, settings: QpSettings) -> Result<Self, SetupError> {
        settings.validate()?;
        let dims = p.dims();
        let mut data = ProblemData::zeros(dims);
        let isa = Isa::detect();
        check_hessian(isa, &data, p.h, settings.symmetry_tol)?;
        data.check_linear_cost(p.g)?;
        data.check_eq(p.a_eq, p.b_eq)?;
        data.check_ineq_matrix(p.c)?;
        data.check_ineq_bounds(p.lo, p.hi)?;
        data.check_simple_bounds(p.lb, p.ub)?;
        let mut factor = HessianFactor::new(dims.n);
        factorize(isa, &mut factor, p.h, &settings)?;
        data.set_hessian(p.h);
        data.set_linear_cost(p.g);
        data.set_eq_matrix(p.a_eq, |_| {});
        data.set_eq_rhs(p.b_eq);
        data.set_ineq_matrix(p.c, |_, _| {});
        data.set_ineq_bounds(p.lo, p.hi);
        data.set_simple_bounds(p.lb, p.ub);
        let n_con = data.n_con();
        Ok(Self {
            settings,
            isa,
            factor,
            asw: ActiveSetWorkspace::new(dims.n, dims.m, n_con),
            admm: AdmmWorkspace::new(dims.n, dims.m_eq, dims.m),
            ipm: IpmWorkspace::new(dims.n, n_con),
            out: Output::new(dims),
            kept: KeptAnswer::new(dims),
            info: SolveInfo::default(),
            hx: AVec::filled(0.0, dims.n),
            r: AVec::filled(0.0, dims.n),
            y_ws: AVec::filled(0.0, dims.n.max(1)),
            ws_bound_pos: vec![0; dims.n + 1],
            n_ws_bounds: 0,
            ws_row_pos: vec![0; dims.n + 1],
            n_ws_rows: 0,
            data,
        })
    }

    /// Set-up for dimensions only: $H = I$, $g = 0$, $A_{eq} = 0$, $b_{eq} = 0$, $C = 0$, every
    /// bound infinite. Fill in the data with the `update_*` calls.
    ///
    /// # Errors
    /// [`SetupError::Settings`] for settings out of range.
    pub fn with_dims(dims: QpDims, settings: QpSettings) -> Result<Self, SetupError> {
        let QpDims { n, m_eq, m } = dims;
        let mut h = vec![0.0; n * n];
        for j in 0..n {
            h[j * n + j] = 1.0;
        }
        let (g, a_eq, b_eq, c) = (
            vec![0.0; n],
            vec![0.0; m_eq * n],
            vec![0.0; m_eq],
            vec![0.0; m * n],
        );
        let (lo, hi) = (vec![f64::NEG_INFINITY; m], vec![f64::INFINITY; m]);
        let p = QpProblem {
            h: &h,
            g: &g,
            a_eq: &a_eq,
            b_eq: &b_eq,
            c: &c,
            lo: &lo,
            hi: &hi,
            lb: &[],
            ub: &[],
        };
        Self::setup(&p, settings)
    }

    /// Dimensions fixed at set-up.
    pub fn dims(&self) -> QpDims {
        QpDims {
            n: self.data.n,
            m_eq: self.data.m_eq,
            m: self.data.m,
        }
    }

    /// Current settings.
    pub fn settings(&self) -> &QpSettings {
        &self.settings
    }

    /// Replaces the settings. A change of `prox_eps` or `pd_tol` refactorises $H$.
    ///
    /// # Errors
    /// [`SettingsError::OutOfRange`] for a bad field (or a `prox_eps`/`pd_tol` under which the
    /// current $H$ is no longer accepted); the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_settings(&mut self, settings: QpSettings) -> Result<(), SettingsError> {
        settings.validate()?;
        if settings.prox_eps != self.settings.prox_eps
            || settings.pd_tol != self.settings.pd_tol
            || settings.psd_tol != self.settings.psd_tol
        {
            factorize(self.isa, &mut self.factor, &self.data.h, &settings)
                .map_err(|_| SettingsError::OutOfRange { name: "prox_eps" })?;
            self.asw.rows_valid = false;
        }
        self.settings = settings;
        Ok(())
    }

    fn mark_updated(&mut self) {
        self.out.status = SolveStatus::Unsolved;
    }

    /// Replaces $H$ (column-major `n×n`, symmetric, positive semidefinite) and refactorises it,
    /// unless it is unchanged.
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length, a non-finite entry, asymmetry, or an $H$ that is not
    /// positive semidefinite within `prox_eps`; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_hessian(&mut self, h: &[f64]) -> Result<(), UpdateError> {
        if !check_and_factorize(self.isa, &self.data, &mut self.factor, h, &self.settings)? {
            return Ok(());
        }
        self.data.set_hessian(h);
        self.asw.rows_valid = false;
        self.admm.kkt_valid = false;
        self.mark_updated();
        Ok(())
    }

    /// Replaces $g$ (length $n$).
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length or a non-finite entry; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_linear_cost(&mut self, g: &[f64]) -> Result<(), UpdateError> {
        let d = &mut self.data;
        // Compiled for the detected instruction set (the checks vectorise).
        dispatch!(self.isa, (d: &mut ProblemData, g: &[f64]) -> Result<(), UpdateError>, |arch| {
            let _ = arch;
            d.check_set_linear_cost(g)
        })?;
        self.mark_updated();
        Ok(())
    }

    /// Replaces $A_{eq}$ (column-major $m_{eq} \times n$) and $b_{eq}$.
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length or a non-finite entry; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_eq(&mut self, a_eq: &[f64], b_eq: &[f64]) -> Result<(), UpdateError> {
        self.data.check_eq(a_eq, b_eq)?;
        let pos_of = &self.asw.ws.pos_of;
        let (mut rows_invalid, mut structural, mut any) = (false, false, false);
        let kinds = self.data.set_eq_matrix(a_eq, |i| {
            any = true;
            if pos_of[i] != NONE {
                rows_invalid = true;
            } else {
                structural = true;
            }
        });
        self.data.set_eq_rhs(b_eq);
        self.asw.rows_valid &= !rows_invalid;
        self.asw.structure_changed |= structural || kinds;
        self.admm.kkt_valid &= !any;
        self.mark_updated();
        Ok(())
    }

    /// Replaces $b_{eq}$ only.
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length or a non-finite entry; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_eq_rhs(&mut self, b_eq: &[f64]) -> Result<(), UpdateError> {
        self.data.check_eq_rhs(b_eq)?;
        self.data.set_eq_rhs(b_eq);
        self.mark_updated();
        Ok(())
    }

    /// Replaces $C$ (column-major $m \times n$). Only rows that changed and are in the working
    /// set invalidate its factorisation.
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length or a non-finite entry; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_ineq_matrix(&mut self, c: &[f64]) -> Result<(), UpdateError> {
        self.data.check_ineq_matrix(c)?;
        let pos_of = &self.asw.ws.pos_of;
        let m_eq = self.data.m_eq;
        let (mut rows_invalid, mut structural, mut any) = (false, false, false);
        let kinds = self.data.set_ineq_matrix(c, |i, kind| {
            any = true;
            if pos_of[m_eq + i] != NONE {
                rows_invalid = true;
            } else if kind == Kind::Equality {
                // A redundant equality row changed: it may have become independent.
                structural = true;
            }
        });
        self.asw.rows_valid &= !rows_invalid;
        self.asw.structure_changed |= structural || kinds;
        self.admm.kkt_valid &= !any;
        self.mark_updated();
        Ok(())
    }

    /// Replaces $lo$ and $hi$ (length $m$; $\pm\infty$ allowed; `lo[i] == hi[i]` is an
    /// equality; both infinite switches the row off).
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length, NaN, or `lo > hi`; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_ineq_bounds(&mut self, lo: &[f64], hi: &[f64]) -> Result<(), UpdateError> {
        let d = &mut self.data;
        // Compiled for the detected instruction set (the checks vectorise).
        let structural = dispatch!(self.isa, (d: &mut ProblemData, lo: &[f64], hi: &[f64]) -> Result<bool, UpdateError>, |arch| {
            let _ = arch;
            d.check_set_ineq_bounds(lo, hi)
        })?;
        self.asw.structure_changed |= structural;
        self.mark_updated();
        Ok(())
    }

    /// Replaces the simple bounds $lb$, $ub$ (length $n$, or both empty for none).
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length, NaN, or `lb > ub`; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn update_bounds(&mut self, lb: &[f64], ub: &[f64]) -> Result<(), UpdateError> {
        let d = &mut self.data;
        // Compiled for the detected instruction set (the checks vectorise).
        let structural = dispatch!(self.isa, (d: &mut ProblemData, lb: &[f64], ub: &[f64]) -> Result<bool, UpdateError>, |arch| {
            let _ = arch;
            d.check_set_simple_bounds(lb, ub)
        })?;
        self.asw.structure_changed |= structural;
        self.mark_updated();
        Ok(())
    }

    /// Warm start from a primal point and, optionally, multipliers: the next solve starts from
    /// the active set they imply (constraints with a non-zero multiplier, or, without
    /// multipliers, constraints that `x` meets within $10^{-7}\max(1, |b|)$), the proximal
    /// rounds from `x`, and ADMM from $(x, y)$. Applies to the next solve even when
    /// [`QpSettings::warm_start`] is off.
    ///
    /// # Errors
    /// [`UpdateError`] for a wrong length or a non-finite entry; the solver is then unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn warm_start(
        &mut self,
        x: &[f64],
        duals: Option<WarmDuals<'_>>,
    ) -> Result<(), UpdateError> {
        let d = &self.data;
        check_len("x", x, d.n)?;
        check_finite("x", x)?;
        if let Some(y) = duals {
            for (name, v, len) in [
                ("y_eq", y.y_eq, d.m_eq),
                ("y_ineq", y.y_ineq, d.m),
                ("y_bounds", y.y_bounds, d.n),
            ] {
                if !v.is_empty() {
                    check_len(name, v, len)?;
                    check_finite(name, v)?;
                }
            }
        }
        let (m_eq, m, n) = (d.m_eq, d.m, d.n);
        self.asw.warm_len = 0;
        match duals {
            Some(y) if !y.y_ineq.is_empty() || !y.y_bounds.is_empty() => {
                for (i, &v) in y.y_ineq.iter().enumerate() {
                    if v != 0.0 {
                        self.asw.push_guess(m_eq + i, v.signum(), v.abs());
                    }
                }
                for (j, &v) in y.y_bounds.iter().enumerate() {
                    if v != 0.0 {
                        self.asw.push_guess(m_eq + m + j, v.signum(), v.abs());
                    }
                }
            }
            _ => {
                let near = |a: f64, b: f64| (a - b).abs() <= 1e-7 * b.abs().max(1.0);
                for &i in d.ineq_check() {
                    let ax: f64 = (0..n).map(|j| d.c[i * n + j] * x[j]).sum();
                    if d.hi()[i].is_finite() && near(ax, d.hi()[i]) {
                        self.asw.push_guess(m_eq + i, 1.0, 0.0);
                    } else if d.lo()[i].is_finite() && near(ax, d.lo()[i]) {
                        self.asw.push_guess(m_eq + i, -1.0, 0.0);
                    }
                }
                for &j in d.bound_check() {
                    if d.ub()[j].is_finite() && near(x[j], d.ub()[j]) {
                        self.asw.push_guess(m_eq + m + j, 1.0, 0.0);
                    } else if d.lb()[j].is_finite() && near(x[j], d.lb()[j]) {
                        self.asw.push_guess(m_eq + m + j, -1.0, 0.0);
                    }
                }
            }
        }
        self.asw.guess_pending = true;
        self.asw.x_prox.copy_from_slice(x);
        self.asw.have_x = true;
        let y = duals.unwrap_or_default();
        self.admm.set_warm(x, y.y_eq, y.y_ineq, y.y_bounds);
        Ok(())
    }

    /// Starts the next solve from the given active set (for instance a previous
    /// [`Solution`]'s states, shifted by one knot of a horizon). `AtLower`/`AtUpper` entries
    /// are guessed active; the others are ignored (equalities always enter).
    ///
    /// # Errors
    /// [`UpdateError::DimensionMismatch`] for slices of the wrong length; the solver is then
    /// unchanged.
    ///
    /// # Allocation
    /// None.
    pub fn set_active_set(
        &mut self,
        ineq: &[ConstraintState],
        bounds: &[ConstraintState],
    ) -> Result<(), UpdateError> {
        let (m_eq, m, n) = (self.data.m_eq, self.data.m, self.data.n);
        if ineq.len() != m {
            return Err(UpdateError::DimensionMismatch {
                name: "ineq",
                expected: m,
                found: ineq.len(),
            });
        }
        if bounds.len() != n {
            return Err(UpdateError::DimensionMismatch {
                name: "bounds",
                expected: n,
                found: bounds.len(),
            });
        }
        self.asw.warm_len = 0;
        for (base, states) in [(m_eq, ineq), (m_eq + m, bounds)] {
            for (i, st) in states.iter().enumerate() {
                match st {
                    ConstraintState::AtLower => self.asw.push_guess(base + i, -1.0, 0.0),
                    ConstraintState::AtUpper => self.asw.push_guess(base + i, 1.0, 0.0),
                    _ => {}
                }
            }
        }
        self.asw.guess_pending = true;
        Ok(())
    }

    /// Forgets the previous active set, iterates and any pending warm start: the next solve is
    /// cold.
    pub fn reset_warm_start(&mut self) {
        self.asw.have_warm = false;
        self.asw.guess_pending = false;
        self.asw.have_x = false;
        self.asw.warm_len = 0;
        self.admm.have_warm = false;
    }

    /// Runs the portable kernels from now on, whatever the CPU supports: for comparing them with
    /// the detected ones (the solver's tests). Not part of the API.
    #[doc(hidden)]
    pub fn use_portable_kernels(&mut self) {
        self.isa = Isa::Portable;
    }

    /// Solves the QP with the current data.
    ///
    /// The active-set method runs first (unless [`QpSettings::method`] is
    /// [`QpMethod::Admm`]); if it hits its iteration cap, cycles or meets numerical trouble and
    /// [`QpSettings::fallback_to_admm`] is set, ADMM runs (and is polished). The returned
    /// status is also in [`Self::solution`] and [`Self::info`].
    ///
    /// # Panics
    /// Never.
    ///
    /// # Allocation
    /// None.
    pub fn solve(&mut self) -> SolveStatus {
        self.solve_phases()
    }

    /// The last solve's solution (finite numbers whatever the status).
    pub fn solution(&self) -> Solution<'_> {
        let o = &self.out;
        Solution {
            status: o.status,
            x: &o.x,
            y_eq: o.y_eq(),
            y_ineq: o.y_ineq(),
            y_bounds: o.y_bounds(),
            eq_state: o.eq_state(),
            ineq_state: o.ineq_state(),
            bound_state: o.bound_state(),
            iterations: o.iterations,
            objective: o.objective,
        }
    }

    /// Statistics and residuals of the last solve.
    pub fn info(&self) -> &SolveInfo {
        &self.info
    }

    /// The solve by its phases, each run with this CPU's kernels ([`dispatch!`] per phase, so
    /// that each phase is its own function: one function for the whole solve, at AVX2, took
    /// most of the workspace's compile time).
    fn solve_phases(&mut self) -> SolveStatus {
        let deadline = self.settings.time_limit.map(|t| Instant::now() + t);
        let mut info = SolveInfo {
            proximal: self.factor.eps > 0.0,
            ..Default::default()
        };
        let status = match self.settings.method {
            QpMethod::ActiveSet => {
                self.note_solve_phase();
                if self.factor.inverse_valid && !self.data.h_full_valid {
                    self.data.build_full_hessian();
                }
                let mut budget = Budget {
                    iter: 0,
                    max: self.settings.max_iter,
                    deadline,
                };
                let rep = self.active_set_phase(&mut budget);
                info.iterations = budget.iter;
                info.prox_rounds = rep.prox_rounds;
                info.warm_started = rep.warm_started;
                info.factorization_reused = rep.reused;
                info.method = QpMethod::ActiveSet;
                let st = match rep.status {
                    SolveStatus::Solved => self.finish_phase(rep.max_viol, &mut info),
                    SolveStatus::PrimalInfeasible if !self.certificate_phase() => {
                        SolveStatus::NumericalError
                    }
                    other => other,
                };
                let fallback = st.is_failure() && st != SolveStatus::TimeLimit;
                let as_status = st;
                let mut st = st;
                if self.settings.fallback_to_ipm
                    && st != SolveStatus::Solved
                    && st != SolveStatus::TimeLimit
                {
                    st = self.ipm_after_active_set(st, deadline, &mut info);
                }
                if fallback
                    && st.is_failure()
                    && st != SolveStatus::TimeLimit
                    && self.settings.fallback_to_admm
                {
                    info.active_set_status = as_status;
                    info.fallback_used = true;
                    if !self.admm.have_warm && self.out.x.iter().all(|v| v.is_finite()) {
                        let o = &self.out;
                        self.admm.set_warm(&o.x, o.y_eq(), o.y_ineq(), o.y_bounds());
                    }
                    self.admm_phase(deadline, &mut info)
                } else {
                    if !st.is_usable() && !info.fallback_used {
                        self.unusable_phase(&mut info, Iterate::ActiveSet);
                    }
                    st
                }
            }
            QpMethod::Admm => self.admm_phase(deadline, &mut info),
            QpMethod::InteriorPoint => self.run_ipm(deadline, &mut info),
        };
        info.status = status;
        self.out.status = status;
        self.out.iterations = info.iterations + info.admm_iterations + info.ipm_iterations;
        self.out.objective = info.objective;
        self.info = info;
        status
    }

    /// [`HessianFactor::note_solve`] with this CPU's kernels.
    fn note_solve_phase(&mut self) {
        let isa = self.isa;
        let f = &mut self.factor;
        dispatch!(isa, (f: &mut HessianFactor) -> (), |arch| { f.note_solve(arch) })
    }

    /// The active-set method ([`active_set::solve`]) with this CPU's kernels.
    fn active_set_phase(&mut self, budget: &mut Budget) -> active_set::Report {
        let isa = self.isa;
        let this = self;
        dispatch!(isa, (this: &mut QpSolver, budget: &mut Budget) -> active_set::Report, |arch| {
            active_set::solve(arch, &this.data, &this.factor, &this.settings, &mut this.asw, budget)
        })
    }

    /// [`Self::finish_active_set`] with this CPU's kernels.
    fn finish_phase(&mut self, max_viol: f64, info: &mut SolveInfo) -> SolveStatus {
        let isa = self.isa;
        let this = self;
        dispatch!(isa, (this: &mut QpSolver, max_viol: f64, info: &mut SolveInfo) -> SolveStatus, |arch| {
            this.finish_active_set(arch, max_viol, info)
        })
    }

    /// [`Self::run_admm`] with this CPU's kernels.
    fn admm_phase(&mut self, deadline: Option<Instant>, info: &mut SolveInfo) -> SolveStatus {
        let isa = self.isa;
        let this = self;
        dispatch!(isa, (this: &mut QpSolver, deadline: Option<Instant>, info: &mut SolveInfo) -> SolveStatus, |arch| {
            this.run_admm(arch, deadline, info)
        })
    }

    /// [`Self::write_unusable`] with this CPU's kernels.
    fn unusable_phase(&mut self, info: &mut SolveInfo, from: Iterate) {
        let isa = self.isa;
        let this = self;
        dispatch!(isa, (this: &mut QpSolver, info: &mut SolveInfo, from: Iterate) -> (), |arch| {
            this.write_unusable(arch, info, from)
        })
    }

    /// [`Self::active_set_certificate_holds`] with this CPU's kernels.
    fn certificate_phase(&mut self) -> bool {
        let isa = self.isa;
        let this = self;
        dispatch!(isa, (this: &mut QpSolver) -> bool, |arch| {
            this.active_set_certificate_holds(arch)
        })
    }

    /// Writes the working set's solution to the output, refines it once if the stationarity
    /// residual is too large, and classifies it.
    #[inline(always)]
    fn finish_active_set<A: Arch>(
        &mut self,
        arch: A,
        max_viol: f64,
        info: &mut SolveInfo,
    ) -> SolveStatus {
        self.split_working_set();
        self.write_working_set(arch);
        let mut res = self.residuals_active(arch, Some(max_viol));
        let target = self.settings.dual_target(self.data.g_scale);
        let eps = self.factor.eps;
        let mut st = self.classify(&res);
        for _ in 0..2 {
            let good = res.dual <= target
                && res.primal <= self.settings.primal_tol
                && st == SolveStatus::Solved;
            if good || !(res.dual.is_finite() && res.primal.is_finite()) {
                break;
            }
            if eps > 0.0 {
                // The factor is of H + εI: refine the proximal subproblem, whose residual is
                // r + ε (x − x_k).
                for ((r, x), xp) in self.r.iter_mut().zip(&self.out.x).zip(&self.asw.x_prox) {
                    *r += eps * (x - xp);
                }
            }
            active_set::refine(arch, &self.data, &self.factor, &mut self.asw, &self.r);
            info.refinement_steps += 1;
            self.write_working_set(arch);
            res = self.residuals_active(arch, None);
            st = self.classify(&res);
        }
        self.asw.x_prox.copy_from_slice(&self.out.x);
        info.active_constraints = self.asw.ws.k;
        self.set_residuals(info, &res);
        st
    }

    /// Solved / SolvedInaccurate / NumericalError from the residuals of the solution in
    /// `out` (with `hx` $= Hx$ and `r` $= Hx + g + A^\top y$ as the residuals left them):
    /// [`QpSettings::eps`] decides `Solved`, [`QpSettings::inaccurate_tol`] `SolvedInaccurate`.
    fn classify(&self, res: &Residuals) -> SolveStatus {
        let s = &self.settings;
        let finite = res.primal.is_finite()
            && res.dual.is_finite()
            && crate::problem::all_finite(&self.out.x);
        if !finite {
            return SolveStatus::NumericalError;
        }
        let e = &s.eps;
        let t = [
            e.primal_abs,
            e.primal_rel,
            e.dual_abs,
            e.dual_rel,
            e.gap_abs,
            e.gap_rel,
        ];
        if self.within(res, t) {
            return SolveStatus::Solved;
        }
        let i = s.inaccurate_tol;
        if self.within(res, [i; 6]) {
            SolveStatus::SolvedInaccurate
        } else {
            SolveStatus::NumericalError
        }
    }

    /// Each residual at most `abs + rel · scale` (`t` = primal, dual, gap as (abs, rel)
    /// pairs); the scales (see [`crate::Tolerances`]) are only computed for a residual above
    /// its absolute part.
    fn within(&self, res: &Residuals, t: [f64; 6]) -> bool {
        let [pa, pr, da, dr, ga, gr] = t;
        let primal_ok =
            res.primal <= pa || (pr > 0.0 && res.primal <= pa + pr * self.data.rhs_scale());
        if !primal_ok {
            return false;
        }
        // ‖g‖∞ bounds the dual scale from below (g_scale is max(1, ‖g‖∞)): the full scale only
        // when that is not enough.
        let g_inf = if self.data.g_scale > 1.0 {
            self.data.g_scale
        } else {
            0.0
        };
        let dual_ok = res.dual <= da
            || (dr > 0.0
                && (res.dual <= da + dr * g_inf || res.dual <= da + dr * self.dual_scale()));
        if !dual_ok {
            return false;
        }
        // The gap is a sum of terms up to `gap_scale` in size: rounding alone makes it
        // uncertain by a few ulps of that, so it must meet the tolerance with that margin.
        let gap = res.gap() + GAP_ROUNDING * res.gap_scale();
        gap <= ga || (gr > 0.0 && gap <= ga + gr * res.gap_scale())
    }

    /// $\max(\|Hx\|_\infty, \|g\|_\infty, \|A^\top y\|_\infty)$ from `hx` and `r` as the last
    /// residuals left them.
    fn dual_scale(&self) -> f64 {
        let mut m = 0.0f64;
        for ((h, r), g) in self.hx.iter().zip(self.r.iter()).zip(self.data.g.iter()) {
            m = m.max(h.abs()).max(g.abs()).max((r - h - g).abs());
        }
        m
    }

    fn set_residuals(&self, info: &mut SolveInfo, res: &Residuals) {
        info.objective = res.objective;
        info.primal_residual = res.primal;
        info.dual_residual = res.dual;
        info.complementarity = res.complementarity;
        info.duality_gap = res.gap();
    }

    /// Fills `ws_bound_pos` and `ws_row_pos` from the working set (branch-free: each position
    /// is written to both lists and counted in one).
    #[inline(always)]
    fn split_working_set(&mut self) {
        let ws = &self.asw.ws;
        let base = self.data.m_eq + self.data.m;
        let (bp, rp) = (&mut self.ws_bound_pos[..], &mut self.ws_row_pos[..]);
        let (mut nb, mut nr) = (0usize, 0usize);
        for (pos, &idx) in ws.con[..ws.k].iter().enumerate() {
            let bound = (idx >= base) as usize;
            bp[nb] = pos;
            rp[nr] = pos;
            nb += bound;
            nr += 1 - bound;
        }
        self.n_ws_bounds = nb;
        self.n_ws_rows = nr;
    }

    #[inline(always)]
    /// Residuals of the working set's solution (only its multipliers are non-zero).
    fn residuals_active<A: Arch>(&mut self, arch: A, primal: Option<f64>) -> Residuals {
        let ws = &self.asw.ws;
        let k = ws.k;
        for pos in 0..k {
            self.y_ws[pos] = ws.sign[pos] * ws.lambda[pos];
        }
        let primal = match primal {
            Some(p) => p,
            None => crate::residuals::primal_residual(arch, &self.data, &self.out.x),
        };
        crate::residuals::kkt_residuals_active(
            arch,
            &self.data,
            &self.out.x,
            &ws.con[..k],
            &self.y_ws[..k],
            &self.ws_bound_pos[..self.n_ws_bounds],
            &self.ws_row_pos[..self.n_ws_rows],
            &mut self.hx,
            &mut self.r,
            primal,
        )
    }

    fn residuals<A: Arch>(&mut self, arch: A, primal: Option<f64>) -> Residuals {
        let o = &self.out;
        kkt_residuals(
            arch,
            &self.data,
            &o.x,
            o.y_eq(),
            o.y_ineq(),
            o.y_bounds(),
            &mut self.hx,
            &mut self.r,
            primal,
        )
    }

    /// $x$, $y$ and the states from the working set. Variables whose bound is active are set
    /// to that bound exactly, and every variable is clipped to its bounds (the rounding of the
    /// back substitution, at most a few ulps, is not passed on as a violation).
    #[inline(always)]
    fn write_working_set<A: Arch>(&mut self, _arch: A) {
        let (d, ws, o) = (&self.data, &self.asw.ws, &mut self.out);
        o.x.copy_from_slice(&self.asw.x);
        if d.bound_check().len() == d.n {
            // every variable bounded: one pass the compiler vectorises
            for ((x, lb), ub) in o.x.iter_mut().zip(d.lb()).zip(d.ub()) {
                *x = x.max(*lb).min(*ub);
            }
        } else {
            for &j in d.bound_check() {
                o.x[j] = o.x[j].max(d.lb()[j]).min(d.ub()[j]);
            }
        }
        // active bounds: x_j exactly at its bound
        let base = d.m_eq + d.m;
        for &pos in &self.ws_bound_pos[..self.n_ws_bounds] {
            let idx = ws.con[pos];
            o.x[idx - base] = d.side_bound(idx, ws.sign[pos]);
        }
        o.clear_duals();
        // Equalities outside the working set are redundant; those inside are overwritten below.
        o.state[..d.m_eq].fill(ConstraintState::Redundant);
        if d.n_ineq_equalities > 0 {
            for i in 0..d.m {
                if d.ineq_kind[i] == Kind::Equality {
                    o.set(d.m_eq + i, 0.0, ConstraintState::Redundant);
                }
            }
        }
        if d.n_bound_equalities > 0 {
            for j in 0..d.n {
                if d.bound_kind[j] == Kind::Equality {
                    o.set(base + j, 0.0, ConstraintState::Redundant);
                }
            }
        }
        // [lower, upper, fixed, fixed] by (fixed, upper side)
        const STATE: [ConstraintState; 4] = [
            ConstraintState::AtLower,
            ConstraintState::AtUpper,
            ConstraintState::Equality,
            ConstraintState::Equality,
        ];
        for pos in 0..ws.k {
            let sign = ws.sign[pos];
            // y = s λ (OSQP's sign: positive at the upper bound)
            let y = sign * ws.lambda[pos];
            let state = STATE[(ws.fixed[pos] as usize) << 1 | (sign > 0.0) as usize];
            o.set(ws.con[pos], y, state);
        }
    }

    /// A finite point for a status that is not usable: the method's iterate if it is finite,
    /// else the origin clipped to the bounds; multipliers zero.
    #[inline(always)]
    fn write_unusable<A: Arch>(&mut self, arch: A, info: &mut SolveInfo, from: Iterate) {
        let src: &[f64] = match from {
            Iterate::ActiveSet => &self.asw.x,
            Iterate::Admm => &self.admm.x,
            Iterate::InteriorPoint => &self.ipm.x,
        };
        if src.iter().all(|v| v.is_finite()) {
            self.out.x.copy_from_slice(src);
        } else {
            for j in 0..self.data.n {
                self.out.x[j] = 0.0f64.max(self.data.lb()[j]).min(self.data.ub()[j]);
            }
        }
        self.out.clear_duals();
        let res = self.residuals(arch, None);
        self.set_residuals(info, &res);
        if !info.objective.is_finite() {
            info.objective = 0.0;
        }
        info.active_constraints = 0;
    }

    /// ADMM, then (when it converged and polishing is on) the active-set method from the
    /// active set ADMM's multipliers imply.
    #[inline(always)]
    fn run_admm<A: Arch>(
        &mut self,
        arch: A,
        deadline: Option<Instant>,
        info: &mut SolveInfo,
    ) -> SolveStatus {
        let rep = admm::solve(
            arch,
            &self.data,
            &self.settings.admm,
            &mut self.admm,
            deadline,
        );
        info.admm_iterations = rep.iterations;
        info.method = QpMethod::Admm;
        // Polish also after the iteration cap: a near solution often has the right active set.
        let polishable = matches!(rep.status, SolveStatus::Solved | SolveStatus::MaxIterations);
        if polishable && self.settings.admm.polish {
            self.guess_from_admm();
            if self.polished(self.settings.max_iter, deadline, info) {
                return SolveStatus::Solved;
            }
        }
        match rep.status {
            SolveStatus::Solved | SolveStatus::MaxIterations | SolveStatus::TimeLimit => {
                if !self.admm.x.iter().all(|v| v.is_finite()) {
                    self.write_unusable(arch, info, Iterate::Admm);
                    return SolveStatus::NumericalError;
                }
                self.write_admm();
                let res = self.residuals(arch, None);
                self.set_residuals(info, &res);
                info.active_constraints = self.out.state[self.data.m_eq..]
                    .iter()
                    .filter(|s| s.is_active())
                    .count()
                    + self.data.m_eq;
                // Solved only when the returned point meets the tolerances, whatever ADMM's
                // own test said.
                let accurate = self.classify(&res);
                if accurate.is_usable() {
                    accurate
                } else {
                    self.write_unusable(arch, info, Iterate::Admm);
                    if rep.status == SolveStatus::Solved {
                        SolveStatus::NumericalError
                    } else {
                        rep.status
                    }
                }
            }
            st @ (SolveStatus::PrimalInfeasible | SolveStatus::DualInfeasible) => {
                let holds = self.admm_certificate_holds(arch, st);
                self.write_unusable(arch, info, Iterate::Admm);
                if holds {
                    st
                } else {
                    SolveStatus::NumericalError
                }
            }
            st => {
                self.write_unusable(arch, info, Iterate::Admm);
                st
            }
        }
    }

    /// The reliable preset's second opinion on an active-set answer that is not `Solved`
    /// (`st`): the interior point, whose answer is taken when it is `Solved` or when the
    /// active set had none; otherwise the active set's answer (an inaccurate point, or a
    /// checked infeasibility certificate) stands.
    fn ipm_after_active_set(
        &mut self,
        st: SolveStatus,
        deadline: Option<Instant>,
        info: &mut SolveInfo,
    ) -> SolveStatus {
        let infeasible = matches!(
            st,
            SolveStatus::PrimalInfeasible | SolveStatus::DualInfeasible
        );
        if infeasible {
            self.unusable_phase(info, Iterate::ActiveSet);
        }
        let keep = infeasible || st == SolveStatus::SolvedInaccurate;
        if keep {
            self.kept.keep(&self.out, info);
        }
        info.active_set_status = st;
        info.fallback_used = true;
        let ipm = self.run_ipm(deadline, info);
        if ipm == SolveStatus::Solved || !keep {
            return ipm;
        }
        self.kept.restore(&mut self.out, info);
        info.active_set_status = st;
        info.fallback_used = true;
        st
    }

    /// [`ipm::solve`] with this CPU's kernels, as a phase of its own.
    fn ipm_phase(&mut self, tgt: ipm::Targets, deadline: Option<Instant>) -> ipm::IpmReport {
        let isa = self.isa;
        let this = self;
        dispatch!(isa, (this: &mut QpSolver, tgt: ipm::Targets, deadline: Option<Instant>) -> ipm::IpmReport, |arch| {
            ipm::solve(arch, &this.data, &mut this.ipm, tgt, this.settings.ipm_max_iter, deadline)
        })
    }

    /// [`Self::residuals`] of the output (no primal residual known) with this CPU's kernels.
    fn residuals_phase(&mut self) -> Residuals {
        let isa = self.isa;
        let this = self;
        dispatch!(isa, (this: &mut QpSolver) -> Residuals, |arch| {
            this.residuals(arch, None)
        })
    }

    /// The interior point's targets: the tolerances scaled by [`IPM_TARGET_FRACTION`], so that
    /// its point still meets them when the final check recomputes the residuals (and the gap
    /// with its rounding margin).
    fn ipm_targets(&self) -> ipm::Targets {
        let e = self.settings.eps;
        let f = IPM_TARGET_FRACTION;
        let eps = Tolerances {
            primal_abs: f * e.primal_abs,
            primal_rel: f * e.primal_rel,
            dual_abs: f * e.dual_abs,
            dual_rel: f * e.dual_rel,
            gap_abs: f * e.gap_abs,
            gap_rel: f * e.gap_rel,
        };
        ipm::Targets {
            primal: eps.primal_abs + eps.primal_rel * self.data.rhs_scale(),
            eps,
        }
    }

    /// The interior-point method; its point when it meets the tolerances, else the active-set
    /// polish from the active set its multipliers imply, else its point if usable. Each step is
    /// a phase compiled for this CPU on its own (see [`Self::solve_phases`]).
    fn run_ipm(&mut self, deadline: Option<Instant>, info: &mut SolveInfo) -> SolveStatus {
        let rep = self.ipm_phase(self.ipm_targets(), deadline);
        info.ipm_iterations = rep.iterations;
        info.method = QpMethod::InteriorPoint;
        if !crate::problem::all_finite(&self.ipm.x) {
            self.unusable_phase(info, Iterate::InteriorPoint);
            return SolveStatus::NumericalError;
        }
        self.write_ipm();
        let res = self.residuals_phase();
        let own = self.classify(&res);
        if own == SolveStatus::Solved {
            self.set_residuals(info, &res);
            info.active_constraints = self.count_active();
            return own;
        }
        if rep.status != SolveStatus::TimeLimit {
            self.guess_from_ipm();
            // From the interior point's active set a polish needs few changes; one that
            // wanders is not a polish.
            let max = self.settings.max_iter.min(self.data.n_con() + self.data.n);
            if self.polished(max, deadline, info) {
                return SolveStatus::Solved;
            }
        }
        if own.is_usable() {
            self.write_ipm();
            let res = self.residuals_phase();
            self.set_residuals(info, &res);
            info.active_constraints = self.count_active();
            return self.classify(&res);
        }
        self.unusable_phase(info, Iterate::InteriorPoint);
        match rep.status {
            SolveStatus::Solved => SolveStatus::NumericalError,
            st => st,
        }
    }

    /// The polish of ADMM's and the interior point's answers: the active-set method from the
    /// guess already in its workspace, within `max_iter` iterations. Whether its finish is
    /// `Solved` (the output then holds it, and `info` says it was polished).
    fn polished(
        &mut self,
        max_iter: usize,
        deadline: Option<Instant>,
        info: &mut SolveInfo,
    ) -> bool {
        let mut budget = Budget {
            iter: 0,
            max: max_iter,
            deadline,
        };
        let polish = self.active_set_phase(&mut budget);
        info.iterations += budget.iter;
        if polish.status != SolveStatus::Solved {
            return false;
        }
        let solved = self.finish_phase(polish.max_viol, info) == SolveStatus::Solved;
        info.polished |= solved;
        solved
    }

    fn count_active(&self) -> usize {
        self.out.state.iter().filter(|s| s.is_active()).count()
    }

    /// The interior point's iterate as the output (multipliers in the solver's sign).
    fn write_ipm(&mut self) {
        let (d, w, o) = (&self.data, &self.ipm, &mut self.out);
        o.all_dirty = true;
        o.x.copy_from_slice(&w.x);
        for idx in 0..d.n_con() {
            let y = w.multiplier(d, idx);
            o.y[idx] = y;
            o.state[idx] = match d.kind(idx) {
                Kind::Equality => ConstraintState::Equality,
                Kind::Free | Kind::Zero => ConstraintState::Inactive,
                _ => match w.active_side(d, idx) {
                    s if s > 0.0 => ConstraintState::AtUpper,
                    s if s < 0.0 => ConstraintState::AtLower,
                    _ => ConstraintState::Inactive,
                },
            };
        }
    }

    /// The active set the interior point's multipliers imply, as the next active-set guess.
    fn guess_from_ipm(&mut self) {
        let (d, w) = (&self.data, &self.ipm);
        self.asw.warm_len = 0;
        for idx in d.m_eq..d.n_con() {
            let side = w.active_side(d, idx);
            if side != 0.0 && d.kind(idx) != Kind::Equality {
                self.asw.push_guess(idx, side, w.multiplier(d, idx).abs());
            }
        }
        self.asw.guess_pending = true;
        self.asw.x_prox.copy_from_slice(&w.x);
        self.asw.have_x = true;
    }

    /// Whether the active set's Farkas multipliers (in `asw.cert`) prove infeasibility.
    fn active_set_certificate_holds<A: Arch>(&mut self, arch: A) -> bool {
        self.farkas_holds(arch, 1e-9, true)
    }

    /// [`crate::certificate::is_farkas_certificate`] of the direction in `asw.cert`.
    #[inline(always)]
    fn farkas_holds<A: Arch>(&mut self, arch: A, tol: f64, exact: bool) -> bool {
        crate::certificate::is_farkas_certificate(
            arch,
            &self.data,
            &self.settings,
            &self.asw.cert,
            &mut self.hx,
            tol,
            exact,
        )
    }

    /// Whether ADMM's infeasibility report (`st`) comes with a certificate that holds:
    /// the Farkas test on its $\delta y$, or the unbounded-ray test on its $\delta x$.
    fn admm_certificate_holds<A: Arch>(&mut self, arch: A, st: SolveStatus) -> bool {
        match st {
            SolveStatus::PrimalInfeasible => {
                self.admm.primal_certificate(&mut self.asw.cert);
                self.farkas_holds(arch, self.settings.admm.eps_prim_inf, false)
            }
            SolveStatus::DualInfeasible => {
                self.r.copy_from_slice(self.admm.dual_certificate());
                active_set::is_unbounded_ray(arch, &self.data, &self.r, &mut self.hx)
            }
            _ => true,
        }
    }

    /// OSQP's polish guess: lower active if $z_i - l_i < -y_i$, upper if $u_i - z_i < y_i$.
    fn guess_from_admm(&mut self) {
        let (d, w) = (&self.data, &self.admm);
        self.asw.warm_len = 0;
        for i in 0..d.m {
            if matches!(d.ineq_kind[i], Kind::Free | Kind::Zero | Kind::Equality) {
                continue;
            }
            let (z, y) = (w.z_c[i], w.y_c[i]);
            if d.lo()[i].is_finite() && z - d.lo()[i] < -y {
                self.asw.push_guess(d.m_eq + i, -1.0, -y);
            } else if d.hi()[i].is_finite() && d.hi()[i] - z < y {
                self.asw.push_guess(d.m_eq + i, 1.0, y);
            }
        }
        for j in 0..d.n {
            if matches!(d.bound_kind[j], Kind::Free | Kind::Equality) {
                continue;
            }
            let (z, y) = (w.z_b[j], w.y_b[j]);
            if d.lb()[j].is_finite() && z - d.lb()[j] < -y {
                self.asw.push_guess(d.m_eq + d.m + j, -1.0, -y);
            } else if d.ub()[j].is_finite() && d.ub()[j] - z < y {
                self.asw.push_guess(d.m_eq + d.m + j, 1.0, y);
            }
        }
        self.asw.guess_pending = true;
        self.asw.x_prox.copy_from_slice(&w.x);
        self.asw.have_x = true;
    }

    fn write_admm(&mut self) {
        let (d, w, o) = (&self.data, &self.admm, &mut self.out);
        o.all_dirty = true;
        o.x.copy_from_slice(&w.x);
        let (m_eq, m) = (d.m_eq, d.m);
        o.y[..m_eq].copy_from_slice(&w.y_eq);
        o.y[m_eq..m_eq + m].copy_from_slice(&w.y_c);
        o.y[m_eq + m..].copy_from_slice(&w.y_b);
        let state = |kind: Kind, y: f64| match kind {
            Kind::Equality => ConstraintState::Equality,
            _ if y > 0.0 => ConstraintState::AtUpper,
            _ if y < 0.0 => ConstraintState::AtLower,
            _ => ConstraintState::Inactive,
        };
        for i in 0..d.m_eq {
            o.state[i] = ConstraintState::Equality;
        }
        for i in 0..d.m {
            o.state[m_eq + i] = state(d.ineq_kind[i], w.y_c[i]);
        }
        for j in 0..d.n {
            o.state[m_eq + m + j] = state(d.bound_kind[j], w.y_b[j]);
        }
    }
}
