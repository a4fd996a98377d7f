//! Settings of the CoM MPC.

use crate::checks::{is_non_negative, is_positive};
use hylo_dynamics::CartTable;

/// Which CoM state the MPC starts its horizon from.
///
/// The MPC needs the full state $(C, \dot C, \ddot C)$ of each axis (paper Eq. 12). A robot measures
/// the CoM position and velocity only through its state estimator (noisy, and jittering with every
/// encoder and IMU sample), and its acceleration hardly at all. Re-planning from the measurement every
/// tick feeds that noise straight into the reference handed to the whole-body IK; re-planning from the
/// previous plan's own prediction at the current time keeps the reference smooth and consistent from
/// tick to tick, which is the common practice for kinematically (position-) controlled robots such as
/// Pholus, whose IK tracks the reference closely.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum StateFeedback {
    /// Start from the previous plan's prediction at the tick's time; fall back to the measured state
    /// on the first tick, after [`ComMpcWorkspace::reset`](super::ComMpcWorkspace::reset), when the
    /// previous plan does not cover the tick's time, or when the measured state has drifted from the
    /// prediction by more than the reset thresholds (a push, a slip). The default.
    #[default]
    PreviousPlan,
    /// Start from the measured (estimated) state every tick: closed-loop, at the price of the
    /// estimator's noise in the reference.
    Measured,
}

/// The soft ZMP reference ${}^{ref}\mathbf Z$ of each knot (paper Eq. 13).
#[derive(Copy, Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(tag = "kind", rename_all = "snake_case"))]
pub enum ZmpReference {
    /// The centroid of the support polygon, as the paper has it. With one leg lifted the ZMP, and
    /// the CoM, travel to the centroid of the remaining triangle: about 11 cm diagonally for Pholus.
    #[default]
    Centroid,
    /// The point nearest the centroid of all feet (lifted ones included) that lies at least
    /// `margin` inside the support polygon (the support's centroid when the polygon is too small):
    /// with one leg lifted, just `margin` across the diagonal. Less sway, less margin.
    Inset {
        /// Distance kept from the polygon's edges (m).
        margin: f64,
    },
}

/// Settings of [`ComMpcModel`](super::ComMpcModel). All are setup-only: a change builds a new model
/// and workspace.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct ComMpcSettings {
    /// Knot interval $dt$ (s). Default 0.1 s (paper Sec. II-B).
    pub dt: f64,
    /// Horizon length (s); the number of knot intervals is $N$ = `round(horizon / dt)`. Default 1.6 s.
    pub horizon: f64,
    /// Jerk weight $\alpha$ of paper Eq. 13 (per (m/s³)²). Default 1e-4 (with $\beta$ = 1: a
    /// time constant of about 0.4 s to settle onto a new polygon centre).
    pub jerk_weight: f64,
    /// ZMP tracking weight $\beta$ of paper Eq. 13 (per m²). Default 1.
    pub zmp_weight: f64,
    /// Whether the ZMP is also held inside the shrunk support polygon at every knot as a hard
    /// constraint (paper Sec. II-B: needed for trotting and bounding). When the hard problem is
    /// infeasible the MPC falls back to the soft problem and says so in the report. Default true.
    pub hard_constraints: bool,
    /// Whether a leg counts for the support polygon of knot `k` (hard constraint and ZMP
    /// reference) only if it supports at the knots `k - 1`, `k` and `k + 1`. The knots sample the
    /// contacts every $dt$; a foot that lifts between two knots would otherwise leave the ZMP in
    /// between outside the remaining support. Default true.
    pub guard_contact_switches: bool,
    /// Shrink margin of the support polygon for the hard constraint (m). Default 0.02 m.
    pub shrink_margin: f64,
    /// Where the soft ZMP reference lies in each knot's support polygon. Default
    /// [`ZmpReference::Centroid`] (paper Eq. 13).
    pub zmp_reference: ZmpReference,
    /// Whether a knot supported by an area takes as its soft ZMP reference the centre of a line
    /// support (two contacts, as the hind axle while the front pair is lifted, paper Fig. 3 c) that
    /// follows later in the horizon, instead of its own reference: the CoM then moves over the line
    /// while it still has an area to move on, instead of meeting it with the line, from where it
    /// can only approach the line asymptotically. Default true.
    pub preview_line_support: bool,
    /// Whether the hard problem also holds the capture point $\boldsymbol\xi = \mathbf C +
    /// \dot{\mathbf C}/\omega$, $\omega = 1/\sqrt{K}$ (paper Eq. 11), on a line support (two
    /// contacts) at the last knot of each line phase in the horizon: with the ZMP on the line
    /// throughout the phase (the hard rows), $\boldsymbol\xi - \mathbf Z$ grows as $e^{\omega t}$,
    /// so a capture point on the line at its end keeps the CoM over the line for the whole phase.
    /// A line that moves (the robot drives on it at $\dot{\mathbf p}$) holds the capture point
    /// relative to it, $(\mathbf C - \mathbf p) + (\dot{\mathbf C} - \dot{\mathbf p})/\omega$,
    /// the line's speed taken from the contact plan's last two knots of the phase.
    /// Without it the plan may let the CoM fall off the line toward the support that comes next
    /// (the bound's forward fall onto the landing front wheels, or a runaway of a long line phase).
    /// A line met with the capture point off it cannot hold it (the report says
    /// [`CapturePoint::Dropped`](super::CapturePoint::Dropped) and the ZMP rows are kept). Turn it
    /// off for gaits meant to fall from one line onto the next, such as a trot. Default true.
    pub line_capture_point: bool,
    /// Half-width of the band around the line that holds the capture point of
    /// [`Self::line_capture_point`] (m). Default 0.01 m.
    pub capture_point_band: f64,
    /// Distance (m, default 0.03) by which that band's centre leads the line toward the centroid of
    /// the support that follows the line phase (no lead at the horizon's end, and never past that
    /// centroid). The CoM then leaves the line already moving on to the next support: met with the
    /// CoM on the line, a polygon shrunk by [`Self::shrink_margin`] holds the ZMP ahead of the CoM
    /// and can only push it back off the line.
    pub capture_point_lead: f64,
    /// Half-width of the band the hard constraint allows around a two-contact segment or a
    /// one-contact point (m). Default 0.01 m.
    pub band_tolerance: f64,
    /// Jerk weight of the CoM height smoother (per (m/s³)²). Default 1e-4.
    pub height_jerk_weight: f64,
    /// Tracking weight of the CoM height smoother (per m²). Default 1.
    pub height_weight: f64,
    /// Gravity and the guards of $K = C_z/(\ddot C_z + g)$ (paper Eq. 11). Default [`CartTable::default`].
    #[cfg_attr(feature = "serde", serde(skip))]
    pub cart_table: CartTable,
    /// Which state the horizon starts from. Default [`StateFeedback::PreviousPlan`].
    pub feedback: StateFeedback,
    /// With [`StateFeedback::PreviousPlan`]: measured-minus-predicted CoM position distance (m) above
    /// which the MPC restarts from the measured state. Default 0.05 m.
    pub reset_position: f64,
    /// With [`StateFeedback::PreviousPlan`]: measured-minus-predicted CoM velocity difference (m/s)
    /// above which the MPC restarts from the measured state. Default 0.5 m/s.
    pub reset_velocity: f64,
    /// Largest change of any knot's $K$ (s²) that keeps the previous $K$ profile, and with it the
    /// QP's Hessian and constraint matrix (so the solver keeps its factorisation while the height
    /// profile drifts slowly). The ZMP error this admits is at most `k_tolerance` × $|\ddot C|$:
    /// 10 µm per m/s² of horizontal CoM acceleration at the default 1e-5 s² ($K \approx$ 0.09 s²
    /// for Pholus). 0 refreshes $K$ on every change.
    pub k_tolerance: f64,
    /// Settings handed to the QP solver.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub solver: hylo_solver::QpSettings,
}

impl Default for ComMpcSettings {
    fn default() -> Self {
        Self {
            dt: 0.1,
            horizon: 1.6,
            jerk_weight: 1e-4,
            zmp_weight: 1.0,
            hard_constraints: true,
            guard_contact_switches: true,
            shrink_margin: 0.02,
            zmp_reference: ZmpReference::Centroid,
            preview_line_support: true,
            line_capture_point: true,
            capture_point_band: 0.01,
            capture_point_lead: 0.03,
            band_tolerance: 0.01,
            height_jerk_weight: 1e-4,
            height_weight: 1.0,
            cart_table: CartTable::default(),
            feedback: StateFeedback::PreviousPlan,
            reset_position: 0.05,
            reset_velocity: 0.5,
            k_tolerance: 1e-5,
            solver: hylo_solver::QpSettings::default(),
        }
    }
}

/// A setting out of its domain.
#[derive(Copy, Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("ComMpcSettings::{name} {reason}")]
pub struct SettingsError {
    /// The field.
    pub name: &'static str,
    /// What is wrong with it.
    pub reason: &'static str,
}

impl ComMpcSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`SettingsError`] naming the first bad field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        let positive = |name, v: f64| {
            if is_positive(v) {
                Ok(())
            } else {
                Err(SettingsError {
                    name,
                    reason: "must be finite and positive",
                })
            }
        };
        let non_negative = |name, v: f64| {
            if is_non_negative(v) {
                Ok(())
            } else {
                Err(SettingsError {
                    name,
                    reason: "must be finite and non-negative",
                })
            }
        };
        positive("dt", self.dt)?;
        positive("horizon", self.horizon)?;
        let n = (self.horizon / self.dt).round();
        if n < 1.0 {
            return Err(SettingsError {
                name: "horizon",
                reason: "must span at least one knot interval",
            });
        }
        if n > 200.0 {
            return Err(SettingsError {
                name: "horizon",
                reason: "must span at most 200 knot intervals",
            });
        }
        positive("jerk_weight", self.jerk_weight)?;
        positive("zmp_weight", self.zmp_weight)?;
        non_negative("shrink_margin", self.shrink_margin)?;
        if let ZmpReference::Inset { margin } = self.zmp_reference {
            non_negative("zmp_reference.margin", margin)?;
        }
        non_negative("band_tolerance", self.band_tolerance)?;
        non_negative("capture_point_band", self.capture_point_band)?;
        non_negative("capture_point_lead", self.capture_point_lead)?;
        positive("height_jerk_weight", self.height_jerk_weight)?;
        positive("height_weight", self.height_weight)?;
        if self.cart_table.validate().is_err() {
            return Err(SettingsError {
                name: "cart_table",
                reason: "needs finite, positive gravity and guards",
            });
        }
        positive("reset_position", self.reset_position)?;
        positive("reset_velocity", self.reset_velocity)?;
        non_negative("k_tolerance", self.k_tolerance)?;
        Ok(())
    }

    /// Number of knot intervals $N$ of the horizon.
    pub fn n_intervals(&self) -> usize {
        (self.horizon / self.dt).round().max(1.0) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_values_named() {
        let s = ComMpcSettings::default();
        assert!(s.validate().is_ok());
        assert_eq!(s.n_intervals(), 16);
        let bad = ComMpcSettings {
            zmp_weight: f64::NAN,
            ..s.clone()
        };
        assert_eq!(bad.validate().unwrap_err().name, "zmp_weight");
        let bad = ComMpcSettings {
            horizon: 0.01,
            ..s.clone()
        };
        assert_eq!(bad.validate().unwrap_err().name, "horizon");
    }
}
