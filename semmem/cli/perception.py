"""The perception commands: ``semmem perceive`` and ``semmem perception train|build-templates``.

``perceive`` builds the simulated cell from a scene file (or the demo cell), renders its
camera and perceives the frame, or perceives RGB-D files / a point cloud; it writes what it
saw as a scene file (docs/interfaces.md). It never reads the simulator's ground truth.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from semmem.errors import BadInputError


def _knowledge(ontology: str | None) -> Any:
    from semmem.perception.knowledge import PerceptionKnowledge

    if ontology is None:
        from semmem.memory.files import packaged_ontology

        ontology = str(packaged_ontology())
    return PerceptionKnowledge.from_ontology_file(ontology)


def _bar(label: str) -> Callable[[int, int], None]:
    """A progress callback that prints ``label done/total`` on standard error."""

    def report(done: int, total: int) -> None:
        click.echo(f"\r{label} {done}/{total}", err=True, nl=done == total)

    return report


@click.command("perceive")
@click.argument("files", nargs=-1, type=click.Path(dir_okay=False))
@click.option(
    "--from",
    "source",
    type=click.Choice(["sim", "files"]),
    default=None,
    help="Perceive the simulated cell (default without FILES) or the FILES given.",
)
@click.option(
    "--scene",
    "scene_file",
    type=click.Path(dir_okay=False),
    help="Scene file the simulated cell is built from (default: the demo cell); what of it "
    "the camera does not see is reported with the reason.",
)
@click.option(
    "--seed",
    type=int,
    default=0,
    show_default=True,
    help="Seed of the simulated cell, of the camera noise and of perception's random draws.",
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="Write the scene file (or the JSON) here (default: standard output).",
)
@click.option("--json", "as_json", is_flag=True,
              help="Write JSON (objects, the frame's pose and table, what was not seen) "
              "instead of a scene file.")
@click.option(
    "--ontology",
    type=click.Path(exists=True, dir_okay=False),
    help="Ontology file with the colours and sizes (default: the packaged one).",
)
@click.option(
    "--noise/--no-noise",
    default=False,
    show_default=True,
    help="Add camera noise (depth noise, colour jitter, lighting) to the frame.",
)
@click.option(
    "--fusion",
    type=click.Choice(["descriptor", "classifier", "product"]),
    default="product",
    show_default=True,
    help="How the type is decided: template descriptor, classifier, or both (the descriptor "
    "alone when no classifier weights fit the part models).",
)
@click.option(
    "--camera-to-base",
    "pose_file",
    type=click.Path(exists=True, dir_okay=False),
    help="JSON file with the camera's 4 x 4 pose in the robot base frame (for FILES in the "
    "camera's coordinates; without it the pose is fitted to the support plane).",
)
@click.option("--depth-scale", type=float, default=None,
              help="Metres per unit of an RGB-D depth PNG (overrides its JSON file).")
@click.option("--units", type=click.Choice(["m", "cm", "mm"]), default=None,
              help="Unit of a point cloud's coordinates (default: m).")
@click.option(
    "--save-frame",
    type=click.Path(dir_okay=False),
    help="Also write the frame as RGB-D files (STEM_color.png, STEM_depth.png, STEM.json).",
)
@click.option("--timing", is_flag=True, help="Print per-stage times on standard error.")
def perceive(
    files: tuple[str, ...],
    source: str | None,
    scene_file: str | None,
    seed: int,
    output: str | None,
    as_json: bool,
    ontology: str | None,
    noise: bool,
    fusion: str,
    pose_file: str | None,
    depth_scale: float | None,
    units: str | None,
    save_frame: str | None,
    timing: bool,
) -> None:
    """Perceive the cell's camera (or RGB-D / point-cloud FILES) and write a scene file."""
    from semmem.outputs.writing import plan_output
    from semmem.perception.deps import native_stdout_to_stderr

    if output is not None:  # refused (a memory's file, a folder …) before perceiving
        plan_output(output, "scene file")
    mode = source or ("files" if files else "sim")
    if mode == "files" and not files:
        raise BadInputError("expected RGB-D or point-cloud FILES with --from files, got none")
    if mode == "sim" and files:
        raise BadInputError(f"expected no FILES with --from sim, got {len(files)}")
    if mode == "sim" and (pose_file or depth_scale is not None or units):
        raise BadInputError("expected --camera-to-base, --depth-scale and --units with FILES, "
                            "got them with the simulated cell")
    with native_stdout_to_stderr():  # Open3D and PyBullet print from C++ on standard output
        text = _perceive(files, mode, scene_file, seed, as_json, ontology, noise, fusion,
                         pose_file, depth_scale, units, save_frame, timing)
    if output is not None:
        from semmem.outputs import write_output

        write_output(output, text.encode("utf-8"), what="scene file")
    else:
        click.echo(text, nl=False)


def _as_seen(spec: Any, knowledge: Any) -> Any:
    """The scene with each record of a learned type (no model of its own, no dimensions)
    given the geometry its type was seen with (the ontology's observed signatures)."""
    from dataclasses import replace

    from semmem.records import seen_geometry
    from semmem.sim.parts import UNKNOWN_TYPES, has_model

    records = []
    for record in spec.objects:
        seen = [s for s in knowledge.signatures
                if record.type is not None and s.type.lower() == str(record.type).lower()]
        if record.type not in UNKNOWN_TYPES and not has_model(record.type) \
                and record.dimensions is None and seen:
            shape, dims = seen_geometry(seen)
            record = replace(record, type=seen[0].type, dimensions=dims,
                             shape=record.shape or shape)
        records.append(record)
    return replace(spec, objects=tuple(records))


def _perceive(files: tuple[str, ...], mode: str, scene_file: str | None, seed: int,
              as_json: bool, ontology: str | None, noise: bool, fusion: str,
              pose_file: str | None, depth_scale: float | None, units: str | None,
              save_frame: str | None, timing: bool) -> str:
    """Everything ``perceive`` does up to the text it writes."""
    import json

    import numpy as np

    from semmem.memory.scenefile import read_scene_file, write_scene_file
    from semmem.perception.io import read_pose_file, write_rgbd
    from semmem.perception.sources import frame_from_files
    from semmem.records import SceneSpec
    from semmem.sim.camera import CellCamera

    spec = read_scene_file(scene_file) if scene_file is not None else None
    pose = read_pose_file(pose_file) if pose_file else None
    camera = CellCamera()
    loaded = None
    if mode != "sim":  # read (and refused) before the templates and weights are loaded
        loaded = frame_from_files(files, camera, depth_scale=depth_scale, units=units,
                                  camera_to_base=pose)
    from semmem.perception.noise import CameraNoise
    from semmem.perception.pipeline import Perceiver, PerceptionConfig
    from semmem.perception.report import diagnostics, frame_summary

    knowledge = _knowledge(ontology)
    config = PerceptionConfig(fusion=fusion, seed=seed)  # type: ignore[arg-type]
    perceiver = Perceiver.load(knowledge, config=config, camera=camera,
                               classifier=fusion != "descriptor",
                               progress=_bar("building templates"))
    rng = np.random.default_rng(seed)
    cam_noise = CameraNoise() if noise else None
    if loaded is not None:
        frame, origin = loaded.frame, loaded.source
    else:
        from semmem.sim.cell import SimCell

        if spec is None:
            from semmem.sim.scenes import demo_scene

            spec = demo_scene()
        with SimCell.from_scene(_as_seen(spec, knowledge), seed=seed) as cell:
            light = cam_noise.light_direction(rng) if cam_noise else None
            frame = perceiver.camera.render(cell.client_id, light_direction=light)
        origin = "sim"
    if cam_noise is not None:
        frame = cam_noise.apply(frame, rng)
    if save_frame:
        write_rgbd(frame, Path(save_frame).with_suffix(""))
    result = perceiver.perceive(frame)
    summary = frame_summary(frame, result.plane, origin)
    for line in diagnostics(summary):
        click.echo(line, err=True)
    unseen = perceiver.unseen(spec.objects, result) if spec is not None else []
    for item in unseen:
        click.echo(f"scene file object {item.index + 1}: {item.describe()}", err=True)
    if timing:
        click.echo(" ".join(f"{k}={v * 1000:.1f}ms" for k, v in result.timings.items()), err=True)
    if as_json:
        document = {
            "objects": [r.to_dict() for r in result.objects],
            "frame": summary,
            "unseen": [u.to_json() for u in unseen],
            "timings_ms": {k: round(v * 1000, 2) for k, v in result.timings.items()},
        }
        return json.dumps(document, indent=2) + "\n"
    scene = SceneSpec(objects=tuple(result.objects), robot="YuMi", origin="perception")
    return write_scene_file(scene, None)


@click.group("perception")
def perception() -> None:
    """Build the template database and train the classifier that perception uses."""


@perception.command("build-templates")
@click.option(
    "--cache-dir",
    type=click.Path(file_okay=False),
    help="Where to keep the database (default: $SEMMEM_CACHE_DIR or ~/.cache/semmem/perception).",
)
@click.option("--force", is_flag=True, help="Rebuild even when a current database exists.")
def build_templates_command(cache_dir: str | None, force: bool) -> None:
    """Render every part model's views and store their descriptors."""
    from semmem.perception.templates import (
        build_templates,
        default_cache_dir,
        load_or_build,
        template_key,
    )
    from semmem.sim.camera import CellCamera

    camera = CellCamera()
    started = time.perf_counter()
    if force:
        db = build_templates(camera, progress=_bar("rendering"))
        folder = Path(cache_dir) if cache_dir else default_cache_dir()
        path = folder / f"templates-{template_key(camera, 3)}.npz"
        db.save(path)
    else:
        db = load_or_build(camera, cache_dir=cache_dir, progress=_bar("rendering"))
        folder = Path(cache_dir) if cache_dir else default_cache_dir()
        path = folder / f"templates-{db.key}.npz"
    click.echo(
        f"{len(db)} templates of {len(set(db.types))} types in {path} "
        f"({time.perf_counter() - started:.1f} s)"
    )


@perception.command("train")
@click.option(
    "--scenes",
    type=int,
    default=300,
    show_default=True,
    help="Synthetic scenes rendered for training.",
)
@click.option("--epochs", type=int, default=30, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="Weights file (default: the cache, where perception finds it).",
)
@click.option(
    "--ontology",
    type=click.Path(exists=True, dir_okay=False),
    help="Ontology file with the colours (default: the packaged one).",
)
def train(scenes: int, epochs: int, seed: int, output: str | None, ontology: str | None) -> None:
    """Render seeded synthetic scenes and train the classifier on them."""
    from semmem.perception.classifier import (
        classifier_key,
        render_training_set,
        train_classifier,
    )
    from semmem.perception.templates import default_cache_dir
    from semmem.sim.camera import CellCamera

    if scenes < 1 or epochs < 1:
        raise BadInputError(f"expected at least 1 scene and 1 epoch, got {scenes} and {epochs}")
    if output is not None:
        from semmem.outputs.writing import plan_output

        plan_output(output, "classifier weights")  # refused before hours of training
    camera = CellCamera()
    knowledge = _knowledge(ontology)
    data = render_training_set(
        knowledge, camera, scenes=scenes, seed=seed, progress=_bar("rendering scenes")
    )
    click.echo(f"{len(data.labels)} samples of {len(data.classes)} classes", err=True)

    def report(epoch: int, total: int, loss: float, accuracy: float) -> None:
        click.echo(
            f"epoch {epoch}/{total}  loss {loss:.4f}  validation accuracy {accuracy:.3f}", err=True
        )

    clf = train_classifier(
        data, key=classifier_key(camera), epochs=epochs, seed=seed, progress=report
    )
    key = classifier_key(camera)
    path = Path(output) if output else default_cache_dir() / f"classifier-{key}.pt"
    clf.save(path)
    click.echo(
        f"weights in {path}: validation accuracy "
        f"{clf.metrics['validation_accuracy']:.3f} on {len(data.labels)} samples"
    )


@perception.command("convert")
@click.argument("cloud", type=click.Path(exists=True, dir_okay=False))
@click.option("-o", "--output", "stem", required=True, type=click.Path(dir_okay=False),
              help="Path of the RGB-D files without suffix: STEM.json, STEM_depth.png, "
              "STEM_color.png (when the cloud has colour), STEM_labels.png (when labelled).")
@click.option("--camera-to-base", "pose_file", type=click.Path(exists=True, dir_okay=False),
              help="JSON file with the camera's 4 x 4 pose in the robot base frame, written "
              "into STEM.json (without it, a reader fits the pose to the support plane).")
@click.option("--units", type=click.Choice(["m", "cm", "mm"]), default=None,
              help="Unit of the cloud's coordinates (default: m).")
def convert(cloud: str, stem: str, pose_file: str | None, units: str | None) -> None:
    """Convert an organised point cloud (a depth camera's PCD) to RGB-D files.

    The intrinsics are fitted to the points; depth is written in 0.1 mm units; pixels
    without depth get no colour; a ``label`` field becomes STEM_labels.png.
    """
    from dataclasses import replace

    import numpy as np

    from semmem.perception.clouds import frame_from_organised, read_cloud
    from semmem.perception.deps import native_stdout_to_stderr
    from semmem.perception.frame import PoseSource
    from semmem.perception.io import read_pose_file, with_fitted_pose, write_rgbd
    from semmem.perception.sources import UNITS

    pose = read_pose_file(pose_file) if pose_file else None
    with native_stdout_to_stderr():
        data = read_cloud(cloud, units=UNITS[units or "m"])
        frame = frame_from_organised(data, cloud, "--units", UNITS[units or "m"])
        if pose is not None:
            frame = replace(frame, camera_to_base=pose, pose_source=PoseSource.GIVEN)
        else:
            with_fitted_pose(frame)  # refuses, with the reason, a cloud no pose fits
        labels = None if data.labels is None else data.labels.reshape(frame.depth.shape)
        # a pixel without depth is never perceived: its colour is not kept
        frame = replace(frame, rgb=np.where(frame.valid_mask()[:, :, None], frame.rgb,
                                            np.uint8(0)).astype(np.uint8))
        meta = write_rgbd(frame, Path(stem), depth_scale=0.0001, labels=labels,
                          extra={"source": Path(cloud).name})
    k = frame.intrinsics
    click.echo(f"{meta}: {k.width} x {k.height} pixels, fx {k.fx:.1f}, fy {k.fy:.1f}, "
               f"{int(frame.valid_mask().sum())} with depth, "
               f"{'colour' if frame.has_color else 'no colour'}, "
               f"{'labels' if labels is not None else 'no labels'}, "
               f"{'pose given' if pose is not None else 'pose to be fitted on reading'}")
