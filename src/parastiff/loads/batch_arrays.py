"""The loaded batch: the loaded tangent stiffness, leg forces and buckling margins of N poses in one call.

The batched twin of :func:`~parastiff.loads.pose.analyze_loaded`'s first-order
quantities, at the commanded poses (numba kernel, :mod:`..batch.kernels.compiled_loaded`):

- the static load in closed form for two-force legs with their links' masses: a leg
  whose links' centres of mass lie on its axis (the bodies below the actuator at fixed
  distances d_j from the base joint A, those above it at fixed distances e_j from the
  platform joint B) carries, by its moment balance about A, the share
  mu = sum_j m_j d_j(L) / L = (q + m L) / L [kg] (q = sum_below m_j d_j - sum_above m_j e_j,
  m = sum_above m_j) of its weight's component across the leg at B: the force
  mu (g - (g.s) s) on the platform there (tests/test_loads_statics.py by hand, generalised).
  The platform then balances its own weight (payload included) and those forces through
  the line wrenches: sum_i t_i $_i = W + W_g, solved as t_i = k_i $_i . K_e^-1 (W + W_g)
  (rigid statics for six legs, the elastic split for more);
- K_T = K_e + K_g(t) - G at the commanded pose (:mod:`..loads.tangent`): gravity's
  point loads fixed in direction at points fixed in the platform, as the single-pose path;
- each leg's safety factor from its buckling curve over the stroke
  (:mod:`..loads.buckling_curve`) and its yield force (:mod:`..loads.strength`).

It agrees with ``analyze_loaded(...)``'s ``forces_total``, ``tangent_stiffness_commanded``
and ``limits`` (tests/test_loads_batch.py).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..batch.analyze import as_poses, coordinates_to_solve, outside_joint_ranges, require_finite
from ..batch.closure import solve_free_coordinates
from ..batch.geometry import BatchGeometry
from ..batch.inputs import positive_int, real_vector
from ..batch.kernels import layout, numba_backend
from ..batch.kernels.layout import leg_table
from ..batch.kernels.status import OK, UNREACHABLE, UNSTABLE
from ..errors import OptionalDependencyError
from ..readonly import read_only_view

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class LoadedGeometry:
    """What the loaded batch needs beyond :class:`..batch.BatchGeometry` (SI, read-only).

    Attributes:
        geometry: the limbs' anchors, elastic factors and length limits.
        gravity: g [m/s^2], base axes.
        platform_mass: the platform body's and the payload's mass [kg].
        platform_centre: their centre of mass in the platform frame, about the reference point [m].
        leg_first_moment: q_i [kg m] and ``leg_mass``: m_i [kg] of the module docstring.
        buckling: n x (degree + 1) Chebyshev coefficients of L^2 P_cr(L) [N m^2] (NaN row: unknown).
        buckling_low, buckling_high: the lengths each curve covers [m].
        yield_forces: F_y [N] per leg (NaN: unknown).

    """

    geometry: BatchGeometry
    gravity: Array
    platform_mass: float
    platform_centre: Array
    leg_first_moment: Array
    leg_mass: Array
    buckling: Array
    buckling_low: Array
    buckling_high: Array
    yield_forces: Array


def _degrees(coefficients: Array) -> NDArray[np.int64]:
    """The degree of every leg's Chebyshev series (its last nonzero coefficient; 0 for a NaN row)."""
    out = np.zeros(coefficients.shape[0], dtype=np.int64)
    for i, row in enumerate(coefficients):
        nonzero = np.flatnonzero(np.nan_to_num(row))
        out[i] = int(nonzero[-1]) if nonzero.size else 0
    return out


def _leg_constants(loaded: LoadedGeometry) -> Array:
    """The loaded kernel's per-leg constants, n x ``N_LOADED_LEG`` (the columns of :mod:`~parastiff.batch.kernels.layout`)."""
    out = leg_table(loaded.geometry, layout.N_LOADED_LEG)
    low, high = loaded.buckling_low, loaded.buckling_high
    span = high - low
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(span > 0.0, 1.0 / np.where(span > 0.0, span, 1.0), 0.0)
    out[:, layout.C_Q] = loaded.leg_first_moment
    out[:, layout.C_M] = loaded.leg_mass
    out[:, layout.C_CHEB_SCALE] = scale
    out[:, layout.C_CHEB_SUM] = low + high
    out[:, layout.C_YIELD] = loaded.yield_forces
    out[:, layout.C_BUCKLING_KNOWN] = (~np.isnan(loaded.buckling[:, 0])).astype(np.float64)
    out[:, layout.C_DEGREE] = _degrees(loaded.buckling).astype(np.float64)
    return out


@dataclass(frozen=True, eq=False)
class LoadedBatchResult:
    """The loaded response of N poses (SI, base axes, about the reference point; read-only arrays).

    Attributes:
        poses: N x 6 poses [m, rad] (solved coordinates filled in).
        wrench: the external wrench W.
        status: N codes (0 ok, 1 unreachable, 2 singular K_e, 5 unstable: K_T's symmetric part
            not positive definite).
        tangent_stiffness: K_T, N x 6 x 6 (NaN where unreachable or singular); None when not asked for.
        forces: leg forces under gravity and W, N x n [N], tension positive.
        safety_factors: N x n (inf: unloaded; NaN: no limit known).
        deflection: K_e^-1 (W + W_g), N x 6 [m, rad].

    """

    poses: Array
    wrench: Array
    status: NDArray[np.int8]
    tangent_stiffness: Array | None
    forces: Array
    safety_factors: Array
    deflection: Array

    @property
    def safety_factor(self) -> Array:
        """The smallest leg safety factor per pose (NaN where no leg's limit is known)."""
        known = ~np.isnan(self.safety_factors)
        smallest = np.where(known, self.safety_factors, np.inf).min(axis=1)
        return np.where(known.any(axis=1), smallest, np.nan)

    @property
    def ok(self) -> NDArray[np.bool_]:
        """Mask of reachable, regular and stable poses (status 0), as :attr:`StiffnessBatchResult.ok`."""
        return self.status == OK

    @property
    def over_limit(self) -> NDArray[np.bool_]:
        """Poses where a leg is over its limit (safety factor below 1)."""
        return self.safety_factor < 1.0

    def __len__(self) -> int:
        """Number of poses."""
        return int(self.status.shape[0])


def evaluate_loaded(
    loaded: LoadedGeometry,
    poses: ArrayLike,
    wrench: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    *,
    stiffness: bool = False,
    solve: Sequence[str] | None = None,
    chunk_size: int = 1 << 20,
) -> LoadedBatchResult:
    """K_T, leg forces and safety factors of N poses under ``wrench`` and gravity (module docstring).

    ``loaded`` comes from :func:`~parastiff.loads.batch.loaded_geometry`;
    :func:`~parastiff.loads.batch.analyze_many_loaded` takes a mechanism.
    ``stiffness=False`` leaves K_T out of the result (``tangent_stiffness`` None; 288 bytes a
    pose less to write); the stability test runs either way.

    Raises:
        OptionalDependencyError: numba is not installed (this path has no numpy backend).
        InvalidInputError: bad poses (NaN or infinity named by row), wrench or options.

    """
    if not numba_backend.available():
        raise OptionalDependencyError("the loaded batch needs numba: pip install parastiff[fast]")
    geometry = loaded.geometry
    w = real_vector(wrench, 6, "wrench")
    chunk_size = positive_int(chunk_size, "chunk_size")
    solved = coordinates_to_solve(geometry, solve)
    array = as_poses(poses, check_finite=bool(solved))  # else the kernel finds NaN and infinity as it reads the poses
    n, n_limb = array.shape[0], geometry.n_limbs
    status = np.empty(n, dtype=np.int8)
    matrices = np.empty((n, 6, 6) if stiffness else (1, 6, 6))
    forces = np.empty((n, n_limb))
    factors = np.empty((n, n_limb))
    deflection = np.empty((n, 6))
    completed = np.empty((n, 6)) if solved else array
    from ..batch.kernels import compiled_loaded as kernel

    joints = numba_backend.kernel_joint_ranges(geometry)  # checked in the kernel, unless a limit is past 90 deg
    checked = numba_backend.in_kernel_joint_ranges(geometry)
    legs = _leg_constants(loaded)
    cheb = np.ascontiguousarray(np.nan_to_num(loaded.buckling))
    constants = (
        1.0 / geometry.characteristic_length,
        float(geometry.max_condition),
        w,
        np.array(loaded.gravity),
        float(loaded.platform_mass),
        np.array(loaded.platform_centre),
        bool(stiffness),
    )
    for start in range(0, max(n, 1), chunk_size):
        stop = min(start + chunk_size, n)
        chunk = array[start:stop]
        converged = None
        if solved:
            chunk, converged = solve_free_coordinates(geometry, chunk, solved)
            completed[start:stop] = chunk
        if not chunk.flags.writeable:
            chunk = chunk.copy()
        with numba_backend.launch_guard():  # a layer that is not thread-safe takes one parallel launch at a time
            kernel.evaluate(
                chunk,
                legs,
                cheb,
                *constants,
                matrices[start:stop] if stiffness else matrices,
                forces[start:stop],
                factors[start:stop],
                deflection[start:stop],
                status[start:stop],
                *joints,
            )
        if (status[start:stop] == kernel.NONFINITE).any():
            require_finite(chunk, start)
        unreachable = np.zeros(len(chunk), dtype=bool) if checked else outside_joint_ranges(geometry, chunk)
        if converged is not None:
            unreachable |= ~converged
        if unreachable.any():
            bad = np.flatnonzero(unreachable) + start
            status[bad] = UNREACHABLE
            for values in (matrices, forces, factors, deflection) if stiffness else (forces, factors, deflection):
                values[bad] = np.nan
    return LoadedBatchResult(
        poses=read_only_view(completed),
        wrench=read_only_view(w),
        status=read_only_view(status),
        tangent_stiffness=read_only_view(matrices) if stiffness else None,
        forces=read_only_view(forces),
        safety_factors=read_only_view(factors),
        deflection=read_only_view(deflection),
    )


__all__ = ["UNSTABLE", "LoadedBatchResult", "LoadedGeometry", "evaluate_loaded"]
