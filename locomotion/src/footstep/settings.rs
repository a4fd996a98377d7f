//! Settings of the hybrid foot placement planner: plain data with documented defaults.

use crate::checks::{first_not_non_negative, first_not_positive};

/// Bad settings.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum SettingsError {
    /// A setting out of its domain.
    #[error("planner setting `{name}` = {value} is out of range ({expected})")]
    OutOfRange {
        /// The field.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is expected.
        expected: &'static str,
    },
}

/// Tunable behaviour of [`HybridPlanner`](super::HybridPlanner). All fields in SI units; each is
/// read at every tick unless marked *setup-only*.
#[derive(Copy, Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct PlannerSettings {
    /// $T_{sw}$ of the periodic gaits (walk, moonwalk; paper Eqs. 5, 6, 9) (s). Default 0.6.
    pub swing_time: f64,
    /// $T_{st}$ of the periodic gaits (s). Default 3.0: with 4 legs each swing is followed by
    /// 0.3 s on all four feet, so the CoM moves from one support triangle to the next through a
    /// quadrilateral rather than across the diagonal segment the two triangles share (with no
    /// four-foot phase, 0.8/2.4, the MPC swings the CoM ±12 cm sideways, beyond what Pholus's legs,
    /// which have no hip roll, can follow: 1 cm CoM RMS open loop, against 3 mm with 0.6/3.0).
    pub stance_time: f64,
    /// Height of a walking or moonwalk step above the higher of lift-off and landing surface (m).
    /// Default 0.06. Lowered automatically so the vertical speed stays within the model's limit.
    pub step_height: f64,
    /// Fraction of $T_{sw}$ over which a walking or moonwalk swing covers its horizontal distance;
    /// the rest of the swing only descends (1: horizontal and vertical motion end together). A
    /// position-servoed leg lags its reference in a fast swing; finishing the horizontal motion
    /// early lets the foot arrive above its foothold before it touches down instead of landing
    /// short and being dragged there (in MuJoCo, Pholus's feet landed 2-3 cm short with 1).
    /// Default 0.85; in (0, 1].
    pub swing_xy_fraction: f64,
    /// Fraction of the stance at which a walking foot is at its nominal place $\mathbf L_i$ (0: at
    /// touch-down, the literal paper Eq. 6; 0.5: mid-stance, the neutral point, centring the
    /// support polygon on the virtual centre over the stance). Default 0.5.
    pub foothold_phase: f64,
    /// Longest walking stride (m); the walking speed is limited to `max_stride / (T_sw + T_st)`.
    /// Also the longest moonwalk stride. Default 0.3.
    pub max_stride: f64,
    /// Delay between entering a periodic gait and the first lift-off, for the CoM to shift (s).
    /// Default 0.6.
    pub gait_start_delay: f64,
    /// Swing clearance: height of the wheel's lowest point above an obstacle it crosses (m).
    /// Default 0.05.
    pub clearance: f64,
    /// Horizontal safety margin between a wheel's footprint and an obstacle (m), also the margin
    /// kept from an edge when standing on an obstacle. Default 0.02.
    pub horizontal_margin: f64,
    /// An obstacle whose level top is at least this long along a foot's path is stepped onto and
    /// rolled on (paper Fig. 4); shorter ones are stepped over (m). Default 0.3 (about Pholus's
    /// wheelbase less a wheel footprint: longer obstacles would keep both legs of a side in the air
    /// at once).
    pub step_on_min_length: f64,
    /// Fewest supporting legs while crossing when swings overlap only because of speed (paper
    /// Fig. 3 a/b); below this the planner slows down so the swings follow one another. Default 3.
    pub min_support_legs: usize,
    /// Fewest supporting legs when swings must overlap at any speed, as for a plane across both
    /// sides (Fig. 3 c, bounding-like). Below this an obstacle cannot be crossed by stepping over
    /// (Fig. 3 d, jump-like) and the planner stops before it. Default 2.
    pub min_support_legs_forced: usize,
    /// Least time on all supporting feet between the touch-down of one crossing swing and the
    /// lift-off of the next that may not overlap it (s). Default 0.3 (three MPC knots): the CoM moves
    /// from one support triangle to the next through the quadrilateral between them; without it a
    /// lift-off right after a touch-down leaves the MPC a two-foot segment at that knot. The planner
    /// slows down to keep it, as for pattern (b).
    pub support_gap: f64,
    /// The support gap when the lift-off leaves two supporting legs, a line (the hind pair after
    /// the front pair in a bound, paper Fig. 3 c) (s). Default 3.0: the CoM goes from over the line
    /// just landed on to over the next one, a wheelbase away, with the ZMP inside the
    /// quadrilateral between them. From rest over one line to rest over the other, with the ZMP
    /// at its limits and the CoM starting $\delta$ ahead of the first, that takes at least
    /// $2\,\mathrm{acosh}(d/2\delta)/\omega$: 1.9-2.3 s for Pholus ($\omega \approx$ 3.3 rad/s,
    /// $d$ = 0.5 m, $\delta$ = 1-2 cm); with 2 s its MPC met the lift-off with the CoM still 4 cm
    /// short of the front axle. A lift-off that cannot wait that long at its gate stops there
    /// until the gap is over.
    pub line_support_gap: f64,
    /// Fastest generalised speed (m/s) of a crossing that leaves a line support (a pair of legs in
    /// the air, Fig. 3 c): the robot slows to it before the pair's lift enters the contact plan
    /// and keeps it while on the line. Default 0.1, the speed of paper Sec. IV-D's bound, the
    /// only line-support crossing shown to hold in closed loop (docs/campaign.md).
    pub line_support_speed: f64,
    /// Largest skew (m, along the path) between the conflicts of the legs of a pair that leaves
    /// a line support: an obstacle less square to the path than that is refused
    /// ([`ObstacleIssue::LineSupportEnvelope`](super::ObstacleIssue::LineSupportEnvelope)).
    /// Default 0.01: in closed loop a plane yawed by 0.05 rad (2 cm of skew) already left the
    /// tracking limits, and 0.1 rad fell.
    pub line_support_max_skew: f64,
    /// Highest step (m, obstacle top over the support) that a pair leaving a line support crosses;
    /// a higher one is refused. Default 0.10 (0.14 fell in closed loop).
    pub line_support_max_height: f64,
    /// Allow speed-induced overlapping swings that keep `min_support_legs_forced` supports (Fig. 3 b,
    /// pace-like), for an MPC that holds the ZMP on a segment support. Default false: slow down to
    /// Fig. 3 a instead.
    pub allow_pace: bool,
    /// Distance ahead along the feet's paths that the planner examines (m; *setup-only* through
    /// the sample count). Default 2.5 (a chest camera's range).
    pub preview_distance: f64,
    /// Spacing of the samples along a foot's path (m). Default 0.02.
    pub preview_step: f64,
    /// Distance kept between a wheel's footprint and an obstacle when stopping before it (m),
    /// beyond `horizontal_margin`. Default 0.03.
    pub stop_margin: f64,
    /// Speed at which a swing that is over its obstacle (or cannot stop before it) finishes
    /// crossing when the robot is told to stop or to change mode (generalised speed, m/s): the
    /// robot goes on at no more than this until the swing has landed, then stops. Default 0.05.
    pub finish_speed: f64,
    /// Least time (s) between a crossing lift-off first entering the contact plan and the lift,
    /// the MPC's notice to move the CoM over the remaining supports (its horizon is 1.6 s). An
    /// obstacle perceived later than that is met by braking, stopping if need be, and lifting once
    /// the notice is over; only a robot that cannot stop before the obstacle any more (at the
    /// braking limit) lifts at short notice. Default 1.0.
    pub lift_notice: f64,
    /// Misalignment of the wheel headings from the commanded directions above which the base
    /// waits for the wheels to turn (rad). Default 0.35 (20°).
    pub steering_wait_angle: f64,
    /// Misalignment below which the base moves at full speed (rad). Default 0.05.
    pub steering_ok_angle: f64,
    /// Foot speed below which a wheel is steered toward the commanded direction rather than its
    /// current velocity, and below which a wheel keeps its heading when there is no command (m/s).
    /// Default 0.02.
    pub steering_speed_threshold: f64,
    /// Largest time step integrated at once (s); longer gaps between ticks are sub-stepped.
    /// Default 0.01.
    pub max_time_step: f64,
    /// Largest gap between two ticks accepted at all (s); a longer one is an error (call `reset`).
    /// Default 0.5.
    pub max_time_gap: f64,
    /// Tolerance of the Eq. 3 check: a supporting foot's distance from the surface (m). Default
    /// 0.005.
    pub surface_tolerance: f64,
}

impl Default for PlannerSettings {
    fn default() -> Self {
        Self {
            swing_time: 0.6,
            stance_time: 3.0,
            step_height: 0.06,
            swing_xy_fraction: 0.85,
            foothold_phase: 0.5,
            max_stride: 0.3,
            gait_start_delay: 0.6,
            clearance: 0.05,
            horizontal_margin: 0.02,
            step_on_min_length: 0.3,
            min_support_legs: 3,
            min_support_legs_forced: 2,
            allow_pace: false,
            support_gap: 0.3,
            line_support_gap: 3.0,
            line_support_speed: 0.1,
            line_support_max_skew: 0.01,
            line_support_max_height: 0.10,
            preview_distance: 2.5,
            preview_step: 0.02,
            stop_margin: 0.03,
            finish_speed: 0.05,
            lift_notice: 1.0,
            steering_wait_angle: 0.35,
            steering_ok_angle: 0.05,
            steering_speed_threshold: 0.02,
            max_time_step: 0.01,
            max_time_gap: 0.5,
            surface_tolerance: 0.005,
        }
    }
}

impl PlannerSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`SettingsError::OutOfRange`] naming the first faulty field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        self.check_domains()?;
        self.check_relations()
    }

    /// Every field in its own domain: positive, non-negative.
    fn check_domains(&self) -> Result<(), SettingsError> {
        let pos = [
            ("swing_time", self.swing_time),
            ("stance_time", self.stance_time),
            ("step_height", self.step_height),
            ("max_stride", self.max_stride),
            ("clearance", self.clearance),
            ("step_on_min_length", self.step_on_min_length),
            ("finish_speed", self.finish_speed),
            ("line_support_speed", self.line_support_speed),
            ("line_support_max_height", self.line_support_max_height),
            ("preview_distance", self.preview_distance),
            ("preview_step", self.preview_step),
            ("steering_wait_angle", self.steering_wait_angle),
            ("steering_ok_angle", self.steering_ok_angle),
            ("steering_speed_threshold", self.steering_speed_threshold),
            ("max_time_step", self.max_time_step),
            ("max_time_gap", self.max_time_gap),
            ("surface_tolerance", self.surface_tolerance),
        ];
        if let Some((name, value)) = first_not_positive(&pos) {
            return Err(SettingsError::OutOfRange {
                name,
                value,
                expected: "finite and positive",
            });
        }
        let nonneg = [
            ("gait_start_delay", self.gait_start_delay),
            ("horizontal_margin", self.horizontal_margin),
            ("stop_margin", self.stop_margin),
            ("support_gap", self.support_gap),
            ("line_support_gap", self.line_support_gap),
            ("line_support_max_skew", self.line_support_max_skew),
            ("lift_notice", self.lift_notice),
        ];
        if let Some((name, value)) = first_not_non_negative(&nonneg) {
            return Err(SettingsError::OutOfRange {
                name,
                value,
                expected: "finite and ≥ 0",
            });
        }
        Ok(())
    }

    /// The fractions in their intervals, and the fields that bound each other.
    fn check_relations(&self) -> Result<(), SettingsError> {
        if !(self.swing_xy_fraction > 0.0 && self.swing_xy_fraction <= 1.0) {
            return Err(SettingsError::OutOfRange {
                name: "swing_xy_fraction",
                value: self.swing_xy_fraction,
                expected: "in (0, 1]",
            });
        }
        if !(0.0..=1.0).contains(&self.foothold_phase) {
            return Err(SettingsError::OutOfRange {
                name: "foothold_phase",
                value: self.foothold_phase,
                expected: "in [0, 1]",
            });
        }
        if self.steering_ok_angle >= self.steering_wait_angle {
            return Err(SettingsError::OutOfRange {
                name: "steering_ok_angle",
                value: self.steering_ok_angle,
                expected: "below steering_wait_angle",
            });
        }
        if self.swing_time > self.stance_time {
            return Err(SettingsError::OutOfRange {
                name: "swing_time",
                value: self.swing_time,
                expected: "at most stance_time (the moonwalk rolls back within the stance)",
            });
        }
        if self.max_time_gap < self.max_time_step {
            return Err(SettingsError::OutOfRange {
                name: "max_time_gap",
                value: self.max_time_gap,
                expected: "at least max_time_step",
            });
        }
        if self.min_support_legs_forced > self.min_support_legs {
            return Err(SettingsError::OutOfRange {
                name: "min_support_legs_forced",
                value: self.min_support_legs_forced as f64,
                expected: "at most min_support_legs",
            });
        }
        if self.preview_distance / self.preview_step > 4096.0 {
            return Err(SettingsError::OutOfRange {
                name: "preview_step",
                value: self.preview_step,
                expected: "at least preview_distance / 4096",
            });
        }
        Ok(())
    }
}
