"""The YuMi in a PyBullet client: loading the model, reading and commanding its joints.

``YuMi.load(client_id)`` writes the project's URDF (``yumi_model``) to a temporary file, loads
it with a fixed base at the robot base frame and looks up its joints. The class reads joint
angles, fingertip poses and finger contacts, and sets motor targets; it never steps the
simulation (the cell does, see ``semmem.sim.motion``).

Fingers: the two finger joints of a gripper are driven together, each by its own position
motor with the same target (half the opening) and the same force limit, the grip force, and
they are geared to each other (a PyBullet gear constraint, ratio -1, like the real gripper's
single drive): without it the two force-limited motors let the finger pair, with the part
between them, drift sideways until one finger stops at its limit and the part twists out.
The gear is a joint-to-joint coupling inside the robot; it never touches a part.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from semmem.errors import SimulationError
from semmem.sim.geometry import quat_to_matrix, transform
from semmem.sim.kinematics import ArmChain
from semmem.sim.yumi_model import (
    ARMS,
    FINGER_STROKE,
    JOINT_EFFORT,
    finger_joint_names,
    joint_names,
    tcp_link_name,
    write_urdf,
)

FINGER_FRICTION = 1.0
FINGER_GEAR_FORCE = 200.0
"""Newtons the gear between the two fingers of a gripper may exert to keep them together."""
FINGER_SPEED = 0.03
"""Finger closing speed, m/s per finger (docs/physics.md: 0.2 m/s kicks small parts away)."""
ARM_POSITION_GAIN = 0.3
ARM_VELOCITY_GAIN = 1.0

# Joint angles (chain order) where the arms wait: fingertips 15 cm above the table, pointing
# down, clear of the work area; found with ``solve_ik`` and kept far from the joint limits.
READY = {
    "r": (-1.838, -0.202, 0.839, 0.771, -0.768, -0.221, -2.695),
    "l": (-0.453, -0.361, 1.21, 0.772, -0.977, -0.372, -1.574),
}
PARK = {
    "r": (-0.894, 0.1, -1.137, -0.397, -3.547, 1.349, 1.413),
    "l": (0.744, 0.175, 1.611, -0.228, -1.023, 1.488, -1.535),
}
"""Each arm stretched out to its own side, out of the other arm's way: every joint and the
fingertips at least 16 cm outside the volume the other works in over the table (x 0.12-0.65 m,
|y| up to 0.32 m, z up to 0.32 m), below the camera (found by a seeded search over the joint
ranges). An arm at ``READY`` hovers over its side of the table, where the other arm may have
to reach."""


@dataclass(frozen=True)
class FingerContact:
    """What the fingers of one gripper touch: the body and the normal force on each finger."""

    body: int
    force_a: float
    force_b: float


class YuMi:
    """The robot in one PyBullet client."""

    def __init__(self, client_id: int, body: int) -> None:
        import pybullet as p

        self.client_id = client_id
        self.body = body
        joints: dict[str, int] = {}
        links: dict[str, int] = {}
        for i in range(p.getNumJoints(body, physicsClientId=client_id)):
            info = p.getJointInfo(body, i, physicsClientId=client_id)
            joints[info[1].decode()] = i
            links[info[12].decode()] = i
        try:
            self.arm_joints = {arm: [joints[n] for n in joint_names(arm)] for arm in ARMS}
            self.finger_joints = {arm: [joints[n] for n in finger_joint_names(arm)] for arm in ARMS}
            self.tcp_link = {arm: links[tcp_link_name(arm)] for arm in ARMS}
        except KeyError as missing:
            raise SimulationError(
                f"expected the YuMi model to have joint or link {missing}"
            ) from None
        self.arm_links = {
            arm: [
                i
                for name, i in links.items()
                if name.startswith(f"gripper_{arm}_")
                or (name.startswith("yumi_link_") and name.endswith(f"_{arm}"))
            ]
            for arm in ARMS
        }
        self.chains = {arm: ArmChain.of(arm) for arm in ARMS}
        self.arm_target: dict[str, tuple[float, ...]] = {arm: READY[arm] for arm in ARMS}
        self.finger_command: dict[str, tuple[float, float]] = {arm: (0.0, 10.0) for arm in ARMS}
        self.finger_gears: dict[str, int] = {}
        for arm in ARMS:
            for joint in self.finger_joints[arm]:
                p.changeDynamics(
                    body, joint, lateralFriction=FINGER_FRICTION, physicsClientId=client_id
                )
            first, second = self.finger_joints[arm]
            gear = p.createConstraint(
                body,
                first,
                body,
                second,
                jointType=p.JOINT_GEAR,
                jointAxis=[1.0, 0.0, 0.0],
                parentFramePosition=[0.0, 0.0, 0.0],
                childFramePosition=[0.0, 0.0, 0.0],
                physicsClientId=client_id,
            )
            p.changeConstraint(
                gear, gearRatio=-1.0, maxForce=FINGER_GEAR_FORCE, erp=0.2, physicsClientId=client_id
            )
            self.finger_gears[arm] = int(gear)

    @classmethod
    def load(cls, client_id: int) -> YuMi:
        """Load the project's YuMi into the client, base frame at the origin, arms ready."""
        import pybullet as p

        with tempfile.TemporaryDirectory() as tmp:
            path = write_urdf(Path(tmp) / "yumi.urdf")
            body = p.loadURDF(
                str(path),
                useFixedBase=True,
                flags=p.URDF_USE_INERTIA_FROM_FILE,
                physicsClientId=client_id,
            )
        robot = cls(client_id, int(body))
        for arm in ARMS:
            robot.reset_arm(arm, READY[arm])
            robot.reset_fingers(arm, 0.0)
            robot.command_arm(arm, READY[arm])
            robot.command_fingers(arm, 0.0, 10.0)
        return robot

    # -- reading -----------------------------------------------------------------------------

    def arm_q(self, arm: str) -> NDArray[np.float64]:
        """The arm's joint angles, chain order."""
        import pybullet as p

        states = p.getJointStates(self.body, self.arm_joints[arm], physicsClientId=self.client_id)
        return np.array([s[0] for s in states])

    def finger_q(self, arm: str) -> tuple[float, float]:
        """The two finger joint positions of the arm's gripper."""
        import pybullet as p

        states = p.getJointStates(
            self.body, self.finger_joints[arm], physicsClientId=self.client_id
        )
        return (float(states[0][0]), float(states[1][0]))

    def opening(self, arm: str) -> float:
        """The distance between the finger pads, metres."""
        return sum(self.finger_q(arm))

    def tcp_pose(self, arm: str) -> NDArray[np.float64]:
        """The fingertip frame as the simulator has it (4×4, robot base frame)."""
        import pybullet as p

        state = p.getLinkState(
            self.body,
            self.tcp_link[arm],
            computeForwardKinematics=True,
            physicsClientId=self.client_id,
        )
        return transform(state[4], quat_to_matrix(state[5]))

    def finger_contacts(self, arm: str) -> list[FingerContact]:
        """The bodies the arm's two fingers touch, with the normal force on each finger."""
        import pybullet as p

        forces: dict[int, list[float]] = {}
        for k, joint in enumerate(self.finger_joints[arm]):
            for c in p.getContactPoints(
                bodyA=self.body, linkIndexA=joint, physicsClientId=self.client_id
            ):
                if c[2] == self.body:
                    continue
                forces.setdefault(int(c[2]), [0.0, 0.0])[k] += float(c[9])
        return [FingerContact(b, f[0], f[1]) for b, f in sorted(forces.items())]

    def link_contacts(
        self, arm: str, *, include_fingers: bool = False
    ) -> list[tuple[int, int, float]]:
        """Contacts of the arm's links with other bodies: (link, other body, normal force)."""
        import pybullet as p

        fingers = set(self.finger_joints[arm])
        out = []
        for c in p.getContactPoints(bodyA=self.body, physicsClientId=self.client_id):
            link, other = int(c[3]), int(c[2])
            if other == self.body or link not in self.arm_links[arm]:
                continue
            if link in fingers and not include_fingers:
                continue
            out.append((link, other, float(c[9])))
        return out

    # -- commanding --------------------------------------------------------------------------

    def reset_arm(self, arm: str, q: tuple[float, ...] | NDArray[np.float64]) -> None:
        """Put the arm at ``q`` at once (building or restoring a cell; never in a skill)."""
        import pybullet as p

        for joint, angle in zip(self.arm_joints[arm], q, strict=True):
            p.resetJointState(self.body, joint, float(angle), physicsClientId=self.client_id)

    def reset_fingers(self, arm: str, opening: float) -> None:
        """Put the fingers at ``opening`` at once (building or restoring a cell)."""
        import pybullet as p

        half = min(max(opening / 2.0, 0.0), FINGER_STROKE)
        for joint in self.finger_joints[arm]:
            p.resetJointState(self.body, joint, half, physicsClientId=self.client_id)

    def command_arm(
        self,
        arm: str,
        q: tuple[float, ...] | NDArray[np.float64],
        velocities: NDArray[np.float64] | None = None,
    ) -> None:
        """Set the arm's position motors to ``q`` (and feed-forward joint velocities)."""
        import pybullet as p

        self.arm_target[arm] = tuple(float(v) for v in q)
        n = len(self.arm_joints[arm])
        p.setJointMotorControlArray(
            self.body,
            self.arm_joints[arm],
            p.POSITION_CONTROL,
            targetPositions=[float(v) for v in q],
            targetVelocities=[0.0] * n if velocities is None else [float(v) for v in velocities],
            forces=[JOINT_EFFORT] * n,
            positionGains=[ARM_POSITION_GAIN] * n,
            velocityGains=[ARM_VELOCITY_GAIN] * n,
            physicsClientId=self.client_id,
        )

    def command_fingers(self, arm: str, opening: float, force: float) -> None:
        """Drive both fingers together towards ``opening`` with at most ``force`` newtons each."""
        import pybullet as p

        self.finger_command[arm] = (float(opening), float(force))
        half = min(max(opening / 2.0, 0.0), FINGER_STROKE)
        for joint in self.finger_joints[arm]:
            p.setJointMotorControl2(
                self.body,
                joint,
                p.POSITION_CONTROL,
                targetPosition=half,
                force=float(force),
                maxVelocity=FINGER_SPEED,
                physicsClientId=self.client_id,
            )

    def joint_state(self) -> dict[str, list[float]]:
        """Every arm and finger joint angle, by arm (for saving a cell)."""
        return {arm: [*self.arm_q(arm).tolist(), *self.finger_q(arm)] for arm in ARMS}
