//! The C types of the API: codes, the caller-owned arrays of one tick, the dimensions.
//!
//! Enumerations cross the boundary as `uint32_t` fields holding one of the enum's values (a C
//! caller can store any integer in a C enum; a value Rust does not know would be undefined
//! behaviour in a Rust enum field, so the fields are integers and the values are checked).

use hylo_locomotion::controller::ControlMode;

/// What a call returned: `HYLO_ERROR_OK`, or why it was refused (the call then changed nothing).
///
/// A tick whose controller faults is not an error: it returns `HYLO_ERROR_OK` with the safe command, and
/// the fault is in the report ([`HyloFault`](crate::HyloFault)).
#[repr(C)]
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum HyloError {
    /// The call did what it says.
    Ok = 0,
    /// A pointer argument (or an array pointer of non-zero length) was null.
    NullPointer = 1,
    /// An array's length does not match the controller's dimension (the message says which).
    Length = 2,
    /// A string argument is not UTF-8.
    InvalidUtf8 = 3,
    /// A file could not be read.
    Io = 4,
    /// The URDF was refused (malformed, unsupported joint, bad inertia, ...).
    Urdf = 5,
    /// The robot description (TOML) was refused, or does not fit the URDF.
    Description = 6,
    /// The settings file (TOML of `ControllerSettings`) was refused.
    Settings = 7,
    /// The controller refused its set-up (a setting out of range, a layer refusing its model).
    Setup = 8,
    /// An argument is out of range: an unknown mode, a non-finite number where one must be finite,
    /// an index beyond the last joint.
    InvalidArgument = 9,
    /// The terrain was refused: more obstacles than `max_obstacles`, a non-finite pose, a
    /// non-unit quaternion, a size that is not positive.
    Terrain = 10,
    /// A panic was caught inside the library (a bug); the controller is now poisoned.
    Panic = 11,
    /// The controller panicked in an earlier call and refuses every call but `hylo_controller_free`.
    Poisoned = 12,
}

/// The controller's modes (paper Sec. II-A, plus `HOME` and `STOP`), for [`HyloCommand::mode`].
#[repr(u32)]
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum HyloMode {
    /// Brake, land started swings, hold the posture.
    Stop = 0,
    /// Return to the nominal stance and the reference posture.
    Home = 1,
    /// Omnidirectional driving (paper Eq. 4); stops before obstacles.
    Drive = 2,
    /// Periodic walking (paper Eqs. 5-6).
    Walk = 3,
    /// Moonwalk (paper Eq. 9).
    Moonwalk = 4,
    /// Hybrid obstacle crossing (paper Eqs. 7-8), bounding included.
    HybridCrossing = 5,
}

impl HyloMode {
    /// The controller's mode of a C value, `None` for an unknown one.
    pub(crate) fn control_mode(value: u32) -> Option<ControlMode> {
        Some(match value {
            0 => ControlMode::Stop,
            1 => ControlMode::Home,
            2 => ControlMode::Drive,
            3 => ControlMode::Walk,
            4 => ControlMode::Moonwalk,
            5 => ControlMode::HybridCrossing,
            _ => return None,
        })
    }

    /// The C value of a controller mode.
    pub(crate) fn of(mode: ControlMode) -> HyloMode {
        match mode {
            ControlMode::Stop => HyloMode::Stop,
            ControlMode::Home => HyloMode::Home,
            ControlMode::Drive => HyloMode::Drive,
            ControlMode::Walk => HyloMode::Walk,
            ControlMode::Moonwalk => HyloMode::Moonwalk,
            ControlMode::HybridCrossing => HyloMode::HybridCrossing,
        }
    }
}

/// A QP's status (the MPC's and the IK's), as in `hylo_solver::SolveStatus`.
#[repr(u32)]
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum HyloSolveStatus {
    /// Not solved (the stage did not run).
    Unsolved = 0,
    /// Solved to tolerance.
    Solved = 1,
    /// Solved to a looser tolerance.
    SolvedInaccurate = 2,
    /// The constraints cannot be met.
    PrimalInfeasible = 3,
    /// The objective is unbounded below.
    DualInfeasible = 4,
    /// The iteration limit was reached.
    MaxIterations = 5,
    /// The time limit was reached.
    TimeLimit = 6,
    /// The active-set method cycled.
    Cycling = 7,
    /// A factorisation broke down.
    NumericalError = 8,
}

/// Which kinematics the controller runs on (see [`hylo_controller_new`](crate::hylo_controller_new)).
#[repr(u32)]
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum HyloKinematics {
    /// The analytic Pholus kinematics generated at build time (the URDF given is byte for byte the
    /// one they were generated from).
    GeneratedPholus = 0,
    /// The runtime kinematics of the URDF given.
    Runtime = 1,
}

/// The robot's measured state (the state estimator's base, the encoders' joints), caller-owned, in
/// the hylo-robot conventions.
#[repr(C)]
#[derive(Copy, Clone, Debug)]
pub struct HyloMeasuredState {
    /// When the state was measured (s, the controller's clock: the first tick sets it, and it
    /// advances by 1/rate per tick).
    pub time: f64,
    /// Configuration, `nq` numbers: base position (world, m), base quaternion (x, y, z, w), then
    /// one position per joint in the controller's joint order.
    pub q: *const f64,
    /// Length of `q`; must be the controller's nq.
    pub nq: usize,
    /// Generalised velocity, `nv` numbers: the base's linear and angular velocity (world frame),
    /// then one rate per joint.
    pub v: *const f64,
    /// Length of `v`; must be the controller's nv.
    pub nv: usize,
}

/// One tick's command from the user.
#[repr(C)]
#[derive(Copy, Clone, Debug)]
pub struct HyloCommand {
    /// The mode: one of [`HyloMode`].
    pub mode: u32,
    /// Forward velocity in the heading frame (m/s); clamped to the limits, the report says so.
    pub vx: f64,
    /// Leftward velocity in the heading frame (m/s).
    pub vy: f64,
    /// Yaw rate (rad/s).
    pub omega: f64,
    /// Support shape while driving (paper Eq. 4): scale of the foot configuration along x (1 =
    /// nominal).
    pub length_scale: f64,
    /// Scale of the foot configuration along y (1 = nominal).
    pub width_scale: f64,
}

/// An obstacle as perception reports it: a box of edge lengths `size` whose centre and orientation
/// in the world frame are given.
#[repr(C)]
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct HyloObstacle {
    /// The box centre in the world frame (m).
    pub position: [f64; 3],
    /// The box's orientation in the world frame as a unit quaternion (x, y, z, w); refused when its
    /// norm is more than 1e-6 away from 1.
    pub orientation: [f64; 4],
    /// Full edge lengths along the box's own axes (m), all positive.
    pub size: [f64; 3],
}

/// The terrain the tick sees: flat ground at a height plus the perceived obstacles, caller-owned.
///
/// The controller keeps its own copy; a tick whose terrain equals the previous one's changes
/// nothing, a changed one replaces it (no allocation: the capacity is `max_obstacles`).
#[repr(C)]
#[derive(Copy, Clone, Debug)]
pub struct HyloTerrain {
    /// Height of the ground plane (world, m).
    pub ground_height: f64,
    /// The obstacles, `n_obstacles` of them (may be null when there are none).
    pub obstacles: *const HyloObstacle,
    /// Number of obstacles; at most the controller's `max_obstacles`.
    pub n_obstacles: usize,
}

/// Where a tick writes the joint command: caller-owned arrays.
///
/// The drives take $\tau = k_p (q_{ref} - q) + k_d (\dot q_{ref} - \dot q) + \tau_{ff}$ per joint,
/// the wheels a velocity.
#[repr(C)]
#[derive(Copy, Clone, Debug)]
pub struct HyloJointCommand {
    /// Joint position commands (rad or m), `n_joints` of them in the controller's joint order (a
    /// wheel's is its integrated angle, informational).
    pub position: *mut f64,
    /// Joint velocity feed-forward (rad/s), `n_joints`.
    pub velocity: *mut f64,
    /// Joint torque feed-forward (N m), `n_joints` (the planned static load; zero for the wheels).
    pub effort: *mut f64,
    /// Length of `position`, `velocity` and `effort`; must be the controller's number of joints.
    pub n_joints: usize,
    /// Wheel spin velocity commands (rad/s), one per leg in the description's leg order.
    pub wheel_velocity: *mut f64,
    /// Length of `wheel_velocity`; must be the controller's number of wheels.
    pub n_wheels: usize,
    /// Written by the tick: whether this is the safe command (hold the last safe posture, wheels
    /// braking), sent because a stage faulted.
    pub safe: bool,
}

/// The controller's dimensions, fixed at set-up.
#[repr(C)]
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct HyloDimensions {
    /// Length of the configuration q (7 + joints).
    pub nq: usize,
    /// Length of the velocity v (6 + joints).
    pub nv: usize,
    /// Number of actuated joints (the joint command's length).
    pub n_joints: usize,
    /// Number of legs, i.e. wheels (the wheel command's length).
    pub n_wheels: usize,
    /// Most obstacles a terrain may hold.
    pub max_obstacles: usize,
    /// Control rate (Hz); the controller's clock advances by 1/rate per tick.
    pub rate: f64,
    /// Which kinematics it runs on: one of [`HyloKinematics`].
    pub kinematics: u32,
}
