"""Perception: RGB-D frames and point clouds to ``PerceivedObject`` records.

The paper's pipeline on the cell's own camera: the table plane is removed and what stands on
it is cut into candidates (``segmentation``); each gets a VFH-style global descriptor on
open3d normals, a metric footprint and a camera-roll histogram (``descriptor``); the nearest
of the views rendered from the project's part models (``templates``) names its type and
viewpoint, the CRH gives candidate rolls and planar ICP the pose on the table
(``recognition``, ``pose``). A small torch network on a canonical height map (``classifier``)
can be used beside the descriptor; how the two are combined is a setting (``pipeline``) and
is measured by ``bench/bench_perception.py``. Colour is named in CIELAB from the ontology's
reference colours (``colour``), size from its extent bounds (``knowledge``).

Modules here import open3d, torch and pybullet only inside the functions that need them;
``frame`` and ``knowledge`` need numpy and rdflib only. Perception never writes to the store
and never reads the simulator's ground truth (``scoring`` and ``synthetic`` are for the
benchmark, the tests and training).
"""
