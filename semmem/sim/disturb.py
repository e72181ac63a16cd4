"""Disturbances of the simulated cell: parts moved on the table as a person or a conveyor
would move them, so that a watching memory has something to follow (``semmem watch
--disturb``).

A nudged part keeps its height and orientation and is moved in the table plane by up to a
given distance, in a random direction (from the generator passed in); a move that would leave
the area the parts are kept in (``AREA``) is made in the opposite direction. Held parts and
parts in the output bin are left alone. The physics is not stepped: parts are placed, not
pushed (two parts may overlap).
"""

from __future__ import annotations

import math

import numpy as np

from semmem.sim.cell import SimCell

AREA = ((0.25, 0.62), (-0.32, 0.32))  # x and y bounds (metres) parts are nudged within


def nudge_parts(cell: SimCell, rng: np.random.Generator, count: int, step: float) -> list[str]:
    """Move ``count`` parts of the cell (chosen at random) by up to ``step`` metres.

    Returns:
        The cell's keys of the parts moved.
    """
    import pybullet as p

    free = [k for k in cell.objects if cell.holder_of(k) is None and not cell.in_output_bin(k)]
    chosen = [free[i] for i in rng.choice(len(free), size=min(count, len(free)), replace=False)]
    for key in chosen:
        position, quaternion = cell.object_pose(key)
        angle = float(rng.uniform(0.0, 2 * math.pi))
        distance = float(rng.uniform(0.0, step))
        x, y = (float(position[0]) + distance * math.cos(angle),
                float(position[1]) + distance * math.sin(angle))
        if not (AREA[0][0] <= x <= AREA[0][1] and AREA[1][0] <= y <= AREA[1][1]):
            x, y = (float(position[0]) - distance * math.cos(angle),
                    float(position[1]) - distance * math.sin(angle))
        p.resetBasePositionAndOrientation(cell.objects[key].body, (x, y, float(position[2])),
                                          quaternion, physicsClientId=cell.client_id)
    return chosen
