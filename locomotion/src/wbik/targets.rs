//! What the whole-body IK tracks at one tick: the planner's foot references and the MPC's CoM
//! reference, with the pelvis orientation, and the lateral path following of the rolling wheels.

use super::WholeBodyIkSettings;
use crate::com_mpc::ComReference;
use crate::description::ResolvedDescription;
use crate::footstep::PlannerOutput;
use hylo_robot::Placements;
use nalgebra::{UnitQuaternion, Vector3};

/// Reference of one wheel (paper Sec. II-A output, turned into hub terms by the controller).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct FootTarget {
    /// Reference position of the wheel hub centre, world frame, m (contact point + r·n).
    pub position: Vector3<f64>,
    /// Reference velocity of the hub centre, world frame, m/s.
    pub velocity: Vector3<f64>,
    /// Whether the wheel supports ($c_i = 1$): the rolling constraint applies.
    pub support: bool,
    /// Steering angle: the world-frame yaw of the wheel's rolling direction (rad).
    pub heading: f64,
    /// Rate of the steering angle (rad/s).
    pub heading_rate: f64,
    /// Signed planned rolling speed along the heading (m/s); a swinging wheel is spun up to it
    /// before touch-down.
    pub rolling_speed: f64,
    /// Unit normal of the ground under the wheel (world frame).
    pub ground_normal: Vector3<f64>,
}

impl Default for FootTarget {
    fn default() -> Self {
        Self {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            support: true,
            heading: 0.0,
            heading_rate: 0.0,
            rolling_speed: 0.0,
            ground_normal: Vector3::z(),
        }
    }
}

impl FootTarget {
    /// Whether every number is finite and the normal is a unit vector.
    pub fn is_valid(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && self.velocity.iter().all(|v| v.is_finite())
            && self.heading.is_finite()
            && self.heading_rate.is_finite()
            && self.rolling_speed.is_finite()
            && (self.ground_normal.norm() - 1.0).abs() < 1e-6
    }
}

/// Everything the IK tracks at one tick (paper Table I).
#[derive(Clone, Debug, PartialEq)]
pub struct IkTargets {
    /// CoM reference position, world frame, m (from the CoM MPC).
    pub com_position: Vector3<f64>,
    /// CoM reference velocity, world frame, m/s.
    pub com_velocity: Vector3<f64>,
    /// Pelvis reference orientation, `world_from_pelvis`.
    pub pelvis_orientation: UnitQuaternion<f64>,
    /// Pelvis reference angular velocity, world frame, rad/s.
    pub pelvis_angular_velocity: Vector3<f64>,
    /// One target per leg, in the description's leg order.
    pub feet: Vec<FootTarget>,
}

impl IkTargets {
    /// Targets for `n_legs` legs, all at rest at the origin.
    ///
    /// # Allocation
    /// Allocates the foot array, once.
    pub fn new(n_legs: usize) -> Self {
        Self {
            com_position: Vector3::zeros(),
            com_velocity: Vector3::zeros(),
            pelvis_orientation: UnitQuaternion::identity(),
            pelvis_angular_velocity: Vector3::zeros(),
            feet: vec![FootTarget::default(); n_legs],
        }
    }

    /// Whether every number is finite.
    pub fn is_valid(&self) -> bool {
        self.com_position.iter().all(|v| v.is_finite())
            && self.com_velocity.iter().all(|v| v.is_finite())
            && self.pelvis_orientation.coords.iter().all(|v| v.is_finite())
            && self.pelvis_angular_velocity.iter().all(|v| v.is_finite())
            && self.feet.iter().all(FootTarget::is_valid)
    }

    /// The targets of the planner's output `out` and the MPC's reference `com_ref` (paper
    /// Table I): the CoM, the pelvis upright at the virtual centre's heading, each wheel's hub
    /// a wheel radius above its contact point, with its steering, and the lateral path following
    /// of each rolling supporting wheel ([`lateral_correction`], hubs measured in `fk`).
    ///
    /// # Allocation
    /// None.
    pub fn update<P: Placements + ?Sized>(
        &mut self,
        out: &PlannerOutput,
        com_ref: &ComReference,
        description: &ResolvedDescription,
        ik: &WholeBodyIkSettings,
        fk: &P,
    ) {
        let r = description.wheel_radius;
        self.com_position = com_ref.state.position;
        self.com_velocity = com_ref.state.velocity;
        self.pelvis_orientation =
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), out.centre.yaw);
        self.pelvis_angular_velocity = Vector3::new(0.0, 0.0, out.centre.yaw_rate);
        for ((t, f), leg) in self.feet.iter_mut().zip(&out.feet).zip(&description.legs) {
            let n = Vector3::z();
            t.position = f.position + r * n;
            t.velocity = f.velocity;
            t.support = f.in_contact;
            t.heading = f.steering_yaw;
            t.heading_rate = f.steering_rate;
            if f.in_contact
                && ik.lateral_gain > 0.0
                && f.rolling_speed.abs() >= ik.lateral_min_speed
            {
                let hub = fk.frame_pose(leg.hub).translation.vector;
                let e = t.position - hub;
                let (sh, ch) = f.steering_yaw.sin_cos();
                let lateral = -e.x * sh + e.y * ch;
                t.heading += lateral_correction(ik, lateral, f.rolling_speed);
            }
            t.rolling_speed = f.rolling_speed;
            t.ground_normal = n;
        }
    }
}

/// Lateral path following: the steering correction (rad) that turns a rolling supporting wheel
/// back onto its path, `lateral` (m) to its left, at `rolling_speed` (m/s, signed): the angle
/// whose sine is `lateral_gain · lateral / rolling_speed` (clamped to ±1), at most
/// `max_lateral_correction`, faded in from `lateral_min_speed` to twice it so that the target does
/// not jump. Used only at or above `lateral_min_speed`.
pub fn lateral_correction(ik: &WholeBodyIkSettings, lateral: f64, rolling_speed: f64) -> f64 {
    let s = (ik.lateral_gain * lateral / rolling_speed).clamp(-1.0, 1.0);
    let max = ik.max_lateral_correction;
    let fade = (rolling_speed.abs() / ik.lateral_min_speed - 1.0).clamp(0.0, 1.0);
    fade * s.asin().clamp(-max, max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lateral_correction_steers_toward_the_path_faded_and_bounded() {
        let ik = WholeBodyIkSettings::default();
        let v_min = ik.lateral_min_speed;
        // At the minimum speed: faded out.
        assert_eq!(lateral_correction(&ik, 0.05, v_min), 0.0);
        // At twice it and beyond: whole; toward the path (left error, left turn) forward...
        let c = lateral_correction(&ik, 0.01, 2.0 * v_min);
        assert!(c > 0.0);
        assert!(
            (c - (ik.lateral_gain * 0.01 / (2.0 * v_min))
                .clamp(-1.0, 1.0)
                .asin()
                .min(ik.max_lateral_correction))
            .abs()
                < 1e-12
        );
        // ...and the other way when rolling backward.
        assert!(lateral_correction(&ik, 0.01, -2.0 * v_min) < 0.0);
        // Never more than the bound.
        assert!(lateral_correction(&ik, 10.0, 2.0 * v_min) <= ik.max_lateral_correction + 1e-15);
        // Half faded half-way.
        let half = lateral_correction(&ik, 10.0, 1.5 * v_min);
        assert!((half - 0.5 * ik.max_lateral_correction).abs() < 1e-12);
    }
}
