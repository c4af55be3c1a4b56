"""The inspector's mode animation: one period of a natural mode as per-frame placements the page plays itself.

POST /api/mode answers, for the page's pose and wrench, the frames of
:func:`parastiff.viewer.mode_animation.build_mode_animation` (the poses
p + a_k dp, exp(a_k [dtheta]x) R with a_k = c sin(2 pi k / n), loops closed at every
frame, c set so that the largest platform-joint displacement is the amplitude
drawn): for every object of the scene that moves or changes colour over the
period, its position [m], quaternion [x, y, z, w], scale and colour [r, g, b, opacity]
at each frame, the layout of :func:`parastiff.viewer.animation.animation_tracks`.
The page interpolates between the frames (one period shown in
:data:`DISPLAY_PERIOD` seconds) and applies them to its own Meshcat scene, so
nothing goes through Meshcat's server while a mode plays: one request per mode
chosen, no traffic per frame, and stopping is local (the page puts back the
placements it had, the pose it shows being the reference).
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import InconsistentPoseError, InvalidInputError, ParastiffError, SingularConfigurationError, UnreachablePoseError
from ..viewer.animation import decompose
from ..viewer.mode_animation import build_mode_animation
from ..viewer.scene import placement
from .requests import BadRequest, Request
from .service import PoseRefused

if TYPE_CHECKING:
    from ..viewer.scene import Scene, SceneOptions
    from ..viewer.visual_model import VisualModel
    from .service import Inspector

FRAMES = 24
"""Frames of one period (the page interpolates between them): 40 ms of server time on paper_6sps."""
DIGITS = 7
"""Decimals sent of each number (0.1 um of a position [m]: far below a pixel; half the bytes of full precision)."""
DISPLAY_PERIOD = 2.0
"""Seconds the page takes for one period of any mode (the real ones last milliseconds)."""


def mode_frames(inspector: Inspector, request: Request, visuals: VisualModel, options: SceneOptions) -> dict[str, Any]:
    """The frames of mode ``request.mode`` about the request's pose under its wrench (JSON-ready, SI).

    ``visuals`` and ``options`` are those of the page's scene
    (:class:`~parastiff.inspector.drawing.SceneDrawer`), so that the objects have
    the paths the page holds.

    Raises:
        BadRequest: no mode asked for.
        PoseRefused: the pose cannot be taken, it has no modes (a model without
            inertials), or the swing leaves what the mechanism can take (reason
            "mode"; a smaller amplitude may do).

    """
    if request.mode is None:
        raise BadRequest("a mode animation needs a mode: an integer from 1 to 6 (1 = lowest frequency)")
    started = time.perf_counter()
    cfg, result = inspector.configuration(request)
    try:
        modes = cfg.modes()
    except ParastiffError as exc:
        raise PoseRefused(f"no natural modes at this pose: {exc}", "modes") from None
    try:
        animation = build_mode_animation(
            cfg, modes, request.mode, result.wrench, options, amplitude=request.amplitude, frames=FRAMES, visuals=visuals
        )
    except InconsistentPoseError as exc:  # a US limb's elastic stretch is part of the mode
        limb = "a limb" if exc.limb is None else f"limb {exc.limb}"
        raise PoseRefused(
            f"mode {request.mode} stretches {limb}, whose length is fixed (that stretch is elastic); the inspector draws modes with rigid legs only",
            "mode",
            () if exc.limb is None else (exc.limb,),
        ) from None
    except UnreachablePoseError as exc:
        raise PoseRefused(
            f"mode {request.mode}'s swing leaves the workspace: {exc}; give a smaller amplitude",
            "mode",
            () if exc.limb is None else (exc.limb,),
        ) from None
    except SingularConfigurationError as exc:
        raise PoseRefused(
            f"mode {request.mode}'s swing passes a singular pose: {exc}; give a smaller amplitude", "mode", exc.limbs
        ) from None
    return {
        "model": inspector.name,
        "pose": cfg.pose.as_vector().tolist(),
        "wrench": result.wrench.tolist(),
        "mode": animation.mode,
        "frequency": animation.frequency,
        "period": 1.0 / animation.frequency,
        "motion": animation.motion,
        "factor": animation.factor,
        "amplitude": animation.amplitude,
        "caption": animation.caption(),
        "frames": FRAMES,
        "display_period": DISPLAY_PERIOD,
        "tracks": moving_tracks(animation.sweep.scenes),
        "seconds": time.perf_counter() - started,
        "units": {"frequency": "Hz", "period": "s", "factor": "sqrt(kg)", "amplitude": "m", "position": "m", "display_period": "s"},
    }


def moving_tracks(scenes: tuple[Scene, ...]) -> dict[str, dict[str, list[Any]]]:
    """Per object that moves or changes colour over ``scenes``: its position, quaternion, scale and colour at each frame.

    The placement is the one Meshcat is given (:func:`~parastiff.viewer.scene.placement`,
    a mesh's scale included); the colour is (r, g, b, opacity), as
    :func:`~parastiff.viewer.send.update_scene` sends it. Objects that stay put
    (the base, its joints) are left out: the page keeps them as drawn.
    """
    paths = scenes[0].paths()
    if any(scene.paths() != paths for scene in scenes):
        raise InvalidInputError("the frames of a mode's animation hold different objects")
    tracks: dict[str, dict[str, list[Any]]] = {}
    for k, first in enumerate(scenes[0].objects):
        objects = [scene.objects[k] for scene in scenes]
        placements = [placement(obj) for obj in objects]
        colours = np.array([[*obj.color, obj.opacity] for obj in objects])
        if all(np.array_equal(p, placements[0]) for p in placements) and (colours == colours[0]).all():
            continue
        parts = [decompose(p) for p in placements]
        tracks[first.path] = {
            name: np.round(np.array([part[i] for part in parts]), DIGITS).tolist()
            for i, name in enumerate(("position", "quaternion", "scale"))
        }
        tracks[first.path]["color"] = np.round(colours, DIGITS).tolist()
    return tracks
