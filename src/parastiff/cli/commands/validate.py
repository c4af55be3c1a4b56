"""``parastiff validate``: the analytic model against an independent FE model (OpenSeesPy)."""

from __future__ import annotations

import argparse
from typing import Any

from ...errors import InvalidInputError
from ...model.builtin import DEFAULT_MODEL
from ..parsing import check_count, check_number, parse_gravity, parse_payload, parse_pose, parse_vector
from .common import add_gravity_payload_arguments, add_model_argument, add_pose_wrench_arguments, configuration_at, load_model, print_json

MAX_ELEMENTS_PER_LIMB = 1000
"""Most beam elements along a limb (--elements-per-limb); the FE agreement converges long before."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "validate",
        help="compare deflection and limb forces with a finite-element model (needs parastiff[fe])",
        description="Analytic model against an OpenSees FE model at one pose, or at the paper's five Table 2 cases (--paper).",
    )
    add_model_argument(p)
    add_pose_wrench_arguments(p)
    p.add_argument("--paper", action="store_true", help="the five poses and loads of the paper's Table 2 on paper_6sps, beside its Table 3")
    p.add_argument("--element", choices=("beam", "truss"), default="beam", help="limb elements (default beam)")
    p.add_argument(
        "--elements-per-limb",
        type=int,
        default=1,
        help=f"beam elements along each limb, 1..{MAX_ELEMENTS_PER_LIMB} (default 1)",
    )
    p.add_argument("--platform", choices=("rigid", "shell", "frame"), default="rigid", help="platform model (default rigid)")
    p.add_argument("--thickness", type=float, default=0.03, help="shell plate thickness [m] (default 0.03)")
    p.add_argument("--frame-diameter", type=float, default=0.05, help="frame beam diameter [m] (default 0.05)")
    p.add_argument("--joint-stiffness", type=float, default=None, help="translational stiffness of every joint [N/m] (default: ideal)")
    p.add_argument("--effects", action="store_true", help="with --paper: also the effect of each non-ideal FE option, one at a time")
    p.add_argument(
        "--tolerance",
        type=float,
        default=None,
        help="exit with status 1 when a relative error exceeds this fraction (>= 0)",
    )
    p.add_argument(
        "--nonlinear",
        action="store_true",
        help="the exact equilibrium and K_T against a corotational FE model loaded in steps (two-force legs; give a sizeable --wrench)",
    )
    p.add_argument(
        "--modes",
        action="store_true",
        help="the six natural frequencies against an OpenSees modal analysis (eigen -fullGenLapack), legs massless and with their inertia",
    )
    add_gravity_payload_arguments(p)
    p.add_argument("--steps", type=int, default=10, help="with --nonlinear: load steps, 1..1000 (default 10)")
    p.add_argument("--json", action="store_true", help="print one JSON object (SI units, errors as fractions)")
    p.add_argument("--unit", choices=("m", "mm"), default=None, help="display unit of length (default mm with --paper, else m)")
    p.set_defaults(handler=run)


def _options(args: argparse.Namespace) -> Any:
    from ...fe import FEOptions, FramePlatform, RigidPlatform, ShellPlatform

    check_count(args.elements_per_limb, "--elements-per-limb", 1, MAX_ELEMENTS_PER_LIMB)
    check_number(args.thickness, "--thickness [m]", 0.0, inclusive=False)
    check_number(args.frame_diameter, "--frame-diameter [m]", 0.0, inclusive=False)
    check_number(args.joint_stiffness, "--joint-stiffness [N/m]", 0.0, inclusive=False)
    platform: RigidPlatform | ShellPlatform | FramePlatform
    if args.platform == "shell":
        platform = ShellPlatform(args.thickness)
    elif args.platform == "frame":
        platform = FramePlatform(args.frame_diameter)
    else:
        platform = RigidPlatform()
    return FEOptions(args.element, args.elements_per_limb, platform, args.joint_stiffness)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...fe import compare
    from ...fe.engine import opensees
    from ...fe.paper import PAPER_MODEL, effect_sizes, paper_comparisons, paper_table3
    from ...fe.report import comparison_table, effects_table

    check_number(args.tolerance, "--tolerance (a relative error, as a fraction)", 0.0)
    if sum((args.nonlinear, args.modes, args.gravity is not None)) > 1:
        raise InvalidInputError("--nonlinear, --modes and --gravity are separate checks: give one of them")
    if args.gravity is not None:
        return _run_gravity(args)
    if args.modes:
        return _run_modes(args)
    if args.payload is not None:
        raise InvalidInputError("--payload is checked under gravity or in the modes: add --gravity or --modes")
    if args.nonlinear:
        return _run_nonlinear(args)
    options = _options(args)
    opensees()  # fail early, with the install hint, when OpenSeesPy is not usable
    if args.paper:
        if args.model not in (PAPER_MODEL, DEFAULT_MODEL):
            raise InvalidInputError(f"--paper runs on {PAPER_MODEL}; drop the model argument {args.model!r} or drop --paper")
        if args.pose is not None:
            raise InvalidInputError("--paper uses the paper's Table 2 poses and loads; drop --pose/--wrench or drop --paper")
        checks = paper_comparisons(options)
        model_name = PAPER_MODEL
    else:
        if args.effects:
            raise InvalidInputError("--effects needs --paper")
        wrench = parse_vector(args.wrench, 6, "--wrench")
        pose = None if args.pose is None else parse_pose(args.pose)
        mech = load_model(args)
        cfg = configuration_at(mech, pose)
        checks = [compare(cfg, wrench, options, label="pose")]
        model_name = mech.name
    effects = effect_sizes() if args.effects else None

    if args.json:
        payload: dict[str, Any] = {
            "model": model_name,
            "fe_model": options.describe(),
            "units": "SI: m, N, N m, rad; errors as fractions",
            "cases": [c.as_dict() for c in checks],
            "max_relative_error": max(c.max_error for c in checks),
        }
        if args.paper:
            payload["paper_table3"] = [
                {
                    "pose": r.number,
                    "theory": r.theory.tolist(),
                    "fea": r.fea.tolist(),
                    "relative_error": [None if e != e else float(e) for e in r.relative_error],
                }
                for r in paper_table3()
            ]
        if effects is not None:
            payload["effects"] = {name: [c.as_dict() for c in cs] for name, cs in effects.items()}
        print_json(payload)
    else:
        unit = args.unit or ("mm" if args.paper else "m")
        print(f"model: {model_name}")
        print(comparison_table(checks, unit=unit, paper=paper_table3() if args.paper else None))
        if effects is not None:
            print()
            print("beyond the ideal model, one option at a time:")
            print(effects_table(effects))
    if args.tolerance is not None and not max(c.max_error for c in checks) <= args.tolerance:  # a NaN error fails too
        return 1
    return 0


def _run_nonlinear(args: argparse.Namespace) -> int:
    """--nonlinear: the load path and the tangent stiffness against the corotational FE model."""
    import numpy as np

    from ...fe.engine import opensees
    from ...fe.nonlinear import compare_nonlinear

    if args.paper or args.effects:
        raise InvalidInputError("--nonlinear runs at one pose: drop --paper and --effects")
    check_count(args.steps, "--steps", 1, 1000)
    opensees()
    wrench = parse_vector(args.wrench, 6, "--wrench")
    pose = None if args.pose is None else parse_pose(args.pose)
    mech = load_model(args)
    cfg = configuration_at(mech, pose)
    result = compare_nonlinear(cfg, wrench, args.steps)
    if args.json:
        payload: dict[str, Any] = result.as_dict()
        payload["units"] = "SI: m, N, N m, rad; errors as fractions"
        print_json(payload)
    else:
        print(f"model: {mech.name}: exact equilibrium against a corotational FE model, {args.steps} load steps")
        print("  lambda   |D| exact [m]   |D| FE [m]      relative error")
        for i, factor in enumerate(result.scales[1:], start=1):
            exact, fe = result.exact[i, :3], result.fe[i, :3]
            print(f"  {factor:6.3f}   {np.linalg.norm(exact):.6e}    {np.linalg.norm(fe):.6e}    {result.path_error[i - 1]:.3e}")
        print(f"tangent stiffness: |C_FE K_T - I|_max = {result.tangent_error:.3e} (C_FE by central differences of the FE model)")
    if args.tolerance is not None and not result.max_error <= args.tolerance:
        return 1
    return 0


def _run_gravity(args: argparse.Namespace) -> int:
    """--gravity: the Pinocchio gravity statics against an FE model with the legs' own weight."""
    import numpy as np

    from ...fe.engine import opensees
    from ...fe.gravity import compare_gravity

    if args.paper or args.effects:
        raise InvalidInputError("--gravity runs at one pose: drop --paper and --effects")
    given = parse_gravity(args.gravity)
    gravity = None if given is True else given  # compare_gravity's None is 9.81 m/s^2 along -z
    payload = parse_payload(args.payload, given)
    opensees()
    pose = None if args.pose is None else parse_pose(args.pose)
    mech = load_model(args)
    cfg = configuration_at(mech, pose)
    result = compare_gravity(cfg, gravity, payload)
    if args.json:
        payload_json: dict[str, Any] = result.as_dict()
        payload_json["units"] = "SI: m, N, N m; errors as fractions of force_scale"
        print_json(payload_json)
    else:
        a, f = result.analytic, result.fe
        print(f"model: {mech.name}: gravity statics (Pinocchio) against an OpenSees model with the legs' weight, linear static")
        print(f"  gravity {', '.join(f'{v:.4g}' for v in a.gravity)} m/s^2, moving mass {a.moving_mass:.4g} kg")
        print("  leg                    axial force at B [N]         actuator force [N]           transverse reaction [N]")
        print("                          analytic         FE          analytic         FE          analytic         FE")
        for i, limb in enumerate(mech.limbs):
            print(
                f"  {limb.name:<18} {a.limb_tensions[i]: .8e} {f.limb_tensions[i]: .8e} {a.actuator_forces[i]: .8e} "
                f"{f.actuator_forces[i]: .8e} {a.transverse_reactions[i]: .8e} {f.transverse_reactions[i]: .8e}"
            )
        print(
            f"  errors (of {result.scale:.4g} N): axial {result.tension_error:.2e}, actuator {result.actuator_error:.2e}, "
            f"joint reactions {result.reaction_error:.2e}, transverse {result.transverse_error:.2e}; "
            f"largest spin-restraint moment {float(np.max(f.spin_moments)):.2e} N m"
        )
    if args.tolerance is not None and not result.max_error <= args.tolerance:
        return 1
    return 0


def _run_modes(args: argparse.Namespace) -> int:
    """--modes: the natural frequencies against the FE modal analysis."""
    from ...fe.engine import opensees
    from ...fe.modal import compare_modes
    from ...payload import Payload

    if args.paper or args.effects:
        raise InvalidInputError("--modes runs at one pose: drop --paper and --effects")
    carried = None if args.payload is None else Payload.parse(args.payload)
    opensees()
    pose = None if args.pose is None else parse_pose(args.pose)
    mech = load_model(args)
    cfg = configuration_at(mech, pose)
    result = compare_modes(cfg, carried)
    if args.json:
        payload: dict[str, Any] = {"model": mech.name, "pose": cfg.pose.as_vector().tolist(), **result.as_dict()}
        payload["units"] = "Hz; errors as fractions"
        print_json(payload)
    else:
        print(f"model: {mech.name}: natural frequencies [Hz], analytic against OpenSees (eigen -fullGenLapack)")
        print("mode   massless legs: analytic       FE        error   |  with leg inertia: analytic       FE        error")
        for r in range(6):
            a0, f0, a1, f1 = result.massless_analytic[r], result.massless_fe[r], result.analytic[r], result.fe[r]
            print(f"{r + 1:>4}   {a0:24.8g} {f0:12.8g} {abs(f0 / a0 - 1):9.2e}   |  {a1:24.8g} {f1:12.8g} {abs(f1 / a1 - 1):9.2e}")
        bending = [f for f in result.leg_bending if f == f]
        if bending:
            print(f"legs' own first bending mode (uniform pinned-pinned rod of the leg's section): {min(bending):.4g} Hz and up; "
                  "both models take the legs as rigid in bending")  # fmt: skip
        if result.idle_modes:
            print(f"FE: {result.idle_modes} free leg spins (frequency ~0) dropped")
    worst = max(result.massless_error, result.error)
    if args.tolerance is not None and not worst <= args.tolerance:
        return 1
    return 0
