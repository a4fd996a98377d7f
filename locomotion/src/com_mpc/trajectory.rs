//! The CoM state fed to the MPC and the planned CoM trajectory read back by the controller.

use hylo_dynamics::jerk_model::{propagate, AxisState};
use nalgebra::{Vector2, Vector3};

/// CoM state: position, velocity and acceleration, each (x, y, z) in the world frame (m, m/s, m/s²).
/// Per axis this is the state $\mathbf X = (C, \dot C, \ddot C)$ of paper Eq. 12.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct ComState {
    /// CoM position (m).
    pub position: Vector3<f64>,
    /// CoM velocity (m/s).
    pub velocity: Vector3<f64>,
    /// CoM acceleration (m/s²).
    pub acceleration: Vector3<f64>,
}

impl ComState {
    /// At rest at `position`.
    pub fn at_rest(position: Vector3<f64>) -> Self {
        Self {
            position,
            ..Default::default()
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && self.velocity.iter().all(|v| v.is_finite())
            && self.acceleration.iter().all(|v| v.is_finite())
    }

    /// The state $(C, \dot C, \ddot C)$ of axis `axis` (0 = x, 1 = y, 2 = z).
    pub fn axis(&self, axis: usize) -> AxisState {
        AxisState::new(
            self.position[axis],
            self.velocity[axis],
            self.acceleration[axis],
        )
    }

    /// Sets axis `axis` from $(C, \dot C, \ddot C)$.
    pub fn set_axis(&mut self, axis: usize, x: &AxisState) {
        self.position[axis] = x[0];
        self.velocity[axis] = x[1];
        self.acceleration[axis] = x[2];
    }
}

/// The CoM reference at one instant: the planned state and the jerk held over that knot interval.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct ComReference {
    /// Planned CoM state (world frame).
    pub state: ComState,
    /// Planned CoM jerk (m/s³), constant between two knots.
    pub jerk: Vector3<f64>,
}

/// The CoM trajectory of one MPC solve: the state at every knot and the piecewise-constant jerk
/// between knots (paper Eq. 12), for x and y from the ZMP QP and for z from the height profile.
///
/// Sampling between knots evaluates the jerk model exactly (cubic position, quadratic velocity,
/// linear acceleration), not a linear interpolation of the knots.
#[derive(Clone, Debug, PartialEq)]
pub struct ComTrajectory {
    start_time: f64,
    dt: f64,
    /// Knots `0..=N`.
    knots: Vec<ComState>,
    /// Intervals `0..N`.
    jerks: Vec<Vector3<f64>>,
}

impl ComTrajectory {
    /// A trajectory of `n` intervals of `dt`, at rest at the origin, starting at time 0.
    pub(crate) fn new(n: usize, dt: f64) -> Self {
        Self {
            start_time: 0.0,
            dt,
            knots: vec![ComState::default(); n + 1],
            jerks: vec![Vector3::zeros(); n],
        }
    }

    pub(crate) fn set_start_time(&mut self, t: f64) {
        self.start_time = t;
    }

    #[cfg(test)]
    pub(crate) fn knots_mut(&mut self) -> &mut [ComState] {
        &mut self.knots
    }

    #[cfg(test)]
    pub(crate) fn jerks_mut(&mut self) -> &mut [Vector3<f64>] {
        &mut self.jerks
    }

    pub(crate) fn parts_mut(&mut self) -> (&mut [ComState], &mut [Vector3<f64>]) {
        (&mut self.knots, &mut self.jerks)
    }

    /// Time of knot 0: the time of the tick that produced the trajectory (s).
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// Time of the last knot (s).
    pub fn end_time(&self) -> f64 {
        self.start_time + self.dt * self.jerks.len() as f64
    }

    /// Knot interval (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The state at every knot `0..=N` (knot `k` at `start_time() + k dt`).
    pub fn knots(&self) -> &[ComState] {
        &self.knots
    }

    /// The jerk of every interval `0..N` (m/s³).
    pub fn jerks(&self) -> &[Vector3<f64>] {
        &self.jerks
    }

    /// Moves the trajectory rigidly in the horizontal plane: positions $\mathbf x \mapsto
    /// R(\delta\psi)(\mathbf x - \mathbf c) + \mathbf c + \boldsymbol\delta$, velocities,
    /// accelerations and jerks turned by $R(\delta\psi)$ (heights untouched). Allocation: none.
    pub fn move_world(&mut self, pivot: Vector2<f64>, delta: Vector2<f64>, dpsi: f64) {
        let (s, c) = dpsi.sin_cos();
        let turn = |v: &mut Vector3<f64>| {
            let (x, y) = (v.x, v.y);
            v.x = c * x - s * y;
            v.y = s * x + c * y;
        };
        for k in &mut self.knots {
            k.position.x -= pivot.x;
            k.position.y -= pivot.y;
            turn(&mut k.position);
            k.position.x += pivot.x + delta.x;
            k.position.y += pivot.y + delta.y;
            turn(&mut k.velocity);
            turn(&mut k.acceleration);
        }
        for j in &mut self.jerks {
            turn(j);
        }
    }

    /// Whether every stored number is finite.
    pub fn is_finite(&self) -> bool {
        // a NaN or an infinity anywhere makes the sum non-finite (so may an overflow of the sum,
        // which is as bad); one pass, no branches
        let mut sum = 0.0;
        for k in &self.knots {
            sum += k.position.sum() + k.velocity.sum() + k.acceleration.sum();
        }
        for j in &self.jerks {
            sum += j.sum();
        }
        sum.is_finite()
    }

    /// The CoM reference at absolute time `t` (s), from the jerk model between knots (paper Eq. 12
    /// evaluated inside the interval).
    ///
    /// Times before `start_time()` or after `end_time()` are clamped to the trajectory's ends (the
    /// jerk reported there is that of the first or last interval); a NaN time gives knot 0.
    /// Allocation: none.
    pub fn sample(&self, t: f64) -> ComReference {
        let n = self.jerks.len();
        let span = self.dt * n as f64;
        let tau = t - self.start_time;
        let tau = if tau.is_nan() {
            0.0
        } else {
            tau.clamp(0.0, span)
        };
        let j = ((tau / self.dt).floor() as usize).min(n - 1);
        let local = tau - j as f64 * self.dt;
        let k = &self.knots[j];
        let u = self.jerks[j];
        let mut state = ComState::default();
        for axis in 0..3 {
            state.set_axis(axis, &propagate(&k.axis(axis), u[axis], local));
        }
        ComReference { state, jerk: u }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_follows_the_jerk_model() {
        let mut tr = ComTrajectory::new(2, 0.1);
        tr.set_start_time(1.0);
        tr.jerks_mut()[0] = Vector3::new(6.0, 0.0, -6.0);
        tr.jerks_mut()[1] = Vector3::new(-6.0, 0.0, 6.0);
        let k0 = ComState::default();
        let mut k1 = ComState::default();
        for a in 0..3 {
            k1.set_axis(a, &propagate(&k0.axis(a), tr.jerks()[0][a], 0.1));
        }
        let mut k2 = ComState::default();
        for a in 0..3 {
            k2.set_axis(a, &propagate(&k1.axis(a), tr.jerks()[1][a], 0.1));
        }
        tr.knots_mut().copy_from_slice(&[k0, k1, k2]);
        // cubic inside the interval: C(τ) = τ³ for u = 6
        let r = tr.sample(1.05);
        assert!((r.state.position.x - 0.05f64.powi(3)).abs() < 1e-15);
        assert_eq!(r.jerk.x, 6.0);
        assert!((tr.sample(1.1).state.position - k1.position).norm() < 1e-15);
        assert!((tr.sample(5.0).state.position - k2.position).norm() < 1e-15);
        assert_eq!(tr.sample(0.0).state, k0);
        assert_eq!(tr.sample(f64::NAN).state, k0);
    }
}
