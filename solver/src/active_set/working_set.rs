//! The working set of the dual active-set method and the recursive $LDL^\top$ factorisation of
//! its Gram matrix $G = \tilde M_W \tilde M_W^\top$ (DAQP `factorization.c`, written anew).
//!
//! Constraint $i$ of the working set, active on side $s_i$ ($+1$ upper or equality, $-1$ lower),
//! is stored as its least-distance row $\tilde m_i = s_i L^{-1} a_i$ (so that
//! $s_i a_i^\top x \le s_i b_i \iff \tilde m_i^\top u \le \tilde d_i$ with
//! $\tilde d_i = s_i b_i + \tilde m_i^\top v$). Adding a row appends one row to $L$ and one
//! entry to $D$; removing one is a rank-one update of the trailing block
//! (Gill, Golub, Murray & Saunders 1974, method C1). Nothing is refactorised per iteration.
use super::factor::HessianFactor;
use crate::linalg::aligned::AVec;
use crate::linalg::triangular::forward_solve;
use crate::linalg::vecops::{axpy, axpy4, dot, dot4, trmv};
use crate::linalg::Arch;
use crate::problem::{Con, ProblemData};

/// Marker for "not in the working set".
pub(crate) const NONE: usize = usize::MAX;

/// $z \leftarrow L^{-1} z$ for the unit lower `k×k` factor `lg` (row-major, stride `ldg`), by
/// rows, two at a time: $z_q \mathrel{-}= \sum_{i<q} L_{qi} z_i$ accumulates in a register (the
/// same operations in the same order as the column-wise form, so the same result), and the
/// second row takes $z_q$ from that register rather than through memory (the store-to-load
/// round trip per entry was the critical path of the column-wise form).
///
/// Rows before `from` are taken as already solved (`z[..from]` holds their result).
#[inline(always)]
fn lower_solve<A: Arch>(arch: A, lg: &[f64], ldg: usize, k: usize, z: &mut [f64], from: usize) {
    let z = &mut z[..k];
    let mut q = from.max(1);
    while q + 1 < k {
        let r0 = &lg[q * ldg..q * ldg + q];
        let r1 = &lg[(q + 1) * ldg..(q + 1) * ldg + q + 1];
        let (mut a0, mut a1) = (z[q], z[q + 1]);
        for i in 0..q {
            let zi = z[i];
            a0 = arch.fma(-r0[i], zi, a0);
            a1 = arch.fma(-r1[i], zi, a1);
        }
        a1 = arch.fma(-r1[q], a0, a1);
        z[q] = a0;
        z[q + 1] = a1;
        q += 2;
    }
    if q < k {
        let row = &lg[q * ldg..q * ldg + q];
        let mut acc = z[q];
        for (l, zi) in row.iter().zip(&z[..q]) {
            acc = arch.fma(-l, *zi, acc);
        }
        z[q] = acc;
    }
}

/// `v[dst..dst + len] = v[src..src + len]` for `src > dst`, front to back (so that it is right
/// for overlapping ranges too), as plain loads and stores.
#[inline(always)]
fn move_up(v: &mut [f64], dst: usize, src: usize, len: usize) {
    debug_assert!(src > dst);
    let v = &mut v[dst..src + len];
    let off = src - dst;
    for t in 0..len {
        v[t] = v[t + off];
    }
}

#[derive(Clone, Debug)]
pub(crate) struct WorkingSet {
    n: usize,
    /// Row stride of `lg` (= most positions, `n`).
    ldg: usize,
    /// Number of constraints in the working set.
    pub k: usize,
    /// Per position: constraint index, side, whether it is an (immutable) equality, row slot.
    pub con: Vec<usize>,
    pub sign: AVec,
    pub fixed: Vec<bool>,
    pub slot: Vec<usize>,
    /// Per position: current multiplier $\lambda$, trial multiplier $\lambda^*$, offset $\tilde d$.
    pub lambda: AVec,
    pub lambda_star: AVec,
    pub dt: AVec,
    /// $L^{-1}(-\tilde d)$ of the first `n_fwd` positions (see [`Self::trial_multipliers`]).
    fwd: AVec,
    n_fwd: usize,
    /// Per constraint: position in the working set or [`NONE`].
    pub pos_of: Vec<usize>,
    /// Row slots (`n + 1` of them, `n` wide): $\tilde m$ vectors.
    rows: AVec,
    /// First index of a slot's row that may be non-zero (a bound on $x_j$ starts at $j$); the
    /// entries before it are zero.
    start: Vec<usize>,
    free_slots: Vec<usize>,
    /// Unit lower factor, row-major, stride `ldg`.
    lg: AVec,
    dg: AVec,
    /// $1/D_{ii}$, kept with `dg` (multiplications instead of divisions in the solves).
    dg_inv: AVec,
    /// Scratch: $w = L^{-1} r$, $l = D^{-1} w$, singular direction $p$.
    w: AVec,
    l: AVec,
    pub p: AVec,
}

impl WorkingSet {
    pub(crate) fn new(n: usize, n_con: usize) -> Self {
        let cap = n.max(1);
        Self {
            n,
            ldg: cap,
            k: 0,
            con: vec![NONE; cap],
            sign: AVec::filled(0.0, cap),
            fixed: vec![false; cap],
            slot: vec![0; cap],
            lambda: AVec::filled(0.0, cap),
            lambda_star: AVec::filled(0.0, cap),
            dt: AVec::filled(0.0, cap),
            fwd: AVec::filled(0.0, cap),
            n_fwd: 0,
            pos_of: vec![NONE; n_con],
            rows: AVec::filled(0.0, (cap + 1) * n),
            start: vec![0; cap + 1],
            free_slots: (0..cap + 1).rev().collect(),
            lg: AVec::filled(0.0, cap * cap),
            dg: AVec::filled(0.0, cap),
            dg_inv: AVec::filled(0.0, cap),
            w: AVec::filled(0.0, cap),
            l: AVec::filled(0.0, cap),
            p: AVec::filled(0.0, cap),
        }
    }

    /// Empties the working set.
    pub(crate) fn clear(&mut self) {
        for pos in 0..self.k {
            self.pos_of[self.con[pos]] = NONE;
            let s = self.slot[pos];
            self.free_slots.push(s);
        }
        self.k = 0;
        self.n_fwd = 0;
    }

    #[inline]
    pub(crate) fn row(&self, pos: usize) -> (&[f64], usize) {
        let s = self.slot[pos];
        (&self.rows[s * self.n..(s + 1) * self.n], self.start[s])
    }

    #[inline]
    pub(crate) fn take_slot(&mut self) -> usize {
        // `n + 1` slots and at most `n` positions: one is always free here.
        self.free_slots.pop().unwrap_or(0)
    }

    #[inline]
    pub(crate) fn give_slot(&mut self, slot: usize) {
        self.free_slots.push(slot);
    }

    /// Writes $\tilde m = s\, L^{-1} a_{idx}$ to `slot` and returns $\|\tilde m\|^2$.
    #[inline(always)]
    pub(crate) fn compute_row<A: Arch>(
        &mut self,
        arch: A,
        d: &ProblemData,
        f: &HessianFactor,
        idx: usize,
        sign: f64,
        slot: usize,
    ) -> f64 {
        let n = self.n;
        let row = &mut self.rows[slot * n..(slot + 1) * n];
        if f.inverse_valid {
            // m̃ = s L⁻¹ a as a product with the cached inverse (a bound's is a column of it)
            let (ld, linv) = (f.ld, &f.linv);
            let start = match d.con(idx) {
                Con::Eq(i) => {
                    trmv(arch, linv, ld, true, &d.a_eq[i * n..(i + 1) * n], row);
                    0
                }
                Con::Ineq(i) => {
                    trmv(arch, linv, ld, true, &d.c[i * n..(i + 1) * n], row);
                    0
                }
                Con::Bound(j) => {
                    row.copy_from_slice(&linv[j * ld..j * ld + n]);
                    j
                }
            };
            if sign < 0.0 {
                for r in row.iter_mut() {
                    *r = -*r;
                }
            }
            self.start[slot] = start;
            let r = &row[start..];
            return dot(arch, r, r);
        }
        let start = match d.con(idx) {
            Con::Eq(i) => {
                for (r, a) in row.iter_mut().zip(&d.a_eq[i * n..(i + 1) * n]) {
                    *r = sign * a;
                }
                0
            }
            Con::Ineq(i) => {
                for (r, a) in row.iter_mut().zip(&d.c[i * n..(i + 1) * n]) {
                    *r = sign * a;
                }
                0
            }
            Con::Bound(j) => {
                // L⁻¹ e_j is zero above j (kept zero so that dot products may start early).
                row.fill(0.0);
                row[j] = sign;
                j
            }
        };
        // m̃ = L⁻¹ (s a)
        forward_solve(arch, &f.l, f.ld, n, &f.inv_diag, row, start);
        self.start[slot] = start;
        let r = &row[start..];
        dot(arch, r, r)
    }

    /// $\tilde d = s\, b + \tilde m^\top v$ for position `pos`.
    #[inline(always)]
    pub(crate) fn offset<A: Arch>(&self, arch: A, d: &ProblemData, pos: usize, v: &[f64]) -> f64 {
        let (row, st) = self.row(pos);
        let s = self.sign[pos];
        // d̃ = s b + m̃ᵀ v
        s * d.side_bound(self.con[pos], s) + dot(arch, &row[st..], &v[st..])
    }

    /// $\tilde d$ of every position, four rows at a time.
    #[inline(always)]
    pub(crate) fn all_offsets<A: Arch>(&mut self, arch: A, d: &ProblemData, v: &[f64]) {
        let (n, k) = (self.n, self.k);
        self.n_fwd = 0;
        let mut pos = 0;
        while pos + 4 <= k {
            let sl = [
                self.slot[pos],
                self.slot[pos + 1],
                self.slot[pos + 2],
                self.slot[pos + 3],
            ];
            let st = sl.iter().map(|&s| self.start[s]).min().unwrap_or(0);
            let r = |s: usize| &self.rows[s * n + st..(s + 1) * n];
            let mv = dot4(arch, r(sl[0]), r(sl[1]), r(sl[2]), r(sl[3]), &v[st..n]);
            for q in 0..4 {
                let sg = self.sign[pos + q];
                // d̃ = s b + m̃ᵀ v
                self.dt[pos + q] = sg * d.side_bound(self.con[pos + q], sg) + mv[q];
            }
            pos += 4;
        }
        while pos < k {
            self.dt[pos] = self.offset(arch, d, pos, v);
            pos += 1;
        }
    }

    /// Tries to append the row in `slot` as constraint `idx`. Computes
    /// $r = \tilde M_W \tilde m$, $w = L^{-1} r$, $l = D^{-1} w$ and the new pivot
    /// $\|\tilde m\|^2 - w^\top l$; appends when the pivot is above `tol·‖m̃‖²` and returns
    /// `true`. Otherwise nothing changes but $l$ is kept for [`Self::singular_direction`].
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn try_append<A: Arch>(
        &mut self,
        arch: A,
        idx: usize,
        sign: f64,
        fixed: bool,
        slot: usize,
        norm2: f64,
        tol: f64,
    ) -> bool {
        let (n, k, ldg) = (self.n, self.k, self.ldg);
        let rows = &self.rows;
        let new = &rows[slot * n..(slot + 1) * n];
        let st_new = self.start[slot];
        // r_i = m̃_iᵀ m̃, four rows at a time when they start together
        let mut i = 0;
        while i < k {
            let s0 = self.slot[i];
            if i + 4 <= k {
                let (s1, s2, s3) = (self.slot[i + 1], self.slot[i + 2], self.slot[i + 3]);
                // Rows are zero below their start, so one common start is exact.
                let st = st_new.max(
                    self.start[s0]
                        .min(self.start[s1])
                        .min(self.start[s2])
                        .min(self.start[s3]),
                );
                let r = dot4(
                    arch,
                    &rows[s0 * n + st..(s0 + 1) * n],
                    &rows[s1 * n + st..(s1 + 1) * n],
                    &rows[s2 * n + st..(s2 + 1) * n],
                    &rows[s3 * n + st..(s3 + 1) * n],
                    &new[st..],
                );
                self.w[i..i + 4].copy_from_slice(&r);
                i += 4;
                continue;
            }
            let st = st_new.max(self.start[s0]);
            self.w[i] = dot(arch, &rows[s0 * n + st..(s0 + 1) * n], &new[st..]);
            i += 1;
        }
        // w = L⁻¹ r (unit lower, row-major)
        lower_solve(arch, &self.lg, ldg, k, &mut self.w, 0);
        // l = D⁻¹ w ; pivot = ‖m̃‖² − wᵀ D⁻¹ w
        let mut pivot = norm2;
        for i in 0..k {
            let li = self.w[i] * self.dg_inv[i];
            self.l[i] = li;
            pivot -= li * self.w[i];
        }
        if !(pivot > tol * norm2) || k >= self.ldg || norm2 <= 0.0 {
            return false;
        }
        self.lg[k * ldg..k * ldg + k].copy_from_slice(&self.l[..k]);
        self.dg[k] = pivot;
        self.dg_inv[k] = 1.0 / pivot;
        self.con[k] = idx;
        self.sign[k] = sign;
        self.fixed[k] = fixed;
        self.slot[k] = slot;
        self.lambda[k] = 0.0;
        self.dt[k] = 0.0;
        self.pos_of[idx] = k;
        self.k = k + 1;
        self.invalidate_forward(k);
        true
    }

    /// After a failed [`Self::try_append`]: $p = -L^{-\top} l$, the multiplier direction with
    /// $\tilde M_W^\top p = -\tilde m$, in `self.p[..k]`.
    #[inline(always)]
    pub(crate) fn singular_direction<A: Arch>(&mut self, arch: A) {
        let (k, ldg) = (self.k, self.ldg);
        for i in 0..k {
            self.p[i] = -self.l[i];
        }
        // z ← L⁻ᵀ z by rows from the bottom: z[..q] -= z_q L[q, ..q]
        for q in (1..k).rev() {
            let zq = self.p[q];
            axpy(arch, -zq, &self.lg[q * ldg..q * ldg + q], &mut self.p[..q]);
        }
    }

    /// $z \leftarrow G^{-1} z$ for the first `k` entries.
    #[inline(always)]
    pub(crate) fn solve_gram<A: Arch>(&self, arch: A, z: &mut [f64]) {
        lower_solve(arch, &self.lg, self.ldg, self.k, z, 0);
        self.solve_gram_after_forward(arch, z);
    }

    /// The rest of [`Self::solve_gram`] after the forward substitution: $z \leftarrow L^{-\top}
    /// D^{-1} z$.
    #[inline(always)]
    fn solve_gram_after_forward<A: Arch>(&self, arch: A, z: &mut [f64]) {
        let k = self.k;
        for i in 0..k {
            z[i] *= self.dg_inv[i];
        }
        self.backward(arch, z);
    }

    /// $z \leftarrow L^{-\top} z$ for the first `k` entries.
    #[inline(always)]
    fn backward<A: Arch>(&self, arch: A, z: &mut [f64]) {
        let (k, ldg) = (self.k, self.ldg);
        // z ← L⁻ᵀ z by rows from the bottom: z[..q] -= z_q L[q, ..q] (scalar: the next step
        // reads what this one wrote, and k is small)
        let z = &mut z[..k];
        for q in (1..k).rev() {
            let zq = z[q];
            let row = &self.lg[q * ldg..q * ldg + q];
            for (zi, l) in z[..q].iter_mut().zip(row) {
                *zi = arch.fma(-zq, *l, *zi);
            }
        }
    }

    /// $\lambda^* = -G^{-1} \tilde d$ into `lambda_star`. The forward substitution
    /// $L^{-1}(-\tilde d)$ of the positions before `n_fwd` is kept from the previous call
    /// (their rows of $L$ and their $\tilde d$ are unchanged: an append or a removal only
    /// touches the positions from its own on), so after an append only the new row is
    /// substituted. Same operations on the same numbers as a full substitution.
    #[inline(always)]
    pub(crate) fn trial_multipliers<A: Arch>(&mut self, arch: A) {
        let k = self.k;
        let from = self.n_fwd.min(k);
        // the substitution runs in `fwd` (which keeps it), D⁻¹ on the way to λ*
        for i in from..k {
            self.fwd[i] = -self.dt[i];
        }
        lower_solve(arch, &self.lg, self.ldg, k, &mut self.fwd, from);
        self.n_fwd = k;
        let mut z = std::mem::take(&mut self.lambda_star);
        for i in 0..k {
            z[i] = self.fwd[i] * self.dg_inv[i];
        }
        self.backward(arch, &mut z);
        self.lambda_star = z;
    }

    /// Marks the kept forward substitution of [`Self::trial_multipliers`] stale from position
    /// `pos` on (the offsets $\tilde d$ or rows of $L$ from `pos` on change).
    #[inline(always)]
    pub(crate) fn invalidate_forward(&mut self, pos: usize) {
        self.n_fwd = self.n_fwd.min(pos);
    }

    /// Removes position `pos`: rank-one update $L_{22} D_{22} L_{22}^\top + d_r w w^\top$ of the
    /// trailing block, then the rows and per-position data move up by one.
    #[inline(always)]
    pub(crate) fn remove(&mut self, pos: usize) {
        let (k, ldg) = (self.k, self.ldg);
        let r = pos;
        self.invalidate_forward(r);
        // w = L[r+1..k, r]
        for i in r + 1..k {
            self.w[i] = self.lg[i * ldg + r];
        }
        let mut alpha = self.dg[r];
        for i in r + 1..k {
            let p = self.w[i];
            let di = self.dg[i];
            // d̄_i = d_i + α p²
            let dbar = di + alpha * p * p;
            let beta = p * alpha / dbar;
            alpha = alpha * di / dbar;
            self.dg[i] = dbar;
            self.dg_inv[i] = 1.0 / dbar;
            for q in i + 1..k {
                // w_q -= p L_qi ; L̄_qi = L_qi + β w_q
                let lqi = self.lg[q * ldg + i];
                let wq = self.w[q] - p * lqi;
                self.w[q] = wq;
                self.lg[q * ldg + i] = lqi + beta * wq;
            }
        }
        // Row i moves to i−1 without column r (inline copies: a memmove call per row cost
        // more than the copy).
        for i in r + 1..k {
            let src = i * ldg;
            let dst = (i - 1) * ldg;
            move_up(&mut self.lg, dst, src, r);
            move_up(&mut self.lg, dst + r, src + r + 1, i - 1 - r);
        }
        self.pos_of[self.con[r]] = NONE;
        let s = self.slot[r];
        self.free_slots.push(s);
        for i in r + 1..k {
            self.con[i - 1] = self.con[i];
            self.sign[i - 1] = self.sign[i];
            self.fixed[i - 1] = self.fixed[i];
            self.slot[i - 1] = self.slot[i];
            self.lambda[i - 1] = self.lambda[i];
            self.lambda_star[i - 1] = self.lambda_star[i];
            self.dt[i - 1] = self.dt[i];
            self.dg[i - 1] = self.dg[i];
            self.dg_inv[i - 1] = self.dg_inv[i];
            self.pos_of[self.con[i - 1]] = i - 1;
        }
        self.k = k - 1;
    }

    /// $u = -\sum_i \lambda_i \tilde m_i$, four rows per pass over $u$.
    #[inline(always)]
    pub(crate) fn primal_u<A: Arch>(&self, arch: A, u: &mut [f64]) {
        let (n, k) = (self.n, self.k);
        u.fill(0.0);
        let mut pos = 0;
        while pos + 4 <= k {
            let sl = [
                self.slot[pos],
                self.slot[pos + 1],
                self.slot[pos + 2],
                self.slot[pos + 3],
            ];
            let st = sl.iter().map(|&s| self.start[s]).min().unwrap_or(0);
            let r = |s: usize| &self.rows[s * n + st..(s + 1) * n];
            let l = &self.lambda[pos..pos + 4];
            axpy4(
                arch,
                [-l[0], -l[1], -l[2], -l[3]],
                r(sl[0]),
                r(sl[1]),
                r(sl[2]),
                r(sl[3]),
                &mut u[st..n],
            );
            pos += 4;
        }
        while pos < k {
            let (row, st) = self.row(pos);
            axpy(arch, -self.lambda[pos], &row[st..], &mut u[st..]);
            pos += 1;
        }
    }

    /// Reconstruction check for tests: $\|L D L^\top - \tilde M_W \tilde M_W^\top\|_{\max}$.
    #[cfg(test)]
    pub(crate) fn gram_error(&self) -> f64 {
        let (k, ldg, n) = (self.k, self.ldg, self.n);
        let mut err = 0.0f64;
        for i in 0..k {
            for j in 0..=i {
                let mut s = 0.0;
                for q in 0..=j {
                    let li = if q == i { 1.0 } else { self.lg[i * ldg + q] };
                    let lj = if q == j { 1.0 } else { self.lg[j * ldg + q] };
                    s += li * self.dg[q] * lj;
                }
                let (ri, _) = self.row(i);
                let (rj, _) = self.row(j);
                let st = self.start[self.slot[i]].max(self.start[self.slot[j]]);
                let g: f64 = (st..n).map(|t| ri[t] * rj[t]).sum();
                err = err.max((s - g).abs());
            }
        }
        err
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::active_set::factor::HessianFactor;
    use crate::linalg::Portable;
    use crate::problem::{ProblemData, QpDims};
    use crate::settings::QpSettings;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// One random change of the working set: removes a random member (always when it is full),
    /// else draws a constraint (rows of `d`, then the bounds) and, unless it is in the set
    /// already (`None`), appends it with the sign `sign` draws; `Some(appended)`.
    fn random_change(
        ws: &mut WorkingSet,
        rng: &mut ChaCha8Rng,
        d: &ProblemData,
        f: &HessianFactor,
        sign: impl FnOnce(&mut ChaCha8Rng) -> f64,
    ) -> Option<bool> {
        let n = d.n;
        if ws.k > 0 && (ws.k == n || rng.gen_bool(0.4)) {
            let pos = rng.gen_range(0..ws.k);
            ws.remove(pos);
            return Some(false);
        }
        let idx = rng.gen_range(0..d.m + n);
        if ws.pos_of[idx] != NONE {
            return None;
        }
        let sign = sign(rng);
        let slot = ws.take_slot();
        let norm2 = ws.compute_row(Portable, d, f, idx, sign, slot);
        let appended = ws.try_append(Portable, idx, sign, false, slot, norm2, 1e-11);
        if !appended {
            ws.give_slot(slot);
        }
        Some(appended)
    }

    /// The forward substitution kept by `trial_multipliers` across appends and removals gives
    /// bit for bit the multipliers of a full solve.
    #[test]
    fn kept_forward_substitution_is_exact() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for n in [3usize, 8, 17, 32] {
            let m = 2 * n;
            let mut d = ProblemData::zeros(QpDims { n, m_eq: 0, m });
            let c: Vec<f64> = (0..m * n).map(|_| rng.gen_range(-1.0..1.0)).collect();
            d.set_ineq_matrix(&c, |_, _| {});
            let mut h = vec![0.0; n * n];
            for i in 0..n {
                h[i * n + i] = 2.0 + i as f64 * 0.1;
            }
            let mut f = HessianFactor::new(n);
            f.factorize(Portable, &h, &QpSettings::default()).unwrap();
            let mut ws = WorkingSet::new(n, m + n);
            for _ in 0..6 * n {
                match random_change(&mut ws, &mut rng, &d, &f, |_| 1.0) {
                    None => continue,
                    Some(true) => ws.dt[ws.k - 1] = rng.gen_range(-1.0..1.0),
                    Some(false) => {}
                }
                if rng.gen_bool(0.1) {
                    // as all_offsets: every offset new
                    ws.n_fwd = 0;
                    for pos in 0..ws.k {
                        ws.dt[pos] = rng.gen_range(-1.0..1.0);
                    }
                }
                ws.trial_multipliers(Portable);
                let mut z: Vec<f64> = ws.dt[..ws.k].iter().map(|v| -v).collect();
                ws.solve_gram(Portable, &mut z);
                for pos in 0..ws.k {
                    assert_eq!(ws.lambda_star[pos].to_bits(), z[pos].to_bits());
                }
            }
        }
    }

    /// Random adds (rows and bounds) and removals keep $L D L^\top = \tilde M_W \tilde M_W^\top$
    /// (faer `llt/update.rs`: check by reconstruction).
    #[test]
    fn updates_reconstruct_the_gram_matrix() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for n in 1..=24 {
            let m = 2 * n;
            let mut d = ProblemData::zeros(QpDims { n, m_eq: 0, m });
            let c: Vec<f64> = (0..m * n).map(|_| rng.gen_range(-1.0..1.0)).collect();
            d.set_ineq_matrix(&c, |_, _| {});
            let mut h = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    h[j * n + i] = if i == j {
                        2.0 + i as f64 * 0.1
                    } else {
                        0.3 / (1.0 + (i + j) as f64)
                    };
                }
            }
            let mut f = HessianFactor::new(n);
            f.factorize(Portable, &h, &QpSettings::default()).unwrap();
            let mut ws = WorkingSet::new(n, m + n);
            let mut worst = 0.0f64;
            for step in 0..4 * n {
                let sign = |r: &mut ChaCha8Rng| if r.gen_bool(0.5) { 1.0 } else { -1.0 };
                if random_change(&mut ws, &mut rng, &d, &f, sign).is_none() {
                    continue;
                }
                worst = worst.max(ws.gram_error());
                assert!(worst < 1e-11, "n={n} step {step}: {worst}");
                for pos in 0..ws.k {
                    assert_eq!(ws.pos_of[ws.con[pos]], pos);
                }
            }
        }
    }
}
