"""``analyze_many``: the stiffness of N platform poses in one call, without a Python loop per pose."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError, OptionalDependencyError
from ..readonly import read_only_view
from .closure import solve_free_coordinates
from .geometry import BatchGeometry
from .inputs import callback, coordinate_names, flag, positive_int, positive_real, real_array, real_vector
from .inputs import name as choose
from .joint_ranges import outside
from .kernels import numba_backend
from .kernels.numpy_reference import evaluate_numpy
from .kernels.rotations import rpy_matrices
from .kernels.status import NONFINITE, OK, UNDECIDED, UNREACHABLE
from .memory import require_memory, required_bytes
from .results import StiffnessBatchResult, empty_outputs

Array = NDArray[np.float64]


class HoldsRecord(Protocol):
    """Anything that hands over its plain-array record: a loaded ``Mechanism``."""

    @property
    def batch_geometry(self) -> BatchGeometry: ...


BACKENDS = ("auto", "numba", "numpy")
NUMPY_CHUNK = 32768
"""Poses per chunk of the numpy backend (bounds its temporaries to ~100 MB)."""


def as_poses(poses: ArrayLike, *, check_finite: bool = True) -> Array:
    """N x 6 C-contiguous float64 array of poses [m, rad], or :class:`InvalidInputError`.

    ``poses`` itself, not a copy, when it already is such an array (it is never
    written to). ``check_finite=False`` leaves the NaN/infinity check to the
    caller (:func:`evaluate` makes it). Integer and float arrays are accepted;
    bool, complex, object and masked arrays are refused (see :mod:`.inputs`).
    """
    array = np.ascontiguousarray(pose_array(poses), dtype=np.float64)
    if check_finite:
        require_finite(array)
    return array


def pose_array(poses: ArrayLike) -> NDArray[Any]:
    """``poses`` as an N x 6 array of real numbers, not yet converted (a 6-vector becomes 1 x 6), or :class:`InvalidInputError`."""
    array = real_array(poses, "poses", "an N x 6 array of real numbers")
    if array.ndim == 1 and array.size == 6:
        array = array[None, :]
    if array.ndim != 2 or array.shape[1] != 6:
        raise InvalidInputError(f"poses must be an N x 6 array (x, y, z, roll, pitch, yaw), got shape {array.shape}")
    return array


def require_finite(poses: Array, first_row: int = 0) -> None:
    """:class:`InvalidInputError` naming the first row of ``poses`` with NaN or infinity (numbered from ``first_row``)."""
    finite = np.isfinite(poses).all(axis=1)
    if not finite.all():
        bad = int(np.flatnonzero(~finite)[0])
        raise InvalidInputError(f"poses must be finite; row {first_row + bad} is {poses[bad].tolist()}")


def coordinates_to_solve(geometry: BatchGeometry, solve: Sequence[str] | None) -> tuple[str, ...]:
    """The pose coordinates a batched call solves: ``solve`` checked, or the record's default ones.

    Raises:
        InvalidInputError: an unknown coordinate, or more of them than fixed-length limbs.

    """
    if solve is None:
        return geometry.default_solved
    names = coordinate_names(solve, "solve")
    if len(names) > int(geometry.fixed_length.sum()):
        n_fixed = int(geometry.fixed_length.sum())
        raise InvalidInputError(f"solve: {len(names)} coordinates but only {n_fixed} fixed-length limbs to solve them from")
    return names


def _backend(name: str) -> str:
    choose(name, "backend", BACKENDS)
    if name == "auto":
        return "numba" if numba_backend.available() else "numpy"
    if name == "numba" and not numba_backend.available():
        raise OptionalDependencyError("the numba backend needs numba: pip install parastiff[fast]")
    return name


def evaluate(
    geometry: BatchGeometry,
    poses: Array,
    wrench: Array,
    *,
    backend: str = "auto",
    want_stiffness: bool = False,
    want_forces: bool = False,
    parallel: bool = True,
    out: dict[str, NDArray[Any]] | None = None,
    first_row: int = 0,
) -> dict[str, NDArray[Any]]:
    """Evaluate completed N x 6 poses with a backend; exact singularity decisions.

    The numba kernel's undecided poses (condition bound within a factor 36 of
    the limit) are re-evaluated by the numpy kernel, which decides from eigenvalues.
    ``out`` (arrays as :func:`~parastiff.batch.results.empty_outputs` makes them for
    these poses) is filled in place and returned; allocated when None.

    Raises:
        InvalidInputError: a pose with a NaN or infinite coordinate (its row
            numbered from ``first_row``); the numba kernel finds them as it reads
            the poses, the numpy backend checks first.

    """
    chosen = _backend(backend)
    if out is None:
        out = empty_outputs(len(poses), geometry.n_limbs, want_stiffness, want_forces)
    if chosen == "numpy":
        require_finite(poses, first_row)
        for i in range(0, len(poses), NUMPY_CHUNK):
            part = evaluate_numpy(geometry, poses[i : i + NUMPY_CHUNK], wrench, want_stiffness, want_forces)
            for key, values in part.items():
                out[key][i : i + NUMPY_CHUNK] = values
    else:
        numba_backend.evaluate_numba(geometry, poses, wrench, want_stiffness, want_forces, parallel, out=out)
        if len(poses) and out["status"].max() >= UNDECIDED:  # the kernel's internal codes (a max is cheaper than a search)
            flagged = np.flatnonzero(out["status"] >= UNDECIDED)
            codes = out["status"][flagged]
            if (codes == NONFINITE).any():
                require_finite(poses, first_row)
            undecided = flagged[codes == UNDECIDED]
            exact = evaluate_numpy(geometry, poses[undecided], wrench, want_stiffness, want_forces)
            for key, values in exact.items():
                out[key][undecided] = values
    # The compiled kernels check the joint ranges themselves (a pose outside is unreachable there,
    # so none of the undecided poses numpy settled above is outside); numpy checks here.
    if geometry.joint_ranges is not None and not (chosen == "numba" and numba_backend.in_kernel_joint_ranges(geometry)):
        _mark_unsolved(out, outside_joint_ranges(geometry, poses))
    out["backend"] = chosen  # type: ignore[assignment]
    return out


def analyze_many(
    mech: HoldsRecord | BatchGeometry,
    poses: ArrayLike,
    wrench: ArrayLike,
    *,
    stiffness: bool = False,
    forces: bool = False,
    solve: Sequence[str] | None = None,
    max_condition: float | None = None,
    backend: str = "auto",
    parallel: bool = True,
    chunk_size: int = 1 << 22,
    progress: Callable[[int, int], Any] | None = None,
) -> StiffnessBatchResult:
    """Stiffness, deflection and VWI of N platform poses under one wrench.

    The batched path closes every loop in closed form (B_i = p + R b_i) and
    assembles K = sum_i k_i $_i $_i^T, $_i = (s_i; b_i x s_i), k_i = 1 / (alpha_i + beta_i L_i) the leg components in series (eqs. 5,
    6, 11), then D = K^-1 W (12) and VWI = 1 / (W^T K^-1 W) (17). It agrees with
    ``mech.at(pose).analyze(wrench)`` (Pinocchio closure and numerical reciprocal
    screws) to rounding; U and S joints are taken as ideal, so gimbal lock of the
    revolute chains that model them in the URDF is not reported here.

    Args:
        mech: a :class:`~parastiff.Mechanism` (its record ``batch_geometry`` is read) or a :class:`BatchGeometry`.
        poses: N x 6 ``[x, y, z, roll, pitch, yaw]`` [m, rad], URDF roll-pitch-yaw;
            read, never written, and not copied when already a C-contiguous float64
            array (the result's ``poses`` is then a read-only view of it).
        wrench: W = (F [N]; M [N m]) at the platform reference point, base-frame axes.
        stiffness: also return K for every pose (N x 6 x 6 floats: 288 bytes a pose).
        forces: also return the axial limb forces (N x n).
        solve: pose coordinates to solve from the fixed-length limbs (their values
            in ``poses`` are ignored, the iteration starts from the home pose);
            default none for 6 DOF and (x, y, z) for a 3-DOF spherical mechanism.
        max_condition: singularity limit of the scaled condition number (default:
            the single-pose path's ``MAX_CONDITION``).
        backend: "auto" (numba when installed), "numba" or "numpy".
        parallel: let the numba kernel use all cores (False inside threads that
            already run in parallel, e.g. Dask workers).
        chunk_size: poses per call of the kernel (progress is reported per chunk).
        progress: called as ``progress(done, total)`` after every chunk.

    Raises:
        InvalidInputError: poses not an N x 6 array of finite real numbers (bool,
            complex, object and masked arrays are refused), a bad wrench, or an
            option of the wrong type or value (flags must be bools, ``chunk_size`` a
            positive int, ``max_condition`` a positive finite number, ``solve`` a
            sequence of coordinate names, ``progress`` callable or None).
            Without coordinates to solve, NaN and infinity are found chunk by chunk
            as the kernel reads the poses (no pass of its own over them), so
            ``progress`` may have reported earlier chunks when this is raised.
        OptionalDependencyError: backend "numba" without numba installed.
        MemoryLimitError: the outputs (and the chunk's temporaries, see
            :mod:`.memory`) would not fit in the memory available; raised before
            anything of size N is allocated.

    """
    geometry = mech if isinstance(mech, BatchGeometry) else mech.batch_geometry
    stiffness, forces, parallel = flag(stiffness, "stiffness"), flag(forces, "forces"), flag(parallel, "parallel")
    chunk_size = positive_int(chunk_size, "chunk_size")
    progress = callback(progress, "progress")
    if max_condition is not None:
        from dataclasses import replace

        geometry = replace(geometry, max_condition=positive_real(max_condition, "max_condition"))
    w = real_vector(wrench, 6, "wrench")
    solved = coordinates_to_solve(geometry, solve)
    chosen = _backend(backend)
    raw = pose_array(poses)  # not converted yet: the memory check comes before any allocation of N poses
    n = raw.shape[0]
    copied = raw.dtype != np.float64 or not raw.flags.c_contiguous
    need = required_bytes(
        n,
        geometry.n_limbs,
        stiffness=stiffness,
        forces=forces,
        copied=copied,
        solved=bool(solved),
        chunk_size=chunk_size,
        numpy_chunk=NUMPY_CHUNK if chosen == "numpy" else None,
    )
    require_memory(need, f"analyze_many of {n} poses" + (" with stiffness" if stiffness else "") + (" with forces" if forces else ""))
    # Without coordinates to solve, evaluate finds NaN and infinity (the numba kernel
    # as it reads the poses); the Newton solve needs finite input first.
    array = as_poses(raw, check_finite=bool(solved))
    outputs = empty_outputs(n, geometry.n_limbs, stiffness, forces)  # chunks are written into their slices
    completed = np.empty((n, 6)) if solved else array
    for start in range(0, max(n, 1), chunk_size):
        stop = min(start + chunk_size, n)
        chunk = array[start:stop]
        if solved:
            chunk, converged = solve_free_coordinates(geometry, chunk, solved)
            completed[start:stop] = chunk
        views = {key: values[start:stop] for key, values in outputs.items()}
        evaluate(
            geometry, chunk, w, backend=chosen, want_stiffness=stiffness, want_forces=forces, parallel=parallel, out=views, first_row=start
        )
        if solved:
            _mark_unsolved(views, ~converged)
        if progress is not None:
            progress(stop, n)
    merged = {key: read_only_view(values) for key, values in outputs.items()}
    return StiffnessBatchResult(
        poses=read_only_view(completed),
        wrench=read_only_view(w),
        status=merged["status"],
        vwi=merged["vwi"],
        deflection=merged["deflection"],
        condition_number=merged["condition_number"],
        stiffness_matrix=merged.get("stiffness"),
        forces=merged.get("forces"),
        backend=chosen,
    )


JOINT_CHUNK = 65536
"""Poses per pass of the joint-range check (its temporaries are a few arrays of N x n x 3)."""


def outside_joint_ranges(geometry: BatchGeometry, poses: Array) -> NDArray[np.bool_]:
    """N booleans: True where a joint of the pose leaves its angular range (:mod:`.joint_ranges`, numpy; False without ranges).

    The compiled kernels do the same check themselves on the leg directions they hold.
    """
    out = np.zeros(len(poses), dtype=bool)
    ranges = geometry.joint_ranges
    if ranges is None:
        return out
    for start in range(0, len(poses), JOINT_CHUNK):
        part = poses[start : start + JOINT_CHUNK]
        with np.errstate(all="ignore"):  # a pose that is not finite or a leg of zero length: refused already
            rotations = rpy_matrices(part[:, 3:])
            legs = np.einsum("pij,nj->pni", rotations, geometry.platform_points) + part[:, None, :3] - geometry.base_points
            directions = legs / np.sqrt((legs * legs).sum(axis=2))[..., None]
            out[start : start + JOINT_CHUNK] = outside(ranges, rotations, directions)
    return out


def _mark_unsolved(out: dict[str, NDArray[Any]], unsolved: NDArray[np.bool_]) -> None:
    if not unsolved.any():
        return
    out["status"][unsolved] = UNREACHABLE
    for key in ("vwi", "deflection", "condition_number", "stiffness", "forces"):
        if key in out:
            out[key][unsolved] = np.nan


__all__ = ["BACKENDS", "OK", "analyze_many", "as_poses", "evaluate"]
