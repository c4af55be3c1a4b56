"""The records of the visual geometry: what to draw (:class:`Shape`) and what it belongs to (:class:`VisualPart`).

Plain data, no Pinocchio type, so that the viewer can build and inspect a scene
without Pinocchio or Meshcat.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Matrix = NDArray[np.float64]

# Meshcat (three.js) cylinders run along +y; URDF / coal cylinders along +z.
Z_TO_Y = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])

STAND_IN = -1
"""The :attr:`VisualPart.index` of a primitive drawn in place of missing visuals (it is in no geometry model)."""


@dataclass(frozen=True)
class Shape:
    """A primitive or a mesh file, in its own frame [m].

    Attributes:
        kind: "cylinder" (along +y, as Meshcat draws it), "cone" (a cylinder with
            radius_top 0), "box", "sphere" or "mesh".
        size: cylinder/cone (height, radius_bottom, radius_top); box (x, y, z)
            edge lengths; sphere (radius,); mesh the scale (sx, sy, sz).
        mesh_path: the mesh file (kind "mesh" only).

    """

    kind: str
    size: tuple[float, ...]
    mesh_path: str | None = None


UNIT_CYLINDER = Shape("cylinder", (1.0, 1.0, 1.0))
UNIT_CONE = Shape("cone", (1.0, 1.0, 0.0))


@dataclass(frozen=True)
class VisualPart:
    """One drawn part: a ``<visual>`` of the model, or a primitive standing in for missing ones.

    Attributes:
        name: Pinocchio's geometry name (``<link>_<k>``), or ``parastiff_<...>`` for a
            stand-in primitive.
        link: the URDF link it belongs to ("" for a stand-in).
        owner: the limb name, ``"platform"`` or ``"fixed"``.
        shape: what to draw.
        offset: 4x4 transform from the geometry object's frame to the shape's frame
            (the +z to +y turn of cylinders, identity otherwise; identity for a stand-in).
        color: the URDF material colour (r, g, b, a).
        index: position in Pinocchio's geometry model, or :data:`STAND_IN`.

    """

    name: str
    link: str
    owner: str
    shape: Shape
    offset: Matrix
    color: tuple[float, float, float, float]
    index: int

    @property
    def stand_in(self) -> bool:
        """Whether the part is a primitive drawn in place of missing visuals."""
        return self.index == STAND_IN
