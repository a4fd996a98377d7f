//! The robot a front end runs: a description file (`robot/urdf/pholus.toml`,
//! `robot/descriptions/*.toml` or the user's) and its URDF, loaded once, at set-up.
//!
//! The description's `urdf` is relative to the description file; a `--urdf` given on the command
//! line overrides it. A URDF with exactly the text Pholus's kinematics were generated from runs on
//! the generated kinematics ([`PholusModel`], the deployment fast path); any other on the runtime
//! model ([`RobotModel`]), with the wheel-hub frames the description leaves to the wheel joints
//! added ([`RobotDescription::add_hub_frames`]).

use hylo_locomotion::description::{ResolvedDescription, RobotDescription};
use hylo_locomotion::footstep::PlannerModel;
use hylo_robot::{Kinematics, PholusModel, RobotModel};
use std::path::{Path, PathBuf};

/// Where a robot comes from.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RobotSpec {
    /// The description file; `None`: Pholus (`robot/urdf/pholus.toml`).
    pub description: Option<PathBuf>,
    /// A URDF overriding the description's `urdf`.
    pub urdf: Option<PathBuf>,
}

/// Why a robot could not be loaded: the file and what is wrong with it.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {message}")]
pub struct RobotError {
    /// The description or URDF file.
    pub file: String,
    /// What is wrong (with the line and field for a parse error of the description).
    pub message: String,
}

/// A loaded robot on kinematics `K`.
#[derive(Clone, Debug)]
pub struct Robot<K> {
    /// The kinematics.
    pub kin: K,
    /// The description as written.
    pub description: RobotDescription,
    /// The description checked against `kin`.
    pub resolved: ResolvedDescription,
    /// The URDF file (the simulator builds its model from it).
    pub urdf: PathBuf,
    /// The description file, for messages.
    pub origin: String,
}

impl<K: Kinematics> Robot<K> {
    /// The planner's model of this robot.
    ///
    /// # Errors
    /// [`RobotError`] naming the description when its figures are inconsistent.
    pub fn planner_model(&self) -> Result<PlannerModel, RobotError> {
        PlannerModel::from_description(&self.resolved).map_err(|e| RobotError {
            file: self.origin.clone(),
            message: e.to_string(),
        })
    }
}

/// A loaded robot: Pholus on its generated kinematics, or any robot on the runtime URDF model.
#[derive(Clone, Debug)]
pub enum AnyRobot {
    /// The generated kinematics (the URDF is Pholus's).
    Generated(Robot<PholusModel>),
    /// The runtime model of the URDF.
    Runtime(Robot<RobotModel>),
}

impl AnyRobot {
    /// The robot's name (the description's).
    pub fn name(&self) -> &str {
        match self {
            AnyRobot::Generated(r) => &r.description.name,
            AnyRobot::Runtime(r) => &r.description.name,
        }
    }

    /// The planner's model of this robot.
    ///
    /// # Errors
    /// As [`Robot::planner_model`].
    pub fn planner_model(&self) -> Result<PlannerModel, RobotError> {
        match self {
            AnyRobot::Generated(r) => r.planner_model(),
            AnyRobot::Runtime(r) => r.planner_model(),
        }
    }
}

/// Pholus's description file in the source tree.
pub fn pholus_description_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("robot/urdf/pholus.toml")
}

/// Loads the robot `spec` names.
///
/// # Errors
/// [`RobotError`] naming the file: an unreadable or malformed description (file, line, field), an
/// unreadable or malformed URDF, or a description that does not fit its URDF.
pub fn load(spec: &RobotSpec) -> Result<AnyRobot, RobotError> {
    let (description, origin, default_urdf) = match &spec.description {
        None => (
            RobotDescription::pholus(),
            "robot/urdf/pholus.toml".to_owned(),
            PathBuf::from(hylo_robot::PHOLUS_URDF_PATH),
        ),
        Some(path) => {
            let d = RobotDescription::from_file(path).map_err(|e| RobotError {
                file: path.display().to_string(),
                message: match e {
                    hylo_locomotion::description::DescriptionFileError::Io { reason, .. } => reason,
                    hylo_locomotion::description::DescriptionFileError::Parse {
                        line,
                        column,
                        message,
                        ..
                    } => format!("line {line}, column {column}: {message}"),
                },
            })?;
            if d.urdf.is_empty() && spec.urdf.is_none() {
                return Err(RobotError {
                    file: path.display().to_string(),
                    message: "no `urdf` file named (and no --urdf given)".to_owned(),
                });
            }
            let urdf = d.urdf_path(path);
            (d, path.display().to_string(), urdf)
        }
    };
    let urdf = spec.urdf.clone().unwrap_or(default_urdf);
    let urdf_file = urdf.display().to_string();
    let text = std::fs::read_to_string(&urdf).map_err(|e| RobotError {
        file: urdf_file.clone(),
        message: format!("{e} (the URDF of {origin})"),
    })?;
    let misfit = |e: hylo_locomotion::description::DescriptionError| RobotError {
        file: origin.clone(),
        message: format!("{e} (in {urdf_file})"),
    };
    if text == hylo_robot::PHOLUS_URDF {
        let resolved = description.resolve(&PholusModel).map_err(misfit)?;
        return Ok(AnyRobot::Generated(Robot {
            kin: PholusModel,
            description,
            resolved,
            urdf,
            origin,
        }));
    }
    let mut kin = RobotModel::from_urdf_str(&text).map_err(|e| RobotError {
        file: urdf_file.clone(),
        message: e.to_string(),
    })?;
    description.add_hub_frames(&mut kin).map_err(misfit)?;
    let resolved = description.resolve(&kin).map_err(misfit)?;
    Ok(AnyRobot::Runtime(Robot {
        kin,
        description,
        resolved,
        urdf,
        origin,
    }))
}

/// Loads Pholus (the project's description and URDF) on the generated kinematics.
///
/// # Errors
/// [`RobotError`] only if the shipped files are broken.
pub fn pholus() -> Result<Robot<PholusModel>, RobotError> {
    match load(&RobotSpec::default())? {
        AnyRobot::Generated(r) => Ok(r),
        AnyRobot::Runtime(r) => Err(RobotError {
            file: r.urdf.display().to_string(),
            message: "is not the URDF the Pholus kinematics were generated from".to_owned(),
        }),
    }
}

/// `path` relative to `base`'s folder unless absolute.
pub fn relative_to(base: &Path, path: &str) -> PathBuf {
    base.parent().unwrap_or_else(|| Path::new("")).join(path)
}
