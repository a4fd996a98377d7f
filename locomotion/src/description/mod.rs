//! What the controller must know about a robot beyond its URDF: which joints steer and spin each
//! wheel, the wheel size, the nominal stance $\mathbf L_i$ (paper Eq. 6) and the upper-body posture
//! (paper Table I).
//!
//! A [`RobotDescription`] is plain data (deserialisable from TOML with the `serde` feature; Pholus's
//! ships as `robot/urdf/pholus.toml` next to its URDF). [`RobotDescription::resolve`] checks it against
//! a [`Kinematics`] model and turns names into indices once, at set-up: the result,
//! [`ResolvedDescription`], is what the planner, the MPC and the whole-body IK are built from.

mod resolve;

pub use resolve::{DescriptionError, ResolvedDescription, ResolvedLeg, ResolvedPostureJoint};

/// A robot's description for the controller.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct RobotDescription {
    /// The robot's name, for messages (e.g. `"pholus"`).
    pub name: String,
    /// The URDF file, relative to the description file (read by front ends, not by the core).
    #[cfg_attr(feature = "serde", serde(default))]
    pub urdf: String,
    /// The floating-base frame whose orientation the pelvis task regulates (paper Table I).
    pub pelvis_frame: String,
    /// Wheel geometry, shared by all legs.
    pub wheel: WheelDescription,
    /// The legs, in the planner's leg order (for Pholus LF, RF, LH, RH as in paper Fig. 1).
    pub legs: Vec<LegDescription>,
    /// The upper-body joints and their reference positions (paper Table I, "maintain upper body
    /// posture").
    #[cfg_attr(feature = "serde", serde(default))]
    pub upper_body: Vec<PostureJoint>,
    /// The home posture: joint positions (rad) of the nominal stance; joints not listed are 0.
    #[cfg_attr(feature = "serde", serde(default))]
    pub home: Vec<PostureJoint>,
    /// Leg-lift sequence of the periodic gaits, by leg name (for Pholus LF → RH → RF → LH, paper
    /// Sec. II-A); empty: the leg order.
    #[cfg_attr(feature = "serde", serde(default))]
    pub lift_sequence: Vec<String>,
    /// The frame whose orientation and motion the IMU reports (a URDF link; for Pholus `imu`).
    pub imu_frame: String,
    /// Hardware limits the planner must respect (required, every field).
    pub limits: LocomotionLimits,
}

impl RobotDescription {
    /// The hub frame of leg `leg`: its `hub_frame`, or `<name>_wheel_hub` when that is empty (the
    /// frame [`RobotDescription::add_hub_frames`] adds).
    pub fn hub_frame_name(&self, leg: usize) -> String {
        let l = &self.legs[leg];
        if l.hub_frame.is_empty() {
            format!("{}_wheel_hub", l.name)
        } else {
            l.hub_frame.clone()
        }
    }

    /// Adds to a runtime model the hub frames the description leaves to the wheel joints (legs
    /// with an empty `hub_frame`): each at its wheel joint's origin, on the joint's parent body,
    /// so it turns with the leg but not with the wheel. Set-up only.
    ///
    /// # Errors
    /// [`DescriptionError::UnknownJoint`] if a wheel joint is not in the model;
    /// [`DescriptionError::BadValue`] if the frame's name is taken by a URDF link.
    pub fn add_hub_frames(
        &self,
        model: &mut hylo_robot::RobotModel,
    ) -> Result<(), DescriptionError> {
        for (i, leg) in self.legs.iter().enumerate() {
            if !leg.hub_frame.is_empty() {
                continue;
            }
            let field = format!("legs[{i}].wheel_joint");
            let joint =
                model
                    .joint_id(&leg.wheel_joint)
                    .ok_or_else(|| DescriptionError::UnknownJoint {
                        field: field.clone(),
                        name: leg.wheel_joint.clone(),
                    })?;
            let name = self.hub_frame_name(i);
            model
                .add_joint_frame(&name, joint)
                .map_err(|e| DescriptionError::BadValue {
                    field: format!("legs[{i}].hub_frame"),
                    reason: format!("cannot add the hub frame `{name}`: {e}"),
                })?;
        }
        Ok(())
    }
}

#[cfg(feature = "toml")]
mod file;
#[cfg(feature = "toml")]
pub use file::DescriptionFileError;

/// Hardware facts of a robot that bound what the foot placement planner may ask for.
///
/// Every field is required: a description file without `[limits]`, or with a field missing, is
/// refused (no robot silently gets another robot's limits).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct LocomotionLimits {
    /// $\underline L_{ij}$ of paper Eq. 2: the closest two feet may come (m).
    pub min_foot_distance: f64,
    /// $\bar L_{ij}$ of paper Eq. 2: the farthest two feet may be apart (m).
    pub max_foot_distance: f64,
    /// $\dot r^z_{max}$ of paper Eq. 7: largest vertical foot speed (m/s).
    pub max_vertical_foot_speed: f64,
    /// Highest a foot can be lifted above its supporting surface (m).
    pub max_lift_height: f64,
    /// Fastest the base may drive (m/s).
    pub max_linear_speed: f64,
    /// Fastest the base may turn (rad/s).
    pub max_angular_speed: f64,
    /// Acceleration limit of the virtual centre (m/s²).
    pub max_linear_acceleration: f64,
    /// Yaw acceleration limit of the virtual centre (rad/s²).
    pub max_angular_acceleration: f64,
    /// Deceleration of a stop command or an emergency stop before an obstacle (m/s²).
    pub max_braking_deceleration: f64,
    /// Fastest a wheel may be steered (rad/s; unused by legs without a steering joint).
    pub max_steering_rate: f64,
    /// Speed limit of a foot relative to the virtual centre while the support shape changes during
    /// driving (m/s).
    pub max_stance_speed: f64,
    /// Acceleration limit of that movement (m/s²).
    pub max_stance_acceleration: f64,
}

impl LocomotionLimits {
    /// The limits as (field name, value) pairs, for checks and messages.
    pub fn named(&self) -> [(&'static str, f64); 12] {
        [
            ("limits.min_foot_distance", self.min_foot_distance),
            ("limits.max_foot_distance", self.max_foot_distance),
            (
                "limits.max_vertical_foot_speed",
                self.max_vertical_foot_speed,
            ),
            ("limits.max_lift_height", self.max_lift_height),
            ("limits.max_linear_speed", self.max_linear_speed),
            ("limits.max_angular_speed", self.max_angular_speed),
            (
                "limits.max_linear_acceleration",
                self.max_linear_acceleration,
            ),
            (
                "limits.max_angular_acceleration",
                self.max_angular_acceleration,
            ),
            (
                "limits.max_braking_deceleration",
                self.max_braking_deceleration,
            ),
            ("limits.max_steering_rate", self.max_steering_rate),
            ("limits.max_stance_speed", self.max_stance_speed),
            (
                "limits.max_stance_acceleration",
                self.max_stance_acceleration,
            ),
        ]
    }
}

/// Wheel geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct WheelDescription {
    /// Wheel radius r (m).
    pub radius: f64,
    /// Wheel width (m).
    pub width: f64,
}

/// One leg: its wheel-hub frame, its steering and spinning joints and its nominal foot position.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct LegDescription {
    /// Short leg name (e.g. `"lf"`).
    pub name: String,
    /// The non-spinning frame at the wheel centre, turning with the steering joint. Empty (or
    /// absent): the wheel joint's own frame before its rotation, which the front ends add to a
    /// runtime model as `<name>_wheel_hub` ([`RobotDescription::hub_frame_name`]; URDFs of
    /// commercial robots seldom have a link at the wheel centre).
    #[cfg_attr(feature = "serde", serde(default))]
    pub hub_frame: String,
    /// The joint that steers the wheel (rotation about the leg's vertical axis; ankle yaw on
    /// Pholus). Empty (or absent): the leg has none, its wheel is a **fixed wheel** whose heading
    /// is the body's (Unitree B2-W, Go2-W), and the robot turns by skid steering.
    #[cfg_attr(feature = "serde", serde(default))]
    pub steering_joint: String,
    /// The wheel's spin joint (continuous).
    pub wheel_joint: String,
    /// Nominal ground contact point $\mathbf L_i$ relative to the virtual centre, in the heading frame
    /// (x forward, y left), m (paper Eq. 6). The controller starts the virtual centre at the
    /// pelvis, so these are the wheel centres of the home posture relative to the pelvis (`hylo
    /// inspect --robot FILE` prints both).
    pub nominal_foot: [f64; 2],
}

/// A joint and its reference position.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct PostureJoint {
    /// The joint's name in the URDF.
    pub joint: String,
    /// Its reference position (rad, or m for a prismatic joint).
    #[cfg_attr(feature = "serde", serde(default))]
    pub position: f64,
}
