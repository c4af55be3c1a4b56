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
  (:func:`~parastiff.modes.batch.first_frequencies_of_batch`, the batched frequencies with
  the smallest alone: the unloaded K and the closed-loop mass matrix; pose by pose for legs
  it does not take); the wrench and gravity play no part.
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
- ``frf_peak``: the dynamic compliance's worst translational peak over a band [m/N]: the
  largest singular value of G_tt(w) = ((K - w^2 M + j w C)^-1)_tt over the band's logarithmic
  grid and the natural frequencies inside it (:mod:`parastiff.modes.frf_batch`), the legs'
  damping the model's or ``MapLoad.damping``; at one frequency when the band has one.
- ``moving_mass``: the mass the legs carry and move [kg]: every body of the model but the
  base, and the payload (the same at every pose).

An index with several columns (``leg_length``, ``joint_angle``) is drawn by its worst column
at each pose; a design constraint's bounds bind every column (:mod:`parastiff.synthesis`).
``MapLoad.geometry`` evaluates the batched indices on another record than the mechanism's,
such as one whose strokes and joint ranges are lifted (a design's constraints then take
them smoothly).
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..batch.analyze import analyze_many
from ..batch.kernels import numba_backend
from ..batch.kernels.rotations import rpy_matrices
from ..batch.kernels.status import UNREACHABLE
from ..errors import InvalidInputError, ParastiffError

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
    here between them when given (a design evaluates a dozen indices on the same poses);
    under ``"batch"`` a caller may leave :func:`~parastiff.batch.analyze_many` of the
    mechanism's own record at these poses with K, which ``f1`` then reads instead of
    analysing them again."""
    band: tuple[float, float, int] = (1.0, 1000.0, 100)
    """``frf_peak``'s band: from F0 to F1 [Hz], N frequencies (logarithmic); N = 1 at F0 alone."""
    damping: float | None = None
    """``frf_peak``'s leg damping [N s/m] for every leg (None: the model's)."""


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
    res = analyze_many(_record(mech, load), poses, load.wrench)
    return np.asarray(res.vwi), np.asarray(res.status)


def _stiffness_index(columns: slice | int) -> Callable[[Mechanism, Array, MapLoad], tuple[Array, NDArray[np.int8]]]:
    """An index of K per pose: ``columns`` of :func:`stiffness_table` (NaN where K does not exist)."""

    def evaluate(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
        table, status = stiffness_table(_record(mech, load), poses, load)
        return np.array(table[:, columns]), status

    return evaluate


def stiffness_stack(record: BatchGeometry, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    """K of every pose (N x 6 x 6 [SI], NaN where the batch gives none) and the statuses, once per ``load.shared``."""
    key = "stiffness"
    if load.shared is not None and key in load.shared:
        return load.shared[key]  # type: ignore[return-value]
    res = analyze_many(record, poses, load.wrench, stiffness=True)
    out = (np.asarray(res.stiffness_matrix), np.asarray(res.status))
    if load.shared is not None:
        load.shared[key] = out
    return out


STIFFNESS_TABLE: dict[str, slice | int] = {
    "eigenvalues_tt": slice(0, 3),
    "eigenvalues_rr": slice(3, 6),
    "condition_tt": 6,
    "condition_rr": 7,
    "condition": 8,
    "directional": slice(9, 15),
}
"""The columns of :func:`stiffness_table`."""


def stiffness_table(record: BatchGeometry, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    """Every index of K at every pose (N x 15, :data:`STIFFNESS_TABLE`) and the statuses, once per ``load.shared``.

    Compiled (:func:`parastiff.batch.kernels.compiled_indices.stiffness_table`) when numba
    is installed, else :func:`stiffness_table_numpy`; the two agree to rounding (tests).
    """
    key = "stiffness_table"
    if load.shared is not None and key in load.shared:
        return load.shared[key]  # type: ignore[return-value]
    k, status = stiffness_stack(record, poses, load)
    if numba_backend.available():
        from ..batch.kernels.compiled_indices import stiffness_table as compiled

        table = compiled(np.ascontiguousarray(k), float(record.characteristic_length))
    else:
        table = stiffness_table_numpy(k, record.characteristic_length)
    out = (np.asarray(table, dtype=np.float64), status)
    if load.shared is not None:
        load.shared[key] = out
    return out


def stiffness_table_numpy(k: Array, length: float) -> Array:
    """:func:`stiffness_table`'s columns in numpy (the reference): eigvalsh of the blocks, of S K S, and inv(K)."""
    table = np.full((k.shape[0], 15), np.nan)
    ok = np.isfinite(k).all(axis=(1, 2))
    if not ok.any():
        return table
    good = k[ok]
    eig_t, eig_r = np.linalg.eigvalsh(good[:, :3, :3]), np.linalg.eigvalsh(good[:, 3:, 3:])
    s = np.array([1.0, 1.0, 1.0, *([1.0 / length] * 3)])
    eig = np.abs(np.linalg.eigvalsh(good * np.outer(s, s)))
    rows = np.full((good.shape[0], 15), np.nan)
    rows[:, 0:3], rows[:, 3:6] = eig_t, eig_r
    rows[:, 6], rows[:, 7] = eig_t[:, -1] / eig_t[:, 0], eig_r[:, -1] / eig_r[:, 0]
    rows[:, 8] = eig.max(axis=1) / eig.min(axis=1)
    rows[:, 9:15] = 1.0 / np.diagonal(np.linalg.inv(good), axis1=1, axis2=2)
    table[ok] = rows
    return table


def leg_lines(record: BatchGeometry, poses: Array) -> tuple[Array, Array]:
    """A_i (N x n x 3) and B_i = p + R b_i (N x n x 3) [m] of every pose (URDF roll-pitch-yaw)."""
    rotations = rpy_matrices(np.ascontiguousarray(poses[:, 3:]))
    tips = np.einsum("nij,kj->nki", rotations, record.platform_points) + poses[:, None, :3]
    return np.broadcast_to(record.base_points, tips.shape), tips


def _ok(poses: Array) -> NDArray[np.int8]:
    return np.zeros(poses.shape[0], dtype=np.int8)


_PAIRS: weakref.WeakKeyDictionary[BatchGeometry, NDArray[np.intp]] = weakref.WeakKeyDictionary()


def clearance_pairs(record: BatchGeometry) -> NDArray[np.intp]:
    """The pairs of legs whose clearance counts (P x 2): those that share no joint at home (kept per record)."""
    if record in _PAIRS:
        return _PAIRS[record]
    pairs = _clearance_pairs(record)
    _PAIRS[record] = pairs
    return pairs


def _clearance_pairs(record: BatchGeometry) -> NDArray[np.intp]:
    home_base, home_tips = leg_lines(record, record.home_pose[None, :])
    n = home_base.shape[1]
    size = record.characteristic_length
    pairs = []
    for i in range(n):
        for j in range(i + 1, n):
            ends = np.array([home_base[0, i], home_tips[0, i]])[:, None, :] - np.array([home_base[0, j], home_tips[0, j]])[None, :, :]
            if np.linalg.norm(ends, axis=2).min() > 1e-9 * size:  # legs that share a joint touch there by design
                pairs.append((i, j))
    return np.array(pairs, dtype=np.intp).reshape(-1, 2)


def leg_table(record: BatchGeometry, poses: Array, load: MapLoad) -> tuple[Array, Array, Array]:
    """Every leg's length [m], every joint's deflection [deg] and the legs' clearance [m] at every pose, once per ``load.shared``.

    Compiled (:func:`parastiff.batch.kernels.compiled_indices.leg_table`) when numba is
    installed, else :func:`leg_table_numpy`; the two agree to rounding (tests).
    """
    key = "legs"
    if load.shared is not None and key in load.shared:
        return load.shared[key]  # type: ignore[return-value]
    pairs = clearance_pairs(record)
    if numba_backend.available():
        from ..batch.kernels.compiled_indices import leg_table as compiled

        lengths, radians, clearance = compiled(
            np.ascontiguousarray(record.base_points, dtype=np.float64),
            np.ascontiguousarray(record.platform_points, dtype=np.float64),
            np.ascontiguousarray(record.home_pose, dtype=np.float64),
            np.ascontiguousarray(poses, dtype=np.float64),
            pairs,
        )
        out = (lengths, np.degrees(radians, out=radians), clearance)  # the kernel's own array, in place
    else:
        out = leg_table_numpy(record, poses, pairs)
    if load.shared is not None:
        load.shared[key] = out
    return out


def leg_table_numpy(record: BatchGeometry, poses: Array, pairs: NDArray[np.intp]) -> tuple[Array, Array, Array]:
    """:func:`leg_table` in numpy (the reference)."""
    base, tips = leg_lines(record, poses)
    lengths = np.linalg.norm(tips - base, axis=2)
    home_base, home_tips = leg_lines(record, record.home_pose[None, :])
    d = (tips - base) / lengths[:, :, None]
    d0 = ((home_tips - home_base) / np.linalg.norm(home_tips - home_base, axis=2)[:, :, None])[0]
    rotations = rpy_matrices(np.ascontiguousarray(poses[:, 3:]))
    home_rotation = rpy_matrices(np.ascontiguousarray(record.home_pose[None, 3:]))[0]
    local = np.einsum("nji,nkj->nki", rotations, d)  # R^T d: the leg's direction in the platform frame
    local0 = d0 @ home_rotation
    base_angle = np.arccos(np.clip(np.einsum("nki,ki->nk", d, d0), -1.0, 1.0))
    platform_angle = np.arccos(np.clip(np.einsum("nki,ki->nk", local, local0), -1.0, 1.0))
    angles = np.degrees(np.hstack([base_angle, platform_angle]))
    if pairs.shape[0] == 0:
        return lengths, angles, np.full(poses.shape[0], np.inf)
    first, second = pairs[:, 0], pairs[:, 1]
    distance = segment_distances(base[:, first], tips[:, first], base[:, second], tips[:, second])
    return lengths, angles, distance.min(axis=1)


def _leg_length(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    return leg_table(_record(mech, load), poses, load)[0], _ok(poses)


def _joint_angle(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    return leg_table(_record(mech, load), poses, load)[1], _ok(poses)


def _leg_clearance(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    return leg_table(_record(mech, load), poses, load)[2], _ok(poses)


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
    """f1 of every pose [Hz] by the batched frequencies, f1 alone (:func:`~parastiff.modes.batch.first_frequencies_of_batch`).

    From the batch a caller left in ``load.shared`` (a design's), else its own. For legs it
    does not take (flexure joints, general legs) pose by pose with
    :meth:`~parastiff.Configuration.modes` (~20 ms a pose), NaN where a pose is refused.
    """
    from ..modes.batch import first_frequencies_of_batch

    batch = None if load.shared is None else load.shared.get("batch")
    try:
        if batch is None:
            _ = mech.batch_inertia  # legs the batch does not take are refused before any pose is analysed
            batch = analyze_many(mech, poses, np.zeros(6), stiffness=True)
        return first_frequencies_of_batch(mech, batch, payload=load.payload)  # type: ignore[arg-type]
    except InvalidInputError:
        values, status = np.full(poses.shape[0], np.nan), np.zeros(poses.shape[0], dtype=np.int8)
        for i, pose in enumerate(poses):
            try:
                values[i] = mech.at(pose).modes(payload=load.payload).frequencies[0]
            except ParastiffError:
                status[i] = UNREACHABLE
        return values, status


def _frf_peak(mech: Mechanism, poses: Array, load: MapLoad) -> tuple[Array, NDArray[np.int8]]:
    """The largest translational compliance over the band [m/N] (:func:`parastiff.modes.frf_batch.compliance_peaks`)."""
    from ..modes.frf_batch import compliance_peaks

    start, stop, count = load.band
    frequencies = np.array([start]) if count == 1 else np.geomspace(start, stop, count)
    return compliance_peaks(mech, poses, frequencies, load.damping, load.payload)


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
            _stiffness_index(STIFFNESS_TABLE["eigenvalues_tt"]),
        ),
        MapIndex(
            "min_rotational_stiffness",
            "smallest eigenvalue of K_rr [N m/rad]",
            "N m/rad",
            "max",
            _stiffness_index(STIFFNESS_TABLE["eigenvalues_rr"]),
        ),
        MapIndex("translational_condition", "condition of K_tt [1]", "1", "min", _stiffness_index(STIFFNESS_TABLE["condition_tt"])),
        MapIndex("rotational_condition", "condition of K_rr [1]", "1", "min", _stiffness_index(STIFFNESS_TABLE["condition_rr"])),
        MapIndex("condition", "condition number of the scaled K [1]", "1", "min", _stiffness_index(STIFFNESS_TABLE["condition"])),
        *(
            MapIndex(f"stiffness_{axis}", f"stiffness along {axis} [{unit}]", unit, "max", _stiffness_index(9 + j))
            for j, (axis, unit) in enumerate(
                [("x", "N/m"), ("y", "N/m"), ("z", "N/m"), ("rx", "N m/rad"), ("ry", "N m/rad"), ("rz", "N m/rad")]
            )
        ),
        MapIndex("leg_length", "longest leg [m]", "m", "min", _leg_length),
        MapIndex("joint_angle", "largest joint deflection from its neutral axis [deg]", "deg", "min", _joint_angle),
        MapIndex("leg_clearance", "smallest distance between two legs [m]", "m", "max", _leg_clearance),
        MapIndex("moving_mass", "moving mass [kg]", "kg", "min", _moving_mass),
        MapIndex("frf_peak", "largest translational compliance over the band [m/N]", "m/N", "min", _frf_peak),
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
