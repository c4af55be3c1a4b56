"""``parastiff view``: the mechanism, its limb forces and its deflection in Meshcat.

Live (default): starts a Meshcat server, draws the scene, prints the URL and waits
for Ctrl-C (or ``--duration`` seconds); the server is stopped on the way out,
also on Ctrl-C, SIGTERM or an error, and goes with this process when it is
killed. The page listens on 127.0.0.1 unless ``--host`` names another address. ``--static out.html`` writes one
self-contained page instead. ``--sweep END`` animates the poses from ``--pose`` to
END (or the poses listed in a file). ``--mode N`` animates the N-th natural mode
(one period, exaggerated; the scale is printed). A mesh that is not found (``--package-dir``
adds folders to look in) is drawn as primitives, with one warning line on stderr.
"""

from __future__ import annotations

import argparse
import contextlib
import signal
import sys
import time
import warnings
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from ...errors import InvalidInputError, ParastiffWarning, SingularConfigurationError
from ..parsing import parse_pose, parse_vector
from .common import DEFAULT_WRENCH, add_gravity_payload_arguments, add_model_argument, add_pose_wrench_arguments, load_model

DEFAULT_FRAMES = 30
MODE_REPETITIONS = 1000
"""How many periods a mode's animation plays."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("view", help="show the pose, limb forces and deflection in a browser (Meshcat)")
    add_model_argument(p)
    add_pose_wrench_arguments(p)
    p.add_argument("--static", metavar="OUT.html", default=None, help="write one self-contained HTML file instead of serving a live page")
    p.add_argument("--open", action="store_true", help="open the live page in the default browser")
    p.add_argument(
        "--sweep",
        metavar="END",
        default=None,
        help="animate a path of poses: an end pose (same form as --pose; the path runs from --pose to it) or a file with one pose per line",
    )
    p.add_argument(
        "--mode",
        type=int,
        default=None,
        metavar="N",
        help="animate natural mode N (1 = lowest frequency; see parastiff modes), one period, exaggerated (the scale is printed)",
    )
    p.add_argument(
        "--mode-amplitude",
        type=float,
        default=None,
        metavar="M",
        help="largest platform-joint displacement drawn for --mode [m] (default: a tenth of the platform radius)",
    )
    add_gravity_payload_arguments(p)
    p.add_argument(
        "--frames",
        type=int,
        default=DEFAULT_FRAMES,
        help=f"frames of a sweep from --pose to END, or of a mode's period (default {DEFAULT_FRAMES})",
    )
    p.add_argument("--fps", type=float, default=10.0, help="frames per second of a sweep (default 10)")
    p.add_argument(
        "--force-scale", type=float, default=None, help="arrow length per newton [m/N] (default: the largest limb force half a limb long)"
    )
    p.add_argument(
        "--deflection-scale", type=float, default=None, help="magnification of the ghost's deflection (default: chosen and printed)"
    )
    p.add_argument("--no-ghost", action="store_true", help="do not draw the deflected platform")
    p.add_argument(
        "--color-by",
        choices=("force", "energy"),
        default="force",
        help="limb colours: axial force (red tension, blue compression; default) or share of the strain energy (the weak link amber)",
    )
    p.add_argument(
        "--host",
        default=None,
        help="address the live page listens on (default 127.0.0.1: this machine only; not used with --static). Any other address, e.g. 0.0.0.0 for "
        "every interface, is your explicit choice to serve the page, without authentication, to whoever can reach it",
    )
    p.add_argument("--duration", type=float, default=None, help="serve the live page for this many seconds, then stop (default: Ctrl-C)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...viewer import (
        SceneOptions,
        ViewerSession,
        VisualModel,
        build_scene,
        build_sweep,
        show,
        show_sweep,
        write_static_html,
        write_static_sweep,
    )
    from ...viewer.hosts import LOOPBACK, check_host, is_loopback

    if args.duration is not None and not args.duration >= 0:
        raise InvalidInputError(f"--duration must be >= 0 seconds, got {args.duration}")
    host = LOOPBACK if args.host is None else args.host
    if args.static is None:
        check_host(host, "--host")  # before the model is loaded: a bad address fails fast
    wrench = parse_vector(args.wrench, 6, "--wrench")
    options = SceneOptions(
        force_scale=args.force_scale, deflection_scale=args.deflection_scale, ghost=not args.no_ghost, color_by=args.color_by
    )
    mech = load_model(args)
    start: Any = mech.home_pose.as_vector() if args.pose is None else parse_pose(args.pose)
    visuals = VisualModel(mech, package_dirs=args.package_dir)  # once: its warning (missing meshes) is printed once

    if args.mode is not None and args.sweep is not None:
        raise InvalidInputError("--mode and --sweep both animate: give one of them")
    if args.mode is not None:
        from dataclasses import replace

        from ...viewer.mode_animation import build_mode_animation
        from .modes import modes_of

        options = replace(options, ghost=False)  # the ghost's static deflection means nothing in a mode's swing
        if args.wrench == DEFAULT_WRENCH:  # no load asked for: the legs drawn unloaded, no arrows
            wrench = wrench * 0.0
        cfg = mech.at(start)
        animation = build_mode_animation(
            cfg,
            modes_of(cfg, args),
            args.mode,
            wrench,
            options,
            amplitude=args.mode_amplitude,
            frames=args.frames,
            fps=args.fps,
            visuals=visuals,
        )
        sweep = animation.sweep
        legend = sweep.scenes[0].legend()
        summary = f"{mech.name}: {animation.caption()}"
    elif args.sweep is not None:
        poses = sweep_poses(start, args.sweep, args.frames)
        sweep = build_sweep(mech, poses, wrench, options, fps=args.fps, visuals=visuals)
        legend = sweep.scenes[0].legend()
        summary = f"{mech.name}: sweep of {len(poses)} poses at {args.fps:g} fps"
    else:
        cfg = mech.at(start)
        try:
            result = cfg.analyze(wrench)
        except SingularConfigurationError as exc:  # draw it anyway, so that the user can see why
            warnings.warn(f"{exc}; drawn without its load", ParastiffWarning, stacklevel=1)
            result = cfg.unloaded_result()
        legend = build_scene(cfg, result, options, visuals).legend()
        summary = f"{mech.name} at pose {', '.join(f'{v + 0.0:.6g}' for v in cfg.pose.as_vector())} [m, rad]"

    if args.static is not None:
        out = Path(args.static)
        if args.mode is not None:
            write_static_sweep(out, sweep, repetitions=MODE_REPETITIONS, caption=summary)
        elif args.sweep is not None:
            write_static_sweep(out, sweep)
        else:
            write_static_html(out, cfg, result, options, visuals=visuals)
        print(f"{summary}\n{legend}\nwrote {out}")
        return 0

    if not is_loopback(host):
        sys.stderr.write(f"parastiff: warning: the live page listens on {host}, reachable from other machines without authentication\n")
    with _stop_on_signals(), ViewerSession(host=host) as session:
        if args.sweep is not None or args.mode is not None:
            show_sweep(sweep, viewer=session, repetitions=MODE_REPETITIONS if args.mode is not None else 1)
        else:
            show(cfg, result, viewer=session, options=options, visuals=visuals)
        print(f"{summary}\n{legend}")
        print(f"open {session.url}  (Meshcat server pid {session.process.pid} on {host}; Ctrl-C stops it)", flush=True)
        if args.open:
            import webbrowser

            webbrowser.open(session.url, new=2)
        _wait(session, args.duration)
    return 0


def sweep_poses(start: Any, end_text: str, frames: int) -> list[Any]:
    """The poses of ``--sweep``: from ``start`` to the pose ``end_text`` in ``frames`` steps, or the lines of a file."""
    from ...viewer import interpolate_poses

    path = Path(end_text)
    if path.is_file():
        lines = [line.split("#")[0].strip() for line in path.read_text(encoding="utf-8").splitlines()]
        poses = [parse_pose(line) for line in lines if line]
        if len(poses) < 2:
            raise InvalidInputError(f"--sweep {path}: needs at least 2 poses, one per line, found {len(poses)}")
        return poses
    if frames < 2:
        raise InvalidInputError(f"--frames must be at least 2, got {frames}")
    end = parse_pose(end_text)
    if isinstance(start, Mapping) != isinstance(end, Mapping) or (isinstance(end, Mapping) and set(start) != set(end)):
        raise InvalidInputError("--sweep: give the end pose in the same form as --pose (six numbers, or the same name=value coordinates)")
    return list(interpolate_poses(start, end, frames))


def _wait(session: Any, duration: float | None) -> None:
    deadline = None if duration is None else time.monotonic() + duration
    while deadline is None or time.monotonic() < deadline:
        if not session.running:
            sys.stderr.write("parastiff: the Meshcat server stopped\n")
            return
        time.sleep(0.2 if deadline is None else max(0.0, min(0.2, deadline - time.monotonic())))


@contextlib.contextmanager
def _stop_on_signals() -> Iterator[None]:
    """Turn SIGINT and SIGTERM into KeyboardInterrupt while serving, so that the server is stopped on the way out.

    SIGINT too: a process started with SIGINT ignored (a background job of a shell without job
    control, ``nohup``) keeps it ignored, and Python then installs no KeyboardInterrupt for it;
    the inspector's event loop takes both signals the same way.
    """

    def interrupt(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    try:
        previous = {sig: signal.signal(sig, interrupt) for sig in (signal.SIGINT, signal.SIGTERM)}
    except ValueError:  # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
