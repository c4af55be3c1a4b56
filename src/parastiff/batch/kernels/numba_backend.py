"""The compiled kernel: closure, K, Cholesky solve and VWI per pose, fused (numba).

Same formulas as :mod:`parastiff.batch.kernels.numpy_reference`, evaluated on sub-blocks of
poses held struct-of-arrays in a small scratch vector (vectorised across poses),
so N poses cost one pass over the N x 6 input and the outputs. Per pose:

1. R from roll-pitch-yaw, B_i = p + R b_i, L_i, s_i, $'_i = (s_i; (R b_i) x s_i / l);
   a length outside [min_i, max_i] (within the tolerance) marks the pose unreachable.
2. K' = sum_i k_i $'_i $'_i^T, k_i = n_i / (a_i + b_i L_i) (the components in series) (the scaled K = S K S), its Cholesky
   factor L (K' = L L^T); a non-positive pivot marks the pose singular.
3. Singularity from two traces: for a symmetric positive definite 6 x 6 matrix
   tr/6 <= lambda_max <= tr, so c = tr(K') tr(K'^-1) brackets the condition
   number, c/36 <= cond(K') <= c, with tr(K'^-1) = |L^-1|_F^2. c below the limit
   is regular, c/36 at or above it is singular, and the few poses in between are
   marked UNDECIDED for an exact check by the caller.
4. D' = K'^-1 W' by two triangular solves (W' = S W), D = S D', VWI = 1/(W'.D').

The kernels live in ``compiled`` and ``compiled_flexure`` (compiled on first use, cached on disk; their stages in ``primitives``, the legs' table in ``layout``);
a serial twin serves callers
that parallelise themselves (Dask worker threads).

Threading layer (numba's docs, "The Threading Layers"): GNU OpenMP ("omp") is not
fork-safe -- a child forked after a parallel kernel ran hangs in its first one --
and "workqueue" is not thread-safe -- two threads launching kernels at once abort
the process. Before the first parallel kernel compiles, :func:`select_threading_layer`
picks TBB ("tbb", fork- and thread-safe; the ``fast`` extra installs it) when its
library loads, else numba's "forksafe" choice (workqueue on Linux), whose parallel
launches are then serialised by a lock here. A layer named by the user
(``NUMBA_THREADING_LAYER`` or ``numba.config``), or already started by other code, is
kept.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
import threading
import weakref
from typing import Any

import numpy as np

from ..joint_ranges import N_JOINT_COLUMNS, algebraic, joint_table
from ..results import empty_outputs
from .layout import N_LEG, leg_table

TBB_MIN_INTERFACE = 12060
"""TBB_runtime_interface_version numba's tbb layer needs (TBB 2021 update 6)."""
THREAD_SAFE_LAYERS = ("tbb", "omp")
"""Layers that take parallel launches from several threads at once."""
_LAUNCH_LOCK = threading.Lock()
"""Serialises parallel launches under a layer that is not thread-safe (workqueue)."""


def available() -> bool:
    """Whether numba can be imported."""
    try:
        import numba  # noqa: F401
    except Exception:  # ImportError, or a broken binary install
        return False
    return True


def _tbb_library_names() -> list[str]:
    if sys.platform == "win32":
        name = "tbb12.dll"
        return [name, os.path.join(sys.prefix, "Library", "bin", name)]
    name = "libtbb.12.dylib" if sys.platform == "darwin" else "libtbb.so.12"
    return [name, os.path.join(sys.prefix, "lib", name)]


def load_tbb() -> bool:
    """Whether TBB (>= 2021.6) loads: by the loader's search, or from the environment's ``lib`` folder.

    pip's ``tbb`` package puts the library in ``<prefix>/lib``, outside the loader's
    path; it is loaded from there with global symbols, so that numba's ``tbbpool``
    (which looks it up by name) finds it loaded.
    """
    for candidate in _tbb_library_names():
        try:
            library = ctypes.CDLL(candidate, mode=getattr(ctypes, "RTLD_GLOBAL", 0))
            version = library.TBB_runtime_interface_version
        except (OSError, AttributeError):
            continue
        version.argtypes, version.restype = [], ctypes.c_int
        return int(version()) >= TBB_MIN_INTERFACE
    return False


_layer: str | None = None
"""The layer once numba has started it (fixed for the life of the process)."""


def threading_layer() -> str | None:
    """The numba threading layer in use ("tbb", "omp", "workqueue"), or None before its first parallel kernel (or without numba)."""
    global _layer
    if _layer is None:
        try:
            import numba

            _layer = str(numba.threading_layer())
        except (ImportError, ValueError):  # ValueError: "Threading layer is not initialized."
            return None
    return _layer


def select_threading_layer() -> str:
    """Set ``numba.config.THREADING_LAYER`` to "tbb" when TBB loads, else "forksafe"; returns the layer asked for or in use.

    Leaves the setting alone once a parallel kernel has run (the layer is then
    fixed for the process) and when the user named one; see the module docstring.
    """
    import numba

    running = threading_layer()
    if running is not None:
        return running
    config: Any = numba.config  # its settings are set at run time, unknown to type checkers
    chosen = str(config.THREADING_LAYER).lower()
    if chosen == "default":
        chosen = "tbb" if load_tbb() else "forksafe"
        config.THREADING_LAYER = chosen
    elif chosen in ("tbb", "safe"):
        load_tbb()  # the user's choice needs the library found too
    return chosen


def launch_guard() -> contextlib.AbstractContextManager[Any]:
    """What a parallel kernel launch runs under: :data:`_LAUNCH_LOCK` unless the layer is thread-safe (tbb, omp)."""
    return _LAUNCH_LOCK if threading_layer() not in THREAD_SAFE_LAYERS else contextlib.nullcontext()


def evaluate_numba(
    geometry: Any,
    poses: np.ndarray,
    wrench: np.ndarray,
    want_stiffness: bool = False,
    want_forces: bool = False,
    parallel: bool = True,
    out: dict[str, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """Evaluate N completed poses with the compiled kernel (same outputs as ``evaluate_numpy``).

    ``condition_number`` holds the upper bound tr(K') tr(K'^-1) here, not the
    exact value, and ``status`` may hold UNDECIDED for poses the caller must settle
    and NONFINITE for poses with a NaN or infinite coordinate (not checked before).
    ``out``: arrays as :func:`~parastiff.batch.results.empty_outputs` makes them for
    these N poses (e.g. slices of larger ones), written in place and returned;
    allocated here when None.
    """
    from . import compiled

    n_pose, n_limb = poses.shape[0], geometry.n_limbs
    inv_l = 1.0 / geometry.characteristic_length
    scale = np.array([1.0, 1.0, 1.0, inv_l, inv_l, inv_l])
    if out is None:
        out = empty_outputs(n_pose, n_limb, want_stiffness, want_forces)
    kout = out["stiffness"] if want_stiffness else np.empty((1, 6, 6))
    forces = out["forces"] if want_forces else np.empty((1, n_limb))
    poses = np.ascontiguousarray(poses, dtype=np.float64)
    if not poses.flags.writeable:  # numba would compile another specialisation for read-only input
        poses = poses.copy()
    family, legs, extra = kernel_tables(geometry)
    if family == "offset":  # general legs: their closed forms beside the others (compiled_offset)
        from . import compiled_offset as offset

        kernel: Any = offset.parallel if parallel else offset.serial
    elif family == "flexure":  # legs that carry moments: the kernel of compiled_flexure, their flexure rows beside the constants
        from . import compiled_flexure as flexure

        kernel = flexure.parallel if parallel else flexure.serial
    else:
        kernel = compiled.parallel if parallel else compiled.serial
    with launch_guard() if parallel else contextlib.nullcontext():  # workqueue, or a layer not started yet: one launch at a time
        kernel(
            poses,
            legs,
            inv_l,
            np.ascontiguousarray(wrench * scale),
            float(geometry.max_condition),
            want_stiffness,
            want_forces,
            out["vwi"],
            out["deflection"],
            kout,
            forces,
            out["condition_number"],
            out["status"],
            *extra,
        )
    return out


_TABLES: weakref.WeakKeyDictionary[Any, tuple[str, np.ndarray, tuple[Any, ...]]] = weakref.WeakKeyDictionary()
"""Each record's kernel tables, made once (a record is frozen; keyed by identity)."""


def kernel_tables(geometry: Any) -> tuple[str, np.ndarray, tuple[Any, ...]]:
    """The kernel family ("plain", "offset", "flexure"), the legs' table and the trailing arguments of a record, cached per record.

    The arrays are the kernels' inputs, read and never written; they stay writeable (numba
    compiles another specialisation for read-only arrays).
    """
    made = _TABLES.get(geometry)
    if made is not None:
        return made
    extra: tuple[Any, ...] = kernel_joint_ranges(geometry)
    if geometry.offset is not None or geometry.cranks is not None:
        made = ("offset", offset_leg_table(geometry), (*extra, float(geometry.length_tolerance)))
    elif geometry.flexure is None:
        made = ("plain", leg_table(geometry), extra)
    else:
        made = ("flexure", np.hstack([leg_table(geometry), geometry.flexure.table]), extra)
    _TABLES[geometry] = made
    return made


def offset_leg_table(geometry: Any) -> np.ndarray:
    """The legs' table with a flag and the offset-Cardan or crank constants after the :data:`~.layout.N_LEG` columns (see :mod:`.compiled_offset`)."""
    from ..crank_legs import N_CRANK
    from ..offset_cardans import N_OFFSET

    table = leg_table(geometry, N_LEG + 1 + max(N_OFFSET, N_CRANK))
    table[:, N_LEG:] = 0.0
    if geometry.offset is not None:
        rows = geometry.offset.rows
        table[rows, N_LEG] = 1.0
        table[rows, N_LEG + 1 : N_LEG + 1 + N_OFFSET] = geometry.offset.table
    if geometry.cranks is not None:
        rows = geometry.cranks.rows
        table[rows, N_LEG] = 2.0
        table[rows, N_LEG + 1 : N_LEG + 1 + N_CRANK] = geometry.cranks.table
    return table


def in_kernel_joint_ranges(geometry: Any) -> bool:
    """Whether the compiled kernels check the joint ranges themselves (ranges whose limits compare through sin and tan); kept per record."""
    known = _IN_KERNEL.get(geometry)
    if known is None:
        ranges = geometry.joint_ranges
        known = _IN_KERNEL[geometry] = ranges is not None and (not ranges.angles or algebraic(ranges))
    return known


_IN_KERNEL: weakref.WeakKeyDictionary[Any, bool] = weakref.WeakKeyDictionary()
""":func:`in_kernel_joint_ranges` of each record (a record is frozen; keyed by identity, as :data:`_TABLES`)."""


def kernel_joint_ranges(geometry: Any) -> tuple[np.ndarray, int]:
    """The kernels' last two arguments: the joint table (:func:`~..joint_ranges.joint_table`) and 0 (none), 1 (cones) or 2 (cones and limits)."""
    if not in_kernel_joint_ranges(geometry):
        return np.zeros((1, N_JOINT_COLUMNS)), 0
    ranges = geometry.joint_ranges
    return joint_table(ranges, geometry.base_points, geometry.platform_points), 2 if ranges.angles else 1
