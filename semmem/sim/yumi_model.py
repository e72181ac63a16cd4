"""The project's own ABB YuMi (IRB 14000) description: kinematic data and the URDF it writes.

The kinematics are ABB's, as the reference description has them (joint origins, axes, limits
and speeds of both 7-axis arms; along each chain the ABB axes come in the order 1, 2, 7, 3, 4,
5, 6, and the joints are named after the ABB axis: ``yumi_joint_7_r`` is the third joint of the
right arm). The geometry is the project's own and primitive: a box pedestal and torso, one
cylinder per arm link from its joint to the next, a box gripper base and two box fingers.
Masses are realistic (38 kg in all: the real robot weighs 38 kg; about 5 kg per arm, 0.25 kg
per gripper, 0.5 kg payload per arm).

Each gripper has two prismatic fingers (``gripper_r_joint`` and ``gripper_r_joint_m``, 0 …
0.025 m each, closing along the gripper base's x axis). They are two independent joints, not a
mimic pair (which PyBullet ignores): the robot controller drives them together to the same
target with the same force and gears them to each other (``semmem.sim.robot``). Finger 0
means closed; the opening between the pads is the sum of the two joint values.

Two fixed frames are added for the skills: ``gripper_r_tcp`` (the fingertips' centre, where a
grasp is planned; z points out of the gripper, x is the closing direction) and the same for
the left arm.

``urdf_text()`` writes the description; ``write_urdf(path)`` saves it. The cell loads it with
``useFixedBase``: the robot's body frame is the robot base frame, on the table top (z = 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from semmem.sim.geometry import matrix_to_rpy

ARMS = ("r", "l")
"""The arms: ``r`` (right, y < 0) and ``l`` (left)."""

HALF_PI = math.pi / 2.0


@dataclass(frozen=True)
class JointSpec:
    """One revolute joint of an arm (origin in the parent link's frame, axis = local z)."""

    abb_axis: int
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    lower: float
    upper: float
    velocity: float


# The right arm, in chain order (ABB axes 1, 2, 7, 3, 4, 5, 6).
RIGHT_ARM: tuple[JointSpec, ...] = (
    JointSpec(
        1,
        (0.05355, -0.0725, 0.41492),
        (-0.9795, -0.5682, -2.3155),
        -2.94087978961,
        2.94087978961,
        3.14159265359,
    ),
    JointSpec(
        2, (0.03, 0.0, 0.1), (HALF_PI, 0.0, 0.0), -2.50454747661, 0.759218224618, 3.14159265359
    ),
    JointSpec(
        7, (-0.03, 0.17283, 0.0), (-HALF_PI, 0.0, 0.0), -2.94087978961, 2.94087978961, 3.14159265359
    ),
    JointSpec(
        3,
        (-0.04188, 0.0, 0.07873),
        (HALF_PI, -HALF_PI, 0.0),
        -2.15548162621,
        1.3962634016,
        3.14159265359,
    ),
    JointSpec(
        4,
        (0.0405, 0.16461, 0.0),
        (-HALF_PI, 0.0, 0.0),
        -5.06145483078,
        5.06145483078,
        6.98131700798,
    ),
    JointSpec(
        5, (-0.027, 0.0, 0.10039), (HALF_PI, 0.0, 0.0), -1.53588974176, 2.40855436775, 6.98131700798
    ),
    JointSpec(
        6, (0.027, 0.029, 0.0), (-HALF_PI, 0.0, 0.0), -3.99680398707, 3.99680398707, 6.98131700798
    ),
)

LEFT_SHOULDER_XYZ = (0.05355, 0.0725, 0.41492)
LEFT_SHOULDER_RPY = (0.9781, -0.5716, 2.3180)

FLANGE_TO_GRIPPER_XYZ = (0.0, 0.0, 0.007)
FLANGE_TO_GRIPPER_RPY = (0.0, 0.0, math.pi)
FINGER_ORIGIN_Z = 0.0837
FINGER_ORIGIN_Y = 0.0065
FINGER_STROKE = 0.025
FINGER_LENGTH = 0.045
FINGER_THICKNESS = 0.005
FINGER_WIDTH = 0.012
FINGER_EFFORT = 20.0
FINGER_MASS = 0.01
TCP_Z = FINGER_ORIGIN_Z + FINGER_LENGTH
"""Fingertips' centre above the gripper base, metres."""

LINK_MASSES = (1.2, 1.0, 0.9, 0.8, 0.5, 0.4, 0.2)
LINK_RADII = (0.045, 0.04, 0.04, 0.035, 0.035, 0.03, 0.03)
GRIPPER_BASE_MASS = 0.23
GRIPPER_BASE_SIZE = (0.07, 0.035, 0.075)
PEDESTAL = ((-0.20, 0.12), (-0.20, 0.20), (0.0, 0.12), 19.9)  # x, y, z ranges, kg
TORSO = ((-0.18, 0.02), (-0.10, 0.10), (0.12, 0.47), 7.6)
JOINT_EFFORT = 100.0
BODY_RGBA = "0.85 0.85 0.85 1"
ARM_RGBA = "0.92 0.92 0.92 1"
GRIPPER_RGBA = "0.35 0.35 0.4 1"
FINGER_RGBA = "0.2 0.3 0.7 1"
_MATERIALS = {BODY_RGBA: "body", ARM_RGBA: "arm", GRIPPER_RGBA: "gripper", FINGER_RGBA: "finger"}


def arm_joints(arm: str) -> tuple[JointSpec, ...]:
    """The joints of ``arm`` (``r`` or ``l``) in chain order."""
    if arm == "r":
        return RIGHT_ARM
    if arm == "l":
        first = RIGHT_ARM[0]
        left_first = JointSpec(
            1, LEFT_SHOULDER_XYZ, LEFT_SHOULDER_RPY, first.lower, first.upper, first.velocity
        )
        return (left_first, *RIGHT_ARM[1:])
    raise ValueError(f"expected arm 'r' or 'l', got {arm!r}")


def joint_names(arm: str) -> tuple[str, ...]:
    """The revolute joint names of ``arm`` in chain order (``yumi_joint_1_r``, …)."""
    return tuple(f"yumi_joint_{j.abb_axis}_{arm}" for j in arm_joints(arm))


def finger_joint_names(arm: str) -> tuple[str, str]:
    """The two finger joints of ``arm``'s gripper."""
    return (f"gripper_{arm}_joint", f"gripper_{arm}_joint_m")


def tcp_link_name(arm: str) -> str:
    """The fingertip frame of ``arm``'s gripper."""
    return f"gripper_{arm}_tcp"


def _fmt(values: tuple[float, ...] | list[float] | np.ndarray) -> str:
    return " ".join(f"{float(v):.10g}" for v in values)


def _align_z(direction: np.ndarray) -> tuple[float, float, float]:
    """rpy of a frame whose z axis points along ``direction``."""
    z = direction / np.linalg.norm(direction)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return matrix_to_rpy(np.column_stack([x, y, z]))


def _inertial_cylinder(
    mass: float, radius: float, length: float, xyz: np.ndarray, rpy: tuple[float, ...]
) -> str:
    ixx = mass * (3 * radius**2 + length**2) / 12.0
    izz = mass * radius**2 / 2.0
    return (
        f'    <inertial><origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/><mass value="{mass}"/>'
        f'<inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{ixx:.6g}" iyz="0" '
        f'izz="{izz:.6g}"/></inertial>\n'
    )


def _inertial_box(mass: float, size: tuple[float, float, float], xyz: tuple[float, ...]) -> str:
    sx, sy, sz = size
    return (
        f'    <inertial><origin xyz="{_fmt(xyz)}" rpy="0 0 0"/><mass value="{mass}"/>'
        f'<inertia ixx="{mass * (sy**2 + sz**2) / 12:.6g}" ixy="0" ixz="0" '
        f'iyy="{mass * (sx**2 + sz**2) / 12:.6g}" iyz="0" '
        f'izz="{mass * (sx**2 + sy**2) / 12:.6g}"/></inertial>\n'
    )


def _geometry(
    kind: str, xyz: tuple[float, ...] | np.ndarray, rpy: tuple[float, ...], dims: str, rgba: str
) -> str:
    geom = f'<box size="{dims}"/>' if kind == "box" else f"<cylinder {dims}/>"
    origin = f'<origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>'
    return (
        f"    <visual>{origin}<geometry>{geom}</geometry>"
        f'<material name="{_MATERIALS[rgba]}"><color rgba="{rgba}"/></material></visual>\n'
        f"    <collision>{origin}<geometry>{geom}</geometry></collision>\n"
    )


def _box_link(
    name: str,
    ranges: tuple[tuple[float, float], ...],
    mass: float,
    rgba: str,
    *,
    base: bool = False,
) -> str:
    size = tuple(hi - lo for lo, hi in ranges)
    centre = tuple((lo + hi) / 2 for lo, hi in ranges)
    # PyBullet reports (and places) a base by its inertial frame: keep it on the link frame
    inertial_at = (0.0, 0.0, 0.0) if base else centre
    return (
        f'  <link name="{name}">\n'
        + _inertial_box(mass, size, inertial_at)  # type: ignore[arg-type]
        + _geometry("box", centre, (0.0, 0.0, 0.0), _fmt(size), rgba)
        + "  </link>\n"
    )


def _arm_urdf(arm: str) -> str:
    joints = arm_joints(arm)
    names = joint_names(arm)
    parts: list[str] = []
    parent = "yumi_body"
    for i, (spec, name) in enumerate(zip(joints, names, strict=True)):
        link = f"yumi_link_{i + 1}_{arm}"
        parts.append(
            f'  <joint name="{name}" type="revolute">\n'
            f'    <parent link="{parent}"/><child link="{link}"/>\n'
            f'    <origin xyz="{_fmt(spec.xyz)}" rpy="{_fmt(spec.rpy)}"/><axis xyz="0 0 1"/>\n'
            f'    <limit effort="{JOINT_EFFORT}" lower="{spec.lower}" upper="{spec.upper}" '
            f'velocity="{spec.velocity}"/>\n'
            f'    <dynamics damping="0.5"/>\n'
            f"  </joint>\n"
        )
        if i + 1 < len(joints):
            tip = np.asarray(joints[i + 1].xyz)
        else:
            tip = np.asarray(FLANGE_TO_GRIPPER_XYZ)
        length = float(np.linalg.norm(tip))
        rpy = _align_z(tip)
        mid = tip / 2.0
        radius = LINK_RADII[i]
        body = (
            _geometry("cylinder", mid, rpy, f'radius="{radius}" length="{length:.6g}"', ARM_RGBA)
            if i + 1 < len(joints)
            else _geometry(
                "cylinder", mid, rpy, f'radius="{radius}" length="{length:.6g}"', GRIPPER_RGBA
            )
        )
        parts.append(
            f'  <link name="{link}">\n'
            + _inertial_cylinder(LINK_MASSES[i], radius, length, mid, rpy)
            + body
            + "  </link>\n"
        )
        parent = link
    gripper = f"gripper_{arm}_base"
    gx, gy, gz = GRIPPER_BASE_SIZE
    parts.append(
        f'  <joint name="yumi_link_7_{arm}_joint" type="fixed">\n'
        f'    <parent link="{parent}"/><child link="{gripper}"/>\n'
        f'    <origin xyz="{_fmt(FLANGE_TO_GRIPPER_XYZ)}" rpy="{_fmt(FLANGE_TO_GRIPPER_RPY)}"/>\n'
        f"  </joint>\n"
        f'  <link name="{gripper}">\n'
        + _inertial_box(GRIPPER_BASE_MASS, GRIPPER_BASE_SIZE, (0.0, 0.0, gz / 2))
        + _geometry(
            "box", (0.0, 0.0, gz / 2), (0.0, 0.0, 0.0), _fmt(GRIPPER_BASE_SIZE), GRIPPER_RGBA
        )
        + "  </link>\n"
    )
    del gx, gy
    for joint, side, sign, yaw in (
        (f"gripper_{arm}_joint", "r", -1.0, 0.0),
        (f"gripper_{arm}_joint_m", "l", 1.0, math.pi),
    ):
        finger = f"gripper_{arm}_finger_{side}"
        # the pad's inner face is the finger frame's x = 0; it reaches from the finger's root to
        # its tip along z and is centred on the gripper's y = 0
        pad_xyz = (-FINGER_THICKNESS / 2, FINGER_ORIGIN_Y, FINGER_LENGTH / 2)
        pad = (FINGER_THICKNESS, FINGER_WIDTH, FINGER_LENGTH)
        parts.append(
            f'  <joint name="{joint}" type="prismatic">\n'
            f'    <parent link="{gripper}"/><child link="{finger}"/>\n'
            f'    <origin xyz="0 {sign * FINGER_ORIGIN_Y:.10g} {FINGER_ORIGIN_Z}" '
            f'rpy="0 0 {yaw:.10g}"/>\n'
            f'    <axis xyz="-1 0 0"/>\n'
            f'    <limit effort="{FINGER_EFFORT}" lower="0" upper="{FINGER_STROKE}" '
            f'velocity="0.05"/>\n'
            f"  </joint>\n"
            f'  <link name="{finger}">\n'
            + _inertial_box(FINGER_MASS, pad, pad_xyz)
            + _geometry("box", pad_xyz, (0.0, 0.0, 0.0), _fmt(pad), FINGER_RGBA)
            + "  </link>\n"
        )
    tcp = tcp_link_name(arm)
    parts.append(
        f'  <joint name="{tcp}_joint" type="fixed">\n'
        f'    <parent link="{gripper}"/><child link="{tcp}"/>\n'
        f'    <origin xyz="0 0 {TCP_Z:.10g}" rpy="0 0 0"/>\n'
        f"  </joint>\n"
        f'  <link name="{tcp}"><inertial><origin xyz="0 0 0"/><mass value="0.001"/>'
        f'<inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/></inertial></link>\n'
    )
    return "".join(parts)


def urdf_text() -> str:
    """The YuMi URDF: body, both arms, both grippers, the fingertip frames."""
    pedestal, torso = PEDESTAL, TORSO
    return (
        '<?xml version="1.0"?>\n'
        "<!-- The semmem project's ABB YuMi (IRB 14000), written by semmem.sim.yumi_model. -->\n"
        '<robot name="yumi">\n'
        + _box_link("yumi_body", pedestal[:3], pedestal[3], BODY_RGBA, base=True)
        + '  <joint name="yumi_torso_joint" type="fixed"><parent link="yumi_body"/>'
        '<child link="yumi_torso"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>\n'
        + _box_link("yumi_torso", torso[:3], torso[3], BODY_RGBA)
        + _arm_urdf("r")
        + _arm_urdf("l")
        + "</robot>\n"
    )


def write_urdf(path: Path) -> Path:
    """Write the YuMi URDF to ``path`` and return the path."""
    path.write_text(urdf_text(), encoding="utf-8")
    return path


if __name__ == "__main__":  # regenerate the committed copy: python -m semmem.sim.yumi_model
    write_urdf(Path(__file__).with_name("yumi.urdf"))
