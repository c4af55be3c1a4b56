"""Offset Cardans and cranks in the FE model: stiff links, ideal releases, and the links' stiffness extrapolated to rigid.

A general leg's joints do not meet, so its links carry moments; the analytic model takes
them rigid and puts the leg's whole compliance on its actuator. OpenSees cannot chain
rigid constraints here (a ``rigidLink`` node may not be retained by another constraint
under the Transformation handler, and the Lagrange handler refuses ``rigidLink('beam')``),
so the links are elastic beams ``factor`` times stiffer than the actuator, and
:func:`extrapolate` takes three solves at factors s, 2s, 4s to the rigid limit (Richardson
in 1/s: a link's compliance enters the response as a power series in it).

- Offset Cardan (2R-P-S): the ground node at c1, the foot of the common normal on the first
  axis; two collinear stiff beams along the normal to c2 on the second axis, the first
  releasing the moment about the first axis at c1 (its local z, ``-releasez 1``), the second
  the moment about the second axis at c2 (``-releasez 2``): the two revolutes, exactly. A
  stiff beam from c2 to the foot r0 of c2 on the slide's line (when the slide misses the
  second axis), then the slide: a beam from r0 to the ball B whose axial stiffness is the
  slide's k and whose bending is stiff, both moments released at B (the ball). The ball's
  spin about the slide is a torsion spring :data:`SPIN_SOFTNESS` of k |AB|^2 (a free spin
  would leave the solve singular), whose share of the response is ~1e-14.
- Crank (R-S-S): the ground node on the crank axis at the foot of the crank's ball S, a
  ``zeroLength`` element there with the servo's k_theta about the axis and stiff springs in
  the five other directions, a stiff beam to S, and the rod a ``Truss`` from S to B (its two
  balls: an axial member, exactly). Stiff here is ``factor`` times the softer of the rod and
  the servo seen at the ball (k_theta / r^2, r the crank's radius): a soft servo behind a
  stiff rod would otherwise lose its digits to the stiff springs beside it.

The leg's force is the slide beam's or the rod truss's axial force (tension positive).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError
from .builder import DomainBuilder
from .geometry import CrankChain, LimbGeometry, OffsetCardanChain, perpendicular

Vector = NDArray[np.float64]

STIFFNESS_FACTORS = (100.0, 200.0, 400.0)
"""The links' stiffness over the actuator's in the three solves (s, 2s, 4s). Richardson's
error is O(1/s^3) and rounding grows as s eps times the conditioning: on the built-in
offset-Cardan hexapod s = 30, 100, 1000 give 4e-12, 1.8e-11, 1.3e-10 of the deflection."""

RICHARDSON_WEIGHTS = (1.0 / 3.0, -2.0, 8.0 / 3.0)
"""x(0) from x(h), x(h/2), x(h/4) with x(h) = x0 + a h + b h^2 (h = 1/s)."""

SPIN_SOFTNESS = 1e-14
"""The slide's torsional stiffness over k |A B|^2: the ball's free spin, held just enough for the solve."""


def extrapolate(values: list[Vector]) -> Vector:
    """The rigid-link limit of three results at :data:`STIFFNESS_FACTORS` (Richardson, :data:`RICHARDSON_WEIGHTS`)."""
    return sum((w * np.asarray(v) for w, v in zip(RICHARDSON_WEIGHTS, values, strict=True)), np.zeros_like(np.asarray(values[0])))


def build_general_leg(builder: DomainBuilder, limb: LimbGeometry, platform_node: int, factor: float) -> tuple[int, str]:
    """Add an offset Cardan or a crank from its base joint to ``platform_node`` with links ``factor`` times stiff.

    Returns:
        (tag, kind) of the element whose axial force is the leg's force.

    Raises:
        InvalidInputError: the limb is not a general leg, or its two revolute axes meet.

    """
    if isinstance(limb.chain, OffsetCardanChain):
        return _offset_cardan(builder, limb, limb.chain, platform_node, factor), "beam"
    if isinstance(limb.chain, CrankChain):
        return _crank(builder, limb, limb.chain, platform_node, factor), "truss"
    raise InvalidInputError(f"limb {limb.name}: not an offset Cardan or a crank")


def _stiff_beam(builder: DomainBuilder, i: int, j: int, length: float, axial: float, turn: float, vecxz: Vector, *releases: object) -> int:
    """An elastic beam (E = G = 1) of axial stiffness ``axial`` [N/m] and bending and torsion ``turn`` [N m/rad] over ``length``."""
    tag = builder.element_tag()
    inertia = turn * length
    builder.ops.element(
        "elasticBeamColumn", tag, i, j, axial * length, 1.0, 1.0, inertia, inertia, inertia, builder.linear_transform(vecxz), *releases
    )
    return tag


def _offset_cardan(builder: DomainBuilder, limb: LimbGeometry, chain: OffsetCardanChain, platform_node: int, factor: float) -> int:
    ops = builder.ops
    a1, a2, u = chain.first_axis, chain.second_axis, chain.slide
    c1, c2 = common_normal_feet(chain.first_point, a1, chain.second_point, a2)
    offset = float(np.linalg.norm(c2 - c1))
    size = limb.length
    if offset <= 1e-9 * size:
        raise InvalidInputError(f"limb {limb.name}: its two revolute axes meet; it is a U joint, not an offset Cardan")
    k = chain.stiffness
    stiff, turn = factor * k, factor * k * size**2
    ground = builder.node(c1)
    ops.fix(ground, 1, 1, 1, 1, 1, 1)
    middle, second = builder.node(0.5 * (c1 + c2)), builder.node(c2)
    _stiff_beam(builder, ground, middle, 0.5 * offset, stiff, turn, a1, "-releasez", 1)  # the first revolute
    _stiff_beam(builder, middle, second, 0.5 * offset, stiff, turn, a2, "-releasez", 2)  # the second revolute
    ball = limb.platform_point
    start = ball - float((ball - c2) @ u) * u  # the slide's line nearest c2
    miss = float(np.linalg.norm(start - c2))
    rod_start = second
    if miss > 1e-12 * size:
        rod_start = builder.node(start)
        _stiff_beam(builder, second, rod_start, miss, stiff, turn, perpendicular((start - c2) / miss))
    length = float(np.linalg.norm(ball - start))
    tag = builder.element_tag()
    ops.element(
        "elasticBeamColumn", tag, rod_start, platform_node,
        k * length, 1.0, 1.0, SPIN_SOFTNESS * k * size**2 * length, turn * length, turn * length,
        builder.linear_transform(perpendicular(u)), "-releasez", 2, "-releasey", 2,
    )  # fmt: skip
    return tag


def _crank(builder: DomainBuilder, limb: LimbGeometry, chain: CrankChain, platform_node: int, factor: float) -> int:
    ops = builder.ops
    a, s = chain.axis, chain.ball
    foot = chain.point + float((s - chain.point) @ a) * a
    arm = float(np.linalg.norm(s - foot))
    rod = float(np.linalg.norm(limb.platform_point - s))
    k = chain.rod_stiffness
    reference = min(k, chain.servo / arm**2)  # the softer of the rod and the servo seen at the crank's ball [N/m]
    stiff, turn = factor * reference, factor * reference * arm**2
    ground, crank = builder.node(foot), builder.node(foot)
    ops.fix(ground, 1, 1, 1, 1, 1, 1)
    springs = [builder.elastic_material(v) for v in (stiff, stiff, stiff, chain.servo, turn, turn)]
    y = perpendicular(a)
    ops.element(
        "zeroLength", builder.element_tag(), ground, crank, "-mat", *springs, "-dir", 1, 2, 3, 4, 5, 6,
        "-orient", *(float(v) for v in a), *(float(v) for v in y),
    )  # fmt: skip
    ball = builder.node(s)
    _stiff_beam(builder, crank, ball, arm, stiff, turn, a)
    tag = builder.element_tag()
    ops.element("Truss", tag, ball, platform_node, k * rod, builder.elastic_material(1.0))
    return tag


def common_normal_feet(p1: Vector, a1: Vector, p2: Vector, a2: Vector) -> tuple[Vector, Vector]:
    """The feet on two skew lines (points p, unit directions a) of their common normal [m]."""
    cos = float(a1 @ a2)
    w = p1 - p2
    d1, d2 = float(a1 @ w), float(a2 @ w)
    denominator = 1.0 - cos * cos
    if denominator < 1e-12:
        raise InvalidInputError("the two revolute axes of an offset Cardan are parallel: they have no common normal")
    t1 = (cos * d2 - d1) / denominator
    t2 = (d2 - cos * d1) / denominator
    return p1 + t1 * a1, p2 + t2 * a2
