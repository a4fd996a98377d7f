//! Hybrid foot placement planning (paper Sec. II-A, Eqs. 1-9, Figs. 2-4).
//!
//! Each foot is described by $(\mathbf r_i, c_i)$ (paper Eq. 1) and its velocity
//! $\dot{\mathbf r}_i$, for n legs. The virtual centre, the centroid of the nominal foot
//! configuration $\mathbf L_i$ carried by the pelvis, moves with the user's command
//! $(\dot{\mathbf r}_0, \omega)$ (after the model's velocity and acceleration limits). From it the
//! planner derives, at the controller rate:
//!
//! - **Driving** (Eq. 4): $\dot{\mathbf r}_i = \dot{\mathbf r}_0 + \omega\times\mathbf l_i +
//!   \dot{\mathbf l}_i$, $c_i = 1$, with an optional change of the support shape ([`Stance`]); the
//!   wheels steer along their foot velocities (rate-limited, reverse spin rather than a turn of
//!   more than 90°; the base waits while the wheels turn to a new direction).
//! - **Walking** (Eqs. 5-6): a periodic gait in the model's lift sequence with stationary
//!   supporting feet and footholds at $\mathbf r_0 + \mathbf R(\theta)\mathbf L_i$.
//! - **Hybrid obstacle crossing** (Eqs. 7-8): the feet keep rolling with the virtual centre in
//!   x, y; each lifts at the distance $\mathbf d_i$ of Eq. 7 before an obstacle, with the lift time
//!   $T_{lf}$ of a quintic profile bounded by $\dot r^z_{max}$, clears it by the clearance, and lands
//!   after it, or onto it and rolls on its top if it is long (Fig. 4). The crossing pattern of
//!   Fig. 3 follows from speed and obstacle size; the planner slows down to avoid speed-induced
//!   overlaps (b → a unless `allow_pace`, d → c) and stops before what it cannot cross.
//! - **Moonwalk** (Eq. 9): each foot swings forward and rolls back, $\int_t^{t+T}\dot{\mathbf
//!   r}_i\,dt = 0$.
//!
//! Paper Eqs. 2-3 are checked on every tick's plan ([`KinematicCheck`]). The MPC gets its contact
//! plan over the horizon from [`HybridPlanner::fill_contact_plan`]; [`GaitGraph`] records the
//! extended gait graph of Fig. 2.
//!
//! Swings that have started are committed: their lift-off never repeats, their landing follows the
//! terrain as perceived at each tick; new or moved obstacles change only the swings not yet started.
//!
//! # Glossary
//!
//! The planner's terms, with the paper's symbol where it has one.
//!
//! | paper | code | unit | what it is |
//! |---|---|---|---|
//! | $\mathbf r_i$, $\dot{\mathbf r}_i$ | `FootReference::position`, `velocity` | m, m/s | foot (wheel contact point) and its velocity, world frame |
//! | $c_i$ | `FootReference::in_contact` (a leg not `swinging`) | – | contact status: 1 supporting, 0 in the air |
//! | $\mathbf r_0$, θ | `VirtualCentre::position`, `yaw` (planner: `pose`) | m, rad | virtual centre and heading |
//! | $(\dot{\mathbf r}_0, \omega)$ | [`Twist`] (planner: `xi`) | m/s, rad/s | virtual centre's twist, heading frame |
//! | $\mathbf L_i$ | `PlannerModel::nominal_feet` | m | nominal foot offset from the virtual centre |
//! | $\mathbf l_i$, $\dot{\mathbf l}_i$ | `RollingLeg::l`, `l_dot` | m, m/s | current foot offset (Eq. 4), toward the [`Stance`] target |
//! | $\mathbf d_i$ (Eq. 7) | `ramp_distance(…, T_lf)` | m | distance before an obstacle at which a foot lifts |
//! | $T_{lf}$ | [`lift_time`] | s | time of a vertical move of height Δz at the vertical speed limit |
//! | $\dot r^z_{max}$ | `PlannerModel::max_vertical_speed` | m/s | vertical foot speed limit |
//! | $T_{sw}$, $T_{st}$ | `PlannerSettings::swing_time`, `stance_time` | s | swing and stance time of the periodic gaits |
//! | ρ | `PlannerModel::characteristic_radius` (`rho`) | m | turns a yaw rate into a speed |
//! | λ | `lam_*`, `lambda_*` | m/s | generalised speed $\sqrt{v_x^2 + v_y^2 + (\rho\omega)^2}$; `lam_now` the current one, `lam_target` the command's, `lam_goal` the governor's |
//! | σ | `sigma` | m | odometer: generalised distance travelled |
//! | τ | `tau` | m | path parameter of the look-ahead, σ − σ₀ (σ₀ when it was built) |
//! | – | stretch, conflict | – | an interval of τ over which a foot's path is level, or meets an obstacle |
//! | – | gate | – | a leg's next conflict, as the governor sees it (`Gate`) |
//! | – | group | – | legs whose conflicts overlap in τ, or leave less room between them than the stop margin and two look-ahead steps, and swing together (Fig. 3) |
//! | – | line support | – | two legs down, a pair in the air (Fig. 3 c): crossed only within its envelope (square to the path, a low step) at no more than `line_support_speed` |
//! | – | cap | m/s | the governor's cap on λ (`SpeedCap`) |
//! | – | hold | s | time a supporting leg must still wait before it may lift: support gap, line-support gap, lift notice |
//! | – | run-up | – | the stop further back before a lift that leaves a line support, so that it lifts at the commanded speed (at most `line_support_speed`) |
//! | – | support gap, line-support gap | s | least time between a landing and the next lift; longer when the lift leaves two legs down |
//! | – | lift notice | s | least time between a lift entering the contact plan and the lift (the MPC's time to move the CoM) |
//! | – | roll back | – | the moonwalk's return of a landed foot to its lift-off place (Eq. 9) |

mod command;
mod error;
pub mod gait_graph;
mod geometry;
mod lookahead;
mod model;
mod output;
mod planner;
mod settings;

pub use command::{LocomotionCommand, MotionMode, Stance, Twist};
pub use error::PlannerError;
pub use gait_graph::{GaitGraph, GaitInterval, GaitSample};
pub use geometry::{lift_time, Pose2};
pub use model::{CentreAccelerations, ModelError, PlannerModel};
pub use output::{
    CrossingPattern, FootReference, KinematicCheck, LegPhase, ObstacleIssue, PlannerOutput,
    PlannerStatus, Reactions, VirtualCentre,
};
pub use planner::{check_kinematics, HybridPlanner, PlannerInit};
pub use settings::{PlannerSettings, SettingsError};
