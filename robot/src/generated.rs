//! The analytic Pholus kinematics, generated at build time by `robot/build.rs` from
//! `robot/urdf/pholus.urdf` (snapshot: `robot/generated/pholus.rs`), wrapped as a [`Kinematics`].

use nalgebra::{DMatrixViewMut, IsometryMatrix3, Matrix3, Rotation3, Translation3, Unit, Vector3};

use crate::configuration::{base_quaternion, check_finite};
use crate::error::StateError;
use crate::kinematics::{Kinematics, Placements};
use crate::{BaseKind, FrameId, JointId, JointKind, JointLimits};

/// The generated code: constants, `State`, `forward_kinematics`, `frame_jacobian`, `com_jacobian`.
pub mod pholus {
    include!(concat!(env!("OUT_DIR"), "/pholus_kinematics.rs"));
}

/// A joint of a generated model (the generated joint table's entries).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct GeneratedJoint {
    /// URDF joint name.
    pub name: &'static str,
    /// Revolute, continuous or prismatic.
    pub kind: JointKind,
    /// Unit axis in the joint frame.
    pub axis: [f64; 3],
    /// Position, velocity and effort limits.
    pub limits: JointLimits,
    /// The body it is attached to (URDF link).
    pub parent_body: &'static str,
    /// The body it moves (URDF link).
    pub child_body: &'static str,
}

/// Pholus with its kinematics generated at build time: straight-line code for the frames
/// `pelvis`, `torso`, `wheel_hub_{lf,rf,lh,rh}` and `imu` (frame ids 0..7 in that order; the IMU for
/// the state estimator), every joint's axis
/// and origin, the CoM and its Jacobian. Agrees with the runtime [`RobotModel`](crate::RobotModel)
/// of the same URDF to 1e-12 (tested), and needs no heap at all: its workspace is a fixed-size
/// array of about 4 kB.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct PholusModel;

impl PholusModel {
    /// The joint table, in coordinate order.
    pub fn joints(&self) -> &'static [GeneratedJoint; pholus::DOF] {
        &pholus::JOINTS
    }
}

/// Workspace of [`PholusModel`]: the generated `State` (no heap).
#[derive(Clone, Debug, PartialEq)]
pub struct PholusWorkspace {
    state: pholus::State,
}

/// Forward kinematics of [`PholusModel`] at one configuration.
#[derive(Copy, Clone, Debug)]
pub struct PholusPlacements<'w> {
    state: &'w pholus::State,
}

impl PholusPlacements<'_> {
    /// The generated state (world placements, joint axes and origins, first moments, CoM).
    pub fn state(&self) -> &pholus::State {
        self.state
    }
}

impl Kinematics for PholusModel {
    type Workspace = PholusWorkspace;
    type Placements<'w> = PholusPlacements<'w>;

    fn new_workspace(&self) -> PholusWorkspace {
        PholusWorkspace {
            state: pholus::State::ZERO,
        }
    }

    fn forward_kinematics<'w>(
        &'w self,
        ws: &'w mut PholusWorkspace,
        q: &[f64],
    ) -> Result<PholusPlacements<'w>, StateError> {
        assert_eq!(q.len(), pholus::NQ, "q has the wrong length");
        check_finite(q)?;
        let quat = base_quaternion(q)?;
        let mut qa = [0.0; pholus::NQ];
        qa.copy_from_slice(q);
        qa[3..7].copy_from_slice(quat.as_ref().coords.as_slice());
        pholus::forward_kinematics(&qa, &mut ws.state);
        Ok(PholusPlacements { state: &ws.state })
    }

    fn name(&self) -> &str {
        pholus::ROBOT_NAME
    }

    fn base(&self) -> BaseKind {
        pholus::BASE
    }

    fn dof(&self) -> usize {
        pholus::DOF
    }

    fn total_mass(&self) -> f64 {
        pholus::TOTAL_MASS
    }

    fn frame_count(&self) -> usize {
        pholus::NFRAMES
    }

    fn frame_name(&self, frame: FrameId) -> &str {
        pholus::FRAME_NAMES[frame.index()]
    }

    fn joint_name(&self, joint: JointId) -> &str {
        pholus::JOINTS[joint.index()].name
    }

    fn joint_kind(&self, joint: JointId) -> JointKind {
        pholus::JOINTS[joint.index()].kind
    }

    fn joint_limits(&self, joint: JointId) -> JointLimits {
        pholus::JOINTS[joint.index()].limits
    }
}

fn generated_frame(frame: FrameId) -> pholus::Frame {
    match pholus::Frame::from_index(frame.index()) {
        Some(f) => f,
        None => panic!(
            "frame id {} is not a frame of the generated Pholus model",
            frame.index()
        ),
    }
}

impl Placements for PholusPlacements<'_> {
    fn q(&self) -> &[f64] {
        &self.state.q
    }

    fn frame_pose(&self, frame: FrameId) -> IsometryMatrix3<f64> {
        let k = generated_frame(frame).index();
        let [x, y, z] = self.state.frame_rotation[k];
        let r = Matrix3::from_columns(&[x.into(), y.into(), z.into()]);
        let p = self.state.frame_position[k];
        IsometryMatrix3::from_parts(
            Translation3::new(p[0], p[1], p[2]),
            Rotation3::from_matrix_unchecked(r),
        )
    }

    fn frame_jacobian(&self, frame: FrameId, mut out: DMatrixViewMut<'_, f64>) {
        let f = generated_frame(frame);
        assert_eq!(
            out.shape(),
            (6, pholus::NV),
            "the frame Jacobian must be 6 x nv"
        );
        pholus::frame_jacobian(self.state, f, &mut out);
    }

    fn com(&self) -> Vector3<f64> {
        self.state.com.into()
    }

    fn com_jacobian(&self, mut out: DMatrixViewMut<'_, f64>) {
        assert_eq!(
            out.shape(),
            (3, pholus::NV),
            "the CoM Jacobian must be 3 x nv"
        );
        pholus::com_jacobian(self.state, &mut out);
    }

    fn joint_axis(&self, joint: JointId) -> Unit<Vector3<f64>> {
        Unit::new_unchecked(self.state.joint_axis[joint.index()].into())
    }

    fn joint_origin(&self, joint: JointId) -> Vector3<f64> {
        self.state.joint_origin[joint.index()].into()
    }
}
