"""The CLI's loaded analysis: ``--gravity``, ``--payload`` and ``--nonlinear`` read, run and reported."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

import numpy as np

from .parsing import parse_gravity, parse_payload
from .report import DisplayUnits, format_matrix

if TYPE_CHECKING:
    from .. import Configuration
    from ..loads.pose import LoadedResult
    from ..stiffness import ReferencePoint


def loaded_analysis(
    cfg: Configuration, wrench: np.ndarray, args: argparse.Namespace, about: ReferencePoint | None = None
) -> LoadedResult | None:
    """The loaded analysis the options ask for, or None when none of them is given (``about``: the --about point, the wrench applied there)."""
    if args.gravity is None and args.payload is None and not args.nonlinear:
        return None
    gravity = parse_gravity(args.gravity)
    payload = parse_payload(args.payload, gravity)
    return cfg.analyze_loaded(wrench, gravity=gravity, payload=payload, about=about)


def loads_report(loaded: LoadedResult, unit: str = "m") -> str:
    """Text lines: gravity's load, the leg forces by cause, the sag, the exact equilibrium and K_T."""
    f = DisplayUnits(unit).factor
    length = DisplayUnits(unit).length
    lines: list[str] = []
    where = "" if loaded.about is None else ", about that point"
    wrenches = loaded.weight_wrenches
    if loaded.gravity is not None and wrenches is not None:
        g = loaded.gravity
        lines += [
            "",
            f"gravity {', '.join(f'{v:.4g}' for v in g.gravity)} m/s^2 on a moving mass of {g.moving_mass:.4g} kg"
            + ("" if g.statically_determinate else " (statically indeterminate: elastic split)"),
            f"  weight of platform and payload (F [N]; M [N m]{where}): " + " ".join(f"{v: .4e}" for v in wrenches[0]),
            f"  sag (dp [{length}]; dtheta [rad]): " + " ".join(f"{v: .4e}" for v in loaded.sag * np.array([f, f, f, 1, 1, 1])),
        ]
    lines += ["", "leg forces [N] (tension +):   external      gravity        total    nonlinear"]
    names = [limb.name for limb in loaded.external.limbs]
    for i, name in enumerate(names):
        lines.append(
            f"  {name:<24} {loaded.forces_external[i]: .5e} {loaded.forces_gravity[i]: .5e} "
            f"{loaded.forces_total[i]: .5e} {loaded.equilibrium.tensions[i]: .5e}"
        )
    lines += ["", *limits_report(loaded)]
    scale = np.array([f, f, f, 1.0, 1.0, 1.0])
    lines += [
        "",
        f"exact equilibrium, actuators locked ({loaded.equilibrium.iterations} Newton steps):",
        f"  nonlinear deflection (dp [{length}]; theta [rad]): " + " ".join(f"{v: .4e}" for v in loaded.nonlinear_deflection * scale),
        "  linear deflection K^-1 W:                 " + " ".join(f"{v: .4e}" for v in loaded.linear_deflection * scale),
        f"  linear vs nonlinear: {loaded.linearity_error:.3e} (relative)",
        f"tangent stiffness K_T (SI{where}; asymmetry |K_T - K_T^T| / |K_T + K_T^T| = {loaded.tangent_asymmetry:.3e}):",
        format_matrix(loaded.tangent_stiffness),
    ]
    return "\n".join(lines)


def limits_report(loaded: LoadedResult) -> list[str]:
    """Text lines: every leg's buckling load, yield force and safety factor (a leg over its limit said in words)."""
    lines = ["leg limits under the total forces:   P_cr [N]      F_y [N]   stress [MPa]   safety factor"]
    for lim, limb in zip(loaded.limits, loaded.external.limbs, strict=True):
        buckling = "unknown" if lim.buckling_load is None else f"{lim.buckling_load:.4e}"
        strength = "unknown" if lim.yield_force is None else f"{lim.yield_force:.4e}"
        stress = "-" if lim.stress is None else f"{lim.stress / 1e6:.4g}"
        if lim.over_limit:
            factor = f"OVER LIMIT: {lim.state} ({abs(lim.force):.4g} N, limit {lim.safety_factor * abs(lim.force):.4g} N)"  # type: ignore[operator]
        elif lim.safety_factor is None:
            factor = "unknown (no buckling or yield data)"
        else:
            factor = "unloaded" if np.isinf(lim.safety_factor) else f"{lim.safety_factor:.4g} ({lim.governing})"
        lines.append(f"  {limb.name:<30} {buckling:>12} {strength:>12} {stress:>12}   {factor}")
    over = [loaded.external.limbs[i].name for i in loaded.over_limit]
    if over:
        lines.append(f"  legs over their limit: {', '.join(over)}")
    elif loaded.safety_factor is not None and not np.isinf(loaded.safety_factor):
        lines.append(f"  smallest safety factor: {loaded.safety_factor:.4g}")
    return lines
