//! Fall detection: the base's tilt from upright and its rate, from the estimated state, against
//! documented thresholds. A detected fall is a [`ControllerFault::Fall`](super::ControllerFault)
//! that latches until [`Controller::reset`](super::Controller::reset): the controller sends the
//! safe command (hold the last safe posture, wheels braking, no torque feed-forward) and plans
//! nothing more, since no plan of this controller brings a tipped robot back onto its wheels.

use crate::checks::first_not_positive;

/// Thresholds of the fall detection. The robot is falling when its tilt (angle of the base's z
/// axis from the world's vertical) exceeds `max_tilt`, or when the tilt exceeds `rate_min_tilt`
/// and grows faster than `max_tilt_rate`.
#[derive(Copy, Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct FallSettings {
    /// Whether the controller detects falls. Default true.
    pub enabled: bool,
    /// Tilt beyond which the robot is falling whatever its rate (rad). Default 0.5 (28.6°): far
    /// beyond the few degrees of any planned motion, before a wheeled-legged robot's legs can no
    /// longer catch it.
    pub max_tilt: f64,
    /// Tilt rate (rad/s, away from upright) beyond which a robot tilted past `rate_min_tilt` is
    /// falling. Default 1.0.
    pub max_tilt_rate: f64,
    /// Least tilt for the rate criterion (rad). Default 0.26 (15°).
    pub rate_min_tilt: f64,
}

impl Default for FallSettings {
    fn default() -> Self {
        Self {
            enabled: true,
            max_tilt: 0.5,
            max_tilt_rate: 1.0,
            rate_min_tilt: 0.26,
        }
    }
}

/// The base's tilt from upright (rad) and its rate away from upright (rad/s), from its orientation
/// quaternion `(x, y, z, w)` and its world-frame angular velocity `omega`:
/// $\theta = \arccos(\hat z_w \cdot \hat z_b)$, $\dot\theta = \omega \cdot
/// (\hat z_w \times \hat z_b) / \sin\theta$ (zero when upright).
pub fn tilt_and_rate(quaternion: [f64; 4], omega: [f64; 3]) -> (f64, f64) {
    let [x, y, z, w] = quaternion;
    // The base's z axis in the world: third column of the rotation matrix.
    let zb = [
        2.0 * (x * z + w * y),
        2.0 * (y * z - w * x),
        1.0 - 2.0 * (x * x + y * y),
    ];
    let cos = zb[2].clamp(-1.0, 1.0);
    let tilt = cos.acos();
    // ẑ_w × ẑ_b = (-zb_y, zb_x, 0), of length sin θ.
    let axis = [-zb[1], zb[0]];
    let sin = axis[0].hypot(axis[1]);
    let rate = if sin > 1e-9 {
        (omega[0] * axis[0] + omega[1] * axis[1]) / sin
    } else {
        0.0
    };
    (tilt, rate)
}

impl FallSettings {
    /// Whether a base of this tilt (rad) and tilt rate (rad/s) is falling.
    pub fn is_falling(&self, tilt: f64, rate: f64) -> bool {
        self.enabled
            && (tilt > self.max_tilt || (tilt > self.rate_min_tilt && rate > self.max_tilt_rate))
    }

    /// The first field out of its domain, with what is wrong.
    pub(crate) fn check(&self) -> Result<(), (&'static str, &'static str)> {
        if let Some((name, _)) = first_not_positive(&[
            ("fall.max_tilt", self.max_tilt),
            ("fall.max_tilt_rate", self.max_tilt_rate),
            ("fall.rate_min_tilt", self.rate_min_tilt),
        ]) {
            return Err((name, "must be a finite positive number"));
        }
        if self.rate_min_tilt > self.max_tilt {
            return Err(("fall.rate_min_tilt", "must not exceed fall.max_tilt"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn about_x(angle: f64) -> [f64; 4] {
        let (s, c) = (0.5 * angle).sin_cos();
        [s, 0.0, 0.0, c]
    }

    #[test]
    fn upright_has_no_tilt() {
        let (t, r) = tilt_and_rate([0.0, 0.0, 0.0, 1.0], [0.3, -0.2, 1.0]);
        assert!(t.abs() < 1e-12 && r == 0.0);
        // yaw alone is no tilt
        let (s, c) = 0.7f64.sin_cos();
        let (t, _) = tilt_and_rate([0.0, 0.0, s, c], [0.0, 0.0, 2.0]);
        assert!(t.abs() < 1e-12);
    }

    #[test]
    fn tilt_and_its_rate_match_a_roll() {
        // rolled by 0.3 rad about x, rolling further at 0.8 rad/s; about -x it comes back
        let (t, r) = tilt_and_rate(about_x(0.3), [0.8, 0.0, 0.0]);
        assert!((t - 0.3).abs() < 1e-12, "{t}");
        assert!((r - 0.8).abs() < 1e-12, "{r}");
        let (_, r) = tilt_and_rate(about_x(0.3), [-0.8, 0.0, 0.0]);
        assert!((r + 0.8).abs() < 1e-12, "{r}");
        // a rate about the other horizontal axis does not change the tilt (to first order)
        let (_, r) = tilt_and_rate(about_x(0.3), [0.0, 0.8, 0.0]);
        assert!(r.abs() < 1e-12, "{r}");
    }

    #[test]
    fn thresholds() {
        let f = FallSettings::default();
        assert!(!f.is_falling(0.1, 3.0), "fast but barely tilted");
        assert!(!f.is_falling(0.3, 0.5), "tilted, slow");
        assert!(f.is_falling(0.3, 1.5), "tilted and tipping");
        assert!(f.is_falling(0.6, -2.0), "far over, whatever the rate");
        let off = FallSettings {
            enabled: false,
            ..f
        };
        assert!(!off.is_falling(1.5, 5.0));
        assert!(f.check().is_ok());
        let bad = FallSettings {
            rate_min_tilt: 0.6,
            ..f
        };
        assert_eq!(bad.check().unwrap_err().0, "fall.rate_min_tilt");
    }
}
