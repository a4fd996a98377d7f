//! The robot's collision geometry as MuJoCo simulates it, and its link poses at any
//! configuration: what a 3D replay draws (the measured robot, and the commanded one as a ghost).

use crate::model::{GeomOwner, Layout};
use crate::sim::{check_q, write_q};
use crate::InputError;
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_data::MjData;
use mujoco_rs::wrappers::mj_model::MjModel;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};

/// The shape of a collision primitive, in its own frame (MuJoCo's conventions: centred at the
/// frame's origin; a capsule's and a cylinder's axis along z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GeomShape {
    /// A box of these half extents (m).
    Box {
        /// Half extents along x, y, z (m).
        half_extents: Vector3<f64>,
    },
    /// A sphere.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// An ellipsoid of these semi-axes (m).
    Ellipsoid {
        /// Semi-axes along x, y, z (m).
        radii: Vector3<f64>,
    },
    /// A capsule: a cylinder of `half_length` either side of the origin, capped by hemispheres.
    Capsule {
        /// Radius (m).
        radius: f64,
        /// Half the length of the cylindrical part (m).
        half_length: f64,
    },
    /// A cylinder of `half_length` either side of the origin.
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Half its length (m).
        half_length: f64,
    },
    /// A mesh, or another type a replay does not draw.
    Other,
}

/// One collision primitive of the robot.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotGeom {
    /// Its name: `<link>/<k>`, the k-th collision element of the link.
    pub name: String,
    /// The link it belongs to (index as in [`Sim::link_name`](crate::Sim::link_name)).
    pub link: usize,
    /// The wheel it belongs to, if any.
    pub wheel: Option<usize>,
    /// Its shape.
    pub shape: GeomShape,
    /// Its pose in the link's frame (`link_from_geom`).
    pub local: Isometry3<f64>,
}

/// The robot's collision primitives of `model` (robot geoms only: no floor, no obstacle).
pub(crate) fn robot_geoms(model: &MjModel, layout: &Layout) -> Vec<RobotGeom> {
    layout
        .geom_owner
        .iter()
        .enumerate()
        .filter_map(|(g, owner)| match *owner {
            GeomOwner::Robot { link, wheel } => Some(RobotGeom {
                name: layout.geom_names[g].clone(),
                link,
                wheel,
                shape: shape(model, g),
                local: local_pose(model, g),
            }),
            _ => None,
        })
        .collect()
}

fn shape(model: &MjModel, g: usize) -> GeomShape {
    let s = model.geom_size()[g];
    match model.geom_type()[g] {
        MjtGeomBase::mjGEOM_BOX => GeomShape::Box {
            half_extents: Vector3::new(s[0], s[1], s[2]),
        },
        MjtGeomBase::mjGEOM_SPHERE => GeomShape::Sphere { radius: s[0] },
        MjtGeomBase::mjGEOM_ELLIPSOID => GeomShape::Ellipsoid {
            radii: Vector3::new(s[0], s[1], s[2]),
        },
        MjtGeomBase::mjGEOM_CAPSULE => GeomShape::Capsule {
            radius: s[0],
            half_length: s[1],
        },
        MjtGeomBase::mjGEOM_CYLINDER => GeomShape::Cylinder {
            radius: s[0],
            half_length: s[1],
        },
        _ => GeomShape::Other,
    }
}

fn local_pose(model: &MjModel, g: usize) -> Isometry3<f64> {
    pose(model.geom_pos()[g], model.geom_quat()[g])
}

/// A pose from MuJoCo's position and (w, x, y, z) quaternion.
fn pose(p: [f64; 3], q: [f64; 4]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3])),
    )
}

/// World pose of body `body` in `data` (after MuJoCo's kinematics).
pub(crate) fn body_pose(data: &MjData<Box<MjModel>>, body: usize) -> Isometry3<f64> {
    pose(data.xpos()[body], data.xquat()[body])
}

/// The robot's link poses at configurations it is not simulated in (a commanded configuration,
/// say): a copy of the simulation's model with its own MuJoCo data, kinematics only.
pub struct RobotPoser {
    data: MjData<Box<MjModel>>,
    layout: Layout,
}

impl RobotPoser {
    pub(crate) fn new(model: &MjModel, layout: &Layout) -> Self {
        Self {
            data: MjData::new(Box::new(model.clone())),
            layout: layout.clone(),
        }
    }

    /// Puts the robot at configuration `q` (hylo convention: base position, base quaternion
    /// (x, y, z, w), joints in the model's order) and computes its link poses.
    ///
    /// # Errors
    /// [`InputError`] for a `q` of the wrong length, non-finite or with a non-unit quaternion;
    /// the poses stay those of the last accepted `q`.
    pub fn set_configuration(&mut self, q: &[f64]) -> Result<(), InputError> {
        check_q(q, self.layout.joints.len())?;
        write_q(&self.layout, self.data.qpos_mut(), q);
        self.data.kinematics();
        Ok(())
    }

    /// World pose of link `link` (`world_from_link`) at the last configuration.
    ///
    /// # Panics
    /// If `link` is not a link index.
    pub fn link_pose(&self, link: usize) -> Isometry3<f64> {
        body_pose(&self.data, link)
    }
}
