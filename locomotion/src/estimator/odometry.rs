//! Leg-and-wheel kinematic odometry: what one supporting wheel says about the base.
//!
//! The wheel rolls without slipping, so the material point of the wheel at the contact has zero
//! velocity. With the hub at $p_h = p_b + R\,{}^B p_h(q)$, the ground normal $n$ (world $+z$),
//! the contact point $c = p_h - r\,n$ and the wheel's angular velocity
//! $\omega_w = \omega_{hub} + \dot\theta\,s$ ($s$ the spin axis, $\dot\theta$ the wheel rate):
//! $$ 0 = \dot c_{material} = v_b + R\,u, \qquad
//!    u = {}^B\dot p_h + ({}^B\omega_{hub} + \dot\theta\,{}^Bs) \times (-r\,{}^Bn), $$
//! where ${}^B\dot p_h$ and ${}^B\omega_{hub}$ are the hub's velocity and angular velocity in the base
//! frame for a base at rest in translation ($J_{hub}$ at an identity base applied to
//! $(0, {}^B\omega_b, \dot q)$). Hence the base velocity $v_b = -R\,u$. The contact height gives the
//! base height: $c_z = p_{b,z} + (R\,{}^Bp_h)_z - r = h$ (terrain height under the wheel).

use nalgebra::{Rotation3, Vector3};

/// What one supporting wheel measures.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(crate) struct LegMeasurement {
    /// Base velocity, world frame, m/s.
    pub base_velocity: Vector3<f64>,
    /// Base height, m.
    pub base_height: f64,
}

/// Kinematics of one leg at the current joint state, in the base frame.
pub(crate) struct LegKinematics {
    /// Hub position ${}^Bp_h$, m.
    pub hub_position: Vector3<f64>,
    /// Hub velocity ${}^B\dot p_h$ for a base at rest in translation, m/s.
    pub hub_velocity: Vector3<f64>,
    /// Hub angular velocity ${}^B\omega_{hub}$ (base rotation included), rad/s.
    pub hub_angular_velocity: Vector3<f64>,
    /// Unit spin axis ${}^Bs$.
    pub spin_axis: Vector3<f64>,
    /// Wheel rate $\dot\theta$, rad/s.
    pub spin_rate: f64,
}

/// The base velocity and height that a non-slipping wheel of radius `radius` on ground of height
/// `ground_height` implies, with the base orientation `world_from_base`.
pub(crate) fn leg_measurement(
    leg: &LegKinematics,
    radius: f64,
    world_from_base: &Rotation3<f64>,
    ground_height: f64,
) -> LegMeasurement {
    // Ground normal in the base frame: n_B = R^T z.
    let n_b = world_from_base.inverse_transform_vector(&Vector3::z());
    // omega_w = omega_hub + theta_dot s
    let omega_wheel = leg.hub_angular_velocity + leg.spin_axis * leg.spin_rate;
    // u = p_dot_h + omega_w x (-r n)
    let u = leg.hub_velocity + omega_wheel.cross(&(-radius * n_b));
    // v_b = -R u
    let base_velocity = -(world_from_base * u);
    // p_z = h + r - (R p_h)_z
    let base_height = ground_height + radius - (world_from_base * leg.hub_position).z;
    LegMeasurement {
        base_velocity,
        base_height,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wheel_rolling_under_a_still_leg_moves_the_base_forward_at_omega_r() {
        // Hub 0.85 m below the base, spin axis +y: positive spin rolls forward (+x).
        let leg = LegKinematics {
            hub_position: Vector3::new(0.25, 0.22, -0.85),
            hub_velocity: Vector3::zeros(),
            hub_angular_velocity: Vector3::zeros(),
            spin_axis: Vector3::y(),
            spin_rate: 5.0,
        };
        let m = leg_measurement(&leg, 0.078, &Rotation3::identity(), 0.0);
        assert!(
            (m.base_velocity - Vector3::new(0.39, 0.0, 0.0)).norm() < 1e-12,
            "{}",
            m.base_velocity
        );
        assert!((m.base_height - 0.928).abs() < 1e-12);
        // On a 15 cm brick the base is 15 cm higher.
        let m = leg_measurement(&leg, 0.078, &Rotation3::identity(), 0.15);
        assert!((m.base_height - 1.078).abs() < 1e-12);
    }

    #[test]
    fn a_leg_swinging_the_hub_back_with_the_wheel_locked_pushes_the_base_forward() {
        // Hub moving backwards at 0.2 m/s relative to the base; wheel locked, hub not rotating:
        // the base moves forward at 0.2 m/s.
        let leg = LegKinematics {
            hub_position: Vector3::new(0.25, 0.22, -0.85),
            hub_velocity: Vector3::new(-0.2, 0.0, 0.0),
            hub_angular_velocity: Vector3::zeros(),
            spin_axis: Vector3::y(),
            spin_rate: 0.0,
        };
        let m = leg_measurement(&leg, 0.078, &Rotation3::identity(), 0.0);
        assert!((m.base_velocity - Vector3::new(0.2, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn the_hub_pitch_rate_rolls_the_wheel_like_its_spin() {
        // A hub pitching at rate w about +y with the wheel joint still rolls the wheel like a spin
        // of rate w: same base velocity as spin_rate = w.
        let pitching = LegKinematics {
            hub_position: Vector3::new(0.0, 0.0, -0.8),
            hub_velocity: Vector3::zeros(),
            hub_angular_velocity: Vector3::new(0.0, 2.0, 0.0),
            spin_axis: Vector3::y(),
            spin_rate: 0.0,
        };
        let spinning = LegKinematics {
            hub_angular_velocity: Vector3::zeros(),
            spin_rate: 2.0,
            ..pitching
        };
        let a = leg_measurement(&pitching, 0.1, &Rotation3::identity(), 0.0);
        let b = leg_measurement(&spinning, 0.1, &Rotation3::identity(), 0.0);
        assert!((a.base_velocity - b.base_velocity).norm() < 1e-12);
        assert!((a.base_velocity.x - 0.2).abs() < 1e-12);
    }

    #[test]
    fn a_yawed_base_rotates_the_measurement_into_the_world() {
        let leg = LegKinematics {
            hub_position: Vector3::new(0.25, 0.22, -0.85),
            hub_velocity: Vector3::zeros(),
            hub_angular_velocity: Vector3::zeros(),
            spin_axis: Vector3::y(),
            spin_rate: 5.0,
        };
        let yaw = Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        let m = leg_measurement(&leg, 0.078, &yaw, 0.0);
        assert!((m.base_velocity - Vector3::new(0.0, 0.39, 0.0)).norm() < 1e-12);
    }
}
