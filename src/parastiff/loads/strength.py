"""Buckling and strength of a leg under its axial force: the Euler load, the yield force and a safety factor.

A leg of components (:mod:`..stiffness.legs`) in compression buckles at the critical load of
its column (:func:`.buckling.critical_load`): its segments in order, base end
first, each of bending stiffness E I, the base and platform joints' bending
stiffness as end springs (an ideal U or S joint: pinned, 0). A single uniform
segment between ideal joints gets Euler's closed form P_cr = pi^2 E I / L^2.
Where the leg's segments leave part of its length uncovered (a leg without a
variable segment), that part is taken as rigid in bending and placed where the
leg's first spring is (the actuator), else at the platform end. A leg with no
segment, or with a segment whose second moment is not given, has no known
buckling load (None): a leg given only by its axial stiffness.

Its strength: the axial force at which the first segment yields, F_y = min over
the segments of sigma_y A (those whose yield strength is given; None when none
is). The safety factor of a leg carrying t [N] (tension positive) is the smaller of

    n_b = P_cr / (-t)  (compression only)   and   n_y = F_y / |t|

over those known; ``math.inf`` for an unloaded leg, None when neither is known.
A leg with n < 1 is over its limit (buckled or yielded): reported as such.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..stiffness.legs import LegModel, Segment, Spring
from .buckling import critical_load, euler_load

if TYPE_CHECKING:
    from .buckling_curve import BucklingCurve

LIMITS = ("buckling", "yield")
"""Which limit governs a leg's safety factor."""


@dataclass(frozen=True)
class LegLimit:
    """One leg's margin under its axial force (SI).

    Attributes:
        force: the axial force t [N], tension positive.
        length: the leg length L [m] the buckling load is taken at.
        buckling_load: P_cr [N] of the leg's column, or None (unknown).
        yield_force: F_y [N], the axial force at which its weakest segment yields, or None.
        stress: the largest axial stress |t| / A over its segments [Pa], or None without segments.
        safety_factor: min(P_cr / -t (compression), F_y / |t|) over the known ones; inf
            when t = 0 or when only P_cr is known and the leg is in tension; None when nothing is known.
        governing: "buckling" or "yield" (the smaller), or None.

    """

    force: float
    length: float
    buckling_load: float | None
    yield_force: float | None
    stress: float | None
    safety_factor: float | None
    governing: str | None

    @property
    def over_limit(self) -> bool:
        """True when the leg carries more than it can (safety factor below 1)."""
        return self.safety_factor is not None and self.safety_factor < 1.0

    @property
    def state(self) -> str:
        """The leg's state: "ok", "buckled", "yielded" (over its limit) or "unknown" (no limit known)."""
        if self.safety_factor is None:
            return "unknown"
        if self.safety_factor < 1.0:
            return "buckled" if self.governing == "buckling" else "yielded"
        return "ok"

    def as_dict(self) -> dict[str, object]:
        """JSON-ready mapping (SI; None where unknown; an infinite safety factor as None with state ok)."""
        factor = self.safety_factor
        return {
            "force": self.force,
            "length": self.length,
            "buckling_load": self.buckling_load,
            "yield_force": self.yield_force,
            "stress": self.stress,
            "safety_factor": None if factor is None or math.isinf(factor) else factor,
            "governing": self.governing,
            "state": self.state,
        }


def column(leg: LegModel, length: float, name: str = "leg") -> list[tuple[float, float]] | None:
    """The leg's column at ``length`` [m]: (piece length [m], E I [N m^2]) base end first, or None (unknown bending).

    Rigid pieces carry E I = inf (see the module docstring for where the uncovered part goes).
    """
    segments = [c for c in leg.components if isinstance(c, Segment)]
    if not segments or any(s.second_moment is None for s in segments):
        return None
    lengths = iter(leg.segment_lengths(length, name))
    rest = length - leg.fixed_length if leg.variable_segment is None else 0.0
    pieces: list[tuple[float, float]] = []
    placed = rest <= 0.0
    for c in leg.components:
        if isinstance(c, Segment):
            assert c.second_moment is not None
            pieces.append((next(lengths), c.young * c.second_moment))
        elif isinstance(c, Spring) and not placed:
            pieces.append((rest, math.inf))
            placed = True
    if not placed:
        pieces.append((rest, math.inf))
    return pieces


def buckling_load(leg: LegModel, length: float, name: str = "leg") -> float | None:
    """P_cr [N] of ``leg`` at ``length`` [m] (module docstring), or None when its bending is unknown."""
    pieces = column(leg, length, name)
    if pieces is None:
        return None
    base, platform = leg.joint("base"), leg.joint("platform")
    k_base = 0.0 if base is None or base.bending is None else base.bending
    k_platform = 0.0 if platform is None or platform.bending is None else platform.bending
    finite = [p for p in pieces if p[0] > 0.0]
    if len(finite) == 1 and math.isfinite(finite[0][1]) and k_base == 0.0 and k_platform == 0.0:
        return euler_load(1.0, finite[0][1], length)
    return critical_load(pieces, k_base, k_platform)


def yield_force(leg: LegModel) -> float | None:
    """F_y = min sigma_y A [N] over the segments whose yield strength is given, or None."""
    forces = [c.yield_strength * c.area for c in leg.components if isinstance(c, Segment) and c.yield_strength is not None]
    return min(forces) if forces else None


def smallest_area(leg: LegModel) -> float | None:
    """The smallest section area [m^2] of the leg's segments, or None without segments."""
    areas = [c.area for c in leg.components if isinstance(c, Segment)]
    return min(areas) if areas else None


def safety_factor(force: float, buckling: float | None, strength: float | None) -> tuple[float | None, str | None]:
    """(n, governing limit) for an axial force ``force`` [N] (tension +), P_cr and F_y [N] (None: unknown)."""
    candidates: list[tuple[float, str]] = []
    if buckling is not None:
        candidates.append((buckling / -force if force < 0.0 else math.inf, "buckling"))
    if strength is not None:
        candidates.append((strength / abs(force) if force != 0.0 else math.inf, "yield"))
    if not candidates:
        return None, None
    value, limit = min(candidates, key=lambda c: c[0])
    return value, (limit if math.isfinite(value) else None)


CURVE_MARGIN = 1e-9
"""A length this far [m] outside a buckling curve's range is still read from it (rounding of the leg length)."""


def leg_limit(leg: LegModel, length: float, force: float, name: str = "leg", curve: BucklingCurve | None = None) -> LegLimit:
    """The margin of ``leg`` at ``length`` [m] carrying ``force`` [N] (tension positive).

    P_cr is read from ``curve`` (:mod:`.buckling_curve`, the leg's curve over its stroke) when the
    length is within its range, else computed (:func:`buckling_load`).
    """
    if curve is not None and curve.low - CURVE_MARGIN <= length <= curve.high + CURVE_MARGIN:
        buckling: float | None = curve(length)
    else:
        buckling = buckling_load(leg, length, name)
    strength = yield_force(leg)
    area = smallest_area(leg)
    factor, governing = safety_factor(force, buckling, strength)
    return LegLimit(
        force=float(force),
        length=float(length),
        buckling_load=buckling,
        yield_force=strength,
        stress=None if area is None else abs(force) / area,
        safety_factor=factor,
        governing=governing,
    )
