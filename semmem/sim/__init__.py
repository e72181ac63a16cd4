"""The simulated YuMi cell in PyBullet (headless by default).

Modules, each with one job:

- ``cell``: ``SimCell`` (build from a scene, step, ground-truth observation, save/load, snapshot)
- ``scenes``: ``demo_scene`` (the paper's Experiment 1 table) and seeded ``random_scene``
- ``parts``: the part models with real dimensions, ``spawn_part``, the table
- ``yumi_model``: the project's YuMi description (kinematic data, URDF writer; ``yumi.urdf``)
- ``kinematics``: forward and inverse kinematics of one arm, in numpy
- ``robot``: the YuMi in a client (joints, fingertip poses, finger contacts, motor commands)
- ``motion``: planned joint and straight-line motions, gripper motions, collision watch
- ``physics``: the measured physics settings; ``colors``: ontology colour terms to RGBA
- ``state``: saving and loading a cell; ``snapshot``: PNG images
- ``camera``: the perception camera (owned by perception)

Importing this package imports no simulator: PyBullet is imported inside the functions that
use it.
"""
