// @generated from urdf/pholus.urdf (sha256 a8b4e1b8a1b4b3287d3f77f3817cd2c2ab846d3fb17a15a30b296aa282ac083b). Do not edit.
//
// Analytic kinematics of robot 'pholus' (41 joints), frames pelvis, torso, wheel_hub_lf, wheel_hub_rf, wheel_hub_lh, wheel_hub_rh, imu.
// Written by hylo-robot-codegen from robot/build.rs at every build where the URDF or the
// generator changes. Body frames below are joint-aligned (the URDF link frame turned so
// that z is the joint axis); the frames placed for the caller are the URDF ones.
// Snapshot: robot/generated/, refreshed with
// `UPDATE_SNAPSHOTS=1 cargo test -p hylo-robot --test it generated_snapshot`.

use nalgebra::DMatrixViewMut;
/// Name of the robot (URDF `<robot name>`): `pholus`.
pub const ROBOT_NAME: &str = "pholus";
/// Number of configuration coordinates.
pub const NQ: usize = 48;
/// Number of velocity coordinates.
pub const NV: usize = 47;
/// Number of actuated joints.
pub const DOF: usize = 41;
/// Number of frames the generated kinematics place.
pub const NFRAMES: usize = 7;
/// Total mass, kg.
pub const TOTAL_MASS: f64 = 91.99999999999999;
/// Floating or fixed base.
pub const BASE: crate::BaseKind = crate::BaseKind::Floating;
/// The actuated joints, in coordinate order.
pub const JOINTS: [super::GeneratedJoint; DOF] = [
    super::GeneratedJoint {
        name: "hip_yaw_lf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -0.94,
            upper: 2.51,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "pelvis",
        child_body: "hip_lf",
    },
    super::GeneratedJoint {
        name: "hip_pitch_lf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.0,
            upper: 2.0,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "hip_lf",
        child_body: "thigh_lf",
    },
    super::GeneratedJoint {
        name: "knee_pitch_lf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -0.4,
            upper: 2.0,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "thigh_lf",
        child_body: "shank_lf",
    },
    super::GeneratedJoint {
        name: "ankle_pitch_lf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.3,
            upper: 2.3,
            velocity: 8.1,
            effort: 147.0,
        },
        parent_body: "shank_lf",
        child_body: "ankle_lf",
    },
    super::GeneratedJoint {
        name: "ankle_yaw_lf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "ankle_lf",
        child_body: "foot_lf",
    },
    super::GeneratedJoint {
        name: "wheel_lf",
        kind: crate::JointKind::Continuous,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "foot_lf",
        child_body: "wheel_link_lf",
    },
    super::GeneratedJoint {
        name: "hip_yaw_rf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.51,
            upper: 0.94,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "pelvis",
        child_body: "hip_rf",
    },
    super::GeneratedJoint {
        name: "hip_pitch_rf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.0,
            upper: 2.0,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "hip_rf",
        child_body: "thigh_rf",
    },
    super::GeneratedJoint {
        name: "knee_pitch_rf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -0.4,
            upper: 2.0,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "thigh_rf",
        child_body: "shank_rf",
    },
    super::GeneratedJoint {
        name: "ankle_pitch_rf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.3,
            upper: 2.3,
            velocity: 8.1,
            effort: 147.0,
        },
        parent_body: "shank_rf",
        child_body: "ankle_rf",
    },
    super::GeneratedJoint {
        name: "ankle_yaw_rf",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "ankle_rf",
        child_body: "foot_rf",
    },
    super::GeneratedJoint {
        name: "wheel_rf",
        kind: crate::JointKind::Continuous,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "foot_rf",
        child_body: "wheel_link_rf",
    },
    super::GeneratedJoint {
        name: "hip_yaw_lh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.51,
            upper: 0.94,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "pelvis",
        child_body: "hip_lh",
    },
    super::GeneratedJoint {
        name: "hip_pitch_lh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.0,
            upper: 2.0,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "hip_lh",
        child_body: "thigh_lh",
    },
    super::GeneratedJoint {
        name: "knee_pitch_lh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.0,
            upper: 0.4,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "thigh_lh",
        child_body: "shank_lh",
    },
    super::GeneratedJoint {
        name: "ankle_pitch_lh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.3,
            upper: 2.3,
            velocity: 8.1,
            effort: 147.0,
        },
        parent_body: "shank_lh",
        child_body: "ankle_lh",
    },
    super::GeneratedJoint {
        name: "ankle_yaw_lh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "ankle_lh",
        child_body: "foot_lh",
    },
    super::GeneratedJoint {
        name: "wheel_lh",
        kind: crate::JointKind::Continuous,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "foot_lh",
        child_body: "wheel_link_lh",
    },
    super::GeneratedJoint {
        name: "hip_yaw_rh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -0.94,
            upper: 2.51,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "pelvis",
        child_body: "hip_rh",
    },
    super::GeneratedJoint {
        name: "hip_pitch_rh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.0,
            upper: 2.0,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "hip_rh",
        child_body: "thigh_rh",
    },
    super::GeneratedJoint {
        name: "knee_pitch_rh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.0,
            upper: 0.4,
            velocity: 8.8,
            effort: 304.0,
        },
        parent_body: "thigh_rh",
        child_body: "shank_rh",
    },
    super::GeneratedJoint {
        name: "ankle_pitch_rh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.3,
            upper: 2.3,
            velocity: 8.1,
            effort: 147.0,
        },
        parent_body: "shank_rh",
        child_body: "ankle_rh",
    },
    super::GeneratedJoint {
        name: "ankle_yaw_rh",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "ankle_rh",
        child_body: "foot_rh",
    },
    super::GeneratedJoint {
        name: "wheel_rh",
        kind: crate::JointKind::Continuous,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: 20.0,
            effort: 35.0,
        },
        parent_body: "foot_rh",
        child_body: "wheel_link_rh",
    },
    super::GeneratedJoint {
        name: "torso_yaw",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.6,
            upper: 2.6,
            velocity: 5.7,
            effort: 147.0,
        },
        parent_body: "pelvis",
        child_body: "torso",
    },
    super::GeneratedJoint {
        name: "neck_yaw",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -0.785,
            upper: 0.785,
            velocity: 5.7,
            effort: 35.0,
        },
        parent_body: "torso",
        child_body: "neck",
    },
    super::GeneratedJoint {
        name: "neck_pitch",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -0.35,
            upper: 0.785,
            velocity: 5.7,
            effort: 35.0,
        },
        parent_body: "neck",
        child_body: "head",
    },
    super::GeneratedJoint {
        name: "arm_l_1",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.9848077530061847, 0.1736481777010905],
        limits: crate::JointLimits {
            lower: -3.35,
            upper: 1.58,
            velocity: 5.7,
            effort: 147.0,
        },
        parent_body: "torso",
        child_body: "arm_l_1_link",
    },
    super::GeneratedJoint {
        name: "arm_l_2",
        kind: crate::JointKind::Revolute,
        axis: [1.0, 0.0, 0.0],
        limits: crate::JointLimits {
            lower: -0.2,
            upper: 3.2,
            velocity: 5.7,
            effort: 147.0,
        },
        parent_body: "arm_l_1_link",
        child_body: "arm_l_2_link",
    },
    super::GeneratedJoint {
        name: "arm_l_3",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 8.2,
            effort: 147.0,
        },
        parent_body: "arm_l_2_link",
        child_body: "arm_l_3_link",
    },
    super::GeneratedJoint {
        name: "arm_l_4",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.46,
            upper: 0.28,
            velocity: 8.2,
            effort: 147.0,
        },
        parent_body: "arm_l_3_link",
        child_body: "arm_l_4_link",
    },
    super::GeneratedJoint {
        name: "arm_l_5",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 11.6,
            effort: 55.0,
        },
        parent_body: "arm_l_4_link",
        child_body: "arm_l_5_link",
    },
    super::GeneratedJoint {
        name: "arm_l_6",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -1.5,
            upper: 1.5,
            velocity: 11.6,
            effort: 55.0,
        },
        parent_body: "arm_l_5_link",
        child_body: "arm_l_6_link",
    },
    super::GeneratedJoint {
        name: "arm_l_7",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 20.3,
            effort: 27.0,
        },
        parent_body: "arm_l_6_link",
        child_body: "arm_l_7_link",
    },
    super::GeneratedJoint {
        name: "arm_r_1",
        kind: crate::JointKind::Revolute,
        axis: [0.0, -0.9848077530061847, 0.1736481777010905],
        limits: crate::JointLimits {
            lower: -1.58,
            upper: 3.35,
            velocity: 5.7,
            effort: 147.0,
        },
        parent_body: "torso",
        child_body: "arm_r_1_link",
    },
    super::GeneratedJoint {
        name: "arm_r_2",
        kind: crate::JointKind::Revolute,
        axis: [1.0, 0.0, 0.0],
        limits: crate::JointLimits {
            lower: -3.2,
            upper: 0.2,
            velocity: 5.7,
            effort: 147.0,
        },
        parent_body: "arm_r_1_link",
        child_body: "arm_r_2_link",
    },
    super::GeneratedJoint {
        name: "arm_r_3",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 8.2,
            effort: 147.0,
        },
        parent_body: "arm_r_2_link",
        child_body: "arm_r_3_link",
    },
    super::GeneratedJoint {
        name: "arm_r_4",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -2.46,
            upper: 0.28,
            velocity: 8.2,
            effort: 147.0,
        },
        parent_body: "arm_r_3_link",
        child_body: "arm_r_4_link",
    },
    super::GeneratedJoint {
        name: "arm_r_5",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 11.6,
            effort: 55.0,
        },
        parent_body: "arm_r_4_link",
        child_body: "arm_r_5_link",
    },
    super::GeneratedJoint {
        name: "arm_r_6",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 1.0, 0.0],
        limits: crate::JointLimits {
            lower: -1.5,
            upper: 1.5,
            velocity: 11.6,
            effort: 55.0,
        },
        parent_body: "arm_r_5_link",
        child_body: "arm_r_6_link",
    },
    super::GeneratedJoint {
        name: "arm_r_7",
        kind: crate::JointKind::Revolute,
        axis: [0.0, 0.0, 1.0],
        limits: crate::JointLimits {
            lower: -2.55,
            upper: 2.55,
            velocity: 20.3,
            effort: 27.0,
        },
        parent_body: "arm_r_6_link",
        child_body: "arm_r_7_link",
    },
];
/// Mass moved by each joint (its subtree), kg.
pub const SUBTREE_MASS: [f64; DOF] = [
    10.6,
    8.7,
    6.0,
    4.1,
    2.9,
    1.7,
    10.6,
    8.7,
    6.0,
    4.1,
    2.9,
    1.7,
    10.6,
    8.7,
    6.0,
    4.1,
    2.9,
    1.7,
    10.6,
    8.7,
    6.0,
    4.1,
    2.9,
    1.7,
    33.099999999999994,
    2.0,
    1.6,
    9.799999999999999,
    8.2,
    6.699999999999999,
    5.199999999999999,
    4.199999999999999,
    2.6999999999999997,
    1.7999999999999998,
    9.799999999999999,
    8.2,
    6.699999999999999,
    5.199999999999999,
    4.199999999999999,
    2.6999999999999997,
    1.7999999999999998,
];
/// Names of the frames, in `Frame` order.
pub const FRAME_NAMES: [&str; NFRAMES] = [
    "pelvis",
    "torso",
    "wheel_hub_lf",
    "wheel_hub_rf",
    "wheel_hub_lh",
    "wheel_hub_rh",
    "imu",
];
/// The frames the generated kinematics place.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Frame {
    /// Frame `pelvis`.
    Pelvis = 0,
    /// Frame `torso`.
    Torso = 1,
    /// Frame `wheel_hub_lf`.
    WheelHubLf = 2,
    /// Frame `wheel_hub_rf`.
    WheelHubRf = 3,
    /// Frame `wheel_hub_lh`.
    WheelHubLh = 4,
    /// Frame `wheel_hub_rh`.
    WheelHubRh = 5,
    /// Frame `imu`.
    Imu = 6,
}
impl Frame {
    /// Every frame, in index order.
    pub const ALL: [Frame; NFRAMES] = [
        Frame::Pelvis,
        Frame::Torso,
        Frame::WheelHubLf,
        Frame::WheelHubRf,
        Frame::WheelHubLh,
        Frame::WheelHubRh,
        Frame::Imu,
    ];
    /// The frame of that index.
    pub const fn from_index(index: usize) -> Option<Frame> {
        match index {
            0 => Some(Frame::Pelvis),
            1 => Some(Frame::Torso),
            2 => Some(Frame::WheelHubLf),
            3 => Some(Frame::WheelHubRf),
            4 => Some(Frame::WheelHubLh),
            5 => Some(Frame::WheelHubRh),
            6 => Some(Frame::Imu),
            _ => None,
        }
    }
    /// Its index.
    pub const fn index(self) -> usize {
        self as usize
    }
    /// Its URDF link name.
    pub const fn name(self) -> &'static str {
        FRAME_NAMES[self as usize]
    }
}
/// Output of `forward_kinematics` (all world frame; rotations as columns).
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// The configuration (unit quaternion).
    pub q: [f64; NQ],
    /// Rotation of each frame, columns x, y, z.
    pub frame_rotation: [[[f64; 3]; 3]; NFRAMES],
    /// Origin of each frame, m.
    pub frame_position: [[f64; 3]; NFRAMES],
    /// Axis of each joint.
    pub joint_axis: [[f64; 3]; DOF],
    /// Origin of each joint (a point on its axis), m.
    pub joint_origin: [[f64; 3]; DOF],
    /// Sum of m c over the bodies moved by each joint, kg m.
    pub subtree_first_moment: [[f64; 3]; DOF],
    /// Centre of mass, m.
    pub com: [f64; 3],
}
impl State {
    /// All zeros (not a placement; overwritten by `forward_kinematics`).
    pub const ZERO: State = State {
        q: [0.0; NQ],
        frame_rotation: [[[0.0; 3]; 3]; NFRAMES],
        frame_position: [[0.0; 3]; NFRAMES],
        joint_axis: [[0.0; 3]; DOF],
        joint_origin: [[0.0; 3]; DOF],
        subtree_first_moment: [[0.0; 3]; DOF],
        com: [0.0; 3],
    };
}
/// Forward kinematics at `q` (base quaternion of unit norm): frame placements, joint axes
/// and origins, subtree first moments and the centre of mass, written into `s`.
/// Straight-line code: one block per joint, constant transforms folded.
pub fn forward_kinematics(q: &[f64; NQ], s: &mut State) {
    s.q = *q;
    // floating base pelvis: position q[0..3], unit quaternion q[3..7] = (x, y, z, w)
    let [qx, qy, qz, qw] = [q[3], q[4], q[5], q[6]];
    let world_from_pelvis_x = [
        1.0 - 2.0 * (qy * qy + qz * qz),
        2.0 * (qx * qy + qz * qw),
        2.0 * (qx * qz - qy * qw),
    ];
    let world_from_pelvis_y = [
        2.0 * (qx * qy - qz * qw),
        1.0 - 2.0 * (qx * qx + qz * qz),
        2.0 * (qy * qz + qx * qw),
    ];
    let world_from_pelvis_z = [
        2.0 * (qx * qz + qy * qw),
        2.0 * (qy * qz - qx * qw),
        1.0 - 2.0 * (qx * qx + qy * qy),
    ];
    let world_from_pelvis_p = [q[0], q[1], q[2]];
    // hip_yaw_lf: revolute about +z (joint frame), q[7]; moves hip_lf
    let world_from_hip_yaw_lf_p = [
        world_from_pelvis_p[0] + 0.25 * world_from_pelvis_x[0]
            + 0.125 * world_from_pelvis_y[0] - 0.0566 * world_from_pelvis_z[0],
        world_from_pelvis_p[1] + 0.25 * world_from_pelvis_x[1]
            + 0.125 * world_from_pelvis_y[1] - 0.0566 * world_from_pelvis_z[1],
        world_from_pelvis_p[2] + 0.25 * world_from_pelvis_x[2]
            + 0.125 * world_from_pelvis_y[2] - 0.0566 * world_from_pelvis_z[2],
    ];
    s.joint_axis[0] = world_from_pelvis_z;
    s.joint_origin[0] = world_from_hip_yaw_lf_p;
    let (sin_hip_yaw_lf, cos_hip_yaw_lf) = q[7].sin_cos();
    let world_from_hip_lf_x = [
        cos_hip_yaw_lf * world_from_pelvis_x[0]
            + sin_hip_yaw_lf * world_from_pelvis_y[0],
        cos_hip_yaw_lf * world_from_pelvis_x[1]
            + sin_hip_yaw_lf * world_from_pelvis_y[1],
        cos_hip_yaw_lf * world_from_pelvis_x[2] + sin_hip_yaw_lf * world_from_pelvis_y[2],
    ];
    let world_from_hip_lf_y = [
        -sin_hip_yaw_lf * world_from_pelvis_x[0]
            + cos_hip_yaw_lf * world_from_pelvis_y[0],
        -sin_hip_yaw_lf * world_from_pelvis_x[1]
            + cos_hip_yaw_lf * world_from_pelvis_y[1],
        -sin_hip_yaw_lf * world_from_pelvis_x[2]
            + cos_hip_yaw_lf * world_from_pelvis_y[2],
    ];
    // hip_pitch_lf: revolute about +y (joint frame), q[8]; moves thigh_lf
    let world_from_hip_pitch_lf_p = [
        world_from_hip_yaw_lf_p[0] - 0.0625 * world_from_pelvis_z[0],
        world_from_hip_yaw_lf_p[1] - 0.0625 * world_from_pelvis_z[1],
        world_from_hip_yaw_lf_p[2] - 0.0625 * world_from_pelvis_z[2],
    ];
    s.joint_axis[1] = world_from_hip_lf_y;
    s.joint_origin[1] = world_from_hip_pitch_lf_p;
    let (sin_hip_pitch_lf, cos_hip_pitch_lf) = q[8].sin_cos();
    let world_from_thigh_lf_x = [
        cos_hip_pitch_lf * world_from_pelvis_z[0]
            + sin_hip_pitch_lf * world_from_hip_lf_x[0],
        cos_hip_pitch_lf * world_from_pelvis_z[1]
            + sin_hip_pitch_lf * world_from_hip_lf_x[1],
        cos_hip_pitch_lf * world_from_pelvis_z[2]
            + sin_hip_pitch_lf * world_from_hip_lf_x[2],
    ];
    let world_from_thigh_lf_y = [
        -sin_hip_pitch_lf * world_from_pelvis_z[0]
            + cos_hip_pitch_lf * world_from_hip_lf_x[0],
        -sin_hip_pitch_lf * world_from_pelvis_z[1]
            + cos_hip_pitch_lf * world_from_hip_lf_x[1],
        -sin_hip_pitch_lf * world_from_pelvis_z[2]
            + cos_hip_pitch_lf * world_from_hip_lf_x[2],
    ];
    // knee_pitch_lf: revolute about +y (joint frame), q[9]; moves shank_lf
    let world_from_knee_pitch_lf_p = [
        world_from_hip_pitch_lf_p[0] - 0.29619298987241555 * world_from_thigh_lf_x[0]
            + 0.04764150239485662 * world_from_thigh_lf_y[0],
        world_from_hip_pitch_lf_p[1] - 0.29619298987241555 * world_from_thigh_lf_x[1]
            + 0.04764150239485662 * world_from_thigh_lf_y[1],
        world_from_hip_pitch_lf_p[2] - 0.29619298987241555 * world_from_thigh_lf_x[2]
            + 0.04764150239485662 * world_from_thigh_lf_y[2],
    ];
    s.joint_axis[2] = world_from_hip_lf_y;
    s.joint_origin[2] = world_from_knee_pitch_lf_p;
    let (sin_knee_pitch_lf, cos_knee_pitch_lf) = q[9].sin_cos();
    let world_from_shank_lf_x = [
        cos_knee_pitch_lf * world_from_thigh_lf_x[0]
            + sin_knee_pitch_lf * world_from_thigh_lf_y[0],
        cos_knee_pitch_lf * world_from_thigh_lf_x[1]
            + sin_knee_pitch_lf * world_from_thigh_lf_y[1],
        cos_knee_pitch_lf * world_from_thigh_lf_x[2]
            + sin_knee_pitch_lf * world_from_thigh_lf_y[2],
    ];
    let world_from_shank_lf_y = [
        -sin_knee_pitch_lf * world_from_thigh_lf_x[0]
            + cos_knee_pitch_lf * world_from_thigh_lf_y[0],
        -sin_knee_pitch_lf * world_from_thigh_lf_x[1]
            + cos_knee_pitch_lf * world_from_thigh_lf_y[1],
        -sin_knee_pitch_lf * world_from_thigh_lf_x[2]
            + cos_knee_pitch_lf * world_from_thigh_lf_y[2],
    ];
    // ankle_pitch_lf: revolute about +y (joint frame), q[10]; moves ankle_lf
    let world_from_ankle_pitch_lf_p = [
        world_from_knee_pitch_lf_p[0] - 0.19424285637084815 * world_from_shank_lf_x[0]
            - 0.04764150237864101 * world_from_shank_lf_y[0]
            + 0.097 * world_from_hip_lf_y[0],
        world_from_knee_pitch_lf_p[1] - 0.19424285637084815 * world_from_shank_lf_x[1]
            - 0.04764150237864101 * world_from_shank_lf_y[1]
            + 0.097 * world_from_hip_lf_y[1],
        world_from_knee_pitch_lf_p[2] - 0.19424285637084815 * world_from_shank_lf_x[2]
            - 0.04764150237864101 * world_from_shank_lf_y[2]
            + 0.097 * world_from_hip_lf_y[2],
    ];
    s.joint_axis[3] = world_from_hip_lf_y;
    s.joint_origin[3] = world_from_ankle_pitch_lf_p;
    let (sin_ankle_pitch_lf, cos_ankle_pitch_lf) = q[10].sin_cos();
    let world_from_ankle_lf_x = [
        cos_ankle_pitch_lf * world_from_shank_lf_x[0]
            + sin_ankle_pitch_lf * world_from_shank_lf_y[0],
        cos_ankle_pitch_lf * world_from_shank_lf_x[1]
            + sin_ankle_pitch_lf * world_from_shank_lf_y[1],
        cos_ankle_pitch_lf * world_from_shank_lf_x[2]
            + sin_ankle_pitch_lf * world_from_shank_lf_y[2],
    ];
    let world_from_ankle_lf_y = [
        -sin_ankle_pitch_lf * world_from_shank_lf_x[0]
            + cos_ankle_pitch_lf * world_from_shank_lf_y[0],
        -sin_ankle_pitch_lf * world_from_shank_lf_x[1]
            + cos_ankle_pitch_lf * world_from_shank_lf_y[1],
        -sin_ankle_pitch_lf * world_from_shank_lf_x[2]
            + cos_ankle_pitch_lf * world_from_shank_lf_y[2],
    ];
    // ankle_yaw_lf: revolute about +z (joint frame), q[11]; moves foot_lf
    s.joint_axis[4] = world_from_ankle_lf_x;
    s.joint_origin[4] = world_from_ankle_pitch_lf_p;
    let (sin_ankle_yaw_lf, cos_ankle_yaw_lf) = q[11].sin_cos();
    let world_from_foot_lf_x = [
        cos_ankle_yaw_lf * world_from_ankle_lf_y[0]
            + sin_ankle_yaw_lf * world_from_hip_lf_y[0],
        cos_ankle_yaw_lf * world_from_ankle_lf_y[1]
            + sin_ankle_yaw_lf * world_from_hip_lf_y[1],
        cos_ankle_yaw_lf * world_from_ankle_lf_y[2]
            + sin_ankle_yaw_lf * world_from_hip_lf_y[2],
    ];
    let world_from_foot_lf_y = [
        -sin_ankle_yaw_lf * world_from_ankle_lf_y[0]
            + cos_ankle_yaw_lf * world_from_hip_lf_y[0],
        -sin_ankle_yaw_lf * world_from_ankle_lf_y[1]
            + cos_ankle_yaw_lf * world_from_hip_lf_y[1],
        -sin_ankle_yaw_lf * world_from_ankle_lf_y[2]
            + cos_ankle_yaw_lf * world_from_hip_lf_y[2],
    ];
    // wheel_lf: continuous about +y (joint frame), q[12]; moves wheel_link_lf
    let world_from_wheel_lf_p = [
        world_from_ankle_pitch_lf_p[0] - 0.2374 * world_from_ankle_lf_x[0],
        world_from_ankle_pitch_lf_p[1] - 0.2374 * world_from_ankle_lf_x[1],
        world_from_ankle_pitch_lf_p[2] - 0.2374 * world_from_ankle_lf_x[2],
    ];
    s.joint_axis[5] = world_from_foot_lf_y;
    s.joint_origin[5] = world_from_wheel_lf_p;
    // hip_yaw_rf: revolute about +z (joint frame), q[13]; moves hip_rf
    let world_from_hip_yaw_rf_p = [
        world_from_pelvis_p[0] + 0.25 * world_from_pelvis_x[0]
            - 0.125 * world_from_pelvis_y[0] - 0.0566 * world_from_pelvis_z[0],
        world_from_pelvis_p[1] + 0.25 * world_from_pelvis_x[1]
            - 0.125 * world_from_pelvis_y[1] - 0.0566 * world_from_pelvis_z[1],
        world_from_pelvis_p[2] + 0.25 * world_from_pelvis_x[2]
            - 0.125 * world_from_pelvis_y[2] - 0.0566 * world_from_pelvis_z[2],
    ];
    s.joint_axis[6] = world_from_pelvis_z;
    s.joint_origin[6] = world_from_hip_yaw_rf_p;
    let (sin_hip_yaw_rf, cos_hip_yaw_rf) = q[13].sin_cos();
    let world_from_hip_rf_x = [
        cos_hip_yaw_rf * world_from_pelvis_x[0]
            + sin_hip_yaw_rf * world_from_pelvis_y[0],
        cos_hip_yaw_rf * world_from_pelvis_x[1]
            + sin_hip_yaw_rf * world_from_pelvis_y[1],
        cos_hip_yaw_rf * world_from_pelvis_x[2] + sin_hip_yaw_rf * world_from_pelvis_y[2],
    ];
    let world_from_hip_rf_y = [
        -sin_hip_yaw_rf * world_from_pelvis_x[0]
            + cos_hip_yaw_rf * world_from_pelvis_y[0],
        -sin_hip_yaw_rf * world_from_pelvis_x[1]
            + cos_hip_yaw_rf * world_from_pelvis_y[1],
        -sin_hip_yaw_rf * world_from_pelvis_x[2]
            + cos_hip_yaw_rf * world_from_pelvis_y[2],
    ];
    // hip_pitch_rf: revolute about +y (joint frame), q[14]; moves thigh_rf
    let world_from_hip_pitch_rf_p = [
        world_from_hip_yaw_rf_p[0] - 0.0625 * world_from_pelvis_z[0],
        world_from_hip_yaw_rf_p[1] - 0.0625 * world_from_pelvis_z[1],
        world_from_hip_yaw_rf_p[2] - 0.0625 * world_from_pelvis_z[2],
    ];
    s.joint_axis[7] = world_from_hip_rf_y;
    s.joint_origin[7] = world_from_hip_pitch_rf_p;
    let (sin_hip_pitch_rf, cos_hip_pitch_rf) = q[14].sin_cos();
    let world_from_thigh_rf_x = [
        cos_hip_pitch_rf * world_from_pelvis_z[0]
            + sin_hip_pitch_rf * world_from_hip_rf_x[0],
        cos_hip_pitch_rf * world_from_pelvis_z[1]
            + sin_hip_pitch_rf * world_from_hip_rf_x[1],
        cos_hip_pitch_rf * world_from_pelvis_z[2]
            + sin_hip_pitch_rf * world_from_hip_rf_x[2],
    ];
    let world_from_thigh_rf_y = [
        -sin_hip_pitch_rf * world_from_pelvis_z[0]
            + cos_hip_pitch_rf * world_from_hip_rf_x[0],
        -sin_hip_pitch_rf * world_from_pelvis_z[1]
            + cos_hip_pitch_rf * world_from_hip_rf_x[1],
        -sin_hip_pitch_rf * world_from_pelvis_z[2]
            + cos_hip_pitch_rf * world_from_hip_rf_x[2],
    ];
    // knee_pitch_rf: revolute about +y (joint frame), q[15]; moves shank_rf
    let world_from_knee_pitch_rf_p = [
        world_from_hip_pitch_rf_p[0] - 0.29619298987241555 * world_from_thigh_rf_x[0]
            + 0.04764150239485662 * world_from_thigh_rf_y[0],
        world_from_hip_pitch_rf_p[1] - 0.29619298987241555 * world_from_thigh_rf_x[1]
            + 0.04764150239485662 * world_from_thigh_rf_y[1],
        world_from_hip_pitch_rf_p[2] - 0.29619298987241555 * world_from_thigh_rf_x[2]
            + 0.04764150239485662 * world_from_thigh_rf_y[2],
    ];
    s.joint_axis[8] = world_from_hip_rf_y;
    s.joint_origin[8] = world_from_knee_pitch_rf_p;
    let (sin_knee_pitch_rf, cos_knee_pitch_rf) = q[15].sin_cos();
    let world_from_shank_rf_x = [
        cos_knee_pitch_rf * world_from_thigh_rf_x[0]
            + sin_knee_pitch_rf * world_from_thigh_rf_y[0],
        cos_knee_pitch_rf * world_from_thigh_rf_x[1]
            + sin_knee_pitch_rf * world_from_thigh_rf_y[1],
        cos_knee_pitch_rf * world_from_thigh_rf_x[2]
            + sin_knee_pitch_rf * world_from_thigh_rf_y[2],
    ];
    let world_from_shank_rf_y = [
        -sin_knee_pitch_rf * world_from_thigh_rf_x[0]
            + cos_knee_pitch_rf * world_from_thigh_rf_y[0],
        -sin_knee_pitch_rf * world_from_thigh_rf_x[1]
            + cos_knee_pitch_rf * world_from_thigh_rf_y[1],
        -sin_knee_pitch_rf * world_from_thigh_rf_x[2]
            + cos_knee_pitch_rf * world_from_thigh_rf_y[2],
    ];
    // ankle_pitch_rf: revolute about +y (joint frame), q[16]; moves ankle_rf
    let world_from_ankle_pitch_rf_p = [
        world_from_knee_pitch_rf_p[0] - 0.19424285637084815 * world_from_shank_rf_x[0]
            - 0.04764150237864101 * world_from_shank_rf_y[0]
            - 0.097 * world_from_hip_rf_y[0],
        world_from_knee_pitch_rf_p[1] - 0.19424285637084815 * world_from_shank_rf_x[1]
            - 0.04764150237864101 * world_from_shank_rf_y[1]
            - 0.097 * world_from_hip_rf_y[1],
        world_from_knee_pitch_rf_p[2] - 0.19424285637084815 * world_from_shank_rf_x[2]
            - 0.04764150237864101 * world_from_shank_rf_y[2]
            - 0.097 * world_from_hip_rf_y[2],
    ];
    s.joint_axis[9] = world_from_hip_rf_y;
    s.joint_origin[9] = world_from_ankle_pitch_rf_p;
    let (sin_ankle_pitch_rf, cos_ankle_pitch_rf) = q[16].sin_cos();
    let world_from_ankle_rf_x = [
        cos_ankle_pitch_rf * world_from_shank_rf_x[0]
            + sin_ankle_pitch_rf * world_from_shank_rf_y[0],
        cos_ankle_pitch_rf * world_from_shank_rf_x[1]
            + sin_ankle_pitch_rf * world_from_shank_rf_y[1],
        cos_ankle_pitch_rf * world_from_shank_rf_x[2]
            + sin_ankle_pitch_rf * world_from_shank_rf_y[2],
    ];
    let world_from_ankle_rf_y = [
        -sin_ankle_pitch_rf * world_from_shank_rf_x[0]
            + cos_ankle_pitch_rf * world_from_shank_rf_y[0],
        -sin_ankle_pitch_rf * world_from_shank_rf_x[1]
            + cos_ankle_pitch_rf * world_from_shank_rf_y[1],
        -sin_ankle_pitch_rf * world_from_shank_rf_x[2]
            + cos_ankle_pitch_rf * world_from_shank_rf_y[2],
    ];
    // ankle_yaw_rf: revolute about +z (joint frame), q[17]; moves foot_rf
    s.joint_axis[10] = world_from_ankle_rf_x;
    s.joint_origin[10] = world_from_ankle_pitch_rf_p;
    let (sin_ankle_yaw_rf, cos_ankle_yaw_rf) = q[17].sin_cos();
    let world_from_foot_rf_x = [
        cos_ankle_yaw_rf * world_from_ankle_rf_y[0]
            + sin_ankle_yaw_rf * world_from_hip_rf_y[0],
        cos_ankle_yaw_rf * world_from_ankle_rf_y[1]
            + sin_ankle_yaw_rf * world_from_hip_rf_y[1],
        cos_ankle_yaw_rf * world_from_ankle_rf_y[2]
            + sin_ankle_yaw_rf * world_from_hip_rf_y[2],
    ];
    let world_from_foot_rf_y = [
        -sin_ankle_yaw_rf * world_from_ankle_rf_y[0]
            + cos_ankle_yaw_rf * world_from_hip_rf_y[0],
        -sin_ankle_yaw_rf * world_from_ankle_rf_y[1]
            + cos_ankle_yaw_rf * world_from_hip_rf_y[1],
        -sin_ankle_yaw_rf * world_from_ankle_rf_y[2]
            + cos_ankle_yaw_rf * world_from_hip_rf_y[2],
    ];
    // wheel_rf: continuous about +y (joint frame), q[18]; moves wheel_link_rf
    let world_from_wheel_rf_p = [
        world_from_ankle_pitch_rf_p[0] - 0.2374 * world_from_ankle_rf_x[0],
        world_from_ankle_pitch_rf_p[1] - 0.2374 * world_from_ankle_rf_x[1],
        world_from_ankle_pitch_rf_p[2] - 0.2374 * world_from_ankle_rf_x[2],
    ];
    s.joint_axis[11] = world_from_foot_rf_y;
    s.joint_origin[11] = world_from_wheel_rf_p;
    // hip_yaw_lh: revolute about +z (joint frame), q[19]; moves hip_lh
    let world_from_hip_yaw_lh_p = [
        world_from_pelvis_p[0] - 0.25 * world_from_pelvis_x[0]
            + 0.125 * world_from_pelvis_y[0] - 0.0566 * world_from_pelvis_z[0],
        world_from_pelvis_p[1] - 0.25 * world_from_pelvis_x[1]
            + 0.125 * world_from_pelvis_y[1] - 0.0566 * world_from_pelvis_z[1],
        world_from_pelvis_p[2] - 0.25 * world_from_pelvis_x[2]
            + 0.125 * world_from_pelvis_y[2] - 0.0566 * world_from_pelvis_z[2],
    ];
    s.joint_axis[12] = world_from_pelvis_z;
    s.joint_origin[12] = world_from_hip_yaw_lh_p;
    let (sin_hip_yaw_lh, cos_hip_yaw_lh) = q[19].sin_cos();
    let world_from_hip_lh_x = [
        cos_hip_yaw_lh * world_from_pelvis_x[0]
            + sin_hip_yaw_lh * world_from_pelvis_y[0],
        cos_hip_yaw_lh * world_from_pelvis_x[1]
            + sin_hip_yaw_lh * world_from_pelvis_y[1],
        cos_hip_yaw_lh * world_from_pelvis_x[2] + sin_hip_yaw_lh * world_from_pelvis_y[2],
    ];
    let world_from_hip_lh_y = [
        -sin_hip_yaw_lh * world_from_pelvis_x[0]
            + cos_hip_yaw_lh * world_from_pelvis_y[0],
        -sin_hip_yaw_lh * world_from_pelvis_x[1]
            + cos_hip_yaw_lh * world_from_pelvis_y[1],
        -sin_hip_yaw_lh * world_from_pelvis_x[2]
            + cos_hip_yaw_lh * world_from_pelvis_y[2],
    ];
    // hip_pitch_lh: revolute about +y (joint frame), q[20]; moves thigh_lh
    let world_from_hip_pitch_lh_p = [
        world_from_hip_yaw_lh_p[0] - 0.0625 * world_from_pelvis_z[0],
        world_from_hip_yaw_lh_p[1] - 0.0625 * world_from_pelvis_z[1],
        world_from_hip_yaw_lh_p[2] - 0.0625 * world_from_pelvis_z[2],
    ];
    s.joint_axis[13] = world_from_hip_lh_y;
    s.joint_origin[13] = world_from_hip_pitch_lh_p;
    let (sin_hip_pitch_lh, cos_hip_pitch_lh) = q[20].sin_cos();
    let world_from_thigh_lh_x = [
        cos_hip_pitch_lh * world_from_pelvis_z[0]
            + sin_hip_pitch_lh * world_from_hip_lh_x[0],
        cos_hip_pitch_lh * world_from_pelvis_z[1]
            + sin_hip_pitch_lh * world_from_hip_lh_x[1],
        cos_hip_pitch_lh * world_from_pelvis_z[2]
            + sin_hip_pitch_lh * world_from_hip_lh_x[2],
    ];
    let world_from_thigh_lh_y = [
        -sin_hip_pitch_lh * world_from_pelvis_z[0]
            + cos_hip_pitch_lh * world_from_hip_lh_x[0],
        -sin_hip_pitch_lh * world_from_pelvis_z[1]
            + cos_hip_pitch_lh * world_from_hip_lh_x[1],
        -sin_hip_pitch_lh * world_from_pelvis_z[2]
            + cos_hip_pitch_lh * world_from_hip_lh_x[2],
    ];
    // knee_pitch_lh: revolute about +y (joint frame), q[21]; moves shank_lh
    let world_from_knee_pitch_lh_p = [
        world_from_hip_pitch_lh_p[0] - 0.29619298987241555 * world_from_thigh_lh_x[0]
            - 0.04764150239485662 * world_from_thigh_lh_y[0],
        world_from_hip_pitch_lh_p[1] - 0.29619298987241555 * world_from_thigh_lh_x[1]
            - 0.04764150239485662 * world_from_thigh_lh_y[1],
        world_from_hip_pitch_lh_p[2] - 0.29619298987241555 * world_from_thigh_lh_x[2]
            - 0.04764150239485662 * world_from_thigh_lh_y[2],
    ];
    s.joint_axis[14] = world_from_hip_lh_y;
    s.joint_origin[14] = world_from_knee_pitch_lh_p;
    let (sin_knee_pitch_lh, cos_knee_pitch_lh) = q[21].sin_cos();
    let world_from_shank_lh_x = [
        cos_knee_pitch_lh * world_from_thigh_lh_x[0]
            + sin_knee_pitch_lh * world_from_thigh_lh_y[0],
        cos_knee_pitch_lh * world_from_thigh_lh_x[1]
            + sin_knee_pitch_lh * world_from_thigh_lh_y[1],
        cos_knee_pitch_lh * world_from_thigh_lh_x[2]
            + sin_knee_pitch_lh * world_from_thigh_lh_y[2],
    ];
    let world_from_shank_lh_y = [
        -sin_knee_pitch_lh * world_from_thigh_lh_x[0]
            + cos_knee_pitch_lh * world_from_thigh_lh_y[0],
        -sin_knee_pitch_lh * world_from_thigh_lh_x[1]
            + cos_knee_pitch_lh * world_from_thigh_lh_y[1],
        -sin_knee_pitch_lh * world_from_thigh_lh_x[2]
            + cos_knee_pitch_lh * world_from_thigh_lh_y[2],
    ];
    // ankle_pitch_lh: revolute about +y (joint frame), q[22]; moves ankle_lh
    let world_from_ankle_pitch_lh_p = [
        world_from_knee_pitch_lh_p[0] - 0.19424285637084815 * world_from_shank_lh_x[0]
            + 0.04764150237864101 * world_from_shank_lh_y[0]
            + 0.097 * world_from_hip_lh_y[0],
        world_from_knee_pitch_lh_p[1] - 0.19424285637084815 * world_from_shank_lh_x[1]
            + 0.04764150237864101 * world_from_shank_lh_y[1]
            + 0.097 * world_from_hip_lh_y[1],
        world_from_knee_pitch_lh_p[2] - 0.19424285637084815 * world_from_shank_lh_x[2]
            + 0.04764150237864101 * world_from_shank_lh_y[2]
            + 0.097 * world_from_hip_lh_y[2],
    ];
    s.joint_axis[15] = world_from_hip_lh_y;
    s.joint_origin[15] = world_from_ankle_pitch_lh_p;
    let (sin_ankle_pitch_lh, cos_ankle_pitch_lh) = q[22].sin_cos();
    let world_from_ankle_lh_x = [
        cos_ankle_pitch_lh * world_from_shank_lh_x[0]
            + sin_ankle_pitch_lh * world_from_shank_lh_y[0],
        cos_ankle_pitch_lh * world_from_shank_lh_x[1]
            + sin_ankle_pitch_lh * world_from_shank_lh_y[1],
        cos_ankle_pitch_lh * world_from_shank_lh_x[2]
            + sin_ankle_pitch_lh * world_from_shank_lh_y[2],
    ];
    let world_from_ankle_lh_y = [
        -sin_ankle_pitch_lh * world_from_shank_lh_x[0]
            + cos_ankle_pitch_lh * world_from_shank_lh_y[0],
        -sin_ankle_pitch_lh * world_from_shank_lh_x[1]
            + cos_ankle_pitch_lh * world_from_shank_lh_y[1],
        -sin_ankle_pitch_lh * world_from_shank_lh_x[2]
            + cos_ankle_pitch_lh * world_from_shank_lh_y[2],
    ];
    // ankle_yaw_lh: revolute about +z (joint frame), q[23]; moves foot_lh
    s.joint_axis[16] = world_from_ankle_lh_x;
    s.joint_origin[16] = world_from_ankle_pitch_lh_p;
    let (sin_ankle_yaw_lh, cos_ankle_yaw_lh) = q[23].sin_cos();
    let world_from_foot_lh_x = [
        cos_ankle_yaw_lh * world_from_ankle_lh_y[0]
            + sin_ankle_yaw_lh * world_from_hip_lh_y[0],
        cos_ankle_yaw_lh * world_from_ankle_lh_y[1]
            + sin_ankle_yaw_lh * world_from_hip_lh_y[1],
        cos_ankle_yaw_lh * world_from_ankle_lh_y[2]
            + sin_ankle_yaw_lh * world_from_hip_lh_y[2],
    ];
    let world_from_foot_lh_y = [
        -sin_ankle_yaw_lh * world_from_ankle_lh_y[0]
            + cos_ankle_yaw_lh * world_from_hip_lh_y[0],
        -sin_ankle_yaw_lh * world_from_ankle_lh_y[1]
            + cos_ankle_yaw_lh * world_from_hip_lh_y[1],
        -sin_ankle_yaw_lh * world_from_ankle_lh_y[2]
            + cos_ankle_yaw_lh * world_from_hip_lh_y[2],
    ];
    // wheel_lh: continuous about +y (joint frame), q[24]; moves wheel_link_lh
    let world_from_wheel_lh_p = [
        world_from_ankle_pitch_lh_p[0] - 0.2374 * world_from_ankle_lh_x[0],
        world_from_ankle_pitch_lh_p[1] - 0.2374 * world_from_ankle_lh_x[1],
        world_from_ankle_pitch_lh_p[2] - 0.2374 * world_from_ankle_lh_x[2],
    ];
    s.joint_axis[17] = world_from_foot_lh_y;
    s.joint_origin[17] = world_from_wheel_lh_p;
    // hip_yaw_rh: revolute about +z (joint frame), q[25]; moves hip_rh
    let world_from_hip_yaw_rh_p = [
        world_from_pelvis_p[0] - 0.25 * world_from_pelvis_x[0]
            - 0.125 * world_from_pelvis_y[0] - 0.0566 * world_from_pelvis_z[0],
        world_from_pelvis_p[1] - 0.25 * world_from_pelvis_x[1]
            - 0.125 * world_from_pelvis_y[1] - 0.0566 * world_from_pelvis_z[1],
        world_from_pelvis_p[2] - 0.25 * world_from_pelvis_x[2]
            - 0.125 * world_from_pelvis_y[2] - 0.0566 * world_from_pelvis_z[2],
    ];
    s.joint_axis[18] = world_from_pelvis_z;
    s.joint_origin[18] = world_from_hip_yaw_rh_p;
    let (sin_hip_yaw_rh, cos_hip_yaw_rh) = q[25].sin_cos();
    let world_from_hip_rh_x = [
        cos_hip_yaw_rh * world_from_pelvis_x[0]
            + sin_hip_yaw_rh * world_from_pelvis_y[0],
        cos_hip_yaw_rh * world_from_pelvis_x[1]
            + sin_hip_yaw_rh * world_from_pelvis_y[1],
        cos_hip_yaw_rh * world_from_pelvis_x[2] + sin_hip_yaw_rh * world_from_pelvis_y[2],
    ];
    let world_from_hip_rh_y = [
        -sin_hip_yaw_rh * world_from_pelvis_x[0]
            + cos_hip_yaw_rh * world_from_pelvis_y[0],
        -sin_hip_yaw_rh * world_from_pelvis_x[1]
            + cos_hip_yaw_rh * world_from_pelvis_y[1],
        -sin_hip_yaw_rh * world_from_pelvis_x[2]
            + cos_hip_yaw_rh * world_from_pelvis_y[2],
    ];
    // hip_pitch_rh: revolute about +y (joint frame), q[26]; moves thigh_rh
    let world_from_hip_pitch_rh_p = [
        world_from_hip_yaw_rh_p[0] - 0.0625 * world_from_pelvis_z[0],
        world_from_hip_yaw_rh_p[1] - 0.0625 * world_from_pelvis_z[1],
        world_from_hip_yaw_rh_p[2] - 0.0625 * world_from_pelvis_z[2],
    ];
    s.joint_axis[19] = world_from_hip_rh_y;
    s.joint_origin[19] = world_from_hip_pitch_rh_p;
    let (sin_hip_pitch_rh, cos_hip_pitch_rh) = q[26].sin_cos();
    let world_from_thigh_rh_x = [
        cos_hip_pitch_rh * world_from_pelvis_z[0]
            + sin_hip_pitch_rh * world_from_hip_rh_x[0],
        cos_hip_pitch_rh * world_from_pelvis_z[1]
            + sin_hip_pitch_rh * world_from_hip_rh_x[1],
        cos_hip_pitch_rh * world_from_pelvis_z[2]
            + sin_hip_pitch_rh * world_from_hip_rh_x[2],
    ];
    let world_from_thigh_rh_y = [
        -sin_hip_pitch_rh * world_from_pelvis_z[0]
            + cos_hip_pitch_rh * world_from_hip_rh_x[0],
        -sin_hip_pitch_rh * world_from_pelvis_z[1]
            + cos_hip_pitch_rh * world_from_hip_rh_x[1],
        -sin_hip_pitch_rh * world_from_pelvis_z[2]
            + cos_hip_pitch_rh * world_from_hip_rh_x[2],
    ];
    // knee_pitch_rh: revolute about +y (joint frame), q[27]; moves shank_rh
    let world_from_knee_pitch_rh_p = [
        world_from_hip_pitch_rh_p[0] - 0.29619298987241555 * world_from_thigh_rh_x[0]
            - 0.04764150239485662 * world_from_thigh_rh_y[0],
        world_from_hip_pitch_rh_p[1] - 0.29619298987241555 * world_from_thigh_rh_x[1]
            - 0.04764150239485662 * world_from_thigh_rh_y[1],
        world_from_hip_pitch_rh_p[2] - 0.29619298987241555 * world_from_thigh_rh_x[2]
            - 0.04764150239485662 * world_from_thigh_rh_y[2],
    ];
    s.joint_axis[20] = world_from_hip_rh_y;
    s.joint_origin[20] = world_from_knee_pitch_rh_p;
    let (sin_knee_pitch_rh, cos_knee_pitch_rh) = q[27].sin_cos();
    let world_from_shank_rh_x = [
        cos_knee_pitch_rh * world_from_thigh_rh_x[0]
            + sin_knee_pitch_rh * world_from_thigh_rh_y[0],
        cos_knee_pitch_rh * world_from_thigh_rh_x[1]
            + sin_knee_pitch_rh * world_from_thigh_rh_y[1],
        cos_knee_pitch_rh * world_from_thigh_rh_x[2]
            + sin_knee_pitch_rh * world_from_thigh_rh_y[2],
    ];
    let world_from_shank_rh_y = [
        -sin_knee_pitch_rh * world_from_thigh_rh_x[0]
            + cos_knee_pitch_rh * world_from_thigh_rh_y[0],
        -sin_knee_pitch_rh * world_from_thigh_rh_x[1]
            + cos_knee_pitch_rh * world_from_thigh_rh_y[1],
        -sin_knee_pitch_rh * world_from_thigh_rh_x[2]
            + cos_knee_pitch_rh * world_from_thigh_rh_y[2],
    ];
    // ankle_pitch_rh: revolute about +y (joint frame), q[28]; moves ankle_rh
    let world_from_ankle_pitch_rh_p = [
        world_from_knee_pitch_rh_p[0] - 0.19424285637084815 * world_from_shank_rh_x[0]
            + 0.04764150237864101 * world_from_shank_rh_y[0]
            - 0.097 * world_from_hip_rh_y[0],
        world_from_knee_pitch_rh_p[1] - 0.19424285637084815 * world_from_shank_rh_x[1]
            + 0.04764150237864101 * world_from_shank_rh_y[1]
            - 0.097 * world_from_hip_rh_y[1],
        world_from_knee_pitch_rh_p[2] - 0.19424285637084815 * world_from_shank_rh_x[2]
            + 0.04764150237864101 * world_from_shank_rh_y[2]
            - 0.097 * world_from_hip_rh_y[2],
    ];
    s.joint_axis[21] = world_from_hip_rh_y;
    s.joint_origin[21] = world_from_ankle_pitch_rh_p;
    let (sin_ankle_pitch_rh, cos_ankle_pitch_rh) = q[28].sin_cos();
    let world_from_ankle_rh_x = [
        cos_ankle_pitch_rh * world_from_shank_rh_x[0]
            + sin_ankle_pitch_rh * world_from_shank_rh_y[0],
        cos_ankle_pitch_rh * world_from_shank_rh_x[1]
            + sin_ankle_pitch_rh * world_from_shank_rh_y[1],
        cos_ankle_pitch_rh * world_from_shank_rh_x[2]
            + sin_ankle_pitch_rh * world_from_shank_rh_y[2],
    ];
    let world_from_ankle_rh_y = [
        -sin_ankle_pitch_rh * world_from_shank_rh_x[0]
            + cos_ankle_pitch_rh * world_from_shank_rh_y[0],
        -sin_ankle_pitch_rh * world_from_shank_rh_x[1]
            + cos_ankle_pitch_rh * world_from_shank_rh_y[1],
        -sin_ankle_pitch_rh * world_from_shank_rh_x[2]
            + cos_ankle_pitch_rh * world_from_shank_rh_y[2],
    ];
    // ankle_yaw_rh: revolute about +z (joint frame), q[29]; moves foot_rh
    s.joint_axis[22] = world_from_ankle_rh_x;
    s.joint_origin[22] = world_from_ankle_pitch_rh_p;
    let (sin_ankle_yaw_rh, cos_ankle_yaw_rh) = q[29].sin_cos();
    let world_from_foot_rh_x = [
        cos_ankle_yaw_rh * world_from_ankle_rh_y[0]
            + sin_ankle_yaw_rh * world_from_hip_rh_y[0],
        cos_ankle_yaw_rh * world_from_ankle_rh_y[1]
            + sin_ankle_yaw_rh * world_from_hip_rh_y[1],
        cos_ankle_yaw_rh * world_from_ankle_rh_y[2]
            + sin_ankle_yaw_rh * world_from_hip_rh_y[2],
    ];
    let world_from_foot_rh_y = [
        -sin_ankle_yaw_rh * world_from_ankle_rh_y[0]
            + cos_ankle_yaw_rh * world_from_hip_rh_y[0],
        -sin_ankle_yaw_rh * world_from_ankle_rh_y[1]
            + cos_ankle_yaw_rh * world_from_hip_rh_y[1],
        -sin_ankle_yaw_rh * world_from_ankle_rh_y[2]
            + cos_ankle_yaw_rh * world_from_hip_rh_y[2],
    ];
    // wheel_rh: continuous about +y (joint frame), q[30]; moves wheel_link_rh
    let world_from_wheel_rh_p = [
        world_from_ankle_pitch_rh_p[0] - 0.2374 * world_from_ankle_rh_x[0],
        world_from_ankle_pitch_rh_p[1] - 0.2374 * world_from_ankle_rh_x[1],
        world_from_ankle_pitch_rh_p[2] - 0.2374 * world_from_ankle_rh_x[2],
    ];
    s.joint_axis[23] = world_from_foot_rh_y;
    s.joint_origin[23] = world_from_wheel_rh_p;
    // torso_yaw: revolute about +z (joint frame), q[31]; moves torso
    let world_from_torso_yaw_p = [
        world_from_pelvis_p[0] + 0.1 * world_from_pelvis_x[0]
            + 0.08 * world_from_pelvis_z[0],
        world_from_pelvis_p[1] + 0.1 * world_from_pelvis_x[1]
            + 0.08 * world_from_pelvis_z[1],
        world_from_pelvis_p[2] + 0.1 * world_from_pelvis_x[2]
            + 0.08 * world_from_pelvis_z[2],
    ];
    s.joint_axis[24] = world_from_pelvis_z;
    s.joint_origin[24] = world_from_torso_yaw_p;
    let (sin_torso_yaw, cos_torso_yaw) = q[31].sin_cos();
    let world_from_torso_x = [
        cos_torso_yaw * world_from_pelvis_x[0] + sin_torso_yaw * world_from_pelvis_y[0],
        cos_torso_yaw * world_from_pelvis_x[1] + sin_torso_yaw * world_from_pelvis_y[1],
        cos_torso_yaw * world_from_pelvis_x[2] + sin_torso_yaw * world_from_pelvis_y[2],
    ];
    let world_from_torso_y = [
        -sin_torso_yaw * world_from_pelvis_x[0] + cos_torso_yaw * world_from_pelvis_y[0],
        -sin_torso_yaw * world_from_pelvis_x[1] + cos_torso_yaw * world_from_pelvis_y[1],
        -sin_torso_yaw * world_from_pelvis_x[2] + cos_torso_yaw * world_from_pelvis_y[2],
    ];
    // neck_yaw: revolute about +z (joint frame), q[32]; moves neck
    let world_from_neck_yaw_p = [
        world_from_torso_yaw_p[0] + 0.42 * world_from_pelvis_z[0],
        world_from_torso_yaw_p[1] + 0.42 * world_from_pelvis_z[1],
        world_from_torso_yaw_p[2] + 0.42 * world_from_pelvis_z[2],
    ];
    s.joint_axis[25] = world_from_pelvis_z;
    s.joint_origin[25] = world_from_neck_yaw_p;
    let (sin_neck_yaw, cos_neck_yaw) = q[32].sin_cos();
    let world_from_neck_x = [
        cos_neck_yaw * world_from_torso_x[0] + sin_neck_yaw * world_from_torso_y[0],
        cos_neck_yaw * world_from_torso_x[1] + sin_neck_yaw * world_from_torso_y[1],
        cos_neck_yaw * world_from_torso_x[2] + sin_neck_yaw * world_from_torso_y[2],
    ];
    let world_from_neck_y = [
        -sin_neck_yaw * world_from_torso_x[0] + cos_neck_yaw * world_from_torso_y[0],
        -sin_neck_yaw * world_from_torso_x[1] + cos_neck_yaw * world_from_torso_y[1],
        -sin_neck_yaw * world_from_torso_x[2] + cos_neck_yaw * world_from_torso_y[2],
    ];
    // neck_pitch: revolute about +y (joint frame), q[33]; moves head
    let world_from_neck_pitch_p = [
        world_from_neck_yaw_p[0] + 0.05 * world_from_pelvis_z[0],
        world_from_neck_yaw_p[1] + 0.05 * world_from_pelvis_z[1],
        world_from_neck_yaw_p[2] + 0.05 * world_from_pelvis_z[2],
    ];
    s.joint_axis[26] = world_from_neck_y;
    s.joint_origin[26] = world_from_neck_pitch_p;
    let (sin_neck_pitch, cos_neck_pitch) = q[33].sin_cos();
    let world_from_head_x = [
        cos_neck_pitch * world_from_pelvis_z[0] + sin_neck_pitch * world_from_neck_x[0],
        cos_neck_pitch * world_from_pelvis_z[1] + sin_neck_pitch * world_from_neck_x[1],
        cos_neck_pitch * world_from_pelvis_z[2] + sin_neck_pitch * world_from_neck_x[2],
    ];
    let world_from_head_y = [
        -sin_neck_pitch * world_from_pelvis_z[0] + cos_neck_pitch * world_from_neck_x[0],
        -sin_neck_pitch * world_from_pelvis_z[1] + cos_neck_pitch * world_from_neck_x[1],
        -sin_neck_pitch * world_from_pelvis_z[2] + cos_neck_pitch * world_from_neck_x[2],
    ];
    // arm_l_1: revolute about (0.000000, 0.984808, 0.173648) (joint frame), q[34]; moves arm_l_1_link
    let world_from_arm_l_1_y = [
        0.1736481777010906 * world_from_torso_y[0]
            - 0.9848077530061847 * world_from_pelvis_z[0],
        0.1736481777010906 * world_from_torso_y[1]
            - 0.9848077530061847 * world_from_pelvis_z[1],
        0.1736481777010906 * world_from_torso_y[2]
            - 0.9848077530061847 * world_from_pelvis_z[2],
    ];
    let world_from_arm_l_1_z = [
        0.9848077530061847 * world_from_torso_y[0]
            + 0.1736481777010906 * world_from_pelvis_z[0],
        0.9848077530061847 * world_from_torso_y[1]
            + 0.1736481777010906 * world_from_pelvis_z[1],
        0.9848077530061847 * world_from_torso_y[2]
            + 0.1736481777010906 * world_from_pelvis_z[2],
    ];
    let world_from_arm_l_1_p = [
        world_from_torso_yaw_p[0] + 0.305 * world_from_torso_y[0]
            + 0.29 * world_from_pelvis_z[0],
        world_from_torso_yaw_p[1] + 0.305 * world_from_torso_y[1]
            + 0.29 * world_from_pelvis_z[1],
        world_from_torso_yaw_p[2] + 0.305 * world_from_torso_y[2]
            + 0.29 * world_from_pelvis_z[2],
    ];
    s.joint_axis[27] = world_from_arm_l_1_z;
    s.joint_origin[27] = world_from_arm_l_1_p;
    let (sin_arm_l_1, cos_arm_l_1) = q[34].sin_cos();
    let world_from_arm_l_1_link_x = [
        cos_arm_l_1 * world_from_torso_x[0] + sin_arm_l_1 * world_from_arm_l_1_y[0],
        cos_arm_l_1 * world_from_torso_x[1] + sin_arm_l_1 * world_from_arm_l_1_y[1],
        cos_arm_l_1 * world_from_torso_x[2] + sin_arm_l_1 * world_from_arm_l_1_y[2],
    ];
    let world_from_arm_l_1_link_y = [
        -sin_arm_l_1 * world_from_torso_x[0] + cos_arm_l_1 * world_from_arm_l_1_y[0],
        -sin_arm_l_1 * world_from_torso_x[1] + cos_arm_l_1 * world_from_arm_l_1_y[1],
        -sin_arm_l_1 * world_from_torso_x[2] + cos_arm_l_1 * world_from_arm_l_1_y[2],
    ];
    // arm_l_2: revolute about +x (joint frame), q[35]; moves arm_l_2_link
    let world_from_arm_l_2_p = [
        world_from_arm_l_1_p[0] + 0.010418890662065436 * world_from_arm_l_1_link_y[0]
            + 0.05908846518037108 * world_from_arm_l_1_z[0],
        world_from_arm_l_1_p[1] + 0.010418890662065436 * world_from_arm_l_1_link_y[1]
            + 0.05908846518037108 * world_from_arm_l_1_z[1],
        world_from_arm_l_1_p[2] + 0.010418890662065436 * world_from_arm_l_1_link_y[2]
            + 0.05908846518037108 * world_from_arm_l_1_z[2],
    ];
    s.joint_axis[28] = world_from_arm_l_1_link_x;
    s.joint_origin[28] = world_from_arm_l_2_p;
    let (sin_arm_l_2, cos_arm_l_2) = q[35].sin_cos();
    let world_from_arm_l_2_link_x = [
        cos_arm_l_2 * world_from_arm_l_1_link_y[0]
            + sin_arm_l_2 * world_from_arm_l_1_z[0],
        cos_arm_l_2 * world_from_arm_l_1_link_y[1]
            + sin_arm_l_2 * world_from_arm_l_1_z[1],
        cos_arm_l_2 * world_from_arm_l_1_link_y[2]
            + sin_arm_l_2 * world_from_arm_l_1_z[2],
    ];
    let world_from_arm_l_2_link_y = [
        -sin_arm_l_2 * world_from_arm_l_1_link_y[0]
            + cos_arm_l_2 * world_from_arm_l_1_z[0],
        -sin_arm_l_2 * world_from_arm_l_1_link_y[1]
            + cos_arm_l_2 * world_from_arm_l_1_z[1],
        -sin_arm_l_2 * world_from_arm_l_1_link_y[2]
            + cos_arm_l_2 * world_from_arm_l_1_z[2],
    ];
    // arm_l_3: revolute about +z (joint frame), q[36]; moves arm_l_3_link
    let world_from_arm_l_3_x = [
        0.030153689618909595 * world_from_arm_l_2_link_x[0]
            + 0.17101007169542967 * world_from_arm_l_2_link_y[0]
            + 0.9848077530061847 * world_from_arm_l_1_link_x[0],
        0.030153689618909595 * world_from_arm_l_2_link_x[1]
            + 0.17101007169542967 * world_from_arm_l_2_link_y[1]
            + 0.9848077530061847 * world_from_arm_l_1_link_x[1],
        0.030153689618909595 * world_from_arm_l_2_link_x[2]
            + 0.17101007169542967 * world_from_arm_l_2_link_y[2]
            + 0.9848077530061847 * world_from_arm_l_1_link_x[2],
    ];
    let world_from_arm_l_3_y = [
        0.17101007169542967 * world_from_arm_l_2_link_x[0]
            + 0.9698463103810906 * world_from_arm_l_2_link_y[0]
            - 0.1736481777010906 * world_from_arm_l_1_link_x[0],
        0.17101007169542967 * world_from_arm_l_2_link_x[1]
            + 0.9698463103810906 * world_from_arm_l_2_link_y[1]
            - 0.1736481777010906 * world_from_arm_l_1_link_x[1],
        0.17101007169542967 * world_from_arm_l_2_link_x[2]
            + 0.9698463103810906 * world_from_arm_l_2_link_y[2]
            - 0.1736481777010906 * world_from_arm_l_1_link_x[2],
    ];
    let world_from_arm_l_3_z = [
        -0.9848077530061847 * world_from_arm_l_2_link_x[0]
            + 0.1736481777010906 * world_from_arm_l_2_link_y[0],
        -0.9848077530061847 * world_from_arm_l_2_link_x[1]
            + 0.1736481777010906 * world_from_arm_l_2_link_y[1],
        -0.9848077530061847 * world_from_arm_l_2_link_x[2]
            + 0.1736481777010906 * world_from_arm_l_2_link_y[2],
    ];
    let world_from_arm_l_3_p = [
        world_from_arm_l_2_p[0] + 0.11817693036074216 * world_from_arm_l_2_link_x[0]
            - 0.02083778132413087 * world_from_arm_l_2_link_y[0],
        world_from_arm_l_2_p[1] + 0.11817693036074216 * world_from_arm_l_2_link_x[1]
            - 0.02083778132413087 * world_from_arm_l_2_link_y[1],
        world_from_arm_l_2_p[2] + 0.11817693036074216 * world_from_arm_l_2_link_x[2]
            - 0.02083778132413087 * world_from_arm_l_2_link_y[2],
    ];
    s.joint_axis[29] = world_from_arm_l_3_z;
    s.joint_origin[29] = world_from_arm_l_3_p;
    let (sin_arm_l_3, cos_arm_l_3) = q[36].sin_cos();
    let world_from_arm_l_3_link_x = [
        cos_arm_l_3 * world_from_arm_l_3_x[0] + sin_arm_l_3 * world_from_arm_l_3_y[0],
        cos_arm_l_3 * world_from_arm_l_3_x[1] + sin_arm_l_3 * world_from_arm_l_3_y[1],
        cos_arm_l_3 * world_from_arm_l_3_x[2] + sin_arm_l_3 * world_from_arm_l_3_y[2],
    ];
    let world_from_arm_l_3_link_y = [
        -sin_arm_l_3 * world_from_arm_l_3_x[0] + cos_arm_l_3 * world_from_arm_l_3_y[0],
        -sin_arm_l_3 * world_from_arm_l_3_x[1] + cos_arm_l_3 * world_from_arm_l_3_y[1],
        -sin_arm_l_3 * world_from_arm_l_3_x[2] + cos_arm_l_3 * world_from_arm_l_3_y[2],
    ];
    // arm_l_4: revolute about +y (joint frame), q[37]; moves arm_l_4_link
    let world_from_arm_l_4_x = [
        0.9698463103810906 * world_from_arm_l_3_link_x[0]
            - 0.17101007169542967 * world_from_arm_l_3_link_y[0]
            - 0.1736481777010906 * world_from_arm_l_3_z[0],
        0.9698463103810906 * world_from_arm_l_3_link_x[1]
            - 0.17101007169542967 * world_from_arm_l_3_link_y[1]
            - 0.1736481777010906 * world_from_arm_l_3_z[1],
        0.9698463103810906 * world_from_arm_l_3_link_x[2]
            - 0.17101007169542967 * world_from_arm_l_3_link_y[2]
            - 0.1736481777010906 * world_from_arm_l_3_z[2],
    ];
    let world_from_arm_l_4_y = [
        -0.17101007169542967 * world_from_arm_l_3_link_x[0]
            + 0.030153689618909595 * world_from_arm_l_3_link_y[0]
            - 0.9848077530061847 * world_from_arm_l_3_z[0],
        -0.17101007169542967 * world_from_arm_l_3_link_x[1]
            + 0.030153689618909595 * world_from_arm_l_3_link_y[1]
            - 0.9848077530061847 * world_from_arm_l_3_z[1],
        -0.17101007169542967 * world_from_arm_l_3_link_x[2]
            + 0.030153689618909595 * world_from_arm_l_3_link_y[2]
            - 0.9848077530061847 * world_from_arm_l_3_z[2],
    ];
    let world_from_arm_l_4_z = [
        0.1736481777010906 * world_from_arm_l_3_link_x[0]
            + 0.9848077530061847 * world_from_arm_l_3_link_y[0],
        0.1736481777010906 * world_from_arm_l_3_link_x[1]
            + 0.9848077530061847 * world_from_arm_l_3_link_y[1],
        0.1736481777010906 * world_from_arm_l_3_link_x[2]
            + 0.9848077530061847 * world_from_arm_l_3_link_y[2],
    ];
    let world_from_arm_l_4_p = [
        world_from_arm_l_3_p[0] - 0.18 * world_from_arm_l_3_z[0],
        world_from_arm_l_3_p[1] - 0.18 * world_from_arm_l_3_z[1],
        world_from_arm_l_3_p[2] - 0.18 * world_from_arm_l_3_z[2],
    ];
    s.joint_axis[30] = world_from_arm_l_4_z;
    s.joint_origin[30] = world_from_arm_l_4_p;
    let (sin_arm_l_4, cos_arm_l_4) = q[37].sin_cos();
    let world_from_arm_l_4_link_x = [
        cos_arm_l_4 * world_from_arm_l_4_x[0] + sin_arm_l_4 * world_from_arm_l_4_y[0],
        cos_arm_l_4 * world_from_arm_l_4_x[1] + sin_arm_l_4 * world_from_arm_l_4_y[1],
        cos_arm_l_4 * world_from_arm_l_4_x[2] + sin_arm_l_4 * world_from_arm_l_4_y[2],
    ];
    let world_from_arm_l_4_link_y = [
        -sin_arm_l_4 * world_from_arm_l_4_x[0] + cos_arm_l_4 * world_from_arm_l_4_y[0],
        -sin_arm_l_4 * world_from_arm_l_4_x[1] + cos_arm_l_4 * world_from_arm_l_4_y[1],
        -sin_arm_l_4 * world_from_arm_l_4_x[2] + cos_arm_l_4 * world_from_arm_l_4_y[2],
    ];
    // arm_l_5: revolute about +z (joint frame), q[38]; moves arm_l_5_link
    let world_from_arm_l_5_x = [
        0.9698463103810906 * world_from_arm_l_4_link_x[0]
            - 0.17101007169542967 * world_from_arm_l_4_link_y[0]
            + 0.1736481777010906 * world_from_arm_l_4_z[0],
        0.9698463103810906 * world_from_arm_l_4_link_x[1]
            - 0.17101007169542967 * world_from_arm_l_4_link_y[1]
            + 0.1736481777010906 * world_from_arm_l_4_z[1],
        0.9698463103810906 * world_from_arm_l_4_link_x[2]
            - 0.17101007169542967 * world_from_arm_l_4_link_y[2]
            + 0.1736481777010906 * world_from_arm_l_4_z[2],
    ];
    let world_from_arm_l_5_y = [
        -0.17101007169542967 * world_from_arm_l_4_link_x[0]
            + 0.030153689618909595 * world_from_arm_l_4_link_y[0]
            + 0.9848077530061847 * world_from_arm_l_4_z[0],
        -0.17101007169542967 * world_from_arm_l_4_link_x[1]
            + 0.030153689618909595 * world_from_arm_l_4_link_y[1]
            + 0.9848077530061847 * world_from_arm_l_4_z[1],
        -0.17101007169542967 * world_from_arm_l_4_link_x[2]
            + 0.030153689618909595 * world_from_arm_l_4_link_y[2]
            + 0.9848077530061847 * world_from_arm_l_4_z[2],
    ];
    let world_from_arm_l_5_z = [
        -0.1736481777010906 * world_from_arm_l_4_link_x[0]
            - 0.9848077530061847 * world_from_arm_l_4_link_y[0],
        -0.1736481777010906 * world_from_arm_l_4_link_x[1]
            - 0.9848077530061847 * world_from_arm_l_4_link_y[1],
        -0.1736481777010906 * world_from_arm_l_4_link_x[2]
            - 0.9848077530061847 * world_from_arm_l_4_link_y[2],
    ];
    let world_from_arm_l_5_p = [
        world_from_arm_l_4_p[0] + 0.01736481777010906 * world_from_arm_l_4_link_x[0]
            + 0.09848077530061848 * world_from_arm_l_4_link_y[0],
        world_from_arm_l_4_p[1] + 0.01736481777010906 * world_from_arm_l_4_link_x[1]
            + 0.09848077530061848 * world_from_arm_l_4_link_y[1],
        world_from_arm_l_4_p[2] + 0.01736481777010906 * world_from_arm_l_4_link_x[2]
            + 0.09848077530061848 * world_from_arm_l_4_link_y[2],
    ];
    s.joint_axis[31] = world_from_arm_l_5_z;
    s.joint_origin[31] = world_from_arm_l_5_p;
    let (sin_arm_l_5, cos_arm_l_5) = q[38].sin_cos();
    let world_from_arm_l_5_link_x = [
        cos_arm_l_5 * world_from_arm_l_5_x[0] + sin_arm_l_5 * world_from_arm_l_5_y[0],
        cos_arm_l_5 * world_from_arm_l_5_x[1] + sin_arm_l_5 * world_from_arm_l_5_y[1],
        cos_arm_l_5 * world_from_arm_l_5_x[2] + sin_arm_l_5 * world_from_arm_l_5_y[2],
    ];
    let world_from_arm_l_5_link_y = [
        -sin_arm_l_5 * world_from_arm_l_5_x[0] + cos_arm_l_5 * world_from_arm_l_5_y[0],
        -sin_arm_l_5 * world_from_arm_l_5_x[1] + cos_arm_l_5 * world_from_arm_l_5_y[1],
        -sin_arm_l_5 * world_from_arm_l_5_x[2] + cos_arm_l_5 * world_from_arm_l_5_y[2],
    ];
    // arm_l_6: revolute about +y (joint frame), q[39]; moves arm_l_6_link
    let world_from_arm_l_6_x = [
        0.9698463103810906 * world_from_arm_l_5_link_x[0]
            - 0.17101007169542967 * world_from_arm_l_5_link_y[0]
            - 0.1736481777010906 * world_from_arm_l_5_z[0],
        0.9698463103810906 * world_from_arm_l_5_link_x[1]
            - 0.17101007169542967 * world_from_arm_l_5_link_y[1]
            - 0.1736481777010906 * world_from_arm_l_5_z[1],
        0.9698463103810906 * world_from_arm_l_5_link_x[2]
            - 0.17101007169542967 * world_from_arm_l_5_link_y[2]
            - 0.1736481777010906 * world_from_arm_l_5_z[2],
    ];
    let world_from_arm_l_6_y = [
        -0.17101007169542967 * world_from_arm_l_5_link_x[0]
            + 0.030153689618909595 * world_from_arm_l_5_link_y[0]
            - 0.9848077530061847 * world_from_arm_l_5_z[0],
        -0.17101007169542967 * world_from_arm_l_5_link_x[1]
            + 0.030153689618909595 * world_from_arm_l_5_link_y[1]
            - 0.9848077530061847 * world_from_arm_l_5_z[1],
        -0.17101007169542967 * world_from_arm_l_5_link_x[2]
            + 0.030153689618909595 * world_from_arm_l_5_link_y[2]
            - 0.9848077530061847 * world_from_arm_l_5_z[2],
    ];
    let world_from_arm_l_6_z = [
        0.1736481777010906 * world_from_arm_l_5_link_x[0]
            + 0.9848077530061847 * world_from_arm_l_5_link_y[0],
        0.1736481777010906 * world_from_arm_l_5_link_x[1]
            + 0.9848077530061847 * world_from_arm_l_5_link_y[1],
        0.1736481777010906 * world_from_arm_l_5_link_x[2]
            + 0.9848077530061847 * world_from_arm_l_5_link_y[2],
    ];
    let world_from_arm_l_6_p = [
        world_from_arm_l_5_p[0] - 0.16 * world_from_arm_l_5_z[0],
        world_from_arm_l_5_p[1] - 0.16 * world_from_arm_l_5_z[1],
        world_from_arm_l_5_p[2] - 0.16 * world_from_arm_l_5_z[2],
    ];
    s.joint_axis[32] = world_from_arm_l_6_z;
    s.joint_origin[32] = world_from_arm_l_6_p;
    let (sin_arm_l_6, cos_arm_l_6) = q[39].sin_cos();
    let world_from_arm_l_6_link_x = [
        cos_arm_l_6 * world_from_arm_l_6_x[0] + sin_arm_l_6 * world_from_arm_l_6_y[0],
        cos_arm_l_6 * world_from_arm_l_6_x[1] + sin_arm_l_6 * world_from_arm_l_6_y[1],
        cos_arm_l_6 * world_from_arm_l_6_x[2] + sin_arm_l_6 * world_from_arm_l_6_y[2],
    ];
    let world_from_arm_l_6_link_y = [
        -sin_arm_l_6 * world_from_arm_l_6_x[0] + cos_arm_l_6 * world_from_arm_l_6_y[0],
        -sin_arm_l_6 * world_from_arm_l_6_x[1] + cos_arm_l_6 * world_from_arm_l_6_y[1],
        -sin_arm_l_6 * world_from_arm_l_6_x[2] + cos_arm_l_6 * world_from_arm_l_6_y[2],
    ];
    // arm_l_7: revolute about +z (joint frame), q[40]; moves arm_l_7_link
    let world_from_arm_l_7_z = [
        -0.1736481777010906 * world_from_arm_l_6_link_x[0]
            - 0.9848077530061847 * world_from_arm_l_6_link_y[0],
        -0.1736481777010906 * world_from_arm_l_6_link_x[1]
            - 0.9848077530061847 * world_from_arm_l_6_link_y[1],
        -0.1736481777010906 * world_from_arm_l_6_link_x[2]
            - 0.9848077530061847 * world_from_arm_l_6_link_y[2],
    ];
    let world_from_arm_l_7_p = [
        world_from_arm_l_6_p[0] + 0.013891854216087247 * world_from_arm_l_6_link_x[0]
            + 0.07878462024049478 * world_from_arm_l_6_link_y[0],
        world_from_arm_l_6_p[1] + 0.013891854216087247 * world_from_arm_l_6_link_x[1]
            + 0.07878462024049478 * world_from_arm_l_6_link_y[1],
        world_from_arm_l_6_p[2] + 0.013891854216087247 * world_from_arm_l_6_link_x[2]
            + 0.07878462024049478 * world_from_arm_l_6_link_y[2],
    ];
    s.joint_axis[33] = world_from_arm_l_7_z;
    s.joint_origin[33] = world_from_arm_l_7_p;
    // arm_r_1: revolute about (0.000000, -0.984808, 0.173648) (joint frame), q[41]; moves arm_r_1_link
    let world_from_arm_r_1_y = [
        0.1736481777010906 * world_from_torso_y[0]
            + 0.9848077530061847 * world_from_pelvis_z[0],
        0.1736481777010906 * world_from_torso_y[1]
            + 0.9848077530061847 * world_from_pelvis_z[1],
        0.1736481777010906 * world_from_torso_y[2]
            + 0.9848077530061847 * world_from_pelvis_z[2],
    ];
    let world_from_arm_r_1_z = [
        -0.9848077530061847 * world_from_torso_y[0]
            + 0.1736481777010906 * world_from_pelvis_z[0],
        -0.9848077530061847 * world_from_torso_y[1]
            + 0.1736481777010906 * world_from_pelvis_z[1],
        -0.9848077530061847 * world_from_torso_y[2]
            + 0.1736481777010906 * world_from_pelvis_z[2],
    ];
    let world_from_arm_r_1_p = [
        world_from_torso_yaw_p[0] - 0.305 * world_from_torso_y[0]
            + 0.29 * world_from_pelvis_z[0],
        world_from_torso_yaw_p[1] - 0.305 * world_from_torso_y[1]
            + 0.29 * world_from_pelvis_z[1],
        world_from_torso_yaw_p[2] - 0.305 * world_from_torso_y[2]
            + 0.29 * world_from_pelvis_z[2],
    ];
    s.joint_axis[34] = world_from_arm_r_1_z;
    s.joint_origin[34] = world_from_arm_r_1_p;
    let (sin_arm_r_1, cos_arm_r_1) = q[41].sin_cos();
    let world_from_arm_r_1_link_x = [
        cos_arm_r_1 * world_from_torso_x[0] + sin_arm_r_1 * world_from_arm_r_1_y[0],
        cos_arm_r_1 * world_from_torso_x[1] + sin_arm_r_1 * world_from_arm_r_1_y[1],
        cos_arm_r_1 * world_from_torso_x[2] + sin_arm_r_1 * world_from_arm_r_1_y[2],
    ];
    let world_from_arm_r_1_link_y = [
        -sin_arm_r_1 * world_from_torso_x[0] + cos_arm_r_1 * world_from_arm_r_1_y[0],
        -sin_arm_r_1 * world_from_torso_x[1] + cos_arm_r_1 * world_from_arm_r_1_y[1],
        -sin_arm_r_1 * world_from_torso_x[2] + cos_arm_r_1 * world_from_arm_r_1_y[2],
    ];
    // arm_r_2: revolute about +x (joint frame), q[42]; moves arm_r_2_link
    let world_from_arm_r_2_p = [
        world_from_arm_r_1_p[0] - 0.010418890662065436 * world_from_arm_r_1_link_y[0]
            + 0.05908846518037108 * world_from_arm_r_1_z[0],
        world_from_arm_r_1_p[1] - 0.010418890662065436 * world_from_arm_r_1_link_y[1]
            + 0.05908846518037108 * world_from_arm_r_1_z[1],
        world_from_arm_r_1_p[2] - 0.010418890662065436 * world_from_arm_r_1_link_y[2]
            + 0.05908846518037108 * world_from_arm_r_1_z[2],
    ];
    s.joint_axis[35] = world_from_arm_r_1_link_x;
    s.joint_origin[35] = world_from_arm_r_2_p;
    let (sin_arm_r_2, cos_arm_r_2) = q[42].sin_cos();
    let world_from_arm_r_2_link_x = [
        cos_arm_r_2 * world_from_arm_r_1_link_y[0]
            + sin_arm_r_2 * world_from_arm_r_1_z[0],
        cos_arm_r_2 * world_from_arm_r_1_link_y[1]
            + sin_arm_r_2 * world_from_arm_r_1_z[1],
        cos_arm_r_2 * world_from_arm_r_1_link_y[2]
            + sin_arm_r_2 * world_from_arm_r_1_z[2],
    ];
    let world_from_arm_r_2_link_y = [
        -sin_arm_r_2 * world_from_arm_r_1_link_y[0]
            + cos_arm_r_2 * world_from_arm_r_1_z[0],
        -sin_arm_r_2 * world_from_arm_r_1_link_y[1]
            + cos_arm_r_2 * world_from_arm_r_1_z[1],
        -sin_arm_r_2 * world_from_arm_r_1_link_y[2]
            + cos_arm_r_2 * world_from_arm_r_1_z[2],
    ];
    // arm_r_3: revolute about +z (joint frame), q[43]; moves arm_r_3_link
    let world_from_arm_r_3_x = [
        0.030153689618909595 * world_from_arm_r_2_link_x[0]
            - 0.17101007169542967 * world_from_arm_r_2_link_y[0]
            - 0.9848077530061847 * world_from_arm_r_1_link_x[0],
        0.030153689618909595 * world_from_arm_r_2_link_x[1]
            - 0.17101007169542967 * world_from_arm_r_2_link_y[1]
            - 0.9848077530061847 * world_from_arm_r_1_link_x[1],
        0.030153689618909595 * world_from_arm_r_2_link_x[2]
            - 0.17101007169542967 * world_from_arm_r_2_link_y[2]
            - 0.9848077530061847 * world_from_arm_r_1_link_x[2],
    ];
    let world_from_arm_r_3_y = [
        -0.17101007169542967 * world_from_arm_r_2_link_x[0]
            + 0.9698463103810906 * world_from_arm_r_2_link_y[0]
            - 0.1736481777010906 * world_from_arm_r_1_link_x[0],
        -0.17101007169542967 * world_from_arm_r_2_link_x[1]
            + 0.9698463103810906 * world_from_arm_r_2_link_y[1]
            - 0.1736481777010906 * world_from_arm_r_1_link_x[1],
        -0.17101007169542967 * world_from_arm_r_2_link_x[2]
            + 0.9698463103810906 * world_from_arm_r_2_link_y[2]
            - 0.1736481777010906 * world_from_arm_r_1_link_x[2],
    ];
    let world_from_arm_r_3_z = [
        0.9848077530061847 * world_from_arm_r_2_link_x[0]
            + 0.1736481777010906 * world_from_arm_r_2_link_y[0],
        0.9848077530061847 * world_from_arm_r_2_link_x[1]
            + 0.1736481777010906 * world_from_arm_r_2_link_y[1],
        0.9848077530061847 * world_from_arm_r_2_link_x[2]
            + 0.1736481777010906 * world_from_arm_r_2_link_y[2],
    ];
    let world_from_arm_r_3_p = [
        world_from_arm_r_2_p[0] - 0.11817693036074216 * world_from_arm_r_2_link_x[0]
            - 0.02083778132413087 * world_from_arm_r_2_link_y[0],
        world_from_arm_r_2_p[1] - 0.11817693036074216 * world_from_arm_r_2_link_x[1]
            - 0.02083778132413087 * world_from_arm_r_2_link_y[1],
        world_from_arm_r_2_p[2] - 0.11817693036074216 * world_from_arm_r_2_link_x[2]
            - 0.02083778132413087 * world_from_arm_r_2_link_y[2],
    ];
    s.joint_axis[36] = world_from_arm_r_3_z;
    s.joint_origin[36] = world_from_arm_r_3_p;
    let (sin_arm_r_3, cos_arm_r_3) = q[43].sin_cos();
    let world_from_arm_r_3_link_x = [
        cos_arm_r_3 * world_from_arm_r_3_x[0] + sin_arm_r_3 * world_from_arm_r_3_y[0],
        cos_arm_r_3 * world_from_arm_r_3_x[1] + sin_arm_r_3 * world_from_arm_r_3_y[1],
        cos_arm_r_3 * world_from_arm_r_3_x[2] + sin_arm_r_3 * world_from_arm_r_3_y[2],
    ];
    let world_from_arm_r_3_link_y = [
        -sin_arm_r_3 * world_from_arm_r_3_x[0] + cos_arm_r_3 * world_from_arm_r_3_y[0],
        -sin_arm_r_3 * world_from_arm_r_3_x[1] + cos_arm_r_3 * world_from_arm_r_3_y[1],
        -sin_arm_r_3 * world_from_arm_r_3_x[2] + cos_arm_r_3 * world_from_arm_r_3_y[2],
    ];
    // arm_r_4: revolute about +y (joint frame), q[44]; moves arm_r_4_link
    let world_from_arm_r_4_x = [
        0.9698463103810906 * world_from_arm_r_3_link_x[0]
            + 0.17101007169542967 * world_from_arm_r_3_link_y[0]
            - 0.1736481777010906 * world_from_arm_r_3_z[0],
        0.9698463103810906 * world_from_arm_r_3_link_x[1]
            + 0.17101007169542967 * world_from_arm_r_3_link_y[1]
            - 0.1736481777010906 * world_from_arm_r_3_z[1],
        0.9698463103810906 * world_from_arm_r_3_link_x[2]
            + 0.17101007169542967 * world_from_arm_r_3_link_y[2]
            - 0.1736481777010906 * world_from_arm_r_3_z[2],
    ];
    let world_from_arm_r_4_y = [
        0.17101007169542967 * world_from_arm_r_3_link_x[0]
            + 0.030153689618909595 * world_from_arm_r_3_link_y[0]
            + 0.9848077530061847 * world_from_arm_r_3_z[0],
        0.17101007169542967 * world_from_arm_r_3_link_x[1]
            + 0.030153689618909595 * world_from_arm_r_3_link_y[1]
            + 0.9848077530061847 * world_from_arm_r_3_z[1],
        0.17101007169542967 * world_from_arm_r_3_link_x[2]
            + 0.030153689618909595 * world_from_arm_r_3_link_y[2]
            + 0.9848077530061847 * world_from_arm_r_3_z[2],
    ];
    let world_from_arm_r_4_z = [
        0.1736481777010906 * world_from_arm_r_3_link_x[0]
            - 0.9848077530061847 * world_from_arm_r_3_link_y[0],
        0.1736481777010906 * world_from_arm_r_3_link_x[1]
            - 0.9848077530061847 * world_from_arm_r_3_link_y[1],
        0.1736481777010906 * world_from_arm_r_3_link_x[2]
            - 0.9848077530061847 * world_from_arm_r_3_link_y[2],
    ];
    let world_from_arm_r_4_p = [
        world_from_arm_r_3_p[0] - 0.18 * world_from_arm_r_3_z[0],
        world_from_arm_r_3_p[1] - 0.18 * world_from_arm_r_3_z[1],
        world_from_arm_r_3_p[2] - 0.18 * world_from_arm_r_3_z[2],
    ];
    s.joint_axis[37] = world_from_arm_r_4_z;
    s.joint_origin[37] = world_from_arm_r_4_p;
    let (sin_arm_r_4, cos_arm_r_4) = q[44].sin_cos();
    let world_from_arm_r_4_link_x = [
        cos_arm_r_4 * world_from_arm_r_4_x[0] + sin_arm_r_4 * world_from_arm_r_4_y[0],
        cos_arm_r_4 * world_from_arm_r_4_x[1] + sin_arm_r_4 * world_from_arm_r_4_y[1],
        cos_arm_r_4 * world_from_arm_r_4_x[2] + sin_arm_r_4 * world_from_arm_r_4_y[2],
    ];
    let world_from_arm_r_4_link_y = [
        -sin_arm_r_4 * world_from_arm_r_4_x[0] + cos_arm_r_4 * world_from_arm_r_4_y[0],
        -sin_arm_r_4 * world_from_arm_r_4_x[1] + cos_arm_r_4 * world_from_arm_r_4_y[1],
        -sin_arm_r_4 * world_from_arm_r_4_x[2] + cos_arm_r_4 * world_from_arm_r_4_y[2],
    ];
    // arm_r_5: revolute about +z (joint frame), q[45]; moves arm_r_5_link
    let world_from_arm_r_5_x = [
        0.9698463103810906 * world_from_arm_r_4_link_x[0]
            + 0.17101007169542967 * world_from_arm_r_4_link_y[0]
            + 0.1736481777010906 * world_from_arm_r_4_z[0],
        0.9698463103810906 * world_from_arm_r_4_link_x[1]
            + 0.17101007169542967 * world_from_arm_r_4_link_y[1]
            + 0.1736481777010906 * world_from_arm_r_4_z[1],
        0.9698463103810906 * world_from_arm_r_4_link_x[2]
            + 0.17101007169542967 * world_from_arm_r_4_link_y[2]
            + 0.1736481777010906 * world_from_arm_r_4_z[2],
    ];
    let world_from_arm_r_5_y = [
        0.17101007169542967 * world_from_arm_r_4_link_x[0]
            + 0.030153689618909595 * world_from_arm_r_4_link_y[0]
            - 0.9848077530061847 * world_from_arm_r_4_z[0],
        0.17101007169542967 * world_from_arm_r_4_link_x[1]
            + 0.030153689618909595 * world_from_arm_r_4_link_y[1]
            - 0.9848077530061847 * world_from_arm_r_4_z[1],
        0.17101007169542967 * world_from_arm_r_4_link_x[2]
            + 0.030153689618909595 * world_from_arm_r_4_link_y[2]
            - 0.9848077530061847 * world_from_arm_r_4_z[2],
    ];
    let world_from_arm_r_5_z = [
        -0.1736481777010906 * world_from_arm_r_4_link_x[0]
            + 0.9848077530061847 * world_from_arm_r_4_link_y[0],
        -0.1736481777010906 * world_from_arm_r_4_link_x[1]
            + 0.9848077530061847 * world_from_arm_r_4_link_y[1],
        -0.1736481777010906 * world_from_arm_r_4_link_x[2]
            + 0.9848077530061847 * world_from_arm_r_4_link_y[2],
    ];
    let world_from_arm_r_5_p = [
        world_from_arm_r_4_p[0] + 0.01736481777010906 * world_from_arm_r_4_link_x[0]
            - 0.09848077530061848 * world_from_arm_r_4_link_y[0],
        world_from_arm_r_4_p[1] + 0.01736481777010906 * world_from_arm_r_4_link_x[1]
            - 0.09848077530061848 * world_from_arm_r_4_link_y[1],
        world_from_arm_r_4_p[2] + 0.01736481777010906 * world_from_arm_r_4_link_x[2]
            - 0.09848077530061848 * world_from_arm_r_4_link_y[2],
    ];
    s.joint_axis[38] = world_from_arm_r_5_z;
    s.joint_origin[38] = world_from_arm_r_5_p;
    let (sin_arm_r_5, cos_arm_r_5) = q[45].sin_cos();
    let world_from_arm_r_5_link_x = [
        cos_arm_r_5 * world_from_arm_r_5_x[0] + sin_arm_r_5 * world_from_arm_r_5_y[0],
        cos_arm_r_5 * world_from_arm_r_5_x[1] + sin_arm_r_5 * world_from_arm_r_5_y[1],
        cos_arm_r_5 * world_from_arm_r_5_x[2] + sin_arm_r_5 * world_from_arm_r_5_y[2],
    ];
    let world_from_arm_r_5_link_y = [
        -sin_arm_r_5 * world_from_arm_r_5_x[0] + cos_arm_r_5 * world_from_arm_r_5_y[0],
        -sin_arm_r_5 * world_from_arm_r_5_x[1] + cos_arm_r_5 * world_from_arm_r_5_y[1],
        -sin_arm_r_5 * world_from_arm_r_5_x[2] + cos_arm_r_5 * world_from_arm_r_5_y[2],
    ];
    // arm_r_6: revolute about +y (joint frame), q[46]; moves arm_r_6_link
    let world_from_arm_r_6_x = [
        0.9698463103810906 * world_from_arm_r_5_link_x[0]
            + 0.17101007169542967 * world_from_arm_r_5_link_y[0]
            - 0.1736481777010906 * world_from_arm_r_5_z[0],
        0.9698463103810906 * world_from_arm_r_5_link_x[1]
            + 0.17101007169542967 * world_from_arm_r_5_link_y[1]
            - 0.1736481777010906 * world_from_arm_r_5_z[1],
        0.9698463103810906 * world_from_arm_r_5_link_x[2]
            + 0.17101007169542967 * world_from_arm_r_5_link_y[2]
            - 0.1736481777010906 * world_from_arm_r_5_z[2],
    ];
    let world_from_arm_r_6_y = [
        0.17101007169542967 * world_from_arm_r_5_link_x[0]
            + 0.030153689618909595 * world_from_arm_r_5_link_y[0]
            + 0.9848077530061847 * world_from_arm_r_5_z[0],
        0.17101007169542967 * world_from_arm_r_5_link_x[1]
            + 0.030153689618909595 * world_from_arm_r_5_link_y[1]
            + 0.9848077530061847 * world_from_arm_r_5_z[1],
        0.17101007169542967 * world_from_arm_r_5_link_x[2]
            + 0.030153689618909595 * world_from_arm_r_5_link_y[2]
            + 0.9848077530061847 * world_from_arm_r_5_z[2],
    ];
    let world_from_arm_r_6_z = [
        0.1736481777010906 * world_from_arm_r_5_link_x[0]
            - 0.9848077530061847 * world_from_arm_r_5_link_y[0],
        0.1736481777010906 * world_from_arm_r_5_link_x[1]
            - 0.9848077530061847 * world_from_arm_r_5_link_y[1],
        0.1736481777010906 * world_from_arm_r_5_link_x[2]
            - 0.9848077530061847 * world_from_arm_r_5_link_y[2],
    ];
    let world_from_arm_r_6_p = [
        world_from_arm_r_5_p[0] - 0.16 * world_from_arm_r_5_z[0],
        world_from_arm_r_5_p[1] - 0.16 * world_from_arm_r_5_z[1],
        world_from_arm_r_5_p[2] - 0.16 * world_from_arm_r_5_z[2],
    ];
    s.joint_axis[39] = world_from_arm_r_6_z;
    s.joint_origin[39] = world_from_arm_r_6_p;
    let (sin_arm_r_6, cos_arm_r_6) = q[46].sin_cos();
    let world_from_arm_r_6_link_x = [
        cos_arm_r_6 * world_from_arm_r_6_x[0] + sin_arm_r_6 * world_from_arm_r_6_y[0],
        cos_arm_r_6 * world_from_arm_r_6_x[1] + sin_arm_r_6 * world_from_arm_r_6_y[1],
        cos_arm_r_6 * world_from_arm_r_6_x[2] + sin_arm_r_6 * world_from_arm_r_6_y[2],
    ];
    let world_from_arm_r_6_link_y = [
        -sin_arm_r_6 * world_from_arm_r_6_x[0] + cos_arm_r_6 * world_from_arm_r_6_y[0],
        -sin_arm_r_6 * world_from_arm_r_6_x[1] + cos_arm_r_6 * world_from_arm_r_6_y[1],
        -sin_arm_r_6 * world_from_arm_r_6_x[2] + cos_arm_r_6 * world_from_arm_r_6_y[2],
    ];
    // arm_r_7: revolute about +z (joint frame), q[47]; moves arm_r_7_link
    let world_from_arm_r_7_z = [
        -0.1736481777010906 * world_from_arm_r_6_link_x[0]
            + 0.9848077530061847 * world_from_arm_r_6_link_y[0],
        -0.1736481777010906 * world_from_arm_r_6_link_x[1]
            + 0.9848077530061847 * world_from_arm_r_6_link_y[1],
        -0.1736481777010906 * world_from_arm_r_6_link_x[2]
            + 0.9848077530061847 * world_from_arm_r_6_link_y[2],
    ];
    let world_from_arm_r_7_p = [
        world_from_arm_r_6_p[0] + 0.013891854216087247 * world_from_arm_r_6_link_x[0]
            - 0.07878462024049478 * world_from_arm_r_6_link_y[0],
        world_from_arm_r_6_p[1] + 0.013891854216087247 * world_from_arm_r_6_link_x[1]
            - 0.07878462024049478 * world_from_arm_r_6_link_y[1],
        world_from_arm_r_6_p[2] + 0.013891854216087247 * world_from_arm_r_6_link_x[2]
            - 0.07878462024049478 * world_from_arm_r_6_link_y[2],
    ];
    s.joint_axis[40] = world_from_arm_r_7_z;
    s.joint_origin[40] = world_from_arm_r_7_p;
    // frame pelvis (on body pelvis)
    s.frame_rotation[0] = [
        world_from_pelvis_x,
        world_from_pelvis_y,
        world_from_pelvis_z,
    ];
    s.frame_position[0] = world_from_pelvis_p;
    // frame torso (on body torso)
    s.frame_rotation[1] = [world_from_torso_x, world_from_torso_y, world_from_pelvis_z];
    s.frame_position[1] = world_from_torso_yaw_p;
    // frame wheel_hub_lf (on body foot_lf)
    let world_from_wheel_hub_lf_p = [
        world_from_ankle_pitch_lf_p[0] - 0.2374 * world_from_ankle_lf_x[0],
        world_from_ankle_pitch_lf_p[1] - 0.2374 * world_from_ankle_lf_x[1],
        world_from_ankle_pitch_lf_p[2] - 0.2374 * world_from_ankle_lf_x[2],
    ];
    s.frame_rotation[2] = [
        world_from_foot_lf_x,
        world_from_foot_lf_y,
        world_from_ankle_lf_x,
    ];
    s.frame_position[2] = world_from_wheel_hub_lf_p;
    // frame wheel_hub_rf (on body foot_rf)
    let world_from_wheel_hub_rf_p = [
        world_from_ankle_pitch_rf_p[0] - 0.2374 * world_from_ankle_rf_x[0],
        world_from_ankle_pitch_rf_p[1] - 0.2374 * world_from_ankle_rf_x[1],
        world_from_ankle_pitch_rf_p[2] - 0.2374 * world_from_ankle_rf_x[2],
    ];
    s.frame_rotation[3] = [
        world_from_foot_rf_x,
        world_from_foot_rf_y,
        world_from_ankle_rf_x,
    ];
    s.frame_position[3] = world_from_wheel_hub_rf_p;
    // frame wheel_hub_lh (on body foot_lh)
    let world_from_wheel_hub_lh_p = [
        world_from_ankle_pitch_lh_p[0] - 0.2374 * world_from_ankle_lh_x[0],
        world_from_ankle_pitch_lh_p[1] - 0.2374 * world_from_ankle_lh_x[1],
        world_from_ankle_pitch_lh_p[2] - 0.2374 * world_from_ankle_lh_x[2],
    ];
    s.frame_rotation[4] = [
        world_from_foot_lh_x,
        world_from_foot_lh_y,
        world_from_ankle_lh_x,
    ];
    s.frame_position[4] = world_from_wheel_hub_lh_p;
    // frame wheel_hub_rh (on body foot_rh)
    let world_from_wheel_hub_rh_p = [
        world_from_ankle_pitch_rh_p[0] - 0.2374 * world_from_ankle_rh_x[0],
        world_from_ankle_pitch_rh_p[1] - 0.2374 * world_from_ankle_rh_x[1],
        world_from_ankle_pitch_rh_p[2] - 0.2374 * world_from_ankle_rh_x[2],
    ];
    s.frame_rotation[5] = [
        world_from_foot_rh_x,
        world_from_foot_rh_y,
        world_from_ankle_rh_x,
    ];
    s.frame_position[5] = world_from_wheel_hub_rh_p;
    // frame imu (on body pelvis)
    s.frame_rotation[6] = [
        world_from_pelvis_x,
        world_from_pelvis_y,
        world_from_pelvis_z,
    ];
    s.frame_position[6] = world_from_pelvis_p;
    // centre of mass: first moments h = sum of m c over each subtree, from the leaves up
    let com_arm_r_7_link = [
        world_from_arm_r_7_p[0] - 0.095 * world_from_arm_r_7_z[0],
        world_from_arm_r_7_p[1] - 0.095 * world_from_arm_r_7_z[1],
        world_from_arm_r_7_p[2] - 0.095 * world_from_arm_r_7_z[2],
    ];
    let first_moment_arm_r_7_link = [
        1.7999999999999998 * com_arm_r_7_link[0],
        1.7999999999999998 * com_arm_r_7_link[1],
        1.7999999999999998 * com_arm_r_7_link[2],
    ];
    s.subtree_first_moment[40] = first_moment_arm_r_7_link;
    let com_arm_r_6_link = [
        world_from_arm_r_6_p[0] + 0.006945927108043624 * world_from_arm_r_6_link_x[0]
            - 0.03939231012024739 * world_from_arm_r_6_link_y[0],
        world_from_arm_r_6_p[1] + 0.006945927108043624 * world_from_arm_r_6_link_x[1]
            - 0.03939231012024739 * world_from_arm_r_6_link_y[1],
        world_from_arm_r_6_p[2] + 0.006945927108043624 * world_from_arm_r_6_link_x[2]
            - 0.03939231012024739 * world_from_arm_r_6_link_y[2],
    ];
    let first_moment_arm_r_6_link = [
        0.9 * com_arm_r_6_link[0] + first_moment_arm_r_7_link[0],
        0.9 * com_arm_r_6_link[1] + first_moment_arm_r_7_link[1],
        0.9 * com_arm_r_6_link[2] + first_moment_arm_r_7_link[2],
    ];
    s.subtree_first_moment[39] = first_moment_arm_r_6_link;
    let com_arm_r_5_link = [
        world_from_arm_r_5_p[0] - 0.08 * world_from_arm_r_5_z[0],
        world_from_arm_r_5_p[1] - 0.08 * world_from_arm_r_5_z[1],
        world_from_arm_r_5_p[2] - 0.08 * world_from_arm_r_5_z[2],
    ];
    let first_moment_arm_r_5_link = [
        1.5 * com_arm_r_5_link[0] + first_moment_arm_r_6_link[0],
        1.5 * com_arm_r_5_link[1] + first_moment_arm_r_6_link[1],
        1.5 * com_arm_r_5_link[2] + first_moment_arm_r_6_link[2],
    ];
    s.subtree_first_moment[38] = first_moment_arm_r_5_link;
    let com_arm_r_4_link = [
        world_from_arm_r_4_p[0] + 0.00868240888505453 * world_from_arm_r_4_link_x[0]
            - 0.04924038765030924 * world_from_arm_r_4_link_y[0],
        world_from_arm_r_4_p[1] + 0.00868240888505453 * world_from_arm_r_4_link_x[1]
            - 0.04924038765030924 * world_from_arm_r_4_link_y[1],
        world_from_arm_r_4_p[2] + 0.00868240888505453 * world_from_arm_r_4_link_x[2]
            - 0.04924038765030924 * world_from_arm_r_4_link_y[2],
    ];
    let first_moment_arm_r_4_link = [
        com_arm_r_4_link[0] + first_moment_arm_r_5_link[0],
        com_arm_r_4_link[1] + first_moment_arm_r_5_link[1],
        com_arm_r_4_link[2] + first_moment_arm_r_5_link[2],
    ];
    s.subtree_first_moment[37] = first_moment_arm_r_4_link;
    let com_arm_r_3_link = [
        world_from_arm_r_3_p[0] - 0.09000000000000001 * world_from_arm_r_3_z[0],
        world_from_arm_r_3_p[1] - 0.09000000000000001 * world_from_arm_r_3_z[1],
        world_from_arm_r_3_p[2] - 0.09000000000000001 * world_from_arm_r_3_z[2],
    ];
    let first_moment_arm_r_3_link = [
        1.5 * com_arm_r_3_link[0] + first_moment_arm_r_4_link[0],
        1.5 * com_arm_r_3_link[1] + first_moment_arm_r_4_link[1],
        1.5 * com_arm_r_3_link[2] + first_moment_arm_r_4_link[2],
    ];
    s.subtree_first_moment[36] = first_moment_arm_r_3_link;
    let com_arm_r_2_link = [
        world_from_arm_r_2_p[0] - 0.05908846518037108 * world_from_arm_r_2_link_x[0]
            - 0.010418890662065436 * world_from_arm_r_2_link_y[0],
        world_from_arm_r_2_p[1] - 0.05908846518037108 * world_from_arm_r_2_link_x[1]
            - 0.010418890662065436 * world_from_arm_r_2_link_y[1],
        world_from_arm_r_2_p[2] - 0.05908846518037108 * world_from_arm_r_2_link_x[2]
            - 0.010418890662065436 * world_from_arm_r_2_link_y[2],
    ];
    let first_moment_arm_r_2_link = [
        1.5 * com_arm_r_2_link[0] + first_moment_arm_r_3_link[0],
        1.5 * com_arm_r_2_link[1] + first_moment_arm_r_3_link[1],
        1.5 * com_arm_r_2_link[2] + first_moment_arm_r_3_link[2],
    ];
    s.subtree_first_moment[35] = first_moment_arm_r_2_link;
    let first_moment_arm_r_1_link = [
        1.6 * world_from_arm_r_1_p[0] + first_moment_arm_r_2_link[0],
        1.6 * world_from_arm_r_1_p[1] + first_moment_arm_r_2_link[1],
        1.6 * world_from_arm_r_1_p[2] + first_moment_arm_r_2_link[2],
    ];
    s.subtree_first_moment[34] = first_moment_arm_r_1_link;
    let com_arm_l_7_link = [
        world_from_arm_l_7_p[0] - 0.095 * world_from_arm_l_7_z[0],
        world_from_arm_l_7_p[1] - 0.095 * world_from_arm_l_7_z[1],
        world_from_arm_l_7_p[2] - 0.095 * world_from_arm_l_7_z[2],
    ];
    let first_moment_arm_l_7_link = [
        1.7999999999999998 * com_arm_l_7_link[0],
        1.7999999999999998 * com_arm_l_7_link[1],
        1.7999999999999998 * com_arm_l_7_link[2],
    ];
    s.subtree_first_moment[33] = first_moment_arm_l_7_link;
    let com_arm_l_6_link = [
        world_from_arm_l_6_p[0] + 0.006945927108043624 * world_from_arm_l_6_link_x[0]
            + 0.03939231012024739 * world_from_arm_l_6_link_y[0],
        world_from_arm_l_6_p[1] + 0.006945927108043624 * world_from_arm_l_6_link_x[1]
            + 0.03939231012024739 * world_from_arm_l_6_link_y[1],
        world_from_arm_l_6_p[2] + 0.006945927108043624 * world_from_arm_l_6_link_x[2]
            + 0.03939231012024739 * world_from_arm_l_6_link_y[2],
    ];
    let first_moment_arm_l_6_link = [
        0.9 * com_arm_l_6_link[0] + first_moment_arm_l_7_link[0],
        0.9 * com_arm_l_6_link[1] + first_moment_arm_l_7_link[1],
        0.9 * com_arm_l_6_link[2] + first_moment_arm_l_7_link[2],
    ];
    s.subtree_first_moment[32] = first_moment_arm_l_6_link;
    let com_arm_l_5_link = [
        world_from_arm_l_5_p[0] - 0.08 * world_from_arm_l_5_z[0],
        world_from_arm_l_5_p[1] - 0.08 * world_from_arm_l_5_z[1],
        world_from_arm_l_5_p[2] - 0.08 * world_from_arm_l_5_z[2],
    ];
    let first_moment_arm_l_5_link = [
        1.5 * com_arm_l_5_link[0] + first_moment_arm_l_6_link[0],
        1.5 * com_arm_l_5_link[1] + first_moment_arm_l_6_link[1],
        1.5 * com_arm_l_5_link[2] + first_moment_arm_l_6_link[2],
    ];
    s.subtree_first_moment[31] = first_moment_arm_l_5_link;
    let com_arm_l_4_link = [
        world_from_arm_l_4_p[0] + 0.00868240888505453 * world_from_arm_l_4_link_x[0]
            + 0.04924038765030924 * world_from_arm_l_4_link_y[0],
        world_from_arm_l_4_p[1] + 0.00868240888505453 * world_from_arm_l_4_link_x[1]
            + 0.04924038765030924 * world_from_arm_l_4_link_y[1],
        world_from_arm_l_4_p[2] + 0.00868240888505453 * world_from_arm_l_4_link_x[2]
            + 0.04924038765030924 * world_from_arm_l_4_link_y[2],
    ];
    let first_moment_arm_l_4_link = [
        com_arm_l_4_link[0] + first_moment_arm_l_5_link[0],
        com_arm_l_4_link[1] + first_moment_arm_l_5_link[1],
        com_arm_l_4_link[2] + first_moment_arm_l_5_link[2],
    ];
    s.subtree_first_moment[30] = first_moment_arm_l_4_link;
    let com_arm_l_3_link = [
        world_from_arm_l_3_p[0] - 0.09000000000000001 * world_from_arm_l_3_z[0],
        world_from_arm_l_3_p[1] - 0.09000000000000001 * world_from_arm_l_3_z[1],
        world_from_arm_l_3_p[2] - 0.09000000000000001 * world_from_arm_l_3_z[2],
    ];
    let first_moment_arm_l_3_link = [
        1.5 * com_arm_l_3_link[0] + first_moment_arm_l_4_link[0],
        1.5 * com_arm_l_3_link[1] + first_moment_arm_l_4_link[1],
        1.5 * com_arm_l_3_link[2] + first_moment_arm_l_4_link[2],
    ];
    s.subtree_first_moment[29] = first_moment_arm_l_3_link;
    let com_arm_l_2_link = [
        world_from_arm_l_2_p[0] + 0.05908846518037108 * world_from_arm_l_2_link_x[0]
            - 0.010418890662065436 * world_from_arm_l_2_link_y[0],
        world_from_arm_l_2_p[1] + 0.05908846518037108 * world_from_arm_l_2_link_x[1]
            - 0.010418890662065436 * world_from_arm_l_2_link_y[1],
        world_from_arm_l_2_p[2] + 0.05908846518037108 * world_from_arm_l_2_link_x[2]
            - 0.010418890662065436 * world_from_arm_l_2_link_y[2],
    ];
    let first_moment_arm_l_2_link = [
        1.5 * com_arm_l_2_link[0] + first_moment_arm_l_3_link[0],
        1.5 * com_arm_l_2_link[1] + first_moment_arm_l_3_link[1],
        1.5 * com_arm_l_2_link[2] + first_moment_arm_l_3_link[2],
    ];
    s.subtree_first_moment[28] = first_moment_arm_l_2_link;
    let first_moment_arm_l_1_link = [
        1.6 * world_from_arm_l_1_p[0] + first_moment_arm_l_2_link[0],
        1.6 * world_from_arm_l_1_p[1] + first_moment_arm_l_2_link[1],
        1.6 * world_from_arm_l_1_p[2] + first_moment_arm_l_2_link[2],
    ];
    s.subtree_first_moment[27] = first_moment_arm_l_1_link;
    let com_head = [
        world_from_neck_pitch_p[0] + 0.1255 * world_from_head_x[0]
            + 0.03 * world_from_head_y[0],
        world_from_neck_pitch_p[1] + 0.1255 * world_from_head_x[1]
            + 0.03 * world_from_head_y[1],
        world_from_neck_pitch_p[2] + 0.1255 * world_from_head_x[2]
            + 0.03 * world_from_head_y[2],
    ];
    let first_moment_head = [1.6 * com_head[0], 1.6 * com_head[1], 1.6 * com_head[2]];
    s.subtree_first_moment[26] = first_moment_head;
    let com_neck = [
        world_from_neck_yaw_p[0] + 0.025000000000000005 * world_from_pelvis_z[0],
        world_from_neck_yaw_p[1] + 0.025000000000000005 * world_from_pelvis_z[1],
        world_from_neck_yaw_p[2] + 0.025000000000000005 * world_from_pelvis_z[2],
    ];
    let first_moment_neck = [
        0.4 * com_neck[0] + first_moment_head[0],
        0.4 * com_neck[1] + first_moment_head[1],
        0.4 * com_neck[2] + first_moment_head[2],
    ];
    s.subtree_first_moment[25] = first_moment_neck;
    let com_torso = [
        world_from_torso_yaw_p[0] + 0.19 * world_from_pelvis_z[0],
        world_from_torso_yaw_p[1] + 0.19 * world_from_pelvis_z[1],
        world_from_torso_yaw_p[2] + 0.19 * world_from_pelvis_z[2],
    ];
    let first_moment_torso = [
        11.5 * com_torso[0] + first_moment_neck[0] + first_moment_arm_l_1_link[0]
            + first_moment_arm_r_1_link[0],
        11.5 * com_torso[1] + first_moment_neck[1] + first_moment_arm_l_1_link[1]
            + first_moment_arm_r_1_link[1],
        11.5 * com_torso[2] + first_moment_neck[2] + first_moment_arm_l_1_link[2]
            + first_moment_arm_r_1_link[2],
    ];
    s.subtree_first_moment[24] = first_moment_torso;
    let first_moment_wheel_link_rh = [
        1.7 * world_from_wheel_rh_p[0],
        1.7 * world_from_wheel_rh_p[1],
        1.7 * world_from_wheel_rh_p[2],
    ];
    s.subtree_first_moment[23] = first_moment_wheel_link_rh;
    let com_foot_rh = [
        world_from_ankle_pitch_rh_p[0] - 0.08 * world_from_ankle_rh_x[0],
        world_from_ankle_pitch_rh_p[1] - 0.08 * world_from_ankle_rh_x[1],
        world_from_ankle_pitch_rh_p[2] - 0.08 * world_from_ankle_rh_x[2],
    ];
    let first_moment_foot_rh = [
        1.2 * com_foot_rh[0] + first_moment_wheel_link_rh[0],
        1.2 * com_foot_rh[1] + first_moment_wheel_link_rh[1],
        1.2 * com_foot_rh[2] + first_moment_wheel_link_rh[2],
    ];
    s.subtree_first_moment[22] = first_moment_foot_rh;
    let first_moment_ankle_rh = [
        1.2 * world_from_ankle_pitch_rh_p[0] + first_moment_foot_rh[0],
        1.2 * world_from_ankle_pitch_rh_p[1] + first_moment_foot_rh[1],
        1.2 * world_from_ankle_pitch_rh_p[2] + first_moment_foot_rh[2],
    ];
    s.subtree_first_moment[21] = first_moment_ankle_rh;
    let com_shank_rh = [
        world_from_knee_pitch_rh_p[0] - 0.10683357100396648 * world_from_shank_rh_x[0]
            + 0.026202826308252554 * world_from_shank_rh_y[0]
            - 0.097 * world_from_hip_rh_y[0],
        world_from_knee_pitch_rh_p[1] - 0.10683357100396648 * world_from_shank_rh_x[1]
            + 0.026202826308252554 * world_from_shank_rh_y[1]
            - 0.097 * world_from_hip_rh_y[1],
        world_from_knee_pitch_rh_p[2] - 0.10683357100396648 * world_from_shank_rh_x[2]
            + 0.026202826308252554 * world_from_shank_rh_y[2]
            - 0.097 * world_from_hip_rh_y[2],
    ];
    let first_moment_shank_rh = [
        1.9 * com_shank_rh[0] + first_moment_ankle_rh[0],
        1.9 * com_shank_rh[1] + first_moment_ankle_rh[1],
        1.9 * com_shank_rh[2] + first_moment_ankle_rh[2],
    ];
    s.subtree_first_moment[20] = first_moment_shank_rh;
    let com_thigh_rh = [
        world_from_hip_pitch_rh_p[0] - 0.1283502956113801 * world_from_thigh_rh_x[0]
            - 0.020644651037771203 * world_from_thigh_rh_y[0],
        world_from_hip_pitch_rh_p[1] - 0.1283502956113801 * world_from_thigh_rh_x[1]
            - 0.020644651037771203 * world_from_thigh_rh_y[1],
        world_from_hip_pitch_rh_p[2] - 0.1283502956113801 * world_from_thigh_rh_x[2]
            - 0.020644651037771203 * world_from_thigh_rh_y[2],
    ];
    let first_moment_thigh_rh = [
        2.7 * com_thigh_rh[0] + first_moment_shank_rh[0],
        2.7 * com_thigh_rh[1] + first_moment_shank_rh[1],
        2.7 * com_thigh_rh[2] + first_moment_shank_rh[2],
    ];
    s.subtree_first_moment[19] = first_moment_thigh_rh;
    let com_hip_rh = [
        world_from_hip_yaw_rh_p[0] - 0.035 * world_from_pelvis_z[0],
        world_from_hip_yaw_rh_p[1] - 0.035 * world_from_pelvis_z[1],
        world_from_hip_yaw_rh_p[2] - 0.035 * world_from_pelvis_z[2],
    ];
    let first_moment_hip_rh = [
        1.9 * com_hip_rh[0] + first_moment_thigh_rh[0],
        1.9 * com_hip_rh[1] + first_moment_thigh_rh[1],
        1.9 * com_hip_rh[2] + first_moment_thigh_rh[2],
    ];
    s.subtree_first_moment[18] = first_moment_hip_rh;
    let first_moment_wheel_link_lh = [
        1.7 * world_from_wheel_lh_p[0],
        1.7 * world_from_wheel_lh_p[1],
        1.7 * world_from_wheel_lh_p[2],
    ];
    s.subtree_first_moment[17] = first_moment_wheel_link_lh;
    let com_foot_lh = [
        world_from_ankle_pitch_lh_p[0] - 0.08 * world_from_ankle_lh_x[0],
        world_from_ankle_pitch_lh_p[1] - 0.08 * world_from_ankle_lh_x[1],
        world_from_ankle_pitch_lh_p[2] - 0.08 * world_from_ankle_lh_x[2],
    ];
    let first_moment_foot_lh = [
        1.2 * com_foot_lh[0] + first_moment_wheel_link_lh[0],
        1.2 * com_foot_lh[1] + first_moment_wheel_link_lh[1],
        1.2 * com_foot_lh[2] + first_moment_wheel_link_lh[2],
    ];
    s.subtree_first_moment[16] = first_moment_foot_lh;
    let first_moment_ankle_lh = [
        1.2 * world_from_ankle_pitch_lh_p[0] + first_moment_foot_lh[0],
        1.2 * world_from_ankle_pitch_lh_p[1] + first_moment_foot_lh[1],
        1.2 * world_from_ankle_pitch_lh_p[2] + first_moment_foot_lh[2],
    ];
    s.subtree_first_moment[15] = first_moment_ankle_lh;
    let com_shank_lh = [
        world_from_knee_pitch_lh_p[0] - 0.10683357100396648 * world_from_shank_lh_x[0]
            + 0.026202826308252554 * world_from_shank_lh_y[0]
            + 0.097 * world_from_hip_lh_y[0],
        world_from_knee_pitch_lh_p[1] - 0.10683357100396648 * world_from_shank_lh_x[1]
            + 0.026202826308252554 * world_from_shank_lh_y[1]
            + 0.097 * world_from_hip_lh_y[1],
        world_from_knee_pitch_lh_p[2] - 0.10683357100396648 * world_from_shank_lh_x[2]
            + 0.026202826308252554 * world_from_shank_lh_y[2]
            + 0.097 * world_from_hip_lh_y[2],
    ];
    let first_moment_shank_lh = [
        1.9 * com_shank_lh[0] + first_moment_ankle_lh[0],
        1.9 * com_shank_lh[1] + first_moment_ankle_lh[1],
        1.9 * com_shank_lh[2] + first_moment_ankle_lh[2],
    ];
    s.subtree_first_moment[14] = first_moment_shank_lh;
    let com_thigh_lh = [
        world_from_hip_pitch_lh_p[0] - 0.1283502956113801 * world_from_thigh_lh_x[0]
            - 0.020644651037771203 * world_from_thigh_lh_y[0],
        world_from_hip_pitch_lh_p[1] - 0.1283502956113801 * world_from_thigh_lh_x[1]
            - 0.020644651037771203 * world_from_thigh_lh_y[1],
        world_from_hip_pitch_lh_p[2] - 0.1283502956113801 * world_from_thigh_lh_x[2]
            - 0.020644651037771203 * world_from_thigh_lh_y[2],
    ];
    let first_moment_thigh_lh = [
        2.7 * com_thigh_lh[0] + first_moment_shank_lh[0],
        2.7 * com_thigh_lh[1] + first_moment_shank_lh[1],
        2.7 * com_thigh_lh[2] + first_moment_shank_lh[2],
    ];
    s.subtree_first_moment[13] = first_moment_thigh_lh;
    let com_hip_lh = [
        world_from_hip_yaw_lh_p[0] - 0.035 * world_from_pelvis_z[0],
        world_from_hip_yaw_lh_p[1] - 0.035 * world_from_pelvis_z[1],
        world_from_hip_yaw_lh_p[2] - 0.035 * world_from_pelvis_z[2],
    ];
    let first_moment_hip_lh = [
        1.9 * com_hip_lh[0] + first_moment_thigh_lh[0],
        1.9 * com_hip_lh[1] + first_moment_thigh_lh[1],
        1.9 * com_hip_lh[2] + first_moment_thigh_lh[2],
    ];
    s.subtree_first_moment[12] = first_moment_hip_lh;
    let first_moment_wheel_link_rf = [
        1.7 * world_from_wheel_rf_p[0],
        1.7 * world_from_wheel_rf_p[1],
        1.7 * world_from_wheel_rf_p[2],
    ];
    s.subtree_first_moment[11] = first_moment_wheel_link_rf;
    let com_foot_rf = [
        world_from_ankle_pitch_rf_p[0] - 0.08 * world_from_ankle_rf_x[0],
        world_from_ankle_pitch_rf_p[1] - 0.08 * world_from_ankle_rf_x[1],
        world_from_ankle_pitch_rf_p[2] - 0.08 * world_from_ankle_rf_x[2],
    ];
    let first_moment_foot_rf = [
        1.2 * com_foot_rf[0] + first_moment_wheel_link_rf[0],
        1.2 * com_foot_rf[1] + first_moment_wheel_link_rf[1],
        1.2 * com_foot_rf[2] + first_moment_wheel_link_rf[2],
    ];
    s.subtree_first_moment[10] = first_moment_foot_rf;
    let first_moment_ankle_rf = [
        1.2 * world_from_ankle_pitch_rf_p[0] + first_moment_foot_rf[0],
        1.2 * world_from_ankle_pitch_rf_p[1] + first_moment_foot_rf[1],
        1.2 * world_from_ankle_pitch_rf_p[2] + first_moment_foot_rf[2],
    ];
    s.subtree_first_moment[9] = first_moment_ankle_rf;
    let com_shank_rf = [
        world_from_knee_pitch_rf_p[0] - 0.10683357100396648 * world_from_shank_rf_x[0]
            - 0.026202826308252554 * world_from_shank_rf_y[0]
            - 0.097 * world_from_hip_rf_y[0],
        world_from_knee_pitch_rf_p[1] - 0.10683357100396648 * world_from_shank_rf_x[1]
            - 0.026202826308252554 * world_from_shank_rf_y[1]
            - 0.097 * world_from_hip_rf_y[1],
        world_from_knee_pitch_rf_p[2] - 0.10683357100396648 * world_from_shank_rf_x[2]
            - 0.026202826308252554 * world_from_shank_rf_y[2]
            - 0.097 * world_from_hip_rf_y[2],
    ];
    let first_moment_shank_rf = [
        1.9 * com_shank_rf[0] + first_moment_ankle_rf[0],
        1.9 * com_shank_rf[1] + first_moment_ankle_rf[1],
        1.9 * com_shank_rf[2] + first_moment_ankle_rf[2],
    ];
    s.subtree_first_moment[8] = first_moment_shank_rf;
    let com_thigh_rf = [
        world_from_hip_pitch_rf_p[0] - 0.1283502956113801 * world_from_thigh_rf_x[0]
            + 0.020644651037771203 * world_from_thigh_rf_y[0],
        world_from_hip_pitch_rf_p[1] - 0.1283502956113801 * world_from_thigh_rf_x[1]
            + 0.020644651037771203 * world_from_thigh_rf_y[1],
        world_from_hip_pitch_rf_p[2] - 0.1283502956113801 * world_from_thigh_rf_x[2]
            + 0.020644651037771203 * world_from_thigh_rf_y[2],
    ];
    let first_moment_thigh_rf = [
        2.7 * com_thigh_rf[0] + first_moment_shank_rf[0],
        2.7 * com_thigh_rf[1] + first_moment_shank_rf[1],
        2.7 * com_thigh_rf[2] + first_moment_shank_rf[2],
    ];
    s.subtree_first_moment[7] = first_moment_thigh_rf;
    let com_hip_rf = [
        world_from_hip_yaw_rf_p[0] - 0.035 * world_from_pelvis_z[0],
        world_from_hip_yaw_rf_p[1] - 0.035 * world_from_pelvis_z[1],
        world_from_hip_yaw_rf_p[2] - 0.035 * world_from_pelvis_z[2],
    ];
    let first_moment_hip_rf = [
        1.9 * com_hip_rf[0] + first_moment_thigh_rf[0],
        1.9 * com_hip_rf[1] + first_moment_thigh_rf[1],
        1.9 * com_hip_rf[2] + first_moment_thigh_rf[2],
    ];
    s.subtree_first_moment[6] = first_moment_hip_rf;
    let first_moment_wheel_link_lf = [
        1.7 * world_from_wheel_lf_p[0],
        1.7 * world_from_wheel_lf_p[1],
        1.7 * world_from_wheel_lf_p[2],
    ];
    s.subtree_first_moment[5] = first_moment_wheel_link_lf;
    let com_foot_lf = [
        world_from_ankle_pitch_lf_p[0] - 0.08 * world_from_ankle_lf_x[0],
        world_from_ankle_pitch_lf_p[1] - 0.08 * world_from_ankle_lf_x[1],
        world_from_ankle_pitch_lf_p[2] - 0.08 * world_from_ankle_lf_x[2],
    ];
    let first_moment_foot_lf = [
        1.2 * com_foot_lf[0] + first_moment_wheel_link_lf[0],
        1.2 * com_foot_lf[1] + first_moment_wheel_link_lf[1],
        1.2 * com_foot_lf[2] + first_moment_wheel_link_lf[2],
    ];
    s.subtree_first_moment[4] = first_moment_foot_lf;
    let first_moment_ankle_lf = [
        1.2 * world_from_ankle_pitch_lf_p[0] + first_moment_foot_lf[0],
        1.2 * world_from_ankle_pitch_lf_p[1] + first_moment_foot_lf[1],
        1.2 * world_from_ankle_pitch_lf_p[2] + first_moment_foot_lf[2],
    ];
    s.subtree_first_moment[3] = first_moment_ankle_lf;
    let com_shank_lf = [
        world_from_knee_pitch_lf_p[0] - 0.10683357100396648 * world_from_shank_lf_x[0]
            - 0.026202826308252554 * world_from_shank_lf_y[0]
            + 0.097 * world_from_hip_lf_y[0],
        world_from_knee_pitch_lf_p[1] - 0.10683357100396648 * world_from_shank_lf_x[1]
            - 0.026202826308252554 * world_from_shank_lf_y[1]
            + 0.097 * world_from_hip_lf_y[1],
        world_from_knee_pitch_lf_p[2] - 0.10683357100396648 * world_from_shank_lf_x[2]
            - 0.026202826308252554 * world_from_shank_lf_y[2]
            + 0.097 * world_from_hip_lf_y[2],
    ];
    let first_moment_shank_lf = [
        1.9 * com_shank_lf[0] + first_moment_ankle_lf[0],
        1.9 * com_shank_lf[1] + first_moment_ankle_lf[1],
        1.9 * com_shank_lf[2] + first_moment_ankle_lf[2],
    ];
    s.subtree_first_moment[2] = first_moment_shank_lf;
    let com_thigh_lf = [
        world_from_hip_pitch_lf_p[0] - 0.1283502956113801 * world_from_thigh_lf_x[0]
            + 0.020644651037771203 * world_from_thigh_lf_y[0],
        world_from_hip_pitch_lf_p[1] - 0.1283502956113801 * world_from_thigh_lf_x[1]
            + 0.020644651037771203 * world_from_thigh_lf_y[1],
        world_from_hip_pitch_lf_p[2] - 0.1283502956113801 * world_from_thigh_lf_x[2]
            + 0.020644651037771203 * world_from_thigh_lf_y[2],
    ];
    let first_moment_thigh_lf = [
        2.7 * com_thigh_lf[0] + first_moment_shank_lf[0],
        2.7 * com_thigh_lf[1] + first_moment_shank_lf[1],
        2.7 * com_thigh_lf[2] + first_moment_shank_lf[2],
    ];
    s.subtree_first_moment[1] = first_moment_thigh_lf;
    let com_hip_lf = [
        world_from_hip_yaw_lf_p[0] - 0.035 * world_from_pelvis_z[0],
        world_from_hip_yaw_lf_p[1] - 0.035 * world_from_pelvis_z[1],
        world_from_hip_yaw_lf_p[2] - 0.035 * world_from_pelvis_z[2],
    ];
    let first_moment_hip_lf = [
        1.9 * com_hip_lf[0] + first_moment_thigh_lf[0],
        1.9 * com_hip_lf[1] + first_moment_thigh_lf[1],
        1.9 * com_hip_lf[2] + first_moment_thigh_lf[2],
    ];
    s.subtree_first_moment[0] = first_moment_hip_lf;
    let com_pelvis = [
        world_from_pelvis_p[0] - 0.1 * world_from_pelvis_x[0],
        world_from_pelvis_p[1] - 0.1 * world_from_pelvis_x[1],
        world_from_pelvis_p[2] - 0.1 * world_from_pelvis_x[2],
    ];
    let first_moment_pelvis = [
        16.5 * com_pelvis[0] + first_moment_hip_lf[0] + first_moment_hip_rf[0]
            + first_moment_hip_lh[0] + first_moment_hip_rh[0] + first_moment_torso[0],
        16.5 * com_pelvis[1] + first_moment_hip_lf[1] + first_moment_hip_rf[1]
            + first_moment_hip_lh[1] + first_moment_hip_rh[1] + first_moment_torso[1],
        16.5 * com_pelvis[2] + first_moment_hip_lf[2] + first_moment_hip_rf[2]
            + first_moment_hip_lh[2] + first_moment_hip_rh[2] + first_moment_torso[2],
    ];
    let com = [
        0.010869565217391306 * first_moment_pelvis[0],
        0.010869565217391306 * first_moment_pelvis[1],
        0.010869565217391306 * first_moment_pelvis[2],
    ];
    s.com = com;
}
/// Jacobian of `frame` (6 x NV, rows [linear; angular], world-aligned at the frame origin),
/// written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian(s: &State, frame: Frame, out: &mut DMatrixViewMut<'_, f64>) {
    match frame {
        Frame::Pelvis => frame_jacobian_pelvis(s, out),
        Frame::Torso => frame_jacobian_torso(s, out),
        Frame::WheelHubLf => frame_jacobian_wheel_hub_lf(s, out),
        Frame::WheelHubRf => frame_jacobian_wheel_hub_rf(s, out),
        Frame::WheelHubLh => frame_jacobian_wheel_hub_lh(s, out),
        Frame::WheelHubRh => frame_jacobian_wheel_hub_rh(s, out),
        Frame::Imu => frame_jacobian_imu(s, out),
    }
}
/// Writes column `c` of a 6-row matrix (its rows are contiguous in a column-major view).
#[inline(always)]
fn set_column6(out: &mut DMatrixViewMut<'_, f64>, c: usize, value: [f64; 6]) {
    let mut column = out.column_mut(c);
    if let Ok(column) = <&mut [f64; 6]>::try_from(column.as_mut_slice()) {
        *column = value;
    }
}
/// Writes column `c` of a 3-row matrix.
#[inline(always)]
fn set_column3(out: &mut DMatrixViewMut<'_, f64>, c: usize, value: [f64; 3]) {
    let mut column = out.column_mut(c);
    if let Ok(column) = <&mut [f64; 3]>::try_from(column.as_mut_slice()) {
        *column = value;
    }
}
/// Jacobian of frame `pelvis` (6 x NV, rows [linear; angular], world-aligned at the frame origin), written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian_pelvis(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 6 || out.ncols() != NV {
        return;
    }
    let p = s.frame_position[0];
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = p;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column6(out, 0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 1, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 2, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        set_column6(out, 3, [0.0, -r[2], r[1], 1.0, 0.0, 0.0]);
        set_column6(out, 4, [r[2], 0.0, -r[0], 0.0, 1.0, 0.0]);
        set_column6(out, 5, [-r[1], r[0], 0.0, 0.0, 0.0, 1.0]);
    }
    set_column6(out, 6, [0.0; 6]);
    set_column6(out, 7, [0.0; 6]);
    set_column6(out, 8, [0.0; 6]);
    set_column6(out, 9, [0.0; 6]);
    set_column6(out, 10, [0.0; 6]);
    set_column6(out, 11, [0.0; 6]);
    set_column6(out, 12, [0.0; 6]);
    set_column6(out, 13, [0.0; 6]);
    set_column6(out, 14, [0.0; 6]);
    set_column6(out, 15, [0.0; 6]);
    set_column6(out, 16, [0.0; 6]);
    set_column6(out, 17, [0.0; 6]);
    set_column6(out, 18, [0.0; 6]);
    set_column6(out, 19, [0.0; 6]);
    set_column6(out, 20, [0.0; 6]);
    set_column6(out, 21, [0.0; 6]);
    set_column6(out, 22, [0.0; 6]);
    set_column6(out, 23, [0.0; 6]);
    set_column6(out, 24, [0.0; 6]);
    set_column6(out, 25, [0.0; 6]);
    set_column6(out, 26, [0.0; 6]);
    set_column6(out, 27, [0.0; 6]);
    set_column6(out, 28, [0.0; 6]);
    set_column6(out, 29, [0.0; 6]);
    set_column6(out, 30, [0.0; 6]);
    set_column6(out, 31, [0.0; 6]);
    set_column6(out, 32, [0.0; 6]);
    set_column6(out, 33, [0.0; 6]);
    set_column6(out, 34, [0.0; 6]);
    set_column6(out, 35, [0.0; 6]);
    set_column6(out, 36, [0.0; 6]);
    set_column6(out, 37, [0.0; 6]);
    set_column6(out, 38, [0.0; 6]);
    set_column6(out, 39, [0.0; 6]);
    set_column6(out, 40, [0.0; 6]);
    set_column6(out, 41, [0.0; 6]);
    set_column6(out, 42, [0.0; 6]);
    set_column6(out, 43, [0.0; 6]);
    set_column6(out, 44, [0.0; 6]);
    set_column6(out, 45, [0.0; 6]);
    set_column6(out, 46, [0.0; 6]);
}
/// Jacobian of frame `torso` (6 x NV, rows [linear; angular], world-aligned at the frame origin), written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian_torso(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 6 || out.ncols() != NV {
        return;
    }
    let p = s.frame_position[1];
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = p;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column6(out, 0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 1, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 2, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        set_column6(out, 3, [0.0, -r[2], r[1], 1.0, 0.0, 0.0]);
        set_column6(out, 4, [r[2], 0.0, -r[0], 0.0, 1.0, 0.0]);
        set_column6(out, 5, [-r[1], r[0], 0.0, 0.0, 0.0, 1.0]);
    }
    set_column6(out, 6, [0.0; 6]);
    set_column6(out, 7, [0.0; 6]);
    set_column6(out, 8, [0.0; 6]);
    set_column6(out, 9, [0.0; 6]);
    set_column6(out, 10, [0.0; 6]);
    set_column6(out, 11, [0.0; 6]);
    set_column6(out, 12, [0.0; 6]);
    set_column6(out, 13, [0.0; 6]);
    set_column6(out, 14, [0.0; 6]);
    set_column6(out, 15, [0.0; 6]);
    set_column6(out, 16, [0.0; 6]);
    set_column6(out, 17, [0.0; 6]);
    set_column6(out, 18, [0.0; 6]);
    set_column6(out, 19, [0.0; 6]);
    set_column6(out, 20, [0.0; 6]);
    set_column6(out, 21, [0.0; 6]);
    set_column6(out, 22, [0.0; 6]);
    set_column6(out, 23, [0.0; 6]);
    set_column6(out, 24, [0.0; 6]);
    set_column6(out, 25, [0.0; 6]);
    set_column6(out, 26, [0.0; 6]);
    set_column6(out, 27, [0.0; 6]);
    set_column6(out, 28, [0.0; 6]);
    set_column6(out, 29, [0.0; 6]);
    // torso_yaw: column 30
    {
        let a = s.joint_axis[24];
        let o = s.joint_origin[24];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            30,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    set_column6(out, 31, [0.0; 6]);
    set_column6(out, 32, [0.0; 6]);
    set_column6(out, 33, [0.0; 6]);
    set_column6(out, 34, [0.0; 6]);
    set_column6(out, 35, [0.0; 6]);
    set_column6(out, 36, [0.0; 6]);
    set_column6(out, 37, [0.0; 6]);
    set_column6(out, 38, [0.0; 6]);
    set_column6(out, 39, [0.0; 6]);
    set_column6(out, 40, [0.0; 6]);
    set_column6(out, 41, [0.0; 6]);
    set_column6(out, 42, [0.0; 6]);
    set_column6(out, 43, [0.0; 6]);
    set_column6(out, 44, [0.0; 6]);
    set_column6(out, 45, [0.0; 6]);
    set_column6(out, 46, [0.0; 6]);
}
/// Jacobian of frame `wheel_hub_lf` (6 x NV, rows [linear; angular], world-aligned at the frame origin), written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian_wheel_hub_lf(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 6 || out.ncols() != NV {
        return;
    }
    let p = s.frame_position[2];
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = p;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column6(out, 0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 1, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 2, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        set_column6(out, 3, [0.0, -r[2], r[1], 1.0, 0.0, 0.0]);
        set_column6(out, 4, [r[2], 0.0, -r[0], 0.0, 1.0, 0.0]);
        set_column6(out, 5, [-r[1], r[0], 0.0, 0.0, 0.0, 1.0]);
    }
    // hip_yaw_lf: column 6
    {
        let a = s.joint_axis[0];
        let o = s.joint_origin[0];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            6,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // hip_pitch_lf: column 7
    {
        let a = s.joint_axis[1];
        let o = s.joint_origin[1];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            7,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // knee_pitch_lf: column 8
    {
        let a = s.joint_axis[2];
        let o = s.joint_origin[2];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            8,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_pitch_lf: column 9
    {
        let a = s.joint_axis[3];
        let o = s.joint_origin[3];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            9,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_yaw_lf: column 10
    {
        let a = s.joint_axis[4];
        let o = s.joint_origin[4];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            10,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    set_column6(out, 11, [0.0; 6]);
    set_column6(out, 12, [0.0; 6]);
    set_column6(out, 13, [0.0; 6]);
    set_column6(out, 14, [0.0; 6]);
    set_column6(out, 15, [0.0; 6]);
    set_column6(out, 16, [0.0; 6]);
    set_column6(out, 17, [0.0; 6]);
    set_column6(out, 18, [0.0; 6]);
    set_column6(out, 19, [0.0; 6]);
    set_column6(out, 20, [0.0; 6]);
    set_column6(out, 21, [0.0; 6]);
    set_column6(out, 22, [0.0; 6]);
    set_column6(out, 23, [0.0; 6]);
    set_column6(out, 24, [0.0; 6]);
    set_column6(out, 25, [0.0; 6]);
    set_column6(out, 26, [0.0; 6]);
    set_column6(out, 27, [0.0; 6]);
    set_column6(out, 28, [0.0; 6]);
    set_column6(out, 29, [0.0; 6]);
    set_column6(out, 30, [0.0; 6]);
    set_column6(out, 31, [0.0; 6]);
    set_column6(out, 32, [0.0; 6]);
    set_column6(out, 33, [0.0; 6]);
    set_column6(out, 34, [0.0; 6]);
    set_column6(out, 35, [0.0; 6]);
    set_column6(out, 36, [0.0; 6]);
    set_column6(out, 37, [0.0; 6]);
    set_column6(out, 38, [0.0; 6]);
    set_column6(out, 39, [0.0; 6]);
    set_column6(out, 40, [0.0; 6]);
    set_column6(out, 41, [0.0; 6]);
    set_column6(out, 42, [0.0; 6]);
    set_column6(out, 43, [0.0; 6]);
    set_column6(out, 44, [0.0; 6]);
    set_column6(out, 45, [0.0; 6]);
    set_column6(out, 46, [0.0; 6]);
}
/// Jacobian of frame `wheel_hub_rf` (6 x NV, rows [linear; angular], world-aligned at the frame origin), written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian_wheel_hub_rf(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 6 || out.ncols() != NV {
        return;
    }
    let p = s.frame_position[3];
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = p;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column6(out, 0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 1, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 2, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        set_column6(out, 3, [0.0, -r[2], r[1], 1.0, 0.0, 0.0]);
        set_column6(out, 4, [r[2], 0.0, -r[0], 0.0, 1.0, 0.0]);
        set_column6(out, 5, [-r[1], r[0], 0.0, 0.0, 0.0, 1.0]);
    }
    set_column6(out, 6, [0.0; 6]);
    set_column6(out, 7, [0.0; 6]);
    set_column6(out, 8, [0.0; 6]);
    set_column6(out, 9, [0.0; 6]);
    set_column6(out, 10, [0.0; 6]);
    set_column6(out, 11, [0.0; 6]);
    // hip_yaw_rf: column 12
    {
        let a = s.joint_axis[6];
        let o = s.joint_origin[6];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            12,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // hip_pitch_rf: column 13
    {
        let a = s.joint_axis[7];
        let o = s.joint_origin[7];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            13,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // knee_pitch_rf: column 14
    {
        let a = s.joint_axis[8];
        let o = s.joint_origin[8];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            14,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_pitch_rf: column 15
    {
        let a = s.joint_axis[9];
        let o = s.joint_origin[9];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            15,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_yaw_rf: column 16
    {
        let a = s.joint_axis[10];
        let o = s.joint_origin[10];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            16,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    set_column6(out, 17, [0.0; 6]);
    set_column6(out, 18, [0.0; 6]);
    set_column6(out, 19, [0.0; 6]);
    set_column6(out, 20, [0.0; 6]);
    set_column6(out, 21, [0.0; 6]);
    set_column6(out, 22, [0.0; 6]);
    set_column6(out, 23, [0.0; 6]);
    set_column6(out, 24, [0.0; 6]);
    set_column6(out, 25, [0.0; 6]);
    set_column6(out, 26, [0.0; 6]);
    set_column6(out, 27, [0.0; 6]);
    set_column6(out, 28, [0.0; 6]);
    set_column6(out, 29, [0.0; 6]);
    set_column6(out, 30, [0.0; 6]);
    set_column6(out, 31, [0.0; 6]);
    set_column6(out, 32, [0.0; 6]);
    set_column6(out, 33, [0.0; 6]);
    set_column6(out, 34, [0.0; 6]);
    set_column6(out, 35, [0.0; 6]);
    set_column6(out, 36, [0.0; 6]);
    set_column6(out, 37, [0.0; 6]);
    set_column6(out, 38, [0.0; 6]);
    set_column6(out, 39, [0.0; 6]);
    set_column6(out, 40, [0.0; 6]);
    set_column6(out, 41, [0.0; 6]);
    set_column6(out, 42, [0.0; 6]);
    set_column6(out, 43, [0.0; 6]);
    set_column6(out, 44, [0.0; 6]);
    set_column6(out, 45, [0.0; 6]);
    set_column6(out, 46, [0.0; 6]);
}
/// Jacobian of frame `wheel_hub_lh` (6 x NV, rows [linear; angular], world-aligned at the frame origin), written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian_wheel_hub_lh(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 6 || out.ncols() != NV {
        return;
    }
    let p = s.frame_position[4];
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = p;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column6(out, 0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 1, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 2, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        set_column6(out, 3, [0.0, -r[2], r[1], 1.0, 0.0, 0.0]);
        set_column6(out, 4, [r[2], 0.0, -r[0], 0.0, 1.0, 0.0]);
        set_column6(out, 5, [-r[1], r[0], 0.0, 0.0, 0.0, 1.0]);
    }
    set_column6(out, 6, [0.0; 6]);
    set_column6(out, 7, [0.0; 6]);
    set_column6(out, 8, [0.0; 6]);
    set_column6(out, 9, [0.0; 6]);
    set_column6(out, 10, [0.0; 6]);
    set_column6(out, 11, [0.0; 6]);
    set_column6(out, 12, [0.0; 6]);
    set_column6(out, 13, [0.0; 6]);
    set_column6(out, 14, [0.0; 6]);
    set_column6(out, 15, [0.0; 6]);
    set_column6(out, 16, [0.0; 6]);
    set_column6(out, 17, [0.0; 6]);
    // hip_yaw_lh: column 18
    {
        let a = s.joint_axis[12];
        let o = s.joint_origin[12];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            18,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // hip_pitch_lh: column 19
    {
        let a = s.joint_axis[13];
        let o = s.joint_origin[13];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            19,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // knee_pitch_lh: column 20
    {
        let a = s.joint_axis[14];
        let o = s.joint_origin[14];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            20,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_pitch_lh: column 21
    {
        let a = s.joint_axis[15];
        let o = s.joint_origin[15];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            21,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_yaw_lh: column 22
    {
        let a = s.joint_axis[16];
        let o = s.joint_origin[16];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            22,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    set_column6(out, 23, [0.0; 6]);
    set_column6(out, 24, [0.0; 6]);
    set_column6(out, 25, [0.0; 6]);
    set_column6(out, 26, [0.0; 6]);
    set_column6(out, 27, [0.0; 6]);
    set_column6(out, 28, [0.0; 6]);
    set_column6(out, 29, [0.0; 6]);
    set_column6(out, 30, [0.0; 6]);
    set_column6(out, 31, [0.0; 6]);
    set_column6(out, 32, [0.0; 6]);
    set_column6(out, 33, [0.0; 6]);
    set_column6(out, 34, [0.0; 6]);
    set_column6(out, 35, [0.0; 6]);
    set_column6(out, 36, [0.0; 6]);
    set_column6(out, 37, [0.0; 6]);
    set_column6(out, 38, [0.0; 6]);
    set_column6(out, 39, [0.0; 6]);
    set_column6(out, 40, [0.0; 6]);
    set_column6(out, 41, [0.0; 6]);
    set_column6(out, 42, [0.0; 6]);
    set_column6(out, 43, [0.0; 6]);
    set_column6(out, 44, [0.0; 6]);
    set_column6(out, 45, [0.0; 6]);
    set_column6(out, 46, [0.0; 6]);
}
/// Jacobian of frame `wheel_hub_rh` (6 x NV, rows [linear; angular], world-aligned at the frame origin), written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian_wheel_hub_rh(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 6 || out.ncols() != NV {
        return;
    }
    let p = s.frame_position[5];
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = p;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column6(out, 0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 1, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 2, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        set_column6(out, 3, [0.0, -r[2], r[1], 1.0, 0.0, 0.0]);
        set_column6(out, 4, [r[2], 0.0, -r[0], 0.0, 1.0, 0.0]);
        set_column6(out, 5, [-r[1], r[0], 0.0, 0.0, 0.0, 1.0]);
    }
    set_column6(out, 6, [0.0; 6]);
    set_column6(out, 7, [0.0; 6]);
    set_column6(out, 8, [0.0; 6]);
    set_column6(out, 9, [0.0; 6]);
    set_column6(out, 10, [0.0; 6]);
    set_column6(out, 11, [0.0; 6]);
    set_column6(out, 12, [0.0; 6]);
    set_column6(out, 13, [0.0; 6]);
    set_column6(out, 14, [0.0; 6]);
    set_column6(out, 15, [0.0; 6]);
    set_column6(out, 16, [0.0; 6]);
    set_column6(out, 17, [0.0; 6]);
    set_column6(out, 18, [0.0; 6]);
    set_column6(out, 19, [0.0; 6]);
    set_column6(out, 20, [0.0; 6]);
    set_column6(out, 21, [0.0; 6]);
    set_column6(out, 22, [0.0; 6]);
    set_column6(out, 23, [0.0; 6]);
    // hip_yaw_rh: column 24
    {
        let a = s.joint_axis[18];
        let o = s.joint_origin[18];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            24,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // hip_pitch_rh: column 25
    {
        let a = s.joint_axis[19];
        let o = s.joint_origin[19];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            25,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // knee_pitch_rh: column 26
    {
        let a = s.joint_axis[20];
        let o = s.joint_origin[20];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            26,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_pitch_rh: column 27
    {
        let a = s.joint_axis[21];
        let o = s.joint_origin[21];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            27,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    // ankle_yaw_rh: column 28
    {
        let a = s.joint_axis[22];
        let o = s.joint_origin[22];
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        set_column6(
            out,
            28,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
                a[0],
                a[1],
                a[2],
            ],
        );
    }
    set_column6(out, 29, [0.0; 6]);
    set_column6(out, 30, [0.0; 6]);
    set_column6(out, 31, [0.0; 6]);
    set_column6(out, 32, [0.0; 6]);
    set_column6(out, 33, [0.0; 6]);
    set_column6(out, 34, [0.0; 6]);
    set_column6(out, 35, [0.0; 6]);
    set_column6(out, 36, [0.0; 6]);
    set_column6(out, 37, [0.0; 6]);
    set_column6(out, 38, [0.0; 6]);
    set_column6(out, 39, [0.0; 6]);
    set_column6(out, 40, [0.0; 6]);
    set_column6(out, 41, [0.0; 6]);
    set_column6(out, 42, [0.0; 6]);
    set_column6(out, 43, [0.0; 6]);
    set_column6(out, 44, [0.0; 6]);
    set_column6(out, 45, [0.0; 6]);
    set_column6(out, 46, [0.0; 6]);
}
/// Jacobian of frame `imu` (6 x NV, rows [linear; angular], world-aligned at the frame origin), written into `out` in full. Does nothing if `out` is not 6 x NV.
pub fn frame_jacobian_imu(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 6 || out.ncols() != NV {
        return;
    }
    let p = s.frame_position[6];
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = p;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column6(out, 0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 1, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        set_column6(out, 2, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        set_column6(out, 3, [0.0, -r[2], r[1], 1.0, 0.0, 0.0]);
        set_column6(out, 4, [r[2], 0.0, -r[0], 0.0, 1.0, 0.0]);
        set_column6(out, 5, [-r[1], r[0], 0.0, 0.0, 0.0, 1.0]);
    }
    set_column6(out, 6, [0.0; 6]);
    set_column6(out, 7, [0.0; 6]);
    set_column6(out, 8, [0.0; 6]);
    set_column6(out, 9, [0.0; 6]);
    set_column6(out, 10, [0.0; 6]);
    set_column6(out, 11, [0.0; 6]);
    set_column6(out, 12, [0.0; 6]);
    set_column6(out, 13, [0.0; 6]);
    set_column6(out, 14, [0.0; 6]);
    set_column6(out, 15, [0.0; 6]);
    set_column6(out, 16, [0.0; 6]);
    set_column6(out, 17, [0.0; 6]);
    set_column6(out, 18, [0.0; 6]);
    set_column6(out, 19, [0.0; 6]);
    set_column6(out, 20, [0.0; 6]);
    set_column6(out, 21, [0.0; 6]);
    set_column6(out, 22, [0.0; 6]);
    set_column6(out, 23, [0.0; 6]);
    set_column6(out, 24, [0.0; 6]);
    set_column6(out, 25, [0.0; 6]);
    set_column6(out, 26, [0.0; 6]);
    set_column6(out, 27, [0.0; 6]);
    set_column6(out, 28, [0.0; 6]);
    set_column6(out, 29, [0.0; 6]);
    set_column6(out, 30, [0.0; 6]);
    set_column6(out, 31, [0.0; 6]);
    set_column6(out, 32, [0.0; 6]);
    set_column6(out, 33, [0.0; 6]);
    set_column6(out, 34, [0.0; 6]);
    set_column6(out, 35, [0.0; 6]);
    set_column6(out, 36, [0.0; 6]);
    set_column6(out, 37, [0.0; 6]);
    set_column6(out, 38, [0.0; 6]);
    set_column6(out, 39, [0.0; 6]);
    set_column6(out, 40, [0.0; 6]);
    set_column6(out, 41, [0.0; 6]);
    set_column6(out, 42, [0.0; 6]);
    set_column6(out, 43, [0.0; 6]);
    set_column6(out, 44, [0.0; 6]);
    set_column6(out, 45, [0.0; 6]);
    set_column6(out, 46, [0.0; 6]);
}
/// Jacobian of the centre of mass (3 x NV, world frame), written into `out` in full:
/// column j is (1/M) a_j x (h_j - m_j o_j) for the first moment h_j and mass m_j of the
/// bodies moved by joint j. Does nothing if `out` is not 3 x NV.
pub fn com_jacobian(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
    if out.nrows() != 3 || out.ncols() != NV {
        return;
    }
    // floating base: linear columns [I; 0], angular columns [-[x - p]x; I]
    {
        let x = s.com;
        let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
        set_column3(out, 0, [1.0, 0.0, 0.0]);
        set_column3(out, 1, [0.0, 1.0, 0.0]);
        set_column3(out, 2, [0.0, 0.0, 1.0]);
        set_column3(out, 3, [0.0, -r[2], r[1]]);
        set_column3(out, 4, [r[2], 0.0, -r[0]]);
        set_column3(out, 5, [-r[1], r[0], 0.0]);
    }
    // hip_yaw_lf: column 6, subtree mass 10.6000 kg
    {
        let a = s.joint_axis[0];
        let o = s.joint_origin[0];
        let h = s.subtree_first_moment[0];
        let d = [
            h[0] * 0.010869565217391306 - 0.11521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.11521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.11521739130434784 * o[2],
        ];
        set_column3(
            out,
            6,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // hip_pitch_lf: column 7, subtree mass 8.7000 kg
    {
        let a = s.joint_axis[1];
        let o = s.joint_origin[1];
        let h = s.subtree_first_moment[1];
        let d = [
            h[0] * 0.010869565217391306 - 0.09456521739130436 * o[0],
            h[1] * 0.010869565217391306 - 0.09456521739130436 * o[1],
            h[2] * 0.010869565217391306 - 0.09456521739130436 * o[2],
        ];
        set_column3(
            out,
            7,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // knee_pitch_lf: column 8, subtree mass 6.0000 kg
    {
        let a = s.joint_axis[2];
        let o = s.joint_origin[2];
        let h = s.subtree_first_moment[2];
        let d = [
            h[0] * 0.010869565217391306 - 0.06521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.06521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.06521739130434784 * o[2],
        ];
        set_column3(
            out,
            8,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_pitch_lf: column 9, subtree mass 4.1000 kg
    {
        let a = s.joint_axis[3];
        let o = s.joint_origin[3];
        let h = s.subtree_first_moment[3];
        let d = [
            h[0] * 0.010869565217391306 - 0.044565217391304354 * o[0],
            h[1] * 0.010869565217391306 - 0.044565217391304354 * o[1],
            h[2] * 0.010869565217391306 - 0.044565217391304354 * o[2],
        ];
        set_column3(
            out,
            9,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_yaw_lf: column 10, subtree mass 2.9000 kg
    {
        let a = s.joint_axis[4];
        let o = s.joint_origin[4];
        let h = s.subtree_first_moment[4];
        let d = [
            h[0] * 0.010869565217391306 - 0.03152173913043479 * o[0],
            h[1] * 0.010869565217391306 - 0.03152173913043479 * o[1],
            h[2] * 0.010869565217391306 - 0.03152173913043479 * o[2],
        ];
        set_column3(
            out,
            10,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // wheel_lf: column 11, subtree mass 1.7000 kg
    {
        let a = s.joint_axis[5];
        let o = s.joint_origin[5];
        let h = s.subtree_first_moment[5];
        let d = [
            h[0] * 0.010869565217391306 - 0.01847826086956522 * o[0],
            h[1] * 0.010869565217391306 - 0.01847826086956522 * o[1],
            h[2] * 0.010869565217391306 - 0.01847826086956522 * o[2],
        ];
        set_column3(
            out,
            11,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // hip_yaw_rf: column 12, subtree mass 10.6000 kg
    {
        let a = s.joint_axis[6];
        let o = s.joint_origin[6];
        let h = s.subtree_first_moment[6];
        let d = [
            h[0] * 0.010869565217391306 - 0.11521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.11521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.11521739130434784 * o[2],
        ];
        set_column3(
            out,
            12,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // hip_pitch_rf: column 13, subtree mass 8.7000 kg
    {
        let a = s.joint_axis[7];
        let o = s.joint_origin[7];
        let h = s.subtree_first_moment[7];
        let d = [
            h[0] * 0.010869565217391306 - 0.09456521739130436 * o[0],
            h[1] * 0.010869565217391306 - 0.09456521739130436 * o[1],
            h[2] * 0.010869565217391306 - 0.09456521739130436 * o[2],
        ];
        set_column3(
            out,
            13,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // knee_pitch_rf: column 14, subtree mass 6.0000 kg
    {
        let a = s.joint_axis[8];
        let o = s.joint_origin[8];
        let h = s.subtree_first_moment[8];
        let d = [
            h[0] * 0.010869565217391306 - 0.06521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.06521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.06521739130434784 * o[2],
        ];
        set_column3(
            out,
            14,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_pitch_rf: column 15, subtree mass 4.1000 kg
    {
        let a = s.joint_axis[9];
        let o = s.joint_origin[9];
        let h = s.subtree_first_moment[9];
        let d = [
            h[0] * 0.010869565217391306 - 0.044565217391304354 * o[0],
            h[1] * 0.010869565217391306 - 0.044565217391304354 * o[1],
            h[2] * 0.010869565217391306 - 0.044565217391304354 * o[2],
        ];
        set_column3(
            out,
            15,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_yaw_rf: column 16, subtree mass 2.9000 kg
    {
        let a = s.joint_axis[10];
        let o = s.joint_origin[10];
        let h = s.subtree_first_moment[10];
        let d = [
            h[0] * 0.010869565217391306 - 0.03152173913043479 * o[0],
            h[1] * 0.010869565217391306 - 0.03152173913043479 * o[1],
            h[2] * 0.010869565217391306 - 0.03152173913043479 * o[2],
        ];
        set_column3(
            out,
            16,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // wheel_rf: column 17, subtree mass 1.7000 kg
    {
        let a = s.joint_axis[11];
        let o = s.joint_origin[11];
        let h = s.subtree_first_moment[11];
        let d = [
            h[0] * 0.010869565217391306 - 0.01847826086956522 * o[0],
            h[1] * 0.010869565217391306 - 0.01847826086956522 * o[1],
            h[2] * 0.010869565217391306 - 0.01847826086956522 * o[2],
        ];
        set_column3(
            out,
            17,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // hip_yaw_lh: column 18, subtree mass 10.6000 kg
    {
        let a = s.joint_axis[12];
        let o = s.joint_origin[12];
        let h = s.subtree_first_moment[12];
        let d = [
            h[0] * 0.010869565217391306 - 0.11521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.11521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.11521739130434784 * o[2],
        ];
        set_column3(
            out,
            18,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // hip_pitch_lh: column 19, subtree mass 8.7000 kg
    {
        let a = s.joint_axis[13];
        let o = s.joint_origin[13];
        let h = s.subtree_first_moment[13];
        let d = [
            h[0] * 0.010869565217391306 - 0.09456521739130436 * o[0],
            h[1] * 0.010869565217391306 - 0.09456521739130436 * o[1],
            h[2] * 0.010869565217391306 - 0.09456521739130436 * o[2],
        ];
        set_column3(
            out,
            19,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // knee_pitch_lh: column 20, subtree mass 6.0000 kg
    {
        let a = s.joint_axis[14];
        let o = s.joint_origin[14];
        let h = s.subtree_first_moment[14];
        let d = [
            h[0] * 0.010869565217391306 - 0.06521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.06521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.06521739130434784 * o[2],
        ];
        set_column3(
            out,
            20,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_pitch_lh: column 21, subtree mass 4.1000 kg
    {
        let a = s.joint_axis[15];
        let o = s.joint_origin[15];
        let h = s.subtree_first_moment[15];
        let d = [
            h[0] * 0.010869565217391306 - 0.044565217391304354 * o[0],
            h[1] * 0.010869565217391306 - 0.044565217391304354 * o[1],
            h[2] * 0.010869565217391306 - 0.044565217391304354 * o[2],
        ];
        set_column3(
            out,
            21,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_yaw_lh: column 22, subtree mass 2.9000 kg
    {
        let a = s.joint_axis[16];
        let o = s.joint_origin[16];
        let h = s.subtree_first_moment[16];
        let d = [
            h[0] * 0.010869565217391306 - 0.03152173913043479 * o[0],
            h[1] * 0.010869565217391306 - 0.03152173913043479 * o[1],
            h[2] * 0.010869565217391306 - 0.03152173913043479 * o[2],
        ];
        set_column3(
            out,
            22,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // wheel_lh: column 23, subtree mass 1.7000 kg
    {
        let a = s.joint_axis[17];
        let o = s.joint_origin[17];
        let h = s.subtree_first_moment[17];
        let d = [
            h[0] * 0.010869565217391306 - 0.01847826086956522 * o[0],
            h[1] * 0.010869565217391306 - 0.01847826086956522 * o[1],
            h[2] * 0.010869565217391306 - 0.01847826086956522 * o[2],
        ];
        set_column3(
            out,
            23,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // hip_yaw_rh: column 24, subtree mass 10.6000 kg
    {
        let a = s.joint_axis[18];
        let o = s.joint_origin[18];
        let h = s.subtree_first_moment[18];
        let d = [
            h[0] * 0.010869565217391306 - 0.11521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.11521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.11521739130434784 * o[2],
        ];
        set_column3(
            out,
            24,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // hip_pitch_rh: column 25, subtree mass 8.7000 kg
    {
        let a = s.joint_axis[19];
        let o = s.joint_origin[19];
        let h = s.subtree_first_moment[19];
        let d = [
            h[0] * 0.010869565217391306 - 0.09456521739130436 * o[0],
            h[1] * 0.010869565217391306 - 0.09456521739130436 * o[1],
            h[2] * 0.010869565217391306 - 0.09456521739130436 * o[2],
        ];
        set_column3(
            out,
            25,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // knee_pitch_rh: column 26, subtree mass 6.0000 kg
    {
        let a = s.joint_axis[20];
        let o = s.joint_origin[20];
        let h = s.subtree_first_moment[20];
        let d = [
            h[0] * 0.010869565217391306 - 0.06521739130434784 * o[0],
            h[1] * 0.010869565217391306 - 0.06521739130434784 * o[1],
            h[2] * 0.010869565217391306 - 0.06521739130434784 * o[2],
        ];
        set_column3(
            out,
            26,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_pitch_rh: column 27, subtree mass 4.1000 kg
    {
        let a = s.joint_axis[21];
        let o = s.joint_origin[21];
        let h = s.subtree_first_moment[21];
        let d = [
            h[0] * 0.010869565217391306 - 0.044565217391304354 * o[0],
            h[1] * 0.010869565217391306 - 0.044565217391304354 * o[1],
            h[2] * 0.010869565217391306 - 0.044565217391304354 * o[2],
        ];
        set_column3(
            out,
            27,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // ankle_yaw_rh: column 28, subtree mass 2.9000 kg
    {
        let a = s.joint_axis[22];
        let o = s.joint_origin[22];
        let h = s.subtree_first_moment[22];
        let d = [
            h[0] * 0.010869565217391306 - 0.03152173913043479 * o[0],
            h[1] * 0.010869565217391306 - 0.03152173913043479 * o[1],
            h[2] * 0.010869565217391306 - 0.03152173913043479 * o[2],
        ];
        set_column3(
            out,
            28,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // wheel_rh: column 29, subtree mass 1.7000 kg
    {
        let a = s.joint_axis[23];
        let o = s.joint_origin[23];
        let h = s.subtree_first_moment[23];
        let d = [
            h[0] * 0.010869565217391306 - 0.01847826086956522 * o[0],
            h[1] * 0.010869565217391306 - 0.01847826086956522 * o[1],
            h[2] * 0.010869565217391306 - 0.01847826086956522 * o[2],
        ];
        set_column3(
            out,
            29,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // torso_yaw: column 30, subtree mass 33.1000 kg
    {
        let a = s.joint_axis[24];
        let o = s.joint_origin[24];
        let h = s.subtree_first_moment[24];
        let d = [
            h[0] * 0.010869565217391306 - 0.35978260869565215 * o[0],
            h[1] * 0.010869565217391306 - 0.35978260869565215 * o[1],
            h[2] * 0.010869565217391306 - 0.35978260869565215 * o[2],
        ];
        set_column3(
            out,
            30,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // neck_yaw: column 31, subtree mass 2.0000 kg
    {
        let a = s.joint_axis[25];
        let o = s.joint_origin[25];
        let h = s.subtree_first_moment[25];
        let d = [
            h[0] * 0.010869565217391306 - 0.02173913043478261 * o[0],
            h[1] * 0.010869565217391306 - 0.02173913043478261 * o[1],
            h[2] * 0.010869565217391306 - 0.02173913043478261 * o[2],
        ];
        set_column3(
            out,
            31,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // neck_pitch: column 32, subtree mass 1.6000 kg
    {
        let a = s.joint_axis[26];
        let o = s.joint_origin[26];
        let h = s.subtree_first_moment[26];
        let d = [
            h[0] * 0.010869565217391306 - 0.01739130434782609 * o[0],
            h[1] * 0.010869565217391306 - 0.01739130434782609 * o[1],
            h[2] * 0.010869565217391306 - 0.01739130434782609 * o[2],
        ];
        set_column3(
            out,
            32,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_l_1: column 33, subtree mass 9.8000 kg
    {
        let a = s.joint_axis[27];
        let o = s.joint_origin[27];
        let h = s.subtree_first_moment[27];
        let d = [
            h[0] * 0.010869565217391306 - 0.10652173913043479 * o[0],
            h[1] * 0.010869565217391306 - 0.10652173913043479 * o[1],
            h[2] * 0.010869565217391306 - 0.10652173913043479 * o[2],
        ];
        set_column3(
            out,
            33,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_l_2: column 34, subtree mass 8.2000 kg
    {
        let a = s.joint_axis[28];
        let o = s.joint_origin[28];
        let h = s.subtree_first_moment[28];
        let d = [
            h[0] * 0.010869565217391306 - 0.08913043478260871 * o[0],
            h[1] * 0.010869565217391306 - 0.08913043478260871 * o[1],
            h[2] * 0.010869565217391306 - 0.08913043478260871 * o[2],
        ];
        set_column3(
            out,
            34,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_l_3: column 35, subtree mass 6.7000 kg
    {
        let a = s.joint_axis[29];
        let o = s.joint_origin[29];
        let h = s.subtree_first_moment[29];
        let d = [
            h[0] * 0.010869565217391306 - 0.07282608695652175 * o[0],
            h[1] * 0.010869565217391306 - 0.07282608695652175 * o[1],
            h[2] * 0.010869565217391306 - 0.07282608695652175 * o[2],
        ];
        set_column3(
            out,
            35,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_l_4: column 36, subtree mass 5.2000 kg
    {
        let a = s.joint_axis[30];
        let o = s.joint_origin[30];
        let h = s.subtree_first_moment[30];
        let d = [
            h[0] * 0.010869565217391306 - 0.05652173913043478 * o[0],
            h[1] * 0.010869565217391306 - 0.05652173913043478 * o[1],
            h[2] * 0.010869565217391306 - 0.05652173913043478 * o[2],
        ];
        set_column3(
            out,
            36,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_l_5: column 37, subtree mass 4.2000 kg
    {
        let a = s.joint_axis[31];
        let o = s.joint_origin[31];
        let h = s.subtree_first_moment[31];
        let d = [
            h[0] * 0.010869565217391306 - 0.04565217391304348 * o[0],
            h[1] * 0.010869565217391306 - 0.04565217391304348 * o[1],
            h[2] * 0.010869565217391306 - 0.04565217391304348 * o[2],
        ];
        set_column3(
            out,
            37,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_l_6: column 38, subtree mass 2.7000 kg
    {
        let a = s.joint_axis[32];
        let o = s.joint_origin[32];
        let h = s.subtree_first_moment[32];
        let d = [
            h[0] * 0.010869565217391306 - 0.029347826086956522 * o[0],
            h[1] * 0.010869565217391306 - 0.029347826086956522 * o[1],
            h[2] * 0.010869565217391306 - 0.029347826086956522 * o[2],
        ];
        set_column3(
            out,
            38,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_l_7: column 39, subtree mass 1.8000 kg
    {
        let a = s.joint_axis[33];
        let o = s.joint_origin[33];
        let h = s.subtree_first_moment[33];
        let d = [
            h[0] * 0.010869565217391306 - 0.01956521739130435 * o[0],
            h[1] * 0.010869565217391306 - 0.01956521739130435 * o[1],
            h[2] * 0.010869565217391306 - 0.01956521739130435 * o[2],
        ];
        set_column3(
            out,
            39,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_r_1: column 40, subtree mass 9.8000 kg
    {
        let a = s.joint_axis[34];
        let o = s.joint_origin[34];
        let h = s.subtree_first_moment[34];
        let d = [
            h[0] * 0.010869565217391306 - 0.10652173913043479 * o[0],
            h[1] * 0.010869565217391306 - 0.10652173913043479 * o[1],
            h[2] * 0.010869565217391306 - 0.10652173913043479 * o[2],
        ];
        set_column3(
            out,
            40,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_r_2: column 41, subtree mass 8.2000 kg
    {
        let a = s.joint_axis[35];
        let o = s.joint_origin[35];
        let h = s.subtree_first_moment[35];
        let d = [
            h[0] * 0.010869565217391306 - 0.08913043478260871 * o[0],
            h[1] * 0.010869565217391306 - 0.08913043478260871 * o[1],
            h[2] * 0.010869565217391306 - 0.08913043478260871 * o[2],
        ];
        set_column3(
            out,
            41,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_r_3: column 42, subtree mass 6.7000 kg
    {
        let a = s.joint_axis[36];
        let o = s.joint_origin[36];
        let h = s.subtree_first_moment[36];
        let d = [
            h[0] * 0.010869565217391306 - 0.07282608695652175 * o[0],
            h[1] * 0.010869565217391306 - 0.07282608695652175 * o[1],
            h[2] * 0.010869565217391306 - 0.07282608695652175 * o[2],
        ];
        set_column3(
            out,
            42,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_r_4: column 43, subtree mass 5.2000 kg
    {
        let a = s.joint_axis[37];
        let o = s.joint_origin[37];
        let h = s.subtree_first_moment[37];
        let d = [
            h[0] * 0.010869565217391306 - 0.05652173913043478 * o[0],
            h[1] * 0.010869565217391306 - 0.05652173913043478 * o[1],
            h[2] * 0.010869565217391306 - 0.05652173913043478 * o[2],
        ];
        set_column3(
            out,
            43,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_r_5: column 44, subtree mass 4.2000 kg
    {
        let a = s.joint_axis[38];
        let o = s.joint_origin[38];
        let h = s.subtree_first_moment[38];
        let d = [
            h[0] * 0.010869565217391306 - 0.04565217391304348 * o[0],
            h[1] * 0.010869565217391306 - 0.04565217391304348 * o[1],
            h[2] * 0.010869565217391306 - 0.04565217391304348 * o[2],
        ];
        set_column3(
            out,
            44,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_r_6: column 45, subtree mass 2.7000 kg
    {
        let a = s.joint_axis[39];
        let o = s.joint_origin[39];
        let h = s.subtree_first_moment[39];
        let d = [
            h[0] * 0.010869565217391306 - 0.029347826086956522 * o[0],
            h[1] * 0.010869565217391306 - 0.029347826086956522 * o[1],
            h[2] * 0.010869565217391306 - 0.029347826086956522 * o[2],
        ];
        set_column3(
            out,
            45,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
    // arm_r_7: column 46, subtree mass 1.8000 kg
    {
        let a = s.joint_axis[40];
        let o = s.joint_origin[40];
        let h = s.subtree_first_moment[40];
        let d = [
            h[0] * 0.010869565217391306 - 0.01956521739130435 * o[0],
            h[1] * 0.010869565217391306 - 0.01956521739130435 * o[1],
            h[2] * 0.010869565217391306 - 0.01956521739130435 * o[2],
        ];
        set_column3(
            out,
            46,
            [
                a[1] * d[2] - a[2] * d[1],
                a[2] * d[0] - a[0] * d[2],
                a[0] * d[1] - a[1] * d[0],
            ],
        );
    }
}
