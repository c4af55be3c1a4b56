"""The thin layer that hands a :class:`~parastiff.viewer.scene.Scene` to Meshcat."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ._deps import import_meshcat
from .colors import to_hex
from .scene import ROOT, Scene, SceneObject
from .visuals import Shape

# Where Meshcat's default camera sits, in its y-up "rotated" frame [m] (base-frame
# x, z, -y): in front of and above the mechanism, looking at the origin.
CAMERA_POSITION = (0.6, 0.42, 0.6)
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


def set_camera(vis: Any, position: tuple[float, float, float] = CAMERA_POSITION, target_height: float = 0.0) -> None:
    """Place Meshcat's default camera at ``position`` [m] of its y-up frame, looking at the origin, and light the background."""
    vis["/Cameras/default/rotated/<object>"].set_property("position", list(position))
    vis["/Cameras/default"].set_transform(_translation(0.0, 0.0, target_height))
    vis["/Background"].set_property("top_color", list(BACKGROUND[0]))
    vis["/Background"].set_property("bottom_color", list(BACKGROUND[1]))


def _translation(x: float, y: float, z: float) -> Any:
    import numpy as np

    out = np.eye(4)
    out[:3, 3] = (x, y, z)
    return out
