"""``parastiff analyze``: stiffness, deflection, limb forces and VWI at one pose."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from ..argparser import NumbersOption
from ..parsing import parse_about, parse_pose, parse_vector
from .common import add_load_arguments, add_model_argument, add_pose_wrench_arguments, configuration_at, load_model, print_json

ABOUT_HELP = (
    "x,y,z [m] in the platform frame, or a link's name: K, D and the wrench are about that point (default: the platform reference point)"
)

if TYPE_CHECKING:
    pass


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("analyze", help="stiffness matrix, deflection, limb forces, strain energy and VWI at a pose")
    add_model_argument(p)
    add_pose_wrench_arguments(p)
    p.add_argument("--json", action="store_true", help="print one JSON object (always SI units)")
    p.add_argument("--about", action=NumbersOption, default=None, help=ABOUT_HELP)
    p.add_argument(
        "--unit", choices=("m", "mm", "um"), default="m", help="display unit of length of the text report (um: N/um beside SI; default m)"
    )
    p.add_argument(
        "--breakdown",
        action="store_true",
        help="also print every leg component's share of the strain energy, largest first (the weak link); --json always carries it",
    )
    add_load_arguments(p)
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...reports.analysis import analysis_payload
    from ..loads import loaded_analysis, loads_report
    from ..report import breakdown_report, stiffness_report

    wrench = parse_vector(args.wrench, 6, "--wrench")
    pose = None if args.pose is None else parse_pose(args.pose)
    about = parse_about(args.about)
    mech = load_model(args)
    cfg = configuration_at(mech, pose)
    point = cfg.reference(about, "--about")
    result = cfg.analyze(wrench, about=None if about is None else point)
    loaded = loaded_analysis(cfg, wrench, args, None if about is None else point)
    if args.json:
        print_json(analysis_payload(mech.name, cfg, result, point, loaded))
    else:
        print(stiffness_report(mech.name, cfg.pose, result, unit=args.unit, point=point))
        if loaded is not None:
            print(loads_report(loaded, unit=args.unit))
        if args.breakdown:
            print()
            print(breakdown_report(result))
    return 0
