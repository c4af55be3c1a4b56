"""The thin layer that hands a :class:`~parastiff.viewer.scene.Scene` to Meshcat."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ._deps import import_meshcat
from .colors import to_hex
from .scene import ROOT, Scene, SceneObject
from .visuals import Shape

# Where Meshcat's default camera sits, in its y-up "rotated" frame [m] (base-frame
# x, z, -y): in front of and above the mechanism, looking at the origin (which
# set_camera moves to mid-height of the mechanism).
CAMERA_POSITION = (0.55, 0.33, 0.55)
BACKGROUND = ((1.0, 1.0, 1.0), (0.82, 0.83, 0.86))
"""Top and bottom colours of the page's background gradient (light, so that no model colour is confused with it)."""


def meshcat_geometry(shape: Shape) -> Any:
    """The Meshcat geometry of a :class:`Shape`."""
    g = import_meshcat().geometry
    if shape.kind in ("cylinder", "cone"):
        height, bottom, top = shape.size
        return g.Cylinder(height, radiusTop=top, radiusBottom=bottom)
    if shape.kind == "box":
        return g.Box(list(shape.size))
    if shape.kind == "sphere":
        return g.Sphere(shape.size[0])
    if shape.kind == "mesh" and shape.mesh_path is not None:
        loaders = {".stl": g.StlMeshGeometry, ".obj": g.ObjMeshGeometry, ".dae": g.DaeMeshGeometry}
        return loaders[Path(shape.mesh_path).suffix.lower()].from_file(shape.mesh_path)
    raise ValueError(f"cannot draw a shape of kind {shape.kind!r}")


def meshcat_material(obj: SceneObject) -> Any:
    """A Phong material of the object's colour and opacity."""
    g = import_meshcat().geometry
    return g.MeshPhongMaterial(color=to_hex(obj.color), opacity=obj.opacity, transparent=obj.opacity < 1.0)


def send_scene(vis: Any, scene: Scene, clear: bool = True) -> None:
    """Draw ``scene`` in the Meshcat visualizer ``vis`` (replacing an earlier parastiff scene when ``clear``)."""
    if clear:
        vis[ROOT].delete()
    for obj in scene.objects:
        node = vis[obj.path]
        node.set_object(meshcat_geometry(obj.shape), meshcat_material(obj))
        if obj.shape.kind == "mesh":
            transform = obj.transform.copy()
            transform[:3, :3] = transform[:3, :3] * [obj.shape.size]  # the mesh scale, per axis of the mesh frame
        else:
            transform = obj.transform
        node.set_transform(transform)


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
