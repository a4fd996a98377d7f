//! Balance on a line support: capture-point feedback through the supporting wheels.
//!
//! With two wheels on the ground (the bound of paper Fig. 3 c and Sec. IV-D: the front pair, then
//! the hind pair in the air) the support polygon is a segment and the robot is an inverted
//! pendulum about it. The MPC's plan keeps the ZMP on the segment (Eq. 13 with its hard
//! constraints), but a position-controlled robot following that plan open loop tips over within
//! a second: an error of the CoM across the segment grows as e^{ωt}, ω = √(g/h) ≈ 3.6 rad/s for
//! Pholus. A wheeled robot catches itself as a two-wheeled balancer does, by rolling the segment
//! under its divergent component of motion (the capture point, ξ = c + ċ/ω).
//!
//! The linear inverted pendulum on a moving contact p obeys ξ̇ = ω (ξ − p). With the errors
//! measured against the plan (ξ_e of the capture point, p_e of the segment, both along the
//! segment's unit horizontal normal n) and the segment's extra rolling speed ṗ_e as the input,
//! the feedback ṗ_e = (ω + k₁ + k₂)(ξ_e − p_e) + (k₁ k₂ / ω) ξ_e puts both poles of the error
//! dynamics at −k₁ and −k₂ ([`BalanceSettings::gain`], [`BalanceSettings::position_gain`]): the
//! capture point returns over the wheels at k₁ and onto the planned path at k₂.
//!
//! The IK linearises at its own configuration, which does not tip with the robot: a tilt rate Ω
//! of the measured base about a wheel's spin axis s turns that wheel over the ground by Ω·s on
//! top of the commanded joint rate, so the correction also subtracts it. The result is added to
//! the two wheels' rate commands (and their integrated angles) only: joints, the IK and the plan
//! are not touched. While it acts, the controller's base feedback holds the IK's base position
//! (registering it to the robot would roll the wheels back onto the plan, the opposite of what
//! balances it: with it, the robot fell as before); the feedback resumes once more wheels are down.
//!
//! Which wheels carry the robot is measured, not planned: it balances whenever exactly two
//! wheels are down, every other wheel's measured contact point
//! [`BalanceSettings::lift_clearance`] above the terrain (a planned lift-off counts once the
//! wheels are up indeed, a planned touchdown once they are down).

use hylo_dynamics::Terrain;
use hylo_robot::Placements;
use nalgebra::{DMatrix, Vector2, Vector3};

use super::MeasuredState;
use crate::com_mpc::ComState;
use crate::description::ResolvedDescription;
use crate::wbik::IkTargets;

/// Gravity (m/s²) of the pendulum's ω = √(g/h).
const GRAVITY: f64 = hylo_dynamics::STANDARD_GRAVITY;

/// Tilt rate (rad/s) of the measured base against the IK's above which the wheels' heights are
/// looked at although the plan has every wheel down (a robot tipping off two of its wheels).
const TIPPING_RATE: f64 = 0.1;

/// Smallest |cos| between a wheel's rolling direction and the segment's normal for that wheel to
/// take part: a wheel rolling along the segment cannot move it across.
const MIN_ROLLING_ALIGNMENT: f64 = 0.3;

/// Settings of the line-support balance.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct BalanceSettings {
    /// Convergence rate k of the capture point's error across the segment (1/s, default 4; 0
    /// turns the balance off).
    pub gain: f64,
    /// Convergence rate of the capture point's error itself (1/s, default 1): pulls the robot back
    /// onto the planned path, not only upright over its wheels.
    pub position_gain: f64,
    /// Height (m, default 0.02) the other wheels' measured contact points must have above the
    /// terrain before the two wheels are taken to carry the robot alone.
    pub lift_clearance: f64,
    /// Largest extra rolling speed of the segment (m/s, default 0.5).
    pub max_speed: f64,
}

impl Default for BalanceSettings {
    fn default() -> Self {
        Self {
            gain: 4.0,
            position_gain: 1.0,
            lift_clearance: 0.02,
            max_speed: 0.5,
        }
    }
}

/// What the balance did on one tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BalanceReport {
    /// Whether the support was a segment (two wheels) and the balance acted.
    pub active: bool,
    /// The capture point's error across the segment, relative to the wheels, a (m).
    pub capture_point_error: f64,
    /// The extra rolling speed of the segment across itself (m/s), after the limit.
    pub speed: f64,
}

/// One supporting wheel as the balance sees it.
pub(crate) struct SupportWheel {
    /// Planned hub position (world, m).
    pub planned_hub: Vector3<f64>,
    /// Measured hub position (world, m).
    pub measured_hub: Vector3<f64>,
    /// Measured spin axis (world, unit).
    pub spin: Vector3<f64>,
}

/// The pendulum's state, planned and measured.
pub(crate) struct PendulumState {
    pub planned_com: Vector3<f64>,
    pub planned_com_velocity: Vector3<f64>,
    pub measured_com: Vector3<f64>,
    pub measured_com_velocity: Vector3<f64>,
    /// Measured minus the IK's base angular velocity (world, rad/s).
    pub tilt_rate: Vector3<f64>,
}

/// What the balance asks of one tick.
pub(crate) struct LineSupportAction {
    /// Extra joint rates (rad/s) of the two wheels: rolling at `velocity` across the segment, and
    /// cancelling the tilt rate about their axes.
    pub wheel_rates: [f64; 2],
    pub report: BalanceReport,
}

/// The balance of two supporting wheels; `None` when the pair cannot balance (coincident wheels,
/// CoM not above them, neither wheel rolling across the segment). Never NaN for finite input.
///
/// The feedback places both poles of the capture point's error dynamics (ξ̇_e = ω (ξ_e − p_e),
/// input ṗ_e) at −k₁ and −k₂: ṗ_e = (ω + k₁ + k₂)(ξ_e − p_e) + (k₁ k₂ / ω) ξ_e.
pub(crate) fn line_support(
    settings: &BalanceSettings,
    wheel_radius: f64,
    wheels: &[SupportWheel; 2],
    s: &PendulumState,
) -> Option<LineSupportAction> {
    if settings.gain <= 0.0 {
        return None;
    }
    let along = (wheels[1].planned_hub - wheels[0].planned_hub).xy();
    let len = along.norm();
    if len.is_nan() || len <= 1e-3 {
        return None;
    }
    let n = Vector2::new(-along.y, along.x) / len;
    let planned_p = 0.5 * (wheels[0].planned_hub + wheels[1].planned_hub);
    let measured_p = 0.5 * (wheels[0].measured_hub + wheels[1].measured_hub);
    let h = s.planned_com.z - (planned_p.z - wheel_radius);
    if h.is_nan() || h <= 0.05 {
        return None;
    }
    let omega = (GRAVITY / h).sqrt();
    let xi_planned = s.planned_com.xy() + s.planned_com_velocity.xy() / omega;
    let xi_measured = s.measured_com.xy() + s.measured_com_velocity.xy() / omega;
    let a = n.dot(&((xi_measured - measured_p.xy()) - (xi_planned - planned_p.xy())));
    let xi_error = n.dot(&(xi_measured - xi_planned));
    if !(a.is_finite() && xi_error.is_finite()) {
        return None;
    }
    let (k1, k2) = (settings.gain, settings.position_gain);
    let speed = ((omega + k1 + k2) * a + k1 * k2 / omega * xi_error)
        .clamp(-settings.max_speed, settings.max_speed);
    let mut wheel_rates = [0.0; 2];
    let mut any = false;
    for (w, o) in wheels.iter().zip(wheel_rates.iter_mut()) {
        let Some(f) = crate::wbik::wheel_forward(&w.spin, &Vector3::z()) else {
            continue;
        };
        let cos = f.xy().dot(&n);
        if cos.abs() < MIN_ROLLING_ALIGNMENT {
            continue;
        }
        let rate = speed / (wheel_radius * cos) - s.tilt_rate.dot(&w.spin);
        if rate.is_finite() {
            *o = rate;
            any = true;
        }
    }
    any.then_some(LineSupportAction {
        wheel_rates,
        report: BalanceReport {
            active: true,
            capture_point_error: a,
            speed,
        },
    })
}

/// What the balance reads of a tick in both [`LineBalance::looks`] and [`LineBalance::tick`]: the
/// robot's description, the settings, the measured state and the IK's velocity (of the last
/// tick, length nv).
#[derive(Clone, Copy)]
pub(crate) struct BalanceInputs<'a> {
    pub description: &'a ResolvedDescription,
    pub settings: &'a BalanceSettings,
    pub measured: &'a MeasuredState<'a>,
    pub v_ik: &'a [f64],
}

/// The balance's state between ticks and its buffers (allocated once).
pub(crate) struct LineBalance {
    com_jacobian: DMatrix<f64>,
    /// This tick's extra wheel rates (rad/s, leg order).
    wheel_rates: Vec<f64>,
}

impl LineBalance {
    pub(crate) fn new(n_legs: usize, nv: usize) -> Self {
        Self {
            com_jacobian: DMatrix::zeros(3, nv),
            wheel_rates: vec![0.0; n_legs],
        }
    }

    /// Back onto the plan at once (a restart).
    pub(crate) fn reset(&mut self) {
        self.wheel_rates.fill(0.0);
    }

    /// This tick's extra wheel rates (rad/s, leg order): zero unless balancing.
    pub(crate) fn wheel_rates(&self) -> &[f64] {
        &self.wheel_rates
    }

    /// Whether this tick must look at the measured wheels: the plan has a wheel up, the robot
    /// balanced on the last tick, or it tips (measured minus the IK's tilt rate above
    /// [`TIPPING_RATE`]). Otherwise all wheels are down, as planned, and nothing needs measuring.
    pub(crate) fn looks(&self, inputs: &BalanceInputs<'_>, feet_in_contact: usize) -> bool {
        let BalanceInputs {
            description,
            settings,
            measured: m,
            v_ik,
        } = *inputs;
        let was_balancing = self.wheel_rates.iter().any(|&w| w != 0.0);
        let all_planned = feet_in_contact == description.legs.len();
        settings.gain > 0.0
            && (!all_planned || was_balancing || tilt_rate(m, v_ik).norm() >= TIPPING_RATE)
    }

    /// One tick, with `fk` the kinematics at the measured configuration when
    /// [`Self::looks`] (`None` otherwise): when exactly two wheels carry the robot — every other
    /// wheel measured at least [`BalanceSettings::lift_clearance`] above the terrain, whatever the
    /// plan says (a planned lift-off counts once the wheel is up indeed, a planned touchdown once
    /// it is down, and a robot tipping off two of its wheels is caught) — their extra rates from
    /// [`line_support`]. Returns what it did, `None` when not balancing (the rates are then zero).
    pub(crate) fn tick<P: Placements>(
        &mut self,
        inputs: &BalanceInputs<'_>,
        fk: Option<&P>,
        com_ref: &ComState,
        terrain: &Terrain,
        targets: &IkTargets,
    ) -> Option<BalanceReport> {
        let BalanceInputs {
            description,
            settings,
            measured: m,
            v_ik,
        } = *inputs;
        self.wheel_rates.fill(0.0);
        let fk = fk?;
        let tilt_rate = tilt_rate(m, v_ik);
        let r = description.wheel_radius;
        let mut pair = [usize::MAX; 2];
        let mut count = 0;
        for (i, leg) in description.legs.iter().enumerate() {
            let hub = fk.frame_pose(leg.hub).translation.vector;
            let up = hub.z - r - terrain.height_at(hub.x, hub.y) >= settings.lift_clearance;
            if !up {
                if count < 2 {
                    pair[count] = i;
                }
                count += 1;
            }
        }
        if count != 2 {
            return None;
        }
        fk.com_jacobian(self.com_jacobian.as_view_mut());
        let mut com_velocity = Vector3::zeros();
        for (c, vc) in m.v.iter().enumerate() {
            for k in 0..3 {
                com_velocity[k] += self.com_jacobian[(k, c)] * vc;
            }
        }
        let wheel = |i: usize| {
            let leg = &description.legs[i];
            SupportWheel {
                planned_hub: targets.feet[i].position,
                measured_hub: fk.frame_pose(leg.hub).translation.vector,
                spin: fk.joint_axis(leg.wheel).into_inner(),
            }
        };
        let wheels = [wheel(pair[0]), wheel(pair[1])];
        let state = PendulumState {
            planned_com: com_ref.position,
            planned_com_velocity: com_ref.velocity,
            measured_com: fk.com(),
            measured_com_velocity: com_velocity,
            tilt_rate,
        };
        line_support(settings, r, &wheels, &state).map(|a| {
            for (&i, rate) in pair.iter().zip(a.wheel_rates) {
                self.wheel_rates[i] = rate;
            }
            a.report
        })
    }
}

/// Measured minus the IK's base angular velocity (world, rad/s).
fn tilt_rate(m: &MeasuredState<'_>, v_ik: &[f64]) -> Vector3<f64> {
    Vector3::new(m.v[3], m.v[4], m.v[5]) - Vector3::new(v_ik[3], v_ik[4], v_ik[5])
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: f64 = 0.078;
    const H: f64 = 0.7;

    /// Two wheels side by side at forward position `x` (spin axis +y: they roll along +x).
    fn pair(planned_x: f64, measured_x: f64) -> [SupportWheel; 2] {
        let w = |y: f64| SupportWheel {
            planned_hub: Vector3::new(planned_x, y, R),
            measured_hub: Vector3::new(measured_x, y, R),
            spin: Vector3::y(),
        };
        // the segment runs from +y to −y: its normal (−along.y, along.x) points along +x
        [w(0.2), w(-0.2)]
    }

    fn state(planned: (f64, f64), measured: (f64, f64)) -> PendulumState {
        PendulumState {
            planned_com: Vector3::new(planned.0, 0.0, H),
            planned_com_velocity: Vector3::new(planned.1, 0.0, 0.0),
            measured_com: Vector3::new(measured.0, 0.0, H),
            measured_com_velocity: Vector3::new(measured.1, 0.0, 0.0),
            tilt_rate: Vector3::zeros(),
        }
    }

    /// The linear inverted pendulum c̈ = ω² (c − p) on two wheels rolling at the planned speed
    /// plus the balance's, from a CoM `offset` ahead of the plan; returns the largest and the
    /// final CoM error over `seconds`.
    fn simulate(settings: &BalanceSettings, offset: f64, seconds: f64) -> (f64, f64) {
        let g = GRAVITY;
        let omega2 = g / H;
        let v0 = 0.1;
        let (dt, sub) = (0.005, 10);
        let (mut c, mut cd, mut p) = (offset, v0, 0.0);
        let mut worst: f64 = 0.0;
        let ticks = (seconds / dt) as usize;
        for k in 0..ticks {
            let t = k as f64 * dt;
            let planned = v0 * t;
            let speed = match line_support(
                settings,
                R,
                &pair(planned, p),
                &state((planned, v0), (c, cd)),
            ) {
                Some(a) => {
                    assert!(a.report.active);
                    // the rates are the rolling speed over the radius (no tilt here)
                    assert!((a.wheel_rates[0] * R - a.report.speed).abs() < 1e-12);
                    a.report.speed
                }
                None => 0.0,
            };
            for _ in 0..sub {
                let h = dt / sub as f64;
                cd += omega2 * (c - p) * h;
                c += cd * h;
                p += (v0 + speed) * h;
            }
            worst = worst.max((c - v0 * (t + dt)).abs());
            if worst > 10.0 {
                break;
            }
        }
        (worst, (c - v0 * seconds).abs())
    }

    #[test]
    fn the_pendulum_on_two_wheels_returns_onto_its_plan() {
        let s = BalanceSettings::default();
        let (worst, last) = simulate(&s, 0.02, 6.0);
        assert!(last < 1e-3, "CoM error after 6 s: {last} m");
        assert!(worst < 0.05, "largest CoM error: {worst} m");
        // the same start without the balance falls: the error grows as e^{ωt}
        let off = BalanceSettings { gain: 0.0, ..s };
        let (worst, _) = simulate(&off, 0.02, 4.0);
        assert!(
            worst > 1.0,
            "without the balance the CoM error stays at {worst} m"
        );
    }

    #[test]
    fn without_the_position_gain_the_robot_stays_up_but_off_its_path() {
        let s = BalanceSettings {
            position_gain: 0.0,
            ..BalanceSettings::default()
        };
        let (worst, last) = simulate(&s, 0.02, 4.0);
        assert!(worst < 0.2, "largest CoM error: {worst} m");
        assert!(
            last > 5e-3,
            "the CoM came back to within {last} m with no position gain"
        );
    }

    #[test]
    fn a_capture_point_ahead_rolls_the_wheels_forward_within_the_limit() {
        let s = BalanceSettings::default();
        let a = line_support(&s, R, &pair(0.0, 0.0), &state((0.0, 0.0), (0.01, 0.0))).unwrap();
        assert!(a.report.capture_point_error > 0.0 && a.report.speed > 0.0);
        assert!(a.wheel_rates.iter().all(|&w| w > 0.0));
        let far = line_support(&s, R, &pair(0.0, 0.0), &state((0.0, 0.0), (0.5, 1.0))).unwrap();
        assert_eq!(far.report.speed, s.max_speed);
        // on the plan: nothing to do
        let none = line_support(&s, R, &pair(0.3, 0.3), &state((0.3, 0.1), (0.3, 0.1))).unwrap();
        assert!(none.report.speed.abs() < 1e-12 && none.wheel_rates == [0.0; 2]);
    }

    #[test]
    fn the_tilt_rate_about_the_wheel_axis_is_cancelled() {
        let s = BalanceSettings::default();
        let mut st = state((0.0, 0.0), (0.0, 0.0));
        st.tilt_rate = Vector3::new(0.0, 0.3, 0.0);
        let a = line_support(&s, R, &pair(0.0, 0.0), &st).unwrap();
        assert!(a.report.speed.abs() < 1e-12);
        assert!(a.wheel_rates.iter().all(|&w| (w + 0.3).abs() < 1e-12));
    }

    #[test]
    fn pairs_that_cannot_balance_are_left_alone() {
        let s = BalanceSettings::default();
        let st = state((0.0, 0.0), (0.01, 0.0));
        // coincident wheels
        let mut w = pair(0.0, 0.0);
        w[1].planned_hub = w[0].planned_hub;
        assert!(line_support(&s, R, &w, &st).is_none());
        // wheels rolling along their segment (a left or right pair) cannot move it across
        let mut w = pair(0.0, 0.0);
        w[0].planned_hub = Vector3::new(0.25, 0.2, R);
        w[1].planned_hub = Vector3::new(-0.25, 0.2, R);
        assert!(line_support(&s, R, &w, &st).is_none());
        // a NaN in the measured state
        let bad = state((0.0, 0.0), (f64::NAN, 0.0));
        assert!(line_support(&s, R, &pair(0.0, 0.0), &bad).is_none());
        // turned off
        let off = BalanceSettings { gain: 0.0, ..s };
        assert!(line_support(&off, R, &pair(0.0, 0.0), &st).is_none());
    }

    #[test]
    fn settings_out_of_range_are_refused_by_name() {
        use crate::controller::{ControllerSettings, ControllerSettingsError};
        for (field, b) in [
            (
                "balance.gain",
                BalanceSettings {
                    gain: -1.0,
                    ..Default::default()
                },
            ),
            (
                "balance.position_gain",
                BalanceSettings {
                    position_gain: f64::NAN,
                    ..Default::default()
                },
            ),
            (
                "balance.lift_clearance",
                BalanceSettings {
                    lift_clearance: -0.1,
                    ..Default::default()
                },
            ),
            (
                "balance.max_speed",
                BalanceSettings {
                    max_speed: 0.0,
                    ..Default::default()
                },
            ),
        ] {
            let settings = ControllerSettings {
                balance: b,
                ..Default::default()
            };
            match settings.validate() {
                Err(ControllerSettingsError::OutOfRange { name, .. }) => assert_eq!(name, field),
                other => panic!("{field}: {other:?}"),
            }
        }
    }
}
