"""VWI maps over a plane of the workspace: compute, and save as .npz, .csv (and .png, with matplotlib)."""

from __future__ import annotations

import io
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..batch import analyze_many
from ..errors import InvalidInputError, UnreachablePoseError
from ..files import write_bytes, write_text, write_together
from ..readonly import freeze
from ..validation import finite_vector
from .extremes import first_extreme
from .grid import UNITS, plane_grid, plane_steps

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism

Array = NDArray[np.float64]
MAP_CHUNK = 1 << 18
"""Poses per chunk of a map (one progress step)."""
MAX_MAP_POSES = 16_000_000
"""Most poses a map holds (4000 x 4000): a map keeps every pose's results in memory."""
MAP_BYTES_PER_POSE = 500
"""Memory a map needs per pose [bytes]: poses, deflection, VWI, status and the CSV text (measured ~470 B at 1000 x 1000)."""


def map_steps(steps: int | Sequence[int], what: str = "steps") -> tuple[int, int]:
    """Samples (nu, nv) of a map after checking them: each >= 2 and nu * nv <= :data:`MAX_MAP_POSES`.

    ``what`` names the option in errors (the CLI passes ``--steps``).

    Raises:
        InvalidInputError: not one or two integers >= 2, or more poses than a map holds,
            with the memory they would need.

    """
    nu, nv = plane_steps(steps, what)
    if nu * nv > MAX_MAP_POSES:
        need = nu * nv * MAP_BYTES_PER_POSE
        raise InvalidInputError(
            f"{what} {nu},{nv} asks for {nu * nv:,} poses, which would need about {_bytes(need)} of memory; "
            f"a map holds at most {MAX_MAP_POSES:,} poses (e.g. {what} 4000); for larger grids use a sweep (parastiff sweep)"
        )
    return nu, nv


def _bytes(n: float) -> str:
    """``n`` bytes in the largest binary unit below it (KiB .. EiB)."""
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if n < 1024:
            return f"{n:.3g} {unit}"
        n /= 1024
    return f"{n:.3g} EiB"


@dataclass(frozen=True, eq=False, repr=False)
class WorkspaceMap:
    """VWI (eq. 17) over a plane: ``vwi[j, i]`` at (u[i], v[j]), NaN where no result.

    Attributes:
        model: model name.
        plane: plane name, e.g. "xy" or "roll-pitch".
        u_name, v_name: the varying coordinates; u along the horizontal axis of a plot.
        u, v: their values [m or rad].
        fixed: the pose supplying the other coordinates [m, rad].
        wrench: W = (F [N]; M [N m]).
        vwi: (len(v), len(u)) [1/J]; NaN where unreachable or singular.
        deflection: (len(v), len(u), 6) D = K^-1 W [m, rad].
        status: (len(v), len(u)) codes of :mod:`parastiff.batch.kernels.status`.
        poses: (len(v), len(u), 6) poses analysed (solved coordinates filled in).
        index: the index ``vwi`` holds (:mod:`.map_indices`): "vwi" by default, else
            another index's values there (and ``deflection`` NaN).

    """

    model: str
    plane: str
    u_name: str
    v_name: str
    u: Array
    v: Array
    fixed: Array
    wrench: Array
    vwi: Array
    deflection: Array
    status: NDArray[np.int8]
    poses: Array
    index: str = "vwi"

    @property
    def reachable_fraction(self) -> float:
        """Share of the grid with a result."""
        return float(np.isfinite(self.vwi).mean())

    def best(self) -> tuple[float, float, float]:
        """(u, v, VWI) of the stiffest grid point for this wrench.

        Raises:
            UnreachablePoseError: no point of the grid has a result.

        """
        if not np.isfinite(self.vwi).any():
            raise UnreachablePoseError(f"no pose of the {self.plane} map of {self.model} is reachable and regular")
        largest = self.index == "vwi" or _index(self.index).best == "max"
        j, i = np.unravel_index(first_extreme(self.vwi, largest=largest), self.vwi.shape)  # tied points: the first in grid order
        return float(self.u[i]), float(self.v[j]), float(self.vwi[j, i])

    def __repr__(self) -> str:
        """One line: model, plane, index, grid and the share analysed."""
        return (
            f"WorkspaceMap({self.model!r}, plane={self.plane!r}, index={self.index!r}, grid={len(self.u)}x{len(self.v)}, "
            f"reachable={self.reachable_fraction:.3g})"
        )

    def _repr_png_(self) -> bytes | None:
        """The map as its plot (PNG), as ``parastiff map`` draws it; None without matplotlib (the plain repr then)."""
        try:
            from .plot import png_bytes

            return png_bytes(self)
        except ImportError:
            return None

    def units(self) -> dict[str, str]:
        """Unit of every stored quantity."""
        return {
            self.u_name: UNITS[self.u_name],
            self.v_name: UNITS[self.v_name],
            self.index: "1/J" if self.index == "vwi" else _index(self.index).unit,
            "deflection": "m, m, m, rad, rad, rad",
            "wrench": "N, N, N, N m, N m, N m",
        }


def vwi_map(
    mech: Mechanism,
    plane: str,
    ranges: Sequence[float],
    steps: int | Sequence[int] = 201,
    wrench: ArrayLike = (0.0, 0.0, -1.0, 0.0, 0.0, 0.0),
    fixed: ArrayLike | None = None,
    progress: Callable[[int, int], Any] | None = None,
    **options: Any,
) -> WorkspaceMap:
    """VWI over a plane of poses, via :func:`parastiff.batch.analyze_many`.

    Args:
        mech: the mechanism.
        plane: see :data:`parastiff.workspace.grid.PLANES`.
        ranges: (u_min, u_max, v_min, v_max) [m or rad].
        steps: samples per axis.
        wrench: W = (F [N]; M [N m]) at the platform reference point.
        fixed: pose of the other coordinates (default: the home pose).
        progress: ``progress(done, total)`` per chunk.
        options: passed to ``analyze_many`` (backend, solve...).

    """
    if progress is not None and not callable(progress):
        raise InvalidInputError(f"progress must be a callable progress(done, total) or None, got {type(progress).__name__}")
    w = finite_vector(wrench, 6, "wrench")
    base = mech.home_pose.as_vector() if fixed is None else finite_vector(fixed, 6, "fixed pose")
    grid = plane_grid(plane, base, ranges, map_steps(steps))
    options.setdefault("chunk_size", MAP_CHUNK)
    res = analyze_many(mech, grid.poses(), w, progress=progress, **options)
    nu, nv = grid.shape
    (u_name, u), (v_name, v) = grid.axes

    def image(a: NDArray[Any]) -> NDArray[Any]:
        return freeze(np.swapaxes(a.reshape((nu, nv) + a.shape[1:]), 0, 1).copy())

    return WorkspaceMap(
        mech.name, plane, u_name, v_name, u, v, base, w, image(res.vwi), image(res.deflection), image(res.status), image(res.poses)
    )


def _index(name: str):
    from .map_indices import map_index

    return map_index(name)


def index_map(
    mech: Mechanism,
    index: str,
    plane: str,
    ranges: Sequence[float],
    steps: int | Sequence[int] = 201,
    wrench: ArrayLike = (0.0, 0.0, -1.0, 0.0, 0.0, 0.0),
    fixed: ArrayLike | None = None,
    gravity: object = None,
    payload: Any = None,
    band: tuple[float, float, int] | None = None,
    damping: float | None = None,
) -> WorkspaceMap:
    """The index ``index`` of :data:`.map_indices.MAP_INDICES` over a plane of poses (its values in the map's ``vwi`` field).

    ``gravity`` (None, True or a vector [m/s^2]) and ``payload`` load the loaded indices;
    ``band`` (F0, F1, N [Hz]) and ``damping`` [N s/m] are ``frf_peak``'s (:class:`.map_indices.MapLoad`).
    """
    from .map_indices import MapLoad, worst_column

    chosen = _index(index)
    w = finite_vector(wrench, 6, "wrench")
    base = mech.home_pose.as_vector() if fixed is None else finite_vector(fixed, 6, "fixed pose")
    grid = plane_grid(plane, base, ranges, map_steps(steps))
    poses = grid.poses()
    load = MapLoad(w, gravity, payload, damping=damping) if band is None else MapLoad(w, gravity, payload, band=band, damping=damping)
    values, status = worst_column(chosen, *chosen.evaluate(mech, poses, load))
    nu, nv = grid.shape
    (u_name, u), (v_name, v) = grid.axes

    def image(a: NDArray[Any]) -> NDArray[Any]:
        return freeze(np.swapaxes(a.reshape((nu, nv) + a.shape[1:]), 0, 1).copy())

    values = np.where(status == 0, values, np.nan)
    nan = np.full((poses.shape[0], 6), np.nan)
    return WorkspaceMap(mech.name, plane, u_name, v_name, u, v, base, w, image(values), image(nan), image(status), image(poses), index)


def npz_bytes(m: WorkspaceMap) -> bytes:
    """The map's arrays (SI) and metadata as the content of a compressed .npz file."""
    buffer = io.BytesIO()
    np.savez_compressed(
        buffer,
        model=m.model,
        plane=m.plane,
        u_name=m.u_name,
        v_name=m.v_name,
        u=m.u,
        v=m.v,
        fixed=m.fixed,
        wrench=m.wrench,
        **{m.index: m.vwi},  # type: ignore[arg-type]
        deflection=m.deflection,
        status=m.status,
        poses=m.poses,
        units=str(m.units()),
    )
    return buffer.getvalue()


def csv_text(m: WorkspaceMap) -> str:
    """The map as CSV text: a comment line, a header, one row per grid point (u, v, status, vwi, deflection; SI)."""
    uu, vv = np.meshgrid(m.u, m.v)
    columns = [uu.ravel(), vv.ravel(), m.status.ravel().astype(float), m.vwi.ravel(), *m.deflection.reshape(-1, 6).T]
    named = "vwi [1/J]" if m.index == "vwi" else f"{m.index} [{_index(m.index).unit}]"
    header = [f"{m.u_name} [{UNITS[m.u_name]}]", f"{m.v_name} [{UNITS[m.v_name]}]", "status (0 ok, 1 unreachable, 2 singular)", named]
    header += ["dx [m]", "dy [m]", "dz [m]", "droll [rad]", "dpitch [rad]", "dyaw [rad]"]
    buffer = io.StringIO()
    buffer.write(f"# {m.model}, plane {m.plane}, fixed pose {m.fixed.tolist()} [m, rad], wrench {m.wrench.tolist()} [N, N m]\n")
    np.savetxt(buffer, np.column_stack(columns), delimiter=",", header=",".join(header), comments="", fmt="%.10g")
    return buffer.getvalue()


def save_npz(m: WorkspaceMap, path: str | Path) -> Path:
    """Write the map's arrays (SI) and metadata to ``path`` (.npz), whole or not at all (:mod:`parastiff.files`)."""
    return write_bytes(path, npz_bytes(m))


def save_csv(m: WorkspaceMap, path: str | Path) -> Path:
    """Write one row per grid point: u, v, status, vwi, deflection (SI), whole or not at all (:mod:`parastiff.files`)."""
    return write_text(path, csv_text(m))


def save_map(m: WorkspaceMap, base: str | Path, png: bool = True, unit: str = "m") -> list[Path]:
    """Write ``base``.npz, ``base``.csv and (``png``) ``base``.png as one output; return their paths.

    Every file is rendered before any is written, then they are committed
    together (:func:`parastiff.files.write_together`): a failure before the first
    file is replaced changes nothing, a later one names the files replaced.

    Args:
        m: the map.
        base: the path without suffix (a suffix it has is replaced).
        png: also draw the heatmap (needs matplotlib).
        unit: display unit of the PNG, "m" or "mm" (see :func:`parastiff.workspace.plot.plot_map`).

    Raises:
        OptionalDependencyError: ``png`` without matplotlib (nothing is written).
        OutputFileError: a file cannot be written.

    """
    stem = Path(base)
    payloads: dict[Path, bytes | str] = {stem.with_suffix(".npz"): npz_bytes(m), stem.with_suffix(".csv"): csv_text(m)}
    if png:
        from .plot import png_bytes

        payloads[stem.with_suffix(".png")] = png_bytes(m, unit=unit)
    return write_together(payloads)
