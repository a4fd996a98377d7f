//! # hylo-robot
//!
//! Robot models and their kinematics: the runtime kinematics of any URDF ([`RobotModel`], loaded by
//! `hylo-robot-model`), and the analytic kinematics of Pholus generated at build time from
//! `robot/urdf/pholus.urdf` ([`PholusModel`]). Both implement [`Kinematics`], so the controller runs
//! on either.
//!
//! # Conventions (every other crate relies on them)
//!
//! **Configuration** $q \in \mathbb{R}^{n_q}$, for a floating base ([`BaseKind::Floating`]):
//!
//! | indices | content |
//! |---|---|
//! | `q[0..3]` | base (root body) position in the world frame, m |
//! | `q[3..7]` | base orientation as a unit quaternion stored **(x, y, z, w)** (scalar last, as Pinocchio and Eigen's `coeffs()`) |
//! | `q[7..]` | one coordinate per actuated joint, in the model's joint order ([`Kinematics::joint_names`]); a continuous joint (wheel) is one unwrapped angle, not cos/sin |
//!
//! so $n_q = 7 + dof$. The quaternion is normalised before use and refused when its norm is more
//! than [`QUATERNION_NORM_TOLERANCE`] away from 1.
//!
//! **Velocity** $v \in \mathbb{R}^{n_v}$: `v[0..3]` the base's linear velocity and `v[3..6]` its
//! angular velocity, **both in the world frame**, then `v[6..]` the joint rates in joint order;
//! $n_v = 6 + dof$. `dof` counts the actuated joints (41 for Pholus: $n_q = 48$, $n_v = 47$). With a
//! fixed base there are no base coordinates ($n_q = n_v = dof$). The joint with [`JointId`] `j` sits at
//! `q[base.nq() + j]` and `v[base.nv() + j]` ([`Kinematics::joint_idx_q`], [`Kinematics::joint_idx_v`]).
//!
//! **Integration** over $dt$ ([`integrate`]; [`difference`] is its inverse for $dt = 1$):
//! $$ p^+ = p + \dot p\,dt, \qquad R^+ = \exp([\omega\,dt]_\times)\,R \ \text{(world-frame } \omega
//!    \text{, left-multiplied)}, \qquad q_j^+ = q_j + \dot q_j\,dt .$$
//! Finite-difference checks use this same rule.
//!
//! **Frame Jacobians** are 6×nv, rows $[\text{linear};\ \text{angular}]$: $J v$ gives the world-frame
//! velocity of the frame's origin and the frame's world-frame angular velocity (world-aligned, at
//! the frame's origin; Pinocchio's `LOCAL_WORLD_ALIGNED`). The **CoM Jacobian** is 3×nv,
//! $\dot c = J_c v$. Caller-owned output buffers (`DMatrixViewMut`: a `DMatrix` via `as_view_mut()`,
//! or a block of a larger task matrix via `view_mut`) are overwritten entirely.
//!
//! **Frames** are written `a_from_b` ([`Placements::frame_pose`] returns `world_from_frame`). Units
//! are SI.
//!
//! # Wheels
//!
//! Pholus has a non-spinning frame `wheel_hub_<leg>` (`leg` ∈ `lf`, `rf`, `lh`, `rh`) at each wheel
//! centre, fixed to the link before the wheel joint: it turns with the steering joint
//! `ankle_yaw_<leg>` but not with the wheel `wheel_<leg>`. The rolling constraint is written on the
//! hub: with ground normal $n$ and wheel radius $r$ (0.078 m), the contact point is
//! $p_{hub} - r\,n$, the wheel's spin axis $s$ is [`Placements::joint_axis`] of `wheel_<leg>`, its
//! forward (rolling) direction is $s \times n$, and the contact point's velocity is
//! $\dot p_{hub} + \dot\theta_{wheel}\, s \times (-r\,n)$. At the neutral pose every spin axis is
//! $+y$, so a positive wheel rate drives forward ($+x$).
//!
//! # API at a glance
//!
//! | item | what |
//! |---|---|
//! | [`RobotModel`] | runtime model of any URDF (`from_urdf_file`, `from_urdf_str`, `_with(&LoadSettings)` for a fixed base); every link is a frame |
//! | [`PholusModel`] | Pholus, kinematics generated at build time; frames `pelvis`, `torso`, `wheel_hub_{lf,rf,lh,rh}`, `imu` (ids 0..7); heap-free workspace |
//! | [`Kinematics`] | `new_workspace`, `forward_kinematics(&ws, q) -> Result<Placements>`, `name`, `base`, `nq`, `nv`, `dof`, `total_mass`, `frame_count`, `frame_id`, `frame_name`, `joint_id`, `joint_name`, `joint_kind`, `joint_limits`, `joint_idx_q`, `joint_idx_v`, `joint_names` |
//! | [`Placements`] | `q`, `frame_pose` (`world_from_frame`), `frame_jacobian` (6×nv), `com`, `com_jacobian` (3×nv), `joint_axis` (world; wheel spin axes), `joint_origin` (world) |
//! | [`integrate`], [`difference`], [`neutral_configuration`] | the configuration-space rules above |
//! | [`StateError`], [`ModelError`] | a refused configuration; a refused URDF |
//!
//! # Allocation and call order
//!
//! [`Kinematics::new_workspace`] allocates once (the generated model's workspace is a fixed-size
//! array, not even that); forward kinematics and everything read from its [`Placements`] never
//! allocate (tested with a counting allocator). The placements borrow the workspace, so frame
//! poses, Jacobians and the CoM can only be read after forward kinematics has run on it and before
//! it runs again. A configuration with NaN/inf or a non-unit quaternion is refused with a
//! [`StateError`] and leaves the workspace as it was.
//!
//! ```
//! use hylo_robot::{Kinematics, Placements, RobotModel, neutral_configuration};
//! use nalgebra::{DMatrix, DVector};
//! let model = RobotModel::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/pholus.urdf"))?;
//! let mut ws = model.new_workspace();
//! let mut q = DVector::zeros(model.nq());
//! neutral_configuration(&model, q.as_mut_slice());
//! let mut jc = DMatrix::zeros(3, model.nv());
//! let fk = model.forward_kinematics(&mut ws, q.as_slice())?;
//! fk.com_jacobian(jc.as_view_mut());
//! assert!((model.total_mass() - 92.0).abs() < 1e-9);
//! assert!(fk.com().x.abs() < 0.05);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

mod algorithms;
mod configuration;
mod error;
mod generated;
mod kinematics;

pub use algorithms::{KinematicsWorkspace, RuntimePlacements};
pub use configuration::{difference, integrate, neutral_configuration, QUATERNION_NORM_TOLERANCE};
pub use error::StateError;
pub use generated::{pholus, GeneratedJoint, PholusModel, PholusPlacements, PholusWorkspace};
pub use hylo_robot_model::{
    BaseKind, Body, BodyId, BodyInertia, Frame, FrameId, Joint, JointId, JointKind, JointLimits,
    LoadSettings, ModelError, RobotModel,
};
pub use kinematics::{Kinematics, Placements};

/// Pholus's robot description for the controller (`robot/urdf/pholus.toml`, next to its URDF):
/// the text, parsed by `hylo_locomotion::description::RobotDescription`.
pub const PHOLUS_DESCRIPTION: &str = include_str!("../urdf/pholus.toml");

/// The path of Pholus's URDF in the source tree (`robot/urdf/pholus.urdf`).
pub const PHOLUS_URDF_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/pholus.urdf");

/// The text of the URDF [`PholusModel`] was generated from: a front end given a URDF with this
/// text may take the generated kinematics (the fast path) instead of the runtime model.
pub const PHOLUS_URDF: &str = include_str!("../urdf/pholus.urdf");
