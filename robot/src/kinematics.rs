//! The [`Kinematics`] trait shared by the runtime model (any URDF) and the generated Pholus model.

use nalgebra::{DMatrixViewMut, IsometryMatrix3, Unit, Vector3};

use crate::error::StateError;
use crate::{BaseKind, FrameId, JointId, JointKind, JointLimits};

/// A robot's kinematics: model facts (dimensions, names, limits, mass) and forward kinematics.
///
/// Implemented by [`RobotModel`](crate::RobotModel) (runtime, any URDF: every link is a frame) and by
/// [`PholusModel`](crate::PholusModel) (generated at build time: the frames `pelvis`, `torso` and
/// `wheel_hub_{lf,rf,lh,rh}`), so that a controller written against this trait runs on either.
///
/// Call order is enforced by the types: the only way to get frame poses, Jacobians or the CoM is
/// the [`Placements`] value that [`forward_kinematics`](Kinematics::forward_kinematics) returns, and it
/// borrows the workspace, so the workspace cannot change under it. Placements are `Copy` (a pair of
/// references), so in generic code too their borrow ends at their last use.
///
/// ```
/// use hylo_robot::{Kinematics, Placements, PholusModel, neutral_configuration};
/// use nalgebra::{DMatrix, DVector};
/// let model = PholusModel; // or RobotModel::from_urdf_file(path)? for any URDF
/// let mut ws = model.new_workspace(); // allocates, once
/// let mut q = DVector::zeros(model.nq());
/// neutral_configuration(&model, q.as_mut_slice());
/// let hub = model.frame_id("wheel_hub_lf").unwrap();
/// let wheel = model.joint_id("wheel_lf").unwrap();
/// let mut jac = DMatrix::zeros(6, model.nv()); // caller-owned, allocated once
///
/// let fk = model.forward_kinematics(&mut ws, q.as_slice())?; // no allocation from here on
/// let hub_pose = fk.frame_pose(hub);
/// fk.frame_jacobian(hub, jac.as_view_mut());
/// let spin_axis = fk.joint_axis(wheel);
/// let forward = spin_axis.cross(&nalgebra::Vector3::z()); // rolling direction on flat ground
/// assert!((forward - nalgebra::Vector3::x()).norm() < 1e-12);
/// assert!((hub_pose.translation.vector.z + 0.847).abs() < 1e-3);
/// # Ok::<(), hylo_robot::StateError>(())
/// ```
pub trait Kinematics {
    /// Buffers of forward kinematics, owned by the caller and allocated once by
    /// [`new_workspace`](Kinematics::new_workspace).
    type Workspace: Clone + Send + Sync;

    /// The result of forward kinematics at one configuration.
    type Placements<'w>: Placements + Copy
    where
        Self: 'w;

    /// Allocates a workspace for this model. The only allocating call of the trait.
    fn new_workspace(&self) -> Self::Workspace;

    /// Forward kinematics at configuration `q` (length `nq`, layout in the crate docs): poses of the
    /// frames, joint axes and origins, and the centre of mass, written into `ws`.
    ///
    /// The base quaternion is normalised before use.
    ///
    /// # Errors
    /// [`StateError::NonFinite`] if a coordinate is NaN/inf; [`StateError::QuaternionNorm`] if the
    /// base quaternion is not within [`QUATERNION_NORM_TOLERANCE`](crate::QUATERNION_NORM_TOLERANCE) of
    /// unit norm. `ws` is not modified then.
    ///
    /// # Panics
    /// If `q.len() != nq` or `ws` was made for another model.
    ///
    /// # Allocation
    /// None.
    fn forward_kinematics<'w>(
        &'w self,
        ws: &'w mut Self::Workspace,
        q: &[f64],
    ) -> Result<Self::Placements<'w>, StateError>;

    /// The robot's name (URDF `<robot name>`).
    fn name(&self) -> &str;

    /// Floating or fixed base.
    fn base(&self) -> BaseKind;

    /// Number of actuated joints (41 for Pholus).
    fn dof(&self) -> usize;

    /// Number of configuration coordinates: `base().nq() + dof()` (48 for Pholus).
    fn nq(&self) -> usize {
        self.base().nq() + self.dof()
    }

    /// Number of velocity coordinates: `base().nv() + dof()` (47 for Pholus).
    fn nv(&self) -> usize {
        self.base().nv() + self.dof()
    }

    /// Total mass, kg.
    fn total_mass(&self) -> f64;

    /// Number of frames this model can place (ids `0..frame_count()`).
    fn frame_count(&self) -> usize;

    /// The name of a frame.
    ///
    /// # Panics
    /// If `frame` is not one of this model's frames.
    fn frame_name(&self, frame: FrameId) -> &str;

    /// The frame of that name, if this model has it.
    fn frame_id(&self, name: &str) -> Option<FrameId> {
        (0..self.frame_count())
            .map(FrameId::new)
            .find(|&f| self.frame_name(f) == name)
    }

    /// The name of a joint.
    ///
    /// # Panics
    /// If `joint.index() >= dof()`.
    fn joint_name(&self, joint: JointId) -> &str;

    /// The kind of a joint.
    ///
    /// # Panics
    /// If `joint.index() >= dof()`.
    fn joint_kind(&self, joint: JointId) -> JointKind;

    /// The position, velocity and effort limits of a joint.
    ///
    /// # Panics
    /// If `joint.index() >= dof()`.
    fn joint_limits(&self, joint: JointId) -> JointLimits;

    /// The joint of that name.
    fn joint_id(&self, name: &str) -> Option<JointId> {
        (0..self.dof())
            .map(JointId::new)
            .find(|&j| self.joint_name(j) == name)
    }

    /// Index of the joint's coordinate in q: `base().nq() + joint.index()`.
    fn joint_idx_q(&self, joint: JointId) -> usize {
        self.base().nq() + joint.index()
    }

    /// Index of the joint's coordinate in v (and the column of its Jacobians):
    /// `base().nv() + joint.index()`.
    fn joint_idx_v(&self, joint: JointId) -> usize {
        self.base().nv() + joint.index()
    }

    /// Joint names in coordinate order.
    fn joint_names(&self) -> impl Iterator<Item = &str> + '_ {
        (0..self.dof()).map(move |j| self.joint_name(JointId::new(j)))
    }
}

/// Forward kinematics at one configuration: frame poses, frame and CoM Jacobians, CoM, joint axes.
///
/// Obtained only from [`Kinematics::forward_kinematics`]. No method allocates.
pub trait Placements {
    /// The configuration these placements were computed for (base quaternion normalised).
    fn q(&self) -> &[f64];

    /// Pose of a frame in the world, `world_from_frame`.
    ///
    /// # Panics
    /// If `frame` is not one of the model's frames.
    fn frame_pose(&self, frame: FrameId) -> IsometryMatrix3<f64>;

    /// Jacobian of a frame, 6×nv, written into `out`: rows 0..3 give the world-frame velocity of the
    /// frame's origin, rows 3..6 its world-frame angular velocity, for a generalised velocity v
    /// (world-aligned frame Jacobian, "LOCAL_WORLD_ALIGNED" in Pinocchio's terms):
    /// $$ \begin{bmatrix} \dot p_{frame} \\ \omega_{frame} \end{bmatrix} = J(q)\, v .$$
    /// Every entry of `out` is written.
    ///
    /// # Panics
    /// If `out` is not 6×nv or `frame` is not one of the model's frames.
    fn frame_jacobian(&self, frame: FrameId, out: DMatrixViewMut<'_, f64>);

    /// Centre of mass of the whole robot in the world frame, m. (A massless model reports its root
    /// body origin.)
    fn com(&self) -> Vector3<f64>;

    /// CoM Jacobian, 3×nv, written into `out`: $\dot c = J_c(q)\, v$ (world frame).
    ///
    /// # Panics
    /// If `out` is not 3×nv.
    fn com_jacobian(&self, out: DMatrixViewMut<'_, f64>);

    /// A joint's axis in the world frame (for a wheel: its spin axis; the rolling direction on ground
    /// of normal n is `spin_axis × n`).
    ///
    /// # Panics
    /// If `joint.index() >= dof`.
    fn joint_axis(&self, joint: JointId) -> Unit<Vector3<f64>>;

    /// A joint's origin (a point on its axis) in the world frame, m.
    ///
    /// # Panics
    /// If `joint.index() >= dof`.
    fn joint_origin(&self, joint: JointId) -> Vector3<f64>;
}
