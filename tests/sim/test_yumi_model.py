"""The project's YuMi model against reference forward kinematics, and its own IK.

The reference values (``data/yumi_reference_fk.json``) are the link frames of the Örebro
University YuMi description at eight random joint configurations, computed once; the model
must put every link frame (arm links, gripper bases, fingers) within 0.1 mm of them.
"""

from __future__ import annotations

import json
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from semmem.sim.geometry import quat_to_matrix, rot_x, rot_z, transform
from semmem.sim.kinematics import ArmChain, solve_ik
from semmem.sim.yumi_model import ARMS, joint_names, tcp_link_name, urdf_text, write_urdf

REFERENCE = json.loads((Path(__file__).parent / "data" / "yumi_reference_fk.json").read_text())


@pytest.fixture(scope="module")
def loaded_yumi():
    p = pytest.importorskip("pybullet")
    client = p.connect(p.DIRECT)
    with tempfile.TemporaryDirectory() as tmp:
        body = p.loadURDF(
            str(write_urdf(Path(tmp) / "yumi.urdf")), useFixedBase=True, physicsClientId=client
        )
    joints = {}
    links = {}
    for i in range(p.getNumJoints(body, physicsClientId=client)):
        info = p.getJointInfo(body, i, physicsClientId=client)
        joints[info[1].decode()] = i
        links[info[12].decode()] = i
    yield p, client, body, joints, links
    p.disconnect(physicsClientId=client)


@pytest.mark.parametrize("case", range(len(REFERENCE["cases"])))
def test_link_frames_match_the_reference(loaded_yumi, case: int) -> None:
    p, client, body, joints, links = loaded_yumi
    data = REFERENCE["cases"][case]
    for name, value in data["joints"].items():
        p.resetJointState(body, joints[name], value, physicsClientId=client)
    for link, frame in data["frames"].items():
        state = p.getLinkState(
            body, links[link], computeForwardKinematics=True, physicsClientId=client
        )
        assert np.linalg.norm(np.subtract(state[4], frame["position"])) < 1e-4, link
        assert (
            np.abs(quat_to_matrix(state[5]) - quat_to_matrix(frame["quaternion"])).max() < 1e-4
        ), link
    for arm in ARMS:
        q = [data["joints"][n] for n in joint_names(arm)]
        tcp = p.getLinkState(
            body, links[tcp_link_name(arm)], computeForwardKinematics=True, physicsClientId=client
        )
        assert np.linalg.norm(ArmChain.of(arm).tcp(q)[:3, 3] - tcp[4]) < 1e-6


def test_joint_limits_are_the_reference_limits(loaded_yumi) -> None:
    p, client, body, joints, _ = loaded_yumi
    info = p.getJointInfo(body, joints["yumi_joint_3_r"], physicsClientId=client)
    assert (info[8], info[9]) == pytest.approx((-2.15548162621, 1.3962634016))
    info = p.getJointInfo(body, joints["gripper_l_joint_m"], physicsClientId=client)
    assert info[2] == p.JOINT_PRISMATIC and (info[8], info[9]) == pytest.approx((0.0, 0.025))


def test_robot_weighs_like_a_yumi() -> None:
    root = ET.fromstring(urdf_text())
    total = sum(float(m.get("value", "0")) for m in root.iter("mass"))
    assert 36.0 < total < 40.0  # IRB 14000: 38 kg


def test_committed_urdf_is_the_generated_one() -> None:
    committed = Path(__file__).parents[2] / "semmem" / "sim" / "yumi.urdf"
    assert committed.read_text(encoding="utf-8") == urdf_text()


@pytest.mark.parametrize(("arm", "y"), [("r", -0.15), ("l", 0.15)])
def test_ik_reaches_a_table_pose_within_limits(arm: str, y: float) -> None:
    chain = ArmChain.of(arm)
    target = transform((0.38, y, 0.02), rot_z(0.4) @ rot_x(np.pi))
    rng = np.random.default_rng(3)
    seeds = [rng.uniform(chain.lower, chain.upper) for _ in range(30)]
    q = solve_ik(arm, target, seeds[0], extra_seeds=seeds[1:])
    assert q is not None
    assert chain.within_limits(q)
    assert np.linalg.norm(chain.tcp(q)[:3, 3] - target[:3, 3]) < 5e-4


def test_ik_reports_an_unreachable_pose() -> None:
    target = transform((1.5, 0.0, 0.0), rot_x(np.pi))
    assert solve_ik("r", target, np.zeros(7)) is None
