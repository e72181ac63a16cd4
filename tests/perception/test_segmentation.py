"""Table removal, clustering and the too-small rule on rendered scenes."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from semmem.perception.noise import CameraNoise
from semmem.perception.segmentation import SegmentationConfig, segment
from semmem.sim import parts
from semmem.sim.camera import CellCamera


def _centres(clusters: list) -> np.ndarray:  # type: ignore[type-arg]
    return np.array([c.points[:, :2].mean(axis=0) for c in clusters])


def test_the_table_is_found_and_each_part_is_one_cluster(client: int, camera: CellCamera,
                                                          rng: np.random.Generator) -> None:
    parts.spawn_table(client)
    placed = [("Nut", 0.35, 0.1), ("Washer", 0.45, -0.1), ("Clip", 0.5, 0.15)]
    for name, x, y in placed:
        parts.spawn_part(client, name, (0.2, 0.3, 0.8, 1.0), (x, y), 0.4)
    plane, clusters, _ = segment(camera.render(client), SegmentationConfig(), rng)
    assert np.allclose(plane.normal, [0, 0, 1], atol=1e-4)
    assert abs(plane.offset) < 1e-4
    assert len(clusters) == 3
    centres = _centres(clusters)
    for _, x, y in placed:
        assert np.min(np.hypot(centres[:, 0] - x, centres[:, 1] - y)) < 0.003


def test_a_washer_of_the_tables_colour_is_still_found_by_its_height(
        client: int, camera: CellCamera, rng: np.random.Generator) -> None:
    parts.spawn_table(client)
    parts.spawn_part(client, "Washer", parts.TABLE_RGBA, (0.4, 0.0), 0.0)
    _, clusters, _ = segment(camera.render(client), SegmentationConfig(), rng)
    assert len(clusters) == 1
    assert clusters[0].heights.max() < 0.002


def test_candidates_smaller_than_the_threshold_are_rejected(
        client: int, camera: CellCamera, rng: np.random.Generator) -> None:
    parts.spawn_table(client)
    speck = parts.part_model(None, shape="rectangular", dimensions=(0.003, 0.003, 0.003))
    parts.spawn_model(client, speck, (0.9, 0.1, 0.1, 1.0), (0.4, 0.0, 0.0015))
    parts.spawn_part(client, "Nut", (0.9, 0.1, 0.1, 1.0), (0.45, 0.1), 0.0)
    frame = camera.render(client)
    loose = replace(SegmentationConfig(), min_extent=0.001, min_width=0.001, min_points=3)
    assert len(segment(frame, loose, rng)[1]) == 2
    strict = replace(SegmentationConfig(), min_extent=0.007)
    _, clusters, _ = segment(frame, strict, rng)
    assert len(clusters) == 1
    assert np.allclose(_centres(clusters)[0], [0.45, 0.1], atol=0.003)


def test_objects_outside_the_workspace_are_left_out(client: int, camera: CellCamera,
                                                    rng: np.random.Generator) -> None:
    parts.spawn_table(client)
    parts.spawn_part(client, "Nut", (0.2, 0.3, 0.8, 1.0), (0.24, 0.0), 0.0)  # output-bin area
    parts.spawn_part(client, "Nut", (0.2, 0.3, 0.8, 1.0), (0.40, 0.0), 0.0)
    frame = camera.render(client)
    assert len(segment(frame, SegmentationConfig(), rng)[1]) == 1
    everything = replace(SegmentationConfig(), workspace=None)
    assert len(segment(frame, everything, rng)[1]) == 2


def test_a_noisy_frame_is_smoothed_and_still_segmented(client: int, camera: CellCamera,
                                                       rng: np.random.Generator) -> None:
    parts.spawn_table(client)
    for i, name in enumerate(("Nut", "Screw", "Bolt", "Washer", "Clip")):
        parts.spawn_part(client, name, (0.8, 0.2, 0.1, 1.0), (0.34 + 0.06 * i, 0.05), 0.3 * i)
    noisy = CameraNoise().apply(camera.render(client), rng)
    plane, clusters, used = segment(noisy, SegmentationConfig(), rng)
    assert used is not noisy  # smoothed
    assert plane.residual < 0.0005
    assert len(clusters) == 5
