//! The cart-table ZMP with a predefined CoM height profile (paper Eqs. 10-11).
//!
//! Neglecting the angular momentum about the CoM (paper Eq. 10 with $\dot L = 0$) and fixing the
//! height trajectory beforehand, the ZMP is linear in the horizontal CoM motion:
//!
//! $$Z_{x,y} = C_{x,y} - K\,\ddot C_{x,y},\qquad K = \frac{C_z}{\ddot C_z + g}$$
//!
//! where $C_z$ is the CoM height above the plane the ZMP is taken on.

use nalgebra::Vector2;

use crate::DynamicsError;

/// Standard gravity (m/s²).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// ZMP of the cart-table model: $Z = C - K \ddot C$ (paper Eq. 11).
///
/// `com`, `com_acc`: horizontal CoM position (m) and acceleration (m/s²), world frame; `k` (s²) from
/// [`CartTable::k`]. Allocation: none.
///
/// # Examples
/// ```
/// use hylo_dynamics::zmp::zmp;
/// use nalgebra::Vector2;
/// let z = zmp(Vector2::new(0.1, 0.0), Vector2::new(1.0, 0.0), 0.09);
/// assert!((z.x - 0.01).abs() < 1e-15);
/// ```
#[inline]
pub fn zmp(com: Vector2<f64>, com_acc: Vector2<f64>, k: f64) -> Vector2<f64> {
    // Z = C − K C̈
    com - com_acc * k
}

/// The cart-table parameter with guards for a physically meaningless height profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartTable {
    /// Gravitational acceleration $g$ (m/s²).
    pub gravity: f64,
    /// Smallest CoM height above the ZMP plane used in $K$ (m); below it the height is clamped.
    pub min_height: f64,
    /// Smallest vertical support acceleration $\ddot C_z + g$ used in $K$ (m/s²); a CoM falling
    /// faster than $g$ minus this is clamped (the feet would leave the ground).
    pub min_support_acceleration: f64,
}

impl Default for CartTable {
    /// $g$ = 9.80665 m/s², height ≥ 0.05 m, $\ddot C_z + g$ ≥ 0.1 g.
    fn default() -> Self {
        Self {
            gravity: STANDARD_GRAVITY,
            min_height: 0.05,
            min_support_acceleration: 0.1 * STANDARD_GRAVITY,
        }
    }
}

/// The value of [`CartTable::k`] and whether a guard clamped it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartTableK {
    /// $K$ (s²).
    pub k: f64,
    /// Whether the height or the support acceleration was clamped.
    pub clamped: bool,
}

impl CartTable {
    /// Checks that every field is finite and positive.
    ///
    /// # Errors
    /// [`DynamicsError::InvalidParameter`] naming the first bad field.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        for (name, v) in [
            ("gravity", self.gravity),
            ("min_height", self.min_height),
            ("min_support_acceleration", self.min_support_acceleration),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(DynamicsError::InvalidParameter { name, value: v });
            }
        }
        Ok(())
    }

    /// $K = C_z / (\ddot C_z + g)$ (paper Eq. 11) for the CoM height `height` above the ZMP plane (m)
    /// and the vertical CoM acceleration `acc_z` (m/s²), with both guards applied.
    ///
    /// Non-finite inputs are the caller's to reject; they give a non-finite $K$. Allocation: none.
    #[inline]
    pub fn k(&self, height: f64, acc_z: f64) -> CartTableK {
        let h = height.max(self.min_height);
        let support = (acc_z + self.gravity).max(self.min_support_acceleration);
        CartTableK {
            // K = C_z / (C̈_z + g)
            k: h / support,
            clamped: h != height || support != acc_z + self.gravity,
        }
    }

    /// $K$ of a CoM standing still at `height` (m) above the ZMP plane: $C_z/g$.
    pub fn static_k(&self, height: f64) -> f64 {
        self.k(height, 0.0).k
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn k_and_guards() {
        let ct = CartTable::default();
        let k = ct.k(0.9, 0.0);
        assert!((k.k - 0.9 / STANDARD_GRAVITY).abs() < 1e-15 && !k.clamped);
        let up = ct.k(0.9, 2.0);
        assert!(up.k < k.k && !up.clamped);
        let fall = ct.k(0.9, -20.0);
        assert!(fall.clamped && fall.k.is_finite() && fall.k > 0.0);
        let low = ct.k(-0.1, 0.0);
        assert!(low.clamped && low.k > 0.0);
        assert!(ct.validate().is_ok());
        let bad = CartTable {
            gravity: f64::NAN,
            ..ct
        };
        assert!(bad.validate().is_err());
    }
}
