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
  mass matrix; pose by pose for legs it does not take); the wrench and gravity play no part.
- from K of every pose (:func:`~parastiff.batch.analyze_many`, :mod:`parastiff.stiffness.indices`):
  ``min_translational_stiffness`` and ``min_rotational_stiffness`` (the smallest eigenvalue
  of K_tt [N/m], of K_rr [N m/rad]; all three are its columns, its worst column the index), ``translational_condition`` and ``rotational_condition``
  (largest over smallest eigenvalue of K_tt, of K_rr), ``condition`` (of S K S, S scaling
  rotations by the characteristic length), and the directional stiffness ``stiffness_x`` ...
  ``stiffness_rz`` (1 / C_jj: a force along x per metre along x, the rotation free [N/m];
  a moment about x per radian [N m/rad]).
- of the legs' lines at every pose (numpy): ``leg_length`` (|A_i B_i| of every leg [m], one
  column a leg), ``joint_angle`` (every base and platform joint's deflection from its
  neutral axis, the leg's direction at home in the frame of the body it sits on [deg], 2n
  columns) and ``leg_clearance`` (the smallest distance between two legs' lines A_i B_i [m];
  legs that share a joint are not compared).
- ``moving_mass``: the mass the legs carry and move [kg]: every body of the model but the
  base, and the payload (the same at every pose).

An index with several columns (``leg_length``, ``joint_angle``) is drawn by its worst column
at each pose; a design constraint's bounds bind every column (:mod:`parastiff.synthesis`).
``MapLoad.geometry`` evaluates the batched indices on another record than the mechanism's,
such as one whose strokes and joint ranges are lifted (a design's constraints then take
them smoothly).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError

if TYPE_CHECKING:
    from ..batch import BatchGeometry
    from ..kinematics.mechanism import Mechanism
    from ..payload import Payload

Array = NDArray[np.float64]


@dataclass(frozen=True)
class MapLoad:
    """What an index is evaluated under: the wrench W [N, N m], gravity (None: none, True: 9.81 along -z, or a vector [m/s^2]), a payload, and the record to analyse (None: the mechanism's)."""

    wrench: Array
    gravity: object = None
    payload: Payload | None = None
    geometry: BatchGeometry | None = None
    shared: dict[str, object] | None = None
    """Results several indices of one evaluation read (K of every pose, the legs' lines), kept
    here between them when given (a design evaluates a dozen indices on the same poses)."""


@dataclass(frozen=True)
class MapIndex:
    """One index a map can draw.

    Attributes:
        name: the ``--index`` value and the files' column name.
        label: the colour bar's label (with its unit).
        unit: its unit ("1" for a ratio).
        best: "max" or "min": which value the map's best pose has.
        evaluate: (mechanism, N x 6 poses, load) -> (N values, or N x m for one column a leg or a
            joint; N status codes of :mod:`parastiff.batch.kernels.status`).

    """

    name: str
    label: str
    unit: str
    best: str
    evaluate: Callable[[Mechanism, Array, MapLoad], tuple[Array, NDArray[np.int8]]]


def _record(mech: Mechanism, load: MapLoad) -> BatchGeometry:
    return mech.batch_geometry if load.geometry is None else load.geometry


def _vwi(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    from ..batch import analyze_many

    res = analyze_many(_record(mech, load), poses, load.wrench)
    return np.asarray(res.vwi), np.asarray(res.status)


def _stiffness_index(reduce: Callable[[Array, float], Array]) -> Callable[[Mechanism, Array, MapLoad], tuple[Array, NDArray[np.int8]]]:
    """An index of K per pose: ``reduce(K stack, characteristic length)`` over the poses whose K exists."""

    def evaluate(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
        record = _record(mech, load)
        k, status = stiffness_stack(record, poses, load)
        ok = np.isfinite(k).all(axis=(1, 2))
        if not ok.any():
            return np.full(k.shape[0], np.nan), status
        good = reduce(k[ok], record.characteristic_length)
        values = np.full((k.shape[0], *good.shape[1:]), np.nan)
        values[ok] = good
        return values, status

    return evaluate


def _eigenvalues(blocks: Array) -> Array:
    """The eigenvalues of every 3 x 3 block (N x 3, ascending); the index is the smallest (its worst column)."""
    return np.asarray(np.linalg.eigvalsh(blocks), dtype=np.float64)


def stiffness_stack(record: BatchGeometry, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    """K of every pose (N x 6 x 6 [SI], NaN where the batch gives none) and the statuses, once per ``load.shared``."""
    from ..batch import analyze_many

    key = "stiffness"
    if load.shared is not None and key in load.shared:
        return load.shared[key]  # type: ignore[return-value]
    res = analyze_many(record, poses, load.wrench, stiffness=True)
    out = (np.asarray(res.stiffness_matrix), np.asarray(res.status))
    if load.shared is not None:
        load.shared[key] = out
    return out


def _directional(j: int) -> Callable[[Array, float], Array]:
    return lambda k, _: 1.0 / np.linalg.inv(k)[:, j, j]


def _block_ratio(block: slice) -> Callable[[Array, float], Array]:
    def ratio(k: Array, _: float) -> Array:
        eig = np.linalg.eigvalsh(k[:, block, block])
        return eig[:, -1] / eig[:, 0]

    return ratio


def _scaled_condition(k: Array, length: float) -> Array:
    """The 2-norm condition number of S K S: for a symmetric positive definite K the ratio of its extreme eigenvalues."""
    s = np.array([1.0, 1.0, 1.0, *([1.0 / length] * 3)])
    eig = np.linalg.eigvalsh(k * np.outer(s, s))
    return np.asarray(np.abs(eig).max(axis=1) / np.abs(eig).min(axis=1), dtype=np.float64)


def leg_lines(record: BatchGeometry, poses: Array) -> tuple[Array, Array]:
    """A_i (N x n x 3) and B_i = p + R b_i (N x n x 3) [m] of every pose (URDF roll-pitch-yaw)."""
    from ..batch.kernels.rotations import rpy_matrices

    rotations = rpy_matrices(np.ascontiguousarray(poses[:, 3:]))
    tips = np.einsum("nij,kj->nki", rotations, record.platform_points) + poses[:, None, :3]
    return np.broadcast_to(record.base_points, tips.shape), tips


def _ok(poses: Array) -> NDArray[np.int8]:
    return np.zeros(poses.shape[0], dtype=np.int8)


def _leg_length(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    base, tips = leg_lines(_record(mech, load), poses)
    return np.linalg.norm(tips - base, axis=2), _ok(poses)


def _joint_angle(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    from ..batch.kernels.rotations import rpy_matrices

    record = _record(mech, load)
    base, tips = leg_lines(record, poses)
    home_base, home_tips = leg_lines(record, record.home_pose[None, :])
    d = (tips - base) / np.linalg.norm(tips - base, axis=2)[:, :, None]
    d0 = ((home_tips - home_base) / np.linalg.norm(home_tips - home_base, axis=2)[:, :, None])[0]
    rotations = rpy_matrices(np.ascontiguousarray(poses[:, 3:]))
    home_rotation = rpy_matrices(np.ascontiguousarray(record.home_pose[None, 3:]))[0]
    local = np.einsum("nji,nkj->nki", rotations, d)  # R^T d: the leg's direction in the platform frame
    local0 = d0 @ home_rotation
    base_angle = np.arccos(np.clip(np.einsum("nki,ki->nk", d, d0), -1.0, 1.0))
    platform_angle = np.arccos(np.clip(np.einsum("nki,ki->nk", local, local0), -1.0, 1.0))
    return np.degrees(np.hstack([base_angle, platform_angle])), _ok(poses)


def _leg_clearance(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    record = _record(mech, load)
    base, tips = leg_lines(record, poses)
    home_base, home_tips = leg_lines(record, record.home_pose[None, :])
    n = base.shape[1]
    size = record.characteristic_length
    pairs = []
    for i in range(n):
        for j in range(i + 1, n):
            ends = np.array([home_base[0, i], home_tips[0, i]])[:, None, :] - np.array([home_base[0, j], home_tips[0, j]])[None, :, :]
            if np.linalg.norm(ends, axis=2).min() > 1e-9 * size:  # legs that share a joint touch there by design
                pairs.append((i, j))
    if not pairs:
        return np.full(poses.shape[0], np.inf), _ok(poses)
    first, second = (np.array(side) for side in zip(*pairs, strict=True))
    distance = segment_distances(base[:, first], tips[:, first], base[:, second], tips[:, second])
    return distance.min(axis=1), _ok(poses)


def segment_distances(p0: Array, p1: Array, q0: Array, q1: Array) -> Array:
    """The distance [m] between segments p0 p1 and q0 q1 (... x 3 each; the closest points clamped to the segments)."""
    u, v, w = p1 - p0, q1 - q0, p0 - q0
    a, b, c = (u * u).sum(-1), (u * v).sum(-1), (v * v).sum(-1)
    d, e = (u * w).sum(-1), (v * w).sum(-1)
    denominator = a * c - b * b
    s = np.where(denominator > 1e-14 * a * c, (b * e - c * d) / np.where(denominator > 0, denominator, 1.0), 0.0)
    s = np.clip(s, 0.0, 1.0)
    t = np.clip((b * s + e) / c, 0.0, 1.0)
    s = np.clip((b * t - d) / a, 0.0, 1.0)
    gap = w + s[..., None] * u - t[..., None] * v
    return np.sqrt((gap * gap).sum(-1))


def _moving_mass(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    model = mech.model
    mass = sum(float(model.inertias[j].mass) for j in range(1, model.njoints))
    if load.payload is not None:
        mass += float(load.payload.mass)
    return np.full(poses.shape[0], mass), _ok(poses)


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
    """f1 of every pose [Hz] by :meth:`~parastiff.Mechanism.frequencies_many`.

    For legs it does not take (flexure joints, general legs) pose by pose with
    :meth:`~parastiff.Configuration.modes` (~20 ms a pose), NaN where a pose is refused.
    """
    from ..batch.kernels.status import UNREACHABLE
    from ..errors import ParastiffError

    try:
        res = mech.frequencies_many(poses, payload=load.payload)
    except InvalidInputError:
        values, status = np.full(poses.shape[0], np.nan), np.zeros(poses.shape[0], dtype=np.int8)
        for i, pose in enumerate(poses):
            try:
                values[i] = mech.at(pose).modes(payload=load.payload).frequencies[0]
            except ParastiffError:
                status[i] = UNREACHABLE
        return values, status
    return np.asarray(res.frequencies[:, 0]), np.asarray(res.status)


MAP_INDICES: dict[str, MapIndex] = {
    index.name: index
    for index in (
        MapIndex("vwi", "VWI [1/J]", "1/J", "max", _vwi),
        MapIndex("safety_factor", "smallest leg safety factor (buckling, yield) [1]", "1", "max", _safety_factor),
        MapIndex("stiffness_change", "smallest stiffness eigenvalue, relative change under load [1]", "1", "max", _stiffness_change),
        MapIndex("f1", "first natural frequency [Hz]", "Hz", "max", _first_frequency),
        MapIndex(
            "min_translational_stiffness",
            "smallest eigenvalue of K_tt [N/m]",
            "N/m",
            "max",
            _stiffness_index(lambda k, _: _eigenvalues(k[:, :3, :3])),
        ),
        MapIndex(
            "min_rotational_stiffness",
            "smallest eigenvalue of K_rr [N m/rad]",
            "N m/rad",
            "max",
            _stiffness_index(lambda k, _: _eigenvalues(k[:, 3:, 3:])),
        ),
        MapIndex("translational_condition", "condition of K_tt [1]", "1", "min", _stiffness_index(_block_ratio(slice(0, 3)))),
        MapIndex("rotational_condition", "condition of K_rr [1]", "1", "min", _stiffness_index(_block_ratio(slice(3, 6)))),
        MapIndex("condition", "condition number of the scaled K [1]", "1", "min", _stiffness_index(_scaled_condition)),
        *(
            MapIndex(f"stiffness_{axis}", f"stiffness along {axis} [{unit}]", unit, "max", _stiffness_index(_directional(j)))
            for j, (axis, unit) in enumerate(
                [("x", "N/m"), ("y", "N/m"), ("z", "N/m"), ("rx", "N m/rad"), ("ry", "N m/rad"), ("rz", "N m/rad")]
            )
        ),
        MapIndex("leg_length", "longest leg [m]", "m", "min", _leg_length),
        MapIndex("joint_angle", "largest joint deflection from its neutral axis [deg]", "deg", "min", _joint_angle),
        MapIndex("leg_clearance", "smallest distance between two legs [m]", "m", "max", _leg_clearance),
        MapIndex("moving_mass", "moving mass [kg]", "kg", "min", _moving_mass),
    )
}
"""Every index a map can draw, by name: add an index here (module docstring)."""


def worst_column(index: MapIndex, values: Array, status: NDArray[np.int8]) -> tuple[Array, NDArray[np.int8]]:
    """One value a pose: an index of several columns (legs, joints) reduced to its worst (the smallest of a maximised one)."""
    if values.ndim == 2:
        values = values.min(axis=1) if index.best == "max" else values.max(axis=1)
    return values, status


def map_index(name: str) -> MapIndex:
    """The index called ``name``.

    Raises:
        InvalidInputError: no such index (the message lists them).

    """
    if name not in MAP_INDICES:
        raise InvalidInputError(f"--index {name[:80]!r} is not a map index; indices: {', '.join(MAP_INDICES)}")
    return MAP_INDICES[name]
