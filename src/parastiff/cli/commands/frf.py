"""``parastiff frf``: the 6 x 6 compliance FRF about the reference point, G(w) = (K - w^2 M + j w C)^-1."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..parsing import parse_payload, parse_pose, parse_sampling, parse_vector
from .common import add_model_argument, configuration_at, load_model

MAX_FREQUENCIES = 100_000


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("frf", help="compliance frequency response G(w) = (K - w^2 M + j w C)^-1 at a pose: JSON, CSV and Bode plots")
    add_model_argument(p)
    p.add_argument("--pose", default=None, help="x,y,z,roll,pitch,yaw [m, rad] (default: home)")
    p.add_argument(
        "--damping",
        default=None,
        help="every leg's axial damping [N s/m], one number or one a leg (default: the model's, 0 where it gives none)",
    )
    p.add_argument(
        "--modal-damping",
        default=None,
        metavar="ZETA",
        help="damping ratios added to the modes, one or six (ascending frequency): the structure's own damping beside the legs'",
    )
    p.add_argument("--freq", default="1:1000:200", help="F0:F1:N, N frequencies from F0 to F1 [Hz], logarithmic (default 1:1000:200)")
    p.add_argument("--payload", default=None, help="m,cx,cy,cz[,Ixx,Iyy,Izz,Ixy,Ixz,Iyz]: a payload [kg; m; kg m^2] (its mass)")
    p.add_argument("--json", action="store_true", help="print frequencies, compliance_re, compliance_im (N x 6 x 6, SI) and modes")
    p.add_argument("--out", default=None, metavar="PREFIX", help="write PREFIX.csv (the diagonal) and PREFIX.png (Bode plots)")
    p.add_argument(
        "--state-space",
        default=None,
        metavar="FILE",
        help="write A, B, C, D (.npz): inputs the actuator forces then the wrench, outputs the leg stretches then the displacement",
    )
    p.add_argument(
        "--fe",
        action="store_true",
        help="also check the FRF (legs massless) against modal superposition on OpenSees's eigenvectors of the same model",
    )
    p.set_defaults(handler=run)


def parse_frequencies(text: str) -> tuple[float, float, int]:
    """F0:F1:N -> (F0, F1, N); N from 1 to 100000, F0 <= F1 (both > 0: :func:`~parastiff.modes.frf.log_frequencies`)."""
    return parse_sampling(text, "--freq", ("F0", "F1", "N"), "1:1000:200", 1, MAX_FREQUENCIES)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...modes.frf import frequency_response, log_frequencies

    start, stop, count = parse_frequencies(args.freq)
    frequencies = log_frequencies(start, stop, count)
    damping = None
    if args.damping is not None:
        parts = str(args.damping).split(",")
        values = parse_vector(args.damping, len(parts), "--damping")
        damping = values[0] if len(parts) == 1 else values
    payload = parse_payload(args.payload, needs_gravity=False)  # its mass only
    pose = None if args.pose is None else parse_pose(args.pose)
    mech = load_model(args)
    cfg = configuration_at(mech, pose)
    modal = None
    if args.modal_damping is not None:
        parts = str(args.modal_damping).split(",")
        modal = parse_vector(args.modal_damping, len(parts), "--modal-damping")
    response = frequency_response(cfg, frequencies, damping, payload, modal_damping=modal)
    written: list[Path] = []
    if args.out:
        from ...workspace.frf_plot import save_frf

        shown = ", ".join(f"{c:g}" for c in response.leg_damping)
        title = f"{mech.name}: compliance FRF about P, legs' damping {shown} N s/m"
        written = save_frf(response, Path(args.out), title)
    if args.state_space:
        from ...modes.plant import state_space

        written.append(state_space(cfg, response).save(Path(args.state_space)))
    check = None
    if args.fe:
        from ...fe.frf import compare_frf

        check = compare_frf(cfg, frequencies, damping, payload)
    if args.json:
        out = response.as_dict()
        out["model"] = mech.name
        out["files"] = [str(p) for p in written]
        if check is not None:
            out["fe"] = {"max_relative_error": check.error, "legs": "massless"}
        print(json.dumps(out, allow_nan=False))
    else:
        shown = ", ".join(f"{c:g}" for c in response.leg_damping)
        print(f"model: {mech.name}; {count} frequencies from {start:g} to {stop:g} Hz; legs' damping {shown} N s/m")
        print("natural frequencies [Hz] and damping ratios:")
        for f, z in zip(response.natural_frequencies, response.damping_ratios, strict=True):
            print(f"  {f:12.6g}   zeta = {z:.4g}")
        for path in written:
            print(f"wrote {path}")
        if check is not None:
            print(f"FE check (legs massless, modal superposition on OpenSees's eigenvectors): max relative difference {check.error:.2e}")
    return 0
