//! What the planner hands on every tick: per-leg references for the whole-body IK, the virtual
//! centre for the pelvis, and a status with the safe reactions taken.

use super::command::{MotionMode, Twist};
use nalgebra::Vector3;

/// The phase of a leg.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum LegPhase {
    /// Supporting ($c_i = 1$), rolling or standing.
    #[default]
    Support,
    /// Swinging ($c_i = 0$).
    Swing,
}

/// Reference of one foot (paper Eq. 1 plus velocity and steering).
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct FootReference {
    /// $\mathbf r_i$: the wheel's lowest point (contact point; hub − r·ẑ), world frame (m).
    pub position: Vector3<f64>,
    /// $\dot{\mathbf r}_i$, world frame (m/s).
    pub velocity: Vector3<f64>,
    /// $c_i$: whether the foot supports.
    pub in_contact: bool,
    /// Support or swing.
    pub phase: LegPhase,
    /// Heading of the wheel's rolling direction in the world frame (rad), rate-limited, chosen
    /// among the two equivalent headings so that it never turns by more than 90° (reverse spin).
    pub steering_yaw: f64,
    /// Steering rate (rad/s).
    pub steering_rate: f64,
    /// Signed forward rolling speed along `steering_yaw` (m/s): the wheel spin times r. For a
    /// swinging wheel, the speed it must have on touching down (spin-matched landing).
    pub rolling_speed: f64,
    /// Height of the surface the foot stands on, or will land on when swinging (m).
    pub surface_height: f64,
}

/// Reference of the virtual centre (paper Eqs. 4, 6), carried by the pelvis.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct VirtualCentre {
    /// Position: (x, y) integrated from the command; z the mean support height of the feet (m).
    pub position: Vector3<f64>,
    /// Yaw θ (rad), integrated from ω.
    pub yaw: f64,
    /// Linear velocity $\dot{\mathbf r}_0$ in the world frame (m/s).
    pub velocity: Vector3<f64>,
    /// Yaw rate ω (rad/s).
    pub yaw_rate: f64,
    /// The same velocity in the heading frame, as the planner follows it (after limits).
    pub twist: Twist,
}

/// The crossing pattern of paper Fig. 3, from the set of legs swinging at once.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum CrossingPattern {
    /// No leg swinging.
    #[default]
    None,
    /// One leg at a time (Fig. 3 a).
    Single,
    /// Overlapping swings of legs on one side (Fig. 3 b, pace-like).
    Pace,
    /// Overlapping swings of the front or of the hind legs (Fig. 3 c, bounding-like).
    Bound,
    /// Another set of two or more legs (e.g. diagonal).
    Mixed,
    /// All legs at once (Fig. 3 d, jump-like). Never planned: reported only if forced, which the
    /// planner avoids by slowing down.
    Jump,
}

/// Why an obstacle cannot be crossed.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ObstacleIssue {
    /// The mode does not lift feet (Drive, Walk, Moonwalk, Stop).
    ModeDoesNotCross,
    /// Higher than the legs can lift (`max_lift_height` less the clearance).
    TooTall,
    /// Crossing would leave fewer than `min_support_legs_forced` feet supporting (Fig. 3 d).
    TooManyLegsAtOnce,
    /// Crossing would leave a line support (a pair in the air, Fig. 3 c) outside the envelope
    /// it holds in: a pair's conflicts skewed by more than `line_support_max_skew` (an obstacle
    /// not square to the path), or a step higher than `line_support_max_height`.
    LineSupportEnvelope,
}

impl ObstacleIssue {
    /// A short description for reports (`too tall to cross`).
    pub fn describe(self) -> &'static str {
        match self {
            ObstacleIssue::ModeDoesNotCross => "the mode does not cross obstacles",
            ObstacleIssue::TooTall => "too tall to cross",
            ObstacleIssue::TooManyLegsAtOnce => "crossing would lift too many legs at once",
            ObstacleIssue::LineSupportEnvelope => {
                "crossing would leave a line support outside its envelope"
            }
        }
    }
}

/// Documented safe reactions and notes of one tick. Several may hold at once.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Reactions {
    /// The command exceeded the velocity limits and was clamped to them.
    pub command_clamped: bool,
    /// The requested stance breaks Eq. 2 (the last valid stance is kept), or a walking foothold
    /// would have (the step was shortened to keep Eq. 2).
    pub stance_rejected: bool,
    /// Slowed down so that swings follow one another instead of overlapping (Fig. 3 b → a, or
    /// d → c).
    pub slowed_for_pattern: bool,
    /// Slowed down so that a foot can lift in time (Eq. 7 at the commanded speed cannot hold).
    pub slowed_to_lift: bool,
    /// Stopping (or stopped) before an obstacle that will not be crossed, with the reason.
    pub stopped_before_obstacle: Option<ObstacleIssue>,
    /// Index (in the terrain) of that obstacle, or of the obstacle the robot slowed for.
    pub obstacle: Option<usize>,
    /// Braking beyond the acceleration limit (at the braking limit) to stay clear of an obstacle.
    pub emergency_brake: bool,
    /// Last resort: the virtual centre was held in place this tick because a foot would have
    /// touched an obstacle (an obstacle appeared too close to react otherwise).
    pub held_to_avoid_contact: bool,
    /// The base waits (slows) for the wheels to turn to a new direction.
    pub waiting_for_steering: bool,
    /// A requested mode change waits for the robot to come to rest with all feet supporting.
    pub mode_change_pending: bool,
    /// The tick's time step exceeded `max_time_step` and was sub-stepped.
    pub time_substepped: bool,
}

/// Result of the kinematic checks of paper Eqs. 2-3 on this tick's plan.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct KinematicCheck {
    /// A pair of feet closer than $\underline L_{ij}$ or farther than $\bar L_{ij}$ (Eq. 2).
    pub eq2_violation: Option<(usize, usize)>,
    /// A supporting foot off the surface by more than the tolerance (Eq. 3).
    pub eq3_violation: Option<usize>,
}

impl KinematicCheck {
    /// Whether Eqs. 2 and 3 hold.
    pub fn holds(&self) -> bool {
        self.eq2_violation.is_none() && self.eq3_violation.is_none()
    }
}

/// Status of one tick.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct PlannerStatus {
    /// The mode being executed.
    pub mode: MotionMode,
    /// The mode last requested.
    pub requested_mode: MotionMode,
    /// The pattern of the legs swinging now.
    pub pattern: CrossingPattern,
    /// Number of supporting legs.
    pub n_support: usize,
    /// Fraction of the (clamped) commanded speed that the planner allows now (1 = no slow-down).
    pub speed_scale: f64,
    /// Safe reactions taken.
    pub reactions: Reactions,
    /// Eqs. 2-3.
    pub kinematics: KinematicCheck,
}

/// Everything the planner hands on at a tick. Per-leg slices in leg order.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannerOutput {
    /// Time of the tick (s).
    pub time: f64,
    /// Per-leg references.
    pub feet: Vec<FootReference>,
    /// The virtual centre.
    pub centre: VirtualCentre,
    /// Status.
    pub status: PlannerStatus,
}

impl PlannerOutput {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            time: 0.0,
            feet: vec![FootReference::default(); n],
            centre: VirtualCentre::default(),
            status: PlannerStatus::default(),
        }
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        let v3 = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        self.time.is_finite()
            && v3(&self.centre.position)
            && v3(&self.centre.velocity)
            && self.centre.yaw.is_finite()
            && self.centre.yaw_rate.is_finite()
            && self.feet.iter().all(|f| {
                v3(&f.position)
                    && v3(&f.velocity)
                    && f.steering_yaw.is_finite()
                    && f.steering_rate.is_finite()
                    && f.rolling_speed.is_finite()
                    && f.surface_height.is_finite()
            })
    }
}
