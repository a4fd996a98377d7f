//! Joint torque feed-forward of the planned static load: what the drives must hold so that the
//! legs do not sag under the robot's weight.
//!
//! The joints follow the IK's positions through stiff position servos (paper Sec. III: the IK
//! output is integrated and sent as joint positions). Under load such a servo settles off its
//! target by $\tau / k_p$: on Pholus's position servos the legs carrying the robot compress by
//! about a centimetre, and when a pair of wheels unloads before it lifts (the bound of paper
//! Sec. IV-D) the body tips by about a degree over the other axle, which moves the CoM 1-2 cm
//! off the line it must balance on. A joint-impedance drive takes a torque feed-forward on top
//! of its position loop (as the drives of legged robots do); this module gives it the torques of
//! the planned quasi-static load at the commanded configuration:
//! $$ \tau = M g\, J_{c,z}^T - \sum_i w_i\, M g\, J_{h_i,z}^T, $$
//! the gravity of the whole robot through its CoM Jacobian $J_c$ against the vertical contact
//! forces $w_i M g$ at the supporting wheel hubs $h_i$ (a vertical force at the contact point
//! below a hub acts on the joints as at the hub). The shares $w_i \ge 0$, $\sum w_i = 1$, put the
//! centre of pressure at the plan's ZMP (paper Eq. 10 on the CoM reference of the tick),
//! $\sum_i w_i\, p_i = p_{zmp}$, with the least $\sum w_i^2$ among the shares that do (all
//! equal on a square support with the ZMP at its centre; on two wheels the ZMP projected on
//! their segment). Wheels get no torque: they are velocity servos.

use crate::checks::is_positive;
use hylo_dynamics::zmp::zmp;
use hylo_dynamics::CartTable;
use hylo_robot::Placements;
use nalgebra::{DMatrix, Matrix3, Vector2, Vector3};

use crate::com_mpc::ComState;
use crate::description::ResolvedDescription;
use crate::wbik::IkTargets;

/// What [`StaticLoad::torques`] reads of a tick.
pub(crate) struct LoadInputs<'a, P> {
    /// The kinematics at the commanded configuration.
    pub fk: &'a P,
    /// Their CoM Jacobian, 3×nv.
    pub com_jacobian: &'a DMatrix<f64>,
    pub description: &'a ResolvedDescription,
    /// The targets whose supporting feet carry the load.
    pub targets: &'a IkTargets,
    /// The CoM reference of this tick.
    pub com: &'a ComState,
    /// The MPC's cart-table model.
    pub cart_table: &'a CartTable,
    /// The robot's mass (kg).
    pub mass: f64,
    /// The number of base velocity coordinates (the joints' columns follow them).
    pub base_nv: usize,
}

/// The feed-forward's buffers (allocated once).
pub(crate) struct StaticLoad {
    hub_jacobian: DMatrix<f64>,
    /// Per leg: its contact point (xy) and whether it supports, this tick.
    points: Vec<Vector2<f64>>,
    support: Vec<bool>,
    /// Per leg: its share of the weight this tick (0 when not supporting).
    shares: Vec<f64>,
}

impl StaticLoad {
    pub(crate) fn new(n_legs: usize, nv: usize) -> Self {
        Self {
            hub_jacobian: DMatrix::zeros(6, nv),
            points: vec![Vector2::zeros(); n_legs],
            support: vec![false; n_legs],
            shares: vec![0.0; n_legs],
        }
    }

    /// Writes the feed-forward torques (N m, joint order, `effort.len()` = dof) of the planned load
    /// (the fields of `inputs`) at the configuration of `fk` (whose CoM Jacobian is
    /// `com_jacobian`, 3×nv), for a robot of mass `mass` supported by the feet of `targets` that
    /// support, with the CoM reference `com` of this tick and the MPC's cart-table model
    /// `cart_table` (its gravity and the guards of its $K$, so that the ZMP is the plan's).
    /// `base_nv` is the number of base velocity coordinates (the joints' columns follow them).
    /// With no supporting foot, or with anything non-finite, every torque is zero (the servos
    /// alone hold the posture).
    pub(crate) fn torques<P: Placements>(&mut self, inputs: LoadInputs<'_, P>, effort: &mut [f64]) {
        let LoadInputs {
            fk,
            com_jacobian,
            description,
            targets,
            com,
            cart_table,
            mass,
            base_nv,
        } = inputs;
        effort.fill(0.0);
        let r = description.wheel_radius;
        let mut ground = 0.0;
        let mut n = 0;
        for ((foot, p), c) in targets
            .feet
            .iter()
            .zip(self.points.iter_mut())
            .zip(self.support.iter_mut())
        {
            *p = foot.position.xy();
            *c = foot.support;
            if foot.support {
                ground += foot.position.z - r;
                n += 1;
            }
        }
        if n == 0 || !is_positive(mass) {
            return;
        }
        ground /= n as f64;
        // the plan's ZMP at the tick (paper Eq. 11)
        let k = cart_table.k(com.position.z - ground, com.acceleration.z).k;
        let zmp = zmp(com.position.xy(), com.acceleration.xy(), k);
        if !support_shares(&self.points, &self.support, zmp, &mut self.shares) {
            return;
        }
        let weight = mass * cart_table.gravity;
        for (j, e) in effort.iter_mut().enumerate() {
            *e = weight * com_jacobian[(2, base_nv + j)];
        }
        for (leg, &share) in description.legs.iter().zip(&self.shares) {
            if share <= 0.0 {
                continue;
            }
            fk.frame_jacobian(leg.hub, self.hub_jacobian.as_view_mut());
            for (j, e) in effort.iter_mut().enumerate() {
                *e -= share * weight * self.hub_jacobian[(2, base_nv + j)];
            }
        }
        for leg in &description.legs {
            if let Some(e) = effort.get_mut(leg.wheel_v - base_nv) {
                *e = 0.0;
            }
        }
        if effort.iter().any(|e| !e.is_finite()) {
            effort.fill(0.0);
        }
    }
}

/// The least-norm shares `w` (≥ 0, summing to 1) of the `points` that `support` (the others get
/// 0) whose weighted centre is `zmp` (or, for a ZMP the points cannot hold, its nearest such
/// centre: the pseudo-inverse's least squares, negative shares dropped). Returns false for no
/// supporting point or non-finite input.
fn support_shares(
    points: &[Vector2<f64>],
    support: &[bool],
    zmp: Vector2<f64>,
    w: &mut [f64],
) -> bool {
    w.fill(0.0);
    let supporting = || {
        points
            .iter()
            .zip(support)
            .filter(|(_, &s)| s)
            .map(|(p, _)| p)
    };
    let n = supporting().count();
    if n == 0 {
        return false;
    }
    let centre = supporting().sum::<Vector2<f64>>() / n as f64;
    // A = [1; x_i; y_i] (3×n) in coordinates about the centre; w = Aᵀ (A Aᵀ)⁺ b
    let mut aat = Matrix3::zeros();
    for p in supporting() {
        let a = Vector3::new(1.0, p.x - centre.x, p.y - centre.y);
        aat += a * a.transpose();
    }
    let b = Vector3::new(1.0, zmp.x - centre.x, zmp.y - centre.y);
    let Ok(pinv) = aat.pseudo_inverse(1e-9) else {
        return false;
    };
    let lambda = pinv * b;
    let mut sum = 0.0;
    for ((p, wi), _) in points
        .iter()
        .zip(w.iter_mut())
        .zip(support)
        .filter(|(_, &s)| s)
    {
        let a = Vector3::new(1.0, p.x - centre.x, p.y - centre.y);
        *wi = a.dot(&lambda).max(0.0);
        sum += *wi;
    }
    if !(sum.is_finite() && sum > 1e-12) {
        return false;
    }
    for wi in w.iter_mut() {
        *wi /= sum;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> [Vector2<f64>; 4] {
        [
            Vector2::new(0.25, 0.2),
            Vector2::new(0.25, -0.2),
            Vector2::new(-0.25, 0.2),
            Vector2::new(-0.25, -0.2),
        ]
    }

    #[test]
    fn a_centred_zmp_loads_four_wheels_alike() {
        let mut w = [0.0; 4];
        assert!(support_shares(
            &square(),
            &[true; 4],
            Vector2::zeros(),
            &mut w
        ));
        for wi in w {
            assert!((wi - 0.25).abs() < 1e-12, "{w:?}");
        }
    }

    #[test]
    fn the_shares_put_the_centre_of_pressure_at_the_zmp() {
        let p = square();
        let zmp = Vector2::new(0.1, -0.05);
        let mut w = [0.0; 4];
        assert!(support_shares(&p, &[true; 4], zmp, &mut w));
        let c: Vector2<f64> = p.iter().zip(&w).map(|(p, w)| p * *w).sum();
        assert!((c - zmp).norm() < 1e-12, "centre {c:?}");
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(w[0] > w[3], "more on the wheel nearer the ZMP: {w:?}");
    }

    #[test]
    fn two_wheels_share_by_the_zmp_projected_on_their_axle() {
        // the hind axle; the ZMP 3 cm ahead of it (off the line) and 5 cm to the left
        let p = [Vector2::new(-0.25, 0.2), Vector2::new(-0.25, -0.2)];
        let mut w = [0.0; 2];
        assert!(support_shares(
            &p,
            &[true; 2],
            Vector2::new(-0.22, 0.05),
            &mut w
        ));
        assert!(
            (w[0] - 0.625).abs() < 1e-9 && (w[1] - 0.375).abs() < 1e-9,
            "{w:?}"
        );
    }

    #[test]
    fn a_zmp_outside_the_support_loads_the_nearest_wheels_only() {
        let p = square();
        let mut w = [0.0; 4];
        assert!(support_shares(
            &p,
            &[true; 4],
            Vector2::new(0.6, 0.0),
            &mut w
        ));
        assert!(w.iter().all(|w| *w >= 0.0));
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(w[2] == 0.0 && w[3] == 0.0, "{w:?}");
    }

    #[test]
    fn non_finite_input_is_refused() {
        let mut w = [0.0; 4];
        assert!(!support_shares(
            &square(),
            &[true; 4],
            Vector2::new(f64::NAN, 0.0),
            &mut w
        ));
        assert!(!support_shares(
            &square(),
            &[false; 4],
            Vector2::zeros(),
            &mut w
        ));
    }

    #[test]
    fn wheels_in_the_air_carry_nothing() {
        // the front pair lifted: the hind axle carries it all, by the ZMP's place along it
        let mut w = [0.0; 4];
        let support = [false, false, true, true];
        assert!(support_shares(
            &square(),
            &support,
            Vector2::new(-0.25, 0.1),
            &mut w
        ));
        assert_eq!((w[0], w[1]), (0.0, 0.0));
        assert!(
            (w[2] - 0.75).abs() < 1e-9 && (w[3] - 0.25).abs() < 1e-9,
            "{w:?}"
        );
    }
}
