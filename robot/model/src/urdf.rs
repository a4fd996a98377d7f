//! URDF → [`RobotModel`]: parsing (urdf-rs), validation and fixed-joint merging.
//!
//! This is the only module of the robot crates that reads files.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{IsometryMatrix3, Matrix3, Rotation3, Translation3, Unit, Vector3};

use crate::error::ModelError;
use crate::model::{
    BaseKind, Body, BodyId, BodyInertia, Frame, Joint, JointId, JointKind, JointLimits, RobotModel,
};

/// How a URDF is turned into a model.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadSettings {
    /// Floating (free-flyer) or fixed base. Default: [`BaseKind::Floating`].
    pub base: BaseKind,
    /// A revolute joint whose lower or upper limit has a magnitude at or above this value (rad) is
    /// treated as continuous, as some vendors write their wheels. Default: `1e3` rad.
    pub continuous_threshold: f64,
}

impl Default for LoadSettings {
    fn default() -> Self {
        LoadSettings {
            base: BaseKind::Floating,
            continuous_threshold: 1e3,
        }
    }
}

impl LoadSettings {
    /// Checks the settings.
    ///
    /// # Errors
    /// [`ModelError::InvalidSettings`] if `continuous_threshold` is not a positive number.
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.continuous_threshold.is_nan() || self.continuous_threshold <= 0.0 {
            return Err(ModelError::InvalidSettings(
                "continuous_threshold must be positive",
            ));
        }
        Ok(())
    }
}

impl RobotModel {
    /// Loads a URDF file with a floating base (see [`RobotModel::from_urdf_str_with`]).
    ///
    /// # Errors
    /// [`ModelError::Io`] if the file cannot be read, otherwise as [`RobotModel::from_urdf_str_with`].
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<RobotModel, ModelError> {
        Self::from_urdf_file_with(path, &LoadSettings::default())
    }

    /// Loads a URDF file.
    ///
    /// # Errors
    /// [`ModelError::Io`] if the file cannot be read, otherwise as [`RobotModel::from_urdf_str_with`].
    pub fn from_urdf_file_with(
        path: impl AsRef<Path>,
        settings: &LoadSettings,
    ) -> Result<RobotModel, ModelError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        Self::from_urdf_str_with(&text, settings)
    }

    /// Parses a URDF document with a floating base (see [`RobotModel::from_urdf_str_with`]).
    ///
    /// # Errors
    /// As [`RobotModel::from_urdf_str_with`].
    pub fn from_urdf_str(xml: &str) -> Result<RobotModel, ModelError> {
        Self::from_urdf_str_with(xml, &LoadSettings::default())
    }

    /// Parses a URDF document into a kinematic tree.
    ///
    /// Links joined by fixed joints are merged into one body (their inertias summed, each kept as a
    /// frame); revolute, continuous and prismatic joints become the actuated joints, in depth-first
    /// order from the root link (children in URDF order). A revolute joint whose limit magnitude
    /// reaches `settings.continuous_threshold` becomes continuous. A velocity or effort limit written
    /// as 0 (or a `<limit>` left out of a continuous joint, which urdf-rs cannot tell apart) reads as
    /// "not given", i.e. `+inf`.
    ///
    /// # Errors
    /// A typed [`ModelError`] for malformed XML, duplicate names, a joint naming an unknown link,
    /// several roots, a cycle, a link with two parents, an unsupported joint type or `<mimic>`, a zero
    /// axis, a negative mass, a non-positive-definite inertia, NaN/inf numbers, or invalid limits.
    /// Never panics.
    pub fn from_urdf_str_with(
        xml: &str,
        settings: &LoadSettings,
    ) -> Result<RobotModel, ModelError> {
        settings.validate()?;
        let robot = urdf_rs::read_from_string(xml).map_err(|e| {
            ModelError::Malformed(
                e.to_string()
                    .split_whitespace()
                    .collect::<Vec<_>>()
                    .join(" "),
            )
        })?;
        build(&robot, settings)
    }
}

fn finite3(v: &[f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn pose_to_isometry(pose: &urdf_rs::Pose) -> IsometryMatrix3<f64> {
    let [x, y, z] = *pose.xyz;
    let [r, p, yaw] = *pose.rpy;
    IsometryMatrix3::from_parts(
        Translation3::new(x, y, z),
        Rotation3::from_euler_angles(r, p, yaw),
    )
}

fn non_finite(owner: &'static str, name: &str, what: &'static str) -> ModelError {
    ModelError::NonFinite {
        owner,
        name: name.to_owned(),
        what,
    }
}

/// Mass properties of one URDF link in its own frame, validated.
fn link_inertia(link: &urdf_rs::Link) -> Result<BodyInertia, ModelError> {
    let inertial = &link.inertial;
    let name = &link.name;
    let mass = inertial.mass.value;
    if !mass.is_finite() {
        return Err(non_finite("link", name, "mass"));
    }
    if mass < 0.0 {
        return Err(ModelError::NegativeMass {
            link: name.clone(),
            mass,
        });
    }
    if !finite3(&inertial.origin.xyz) || !finite3(&inertial.origin.rpy) {
        return Err(non_finite("link", name, "inertial origin"));
    }
    let i = &inertial.inertia;
    let entries = [i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz];
    if entries.iter().any(|x| !x.is_finite()) {
        return Err(non_finite("link", name, "inertia"));
    }
    let tensor = Matrix3::new(
        i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
    );
    let eig = tensor.symmetric_eigenvalues();
    let min_eig = eig.min();
    let scale = eig.amax().max(f64::MIN_POSITIVE);
    let point_mass = entries.iter().all(|&x| x == 0.0);
    // A massive link needs a positive-definite inertia (a point mass, all zeros, is accepted as
    // vendors write it for sensors); a massless one only a positive-semidefinite one.
    let bad = if mass > 0.0 && !point_mass {
        min_eig <= 0.0
    } else {
        min_eig < -1e-12 * scale
    };
    if bad {
        return Err(ModelError::InertiaNotPositiveDefinite {
            link: name.clone(),
            min_eigenvalue: min_eig,
        });
    }
    let origin = pose_to_isometry(&inertial.origin);
    let r = origin.rotation.matrix();
    Ok(BodyInertia {
        mass,
        com: origin.translation.vector,
        rotational: r * tensor * r.transpose(),
    })
}

struct CheckedJoint {
    kind: Option<JointKind>, // None = fixed
    origin: IsometryMatrix3<f64>,
    axis: Unit<Vector3<f64>>,
    limits: JointLimits,
    parent: usize,
    child: usize,
}

fn check_joint(
    joint: &urdf_rs::Joint,
    link_index: &HashMap<&str, usize>,
    settings: &LoadSettings,
) -> Result<CheckedJoint, ModelError> {
    let name = &joint.name;
    let unknown = |link: &str| ModelError::UnknownLink {
        joint: name.clone(),
        link: link.to_owned(),
    };
    let parent = *link_index
        .get(joint.parent.link.as_str())
        .ok_or_else(|| unknown(&joint.parent.link))?;
    let child = *link_index
        .get(joint.child.link.as_str())
        .ok_or_else(|| unknown(&joint.child.link))?;
    let mut kind = match joint.joint_type {
        urdf_rs::JointType::Fixed => None,
        urdf_rs::JointType::Revolute => Some(JointKind::Revolute),
        urdf_rs::JointType::Continuous => Some(JointKind::Continuous),
        urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
        urdf_rs::JointType::Floating => return Err(unsupported(name, "floating")),
        urdf_rs::JointType::Planar => return Err(unsupported(name, "planar")),
        urdf_rs::JointType::Spherical => return Err(unsupported(name, "spherical")),
    };
    if joint.mimic.is_some() && kind.is_some() {
        return Err(ModelError::UnsupportedFeature {
            joint: name.clone(),
            feature: "mimic",
        });
    }
    if !finite3(&joint.origin.xyz) {
        return Err(non_finite("joint", name, "origin xyz"));
    }
    if !finite3(&joint.origin.rpy) {
        return Err(non_finite("joint", name, "origin rpy"));
    }
    let origin = pose_to_isometry(&joint.origin);
    let mut axis = Vector3::x_axis();
    let mut limits = JointLimits::UNLIMITED;
    if let Some(k) = kind {
        if !finite3(&joint.axis.xyz) {
            return Err(non_finite("joint", name, "axis"));
        }
        let a = Vector3::from(*joint.axis.xyz);
        let norm = a.norm();
        if norm < 1e-9 {
            return Err(ModelError::ZeroAxis(name.clone()));
        }
        axis = Unit::new_unchecked(a / norm);
        let l = &joint.limit;
        let invalid = |reason| ModelError::InvalidLimits {
            joint: name.clone(),
            reason,
        };
        if l.velocity.is_nan() || l.effort.is_nan() {
            return Err(invalid("NaN velocity or effort"));
        }
        if l.velocity < 0.0 || l.effort < 0.0 {
            return Err(invalid("negative velocity or effort"));
        }
        // Zero reads as "not given": urdf-rs gives zeros for a <limit> left out.
        limits.velocity = if l.velocity > 0.0 {
            l.velocity
        } else {
            f64::INFINITY
        };
        limits.effort = if l.effort > 0.0 {
            l.effort
        } else {
            f64::INFINITY
        };
        if k != JointKind::Continuous {
            if l.lower.is_nan() || l.upper.is_nan() {
                return Err(invalid("NaN position limit"));
            }
            if l.lower > l.upper {
                return Err(invalid("lower > upper"));
            }
            if l.lower == 0.0 && l.upper == 0.0 {
                return Err(invalid(
                    "no position limits (lower = upper = 0) on a limited joint",
                ));
            }
            let huge = l.lower.abs() >= settings.continuous_threshold
                || l.upper.abs() >= settings.continuous_threshold;
            if k == JointKind::Revolute && huge {
                kind = Some(JointKind::Continuous);
            } else {
                limits.lower = l.lower;
                limits.upper = l.upper;
            }
        }
    }
    Ok(CheckedJoint {
        kind,
        origin,
        axis,
        limits,
        parent,
        child,
    })
}

fn unsupported(joint: &str, kind: &'static str) -> ModelError {
    ModelError::UnsupportedJointType {
        joint: joint.to_owned(),
        kind,
    }
}

enum Visit {
    /// Merge `link` into `body` at `body_from_link`.
    Merge {
        link: usize,
        body: BodyId,
        body_from_link: IsometryMatrix3<f64>,
    },
    /// `link` starts a new body, moved by `joint` relative to `parent`.
    NewBody {
        link: usize,
        joint: usize,
        parent: BodyId,
        parent_from_joint: IsometryMatrix3<f64>,
    },
}

fn build(robot: &urdf_rs::Robot, settings: &LoadSettings) -> Result<RobotModel, ModelError> {
    if robot.links.is_empty() {
        return Err(ModelError::NoLinks);
    }
    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateLink(l.name.clone()));
        }
    }
    let mut joint_names: HashMap<&str, usize> = HashMap::new();
    for (i, j) in robot.joints.iter().enumerate() {
        if joint_names.insert(j.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateJoint(j.name.clone()));
        }
    }
    let link_inertias = robot
        .links
        .iter()
        .map(link_inertia)
        .collect::<Result<Vec<_>, _>>()?;
    let checked = robot
        .joints
        .iter()
        .map(|j| check_joint(j, &link_index, settings))
        .collect::<Result<Vec<_>, _>>()?;

    // Tree structure: each link has at most one parent joint and exactly one link has none.
    let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
    for (ji, cj) in checked.iter().enumerate() {
        if let Some(prev) = parent_joint[cj.child] {
            return Err(ModelError::SeveralParents {
                link: robot.links[cj.child].name.clone(),
                first: robot.joints[prev].name.clone(),
                second: robot.joints[ji].name.clone(),
            });
        }
        parent_joint[cj.child] = Some(ji);
        child_joints[cj.parent].push(ji);
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    let root = match roots.as_slice() {
        [] => return Err(ModelError::Cycle(robot.links[0].name.clone())),
        [r] => *r,
        _ => {
            return Err(ModelError::SeveralRoots(
                roots.iter().map(|&l| robot.links[l].name.clone()).collect(),
            ))
        }
    };

    // Depth-first walk from the root (explicit stack: no recursion depth limit on long chains).
    let mut bodies: Vec<Body> = Vec::new();
    let mut joints: Vec<Joint> = Vec::new();
    let mut frames: Vec<Frame> = Vec::new();
    let mut visited = vec![false; robot.links.len()];
    let mut stack = vec![Visit::NewBody {
        link: root,
        joint: usize::MAX,
        parent: BodyId(0),
        parent_from_joint: IsometryMatrix3::identity(),
    }];
    while let Some(visit) = stack.pop() {
        let (link, body, body_from_link) = match visit {
            Visit::Merge {
                link,
                body,
                body_from_link,
            } => (link, body, body_from_link),
            Visit::NewBody {
                link,
                joint,
                parent,
                parent_from_joint,
            } => {
                let id = BodyId(bodies.len());
                let joint_id = if joint == usize::MAX {
                    None
                } else {
                    let cj = &checked[joint];
                    let jid = JointId::new(joints.len());
                    joints.push(Joint {
                        name: robot.joints[joint].name.clone(),
                        kind: cj.kind.unwrap_or(JointKind::Revolute),
                        axis: cj.axis,
                        limits: cj.limits,
                        body: id,
                        parent,
                        parent_from_joint,
                        idx_q: settings.base.nq() + jid.index(),
                        idx_v: settings.base.nv() + jid.index(),
                    });
                    bodies[parent.0].children.push(id);
                    Some(jid)
                };
                bodies.push(Body {
                    name: robot.links[link].name.clone(),
                    parent: joint_id.map(|_| parent),
                    joint: joint_id,
                    inertia: BodyInertia::zero(),
                    children: Vec::new(),
                    subtree_mass: 0.0,
                });
                (link, id, IsometryMatrix3::identity())
            }
        };
        visited[link] = true;
        let inertia = link_inertias[link].transformed(&body_from_link);
        let b = &mut bodies[body.0];
        b.inertia = b.inertia.combined(&inertia);
        frames.push(Frame {
            name: robot.links[link].name.clone(),
            body,
            body_from_frame: body_from_link,
            is_body_frame: b.name == robot.links[link].name,
            link_mass: link_inertias[link].mass,
        });
        for &ji in child_joints[link].iter().rev() {
            let cj = &checked[ji];
            let placement = body_from_link * cj.origin;
            stack.push(match cj.kind {
                None => Visit::Merge {
                    link: cj.child,
                    body,
                    body_from_link: placement,
                },
                Some(_) => Visit::NewBody {
                    link: cj.child,
                    joint: ji,
                    parent: body,
                    parent_from_joint: placement,
                },
            });
        }
    }
    if let Some(l) = visited.iter().position(|v| !v) {
        return Err(ModelError::Cycle(robot.links[l].name.clone()));
    }
    for i in (0..bodies.len()).rev() {
        let m = bodies[i].inertia.mass + bodies[i].subtree_mass;
        bodies[i].subtree_mass = m;
        if let Some(p) = bodies[i].parent {
            bodies[p.0].subtree_mass += m;
        }
    }
    let total_mass = bodies[0].subtree_mass;
    Ok(RobotModel {
        name: robot.name.clone(),
        base: settings.base,
        bodies,
        joints,
        frames,
        total_mass,
    })
}
