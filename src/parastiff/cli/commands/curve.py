"""``parastiff curve``: the load-deflection curve, linear against the exact equilibrium (CSV + PNG)."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..parsing import parse_gravity, parse_payload, parse_pose, parse_sampling, parse_vector
from .common import add_gravity_payload_arguments, add_model_argument, add_pose_wrench_arguments, configuration_at, load_model, print_json

MAX_SAMPLES = 100_000


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("curve", help="load-deflection curve: linear K^-1 W against the exact equilibrium with locked actuators")
    add_model_argument(p)
    add_pose_wrench_arguments(p)
    p.add_argument("--scale", default="0:10:50", help="load factors START:STOP:COUNT (lambda; the load is lambda W; default 0:10:50)")
    add_gravity_payload_arguments(p)  # gravity is held at 1 g along the curve
    p.add_argument("--out", default=None, help="output path without suffix (default: <model>_curve): writes .csv and .png")
    p.add_argument("--no-png", action="store_true", help="write only the .csv")
    p.add_argument("--json", action="store_true", help="print a JSON summary")
    p.set_defaults(handler=run)


def parse_scale(text: str) -> tuple[float, float, int]:
    """START:STOP:COUNT -> (start, stop, count); count from 2 to 100000, start <= stop."""
    return parse_sampling(text, "--scale", ("START", "STOP", "COUNT"), "0:10:50", 2, MAX_SAMPLES)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    import numpy as np

    from ...workspace.curve_plot import save_curve
    from .map import _check_output_base

    wrench = parse_vector(args.wrench, 6, "--wrench")
    start, stop, count = parse_scale(args.scale)
    pose = None if args.pose is None else parse_pose(args.pose)
    gravity = parse_gravity(args.gravity)
    payload = parse_payload(args.payload, gravity)
    mech = load_model(args)
    base = Path(args.out) if args.out else Path(f"{mech.name}_curve")
    _check_output_base(base)
    cfg = configuration_at(mech, pose)
    curve = cfg.load_deflection_curve(wrench, np.linspace(start, stop, count), gravity=gravity, payload=payload)
    w = ", ".join(f"{x:.4g}" for x in wrench)
    title = f"{mech.name}: load-deflection under lambda W, W = [{w}] (N, N m)" + ("" if gravity is None else ", with gravity")
    written = save_curve(curve, base, mech.limb_names, title, png=not args.no_png)
    valid = np.isfinite(curve.nonlinear[:, 0])
    last = int(np.flatnonzero(valid)[-1]) if valid.any() else None
    gap = None
    if last is not None:
        scale = np.concatenate([np.ones(3), np.full(3, mech.characteristic_length)])
        size = float(np.linalg.norm(curve.nonlinear[last] * scale))
        gap = float(np.linalg.norm((curve.nonlinear[last] - curve.linear[last]) * scale)) / size if size > 0 else None
    if args.json:
        print_json(
            {
                "model": mech.name,
                "files": [str(p) for p in written],
                "samples": count,
                "limit": None
                if curve.limit is None
                else {"scale": curve.limit, "kind": curve.limit_kind, "limb": curve.limit_limb, "reason": curve.limit_reason},
                "linearity_error_at_end": gap,
            }
        )
        return 0
    for path in written:
        print(f"wrote {path}")
    if gap is not None:
        print(f"at lambda = {curve.scales[last]:.6g}: linear vs exact deflection differ by {gap:.3e} (relative)")
    if curve.limit is not None:
        print(f"the exact path stops {curve.limit_reason}")
    return 0
