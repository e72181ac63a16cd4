"""The YuMi in a client: geared fingers, fingertip frames, motors."""

from __future__ import annotations

import numpy as np
import pytest

from semmem.sim.cell import SimCell
from semmem.sim.kinematics import ArmChain
from semmem.sim.robot import READY

pytest.importorskip("pybullet")


def test_fingers_move_together_even_when_one_motor_is_off() -> None:
    import pybullet as p

    with SimCell.empty(colors={}) as cell:
        robot = cell.robot
        first, second = robot.finger_joints["r"]
        p.setJointMotorControl2(
            robot.body, second, p.VELOCITY_CONTROL, force=0, physicsClientId=cell.client_id
        )
        p.setJointMotorControl2(
            robot.body,
            first,
            p.POSITION_CONTROL,
            targetPosition=0.012,
            force=10,
            maxVelocity=0.03,
            physicsClientId=cell.client_id,
        )
        cell.run(0.8)
        a, b = robot.finger_q("r")
        assert a == pytest.approx(0.012, abs=5e-4)
        assert b == pytest.approx(a, abs=2e-4)
        assert robot.opening("r") == pytest.approx(0.024, abs=1e-3)


def test_arms_hold_the_ready_pose_and_the_fingertip_frame_agrees_with_the_model() -> None:
    with SimCell.empty(colors={}) as cell:
        cell.run(0.5)
        for arm in ("r", "l"):
            q = cell.robot.arm_q(arm)
            assert np.allclose(q, READY[arm], atol=5e-3)
            model = ArmChain.of(arm).tcp(q)
            assert np.allclose(cell.robot.tcp_pose(arm), model, atol=1e-6)
            assert model[2, 3] == pytest.approx(
                0.15, abs=0.01
            )  # fingertips 15 cm up, pointing down
            assert model[2, 2] == pytest.approx(-1.0, abs=0.01)
