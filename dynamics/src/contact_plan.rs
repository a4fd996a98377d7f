//! The planner's contacts over the MPC horizon: the interface between the hybrid foot placement
//! planner (paper Sec. II-A) and the CoM trajectory optimisation (paper Sec. II-B).

use nalgebra::Vector3;

/// Contact points and contact status $(\mathbf r_i, c_i)$ (paper Eq. 1) of every leg at every knot of
/// the MPC horizon.
///
/// Knot `k` lies at time $t + k\,dt$ after the tick's time $t$ (knot 0 is now). The contact point of
/// a leg is where its wheel touches the ground, `wheel hub − r·n` for the ground normal `n`, in the
/// world frame (m); for a swinging leg it is the planned foot position (not used by the support
/// polygon).
///
/// Sized once by [`ContactPlan::new`]; the planner refills it every tick with [`ContactPlan::set`].
/// Nothing here allocates after construction.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactPlan {
    n_legs: usize,
    n_knots: usize,
    dt: f64,
    /// Knot-major: `points[k * n_legs + leg]`.
    points: Vec<Vector3<f64>>,
    /// Knot-major: `in_contact[k * n_legs + leg]`.
    in_contact: Vec<bool>,
}

impl ContactPlan {
    /// A plan for `n_legs` legs over `n_knots` knots spaced `dt` seconds apart, every leg at the
    /// origin and in contact.
    ///
    /// # Allocation
    /// Allocates the two knot-major buffers; nothing else in this type allocates.
    pub fn new(n_legs: usize, n_knots: usize, dt: f64) -> Self {
        Self {
            n_legs,
            n_knots,
            dt,
            points: vec![Vector3::zeros(); n_legs * n_knots],
            in_contact: vec![true; n_legs * n_knots],
        }
    }

    /// Number of legs `n` (paper Eq. 1).
    pub fn n_legs(&self) -> usize {
        self.n_legs
    }

    /// Number of knots, knot 0 included.
    pub fn n_knots(&self) -> usize {
        self.n_knots
    }

    /// Time between two knots (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Time of knot `k` after the tick's time (s).
    pub fn knot_time(&self, knot: usize) -> f64 {
        knot as f64 * self.dt
    }

    /// Sets leg `leg`'s contact point (world frame, m) and status at knot `knot`.
    ///
    /// # Panics
    /// If `knot >= n_knots()` or `leg >= n_legs()` (a programming error, not bad data).
    pub fn set(&mut self, knot: usize, leg: usize, point: Vector3<f64>, in_contact: bool) {
        let i = self.index(knot, leg);
        self.points[i] = point;
        self.in_contact[i] = in_contact;
    }

    /// Leg `leg`'s contact point at knot `knot` (world frame, m).
    ///
    /// # Panics
    /// If `knot >= n_knots()` or `leg >= n_legs()`.
    pub fn point(&self, knot: usize, leg: usize) -> Vector3<f64> {
        self.points[self.index(knot, leg)]
    }

    /// Whether leg `leg` supports ($c_i = 1$) at knot `knot`.
    ///
    /// # Panics
    /// If `knot >= n_knots()` or `leg >= n_legs()`.
    pub fn in_contact(&self, knot: usize, leg: usize) -> bool {
        self.in_contact[self.index(knot, leg)]
    }

    /// The contact points of all legs at knot `knot`, in leg order.
    pub fn points_at(&self, knot: usize) -> &[Vector3<f64>] {
        let s = knot * self.n_legs;
        &self.points[s..s + self.n_legs]
    }

    /// The contact status of all legs at knot `knot`, in leg order.
    pub fn contacts_at(&self, knot: usize) -> &[bool] {
        let s = knot * self.n_legs;
        &self.in_contact[s..s + self.n_legs]
    }

    /// Whether every stored number is finite.
    pub fn is_finite(&self) -> bool {
        self.dt.is_finite() && self.points.iter().all(|p| p.iter().all(|v| v.is_finite()))
    }

    fn index(&self, knot: usize, leg: usize) -> usize {
        assert!(
            knot < self.n_knots && leg < self.n_legs,
            "ContactPlan index out of range"
        );
        knot * self.n_legs + leg
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_and_read_back() {
        let mut plan = ContactPlan::new(4, 17, 0.1);
        plan.set(3, 2, Vector3::new(1.0, 2.0, 0.15), false);
        assert_eq!(plan.point(3, 2), Vector3::new(1.0, 2.0, 0.15));
        assert!(!plan.in_contact(3, 2));
        assert!(plan.in_contact(3, 1));
        assert_eq!(plan.points_at(3)[2].z, 0.15);
        assert_eq!(plan.contacts_at(3), &[true, true, false, true]);
        assert!((plan.knot_time(5) - 0.5).abs() < 1e-15);
        assert!(plan.is_finite());
        plan.set(0, 0, Vector3::new(f64::NAN, 0.0, 0.0), true);
        assert!(!plan.is_finite());
    }
}
