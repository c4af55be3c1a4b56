"""Compliance ellipsoids as scene objects: a unit sphere stretched along the ellipsoid's axes.

The ellipsoid {C x : |x| = 1} of a 3 x 3 compliance block C (semi-axes the
eigenvalues of C along its eigenvectors, see :func:`parastiff.stiffness.indices.compliance_ellipsoids`)
is drawn at the platform reference point p with the 4x4 placement
T = [Q diag(factor * a), p; 0 1]: Q the axes as columns, a the semi-axes, so a drawn
semi-axis is ``factor`` times the compliance it stands for. The factor is a
length per unit of compliance ([m per m/N] for translation, [m per rad/(N m)] for
rotation); :func:`drawn_factor` picks one that draws the largest semi-axis of a
reference pose at a given length, and the page states it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .colors import RGB
from .scene import ROOT, SceneObject
from .visual_model import Shape

UNIT_SPHERE = Shape("sphere", (1.0,))
"""A sphere of radius 1 [m], scaled per axis by the placement."""
TRANSLATION_COLOR: RGB = (0.15, 0.70, 0.55)
"""The translational ellipsoid (teal: neither a tension nor a compression colour)."""
ROTATION_COLOR: RGB = (0.85, 0.55, 0.20)
"""The rotational ellipsoid (orange)."""
OPACITY = 0.3
"""Both ellipsoids are see-through, so the platform shows inside them."""
PATH = f"{ROOT}/ellipsoids"
"""Scene-tree folder of the ellipsoids."""
MIN_SEMI_AXIS = 1e-6
"""Smallest drawn semi-axis [m]: a flat ellipsoid stays a visible disc."""


def drawn_factor(semi_axes: ArrayLike, length: float) -> float:
    """The factor that draws the largest of ``semi_axes`` ``length`` [m] long (0 when every semi-axis is 0)."""
    largest = float(np.max(np.abs(np.asarray(semi_axes, dtype=float))))
    return length / largest if largest > 0 and np.isfinite(largest) else 0.0


def ellipsoid_placement(centre: ArrayLike, semi_axes: ArrayLike, axes: ArrayLike, factor: float) -> NDArray[np.float64]:
    """T = [Q diag(max(factor a, MIN_SEMI_AXIS)), p; 0 1] [m] (see the module docstring)."""
    out = np.eye(4)
    lengths = np.maximum(factor * np.abs(np.asarray(semi_axes, dtype=float)), MIN_SEMI_AXIS)
    out[:3, :3] = np.asarray(axes, dtype=float) * lengths[None, :]
    out[:3, 3] = np.asarray(centre, dtype=float)
    return out


def ellipsoid_objects(
    centre: ArrayLike,
    translation: tuple[ArrayLike, ArrayLike],
    rotation: tuple[ArrayLike, ArrayLike],
    factors: tuple[float, float],
) -> tuple[SceneObject, SceneObject]:
    """The translational and rotational ellipsoids at ``centre`` [m]; each of ``translation``/``rotation`` is (semi-axes, axes)."""
    return (
        SceneObject(
            f"{PATH}/translation",
            UNIT_SPHERE,
            TRANSLATION_COLOR,
            OPACITY,
            ellipsoid_placement(centre, *translation, factors[0]),
            "ellipsoid",
        ),
        SceneObject(
            f"{PATH}/rotation", UNIT_SPHERE, ROTATION_COLOR, OPACITY, ellipsoid_placement(centre, *rotation, factors[1]), "ellipsoid"
        ),
    )
