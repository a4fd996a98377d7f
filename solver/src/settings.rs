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
    /// and OSQP do. It is also the PSD tolerance: $H$ is refused if $H + \varepsilon I$ is not
    /// positive definite. Default `1e-6`.
    pub prox_eps: f64,
    /// $H$ counts as strictly convex (no proximal term) when every Cholesky pivot is above
    /// `pd_tol` $\cdot s$. Default `1e-10`.
    pub pd_tol: f64,
    /// Allowed asymmetry $|H_{ij} - H_{ji}| \le$ `symmetry_tol` $\cdot \max(1, \max|H|)$; the
    /// lower triangle is used. Default `1e-9`.
    pub symmetry_tol: f64,
    /// Relative KKT residual below which a solution that missed the tolerances is still
    /// reported as [`SolvedInaccurate`](crate::SolveStatus::SolvedInaccurate) rather than a
    /// failure. Default `1e-5`.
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
            max_iter: 1000,
            primal_tol: 1e-9,
            stationarity_tol: 1e-9,
            multiplier_tol: 1e-12,
            singular_tol: 1e-11,
            prox_eps: 1e-6,
            pd_tol: 1e-10,
            symmetry_tol: 1e-9,
            inaccurate_tol: 1e-5,
            time_limit: None,
            admm: AdmmSettings::default(),
        }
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
    /// Checks every field against its documented range.
    ///
    /// # Errors
    /// [`SettingsError::OutOfRange`] naming the first bad field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if self.max_iter == 0 {
            return Err(SettingsError::OutOfRange { name: "max_iter" });
        }
        positive("primal_tol", self.primal_tol)?;
        positive("stationarity_tol", self.stationarity_tol)?;
        positive("multiplier_tol", self.multiplier_tol)?;
        positive("singular_tol", self.singular_tol)?;
        positive("prox_eps", self.prox_eps)?;
        positive("pd_tol", self.pd_tol)?;
        positive("symmetry_tol", self.symmetry_tol)?;
        positive("inaccurate_tol", self.inaccurate_tol)?;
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
