//! The Cholesky factor of the Hessian, $H + \varepsilon I = L L^\top$, that maps the QP to its
//! least-distance form (DAQP: $u = L^\top x + L^{-1} g$).
use crate::linalg::aligned::AVec;
use crate::linalg::cholesky::{cholesky_in_place, padded_ld};
use crate::linalg::triangular::forward_solve;
use crate::linalg::Arch;
use crate::settings::QpSettings;
use crate::status::UpdateError;

/// $L$ with $L L^\top = H + \varepsilon I$, plus a second buffer so that a failed
/// factorisation leaves the current one untouched.
#[derive(Clone, Debug)]
pub(crate) struct HessianFactor {
    pub n: usize,
    /// Leading dimension of `l` (`n` rounded up to four).
    pub ld: usize,
    /// $L$, column-major `ld×n`, lower triangle (the upper triangle holds scratch).
    pub l: AVec,
    /// $1/L_{jj}$.
    pub inv_diag: AVec,
    /// Proximal weight $\varepsilon$ (0: $H$ strictly convex, no proximal term).
    pub eps: f64,
    /// Cached explicit inverse $L^{-1}$, column-major `ld×n`, exact zeros above the diagonal
    /// (column $j$ is the forward substitution of $e_j$), and its transpose `linv_t` (same
    /// layout, zeros below the diagonal). With them the triangular solves of every iteration
    /// become dense products without a dependency chain. Valid only while `inverse_valid`:
    /// built by [`Self::build_inverse`] when a solve finds the factor already used by an
    /// earlier solve (H unchanged between ticks, as in the MPC), and invalidated by every
    /// successful [`Self::factorize`] (a new $H$, `prox_eps` or `pd_tol`).
    pub linv: AVec,
    pub linv_t: AVec,
    pub inverse_valid: bool,
    /// Solves that ran with the current factor (saturating); reset by [`Self::factorize`].
    pub uses: u32,
    l_next: AVec,
    inv_diag_next: AVec,
}

impl HessianFactor {
    pub(crate) fn new(n: usize) -> Self {
        let ld = padded_ld(n);
        Self {
            n,
            ld,
            l: AVec::filled(0.0, ld * n),
            inv_diag: AVec::filled(0.0, n),
            eps: 0.0,
            linv: AVec::filled(0.0, ld * n),
            linv_t: AVec::filled(0.0, ld * n),
            inverse_valid: false,
            uses: 0,
            l_next: AVec::filled(0.0, ld * n),
            inv_diag_next: AVec::filled(0.0, n),
        }
    }

    fn load(&mut self, h: &[f64], shift: f64) {
        let (n, ld) = (self.n, self.ld);
        for j in 0..n {
            let dst = &mut self.l_next[j * ld..j * ld + n];
            dst.copy_from_slice(&h[j * n..(j + 1) * n]);
            dst[j] += shift;
        }
    }

    /// Factorises the symmetric `h` (column-major `n×n`, lower triangle used): without a
    /// proximal term if every pivot is above `pd_tol·s`, else $H + \varepsilon I$ with
    /// $\varepsilon$ = `prox_eps·s` (raised tenfold up to `psd_tol·s` while that fails),
    /// $s = \max(1, \max_i H_{ii})$. On error nothing changes.
    ///
    /// # Errors
    /// [`UpdateError::NotPositiveSemidefinite`] when $H + \varepsilon I$ is not positive
    /// definite.
    #[inline(always)]
    pub(crate) fn factorize<A: Arch>(
        &mut self,
        arch: A,
        h: &[f64],
        s: &QpSettings,
    ) -> Result<(), UpdateError> {
        let n = self.n;
        let scale = (0..n).fold(1.0f64, |m, j| m.max(h[j * n + j]));
        self.load(h, 0.0);
        let eps = match cholesky_in_place(
            arch,
            &mut self.l_next,
            n,
            &mut self.inv_diag_next,
            s.pd_tol * scale,
        ) {
            Ok(_) => 0.0,
            Err(_) => {
                // H + εI with ε = prox_eps·s, raised tenfold up to psd_tol·s while the
                // factorisation fails (a numerically semidefinite H with a slightly negative
                // eigenvalue).
                let mut eps = s.prox_eps * scale;
                let limit = s.psd_tol.max(s.prox_eps) * scale;
                loop {
                    self.load(h, eps);
                    match cholesky_in_place(
                        arch,
                        &mut self.l_next,
                        n,
                        &mut self.inv_diag_next,
                        1e-3 * eps,
                    ) {
                        Ok(_) => break eps,
                        Err(e) if eps * 10.0 > limit * (1.0 + 1e-12) => {
                            return Err(UpdateError::NotPositiveSemidefinite { pivot: e.index });
                        }
                        Err(_) => eps *= 10.0,
                    }
                }
            }
        };
        std::mem::swap(&mut self.l, &mut self.l_next);
        std::mem::swap(&mut self.inv_diag, &mut self.inv_diag_next);
        self.eps = eps;
        self.inverse_valid = false;
        self.uses = 0;
        Ok(())
    }

    /// Counts a solve with the current factor; from the second one on, makes sure the cached
    /// inverse exists (once per factorisation, $n^3/3$ flops).
    #[inline(always)]
    pub(crate) fn note_solve<A: Arch>(&mut self, arch: A) {
        if self.uses >= 1 && !self.inverse_valid {
            self.build_inverse(arch);
        }
        self.uses = self.uses.saturating_add(1);
    }

    /// Computes `linv` and `linv_t` from the current factor and marks them valid.
    #[inline(always)]
    pub(crate) fn build_inverse<A: Arch>(&mut self, arch: A) {
        let (n, ld) = (self.n, self.ld);
        for j in 0..n {
            let col = &mut self.linv[j * ld..(j + 1) * ld];
            col.fill(0.0);
            col[j] = 1.0;
            // L⁻¹ e_j (zero above j)
            forward_solve(arch, &self.l, ld, n, &self.inv_diag, col, j);
        }
        for j in 0..n {
            for i in 0..n {
                self.linv_t[j * ld + i] = self.linv[i * ld + j];
            }
        }
        self.inverse_valid = true;
    }
}
