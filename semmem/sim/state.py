"""Saving a simulated cell to a JSON file and building it again in another process.

The file holds what is needed to continue in the same cell: the physics settings and seed,
the simulated time, the colour table, every robot joint and the finger motor commands, what
each gripper holds, and every scene object with its model (type, size, shape, extents), its
colour, its exact pose and velocity. Loading builds a fresh client with the same table, output
bin and robot, puts everything back at its saved pose and re-applies the motor commands, so a
held part is gripped again by the same fingers with the same force.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from semmem.errors import SimulationError
from semmem.sim.parts import has_model, part_model
from semmem.sim.physics import PhysicsSettings
from semmem.sim.yumi_model import ARMS

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

FORMAT = "semmem-sim-cell"
VERSION = 1


def cell_state(cell: SimCell) -> dict[str, Any]:
    """The cell's state as a JSON-ready mapping."""
    import pybullet as p

    objects = []
    for key, obj in cell.objects.items():
        position, quat = p.getBasePositionAndOrientation(obj.body, physicsClientId=cell.client_id)
        linear, angular = p.getBaseVelocity(obj.body, physicsClientId=cell.client_id)
        objects.append(
            {
                "key": key,
                "type": obj.type_name,
                "color": obj.color,
                "size": obj.size,
                "shape": obj.shape,
                "built_as": obj.built_as,
                "extents": list(obj.model.extents),
                "rgba": list(obj.rgba),
                "position": list(position),
                "quaternion": list(quat),
                "linear_velocity": list(linear),
                "angular_velocity": list(angular),
            }
        )
    return {
        "format": FORMAT,
        "version": VERSION,
        "seed": cell.seed,
        "sim_time": cell.sim_time,
        "settings": {
            "time_step": cell.settings.time_step,
            "solver_iterations": cell.settings.solver_iterations,
        },
        "colors": {term: list(rgba) for term, rgba in cell.colors.items()},
        "robot": cell.robot.joint_state(),
        "arm_targets": {arm: list(cell.robot.arm_target[arm]) for arm in ARMS},
        "finger_commands": {arm: list(cell.robot.finger_command[arm]) for arm in ARMS},
        "held": dict(cell.held),
        "stand_ins": dict(cell.stand_ins),
        "objects": objects,
    }


def save_cell(cell: SimCell, path: Path) -> None:
    """Write the cell's state to ``path`` atomically (write, fsync, rename)."""
    text = json.dumps(cell_state(cell), indent=1)
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", encoding="utf-8") as handle:
        handle.write(text)
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(tmp, path)


def load_cell(cls: type[SimCell], path: Path, *, gui: bool = False) -> SimCell:
    """Build the cell saved at ``path``.

    Raises:
        SimulationError: the file is missing, unreadable or not a saved cell.
    """
    import pybullet as p

    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError) as err:  # RecursionError: nested too deep
        raise SimulationError(f"expected a saved cell (JSON) at {path}, got: "
                              f"{err or type(err).__name__}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise SimulationError(f"expected a file of format '{FORMAT}' at {path}, got something else")
    if data.get("version") != VERSION:
        raise SimulationError(
            f"expected a saved cell of version {VERSION}, got {data.get('version')}"
        )
    try:
        settings = PhysicsSettings(**data["settings"])
        colors = {term: tuple(rgba) for term, rgba in data["colors"].items()}
        seed = int(data["seed"])
    except (KeyError, TypeError, ValueError, AttributeError) as err:
        raise SimulationError(f"expected a complete saved cell at {path}, it lacks {err}"
                              ) from None
    cell = cls.empty(seed=seed, gui=gui, colors=colors, settings=settings)
    try:
        cell.sim_time = float(data["sim_time"])
        for arm in ARMS:
            joints = data["robot"][arm]
            cell.robot.reset_arm(arm, joints[:7])
            for joint, value in zip(cell.robot.finger_joints[arm], joints[7:], strict=True):
                p.resetJointState(cell.robot.body, joint, value, physicsClientId=cell.client_id)
            cell.robot.command_arm(arm, data["arm_targets"][arm])
            opening, force = data["finger_commands"][arm]
            cell.robot.command_fingers(arm, opening, force)
        for item in data["objects"]:
            # an unknown solid or a learned type is rebuilt from the extents it had
            unknown = item["type"] == "NewObject"
            built_as = item.get("built_as")
            model = part_model(
                None if unknown else item["type"],
                item["size"],
                shape=item["shape"],
                dimensions=(item["extents"] if not has_model(item["type"]) and not built_as
                            else None),
                stand_in=built_as,
            )
            obj = cell.add_object(
                model,
                type_name=item["type"],
                color=item["color"],
                size=item["size"],
                shape=item["shape"],
                rgba=tuple(item["rgba"]),
                position=tuple(item["position"]),
                quaternion=tuple(item["quaternion"]),
                key=item["key"],
                built_as=built_as,
            )
            p.resetBaseVelocity(
                obj.body,
                item["linear_velocity"],
                item["angular_velocity"],
                physicsClientId=cell.client_id,
            )
        cell.held = {arm: data["held"].get(arm) for arm in ARMS}
        cell.stand_ins = {str(k): str(v) for k, v in data.get("stand_ins", {}).items()}
    except (KeyError, TypeError, ValueError, AttributeError, IndexError) as err:
        cell.close()
        raise SimulationError(f"expected a complete saved cell at {path}, it lacks {err}") from None
    return cell
