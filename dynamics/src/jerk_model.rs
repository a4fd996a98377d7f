//! The discrete jerk-input model of one CoM axis (paper Eq. 12).
//!
//! Each axis of the CoM is a triple integrator with state $\mathbf X = (C, \dot C, \ddot C)$ and the
//! jerk $\dddot C$ as input, held constant over a knot interval $dt$:
//!
//! $$\mathbf X^{k+1} = \mathbf A \mathbf X^k + \mathbf B \dddot C^k,\quad
//! \mathbf A = \begin{bmatrix}1 & dt & dt^2/2\\ 0 & 1 & dt\\ 0 & 0 & 1\end{bmatrix},\quad
//! \mathbf B = \begin{bmatrix}dt^3/6\\ dt^2/2\\ dt\end{bmatrix}.$$
//!
//! The same polynomial evaluated at any $\tau \in [0, dt]$ ([`propagate`]) gives the state between
//! knots, which is how a controller running faster than the knots samples the trajectory.

use nalgebra::{Matrix3, Vector3};

use crate::DynamicsError;

/// State $(C, \dot C, \ddot C)$ of one CoM axis (m, m/s, m/s²).
pub type AxisState = Vector3<f64>;

/// State of one axis after holding the jerk `jerk` (m/s³) for `tau` seconds from `x`: the exact
/// solution of the triple integrator (paper Eq. 12 with $dt = \tau$).
///
/// `tau` may be any finite time, also negative (backwards in time). Allocation: none.
///
/// # Examples
/// ```
/// use hylo_dynamics::jerk_model::propagate;
/// use nalgebra::Vector3;
/// let x = propagate(&Vector3::new(0.0, 1.0, 0.0), 0.0, 0.5);
/// assert!((x[0] - 0.5).abs() < 1e-15);
/// ```
#[inline]
pub fn propagate(x: &AxisState, jerk: f64, tau: f64) -> AxisState {
    let t2 = tau * tau;
    let t3 = t2 * tau;
    Vector3::new(
        // C(τ) = C + Ċ τ + C̈ τ²/2 + u τ³/6
        x[0] + x[1] * tau + x[2] * t2 / 2.0 + jerk * t3 / 6.0,
        // Ċ(τ) = Ċ + C̈ τ + u τ²/2
        x[1] + x[2] * tau + jerk * t2 / 2.0,
        // C̈(τ) = C̈ + u τ
        x[2] + jerk * tau,
    )
}

/// The discrete model of paper Eq. 12 for a fixed knot interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JerkModel {
    dt: f64,
    a: Matrix3<f64>,
    b: Vector3<f64>,
}

impl JerkModel {
    /// The model for the knot interval `dt` (s).
    ///
    /// # Errors
    /// [`DynamicsError::InvalidInterval`] unless `dt` is finite and positive.
    pub fn new(dt: f64) -> Result<Self, DynamicsError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(DynamicsError::InvalidInterval { dt });
        }
        #[rustfmt::skip]
        let a = Matrix3::new(
            1.0, dt, dt * dt / 2.0,
            0.0, 1.0, dt,
            0.0, 0.0, 1.0,
        );
        let b = Vector3::new(dt * dt * dt / 6.0, dt * dt / 2.0, dt);
        Ok(Self { dt, a, b })
    }

    /// The knot interval $dt$ (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The state matrix $\mathbf A$ of paper Eq. 12.
    pub fn a(&self) -> &Matrix3<f64> {
        &self.a
    }

    /// The input vector $\mathbf B$ of paper Eq. 12.
    pub fn b(&self) -> &Vector3<f64> {
        &self.b
    }

    /// One knot step $\mathbf X^{k+1} = \mathbf A \mathbf X^k + \mathbf B \dddot C^k$ (paper Eq. 12).
    /// Allocation: none.
    #[inline]
    pub fn step(&self, x: &AxisState, jerk: f64) -> AxisState {
        self.a * x + self.b * jerk
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_matches_propagate_and_composes() {
        let m = JerkModel::new(0.1).unwrap();
        let x = Vector3::new(0.3, -0.2, 1.5);
        let a = m.step(&x, 4.0);
        let b = propagate(&x, 4.0, 0.1);
        assert!((a - b).norm() < 1e-15);
        // two half steps make one step
        let h = propagate(&propagate(&x, 4.0, 0.05), 4.0, 0.05);
        assert!((h - a).norm() < 1e-14);
        // backwards undoes forwards
        assert!((propagate(&a, 4.0, -0.1) - x).norm() < 1e-14);
    }

    #[test]
    fn rejects_bad_interval() {
        for dt in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            assert!(JerkModel::new(dt).is_err());
        }
    }
}
