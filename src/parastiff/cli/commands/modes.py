"""``parastiff modes``: the six natural frequencies and mode shapes of the platform on its legs at one pose."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from ..parsing import parse_gravity, parse_payload, parse_pose
from .common import add_gravity_payload_arguments, add_model_argument, add_pose_argument, configuration_at, load_model, print_json

if TYPE_CHECKING:
    from ... import Configuration
    from ...modes.pose import ModesResult


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "modes",
        help="natural frequencies [Hz], mode shapes, effective masses and the legs' share of each mode at a pose",
        description="Undamped modes K phi = w^2 M_x phi of the platform on its elastic legs: M_x from the model's inertials "
        "(platform, payload, every leg link), K the stiffness (the symmetric part of the loaded K_T with --gravity). "
        "--payload adds its mass; it weighs only with --gravity.",
    )
    add_model_argument(p)
    add_pose_argument(p)
    add_gravity_payload_arguments(p)
    p.add_argument("--json", action="store_true", help="print one JSON object (frequencies, mode_shapes, effective_masses, ...)")
    p.set_defaults(handler=run)


def modes_of(cfg: Configuration, args: argparse.Namespace) -> ModesResult:
    """The modes the options ask for (--payload, --gravity) at ``cfg``."""
    gravity = parse_gravity(args.gravity)
    return cfg.modes(payload=parse_payload(args.payload, gravity, needs_gravity=False), gravity=gravity)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    pose = None if args.pose is None else parse_pose(args.pose)
    mech = load_model(args)
    cfg = configuration_at(mech, pose)
    modes = modes_of(cfg, args)
    if args.json:
        payload = {"model": mech.name, "pose": cfg.pose.as_vector().tolist(), **modes.as_dict()}
        print_json(payload)
        return 0
    print(modes_report(mech.name, cfg, modes))
    return 0


def modes_report(name: str, cfg: Configuration, modes: ModesResult) -> str:
    """The table of the six modes and what the mass moves with."""
    modal, mass = modes.modal, modes.mass
    pose = cfg.pose.as_vector()
    lines = [
        f"model: {name}; pose x, y, z = {pose[0]:.6g}, {pose[1]:.6g}, {pose[2]:.6g} m; roll, pitch, yaw = "
        f"{pose[3]:.6g}, {pose[4]:.6g}, {pose[5]:.6g} rad",
        f"K: {'symmetric part of the loaded tangent stiffness K_T' if modes.loaded else 'the stiffness matrix (no preload)'}; "
        f"M_x: platform {mass.platform_mass:.4g} kg (with payload), legs {mass.leg_mass:.4g} kg"
        + (f", {mass.idle_freedoms} idle freedoms condensed" if mass.idle_freedoms else ""),
        "",
        "mode  frequency [Hz]  shape (dx dy dz [m]; droll dpitch dyaw [rad]) per sqrt(kg)   dominant motion",
    ]
    for r in range(6):
        shape = " ".join(f"{v: .3e}" for v in modal.mode_shapes[r])
        lines.append(f"{r + 1:>4}  {modal.frequencies[r]:14.6g}  {shape}   {modal.dominant_motions[r]}")
    lines += ["", "effective modal mass (x y z [kg]; roll pitch yaw [kg m^2]):"]
    for r in range(6):
        lines.append(f"{r + 1:>4}  " + " ".join(f"{v: .4e}" for v in modal.effective_masses[r]))
    lines += ["", "share of each leg in each mode's strain energy [%]:", "      " + " ".join(f"{n:>8}" for n in modal.limb_names)]
    for r in range(6):
        lines.append(f"{r + 1:>4}  " + " ".join(f"{100 * v:8.2f}" for v in modal.leg_energy[r]))
    lines += ["", "what the legs' mass moves with [kg]: turning about the base joint / sliding with the platform joint"]
    for limb in mass.limbs:
        note = " (constant length: the stretch is a massless virtual coordinate)" if limb.virtual_stretch else ""
        lines.append(f"  {limb.name:<12} {limb.turning:9.4g} / {limb.sliding:9.4g}{note}")
    return "\n".join(lines)
