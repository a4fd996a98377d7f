//! Early touchdown: a landing wheel that meets the ground before the plan says stops descending
//! at full speed.
//!
//! The planner lands a swinging wheel at its planned time, descending at up to $\dot r^z_{max}$
//! (paper Eq. 7), and the IK follows it in its own configuration, which does not tilt with the
//! robot. When the robot is tilted toward the landing leg, or its legs sag under load, the wheel
//! meets the ground centimetres early, and the rest of the planned descent then presses the body
//! up at $\dot r^z_{max}$. In the bound (paper Sec. IV-D) the front pair lands with the body
//! pitched 3-4° nose-down over the hind axle, 4-5 cm above its planned touchdown height: pressed
//! up at 0.3 m/s the body swung on nose-up, the front wheels left the ground again and the robot
//! fell back over its hind axle. Once a descending swing wheel is measured within
//! [`TouchdownSettings::clearance`] of the terrain, its target height instead goes down from where
//! it was at no more than [`TouchdownSettings::speed`] until it meets the plan's, so the leg
//! presses the body level slowly.

use crate::wbik::FootTarget;

/// Settings of the early-touchdown hold.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct TouchdownSettings {
    /// Largest descent speed (m/s, default 0.05) of a swing wheel's target after the wheel was
    /// measured on the ground; 0 turns the hold off (the planned descent goes on).
    pub speed: f64,
    /// Height (m, default 0.005) of the measured contact point above the terrain below which a
    /// descending swing wheel counts as landed.
    pub clearance: f64,
}

impl Default for TouchdownSettings {
    fn default() -> Self {
        Self {
            speed: 0.05,
            clearance: 0.005,
        }
    }
}

/// The hold's state per leg (allocated once).
pub(crate) struct EarlyTouchdown {
    /// The held target height of each leg (m), `None` when not holding.
    hold: Vec<Option<f64>>,
    /// The target height each leg was given last tick (m), NaN before the first.
    last_z: Vec<f64>,
}

impl EarlyTouchdown {
    pub(crate) fn new(n_legs: usize) -> Self {
        Self {
            hold: vec![None; n_legs],
            last_z: vec![f64::NAN; n_legs],
        }
    }

    /// Forgets every hold (a restart).
    pub(crate) fn reset(&mut self) {
        self.hold.fill(None);
        self.last_z.fill(f64::NAN);
    }

    /// Whether the measured clearance of leg `leg` is needed this tick: it descends in swing or
    /// is held.
    pub(crate) fn needs_measurement(
        &self,
        settings: &TouchdownSettings,
        leg: usize,
        target: &FootTarget,
    ) -> bool {
        settings.speed > 0.0
            && (descending(target) || self.hold.get(leg).is_some_and(Option::is_some))
    }

    /// One leg on one tick: `clearance` is the measured height of its contact point above the
    /// terrain (`None` when not measured). Lowers `target`'s height and vertical velocity while
    /// holding; returns whether it holds.
    pub(crate) fn apply(
        &mut self,
        settings: &TouchdownSettings,
        leg: usize,
        target: &mut FootTarget,
        clearance: Option<f64>,
        dt: f64,
    ) -> bool {
        let (Some(hold), Some(last)) = (self.hold.get_mut(leg), self.last_z.get_mut(leg)) else {
            return false;
        };
        if settings.speed.is_nan() || settings.speed <= 0.0 {
            *hold = None;
            *last = target.position.z;
            return false;
        }
        let landed = clearance.is_some_and(|c| c < settings.clearance);
        if hold.is_none()
            && descending(target)
            && landed
            && last.is_finite()
            && *last > target.position.z
        {
            *hold = Some(*last);
        }
        let held = match *hold {
            Some(h) => {
                let z = (h - settings.speed * dt).max(target.position.z);
                if z <= target.position.z + 1e-9 || !z.is_finite() {
                    *hold = None;
                    false
                } else {
                    *hold = Some(z);
                    target.position.z = z;
                    target.velocity.z = -settings.speed;
                    true
                }
            }
            None => false,
        };
        *last = target.position.z;
        held
    }
}

/// A swing foot on its way down.
fn descending(target: &FootTarget) -> bool {
    !target.support && target.velocity.z < 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn swing(z: f64, vz: f64) -> FootTarget {
        FootTarget {
            position: Vector3::new(0.0, 0.0, z),
            velocity: Vector3::new(0.1, 0.0, vz),
            support: false,
            ..FootTarget::default()
        }
    }

    /// The planned descent: 0.3 m/s from 0.2 m down to the ground at 0.078 m, then support.
    fn planned(k: usize, dt: f64) -> FootTarget {
        let z = 0.2 - 0.3 * dt * k as f64;
        if z > 0.078 {
            swing(z, -0.3)
        } else {
            FootTarget {
                position: Vector3::new(0.0, 0.0, 0.078),
                support: true,
                ..FootTarget::default()
            }
        }
    }

    #[test]
    fn a_wheel_landing_early_descends_slowly_onto_the_plan() {
        let s = TouchdownSettings::default();
        let dt = 0.005;
        let mut td = EarlyTouchdown::new(1);
        let (mut first_held, mut released) = (None, None);
        let mut last = f64::INFINITY;
        for k in 0..400 {
            let mut t = planned(k, dt);
            let plan_z = t.position.z;
            // the wheel is on the ground once the plan is below 0.13 m (5 cm early)
            let clearance = if plan_z < 0.13 || first_held.is_some() {
                0.0
            } else {
                0.05
            };
            let held = td.apply(&s, 0, &mut t, Some(clearance), dt);
            if held && first_held.is_none() {
                first_held = Some(k);
                assert!(
                    (t.position.z - 0.13).abs() < 0.002,
                    "held where it landed: {}",
                    t.position.z
                );
            }
            if first_held.is_some() {
                assert!(t.position.z >= plan_z, "never below the plan");
                assert!(
                    last - t.position.z <= s.speed * dt + 1e-12,
                    "at most the hold speed"
                );
                assert!(t.position.z.is_finite() && t.velocity.z.is_finite());
                if !held && released.is_none() {
                    released = Some(k);
                }
            }
            last = t.position.z;
        }
        assert_eq!(last, 0.078, "ends on the plan");
        let (k0, k1) = (first_held.expect("held"), released.expect("released"));
        // from 0.13 m down to 0.078 m at 0.05 m/s: about 1.04 s
        let held_for = (k1 - k0) as f64 * dt;
        assert!((held_for - 1.04).abs() < 0.05, "held {held_for} s");
    }

    #[test]
    fn a_wheel_landing_on_time_is_not_held_and_off_means_off() {
        let dt = 0.005;
        for speed in [0.05, 0.0] {
            let s = TouchdownSettings {
                speed,
                ..Default::default()
            };
            let mut td = EarlyTouchdown::new(1);
            for k in 0..200 {
                let mut t = planned(k, dt);
                let plan = t;
                let clearance = (plan.position.z - 0.078).max(0.0);
                let early = if speed == 0.0 {
                    Some(0.0)
                } else {
                    Some(clearance)
                };
                let held = td.apply(&s, 0, &mut t, early, dt);
                if speed == 0.0 {
                    assert!(!held);
                    assert_eq!(t.position, plan.position);
                } else {
                    // held only in the last few millimetres, and then within them
                    assert!(
                        t.position.z - plan.position.z < 0.0055,
                        "{k}: {}",
                        t.position.z
                    );
                }
            }
        }
    }

    #[test]
    fn bad_input_does_not_hold_or_produce_nan() {
        let s = TouchdownSettings::default();
        let mut td = EarlyTouchdown::new(1);
        let mut t = swing(0.15, -0.3);
        assert!(!td.apply(&s, 0, &mut t, Some(f64::NAN), 0.005));
        assert!(
            !td.apply(&s, 3, &mut t, Some(0.0), 0.005),
            "a leg out of range is ignored"
        );
        let mut t = swing(0.14, -0.3);
        assert!(td.apply(&s, 0, &mut t, Some(0.0), 0.005));
        assert!(t.position.z.is_finite() && t.position.z <= 0.15);
        td.reset();
        let mut t = swing(0.13, -0.3);
        assert!(
            !td.apply(&s, 0, &mut t, Some(0.0), 0.005),
            "no hold right after a reset"
        );
    }

    #[test]
    fn settings_out_of_range_are_refused_by_name() {
        use crate::controller::{ControllerSettings, ControllerSettingsError};
        for (field, t) in [
            (
                "touchdown.speed",
                TouchdownSettings {
                    speed: -0.1,
                    ..Default::default()
                },
            ),
            (
                "touchdown.speed",
                TouchdownSettings {
                    speed: f64::INFINITY,
                    ..Default::default()
                },
            ),
            (
                "touchdown.clearance",
                TouchdownSettings {
                    clearance: f64::NAN,
                    ..Default::default()
                },
            ),
        ] {
            let settings = ControllerSettings {
                touchdown: t,
                ..Default::default()
            };
            match settings.validate() {
                Err(ControllerSettingsError::OutOfRange { name, .. }) => assert_eq!(name, field),
                other => panic!("{field}: {other:?}"),
            }
        }
        let off = ControllerSettings {
            touchdown: TouchdownSettings {
                speed: 0.0,
                ..Default::default()
            },
            ..Default::default()
        };
        assert!(off.validate().is_ok(), "0 turns the hold off");
    }
}
