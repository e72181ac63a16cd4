"""The physics settings of the cell and connecting a PyBullet client with them.

The settings are the ones measured in docs/physics.md ("Physical grasps of small parts"): a time
step of 1 ms and 200 solver iterations make two-finger friction grasps of 2–8 g parts reliable,
where PyBullet's defaults (1/240 s, 50 iterations) let the fingers close through them. Mesh
shapes get a collision margin of 1e-4 m (set where the shapes are made, ``semmem.sim.parts``);
grip forces of 5–20 N come from the action individuals.
"""

from __future__ import annotations

from dataclasses import dataclass

from semmem.errors import SimulationError

GRAVITY = -9.81


@dataclass(frozen=True)
class PhysicsSettings:
    """How the cell's physics is stepped.

    Attributes:
        time_step: seconds per physics step.
        solver_iterations: constraint solver iterations per step.
    """

    time_step: float = 1.0 / 1000.0
    solver_iterations: int = 200


def connect(gui: bool = False) -> int:
    """Open a PyBullet client: headless (DIRECT) unless ``gui``.

    Raises:
        SimulationError: no GUI can be opened (no display).
    """
    from semmem.noise import quiet_import

    p = quiet_import("pybullet")  # its build-time banner is written from C at import
    client = p.connect(p.GUI if gui else p.DIRECT)
    if client < 0:
        raise SimulationError(
            "expected to open a PyBullet GUI window, but none could be opened",
            hint="there is probably no display here; leave the gui flag off (headless)",
        )
    if gui:
        p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=client)
    return int(client)


def configure(client_id: int, settings: PhysicsSettings) -> None:
    """Apply the settings and gravity to a client."""
    import pybullet as p

    p.setGravity(0.0, 0.0, GRAVITY, physicsClientId=client_id)
    p.setTimeStep(settings.time_step, physicsClientId=client_id)
    p.setPhysicsEngineParameter(
        numSolverIterations=settings.solver_iterations,
        deterministicOverlappingPairs=1,
        physicsClientId=client_id,
    )
