"""Options shared by several subcommands."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from ...builtin import DEFAULT_MODEL


def add_model_argument(parser: argparse.ArgumentParser) -> None:
    """Positional MODEL: a built-in name or a URDF path."""
    parser.add_argument("model", nargs="?", default=DEFAULT_MODEL, help=f"built-in model name or URDF path (default: {DEFAULT_MODEL})")
    parser.add_argument("--sidecar", default=None, help="TOML file with closures, limbs and platform for a URDF without them")


def add_pose_wrench_arguments(parser: argparse.ArgumentParser) -> None:
    """--pose and --wrench."""
    parser.add_argument(
        "--pose",
        default=None,
        help="x,y,z,roll,pitch,yaw [m, rad; pi/9 accepted], or name=value,... for a mechanism with fewer DOF "
        "(default: the model's home pose, Table 2 pose 1 for paper_6sps)",
    )
    parser.add_argument(
        "--wrench", default="0,0,-1,0,0,0", help="fx,fy,fz,mx,my,mz [N, N m] at the platform reference point (default: 0,0,-1,0,0,0)"
    )


def print_json(payload: dict[str, Any]) -> None:
    """One JSON object on stdout."""
    json.dump(payload, sys.stdout, indent=2)
    sys.stdout.write("\n")
