"""``parastiff map``: VWI over a plane of poses, written as .npz, .csv and a PNG heatmap."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ...conventions import PLANES, POSE_COORDINATES
from ...conventions import POSE_UNITS as UNITS
from ...errors import InvalidInputError
from ...reports.jsonout import NO_REGULAR_POSE, ZERO_WRENCH_VWI, undefined
from ..argparser import NumbersOption
from ..parsing import parse_gravity, parse_number, parse_payload, parse_sampling, parse_vector
from .common import add_model_argument, add_wrench_argument, load_model, print_json

PROGRESS_FROM = 1_000_000
"""Grids of at least this many poses show a progress bar (when stderr is a terminal, or with --progress)."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("map", help="VWI over a plane of poses: .npz, .csv and a PNG heatmap")
    add_model_argument(p)
    p.add_argument("--plane", default="xy", choices=tuple(PLANES), help="the two coordinates that vary (default xy)")
    for name in POSE_COORDINATES:
        p.add_argument(f"--{name}", action=NumbersOption, default=None, help=f"fixed {name} [{UNITS[name]}] (default: the home pose's)")
    p.add_argument(
        "--range",
        action=NumbersOption,
        default=None,
        help="half-width r (both axes -r..r), or umin,umax[,vmin,vmax] [m or rad; pi/6 accepted] (default 0.1 m or 0.5 rad)",
    )
    p.add_argument("--steps", default="201", help="samples per axis: n or nu,nv (default 201)")
    add_wrench_argument(p)
    p.add_argument(
        "--index",
        default="vwi",
        help="the index drawn (default vwi): vwi, safety_factor (smallest leg safety factor under --gravity/--payload and the wrench), "
        "stiffness_change (relative change of the smallest stiffness eigenvalue under that load), f1 (first natural frequency [Hz], "
        "with --payload's mass), or any index of the registry (stiffness_x, condition, leg_clearance...); see docs/workspace.md",
    )
    p.add_argument(
        "--gravity",
        nargs="?",
        const="default",
        default=None,
        metavar="GX,GY,GZ",
        help="with a loaded index: gravity [m/s^2] (default 0,0,-9.81)",
    )
    p.add_argument("--payload", action=NumbersOption, default=None, help="with a loaded index and --gravity: m,cx,cy,cz[,Ixx,...]")
    p.add_argument(
        "--band",
        default=None,
        metavar="F0:F1:N",
        help="with --index frf_peak: the band [Hz], N frequencies from F0 to F1, logarithmic (default 1:1000:100; N = 1: at F0)",
    )
    p.add_argument("--damping", default=None, help="with --index frf_peak: every leg's axial damping [N s/m] (default: the model's)")
    p.add_argument("--out", default=None, help="output path without suffix (default: <model>_<plane>_map)")
    p.add_argument(
        "--unit", choices=("m", "mm"), default="m", help="display unit of the PNG (mm: lengths in mm, VWI in 1/mJ); files stay SI"
    )
    p.add_argument("--no-png", action="store_true", help="write only .npz and .csv")
    p.add_argument(
        "--json", action="store_true", help="print the summary (files written, share of regular poses, best pose) as one JSON object"
    )
    p.add_argument(
        "--progress", action=argparse.BooleanOptionalAction, default=None, help="progress bar (default: on a terminal for large grids)"
    )
    p.set_defaults(handler=run)


def _ranges(text: str | None, plane: str) -> list[float]:
    """(umin, umax, vmin, vmax) [m or rad] from --range, each pair increasing."""
    angular = UNITS[PLANES[plane][0]] == "rad"
    if text is None:
        return [-0.5, 0.5, -0.5, 0.5] if angular else [-0.1, 0.1, -0.1, 0.1]
    parts = text.split(",")
    if len(parts) == 1:
        half = abs(parse_number(parts[0], "--range"))
        values = [-half, half, -half, half]
    elif len(parts) in (2, 4):
        values = [parse_number(x, "--range") for x in (parts * 2 if len(parts) == 2 else parts)]
    else:
        raise InvalidInputError(f"--range needs r, umin,umax or umin,umax,vmin,vmax, got {text[:80]!r}")
    if not (values[0] < values[1] and values[2] < values[3]):
        raise InvalidInputError(f"--range: each range must be increasing (min < max) and a half-width r must be > 0, got {text[:80]!r}")
    return values


def _steps(text: str) -> tuple[int, int]:
    """(nu, nv) from --steps, checked against the size a map can hold."""
    from ...workspace.maps import map_steps

    try:
        values = [int(x) for x in text.split(",")]
    except ValueError:
        raise InvalidInputError(f"--steps needs one or two integers, got {text[:80]!r}") from None
    return map_steps(values, "--steps")


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...batch.kernels.status import OK
    from ...workspace.maps import save_map, vwi_map
    from ...workspace.progress import ProgressBar

    wrench = parse_vector(args.wrench, 6, "--wrench")
    steps = _steps(args.steps)
    ranges = _ranges(args.range, args.plane)
    given = {name: parse_number(getattr(args, name), f"--{name}") for name in POSE_COORDINATES if getattr(args, name) is not None}
    mech = load_model(args)
    fixed = mech.home_pose.as_vector()
    for name, value in given.items():
        fixed[POSE_COORDINATES.index(name)] = value
    show = args.progress if args.progress is not None else (sys.stderr.isatty() and steps[0] * steps[1] >= PROGRESS_FROM)
    base = Path(args.out) if args.out else Path(f"{mech.name}_{args.plane}_map")
    _check_output_base(base)
    bar = ProgressBar(f"{mech.name} {args.plane} ") if show else None
    if (args.band is not None or args.damping is not None) and args.index != "frf_peak":
        raise InvalidInputError("--band and --damping are --index frf_peak's")
    if args.index == "vwi" and args.gravity is None and args.payload is None:
        m = vwi_map(mech, args.plane, ranges, steps, wrench, fixed=fixed, progress=bar)
    else:
        m = _index_map(mech, args, ranges, steps, wrench, fixed)
    written = save_map(m, base, png=not args.no_png, unit=args.unit)  # all rendered first, then committed together
    regular = float((m.status == OK).mean())
    if m.index != "vwi":
        return _index_summary(m, written, regular, args.json)
    vwi_missing = ZERO_WRENCH_VWI if not wrench.any() else None if m.reachable_fraction > 0 else NO_REGULAR_POSE
    best = None if vwi_missing else m.best()
    if args.json:
        summary: dict[str, Any] = {
            "model": m.model,
            "plane": m.plane,
            "files": [str(p) for p in written],
            "poses": int(m.vwi.size),
            "reachable_fraction": regular,
            "units": f"{m.u_name} [{UNITS[m.u_name]}], {m.v_name} [{UNITS[m.v_name]}], vwi [1/J]",
        }
        if best is None:
            undefined(summary, "best", str(vwi_missing))
        else:
            summary["best"] = {m.u_name: best[0], m.v_name: best[1], "vwi": best[2]}
        print_json(summary)
        return 0
    for path in written:
        print(f"wrote {path}")
    if best is not None:
        u, v, vwi = best
        print(f"best: {m.u_name} = {u:.6g} {UNITS[m.u_name]}, {m.v_name} = {v:.6g} {UNITS[m.v_name]}, VWI = {vwi:.6g} 1/J")
    print(f"reachable and regular: {100 * regular:.1f} % of {m.vwi.size} poses")
    if vwi_missing == ZERO_WRENCH_VWI:
        print(f"VWI: undefined at every pose ({ZERO_WRENCH_VWI}); the map's VWI values are written as inf")
    return 0


def _index_map(mech: Any, args: argparse.Namespace, ranges: list[float], steps: tuple[int, int], wrench: Any, fixed: Any) -> Any:
    """The map of ``--index`` under the load of --gravity and --payload (:mod:`parastiff.workspace.map_indices`)."""
    from ...workspace.map_indices import map_index
    from ...workspace.maps import index_map

    map_index(args.index)
    if args.index == "vwi":
        raise InvalidInputError("--gravity and --payload load the loaded indices only: add --index safety_factor or stiffness_change")
    gravity = parse_gravity(args.gravity)
    payload = parse_payload(args.payload, gravity, needs_gravity=args.index not in ("f1", "frf_peak"))
    if args.index in ("f1", "frf_peak"):
        if args.gravity is not None:
            raise InvalidInputError(
                f"--index {args.index} takes --payload (its mass) but not --gravity: the batched frequencies use the unloaded K"
            )
        band = None if args.band is None else parse_sampling(args.band, "--band", ("F0", "F1", "N"), "1:1000:100", 1, 10_000)
        if band is not None and not band[0] > 0.0:
            raise InvalidInputError(f"--band F0 must be > 0 [Hz], got {band[0]:g}")
        damping = None if args.damping is None else parse_number(args.damping, "--damping")
        return index_map(mech, args.index, args.plane, ranges, steps, wrench, fixed=fixed, payload=payload, band=band, damping=damping)
    return index_map(mech, args.index, args.plane, ranges, steps, wrench, fixed=fixed, gravity=gravity, payload=payload)


def _index_summary(m: Any, written: list[Path], regular: float, as_json: bool) -> int:
    """Print what a map of another index than VWI wrote, and its best pose."""
    best = m.best() if m.reachable_fraction > 0 else None
    if as_json:
        summary: dict[str, Any] = {
            "model": m.model,
            "plane": m.plane,
            "index": m.index,
            "files": [str(p) for p in written],
            "poses": int(m.vwi.size),
            "reachable_fraction": regular,
            "units": f"{m.u_name} [{UNITS[m.u_name]}], {m.v_name} [{UNITS[m.v_name]}], {m.index} [{m.units()[m.index]}]",
        }
        if best is None:
            undefined(summary, "best", NO_REGULAR_POSE)
        else:
            summary["best"] = {m.u_name: best[0], m.v_name: best[1], m.index: best[2]}
        print_json(summary)
        return 0
    for path in written:
        print(f"wrote {path}")
    if best is not None:
        print(
            f"best: {m.u_name} = {best[0]:.6g} {UNITS[m.u_name]}, {m.v_name} = {best[1]:.6g} {UNITS[m.v_name]}, {m.index} = {best[2]:.6g}"
        )
    print(f"reachable, regular and with a value: {100 * m.reachable_fraction:.1f} % of {m.vwi.size} poses")
    return 0


def _check_output_base(base: Path) -> None:
    """Refuse, before computing, an --out in a missing folder or naming something other than a file (a device, a FIFO, a folder).

    The files written are ``base`` + ``.npz``/``.csv``/``.png``; a base such as
    ``/dev/full`` would otherwise put them beside a device node.
    """
    import stat

    folder = base.parent
    if not folder.is_dir():  # said before the computation, not after it
        raise InvalidInputError(f"--out {str(base)[:80]!r}: its folder does not exist ({str(folder)[:80]}); create it first")
    try:
        mode = base.stat().st_mode
    except FileNotFoundError:
        return
    except OSError as exc:
        raise InvalidInputError(f"--out {str(base)[:80]!r}: cannot be examined ({exc.strerror or exc})") from None
    if not stat.S_ISREG(mode):
        kind = "a folder" if stat.S_ISDIR(mode) else "a device, FIFO or socket"
        raise InvalidInputError(
            f"--out {str(base)[:80]!r} is {kind}; give a path for the map's files (without a suffix), e.g. --out maps/vwi_xy"
        )
