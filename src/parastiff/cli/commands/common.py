"""Options shared by several subcommands; the JSON output is :func:`parastiff.reports.jsonout.print_json`.

Every option is declared here once. Options that take numbers use
:class:`~parastiff.cli.argparser.NumbersOption`, so their value may start with a
minus (``--pose -0.01,0,0.43,0,0,0``).
"""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, Any

from ... import conventions
from ...model.builtin import DEFAULT_MODEL
from ...reports.jsonout import print_json
from ..argparser import NumbersOption
from ..parsing import GRAVITY_ALONE

if TYPE_CHECKING:
    from ...kinematics import Configuration, Mechanism

DEFAULT_WRENCH = ",".join(f"{v:g}" for v in conventions.DEFAULT_WRENCH)  # "0,0,-1,0,0,0"
"""The wrench of every subcommand unless --wrench is given: 1 N downwards [N, N m]."""

POSE_HELP = (
    "x,y,z,roll,pitch,yaw [m, rad; pi/9 accepted], or name=value,... for a mechanism with fewer DOF "
    "(default: the model's home pose, Table 2 pose 1 for paper_6sps)"
)


def add_model_argument(parser: argparse.ArgumentParser) -> None:
    """Positional MODEL: a built-in name or a description file (URDF, xacro, SDF, MJCF)."""
    parser.add_argument(
        "model",
        nargs="?",
        default=DEFAULT_MODEL,
        help=f"built-in model name, or a URDF, xacro, SDF or MJCF file (default: {DEFAULT_MODEL})",
    )
    parser.add_argument("--sidecar", default=None, help="TOML file with closures, limbs and platform for a description without them")
    add_package_dir_argument(parser)
    add_xacro_argument(parser)


def add_xacro_argument(parser: argparse.ArgumentParser) -> None:
    """--xacro-arg NAME:=VALUE (repeatable): a xacro file's arguments."""
    parser.add_argument(
        "--xacro-arg",
        metavar="NAME:=VALUE",
        action="append",
        type=xacro_argument,
        default=[],
        help="an argument of a .xacro model, as on xacro's command line (repeatable)",
    )


def xacro_argument(text: str) -> tuple[str, str]:
    """NAME:=VALUE as (NAME, VALUE); argparse reports the ValueError as a bad --xacro-arg."""
    name, sep, value = text.partition(":=")
    if not sep or not name.strip().isidentifier():
        raise argparse.ArgumentTypeError(f"expected NAME:=VALUE, got {text[:80]!r}")
    return name.strip(), value


def xacro_arguments(args: argparse.Namespace) -> dict[str, str] | None:
    """The --xacro-arg values of a parsed command line (the last of a name repeated), None without any."""
    pairs = getattr(args, "xacro_arg", None) or []
    return dict(pairs) or None


def configuration_at(mech: Mechanism, pose: Any) -> Configuration:
    """``mech.at(pose)``, or at the model's home pose when ``pose`` is None: then a refusal says so and asks for --pose.

    Raises:
        UnreachablePoseError: the pose cannot be reached (for the home pose, with the hint).

    """
    from ...errors import UnreachablePoseError

    if pose is not None:
        return mech.at(pose)
    try:
        return mech.at(mech.home_pose)
    except UnreachablePoseError as exc:
        raise UnreachablePoseError(
            f"{exc}; that is the model's home pose (its zero configuration): give a pose inside the strokes with --pose",
            limb=exc.limb,
            length=exc.length,
            stroke=exc.stroke,
        ) from exc


def load_model(args: argparse.Namespace) -> Mechanism:
    """The mechanism a command's MODEL, --sidecar, --package-dir and --xacro-arg name."""
    from ... import load

    return load(args.model, sidecar=args.sidecar, package_dirs=args.package_dir, xacro_args=xacro_arguments(args))


def add_package_dir_argument(parser: argparse.ArgumentParser) -> None:
    """--package-dir DIR (repeatable): where the packages of ``package://`` files are looked for."""
    parser.add_argument(
        "--package-dir",
        metavar="DIR",
        action="append",
        default=[],
        help="folder holding the packages that package://NAME/... files name (a folder NAME/, or one whose package.xml names NAME); "
        "repeatable; searched before ROS_PACKAGE_PATH and the folders above the URDF",
    )


def add_pose_argument(parser: argparse.ArgumentParser, help_text: str = POSE_HELP) -> None:
    """--pose [m, rad]."""
    parser.add_argument("--pose", action=NumbersOption, default=None, help=help_text)


def add_wrench_argument(parser: argparse.ArgumentParser) -> None:
    """--wrench [N, N m]."""
    parser.add_argument(
        "--wrench",
        action=NumbersOption,
        default=DEFAULT_WRENCH,
        help=f"fx,fy,fz,mx,my,mz [N, N m] at the platform reference point (default: {DEFAULT_WRENCH})",
    )


def add_load_arguments(parser: argparse.ArgumentParser) -> None:
    """--gravity [GX,GY,GZ], --payload, --nonlinear."""
    add_gravity_payload_arguments(parser)
    parser.add_argument(
        "--nonlinear",
        action="store_true",
        help="solve the exact equilibrium with the actuators locked: nonlinear deflection and tangent stiffness K_T",
    )


def add_gravity_payload_arguments(parser: argparse.ArgumentParser) -> None:
    """--gravity [GX,GY,GZ] and --payload."""
    parser.add_argument(
        "--gravity",
        action=NumbersOption,
        nargs="?",
        const=GRAVITY_ALONE,
        default=None,
        metavar="GX,GY,GZ",
        help="apply gravity [m/s^2, base axes] (alone: 9.81 along -z); adds the static load, the sag, K_T and the exact equilibrium",
    )
    parser.add_argument(
        "--payload",
        action=NumbersOption,
        default=None,
        help="m,cx,cy,cz[,Ixx,Iyy,Izz,Ixy,Ixz,Iyz]: a payload [kg; m in the platform frame; kg m^2 about its centre of mass]",
    )


def add_pose_wrench_arguments(parser: argparse.ArgumentParser) -> None:
    """--pose and --wrench."""
    add_pose_argument(parser)
    add_wrench_argument(parser)


__all__ = [
    "DEFAULT_WRENCH",
    "POSE_HELP",
    "add_gravity_payload_arguments",
    "add_load_arguments",
    "add_model_argument",
    "add_xacro_argument",
    "configuration_at",
    "load_model",
    "xacro_arguments",
    "add_package_dir_argument",
    "add_pose_argument",
    "add_pose_wrench_arguments",
    "add_wrench_argument",
    "print_json",
]
