"""The one plain-array record of a mechanism, built here once and read by every fast path.

:class:`~parastiff.batch.BatchGeometry` holds what the batched paths need of a
mechanism (joint centres, the legs' elastic factors and flexure data, strokes, the
home pose, the mobility and the coordinates solved by default), as plain arrays that
pickle cheaply and need no Pinocchio. The kinematics builds it from a loaded
:class:`~.mechanism.Mechanism` (``Mechanism.batch_geometry``), from the same limb
columns (:func:`limb_columns`) that the single-pose path's two-force limbs and
closed form read, so each array is made once.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..batch.flexure import flexure_legs
from ..batch.geometry import BatchGeometry, best_conditioned_coordinates
from ..readonly import freeze, read_only
from ..stiffness.legs import stiffness_factors

if TYPE_CHECKING:
    from .limb import Limb
    from .mechanism import Mechanism

Array = NDArray[np.float64]


def limb_columns(limbs: tuple[Limb, ...]) -> tuple[Array, Array, Array]:
    """A_i (base frame) [m], b_i (platform frame) [m] and the factors (n_i, a_i, b_i) of k_i = n_i / (a_i + b_i L_i), n x 3 each, read-only."""
    n = len(limbs)
    return (
        read_only([limb.base_point for limb in limbs], (n, 3)),
        read_only([limb.platform_point_local for limb in limbs], (n, 3)),
        read_only([stiffness_factors(limb.leg) for limb in limbs], (n, 3)),
    )


def mechanism_record(mech: Mechanism) -> BatchGeometry:
    """The plain-array record of ``mech`` (SI).

    Raises:
        InvalidInputError: a limb with flexure joints that the batched path does not
            take (:mod:`parastiff.batch.flexure`: a U joint, a segment without I or J, a rigid screw).

    """
    n = len(mech.limbs)
    legs = tuple(limb.leg for limb in mech.limbs)
    flexure = flexure_legs(legs, [limb.type for limb in mech.limbs], [limb.home_length for limb in mech.limbs], mech.limb_names)
    lo, hi = np.empty(n), np.empty(n)
    fixed = np.zeros(n, dtype=bool)
    for i, limb in enumerate(mech.limbs):
        stroke = mech.stroke(limb.name)
        if stroke is None:
            lo[i] = hi[i] = limb.home_length
            fixed[i] = True
        else:
            lo[i], hi[i] = stroke
    base_points, platform_points, factors = mech.limb_columns
    geometry = BatchGeometry(
        name=mech.name,
        base_points=base_points,
        platform_points=platform_points,
        factors=factors,
        min_length=read_only(lo),
        max_length=read_only(hi),
        fixed_length=freeze(fixed),
        characteristic_length=float(mech.characteristic_length),
        home_pose=read_only(mech.home_pose.as_vector()),
        mobility=int(mech.mobility),
        segment_floor=read_only(mech.segment_floor),
        limb_names=mech.limb_names,
        flexure=flexure,
    )
    return replace(geometry, solved_by_default=best_conditioned_coordinates(geometry))
