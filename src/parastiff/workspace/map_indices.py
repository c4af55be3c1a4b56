"""The indices a workspace map can draw (``parastiff map --index NAME``): one registry, one place to add an index.

Each :class:`MapIndex` names its quantity, unit and colour-bar label, whether its best
pose is its largest or smallest value, and a function that evaluates it for N poses
through the batched path, returning (values, status). The registry :data:`MAP_INDICES`
is the one place where an index is added: write its function (N x 6 poses and the
:class:`MapLoad` in, N values and N status codes out) and add one entry; the CLI's
``--index`` choices, the plot's label and the files' column names follow from it.

- ``vwi``: 1 / (W^T K^-1 W) [1/J] (eq. 17), :func:`~parastiff.batch.analyze_many`; the default.
- ``safety_factor``: the smallest leg safety factor under gravity and W (buckling and
  yield, :mod:`parastiff.loads.strength`), :func:`~parastiff.loads.batch.analyze_many_loaded`;
  NaN where no leg's limit is known.
- ``stiffness_change``: lambda_min(S K_T,sym S) / lambda_min(S K_e S) - 1, the relative change
  from load of the smallest eigenvalue of the stiffness (S scales rotations by the
  characteristic length, as the condition number does): negative where the load softens
  the platform (compressed legs), of the order of the leg strain.
- ``f1``: the first natural frequency [Hz] of the platform on its legs, payload included
  (:meth:`~parastiff.Mechanism.frequencies_many`: the unloaded K and the closed-loop
  mass matrix); the wrench and gravity play no part.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism
    from ..payload import Payload

Array = NDArray[np.float64]


@dataclass(frozen=True)
class MapLoad:
    """What a loaded index is evaluated under: the wrench W [N, N m], gravity (None: none, True: 9.81 along -z, or a vector [m/s^2]) and a payload."""

    wrench: Array
    gravity: object = None
    payload: Payload | None = None


@dataclass(frozen=True)
class MapIndex:
    """One index a map can draw.

    Attributes:
        name: the ``--index`` value and the files' column name.
        label: the colour bar's label (with its unit).
        unit: its unit ("1" for a ratio).
        best: "max" or "min": which value the map's best pose has.
        evaluate: (mechanism, N x 6 poses, load) -> (N values, N status codes of :mod:`parastiff.batch.kernels.status`).

    """

    name: str
    label: str
    unit: str
    best: str
    evaluate: Callable[[Mechanism, Array, MapLoad], tuple[Array, NDArray[np.int8]]]


def _vwi(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    from ..batch import analyze_many

    res = analyze_many(mech, poses, load.wrench)
    return np.asarray(res.vwi), np.asarray(res.status)


def _loaded(mech: Mechanism, poses: Array, load: MapLoad, stiffness: bool = True):
    from ..loads.batch import analyze_many_loaded

    return analyze_many_loaded(mech, poses, load.wrench, gravity=load.gravity, payload=load.payload, stiffness=stiffness)  # type: ignore[arg-type]


def _safety_factor(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    res = _loaded(mech, poses, load, stiffness=False)
    return np.asarray(res.safety_factor), np.asarray(res.status)


def _stiffness_change(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    from ..batch import analyze_many

    loaded = _loaded(mech, poses, load)
    elastic = analyze_many(mech, np.asarray(loaded.poses), load.wrench, stiffness=True, solve=())
    scale = np.array([1.0, 1.0, 1.0, *([mech.characteristic_length] * 3)])
    ke_all = np.asarray(elastic.stiffness_matrix)
    ok = np.isfinite(loaded.tangent_stiffness).all(axis=(1, 2)) & np.isfinite(ke_all).all(axis=(1, 2))
    values = np.full(len(loaded), np.nan)
    kt = loaded.tangent_stiffness[ok]
    ke = ke_all[ok]
    symmetric = 0.5 * (kt + np.swapaxes(kt, 1, 2)) * scale[:, None] * scale[None, :]
    low_t = np.linalg.eigvalsh(symmetric)[:, 0]
    low_e = np.linalg.eigvalsh(ke * scale[:, None] * scale[None, :])[:, 0]
    values[ok] = low_t / low_e - 1.0
    return values, np.asarray(loaded.status)


def _first_frequency(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    res = mech.frequencies_many(poses, payload=load.payload)
    return np.asarray(res.frequencies[:, 0]), np.asarray(res.status)


MAP_INDICES: dict[str, MapIndex] = {
    index.name: index
    for index in (
        MapIndex("vwi", "VWI [1/J]", "1/J", "max", _vwi),
        MapIndex("safety_factor", "smallest leg safety factor (buckling, yield) [1]", "1", "max", _safety_factor),
        MapIndex("stiffness_change", "smallest stiffness eigenvalue, relative change under load [1]", "1", "max", _stiffness_change),
        MapIndex("f1", "first natural frequency [Hz]", "Hz", "max", _first_frequency),
    )
}
"""Every index a map can draw, by name: add an index here (module docstring)."""


def map_index(name: str) -> MapIndex:
    """The index called ``name``.

    Raises:
        InvalidInputError: no such index (the message lists them).

    """
    if name not in MAP_INDICES:
        raise InvalidInputError(f"--index {name[:80]!r} is not a map index; indices: {', '.join(MAP_INDICES)}")
    return MAP_INDICES[name]
