"""A path of poses as animation data, arrows and colours following the forces.

:func:`build_sweep` analyses every pose under one wrench and builds one
:class:`~parastiff.viewer.scene.Scene` per frame with the same objects and the same
scales (chosen on the largest force over the whole path), so that frame-to-frame
changes of arrow length and colour are real changes of force.
:func:`animation_tracks` lists, per object, its position, quaternion, scale and
material colour at every frame; :func:`parastiff.viewer.send.send_sweep` hands
them to Meshcat.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError
from ..spatial import matrix_to_quaternion
from .scene import Scales, Scene, SceneOptions, build_scene, placement, scales
from .visual_model import VisualModel

if TYPE_CHECKING:
    from ..kinematics import Configuration, Mechanism
    from ..stiffness import StiffnessResult


@dataclass(frozen=True)
class Sweep:
    """The frames of a sweep.

    Attributes:
        scenes: one scene per pose, all with the same object paths and scales.
        configurations: the closed-loop configuration of each pose.
        results: the analysis of each pose.
        fps: frames per second of the animation.

    """

    scenes: tuple[Scene, ...]
    configurations: tuple[Configuration, ...]
    results: tuple[StiffnessResult, ...]
    fps: float


@overload
def interpolate_poses(start: Mapping[str, float], end: Mapping[str, float], frames: int) -> list[dict[str, float]]: ...


@overload
def interpolate_poses(start: ArrayLike, end: ArrayLike, frames: int) -> NDArray[np.float64]: ...


def interpolate_poses(start: Any, end: Any, frames: int) -> NDArray[np.float64] | list[dict[str, float]]:
    """``frames`` poses from ``start`` to ``end``, evenly spaced, both ends included.

    The poses are either six numbers x, y, z, roll, pitch, yaw [m, rad] (returned as
    a frames x 6 array) or two mappings with the same coordinate names, e.g.
    ``{"roll": 0.0, "pitch": 0.1}`` [m or rad] (returned as a list of such dicts):
    pose k = start + k (end - start) / (frames - 1), coordinate by coordinate.
    """
    if frames < 2:
        raise InvalidInputError(f"a sweep needs at least 2 frames, got {frames}")
    if isinstance(start, Mapping) or isinstance(end, Mapping):
        if not (isinstance(start, Mapping) and isinstance(end, Mapping) and set(start) == set(end)):
            raise InvalidInputError("a sweep runs between two poses of the same form: six numbers, or the same name=value coordinates")
        keys = list(end)
        values = np.linspace([float(start[k]) for k in keys], [float(end[k]) for k in keys], frames)
        return [dict(zip(keys, (float(v) for v in row), strict=True)) for row in values]
    a, b = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    if a.shape != (6,) or b.shape != (6,):
        raise InvalidInputError("a sweep runs between two poses of six numbers x, y, z, roll, pitch, yaw")
    return np.linspace(a, b, frames)


def build_sweep(
    mechanism: Mechanism,
    poses: Sequence[ArrayLike | Mapping[str, float]],
    wrench: ArrayLike,
    options: SceneOptions | None = None,
    fps: float = 10.0,
    *,
    visuals: VisualModel | None = None,
    package_dirs: Iterable[str | os.PathLike[str]] = (),
) -> Sweep:
    """Analyse every pose under ``wrench`` (F [N]; M [N m]) and build one scene per frame.

    ``visuals`` is the mechanism's visual model, made (with ``package_dirs``, see
    :class:`VisualModel`) when None.
    """
    if len(poses) < 2:
        raise InvalidInputError(f"a sweep needs at least 2 poses, got {len(poses)}")
    if not fps > 0:
        raise InvalidInputError(f"fps must be > 0, got {fps}")
    options = replace(options or SceneOptions(), keep_empty=True)
    visuals = visuals or VisualModel(mechanism, package_dirs)
    cfgs = tuple(mechanism.at(p) for p in poses)
    results = tuple(cfg.analyze(wrench) for cfg in cfgs)
    per_frame = [scales(cfg, res, options) for cfg, res in zip(cfgs, results, strict=True)]
    # One set of scales for the path: the largest force (moment, deflection) gets the drawn size.
    fixed = Scales(
        force=min(s.force for s in per_frame),
        moment=min(s.moment for s in per_frame),
        deflection=min(s.deflection for s in per_frame),
        color_reference=max(s.color_reference for s in per_frame),
    )
    scenes = tuple(build_scene(cfg, res, options, visuals, fixed_scales=fixed) for cfg, res in zip(cfgs, results, strict=True))
    return Sweep(scenes, cfgs, results, fps)


def decompose(transform: NDArray[np.float64]) -> tuple[list[float], list[float], list[float]]:
    """(position [m], quaternion [x, y, z, w], scale) of T = [R diag(s), p; 0 1] with s > 0."""
    linear = transform[:3, :3]
    scale = np.linalg.norm(linear, axis=0)
    rotation = linear / np.where(scale > 0, scale, 1.0)
    return transform[:3, 3].tolist(), matrix_to_quaternion(rotation).tolist(), scale.tolist()


def animation_tracks(sweep: Sweep) -> dict[str, dict[str, list[Any]]]:
    """Per object path, per property ("position", "quaternion", "scale", "material.color"), one value per frame."""
    paths = sweep.scenes[0].paths()
    for k, scene in enumerate(sweep.scenes):
        if scene.paths() != paths:
            raise InvalidInputError(f"frame {k} of the sweep has different objects from frame 0")
    tracks: dict[str, dict[str, list[Any]]] = {p: {"position": [], "quaternion": [], "scale": [], "material.color": []} for p in paths}
    for scene in sweep.scenes:
        for obj in scene.objects:
            position, quaternion, scale = decompose(placement(obj))  # what Meshcat is given: a mesh's own scale kept
            track = tracks[obj.path]
            track["position"].append(position)
            track["quaternion"].append(quaternion)
            track["scale"].append(scale)
            track["material.color"].append(list(obj.color))
    return tracks
