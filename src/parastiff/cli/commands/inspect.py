"""``parastiff inspect``: the interactive stiffness inspector, a page and its JSON API on one port.

Loads the model, starts a Meshcat server on 127.0.0.1, prints the page's URL and
serves until Ctrl-C or SIGTERM (or ``--duration`` seconds; with ``--open``, also
until the page it opened is gone). Both servers stop on the way out, and the
Meshcat server goes with this process when it is killed.
"""

from __future__ import annotations

import argparse
import sys

from ...errors import InvalidInputError
from ..parsing import check_count, parse_pose, parse_vector
from .common import add_model_argument, add_pose_argument, add_wrench_argument, load_model

POSE_HELP = "initial pose x,y,z,roll,pitch,yaw [m, rad; pi/9 accepted] (default: the model's home pose); the page's URL carries it after"


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("inspect", help="interactive stiffness inspector in the browser: sliders, live results, VWI map")
    add_model_argument(p)
    add_pose_argument(p, POSE_HELP)
    add_wrench_argument(p)
    p.add_argument(
        "--port", type=int, default=None, help="port of the page and its API (default 8765, or the next free one; 0: any free port)"
    )
    p.add_argument(
        "--host",
        default=None,
        help="address the page listens on (default 127.0.0.1: this machine only). Any other address, e.g. 0.0.0.0, serves the page "
        "and its API, without authentication, to whoever can reach it; Meshcat's own server stays on 127.0.0.1",
    )
    p.add_argument("--open", action="store_true", help="open the page in the default browser, and stop when that page is gone")
    p.add_argument("--duration", type=float, default=None, help="serve for this many seconds, then stop (default: until Ctrl-C)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...inspector import Inspector
    from ...inspector.server import serve
    from ...viewer import ViewerSession, VisualModel
    from ...viewer.hosts import LOOPBACK, check_host, is_loopback

    if args.duration is not None and not args.duration >= 0:
        raise InvalidInputError(f"--duration must be >= 0 seconds, got {args.duration}")
    if args.port is not None:
        check_count(args.port, "--port", 0, 65535)
    host = LOOPBACK if args.host is None else args.host
    check_host(host, "--host")
    wrench = parse_vector(args.wrench, 6, "--wrench")
    mech = load_model(args)
    pose = None
    if args.pose is not None:
        given = parse_pose(args.pose)
        pose = mech.at(given).pose.as_vector()  # a bad initial pose fails here, in one line
    inspector = Inspector(mech, str(args.model))
    visuals = VisualModel(mech, package_dirs=args.package_dir)
    if not is_loopback(host):
        sys.stderr.write(f"parastiff: warning: the inspector listens on {host}, reachable from other machines without authentication\n")
    from .view import _stop_on_signals

    with _stop_on_signals(), ViewerSession() as session:
        why = serve(
            inspector,
            session,
            visuals,
            host=host,
            port=args.port,
            pose=pose,
            wrench=wrench,
            open_browser=args.open,
            duration=args.duration,
            announce=lambda line: print(line, flush=True),
        )
    print(f"stopped: {why}", flush=True)
    return 0
