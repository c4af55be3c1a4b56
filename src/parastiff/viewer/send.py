"""The thin layer that talks to Meshcat: scenes, sweeps, camera and the static page.

Everything else in :mod:`parastiff.viewer` builds plain data
(:class:`~parastiff.viewer.scene.Scene`, :class:`~parastiff.viewer.animation.Sweep`);
these functions hand it to a ``meshcat.Visualizer`` (besides the server launch in
:mod:`parastiff.viewer.session`, the only code that calls Meshcat). A server that
stopped answering raises :class:`~parastiff.viewer.session.ViewerServerError`.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path
from typing import Any, ParamSpec, TypeVar

import numpy as np

from ..errors import InvalidInputError
from ._deps import import_meshcat
from .animation import Sweep, animation_tracks
from .colors import to_hex
from .scene import ROOT, Scene, SceneObject, placement
from .session import ViewerServerError
from .visual_model import Shape

# Where Meshcat's default camera sits, in its y-up "rotated" frame [m] (base-frame
# x, z, -y): in front of and above the mechanism, looking at the origin (which
# set_camera moves to mid-height of the mechanism).
CAMERA_POSITION = (0.55, 0.33, 0.55)

FRAMED_RADIUS = 0.35
"""The radius [m] about the orbit centre that :data:`CAMERA_POSITION` frames; a larger mechanism moves the camera out in proportion."""


def camera_framing(
    points: Any, reference_height: float, position: tuple[float, float, float] = CAMERA_POSITION
) -> tuple[float, tuple[float, float, float]]:
    """The orbit centre's height [m] and the camera position that frame every point (n x 3, base frame [m]).

    The centre is at 0.6 times the platform reference point's height (``reference_height``);
    the camera keeps its direction and moves out by the points' largest distance from the
    centre over :data:`FRAMED_RADIUS` (never in: small mechanisms keep the default view).
    """
    centre_height = 0.6 * reference_height
    centred = np.asarray(points, dtype=float) - np.array([0.0, 0.0, centre_height])
    radius = float(np.sqrt((centred * centred).sum(axis=1)).max()) if len(centred) else 0.0
    scale = max(1.0, radius / FRAMED_RADIUS)
    return centre_height, (position[0] * scale, position[1] * scale, position[2] * scale)


BACKGROUND = ((1.0, 1.0, 1.0), (0.82, 0.83, 0.86))
"""Top and bottom colours of the page's background gradient (light, so that no model colour is confused with it)."""

DRAWN_KINDS = ("cylinder", "cone", "box", "sphere", "mesh")
"""The :class:`~parastiff.viewer.visuals.Shape` kinds Meshcat is given geometry for."""
MESH_LOADERS = {".stl": "StlMeshGeometry", ".obj": "ObjMeshGeometry", ".dae": "DaeMeshGeometry"}
"""Mesh file suffix -> the ``meshcat.geometry`` class that reads it."""

JS_TYPES = {"position": "vector3", "quaternion": "quaternion", "scale": "vector3", "material.color": "color"}
"""The three.js type of every animated property of :func:`~parastiff.viewer.animation.animation_tracks`."""
ANIMATION_NODE = f"{ROOT}/animation"
"""Where the server keeps the animation: a node created after every object of the scene."""

_P = ParamSpec("_P")
_T = TypeVar("_T")


def _answered(action: Callable[_P, _T]) -> Callable[_P, _T]:
    """Turn the ZeroMQ error of a server that stopped answering into :class:`ViewerServerError`."""

    @functools.wraps(action)
    def guarded(*args: _P.args, **kwargs: _P.kwargs) -> _T:
        import zmq

        try:
            return action(*args, **kwargs)
        except zmq.error.ZMQError as exc:
            raise ViewerServerError(f"the Meshcat server did not answer ({exc}); is it still running?") from exc

    return guarded


def meshcat_geometry(shape: Shape) -> Any:
    """The Meshcat geometry of a :class:`Shape`.

    Raises:
        InvalidInputError: the shape is of no kind in :data:`DRAWN_KINDS` (or a mesh
            without a file of a suffix in :data:`MESH_LOADERS`).

    """
    g = import_meshcat().geometry
    if shape.kind in ("cylinder", "cone"):
        height, bottom, top = shape.size
        return g.Cylinder(height, radiusTop=top, radiusBottom=bottom)
    if shape.kind == "box":
        return g.Box(list(shape.size))
    if shape.kind == "sphere":
        return g.Sphere(shape.size[0])
    if shape.kind == "mesh" and shape.mesh_path is not None and Path(shape.mesh_path).suffix.lower() in MESH_LOADERS:
        return getattr(g, MESH_LOADERS[Path(shape.mesh_path).suffix.lower()]).from_file(shape.mesh_path)
    raise InvalidInputError(
        f"cannot draw a shape of kind {shape.kind!r}{f' from {shape.mesh_path[:80]!r}' if shape.mesh_path else ''}; "
        f"the kinds drawn are {', '.join(DRAWN_KINDS)} (a mesh from a {'/'.join(MESH_LOADERS)} file)"
    )


def meshcat_material(obj: SceneObject) -> Any:
    """A Phong material of the object's colour and opacity."""
    g = import_meshcat().geometry
    return g.MeshPhongMaterial(color=to_hex(obj.color), opacity=obj.opacity, transparent=obj.opacity < 1.0)


@_answered
def send_scene(vis: Any, scene: Scene, clear: bool = True) -> None:
    """Draw ``scene`` in the Meshcat visualizer ``vis`` (replacing an earlier parastiff scene when ``clear``)."""
    if clear:
        vis[ROOT].delete()
    for obj in scene.objects:
        node = vis[obj.path]
        node.set_object(meshcat_geometry(obj.shape), meshcat_material(obj))
        node.set_transform(placement(obj))


@_answered
def update_scene(vis: Any, scene: Scene) -> None:
    """Move and recolour the objects of ``scene``, already drawn by :func:`send_scene` with the same paths and shapes.

    Only each object's transform and its colour and opacity are sent, not its
    geometry: what a live page needs when the pose or the load changes.
    """
    for obj in scene.objects:
        node = vis[obj.path]
        node.set_transform(placement(obj))
        node.set_property("color", [*obj.color, obj.opacity])


@_answered
def set_visible(vis: Any, path: str, visible: bool) -> None:
    """Show or hide the scene-tree node ``path`` and everything below it."""
    vis[path].set_property("visible", bool(visible))


@_answered
def send_sweep(vis: Any, sweep: Sweep, play: bool = True, repetitions: int = 1) -> None:
    """Draw frame 0 of ``sweep`` in ``vis`` and send the animation of every frame.

    One animation clip per object holds its position, quaternion, scale and
    material colour at every frame (:func:`~parastiff.viewer.animation.animation_tracks`),
    at ``sweep.fps`` frames per second.
    """
    meshcat = import_meshcat()
    send_scene(vis, sweep.scenes[0])
    animation = meshcat.animation.Animation(default_framerate=sweep.fps)
    for path, props in animation_tracks(sweep).items():
        for k in range(len(sweep.scenes)):
            frame = animation.at_frame(vis, k)
            for prop, values in props.items():
                # Meshcat keeps the mesh (and its material) in a child node "<object>" of the
                # path, whose own transform is the placement.
                target = f"{path}/<object>" if prop.startswith("material.") else path
                frame[target].set_property(prop, JS_TYPES[prop], values[k])
    command = meshcat.commands.SetAnimation(animation, play=play, repetitions=repetitions)
    vis.window.send(_StoredAfterObjects(command))


class _StoredAfterObjects:
    """A set_animation command kept by the server at :data:`ANIMATION_NODE` instead of the root.

    The server replays its scene tree depth first (to a browser that connects later,
    and into ``static_html()``); an animation kept at the root would come before the
    objects it animates, and the tracks on their materials would bind to nothing.
    """

    def __init__(self, command: Any) -> None:
        self.command = command

    def lower(self) -> dict[str, Any]:
        data: dict[str, Any] = self.command.lower()
        data["path"] = ANIMATION_NODE
        return data


@_answered
def set_camera(vis: Any, centre_height: float = 0.0, position: tuple[float, float, float] = CAMERA_POSITION) -> None:
    """Frame the mechanism: Meshcat's camera orbits the origin, so lower the scene by ``centre_height`` [m].

    The parastiff objects, the grid and the axes are shifted down by ``centre_height``
    together (their relative placement is unchanged); the camera sits at ``position``
    [m] of Meshcat's y-up camera frame (base-frame x, z, -y). The page background is
    made light so that no model colour is confused with it.
    """
    shift = np.eye(4)
    shift[2, 3] = -centre_height
    for node in (ROOT, "/Grid", "/Axes"):
        vis[node].set_transform(shift)
    vis["/Cameras/default/rotated/<object>"].set_property("position", list(position))
    vis["/Background"].set_property("top_color", list(BACKGROUND[0]))
    vis["/Background"].set_property("bottom_color", list(BACKGROUND[1]))


@_answered
def static_page(vis: Any) -> str:
    """The scene the server of ``vis`` holds, as one self-contained HTML page (Meshcat's ``static_html``)."""
    page: str = vis.static_html()
    return page
