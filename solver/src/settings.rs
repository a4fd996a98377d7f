//! Solver settings: plain structs with public fields, `impl Default`, and `validate()`.
use crate::status::SettingsError;
use std::time::Duration;

/// Which method [`QpSolver::solve`](crate::QpSolver::solve) runs first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum QpMethod {
    /// The dual active-set method on the least-distance form of the QP (exact, warm-started).
    #[default]
    ActiveSet,
    /// Dense ADMM (OSQP's iteration), finished by an active-set polish when
    /// [`AdmmSettings::polish`] is set.
    Admm,
    /// Dense proximal interior point (PIQP's method), finished by an active-set polish when
    /// its own point misses the tolerances.
    InteriorPoint,
}

/// Settings of [`QpSolver`](crate::QpSolver). None is setup-only: all may be changed with
/// [`QpSolver::update_settings`](crate::QpSolver::update_settings).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QpSettings {
    /// Method run first. Default [`QpMethod::ActiveSet`].
    pub method: QpMethod,
    /// Reuse the previous solve's active set (and, where $H$ and the constraint rows did not
    /// change, its factorisation) at the next solve. Default `true`.
    pub warm_start: bool,
    /// When the active-set method hits its iteration cap, cycles or meets numerical trouble,
    /// run ADMM on the same problem. Default `true`.
    pub fallback_to_admm: bool,
    /// When the active-set answer is not `Solved` (iteration cap, cycling, numerical trouble,
    /// a certificate that does not hold, an inaccurate point, a checked certificate), run the
    /// interior-point method (and polish its result with the active set) before any ADMM
    /// fall-back; its answer replaces the active set's only if it is `Solved` or the active
    /// set had none. Default `false` ([`QpSettings::reliable`]: `true`).
    pub fallback_to_ipm: bool,
    /// Iteration cap of the interior-point method. Default `100` ([`QpSettings::reliable`]:
    /// `300`).
    pub ipm_max_iter: usize,
    /// Iteration cap of the active-set method (one iteration adds or removes one constraint),
    /// counted over all proximal rounds. Default `1000`.
    pub max_iter: usize,
    /// Allowed constraint violation, scaled by $\max(1, |b_i|)$ for the bound $b_i$.
    /// Default `1e-9`.
    pub primal_tol: f64,
    /// Allowed stationarity residual $\|Hx + g + A^\top y\|_\infty$, scaled by
    /// $\max(1, \|g\|_\infty)$. Default `1e-9`.
    pub stationarity_tol: f64,
    /// A multiplier counts as having the wrong sign (and its constraint leaves the working set)
    /// below `-multiplier_tol`. Default `1e-12`.
    pub multiplier_tol: f64,
    /// A constraint whose normal, in the metric of $H^{-1}$, lies within this relative squared
    /// distance of the span of the working set is treated as linearly dependent. Default `1e-11`.
    pub singular_tol: f64,
    /// Proximal weight for a semidefinite $H$, relative to $s = \max(1, \max_i H_{ii})$: the
    /// solver then iterates on $H + \varepsilon I$, $\varepsilon = $ `prox_eps` $\cdot s$, as DAQP
    /// and OSQP do. Default `1e-6`.
    pub prox_eps: f64,
    /// The PSD tolerance: when $H + \varepsilon I$ is not positive definite, $\varepsilon$ is
    /// raised tenfold up to `psd_tol` $\cdot s$, and $H$ is refused if that fails too (an
    /// eigenvalue below about $-$`psd_tol`$\cdot s$). The proximal rounds then converge to a
    /// KKT point, whose residuals are checked as always. Default `1e-4` (a numerically
    /// semidefinite $H$, smallest eigenvalue $-10^{-5}$ relative, is accepted; a clearly
    /// indefinite one refused).
    pub psd_tol: f64,
    /// $H$ counts as strictly convex (no proximal term) when every Cholesky pivot is above
    /// `pd_tol` $\cdot s$. Default `1e-10`.
    pub pd_tol: f64,
    /// Allowed asymmetry $|H_{ij} - H_{ji}| \le$ `symmetry_tol` $\cdot \max(1, \max|H|)$; the
    /// lower triangle is used. Default `1e-9`.
    pub symmetry_tol: f64,
    /// Acceptance of a solution as [`Solved`](crate::SolveStatus::Solved), checked on the
    /// returned $x$ and multipliers before `solve` returns (OSQP's and PIQP's convention, an
    /// absolute plus a relative part per residual; see [`Tolerances`]).
    pub eps: Tolerances,
    /// A solution that misses [`Self::eps`] is still reported as
    /// [`SolvedInaccurate`](crate::SolveStatus::SolvedInaccurate), rather than a failure, when
    /// each residual is within `inaccurate_tol` $\cdot (1 + \text{its scale})$ (the scales of
    /// [`Tolerances`]). Default `1e-5`.
    pub inaccurate_tol: f64,
    /// Wall-clock limit of one `solve` (checked once per iteration). Default `None`.
    pub time_limit: Option<Duration>,
    /// ADMM settings (method [`QpMethod::Admm`] and the fall-back).
    pub admm: AdmmSettings,
}

impl Default for QpSettings {
    fn default() -> Self {
        Self {
            method: QpMethod::ActiveSet,
            warm_start: true,
            fallback_to_admm: true,
            fallback_to_ipm: false,
            ipm_max_iter: 100,
            max_iter: 1000,
            primal_tol: 1e-9,
            stationarity_tol: 1e-9,
            multiplier_tol: 1e-12,
            singular_tol: 1e-11,
            prox_eps: 1e-6,
            psd_tol: 1e-4,
            pd_tol: 1e-10,
            symmetry_tol: 1e-9,
            eps: Tolerances::default(),
            inaccurate_tol: 1e-5,
            time_limit: None,
            admm: AdmmSettings::default(),
        }
    }
}

/// When a solution counts as solved: each residual at most `abs + rel · scale`
/// (OSQP's `eps_abs + eps_rel · scale`, PIQP's `eps_abs`/`eps_rel` and
/// `eps_duality_gap_abs`/`eps_duality_gap_rel`). All residuals are those of the returned
/// $(x, y)$ in the original (unscaled) problem, with the sign convention of
/// [`Solution`](crate::Solution):
///
/// * primal $r_p$ = the largest violation of any constraint (equality rows, two-sided rows,
///   simple bounds); scale: the largest finite $|l_i|$, $|u_i|$, $|b_i|$ (at least 1);
/// * dual $r_d = \|Hx + g + A_{eq}^\top y_{eq} + C^\top y + y_b\|_\infty$; scale:
///   $\max(\|Hx\|_\infty, \|g\|_\infty, \|A^\top y\|_\infty)$;
/// * duality gap $r_g = |x^\top H x + g^\top x + \sum_i b_i(y_i)\, y_i|$, $b_i(y_i)$ the
///   side that $y_i$'s sign attaches to ($u_i$ for $y_i > 0$, $l_i$ for $y_i < 0$; a multiplier
///   on an infinite side makes the gap infinite) — qpsolvers' `Solution.duality_gap`; scale:
///   $\max(|x^\top H x|, |g^\top x|, |\sum_i b_i y_i|)$.
///
/// With every `*_rel` zero the test is qpbenchmark's: [`Tolerances::absolute`]`(1e-6)` is its
/// "mid" accuracy. The defaults are the controller's (the tolerances before these settings
/// existed, plus a gap test that its QPs meet by a wide margin).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Absolute part of the primal tolerance. Default `1e-8`.
    pub primal_abs: f64,
    /// Relative part of the primal tolerance. Default `1e-8`.
    pub primal_rel: f64,
    /// Absolute part of the dual (stationarity) tolerance. Default `1e-9`.
    pub dual_abs: f64,
    /// Relative part of the dual tolerance. Default `1e-9`.
    pub dual_rel: f64,
    /// Absolute part of the duality-gap tolerance. Default `1e-7`.
    pub gap_abs: f64,
    /// Relative part of the duality-gap tolerance. Default `1e-7`.
    pub gap_rel: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            primal_abs: 1e-8,
            primal_rel: 1e-8,
            dual_abs: 1e-9,
            dual_rel: 1e-9,
            gap_abs: 1e-7,
            gap_rel: 1e-7,
        }
    }
}

impl Tolerances {
    /// `eps` on all three residuals, nothing relative (qpbenchmark's success test at
    /// accuracy `eps`: 1e-3 low, 1e-6 mid, 1e-9 high).
    pub fn absolute(eps: f64) -> Self {
        Self {
            primal_abs: eps,
            primal_rel: 0.0,
            dual_abs: eps,
            dual_rel: 0.0,
            gap_abs: eps,
            gap_rel: 0.0,
        }
    }

    fn validate(&self) -> Result<(), SettingsError> {
        positive("eps.primal_abs", self.primal_abs)?;
        positive("eps.dual_abs", self.dual_abs)?;
        positive("eps.gap_abs", self.gap_abs)?;
        for (name, v) in [
            ("eps.primal_rel", self.primal_rel),
            ("eps.dual_rel", self.dual_rel),
            ("eps.gap_rel", self.gap_rel),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(SettingsError::OutOfRange { name });
            }
        }
        Ok(())
    }
}

/// Settings of the dense ADMM iteration (OSQP, Stellato et al. 2020, Alg. 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdmmSettings {
    /// Initial step size $\rho$ (equality rows use $10^3 \rho$). Default `0.1`.
    pub rho: f64,
    /// Proximal weight $\sigma$ on $x$. Default `1e-6`.
    pub sigma: f64,
    /// Over-relaxation $\alpha \in (0, 2)$. Default `1.6`.
    pub alpha: f64,
    /// Absolute tolerance. Default `1e-7`.
    pub eps_abs: f64,
    /// Relative tolerance. Default `1e-7`.
    pub eps_rel: f64,
    /// Primal infeasibility tolerance. Default `1e-8`.
    pub eps_prim_inf: f64,
    /// Dual infeasibility tolerance. Default `1e-8`.
    pub eps_dual_inf: f64,
    /// Iteration cap. Default `4000`.
    pub max_iter: usize,
    /// Check termination every this many iterations. Default `10`.
    pub check_interval: usize,
    /// Adapt $\rho$ to balance the residuals (refactorises the dense KKT matrix). Default `true`.
    pub adaptive_rho: bool,
    /// Refactorise only when the new $\rho$ differs from the current one by more than this
    /// factor. Default `5.0`.
    pub adaptive_rho_tolerance: f64,
    /// After ADMM converges, guess the active set from its multipliers and finish with the
    /// active-set method (solution polishing, as OSQP does). Default `true`.
    pub polish: bool,
}

impl Default for AdmmSettings {
    fn default() -> Self {
        Self {
            rho: 0.1,
            sigma: 1e-6,
            alpha: 1.6,
            eps_abs: 1e-7,
            eps_rel: 1e-7,
            eps_prim_inf: 1e-8,
            eps_dual_inf: 1e-8,
            max_iter: 4000,
            check_interval: 10,
            adaptive_rho: true,
            adaptive_rho_tolerance: 5.0,
            polish: true,
        }
    }
}

fn positive(name: &'static str, v: f64) -> Result<(), SettingsError> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(SettingsError::OutOfRange { name })
    }
}

impl QpSettings {
    /// The "reliable" preset, for hard problems off the controller's path (the Maros–Meszaros
    /// set: degenerate, rank-deficient, semidefinite, up to a few hundred variables): higher
    /// iteration caps (active set and ADMM 10,000, interior point 300) and the interior-point
    /// fall-back ([`Self::fallback_to_ipm`]). The controller keeps [`QpSettings::default`].
    pub fn reliable() -> Self {
        Self {
            fallback_to_ipm: true,
            ipm_max_iter: 300,
            max_iter: 10_000,
            admm: AdmmSettings {
                max_iter: 10_000,
                ..AdmmSettings::default()
            },
            ..Self::default()
        }
    }

    /// The dual target of the active set's proximal rounds and refinement at
    /// $s_g = \max(1, \|g\|_\infty)$: the stricter of `stationarity_tol` $\cdot s_g$ and the
    /// dual acceptance tolerance at that scale.
    pub(crate) fn dual_target(&self, g_scale: f64) -> f64 {
        (self.stationarity_tol * g_scale).min(self.eps.dual_abs + self.eps.dual_rel * g_scale)
    }

    /// Checks every field against its documented range.
    ///
    /// # Errors
    /// [`SettingsError::OutOfRange`] naming the first bad field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if self.max_iter == 0 {
            return Err(SettingsError::OutOfRange { name: "max_iter" });
        }
        if self.ipm_max_iter == 0 {
            return Err(SettingsError::OutOfRange {
                name: "ipm_max_iter",
            });
        }
        positive("primal_tol", self.primal_tol)?;
        positive("stationarity_tol", self.stationarity_tol)?;
        positive("multiplier_tol", self.multiplier_tol)?;
        positive("singular_tol", self.singular_tol)?;
        positive("prox_eps", self.prox_eps)?;
        positive("psd_tol", self.psd_tol)?;
        positive("pd_tol", self.pd_tol)?;
        positive("symmetry_tol", self.symmetry_tol)?;
        positive("inaccurate_tol", self.inaccurate_tol)?;
        self.eps.validate()?;
        if self.singular_tol >= 1.0 {
            return Err(SettingsError::OutOfRange {
                name: "singular_tol",
            });
        }
        self.admm.validate()
    }
}

impl AdmmSettings {
    /// Checks every field against its documented range.
    ///
    /// # Errors
    /// [`SettingsError::OutOfRange`] naming the first bad field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("admm.rho", self.rho)?;
        positive("admm.sigma", self.sigma)?;
        if !(self.alpha > 0.0 && self.alpha < 2.0) {
            return Err(SettingsError::OutOfRange { name: "admm.alpha" });
        }
        positive("admm.eps_abs", self.eps_abs)?;
        if !(self.eps_rel >= 0.0 && self.eps_rel.is_finite()) {
            return Err(SettingsError::OutOfRange {
                name: "admm.eps_rel",
            });
        }
        positive("admm.eps_prim_inf", self.eps_prim_inf)?;
        positive("admm.eps_dual_inf", self.eps_dual_inf)?;
        if self.max_iter == 0 {
            return Err(SettingsError::OutOfRange {
                name: "admm.max_iter",
            });
        }
        if self.check_interval == 0 {
            return Err(SettingsError::OutOfRange {
                name: "admm.check_interval",
            });
        }
        if !(self.adaptive_rho_tolerance >= 1.0 && self.adaptive_rho_tolerance.is_finite()) {
            return Err(SettingsError::OutOfRange {
                name: "admm.adaptive_rho_tolerance",
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_bad_values_are_named() {
        assert_eq!(QpSettings::default().validate(), Ok(()));
        let s = QpSettings {
            primal_tol: -1.0,
            ..Default::default()
        };
        assert_eq!(
            s.validate(),
            Err(SettingsError::OutOfRange { name: "primal_tol" })
        );
        let s = QpSettings {
            admm: AdmmSettings {
                alpha: 2.5,
                ..Default::default()
            },
            ..Default::default()
        };
        assert_eq!(
            s.validate(),
            Err(SettingsError::OutOfRange { name: "admm.alpha" })
        );
        let s = QpSettings {
            prox_eps: f64::NAN,
            ..Default::default()
        };
        assert!(s.validate().is_err());
    }
}
