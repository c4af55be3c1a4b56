"""Primitives drawn in place of visual geometry that is missing (a mesh not found, no ``<visual>`` at all).

Each stand-in is built from the joint centres alone, so it needs nothing of the
URDF's visuals:

- a limb: a cylinder from its base joint centre A to its platform joint centre B
  (radius r = sqrt(A_rod / pi) from its rod's section, at most a tenth of its home
  length, 0.1 x the characteristic length when the section is unknown); an
  actuated limb as two cylinders instead, a tube of radius 1.3 r from A and a rod
  of radius r ending at B, each half its longest length l_max long (cut to the
  current length L, and the rod lengthened when L > l_max so that they always meet);
- the base: a disc through the A_i (centre their mean, radius 1.15 x the largest
  distance of an A_i to it, thickness 0.08 x radius), lying below their plane
  (away from the platform); its normal the least-spread direction of the A_i;
- the platform: the same disc through the B_i in the platform frame, above them.

Numpy only: placements are computed from the platform's 4x4 pose.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..spatial import rotation_between
from ..stiffness.legs import LegModel, Segment
from .visual_parts import STAND_IN, UNIT_CYLINDER, Shape, VisualPart

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism

Matrix = NDArray[np.float64]

BASE_COLOR = (0.25, 0.27, 0.30, 1.0)
PLATFORM_COLOR = (0.36, 0.52, 0.72, 1.0)
LIMB_COLOR = (0.62, 0.64, 0.68, 1.0)
DISC_MARGIN = 1.15
"""Disc radius / largest distance of a joint centre to the disc's centre."""
DISC_THICKNESS = 0.08
"""Disc thickness / disc radius."""
TUBE_TO_ROD = 1.3
"""Tube radius / rod radius of an actuated limb."""
_Y = np.array([0.0, 1.0, 0.0])


@dataclass(frozen=True)
class StandIn:
    """One primitive and the rule that places it.

    Attributes:
        part: what is drawn (its ``index`` is :data:`~.visual_parts.STAND_IN`).
        frame: "base" or "platform" (``local`` is its placement in that frame), or
            "limb" (placed along the limb's line A B at each configuration).
        local: 4x4 placement in the base or platform reference frame [m].
        limb: the limb's position in ``mechanism.limbs`` (frame "limb").
        end: "AB" (from A to B), "A" (a tube from A towards B) or "B" (a rod from B towards A).
        length: the most drawn length of a tube or rod [m].
        radius: the cylinder's radius [m].

    """

    part: VisualPart
    frame: str
    local: Matrix
    limb: int = -1
    end: str = "AB"
    length: float = 0.0
    radius: float = 0.0


def _part(name: str, owner: str, shape: Shape, color: tuple[float, float, float, float]) -> VisualPart:
    return VisualPart(name, "", owner, shape, np.eye(4), color, STAND_IN)


def _transform(rotation: Matrix, position: Matrix) -> Matrix:
    out = np.eye(4)
    out[:3, :3] = rotation
    out[:3, 3] = position
    return out


def disc(points: Matrix, away_from: Matrix, char_length: float) -> tuple[Shape, Matrix]:
    """A disc through ``points`` (n x 3) [m], on their side away from the point ``away_from``.

    Returns the cylinder (along +y) and its 4x4 placement in the points' frame.
    """
    centre = points.mean(axis=0)
    spread = float(np.linalg.norm(points - centre, axis=1).max())
    radius = max(DISC_MARGIN * spread, 0.3 * char_length)
    normal = np.array([0.0, 0.0, 1.0])
    if len(points) >= 3:
        _, sigma, vt = np.linalg.svd(points - centre)
        if sigma[1] > 1e-9 * max(sigma[0], 1e-300):  # the points span a plane: its normal
            normal = vt[2]
    side = float(normal @ (centre - away_from))
    if side < 0 or (side == 0 and normal[2] < 0):
        normal = -normal
    thickness = DISC_THICKNESS * radius
    placement = _transform(rotation_between(_Y, normal), centre + 0.5 * thickness * normal)
    return Shape("cylinder", (thickness, radius, radius)), placement


def rod_radius(area: float, home_length: float, char_length: float) -> float:
    """Radius [m] drawn for a limb whose rod section is ``area`` [m^2] (see the module docstring)."""
    if not (np.isfinite(area) and area > 0):
        return 0.1 * char_length
    return min(float(np.sqrt(area / np.pi)), 0.1 * home_length) if home_length > 0 else float(np.sqrt(area / np.pi))


def drawn_area(leg: LegModel) -> float:
    """The section area [m^2] a limb's rod is drawn with: its variable segment's, else its first segment's (NaN without one)."""
    segments = [c for c in leg.components if isinstance(c, Segment)]
    variable = leg.variable_segment
    return variable.area if variable is not None else (segments[0].area if segments else float("nan"))


def stand_ins(mechanism: Mechanism, owners: set[str]) -> tuple[StandIn, ...]:
    """The stand-in primitives of ``owners`` (limb names, "platform", "fixed" for the base)."""
    char = mechanism.characteristic_length
    home = _transform(mechanism.home_pose.rotation, mechanism.home_pose.translation)
    a = np.array([limb.base_point for limb in mechanism.limbs], dtype=float)
    b_local = np.array([limb.platform_point_local for limb in mechanism.limbs], dtype=float)
    b_home = b_local @ home[:3, :3].T + home[:3, 3]
    out: list[StandIn] = []
    if "fixed" in owners:
        shape, placement = disc(a, b_home.mean(axis=0), char)
        out.append(StandIn(_part("parastiff_base_disc", "fixed", shape, BASE_COLOR), "base", placement))
    if "platform" in owners:
        base_centre_local = np.linalg.solve(home, np.append(a.mean(axis=0), 1.0))[:3]
        shape, placement = disc(b_local, base_centre_local, char)
        out.append(StandIn(_part("parastiff_platform_disc", "platform", shape, PLATFORM_COLOR), "platform", placement))
    longest = mechanism.length_limits[1]
    for i, limb in enumerate(mechanism.limbs):
        if limb.name not in owners:
            continue
        r = rod_radius(drawn_area(limb.leg), limb.home_length, char)
        if not limb.actuated:
            out.append(
                StandIn(_part(f"parastiff_{limb.name}_strut", limb.name, UNIT_CYLINDER, LIMB_COLOR), "limb", np.eye(4), i, "AB", 0.0, r)
            )
            continue
        half = 0.5 * max(float(longest[i]), limb.home_length)
        out.append(
            StandIn(
                _part(f"parastiff_{limb.name}_tube", limb.name, UNIT_CYLINDER, LIMB_COLOR), "limb", np.eye(4), i, "A", half, TUBE_TO_ROD * r
            )
        )
        out.append(StandIn(_part(f"parastiff_{limb.name}_rod", limb.name, UNIT_CYLINDER, LIMB_COLOR), "limb", np.eye(4), i, "B", half, r))
    return tuple(out)


def stand_in_placements(mechanism: Mechanism, items: tuple[StandIn, ...], platform: Matrix) -> dict[str, Matrix]:
    """4x4 placement [m] in the base frame of every stand-in, the platform reference frame at ``platform`` (4x4).

    A limb cylinder is the unit cylinder scaled to (radius, length, radius) and
    turned from +y onto s = (B - A)/L, with B = platform . b_i; the tube spans
    A .. A + l_A s, the rod B - l_B s .. B, with l_A = min(l, L) and
    l_B = min(L, max(l, L - l_A)).
    """
    out: dict[str, Matrix] = {}
    for item in items:
        if item.frame == "base":
            out[item.part.name] = item.local.copy()
            continue
        if item.frame == "platform":
            out[item.part.name] = platform @ item.local
            continue
        limb = mechanism.limbs[item.limb]
        a = np.asarray(limb.base_point, dtype=float)
        b = platform[:3, :3] @ np.asarray(limb.platform_point_local, dtype=float) + platform[:3, 3]
        full = float(np.linalg.norm(b - a))
        s = (b - a) / full if full > 0 else np.array([0.0, 0.0, 1.0])
        if item.end == "AB":
            length, centre = full, 0.5 * (a + b)
        elif item.end == "A":
            length = min(item.length, full)
            centre = a + 0.5 * length * s
        else:
            length = min(full, max(item.length, full - min(item.length, full)))
            centre = b - 0.5 * length * s
        placement = _transform(rotation_between(_Y, s), centre)
        placement[:3, :3] = placement[:3, :3] @ np.diag([item.radius, max(length, 1e-9), item.radius])
        out[item.part.name] = placement
    return out
