"""A design specification (``parastiff design SPEC.toml``): what may change, where the robot must work, what it must meet.

The keys are a stable interface (docs/design.md)::

    template = "stewart_gough"      # a template of xacro/ by its name without .urdf.xacro, or a path
    [args]                          # fixed template arguments
    [variables]                     # free template arguments: name = [lower, upper]
    [workspace]                     # poses = "home", or offsets from each candidate's home pose:
                                    #   x = [from, to, count], likewise y, z, roll, pitch, yaw
    [objective]                     # maximize = "INDEX" or minimize = "INDEX": the worst case over the workspace;
                                    #   or pareto = ["INDEX", "INDEX"(, "INDEX")]: NSGA-II (extra "pareto"), each the way its index is best
    [[constraint]]                  # index = "INDEX", min and/or max: every pose, every column
    [load]                          # wrench = [Fx, Fy, Fz, Mx, My, Mz] (default [0, 0, -1, 0, 0, 0]), payload = [m, cx, cy, cz],
                                    #   band = [F0, F1, N] and damping [N s/m]: frf_peak's (default [1, 1000, 100], the model's)
    [optimizer]                     # method = "slsqp" or "trust-constr", starts = 1, max_iterations = 60, seed = 0;
                                    #   with pareto: population = 40, generations = 20
    [initial]                       # the first start's variables (default: the middle of their ranges)

Lengths in m, angles in the template's units (degrees for the built-in ones), indices in
their own units (:mod:`parastiff.workspace.map_indices`).
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..conventions import POSE_COORDINATES
from ..errors import InvalidInputError, ModelFormatError
from ..model.builtin import xacro_dir
from ..model.limits import check_toml_depth, read_model_text, shown_path
from ..payload import Payload
from ..workspace.designs import ALIASES, declared_arguments
from ..workspace.map_indices import MAP_INDICES

Array = NDArray[np.float64]

METHODS = ("slsqp", "trust-constr")
MAX_WORKSPACE_POSES = 100_000
"""The most workspace poses a spec may ask for (each candidate evaluates them all)."""
LOAD_KEYS = {"wrench", "payload", "band", "damping"}

KEYS = {"template", "args", "variables", "workspace", "objective", "constraint", "load", "optimizer", "initial"}


@dataclass(frozen=True)
class Variable:
    """A free template argument and its range (the template's unit)."""

    name: str
    lower: float
    upper: float


@dataclass(frozen=True)
class Constraint:
    """Every value of ``index`` over the workspace (every column: legs, joints) within [min, max] (None: unbounded)."""

    index: str
    min: float | None = None
    max: float | None = None

    def describe(self) -> str:
        """``index >= min``, ``index <= max`` or both."""
        parts = ([f"{self.index} >= {self.min:g}"] if self.min is not None else []) + (
            [f"{self.index} <= {self.max:g}"] if self.max is not None else []
        )
        return " and ".join(parts)


@dataclass(frozen=True)
class DesignSpec:
    """A parsed design specification (module docstring).

    Attributes:
        template: the xacro template's path.
        args: fixed template arguments (strings, as xacro takes them).
        variables: the free arguments and their ranges.
        offsets: the workspace, N x 6 offsets [m, rad] from each candidate's home pose.
        objective: the index optimised, and whether it is maximised ("max") or minimised ("min").
        constraints: the [[constraint]] tables.
        wrench: the load the stiffness indices are taken under, W [N, N m].
        payload: carried by the platform (f1, frf_peak, moving_mass), or None.
        band, damping: frf_peak's band (F0, F1 [Hz], N) and every leg's damping [N s/m] (None: the model's).
        method, starts, max_iterations, seed: the optimiser's settings.
        initial: the first start's variables.
        pareto: the indices of a multi-objective search (two or three), empty for one objective.
        population, generations: NSGA-II's.

    """

    template: Path
    args: dict[str, str]
    variables: tuple[Variable, ...]
    offsets: Array
    objective: tuple[str, str]
    constraints: tuple[Constraint, ...] = ()
    wrench: Array = field(default_factory=lambda: np.array([0.0, 0.0, -1.0, 0.0, 0.0, 0.0]))
    payload: Payload | None = None
    band: tuple[float, float, int] = (1.0, 1000.0, 100)
    damping: float | None = None
    method: str = "slsqp"
    starts: int = 1
    max_iterations: int = 60
    seed: int = 0
    initial: dict[str, float] = field(default_factory=dict)
    pareto: tuple[str, ...] = ()
    population: int = 40
    generations: int = 20

    @property
    def names(self) -> tuple[str, ...]:
        """The variables' names, in order."""
        return tuple(v.name for v in self.variables)

    @property
    def lower(self) -> Array:
        return np.array([v.lower for v in self.variables])

    @property
    def upper(self) -> Array:
        return np.array([v.upper for v in self.variables])

    def arguments(self, values: Mapping[str, float]) -> dict[str, str]:
        """The template's arguments of a candidate: the fixed ones and ``values`` (aliases expanded)."""
        out = dict(self.args)
        for name, value in values.items():
            for target in ALIASES.get(name, (name,)):
                out[target] = repr(float(value))
        return out


def read_spec(source: str | Path | Mapping[str, Any], seed: int | None = None) -> DesignSpec:
    """Parse a design spec from a TOML file or a mapping of the same keys; ``seed`` overrides ``[optimizer] seed``.

    Raises:
        InvalidInputError: a missing, unknown or ill-typed key, an unknown index, template
            argument or variable, an empty or reversed range, a workspace too large.
        ModelFormatError: the file is not TOML.

    """
    if isinstance(source, Mapping):
        data, where, folder = dict(source), "design spec", Path.cwd()
    else:
        path = Path(source)
        text = read_model_text(path, "design spec")
        where, folder = shown_path(path), path.parent
        check_toml_depth(text, where)
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise ModelFormatError(f"{where}: not a TOML file ({exc})") from None
    unknown = sorted(set(data) - KEYS)
    if unknown:
        raise InvalidInputError(f"{where}: unknown key {unknown[0]!r}; a design spec has {', '.join(sorted(KEYS))}")
    template = _template(data.get("template"), where, folder)
    declared = declared_arguments(template.read_text(encoding="utf-8"), str(template))
    args = {str(k): _scalar_text(v, f"[args] {k}", where) for k, v in _table(data, "args", where).items()}
    variables = tuple(_variable(k, v, where) for k, v in _table(data, "variables", where).items())
    if not variables:
        raise InvalidInputError(f"{where}: [variables] names no free template argument (name = [lower, upper])")
    for name in [*args, *(v.name for v in variables)]:
        for target in ALIASES.get(name, (name,)):
            if target not in declared:
                raise InvalidInputError(
                    f"{where}: {name!r} is not an argument of {template.name}; its arguments: {', '.join(sorted(declared))}"
                )
    clash = sorted({t for v in variables for t in ALIASES.get(v.name, (v.name,))} & set(args))
    if clash:
        raise InvalidInputError(f"{where}: {clash[0]!r} is both fixed in [args] and free in [variables]")
    optimizer = _table(data, "optimizer", where)
    method = str(optimizer.get("method", "slsqp"))
    if method not in METHODS:
        raise InvalidInputError(f"{where}: [optimizer] method {method[:40]!r} is unknown; use {' or '.join(METHODS)}")
    initial = {str(k): _number(v, f"[initial] {k}", where) for k, v in _table(data, "initial", where).items()}
    for name, value in initial.items():
        match = [v for v in variables if v.name == name]
        if not match:
            raise InvalidInputError(f"{where}: [initial] {name!r} is not a variable")
        if not match[0].lower <= value <= match[0].upper:
            raise InvalidInputError(f"{where}: [initial] {name} = {value:g} is outside its range [{match[0].lower:g}, {match[0].upper:g}]")
    load = _table(data, "load", where)
    unknown = sorted(set(load) - LOAD_KEYS)
    if unknown:
        raise InvalidInputError(f"{where}: [load] {unknown[0]!r} is unknown; [load] has {', '.join(sorted(LOAD_KEYS))}")
    objective_table = _table(data, "objective", where)
    pareto = _pareto(objective_table, where)
    return DesignSpec(
        template=template,
        args=args,
        variables=variables,
        offsets=_workspace(_table(data, "workspace", where), where),
        objective=(pareto[0], MAP_INDICES[pareto[0]].best) if pareto else _objective(objective_table, where),
        constraints=tuple(_constraint(c, i, where) for i, c in enumerate(_tables(data, "constraint", where), start=1)),
        wrench=_wrench(load.get("wrench", [0.0, 0.0, -1.0, 0.0, 0.0, 0.0]), where),
        payload=_payload(load.get("payload"), where),
        band=_band(load.get("band", [1.0, 1000.0, 100]), where),
        damping=None if "damping" not in load else _damping(load["damping"], where),
        method=method,
        starts=_count(optimizer.get("starts", 1), "[optimizer] starts", where, 1, 100),
        max_iterations=_count(optimizer.get("max_iterations", 60), "[optimizer] max_iterations", where, 1, 10_000),
        seed=_count(optimizer.get("seed", 0) if seed is None else seed, "seed", where, 0, 2**32 - 1),
        initial=initial,
        pareto=pareto,
        population=_count(optimizer.get("population", 40), "[optimizer] population", where, 4, 10_000),
        generations=_count(optimizer.get("generations", 20), "[optimizer] generations", where, 1, 10_000),
    )


def _template(value: object, where: str, folder: Path) -> Path:
    if not isinstance(value, str) or not value:
        raise InvalidInputError(f"{where}: 'template' must name a template of xacro/ (e.g. \"stewart_gough\") or a path")
    builtin = xacro_dir() / f"{value}.urdf.xacro"
    if builtin.is_file():
        return builtin
    path = Path(value) if Path(value).is_absolute() else folder / value
    if not path.is_file():
        names = sorted(p.name.removesuffix(".urdf.xacro") for p in xacro_dir().glob("*.urdf.xacro"))
        raise InvalidInputError(f"{where}: template {value[:80]!r} is neither a built-in template ({', '.join(names)}) nor a file")
    return path


def _table(data: Mapping[str, Any], key: str, where: str) -> dict[str, Any]:
    value = data.get(key, {})
    if not isinstance(value, dict):
        raise InvalidInputError(f"{where}: [{key}] must be a table")
    return value


def _tables(data: Mapping[str, Any], key: str, where: str) -> list[dict[str, Any]]:
    value = data.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        raise InvalidInputError(f"{where}: [[{key}]] must be an array of tables")
    return value


def _number(value: object, what: str, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(float(value)):
        raise InvalidInputError(f"{where}: {what} must be a finite number, got {str(value)[:40]!r}")
    return float(value)


def _count(value: object, what: str, where: str, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InvalidInputError(f"{where}: {what} must be an integer in [{low}, {high}], got {str(value)[:40]!r}")
    return value


def _scalar_text(value: object, what: str, where: str) -> str:
    if isinstance(value, bool) or not isinstance(value, str | int | float):
        raise InvalidInputError(f"{where}: {what} must be a number or a string")
    return value if isinstance(value, str) else repr(value)


def _variable(name: str, value: object, where: str) -> Variable:
    if not isinstance(value, list) or len(value) != 2:
        raise InvalidInputError(f"{where}: [variables] {name} must be [lower, upper]")
    lower, upper = (_number(v, f"[variables] {name}", where) for v in value)
    if not lower < upper:
        raise InvalidInputError(f"{where}: [variables] {name} = [{lower:g}, {upper:g}] is empty (lower must be below upper)")
    return Variable(str(name), lower, upper)


def _workspace(table: dict[str, Any], where: str) -> Array:
    if table.get("poses", None) == "home" or not table:
        if set(table) - {"poses"}:
            raise InvalidInputError(f'{where}: [workspace] poses = "home" takes no axes')
        return np.zeros((1, 6))
    unknown = sorted(set(table) - set(POSE_COORDINATES))
    if unknown:
        raise InvalidInputError(
            f'{where}: [workspace] {unknown[0]!r} is not an axis; axes: {", ".join(POSE_COORDINATES)} (or poses = "home")'
        )
    axes = []
    for name in POSE_COORDINATES:
        spec = table.get(name)
        if spec is None:
            axes.append(np.zeros(1))
            continue
        if not isinstance(spec, list) or len(spec) != 3:
            raise InvalidInputError(f"{where}: [workspace] {name} must be [from, to, count]")
        start, stop = (_number(v, f"[workspace] {name}", where) for v in spec[:2])
        count = _count(spec[2], f"[workspace] {name}'s count", where, 1, MAX_WORKSPACE_POSES)
        axes.append(np.linspace(start, stop, count))
    total = math.prod(a.size for a in axes)
    if total > MAX_WORKSPACE_POSES:
        raise InvalidInputError(f"{where}: [workspace] asks for {total} poses; at most {MAX_WORKSPACE_POSES}")
    grid = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grid], axis=1)


def _objective(table: dict[str, Any], where: str) -> tuple[str, str]:
    senses = [k for k in ("maximize", "minimize") if k in table]
    if len(senses) != 1 or set(table) - {"maximize", "minimize"}:
        raise InvalidInputError(f'{where}: [objective] takes one of maximize = "INDEX" or minimize = "INDEX"')
    name = table[senses[0]]
    _index(name, "[objective]", where)
    return str(name), "max" if senses[0] == "maximize" else "min"


def _pareto(table: dict[str, Any], where: str) -> tuple[str, ...]:
    if "pareto" not in table:
        return ()
    names = table["pareto"]
    if set(table) != {"pareto"} or not isinstance(names, list) or not 2 <= len(names) <= 3:
        raise InvalidInputError(f"{where}: [objective] pareto must list two or three indices, and alone (no maximize or minimize)")
    for name in names:
        _index(name, "[objective] pareto", where)
    if len(set(names)) != len(names):
        raise InvalidInputError(f"{where}: [objective] pareto names an index twice")
    return tuple(str(n) for n in names)


def _index(name: object, what: str, where: str) -> None:
    if not isinstance(name, str) or name not in MAP_INDICES:
        raise InvalidInputError(f"{where}: {what} index {str(name)[:40]!r} is unknown; indices: {', '.join(MAP_INDICES)}")


def _constraint(table: dict[str, Any], number: int, where: str) -> Constraint:
    what = f"[[constraint]] {number}"
    unknown = sorted(set(table) - {"index", "min", "max"})
    if unknown:
        raise InvalidInputError(f"{where}: {what}: unknown key {unknown[0]!r} (index, min, max)")
    _index(table.get("index"), what, where)
    low = None if "min" not in table else _number(table["min"], f"{what} min", where)
    high = None if "max" not in table else _number(table["max"], f"{what} max", where)
    if low is None and high is None:
        raise InvalidInputError(f"{where}: {what} ({table['index']}) needs min, max or both")
    if low is not None and high is not None and not low <= high:
        raise InvalidInputError(f"{where}: {what} ({table['index']}): min {low:g} is above max {high:g}")
    return Constraint(str(table["index"]), low, high)


def _wrench(value: object, where: str) -> Array:
    if not isinstance(value, list) or len(value) != 6:
        raise InvalidInputError(f"{where}: [load] wrench must be [Fx, Fy, Fz, Mx, My, Mz] [N, N m]")
    w = np.array([_number(v, "[load] wrench", where) for v in value])
    if not np.abs(w).max() > 0.0:
        raise InvalidInputError(f"{where}: [load] wrench must not be zero (the stiffness indices are taken under it)")
    return w


def _band(value: object, where: str) -> tuple[float, float, int]:
    if not isinstance(value, list) or len(value) != 3 or isinstance(value[2], bool) or not isinstance(value[2], int):
        raise InvalidInputError(f"{where}: [load] band must be [F0, F1, N]: N frequencies from F0 to F1 [Hz]")
    start, stop = (_number(v, "[load] band", where) for v in value[:2])
    if not (0.0 < start <= stop) or not 1 <= value[2] <= 10_000:
        raise InvalidInputError(f"{where}: [load] band needs 0 < F0 <= F1 [Hz] and N from 1 to 10000, got {value}")
    return float(start), float(stop), int(value[2])


def _damping(value: object, where: str) -> float:
    number = _number(value, "[load] damping", where)
    if not number >= 0.0:
        raise InvalidInputError(f"{where}: [load] damping must be >= 0 [N s/m], got {number:g}")
    return float(number)


def _payload(value: object, where: str) -> Payload | None:
    if value is None:
        return None
    if not isinstance(value, list) or len(value) not in (4, 10):
        raise InvalidInputError(f"{where}: [load] payload must be [m, cx, cy, cz] or with Ixx, Iyy, Izz, Ixy, Ixz, Iyz [kg, m, kg m^2]")
    numbers = [_number(v, "[load] payload", where) for v in value]
    try:
        return Payload.parse(",".join(repr(v) for v in numbers))
    except InvalidInputError as exc:
        raise InvalidInputError(f"{where}: [load] payload: {exc}") from None
