"""``parastiff check``: the model doctor. Every problem of a description in one run, and a sidecar skeleton.

Exit status 0 when the file loads, 1 when problems were found, 2 when the input
cannot be read at all.
"""

from __future__ import annotations

import argparse

from .common import add_package_dir_argument, add_xacro_argument, print_json, xacro_arguments

EXIT_PROBLEMS = 1


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("check", help="report every problem of a robot description and print a sidecar skeleton")
    p.add_argument("file", help="a URDF, xacro, SDF or MJCF file")
    p.add_argument("--sidecar", default=None, help="TOML file with closures, limbs and platform (default: <stem>.parastiff.toml beside it)")
    add_package_dir_argument(p)
    add_xacro_argument(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...importing.doctor import diagnose

    report = diagnose(args.file, sidecar=args.sidecar, package_dirs=tuple(args.package_dir), xacro_args=xacro_arguments(args))
    if args.json:
        print_json(
            {
                "file": report.source,
                "loads": report.loads,
                "findings": [{"severity": f.severity, "where": f.where, "message": f.message} for f in report.findings],
                "platform_candidate": report.platform_candidate,
                "legs": [{"end_link": leg.end_link, "joints": list(leg.joints), "groups": leg.groups} for leg in report.legs],
                "sidecar_skeleton": report.skeleton,
            }
        )
        return 0 if report.loads else EXIT_PROBLEMS
    print(f"{report.source}: {len(report.legs)} leg chains; platform link: {report.platform_candidate or 'none found (create one)'}")
    for finding in report.findings:
        print(f"  {finding.severity}: {finding.where}: {finding.message}")
    if report.skeleton is not None:
        print("\nA sidecar to start from (save it as <stem>.parastiff.toml beside the file):\n")
        print(report.skeleton)
    print(f"\n{'loads' if report.loads else f'does not load: {len(report.problems)} problem(s)'}")
    return 0 if report.loads else EXIT_PROBLEMS
