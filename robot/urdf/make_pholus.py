#!/usr/bin/env python3
"""Writes robot/urdf/pholus.urdf, the project's own model of the wheeled-legged robot Pholus.

Run `python3 robot/urdf/make_pholus.py` from the repository root after editing a figure below, then
commit both files (the build reads only the URDF; this script needs nothing but the standard library).

Sources of the figures (paper Sec. IV; Pholus descends from IIT's Centauro, Kashiri et al. RA-L 2019):
  * 41 actuated joints: 4 legs x (hip_yaw, hip_pitch, knee_pitch, ankle_pitch, ankle_yaw, wheel),
    torso_yaw, two 7-DoF arms, neck_yaw and neck_pitch; 92 kg in all.
  * Leg geometry from Centauro: hip-yaw axes at x = +-0.25 m, y = +-0.125 m, z = -0.0566 m; hip pitch
    0.0625 m below; thigh 0.30 m; shank 0.20 m with a 0.097 m outward offset along the knee axis;
    ankle to wheel centre 0.2374 m; wheel radius 0.078 m (width 0.07 m).
  * Width across the shoulders 0.61 m (between the two first arm-joint origins), overall pelvis length
    0.61 m (the pelvis body), height 1.71 m with the legs straight (ground to the top of the head).

Conventions chosen here (the tests check them):
  * At the neutral pose (all joints 0) the robot stands: legs in their sagittal planes, each knee bent
    by KNEE_BEND_NEUTRAL, front knees pointing forward and hind knees backward (Centauro's sense), the
    ankle-yaw (steering) axes vertical, each wheel centre right below its hip-pitch axis at
    (+-0.25, +-0.222, -0.847) m from the pelvis, and all wheel spin axes along +y.
  * All pitch axes (hips, knees, ankles) and all wheel axes point along +y and all yaw axes along +z,
    for every leg: a positive wheel rate rolls the robot forward at the neutral pose (forward =
    spin axis x ground normal). Front-knee flexion is positive, hind-knee flexion is negative.
  * Every body weighs at least 0.4 kg and gets the inertia of its collision primitive (uniform density),
    so inertias are positive definite and satisfy the triangle inequality.
"""

import math
import os

# ---------------------------------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------------------------------
HIP_X, HIP_Y, HIP_Z = 0.25, 0.125, -0.0566  # hip-yaw origins from the pelvis origin (Centauro)
HIP_PITCH_DROP = 0.0625  # hip yaw -> hip pitch, along the yaw axis
THIGH = 0.30  # hip pitch -> knee
SHANK = 0.20  # knee -> ankle pitch (along the shank)
SHANK_OFFSET = 0.097  # outward offset of the ankle along the knee axis
FOOT = 0.2374  # ankle pitch/yaw -> wheel centre
WHEEL_RADIUS = 0.078
WHEEL_WIDTH = 0.07
KNEE_BEND_NEUTRAL = 0.40  # rad, knee flexion at the neutral pose
KNEE_FLEXION_MAX = 2.40  # rad, knee flexion at its limit (Centauro)

TORSO_X, TORSO_Z = 0.10, 0.08  # torso-yaw origin on the pelvis
SHOULDER_Y, SHOULDER_Z = 0.305, 0.29  # first arm joints on the torso (0.61 m apart)
ARM_TILT = math.radians(10.0)  # first arm axis tilted 10 deg from the lateral axis, towards +z
NECK_Z = 0.42  # neck yaw on the torso
NECK_PITCH_Z = 0.05  # neck pitch on the neck
HEAD_TOP = 0.2255  # top of the head above the neck-pitch axis (gives 1.71 m with the legs straight)

# Masses (kg); they sum to 92.0.
M_PELVIS = 16.5
M_TORSO = 11.5
M_NECK, M_HEAD = 0.4, 1.6
M_ARM = [1.6, 1.5, 1.5, 1.0, 1.5, 0.9, 0.6]  # arm_*_1 .. arm_*_7
M_HAND = 1.2
M_HIP, M_THIGH, M_SHANK, M_ANKLE, M_FOOT, M_WHEEL = 1.9, 2.7, 1.9, 1.2, 1.2, 1.7

# Actuators (effort N m, velocity rad/s), IIT/Centauro class.
LEG_ACT = {
    "hip_yaw": (304.0, 8.8),
    "hip_pitch": (304.0, 8.8),
    "knee_pitch": (304.0, 8.8),
    "ankle_pitch": (147.0, 8.1),
    "ankle_yaw": (35.0, 20.0),
    "wheel": (35.0, 20.0),
}
ARM_ACT = [(147.0, 5.7), (147.0, 5.7), (147.0, 8.2), (147.0, 8.2), (55.0, 11.6), (55.0, 11.6), (27.0, 20.3)]


def knee_split(flexion):
    """Thigh and shank tilts (alpha, beta) with alpha + beta = flexion and the ankle right below the hip
    pitch axis: THIGH sin(alpha) = SHANK sin(beta)."""
    lo, hi = 0.0, flexion
    for _ in range(200):
        a = 0.5 * (lo + hi)
        if THIGH * math.sin(a) - SHANK * math.sin(flexion - a) > 0.0:
            hi = a
        else:
            lo = a
    a = 0.5 * (lo + hi)
    return a, flexion - a


ALPHA, BETA = knee_split(KNEE_BEND_NEUTRAL)


# ---------------------------------------------------------------------------------------------------
# Inertia of primitives about their centroid, in their own frame
# ---------------------------------------------------------------------------------------------------
def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12.0, m * (sx * sx + sz * sz) / 12.0, m * (sx * sx + sy * sy) / 12.0)


def cylinder_inertia(m, r, h, axis):
    """Solid cylinder of radius r and length h along `axis` ('x', 'y' or 'z')."""
    a = 0.5 * m * r * r
    p = m * (3.0 * r * r + h * h) / 12.0
    return {"x": (a, p, p), "y": (p, a, p), "z": (p, p, a)}[axis]


def f(v):
    s = f"{v:.10g}"
    return "0" if s == "-0" else s


def v3(a, b, c):
    return f"{f(a)} {f(b)} {f(c)}"


# ---------------------------------------------------------------------------------------------------
# Writers
# ---------------------------------------------------------------------------------------------------
out = []


def emit(s=""):
    out.append(s)


CYL_RPY = {"x": (0.0, math.pi / 2, 0.0), "y": (math.pi / 2, 0.0, 0.0), "z": (0.0, 0.0, 0.0)}


def shape_xml(kind, dims, xyz, axis="z"):
    """A <geometry> with its <origin>; cylinders are laid along `axis`."""
    if kind == "box":
        rpy = (0.0, 0.0, 0.0)
        geom = f'<box size="{v3(*dims)}"/>'
    else:
        rpy = CYL_RPY[axis]
        geom = f'<cylinder radius="{f(dims[0])}" length="{f(dims[1])}"/>'
    return f'<origin xyz="{v3(*xyz)}" rpy="{v3(*rpy)}"/>', geom


def link(name, mass, com, shapes, material, inertia=None, comment=None):
    """`shapes`: list of (kind, dims, xyz, axis); the first one gives the inertia unless `inertia`."""
    if comment:
        emit(f"  <!-- {comment} -->")
    emit(f'  <link name="{name}">')
    if mass > 0.0:
        kind, dims, _, axis = shapes[0]
        if inertia is None:
            if kind == "box":
                inertia = box_inertia(mass, *dims)
            else:
                inertia = cylinder_inertia(mass, dims[0], dims[1], axis)
        ixx, iyy, izz = inertia
        emit("    <inertial>")
        emit(f'      <origin xyz="{v3(*com)}" rpy="0 0 0"/>')
        emit(f'      <mass value="{f(mass)}"/>')
        emit(f'      <inertia ixx="{f(ixx)}" ixy="0" ixz="0" iyy="{f(iyy)}" iyz="0" izz="{f(izz)}"/>')
        emit("    </inertial>")
    for kind, dims, xyz, axis in shapes:
        origin, geom = shape_xml(kind, dims, xyz, axis)
        emit("    <visual>")
        emit(f"      {origin}")
        emit(f"      <geometry>{geom}</geometry>")
        emit(f'      <material name="{material}"/>')
        emit("    </visual>")
        emit("    <collision>")
        emit(f"      {origin}")
        emit(f"      <geometry>{geom}</geometry>")
        emit("    </collision>")
    emit("  </link>")


def frame_link(name, comment):
    emit(f"  <!-- {comment} -->")
    emit(f'  <link name="{name}"/>')


def joint(name, kind, parent, child, xyz, rpy=(0.0, 0.0, 0.0), axis=None, limits=None):
    emit(f'  <joint name="{name}" type="{kind}">')
    emit(f'    <parent link="{parent}"/>')
    emit(f'    <child link="{child}"/>')
    emit(f'    <origin xyz="{v3(*xyz)}" rpy="{v3(*rpy)}"/>')
    if axis is not None:
        emit(f'    <axis xyz="{v3(*axis)}"/>')
    if limits is not None:
        lower, upper, effort, velocity = limits
        if lower is None:
            emit(f'    <limit effort="{f(effort)}" velocity="{f(velocity)}"/>')
        else:
            emit(f'    <limit lower="{f(lower)}" upper="{f(upper)}" effort="{f(effort)}" velocity="{f(velocity)}"/>')
    emit("  </joint>")


# ---------------------------------------------------------------------------------------------------
# The robot
# ---------------------------------------------------------------------------------------------------
emit('<?xml version="1.0"?>')
emit("<!--")
emit("  Pholus: dual-arm wheeled quadruped (41 actuated joints, 92 kg), the robot of Sun, You et al.,")
emit("  RA-L 2020, Sec. IV. The hylo project's own model: written by robot/urdf/make_pholus.py (edit the")
emit("  figures there and re-run it), with Centauro's leg geometry. Simple geometry only (boxes and")
emit("  cylinders; wheels are cylinders of radius 0.078 m and width 0.07 m along their spin axes).")
emit("")
emit("  Neutral pose (all joints 0): standing, knees bent by 0.40 rad (front knees forward, hind knees")
emit("  backward), steering axes vertical, wheel centres at (+-0.25, +-0.222, -0.847) m from the pelvis,")
emit("  wheel spin axes along +y. All pitch and wheel axes point along +y and all yaw axes along +z, so")
emit("  a positive wheel rate rolls forward. wheel_hub_<leg> is a non-spinning frame at the wheel centre,")
emit("  fixed to foot_<leg> (it steers with ankle_yaw_<leg> but does not spin with wheel_<leg>).")
emit("-->")
emit('<robot name="pholus">')
emit('  <material name="body"><color rgba="0.85 0.85 0.88 1"/></material>')
emit('  <material name="joint"><color rgba="0.25 0.25 0.28 1"/></material>')
emit('  <material name="tyre"><color rgba="0.08 0.08 0.08 1"/></material>')
emit('  <material name="accent"><color rgba="0.9 0.45 0.1 1"/></material>')
emit()

# Pelvis: 0.61 m long (the published overall pelvis length), its centre of mass behind the middle
# (batteries and electronics at the rear balance the torso and arms mounted ahead of it).
link(
    "pelvis",
    M_PELVIS,
    (-0.10, 0.0, 0.0),
    [("box", (0.61, 0.30, 0.10), (0.0, 0.0, 0.01), "z")],
    "body",
    comment="floating base",
)
frame_link("imu", "IMU frame at the pelvis origin")
joint("imu_fixed", "fixed", "pelvis", "imu", (0.0, 0.0, 0.0))
emit()

LEGS = [("lf", 1, 1), ("rf", 1, -1), ("lh", -1, 1), ("rh", -1, -1)]
for leg, sx, sy in LEGS:
    emit(f"  <!-- ====================== leg {leg} ====================== -->")
    # Hip yaw: the leg turns outwards by up to 2.51 rad and inwards by up to 0.94 rad (Centauro).
    out_sign = sx * sy  # +1: outward rotation is positive about +z (lf, rh)
    hy_limits = (-0.94, 2.51) if out_sign > 0 else (-2.51, 0.94)
    e, v = LEG_ACT["hip_yaw"]
    joint(f"hip_yaw_{leg}", "revolute", "pelvis", f"hip_{leg}", (sx * HIP_X, sy * HIP_Y, HIP_Z),
          axis=(0, 0, 1), limits=(*hy_limits, e, v))
    link(f"hip_{leg}", M_HIP, (0.0, 0.0, -0.035),
         [("cyl", (0.055, 0.07), (0.0, 0.0, -0.035), "z")], "joint")

    # Hip pitch: the thigh leans forward (front legs) or backward (hind legs) by ALPHA at zero.
    e, v = LEG_ACT["hip_pitch"]
    joint(f"hip_pitch_{leg}", "revolute", f"hip_{leg}", f"thigh_{leg}", (0.0, 0.0, -HIP_PITCH_DROP),
          rpy=(0.0, -sx * ALPHA, 0.0), axis=(0, 1, 0), limits=(-2.0, 2.0, e, v))
    link(f"thigh_{leg}", M_THIGH, (0.0, 0.0, -0.13),
         [("cyl", (0.05, 0.26), (0.0, 0.0, -0.13), "z"),
          ("cyl", (0.06, 0.10), (0.0, 0.0, 0.0), "y")], "body")

    # Knee: bent by KNEE_BEND_NEUTRAL at zero; flexion up to KNEE_FLEXION_MAX, extension to straight.
    e, v = LEG_ACT["knee_pitch"]
    flex_left = KNEE_FLEXION_MAX - KNEE_BEND_NEUTRAL
    knee_limits = (-KNEE_BEND_NEUTRAL, flex_left) if sx > 0 else (-flex_left, KNEE_BEND_NEUTRAL)
    joint(f"knee_pitch_{leg}", "revolute", f"thigh_{leg}", f"shank_{leg}", (0.0, 0.0, -THIGH),
          rpy=(0.0, sx * (ALPHA + BETA), 0.0), axis=(0, 1, 0), limits=(*knee_limits, e, v))
    link(f"shank_{leg}", M_SHANK, (0.0, sy * SHANK_OFFSET, -0.11),
         [("cyl", (0.045, 0.16), (0.0, sy * SHANK_OFFSET, -0.10), "z"),
          ("box", (0.09, SHANK_OFFSET + 0.05, 0.07), (0.0, sy * 0.5 * SHANK_OFFSET, 0.0), "z")], "body")

    # Ankle pitch: brings the foot (and the steering axis) back to vertical at zero.
    e, v = LEG_ACT["ankle_pitch"]
    joint(f"ankle_pitch_{leg}", "revolute", f"shank_{leg}", f"ankle_{leg}",
          (0.0, sy * SHANK_OFFSET, -SHANK), rpy=(0.0, -sx * BETA, 0.0), axis=(0, 1, 0),
          limits=(-2.3, 2.3, e, v))
    link(f"ankle_{leg}", M_ANKLE, (0.0, 0.0, 0.0),
         [("box", (0.08, 0.08, 0.07), (0.0, 0.0, 0.0), "z")], "joint")

    # Ankle yaw: steers the wheel about the vertical axis through its centre.
    e, v = LEG_ACT["ankle_yaw"]
    joint(f"ankle_yaw_{leg}", "revolute", f"ankle_{leg}", f"foot_{leg}", (0.0, 0.0, 0.0),
          axis=(0, 0, 1), limits=(-2.55, 2.55, e, v))
    link(f"foot_{leg}", M_FOOT, (0.0, 0.0, -0.08),
         [("cyl", (0.04, 0.14), (0.0, 0.0, -0.08), "z")], "body")
    frame_link(f"wheel_hub_{leg}", "non-spinning wheel-hub frame at the wheel centre (turns with steering)")
    joint(f"wheel_hub_{leg}_fixed", "fixed", f"foot_{leg}", f"wheel_hub_{leg}", (0.0, 0.0, -FOOT))

    # Wheel: continuous, spin axis +y at the neutral pose.
    e, v = LEG_ACT["wheel"]
    joint(f"wheel_{leg}", "continuous", f"foot_{leg}", f"wheel_link_{leg}", (0.0, 0.0, -FOOT),
          axis=(0, 1, 0), limits=(None, None, e, v))
    link(f"wheel_link_{leg}", M_WHEEL, (0.0, 0.0, 0.0),
         [("cyl", (WHEEL_RADIUS, WHEEL_WIDTH), (0.0, 0.0, 0.0), "y")], "tyre")
    emit()

emit("  <!-- ====================== torso, neck and head ====================== -->")
joint("torso_yaw", "revolute", "pelvis", "torso", (TORSO_X, 0.0, TORSO_Z), axis=(0, 0, 1),
      limits=(-2.6, 2.6, 147.0, 5.7))
link("torso", M_TORSO, (0.0, 0.0, 0.19), [("box", (0.20, 0.50, 0.36), (0.0, 0.0, 0.19), "z")], "body")
joint("neck_yaw", "revolute", "torso", "neck", (0.0, 0.0, NECK_Z), axis=(0, 0, 1),
      limits=(-0.785, 0.785, 35.0, 5.7))
link("neck", M_NECK, (0.0, 0.0, 0.025), [("cyl", (0.04, 0.05), (0.0, 0.0, 0.025), "z")], "joint")
joint("neck_pitch", "revolute", "neck", "head", (0.0, 0.0, NECK_PITCH_Z), axis=(0, 1, 0),
      limits=(-0.35, 0.785, 35.0, 5.7))
head_h = 0.20
link("head", M_HEAD, (0.03, 0.0, HEAD_TOP - 0.5 * head_h),
     [("box", (0.18, 0.22, head_h), (0.03, 0.0, HEAD_TOP - 0.5 * head_h), "z")], "accent")
frame_link("head_top", "top of the head (robot height = head_top z - lowest wheel bottom)")
joint("head_top_fixed", "fixed", "head", "head_top", (0.03, 0.0, HEAD_TOP))
emit()

for side, sy in (("l", 1), ("r", -1)):
    emit(f"  <!-- ====================== arm {side} ====================== -->")
    ax1 = (0.0, sy * math.cos(ARM_TILT), math.sin(ARM_TILT))
    lim1 = (-3.35, 1.58) if sy > 0 else (-1.58, 3.35)
    lim2 = (-0.2, 3.2) if sy > 0 else (-3.2, 0.2)
    # (origin on the parent, axis, limits, link shape (kind, dims, centre, axis))
    chain = [
        ((0.0, sy * SHOULDER_Y, SHOULDER_Z), ax1, lim1, ("cyl", (0.055, 0.10), (0.0, 0.0, 0.0), "y")),
        ((0.0, sy * 0.06, 0.0), (1, 0, 0), lim2, ("cyl", (0.05, 0.12), (0.0, 0.0, -0.06), "z")),
        ((0.0, 0.0, -0.12), (0, 0, 1), (-2.55, 2.55), ("cyl", (0.05, 0.16), (0.0, 0.0, -0.09), "z")),
        ((0.0, 0.0, -0.18), (0, 1, 0), (-2.46, 0.28), ("cyl", (0.045, 0.10), (0.0, 0.0, -0.05), "z")),
        ((0.0, 0.0, -0.10), (0, 0, 1), (-2.55, 2.55), ("cyl", (0.045, 0.16), (0.0, 0.0, -0.08), "z")),
        ((0.0, 0.0, -0.16), (0, 1, 0), (-1.5, 1.5), ("cyl", (0.04, 0.08), (0.0, 0.0, -0.04), "z")),
        ((0.0, 0.0, -0.08), (0, 0, 1), (-2.55, 2.55), ("cyl", (0.035, 0.05), (0.0, 0.0, -0.025), "z")),
    ]
    parent = "torso"
    for i, (xyz, axis, lim, shape) in enumerate(chain):
        name = f"arm_{side}_{i + 1}"
        child = f"{name}_link"
        e, v = ARM_ACT[i]
        joint(name, "revolute", parent, child, xyz, axis=axis, limits=(*lim, e, v))
        link(child, M_ARM[i], shape[2], [shape], "body" if i % 2 else "joint")
        parent = child
    joint(f"hand_{side}_fixed", "fixed", parent, f"hand_{side}", (0.0, 0.0, -0.06))
    link(f"hand_{side}", M_HAND, (0.0, 0.0, -0.07), [("box", (0.08, 0.10, 0.14), (0.0, 0.0, -0.07), "z")],
         "accent", comment="hand (fixed to the wrist; merged into arm_*_7_link by the kinematics)")
    emit()

emit("</robot>")

path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pholus.urdf")
with open(path, "w") as fh:
    fh.write("\n".join(out) + "\n")
total = M_PELVIS + M_TORSO + M_NECK + M_HEAD + 2 * (sum(M_ARM) + M_HAND) + 4 * (
    M_HIP + M_THIGH + M_SHANK + M_ANKLE + M_FOOT + M_WHEEL)
print(f"wrote {path}: total mass {total:.3f} kg, alpha {ALPHA:.6f}, beta {BETA:.6f}")
