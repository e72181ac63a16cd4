"""Forward and inverse kinematics of one YuMi arm, in numpy, from ``yumi_model``'s data.

The skills plan with these functions and never with the simulator's state: ``tcp_pose`` is
the fingertip frame of an arm for seven joint angles (robot base frame), ``solve_ik`` finds
joint angles within the joint limits that put the fingertip frame at a pose, or reports that
there are none (``None``). The same numbers are in the URDF, and a test checks that PyBullet
and this module agree.

The solver is damped least squares on the full 6-D pose error, with the joints clamped to
their limits after every step, started from the given seed and then from a few fixed
configurations; it is deterministic.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.typing import NDArray

from semmem.sim.geometry import rpy_to_matrix, transform
from semmem.sim.yumi_model import FLANGE_TO_GRIPPER_RPY, FLANGE_TO_GRIPPER_XYZ, TCP_Z, arm_joints

Array = NDArray[np.float64]
JointVector = Sequence[float] | NDArray[np.float64]

POSITION_TOLERANCE = 5e-4
"""A solution's largest position error, metres."""
ORIENTATION_TOLERANCE = 1e-2
"""A solution's largest orientation error, radians."""


@dataclass(frozen=True)
class ArmChain:
    """The fixed transforms and limits of one arm."""

    arm: str
    origins: tuple[Array, ...]
    tool: Array
    lower: Array
    upper: Array
    velocity: Array

    @classmethod
    def of(cls, arm: str) -> ArmChain:
        """The chain of arm ``r`` or ``l``."""
        joints = arm_joints(arm)
        tool = transform(FLANGE_TO_GRIPPER_XYZ, rpy_to_matrix(FLANGE_TO_GRIPPER_RPY)) @ transform(
            (0.0, 0.0, TCP_Z), np.eye(3)
        )
        return cls(
            arm=arm,
            origins=tuple(transform(j.xyz, rpy_to_matrix(j.rpy)) for j in joints),
            tool=tool,
            lower=np.array([j.lower for j in joints]),
            upper=np.array([j.upper for j in joints]),
            velocity=np.array([j.velocity for j in joints]),
        )

    def joint_frames(self, q: JointVector) -> tuple[list[Array], Array]:
        """The frame of every joint (before its rotation) and the fingertip frame."""
        frames: list[Array] = []
        t = np.eye(4)
        for origin, angle in zip(self.origins, q, strict=True):
            t = t @ origin
            frames.append(t)
            c, s = np.cos(angle), np.sin(angle)
            rz = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
            t = t @ rz
        return frames, t @ self.tool

    def tcp(self, q: JointVector) -> Array:
        """The 4×4 fingertip frame in the robot base frame."""
        return self.joint_frames(q)[1]

    def jacobian(self, q: JointVector) -> tuple[Array, Array]:
        """The 6×7 geometric Jacobian (linear rows first) and the fingertip frame."""
        frames, tcp = self.joint_frames(q)
        stacked = np.array(frames)
        z, d = stacked[:, :3, 2], tcp[:3, 3] - stacked[:, :3, 3]
        jac = np.empty((6, len(frames)))
        # z × d for every joint at once (what numpy's cross computes, without its overhead)
        jac[0] = z[:, 1] * d[:, 2] - z[:, 2] * d[:, 1]
        jac[1] = z[:, 2] * d[:, 0] - z[:, 0] * d[:, 2]
        jac[2] = z[:, 0] * d[:, 1] - z[:, 1] * d[:, 0]
        jac[3:] = z.T
        return jac, tcp

    def within_limits(self, q: JointVector, margin: float = 0.0) -> bool:
        """Whether every joint of ``q`` lies within its limits (shrunk by ``margin``)."""
        a = np.asarray(q)
        return bool(np.all(a >= self.lower + margin) and np.all(a <= self.upper - margin))


def rotation_error(current: Array, target: Array) -> Array:
    """The rotation vector that turns ``current`` into ``target`` (base frame)."""
    r = target @ current.T
    angle = np.arccos(np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0))
    if angle < 1e-9:
        return np.zeros(3)
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    norm = np.linalg.norm(axis)
    if norm < 1e-9:  # angle near pi
        w, v = np.linalg.eigh((r + r.T) / 2.0)
        axis = v[:, int(np.argmax(w))]
        return axis * angle
    return axis / norm * angle


@cache
def _chain(arm: str) -> ArmChain:
    """The chain of an arm, built once (it is never changed)."""
    return ArmChain.of(arm)


def tcp_pose(arm: str, q: JointVector) -> Array:
    """The 4×4 fingertip frame of ``arm`` at joint angles ``q`` (chain order)."""
    return ArmChain.of(arm).tcp(q)


def _descend(
    chain: ArmChain, target: Array, q0: Array, iterations: int
) -> tuple[Array, float, float]:
    q = np.clip(q0, chain.lower, chain.upper)
    damping = 0.05
    for _ in range(iterations):
        jac, tcp = chain.jacobian(q)
        err = np.concatenate(
            [target[:3, 3] - tcp[:3, 3], rotation_error(tcp[:3, :3], target[:3, :3])]
        )
        pos_err, rot_err = float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))
        if pos_err < POSITION_TOLERANCE * 0.2 and rot_err < ORIENTATION_TOLERANCE * 0.2:
            return q, pos_err, rot_err
        weights = np.array([1.0, 1.0, 1.0, 0.3, 0.3, 0.3])
        jw = jac * weights[:, None]
        step = jw.T @ np.linalg.solve(jw @ jw.T + damping**2 * np.eye(6), err * weights)
        norm = np.linalg.norm(step)
        if norm > 0.3:
            step *= 0.3 / norm
        q = np.clip(q + step, chain.lower, chain.upper)
    tcp = chain.tcp(q)
    pos_err = float(np.linalg.norm(target[:3, 3] - tcp[:3, 3]))
    rot_err = float(np.linalg.norm(rotation_error(tcp[:3, :3], target[:3, :3])))
    return q, pos_err, rot_err


def solve_ik(
    arm: str,
    target: Array,
    seed: JointVector,
    *,
    extra_seeds: Sequence[JointVector] = (),
    iterations: int = 150,
) -> Array | None:
    """Joint angles within the limits that put ``arm``'s fingertip frame at ``target``.

    Args:
        arm: ``r`` or ``l``.
        target: 4×4 pose of the fingertip frame in the robot base frame.
        seed: the joint angles to start from (the current ones: the solution stays close).
        extra_seeds: further starts, tried in order when the first does not converge.
        iterations: steps per start.

    Returns:
        The joint angles, or None when no start reached the tolerances.
    """
    chain = _chain(arm)
    for start in (seed, *extra_seeds):
        q, pos_err, rot_err = _descend(chain, target, np.asarray(start, dtype=float), iterations)
        if pos_err < POSITION_TOLERANCE and rot_err < ORIENTATION_TOLERANCE:
            return q
    return None
