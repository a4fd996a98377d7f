//! # hylo-robot-model
//!
//! URDF to kinematic tree: the one source of truth of the robot's kinematics. The runtime kinematics
//! of `hylo-robot` run over a [`RobotModel`], and `robot/build.rs` feeds the same [`RobotModel`] to
//! `hylo-robot-codegen`, which writes the analytic Pholus kinematics.
//!
//! A [`RobotModel`] is a tree of rigid bodies. Each body is one moving URDF link with every link
//! welded to it by fixed joints merged in (inertias summed; each merged link stays a named
//! [`Frame`]). Bodies are joined by actuated joints ([`JointKind`]: revolute, continuous, prismatic,
//! with arbitrary axes), stored depth-first from the root, which is also the order of the joint
//! coordinates in the configuration $q$ and the velocity $v$:
//!
//! $$ q = (p_{base},\ \mathrm{quat}_{xyzw},\ q_1 \dots q_{dof}), \qquad
//!    v = (\dot p_{base},\ \omega_{base},\ \dot q_1 \dots \dot q_{dof}) $$
//!
//! for a floating base ([`BaseKind::Floating`]; nothing ahead of the joints for a fixed base). The
//! conventions of q and v are documented in full in `hylo-robot`.
//!
//! Loading validates the file and reports every problem as a typed [`ModelError`]: no panic on any
//! input.
//!
//! ```
//! use hylo_robot_model::{RobotModel, JointKind};
//! let urdf = r#"<robot name="arm">
//!   <link name="base"/>
//!   <link name="upper"><inertial><mass value="1"/>
//!     <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/><child link="upper"/><axis xyz="0 1 0"/>
//!     <limit lower="-1" upper="1" effort="10" velocity="2"/>
//!   </joint>
//! </robot>"#;
//! let model = RobotModel::from_urdf_str(urdf)?;
//! assert_eq!((model.nq(), model.nv(), model.dof()), (8, 7, 1));
//! assert_eq!(model.joints()[0].kind, JointKind::Revolute);
//! assert_eq!(model.total_mass(), 1.0);
//! # Ok::<(), hylo_robot_model::ModelError>(())
//! ```
#![warn(missing_docs)]

mod error;
mod model;
mod urdf;

pub use error::ModelError;
pub use model::{
    BaseKind, Body, BodyId, BodyInertia, Frame, FrameId, Joint, JointId, JointKind, JointLimits,
    RobotModel,
};
pub use urdf::LoadSettings;
