"""``parastiff sweep``: worst and mean VWI per design over a workspace grid, here or on a Dask cluster."""

from __future__ import annotations

import argparse
import logging
import re
import sys
from typing import TYPE_CHECKING, Any

from ...conventions import POSE_COORDINATES
from ...errors import InvalidInputError, ParastiffError
from ...model.builtin import DEFAULT_MODEL
from ...reports.jsonout import undefined, vwi_reason
from ..argparser import NumbersOption
from ..parsing import check_count, parse_count, parse_number, parse_pose, parse_vector
from .common import add_pose_argument, add_wrench_argument, print_json

if TYPE_CHECKING:
    import numpy as np

MAX_AXIS_SAMPLES = 10_000_000
"""Most values along one --axis (a grid is never stored whole, but each axis's values are)."""
MAX_CHUNK = 1 << 23
"""Most poses per task (--chunk): about 2 GB of memory at ~250 bytes a pose."""
SCHEDULER_SCHEMES = ("tcp", "tls", "ws", "wss")
"""Protocols of a Dask scheduler address accepted by --scheduler."""
SCHEDULER_ADDRESS = re.compile(r"^(?P<scheme>[a-z]+)://(?P<host>\[[0-9a-fA-F:.]+\]|[A-Za-z0-9_.-]+):(?P<port>\d{1,5})/?$")
"""scheme://host:port, host a name, an IPv4 address or a bracketed IPv6 address."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand.

    MODEL and --pose were once written ``--model NAME`` and ``--at POSE``; both
    spellings are still accepted but no longer shown in the help.
    """
    p = sub.add_parser("sweep", help="worst and mean VWI per design over a workspace grid (local or Dask)")
    p.add_argument(
        "model", nargs="?", default=None, help=f"built-in model whose xacro template the designs vary (default: {DEFAULT_MODEL})"
    )
    p.add_argument("--model", dest="model_alias", default=None, help=argparse.SUPPRESS)
    p.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=V1,V2,...",
        help="design values of a template argument (beta0 sets base and platform); repeat",
    )
    p.add_argument(
        "--axis", action="append", default=[], metavar="COORD=MIN:MAX:N", help="a workspace axis, e.g. x=-0.1:0.1:101 [m or rad]; repeat"
    )
    add_pose_argument(
        p,
        help_text="the pose holding the coordinates not on an --axis: x,y,z,roll,pitch,yaw [m, rad; pi/9 accepted], "
        "or name=value,... with the others from the home pose (default: the home pose)",
    )
    p.add_argument("--at", dest="pose_alias", action=NumbersOption, default=None, help=argparse.SUPPRESS)
    add_wrench_argument(p)
    p.add_argument("--scheduler", default=None, help="Dask scheduler address (tcp://host:8786); default: run here")
    p.add_argument(
        "--chunk",
        type=int,
        default=1 << 19,
        help=f"poses per task, 1..{MAX_CHUNK:,} (memory ~250 bytes a pose; default {1 << 19:,})",
    )
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=run)


def _one_of(value: str | None, alias: str | None, name: str, alias_name: str) -> tuple[str | None, str]:
    """The value given as ``name`` or as its older spelling ``alias_name``, and the spelling used."""
    if value is not None and alias is not None and value != alias:
        raise InvalidInputError(f"give {name} once: {value!r}, and {alias_name} (its older spelling) {alias!r}")
    return (value, name) if value is not None else (alias, alias_name)


def _param(text: str) -> tuple[str, list[str]]:
    name, sep, values = text.partition("=")
    if not sep or not values:
        raise InvalidInputError(f"--param needs NAME=V1,V2,..., got {text!r}")
    return name.strip(), [v.strip() for v in values.split(",")]


def _axis(text: str) -> tuple[str, np.ndarray]:
    import numpy as np

    name, sep, spec = text.partition("=")
    parts = spec.split(":")
    if not sep or name not in POSE_COORDINATES or len(parts) != 3:
        raise InvalidInputError(f"--axis needs COORD=MIN:MAX:N with COORD in {', '.join(POSE_COORDINATES)}, got {text!r}")
    n = parse_count(parts[2], f"--axis {name}: N", 1, MAX_AXIS_SAMPLES)
    return name, np.linspace(parse_number(parts[0], f"--axis {name}: MIN"), parse_number(parts[1], f"--axis {name}: MAX"), n)


def _scheduler(text: str | None) -> str | None:
    """The --scheduler address after checking its form scheme://host:port (connecting is left to Dask)."""
    if text is None:
        return None
    match = SCHEDULER_ADDRESS.match(text.strip())
    if not match or match["scheme"] not in SCHEDULER_SCHEMES or not 1 <= int(match["port"]) <= 65535:
        raise InvalidInputError(
            f"--scheduler needs a Dask scheduler address {'|'.join(SCHEDULER_SCHEMES)}://host:port (e.g. tcp://127.0.0.1:8786), "
            f"got {text[:80]!r}"
        )
    return text.strip()


def _fixed_pose(model: str, text: str | None, what: str) -> Any:
    """The full pose [m, rad] supplying the coordinates not on an axis: ``text`` (six numbers or name=value,...) over the home pose."""
    import parastiff

    pose = None if text is None else parse_pose(text, what)
    if pose is not None and not isinstance(pose, dict):
        return pose
    fixed = parastiff.load(model).home_pose.as_vector()
    for name, value in (pose or {}).items():
        fixed[POSE_COORDINATES.index(name)] = value
    return fixed


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...workspace.designs import design_grid
    from ...workspace.grid import WorkspaceGrid
    from ...workspace.progress import ProgressBar
    from ...workspace.sweep import sweep_designs

    model_given, _ = _one_of(args.model, args.model_alias, "MODEL", "--model")
    model = model_given or DEFAULT_MODEL
    pose_text, pose_option = _one_of(args.pose, args.pose_alias, "--pose", "--at")
    scheduler = _scheduler(args.scheduler)
    check_count(args.chunk, "--chunk", 1, MAX_CHUNK)
    wrench = parse_vector(args.wrench, 6, "--wrench")
    params = dict(_param(p) for p in args.param)
    axes = dict(_axis(a) for a in args.axis)
    if len(axes) != len(args.axis):
        raise InvalidInputError(f"give each --axis coordinate once, got {', '.join(a.partition('=')[0] for a in args.axis)}")
    if not axes:
        raise InvalidInputError("give at least one --axis, e.g. --axis x=-0.1:0.1:101")
    grid = WorkspaceGrid.product(axes, _fixed_pose(model, pose_text, pose_option))
    designs = design_grid(params) if params else [{}]
    bar = ProgressBar("sweep ") if sys.stderr.isatty() else None
    if scheduler is not None:  # Dask logs its reconnect attempts with tracebacks; the sweep's one line says what happened
        logging.getLogger("distributed").setLevel(logging.CRITICAL)
    try:
        results = sweep_designs(designs, grid, wrench, base_model=model, scheduler=scheduler, chunk_size=args.chunk, progress=bar)
    except ParastiffError:
        raise
    except Exception as exc:  # whatever Dask raises for an address it cannot use (OSError, TimeoutError, MemoryError...)
        if scheduler is None:
            raise
        raise ParastiffError(f"--scheduler {scheduler}: {_first_line(exc)}") from exc
    if args.json:
        print_json({"model": model, "units": "vwi in 1/J, pose in m and rad", "results": [_as_dict(r) for r in results]})
        return 0
    print(f"{grid.size} poses per design, {len(designs)} designs; VWI in 1/J over the reachable, regular poses")
    for r in results:
        label = ", ".join(f"{k}={v}" for k, v in r.design.items()) or "(base model)"
        reason = vwi_reason(r.worst_vwi)
        vwi = f"worst {r.worst_vwi:.6g}  mean {r.mean_vwi:.6g}" if reason is None else f"VWI undefined ({reason.partition(':')[0]})"
        print(f"  {label:<50} {vwi}  reachable {100 * r.reachable_fraction:.1f} %")
    return 0


def _as_dict(r: Any) -> dict[str, Any]:
    """One design's result as strict JSON: an undefined VWI is null with the reason in ``status``."""
    out = {
        "design": r.design,
        "worst_vwi": r.worst_vwi,
        "mean_vwi": r.mean_vwi,
        "worst_pose": r.worst_pose.tolist(),
        "reachable_fraction": r.reachable_fraction,
        "poses": r.poses,
    }
    reason = vwi_reason(r.worst_vwi)
    if reason is not None:
        for key in ("worst_vwi", "mean_vwi"):
            undefined(out, key, reason)
        if r.reachable_fraction == 0:
            undefined(out, "worst_pose", reason)
    return out


def _first_line(exc: BaseException) -> str:
    """``Type: first line of the message``, at most 200 characters."""
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else 'no message'}"[:200]
