//! The problem as the caller gives it ([`QpProblem`], column-major slices) and as the solver
//! stores it (row-major rows, classified constraints).
use crate::linalg::aligned::AVec;
use crate::linalg::Arch;
use crate::status::UpdateError;

/// A dense convex QP, borrowed from the caller. All matrices are **column-major** (so
/// nalgebra's `DMatrix::as_slice()` feeds them directly).
///
/// $$\min_x \tfrac12 x^\top H x + g^\top x \quad\text{s.t.}\quad A_{eq} x = b_{eq},\;
///   lo \le C x \le hi,\; lb \le x \le ub$$
///
/// The dimensions are read from the vectors: $n$ = `g.len()`, $m_{eq}$ = `b_eq.len()`,
/// $m$ = `lo.len()`. Bounds may be $\pm\infty$; `lo[i] == hi[i]` makes row $i$ an equality;
/// `lb`/`ub` may be left empty for "no simple bounds". Empty slices stand for absent parts, so
/// `QpProblem { h: &h, g: &g, ..Default::default() }` is an unconstrained QP.
#[derive(Clone, Copy, Debug, Default)]
pub struct QpProblem<'a> {
    /// $H$, $n \times n$, symmetric positive semidefinite (the lower triangle is used).
    pub h: &'a [f64],
    /// $g$, length $n$.
    pub g: &'a [f64],
    /// $A_{eq}$, $m_{eq} \times n$. All-zero rows with $b_{eq,i} = 0$ are accepted (unused slots).
    pub a_eq: &'a [f64],
    /// $b_{eq}$, length $m_{eq}$.
    pub b_eq: &'a [f64],
    /// $C$, $m \times n$.
    pub c: &'a [f64],
    /// $lo$, length $m$ (may be $-\infty$).
    pub lo: &'a [f64],
    /// $hi$, length $m$ (may be $+\infty$).
    pub hi: &'a [f64],
    /// $lb$, length $n$ or empty (may be $-\infty$).
    pub lb: &'a [f64],
    /// $ub$, length $n$ or empty (may be $+\infty$).
    pub ub: &'a [f64],
}

/// Dimensions fixed at set-up.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct QpDims {
    /// Number of variables $n$.
    pub n: usize,
    /// Number of equality rows $m_{eq}$.
    pub m_eq: usize,
    /// Number of two-sided inequality rows $m$.
    pub m: usize,
}

impl QpProblem<'_> {
    /// The dimensions this problem implies: `n = g.len()`, `m_eq = b_eq.len()`, `m = lo.len()`.
    pub fn dims(&self) -> QpDims {
        QpDims {
            n: self.g.len(),
            m_eq: self.b_eq.len(),
            m: self.lo.len(),
        }
    }
}

/// What a constraint row (or a simple bound) currently is, from its bounds and coefficients.
/// The discriminants are bit patterns (bit 0: lower side finite, bit 1: upper side finite,
/// bit 2: equality, bit 3: zero row) so that comparisons are byte compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub(crate) enum Kind {
    /// Both bounds infinite: never checked.
    Free = 0,
    /// Only the lower bound is finite.
    Lower = 1,
    /// Only the upper bound is finite.
    Upper = 2,
    /// Both bounds finite and different.
    Range = 3,
    /// Lower bound equals upper bound (or an $A_{eq}$ row).
    Equality = 7,
    /// All coefficients zero (rows only): feasible iff $lo \le 0 \le hi$.
    Zero = 8,
}

impl Kind {
    #[inline(always)]
    pub(crate) fn of_bounds(lo: f64, hi: f64) -> Kind {
        Kind::of_code(Kind::code_of_bounds(lo, hi))
    }

    /// `Kind::of_bounds(lo, hi) as u8`, branch-free and without a table (so that loops over
    /// many rows vectorise): bit 0 lower finite, bit 1 upper finite, bit 2 set (with both
    /// others) when `lo == hi` and both are finite.
    #[inline(always)]
    pub(crate) fn code_of_bounds(lo: f64, hi: f64) -> u8 {
        let lf = (lo > f64::NEG_INFINITY) as u8;
        let hf = (hi < f64::INFINITY) as u8;
        let eq = (lo == hi) as u8;
        lf | hf << 1 | (lf & hf & eq) << 2
    }

    /// [`Kind::code_of_bounds`] in 64-bit lanes, the width of the comparisons, so that a loop
    /// over many rows vectorises.
    #[inline(always)]
    pub(crate) fn code_of_bounds_u64(lo: f64, hi: f64) -> u64 {
        let lf = (lo > f64::NEG_INFINITY) as u64;
        let hf = (hi < f64::INFINITY) as u64;
        lf | hf << 1 | (lf & hf & (lo == hi) as u64) << 2
    }

    /// The kind of a bound code from [`Kind::of_bounds`] (`0..=3` or `7`).
    #[inline(always)]
    pub(crate) fn of_code(code: u8) -> Kind {
        match code {
            0 => Kind::Free,
            1 => Kind::Lower,
            2 => Kind::Upper,
            3 => Kind::Range,
            _ => Kind::Equality,
        }
    }

    /// Whether the lower (`sign < 0`) or upper (`sign > 0`) side can be active.
    pub(crate) fn has_side(self, sign: f64) -> bool {
        match self {
            Kind::Free | Kind::Zero => false,
            Kind::Lower => sign < 0.0,
            Kind::Upper => sign > 0.0,
            Kind::Range | Kind::Equality => true,
        }
    }
}

/// Where constraint `idx` lives: `0..m_eq` equality rows, then `m` inequality rows, then the
/// `n` simple bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Con {
    /// Row of $A_{eq}$.
    Eq(usize),
    /// Row of $C$.
    Ineq(usize),
    /// Simple bound on $x_j$.
    Bound(usize),
}

/// The problem as stored by the solver (allocated once at set-up).
#[derive(Clone, Debug)]
pub(crate) struct ProblemData {
    pub n: usize,
    pub m_eq: usize,
    pub m: usize,
    /// $H$, column-major `n×n` as given; only the lower triangle is read.
    pub h: AVec,
    /// $H$ with its lower triangle mirrored into the upper one (column-major `n×n`), so that
    /// the residual's $Hx$ is one dense product instead of a symmetric one. Valid only while
    /// `h_full_valid`: built by [`Self::build_full_hessian`] when the solver caches the
    /// factor's inverse (the same $H$ for a second solve), invalidated by
    /// [`Self::set_hessian`].
    pub h_full: AVec,
    pub h_full_valid: bool,
    pub g: AVec,
    /// $A_{eq}$, **row-major** `m_eq×n`.
    pub a_eq: AVec,
    /// $1/\|a_i\|$ (0 for a zero row).
    pub eq_inv_norm: AVec,
    pub eq_kind: Vec<Kind>,
    /// $C$, **row-major** `m×n`.
    pub c: AVec,
    /// $C$ again, column-major `m×n` as given (for $Cx$ over all rows at once).
    pub c_col: AVec,
    /// Per column $j$ of $C$: the first row with a non-zero coefficient ($m$ for none), so
    /// that $Cx$ skips the leading zeros of each column (the condensed MPC's $C$ is block
    /// lower triangular). Recomputed with `c_col` by [`Self::set_ineq_matrix`].
    pub c_col_first: Vec<usize>,
    /// The same as a schedule for [`crate::linalg::vecops::gemv_col_sched`]: per block of 32
    /// rows, the columns with a non-zero entry in it grouped by the first non-zero four-row
    /// chunk of the block (`c_sched_ptr[9 b + q] .. c_sched_ptr[9 b + q + 1]` index
    /// `c_sched`), so that $Cx$ needs no per-column decision.
    pub c_sched: Vec<u32>,
    pub c_sched_ptr: Vec<usize>,
    /// Lower and upper sides of every constraint by index (`0..m_eq` $b_{eq}$ in both, then
    /// $lo$/$hi$, then $lb$/$ub$), so that the side a working-set entry is active on is one
    /// indexed load and a select (see [`Self::lo`], [`Self::hi`], [`Self::lb`], [`Self::ub`],
    /// [`Self::b_eq`] for the parts).
    pub lo_all: AVec,
    pub hi_all: AVec,
    pub c_inv_norm: AVec,
    pub c_nonzero: Vec<bool>,
    /// Rows of $C$ that are all zero (`c_nonzero` false).
    n_c_zero_rows: usize,
    pub ineq_kind: Vec<Kind>,
    /// Rows of $C$ that need checking (kind neither `Free` nor `Zero`): the first
    /// `n_ineq_check` entries.
    ineq_check: Vec<usize>,
    n_ineq_check: usize,
    pub bound_kind: Vec<Kind>,
    /// Variables with at least one finite bound: the first `n_bound_check` entries.
    bound_check: Vec<usize>,
    n_bound_check: usize,
    /// $\max(1, \|g\|_\infty)$.
    pub g_scale: f64,
    /// Bumped (wrapping) whenever the kind of any constraint changes, so that a warm solve can
    /// tell that the working set's sides are all still finite without looking at them.
    pub kind_epoch: u64,
    /// Rows of $A_{eq}$ or $C$ that are all zero with some finite bound (they are checked
    /// once per solve for consistency).
    pub n_zero_rows: usize,
    /// Constraints of kind `Equality` (rows of $A_{eq}$, `lo == hi` rows, fixed variables).
    pub n_equalities: usize,
    n_eq_equalities: usize,
    pub n_ineq_equalities: usize,
    pub n_bound_equalities: usize,
    n_eq_zero: usize,
    n_ineq_zero: usize,
}

#[inline(always)]
pub(crate) fn check_len(name: &'static str, v: &[f64], expected: usize) -> Result<(), UpdateError> {
    if v.len() == expected {
        Ok(())
    } else {
        Err(UpdateError::DimensionMismatch {
            name,
            expected,
            found: v.len(),
        })
    }
}

#[inline(always)]
pub(crate) fn check_finite(name: &'static str, v: &[f64]) -> Result<(), UpdateError> {
    // |x| < ∞ fails exactly for a non-finite x: one branch-free pass (it vectorises), a second
    // names the index.
    let mut bad = false;
    for &x in v {
        bad |= !(x.abs() < f64::INFINITY);
    }
    if !bad {
        return Ok(());
    }
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(index) => Err(UpdateError::NotFinite { name, index }),
    }
}

/// Whether every entry is finite, in one branch-free pass (it vectorises).
#[inline(always)]
pub(crate) fn all_finite(v: &[f64]) -> bool {
    let mut bad = false;
    for &x in v {
        bad |= !(x.abs() < f64::INFINITY);
    }
    !bad
}

/// $\max(m, |v|)$ when $v$ is finite, else $m$.
#[inline(always)]
fn finite_abs_max(m: f64, v: f64) -> f64 {
    let a = v.abs();
    if a < f64::INFINITY && a > m {
        a
    } else {
        m
    }
}

/// `lo ≤ hi`, no NaN, `lo < +∞`, `hi > -∞` (one branch-free pass; a second one names the
/// offending index).
#[inline(always)]
pub(crate) fn check_bounds(name: &'static str, lo: &[f64], hi: &[f64]) -> Result<(), UpdateError> {
    let mut bad = false;
    for (&l, &h) in lo.iter().zip(hi) {
        // NaN makes `l <= h` false
        bad |= !(l <= h) | (l == f64::INFINITY) | (h == f64::NEG_INFINITY);
    }
    if !bad {
        return Ok(());
    }
    for (i, (&l, &h)) in lo.iter().zip(hi).enumerate() {
        if l.is_nan() || h.is_nan() {
            return Err(UpdateError::NotFinite { name, index: i });
        }
        if l > h || l == f64::INFINITY || h == f64::NEG_INFINITY {
            return Err(UpdateError::InvalidBounds { name, index: i });
        }
    }
    Ok(())
}

impl ProblemData {
    /// Zero data for the given dimensions: $H = 0$, no finite bound anywhere.
    pub(crate) fn zeros(d: QpDims) -> Self {
        let QpDims { n, m_eq, m } = d;
        Self {
            n,
            m_eq,
            m,
            h: AVec::filled(0.0, n * n),
            h_full: AVec::filled(0.0, n * n),
            h_full_valid: false,
            g: AVec::filled(0.0, n),
            a_eq: AVec::filled(0.0, m_eq * n),
            eq_inv_norm: AVec::filled(0.0, m_eq),
            eq_kind: vec![Kind::Zero; m_eq],
            c: AVec::filled(0.0, m * n),
            c_col: AVec::filled(0.0, m * n),
            c_col_first: vec![m; n],
            c_sched: vec![0; (m / 32) * n],
            c_sched_ptr: vec![0; (m / 32) * 9],
            lo_all: AVec::from_slice(&[vec![0.0; m_eq], vec![f64::NEG_INFINITY; m + n]].concat()),
            hi_all: AVec::from_slice(&[vec![0.0; m_eq], vec![f64::INFINITY; m + n]].concat()),
            c_inv_norm: AVec::filled(0.0, m),
            c_nonzero: vec![false; m],
            n_c_zero_rows: m,
            ineq_kind: vec![Kind::Free; m],
            ineq_check: vec![0; m],
            n_ineq_check: 0,
            bound_kind: vec![Kind::Free; n],
            bound_check: vec![0; n],
            n_bound_check: 0,
            g_scale: 1.0,
            kind_epoch: 0,
            n_zero_rows: m_eq,
            n_equalities: 0,
            n_eq_equalities: 0,
            n_ineq_equalities: 0,
            n_bound_equalities: 0,
            n_eq_zero: m_eq,
            n_ineq_zero: 0,
        }
    }

    /// $b_{eq}$.
    #[inline(always)]
    pub(crate) fn b_eq(&self) -> &[f64] {
        &self.lo_all[..self.m_eq]
    }

    /// $lo$ (length $m$).
    #[inline(always)]
    pub(crate) fn lo(&self) -> &[f64] {
        &self.lo_all[self.m_eq..self.m_eq + self.m]
    }

    /// $hi$ (length $m$).
    #[inline(always)]
    pub(crate) fn hi(&self) -> &[f64] {
        &self.hi_all[self.m_eq..self.m_eq + self.m]
    }

    /// $lb$ (length $n$).
    #[inline(always)]
    pub(crate) fn lb(&self) -> &[f64] {
        &self.lo_all[self.m_eq + self.m..]
    }

    /// $ub$ (length $n$).
    #[inline(always)]
    pub(crate) fn ub(&self) -> &[f64] {
        &self.hi_all[self.m_eq + self.m..]
    }

    /// Rows of $C$ with at least one finite bound and a non-zero row, ascending.
    #[inline]
    pub(crate) fn ineq_check(&self) -> &[usize] {
        &self.ineq_check[..self.n_ineq_check]
    }

    /// Variables with at least one finite bound, ascending.
    #[inline]
    pub(crate) fn bound_check(&self) -> &[usize] {
        &self.bound_check[..self.n_bound_check]
    }

    /// $\max(1, |b|)$ over every finite bound and right-hand side (a full pass; only needed
    /// when a residual is above the unscaled tolerance).
    pub(crate) fn rhs_scale(&self) -> f64 {
        let mut s = 1.0f64;
        for v in [&self.lo_all, &self.hi_all] {
            for &b in v.iter() {
                s = finite_abs_max(s, b);
            }
        }
        s
    }

    fn recount(&mut self) {
        self.n_zero_rows = self.n_eq_zero + self.n_ineq_zero;
        self.n_equalities = self.n_eq_equalities + self.n_ineq_equalities + self.n_bound_equalities;
    }

    /// Stores `g` and its scale.
    #[inline(always)]
    pub(crate) fn set_linear_cost(&mut self, g: &[f64]) {
        self.g.copy_from_slice(g);
        // max(1, ‖g‖∞) with four independent maxima (g is finite here)
        let mut m = [1.0f64; 4];
        let chunks = g.chunks_exact(4);
        let tail = chunks.remainder();
        for c in chunks {
            for q in 0..4 {
                m[q] = if c[q].abs() > m[q] { c[q].abs() } else { m[q] };
            }
        }
        for &v in tail {
            m[0] = if v.abs() > m[0] { v.abs() } else { m[0] };
        }
        self.g_scale = m.iter().fold(1.0f64, |a, &b| if b > a { b } else { a });
    }

    /// [`Self::check_linear_cost`] and [`Self::set_linear_cost`] in one pass over `g` (the
    /// finiteness test and the scale together). Same results and errors; on error nothing
    /// changes.
    #[inline(always)]
    pub(crate) fn check_set_linear_cost(&mut self, g: &[f64]) -> Result<(), UpdateError> {
        check_len("g", g, self.n)?;
        // |x| < ∞ fails exactly for a non-finite x; max(1, ‖g‖∞) with four independent maxima
        let (mut bad, mut m) = ([false; 4], [1.0f64; 4]);
        let chunks = g.chunks_exact(4);
        let tail = chunks.remainder();
        for c in chunks {
            for q in 0..4 {
                let a = c[q].abs();
                bad[q] |= !(a < f64::INFINITY);
                m[q] = if a > m[q] { a } else { m[q] };
            }
        }
        for &v in tail {
            let a = v.abs();
            bad[0] |= !(a < f64::INFINITY);
            m[0] = if a > m[0] { a } else { m[0] };
        }
        if bad.iter().any(|&b| b) {
            check_finite("g", g)?;
        }
        self.g.copy_from_slice(g);
        self.g_scale = m.iter().fold(1.0f64, |a, &b| if b > a { b } else { a });
        Ok(())
    }

    /// Stores `b_eq`.
    pub(crate) fn set_eq_rhs(&mut self, b_eq: &[f64]) {
        let m_eq = self.m_eq;
        self.lo_all[..m_eq].copy_from_slice(b_eq);
        self.hi_all[..m_eq].copy_from_slice(b_eq);
    }

    /// Total number of constraints (equality rows, inequality rows, bounds).
    #[inline]
    pub(crate) fn n_con(&self) -> usize {
        self.m_eq + self.m + self.n
    }

    #[inline(always)]
    pub(crate) fn con(&self, idx: usize) -> Con {
        if idx < self.m_eq {
            Con::Eq(idx)
        } else if idx < self.m_eq + self.m {
            Con::Ineq(idx - self.m_eq)
        } else {
            Con::Bound(idx - self.m_eq - self.m)
        }
    }

    #[inline(always)]
    pub(crate) fn kind(&self, idx: usize) -> Kind {
        match self.con(idx) {
            Con::Eq(i) => self.eq_kind[i],
            Con::Ineq(i) => self.ineq_kind[i],
            Con::Bound(j) => self.bound_kind[j],
        }
    }

    /// The bound on the side `sign` (+1 upper, -1 lower) of constraint `idx`.
    #[inline(always)]
    pub(crate) fn side_bound(&self, idx: usize, sign: f64) -> f64 {
        // both loads, then a select (no branch on the side)
        let (lo, hi) = (self.lo_all[idx], self.hi_all[idx]);
        if sign > 0.0 {
            hi
        } else {
            lo
        }
    }

    /// Validates `h` (length, finite, symmetric within `symmetry_tol·max(1, max|H|)`) without
    /// touching `self`. Finiteness and the scale in one contiguous pass ($h_{ij} \cdot 0$ is NaN
    /// exactly for a non-finite entry), the asymmetry by tiles of four columns (each row of the
    /// tile's upper mirror is four contiguous entries); a slow pass only names the culprit.
    #[inline(always)]
    pub(crate) fn check_hessian<A: Arch>(
        &self,
        arch: A,
        h: &[f64],
        symmetry_tol: f64,
    ) -> Result<(), UpdateError> {
        let n = self.n;
        check_len("h", h, n * n)?;
        let zero = arch.zero();
        let (mut nan, mut big) = (zero, zero);
        let mut o = 0;
        let ph = h.as_ptr();
        while o + 4 <= h.len() {
            // NaN lanes mark non-finite entries (v·0 is NaN for ±∞ and NaN); big = max |h|
            // SAFETY: o + 4 <= h.len().
            let v = unsafe { arch.load_ptr(ph.add(o)) };
            nan = arch.vfma(v, zero, nan);
            big = arch.vmax_abs(big, v);
            o += 4;
        }
        let mut bad = arch.hsum(nan).is_nan();
        let mut big = arch.hmax(big);
        for &v in &h[o..] {
            bad |= !v.is_finite();
            big = if v.abs() > big { v.abs() } else { big };
        }
        if bad {
            return check_finite("h", h);
        }
        let tol = symmetry_tol * big.max(1.0);
        // max |H_ij − H_ji| by 4×4 tiles: the tile of columns J = j0..j0+4, rows I = i0..i0+4
        // against the transpose of the tile of columns I, rows J.
        let n4 = n - n % 4;
        let mut asym = zero;
        let mut j0 = 0;
        while j0 < n4 {
            let mut i0 = j0;
            while i0 < n4 {
                // SAFETY: i0 + 4 <= n4 <= n and j0 + 4 <= n4, so every load reads four entries
                // of one column inside the n×n matrix (h.len() == n·n, checked above).
                let (lower, upper) = unsafe {
                    let at = |col: usize, row: usize| arch.load_ptr(ph.add(col * n + row));
                    (
                        [at(j0, i0), at(j0 + 1, i0), at(j0 + 2, i0), at(j0 + 3, i0)],
                        arch.transpose4([
                            at(i0, j0),
                            at(i0 + 1, j0),
                            at(i0 + 2, j0),
                            at(i0 + 3, j0),
                        ]),
                    )
                };
                for c in 0..4 {
                    asym = arch.vmax_abs(asym, arch.vsub(lower[c], upper[c]));
                }
                i0 += 4;
            }
            j0 += 4;
        }
        let mut asym = arch.hmax(asym);
        for i in n4..n {
            for j in 0..i {
                let d = (h[j * n + i] - h[i * n + j]).abs();
                asym = if d > asym { d } else { asym };
            }
        }
        if asym > tol {
            for j in 0..n {
                for i in j + 1..n {
                    if (h[j * n + i] - h[i * n + j]).abs() > tol {
                        return Err(UpdateError::NotSymmetric { row: i, col: j });
                    }
                }
            }
        }
        Ok(())
    }

    /// Whether the lower triangle of `h` equals the stored one.
    pub(crate) fn same_hessian(&self, h: &[f64]) -> bool {
        let n = self.n;
        (0..n).all(|j| self.h[j * n + j..(j + 1) * n] == h[j * n + j..(j + 1) * n])
    }

    /// Stores `h` (only its lower triangle is ever read).
    pub(crate) fn set_hessian(&mut self, h: &[f64]) {
        self.h.copy_from_slice(h);
        self.h_full_valid = false;
    }

    /// Fills `h_full` from the lower triangle of `h` and marks it valid.
    pub(crate) fn build_full_hessian(&mut self) {
        let n = self.n;
        for j in 0..n {
            for i in 0..n {
                self.h_full[j * n + i] = if i >= j {
                    self.h[j * n + i]
                } else {
                    self.h[i * n + j]
                };
            }
        }
        self.h_full_valid = true;
    }

    /// $y = Hx$ (from the lower triangle): one dense product when `h_full` is valid, else the
    /// symmetric product.
    #[inline(always)]
    pub(crate) fn hessian_mul<A: Arch>(&self, arch: A, x: &[f64], y: &mut [f64]) {
        if self.h_full_valid {
            crate::linalg::vecops::gemv_col(arch, &self.h_full, &x[..self.n], &mut y[..self.n]);
        } else {
            crate::linalg::triangular::symv(arch, &self.h, self.n, x, y);
        }
    }

    #[inline(always)]
    pub(crate) fn check_linear_cost(&self, g: &[f64]) -> Result<(), UpdateError> {
        check_len("g", g, self.n)?;
        check_finite("g", g)
    }

    pub(crate) fn check_eq(&self, a_eq: &[f64], b_eq: &[f64]) -> Result<(), UpdateError> {
        check_len("a_eq", a_eq, self.m_eq * self.n)?;
        check_finite("a_eq", a_eq)?;
        self.check_eq_rhs(b_eq)
    }

    pub(crate) fn check_eq_rhs(&self, b_eq: &[f64]) -> Result<(), UpdateError> {
        check_len("b_eq", b_eq, self.m_eq)?;
        check_finite("b_eq", b_eq)
    }

    /// Stores column-major `a_eq` as rows. Calls `changed(i)` for every row whose coefficients
    /// changed and returns whether a row switched between zero and non-zero.
    pub(crate) fn set_eq_matrix(&mut self, a_eq: &[f64], mut changed: impl FnMut(usize)) -> bool {
        let (n, m_eq) = (self.n, self.m_eq);
        let mut kind_changed = false;
        for i in 0..m_eq {
            let row = &mut self.a_eq[i * n..(i + 1) * n];
            let mut row_changed = false;
            let mut norm2 = 0.0;
            for (j, r) in row.iter_mut().enumerate() {
                let v = a_eq[j * m_eq + i];
                if *r != v {
                    *r = v;
                    row_changed = true;
                }
                norm2 += v * v;
            }
            if row_changed {
                changed(i);
            }
            let kind = if norm2 > 0.0 {
                Kind::Equality
            } else {
                Kind::Zero
            };
            self.eq_inv_norm[i] = if norm2 > 0.0 { 1.0 / norm2.sqrt() } else { 0.0 };
            if kind != self.eq_kind[i] {
                kind_changed = true;
                self.eq_kind[i] = kind;
                self.kind_epoch = self.kind_epoch.wrapping_add(1);
            }
        }
        self.n_eq_zero = self.eq_kind.iter().filter(|k| **k == Kind::Zero).count();
        self.n_eq_equalities = m_eq - self.n_eq_zero;
        self.recount();
        kind_changed
    }

    pub(crate) fn check_ineq_matrix(&self, c: &[f64]) -> Result<(), UpdateError> {
        check_len("c", c, self.m * self.n)?;
        check_finite("c", c)
    }

    #[inline(always)]
    pub(crate) fn check_ineq_bounds(&self, lo: &[f64], hi: &[f64]) -> Result<(), UpdateError> {
        check_len("lo", lo, self.m)?;
        check_len("hi", hi, self.m)?;
        check_bounds("lo/hi", lo, hi)
    }

    /// Stores column-major `c` as rows; calls `changed(i, kind)` (kind before the update) for
    /// every row whose coefficients changed, and returns whether a row changed between equality,
    /// zero and inequality.
    pub(crate) fn set_ineq_matrix(
        &mut self,
        c: &[f64],
        mut changed: impl FnMut(usize, Kind),
    ) -> bool {
        let (n, m) = (self.n, self.m);
        for i in 0..m {
            let row = &mut self.c[i * n..(i + 1) * n];
            let mut row_changed = false;
            let mut norm2 = 0.0;
            for (j, r) in row.iter_mut().enumerate() {
                let v = c[j * m + i];
                if *r != v {
                    *r = v;
                    row_changed = true;
                }
                norm2 += v * v;
            }
            if row_changed {
                changed(i, self.ineq_kind[i]);
            }
            self.c_nonzero[i] = norm2 > 0.0;
            self.c_inv_norm[i] = if norm2 > 0.0 { 1.0 / norm2.sqrt() } else { 0.0 };
        }
        self.n_c_zero_rows = self.c_nonzero.iter().filter(|&&nz| !nz).count();
        self.c_col.copy_from_slice(c);
        for j in 0..n {
            let col = &c[j * m..(j + 1) * m];
            self.c_col_first[j] = col.iter().position(|&v| v != 0.0).unwrap_or(m);
        }
        crate::linalg::vecops::col_schedule(
            &self.c_col_first,
            m,
            &mut self.c_sched,
            &mut self.c_sched_ptr,
        );
        self.classify_ineq()
    }

    /// Stores `lo`, `hi`; returns whether a row changed between equality and not.
    #[inline(always)]
    pub(crate) fn set_ineq_bounds(&mut self, lo: &[f64], hi: &[f64]) -> bool {
        let (a, b) = (self.m_eq, self.m_eq + self.m);
        self.lo_all[a..b].copy_from_slice(lo);
        self.hi_all[a..b].copy_from_slice(hi);
        self.classify_ineq()
    }

    /// [`Self::check_ineq_bounds`] and [`Self::set_ineq_bounds`] in one pass over the input:
    /// the validity test and the unchanged-kinds test together, then the copy. Same results
    /// and errors; on error nothing changes.
    #[inline(always)]
    pub(crate) fn check_set_ineq_bounds(
        &mut self,
        lo: &[f64],
        hi: &[f64],
    ) -> Result<bool, UpdateError> {
        let m = self.m;
        check_len("lo", lo, m)?;
        check_len("hi", hi, m)?;
        let (kinds, nonzero) = (&self.ineq_kind[..m], &self.c_nonzero[..m]);
        let (mut bad, mut diff) = (0u64, 0u64);
        if self.n_c_zero_rows == 0 {
            // no all-zero row of C: the kind is the bound code
            for i in 0..m {
                let (l, h) = (lo[i], hi[i]);
                bad |= (!(l <= h) | (l == f64::INFINITY) | (h == f64::NEG_INFINITY)) as u64;
                diff |= kinds[i] as u64 ^ Kind::code_of_bounds_u64(l, h);
            }
        } else {
            for i in 0..m {
                let (l, h) = (lo[i], hi[i]);
                // as check_bounds (NaN makes `l <= h` false)
                bad |= (!(l <= h) | (l == f64::INFINITY) | (h == f64::NEG_INFINITY)) as u64;
                // as classify_ineq
                let b = Kind::code_of_bounds_u64(l, h);
                let zero = ((b != 0) & !nonzero[i]) as u64;
                let new = (zero * Kind::Zero as u64) | ((1 - zero) * b);
                diff |= kinds[i] as u64 ^ new;
            }
        }
        if bad != 0 {
            // names the offending index
            check_bounds("lo/hi", lo, hi)?;
        }
        let (a, b) = (self.m_eq, self.m_eq + m);
        self.lo_all[a..b].copy_from_slice(lo);
        self.hi_all[a..b].copy_from_slice(hi);
        Ok(diff != 0 && self.reclassify_ineq())
    }

    /// Recomputes the kinds and the check list of the rows of $C$. Returns whether any row
    /// changed between equality, zero, and inequality (the working set must then be rebuilt).
    #[inline(always)]
    fn classify_ineq(&mut self) -> bool {
        let m = self.m;
        let (a, b) = (self.m_eq, self.m_eq + m);
        let (lo, hi, nonzero) = (&self.lo_all[a..b], &self.hi_all[a..b], &self.c_nonzero[..m]);
        // Common case (only the bounds' values moved): every kind is as before, and so are the
        // check list and the counts. One branch-free pass to find out.
        // (In 64-bit lanes, the width of the comparisons, so that the loop vectorises.)
        let kinds = &self.ineq_kind[..m];
        let mut diff = 0u64;
        for i in 0..m {
            let b = Kind::code_of_bounds_u64(lo[i], hi[i]);
            // a row with a finite side but no coefficients is a zero row
            let zero = ((b != 0) & !nonzero[i]) as u64;
            let new = (zero * Kind::Zero as u64) | ((1 - zero) * b);
            diff |= kinds[i] as u64 ^ new;
        }
        if diff == 0 {
            return false;
        }
        self.reclassify_ineq()
    }

    /// The slow part of [`Self::classify_ineq`]: some kind changed.
    #[inline(never)]
    fn reclassify_ineq(&mut self) -> bool {
        let m = self.m;
        let (a, b) = (self.m_eq, self.m_eq + m);
        let (lo, hi, nonzero) = (&self.lo_all[a..b], &self.hi_all[a..b], &self.c_nonzero[..m]);
        let (kinds, check) = (&mut self.ineq_kind[..m], &mut self.ineq_check[..m]);
        let (mut changed, mut count, mut zeros, mut equalities) = (0u8, 0usize, 0usize, 0usize);
        for i in 0..m {
            // Bit patterns of `Kind`: 1 lower finite, 2 upper finite, 4 equality, 8 zero row.
            let b = Kind::of_bounds(lo[i], hi[i]) as u8;
            let zero = ((b != 0) & !nonzero[i]) as u8;
            let new = if zero != 0 {
                Kind::Zero
            } else {
                Kind::of_code(b)
            };
            changed |= (kinds[i] as u8 ^ new as u8) & 0b1100;
            kinds[i] = new;
            check[count] = i;
            count += ((new as u8 & 0b11) != 0) as usize;
            zeros += zero as usize;
            equalities += ((new as u8 >> 2) & 1) as usize;
        }
        self.n_ineq_check = count;
        self.kind_epoch = self.kind_epoch.wrapping_add(1);
        self.n_ineq_zero = zeros;
        self.n_ineq_equalities = equalities;
        self.recount();
        changed != 0
    }

    /// Validates simple bounds (`lb`, `ub` of length `n`, or both empty for none).
    #[inline(always)]
    pub(crate) fn check_simple_bounds(&self, lb: &[f64], ub: &[f64]) -> Result<(), UpdateError> {
        if lb.is_empty() && ub.is_empty() {
            return Ok(());
        }
        check_len("lb", lb, self.n)?;
        check_len("ub", ub, self.n)?;
        check_bounds("lb/ub", lb, ub)
    }

    /// Stores simple bounds (empty slices: none); returns whether a variable changed between
    /// fixed (`lb == ub`) and not.
    #[inline(always)]
    pub(crate) fn set_simple_bounds(&mut self, lb: &[f64], ub: &[f64]) -> bool {
        let base = self.m_eq + self.m;
        if lb.is_empty() && ub.is_empty() {
            self.lo_all[base..].fill(f64::NEG_INFINITY);
            self.hi_all[base..].fill(f64::INFINITY);
        } else {
            self.lo_all[base..].copy_from_slice(lb);
            self.hi_all[base..].copy_from_slice(ub);
        }
        let n = self.n;
        let (lb, ub) = (&self.lo_all[base..base + n], &self.hi_all[base..base + n]);
        // Every kind as before: the check list and the counts are too.
        let kinds = &self.bound_kind[..n];
        let mut diff = 0u64;
        for j in 0..n {
            diff |= kinds[j] as u64 ^ Kind::code_of_bounds_u64(lb[j], ub[j]);
        }
        if diff == 0 {
            return false;
        }
        self.reclassify_bounds()
    }

    /// [`Self::check_simple_bounds`] and [`Self::set_simple_bounds`] in one pass over the
    /// input (as [`Self::check_set_ineq_bounds`]). Same results and errors; on error nothing
    /// changes.
    #[inline(always)]
    pub(crate) fn check_set_simple_bounds(
        &mut self,
        lb: &[f64],
        ub: &[f64],
    ) -> Result<bool, UpdateError> {
        if lb.is_empty() && ub.is_empty() {
            return Ok(self.set_simple_bounds(lb, ub));
        }
        let n = self.n;
        check_len("lb", lb, n)?;
        check_len("ub", ub, n)?;
        let kinds = &self.bound_kind[..n];
        let (mut bad, mut diff) = (0u64, 0u64);
        for j in 0..n {
            let (l, u) = (lb[j], ub[j]);
            bad |= (!(l <= u) | (l == f64::INFINITY) | (u == f64::NEG_INFINITY)) as u64;
            diff |= kinds[j] as u64 ^ Kind::code_of_bounds_u64(l, u);
        }
        if bad != 0 {
            check_bounds("lb/ub", lb, ub)?;
        }
        let base = self.m_eq + self.m;
        self.lo_all[base..].copy_from_slice(lb);
        self.hi_all[base..].copy_from_slice(ub);
        Ok(diff != 0 && self.reclassify_bounds())
    }

    /// The slow part of [`Self::set_simple_bounds`]: some kind changed.
    #[inline(never)]
    fn reclassify_bounds(&mut self) -> bool {
        let n = self.n;
        let base = self.m_eq + self.m;
        let (lb, ub) = (&self.lo_all[base..base + n], &self.hi_all[base..base + n]);
        let (kinds, check) = (&mut self.bound_kind[..n], &mut self.bound_check[..n]);
        let (mut changed, mut count, mut equalities) = (0u8, 0usize, 0usize);
        for j in 0..n {
            let new = Kind::of_bounds(lb[j], ub[j]);
            changed |= (kinds[j] as u8 ^ new as u8) & 0b0100;
            kinds[j] = new;
            check[count] = j;
            count += (new != Kind::Free) as usize;
            equalities += ((new as u8 >> 2) & 1) as usize;
        }
        let structural = changed != 0;
        self.n_bound_check = count;
        self.kind_epoch = self.kind_epoch.wrapping_add(1);
        self.n_bound_equalities = equalities;
        self.recount();
        structural
    }
}
