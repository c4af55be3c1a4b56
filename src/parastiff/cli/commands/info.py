"""``parastiff info``: limbs, types, joints and mobility of a model."""

from __future__ import annotations

import argparse
import math

from .common import add_model_argument, load_model, print_json


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("info", help="limbs, limb types, joints and mobility of a model")
    add_model_argument(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(handler=run)


ROUNDING_MISS = 1e-12
"""[m] axes that miss each other by less (a picometre: the rounding of the file's numbers) are said to meet."""


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    mech = load_model(args)
    info = mech.info()
    if args.json:
        print_json(info)
        return 0
    print(f"model: {info['name']} ({info['source']})")
    print(
        f"layout: platform {'on a floating joint' if info['layout'] == 'floating' else 'carried by a limb'}; mobility: {info['mobility']} DOF"
    )
    pose = info["home_pose"]
    print(
        f"home pose: x, y, z = {pose[0]:.6g}, {pose[1]:.6g}, {pose[2]:.6g} m; roll, pitch, yaw = {pose[3]:.6g}, {pose[4]:.6g}, {pose[5]:.6g} rad"
    )
    for limb in info["limbs"]:
        joints = ", ".join(f"{j['name']}[{j['role']}{'*' if j['actuated'] else ''}]" for j in limb["joints"])
        if limb["general"]:
            low, high = limb["actuator_range"] or (None, None)
            stroke = "no actuated joint" if low is None else f"actuated joint {low:.4g} to {high:.4g}"
        else:
            stroke = "fixed length" if limb["stroke"] is None else f"stroke {limb['stroke'][0]:.4g}-{limb['stroke'][1]:.4g} m"
        closure = f"closure {limb['closure']}" if limb["closure"] else "carries the platform"
        print(f"  {limb['name']:<8} {limb['type']:<4} home length {limb['home_length']:.4g} m, {stroke}, {closure}: {joints}")
    print("  (* = actuated joint; roles: U universal, S spherical, P prismatic, R revolute, 2R/3R revolutes whose axes miss each other)")
    general = [limb for limb in info["limbs"] if limb["general"]]
    if general:
        worst = max(general, key=lambda limb: limb["axis_miss"] if math.isfinite(limb["axis_miss"]) else -1.0)
        print(
            f"general legs: {len(general)} of {len(info['limbs'])} limbs ({', '.join(sorted({limb['type'] for limb in general}))}) "
            f"analysed exactly from their joint twists (largest axis miss: {worst['name']}, {worst['axis_miss']:.3g} m, "
            f"beyond the tolerance {worst['axis_tolerance']:.3g} m)"
        )
    misses = [limb for limb in info["limbs"] if not limb["general"] and limb["axis_miss"] > ROUNDING_MISS]
    if misses:
        worst = max(misses, key=lambda limb: limb["axis_miss"])
        print(
            f"joint axes: in {len(misses)} of {len(info['limbs'])} limbs the revolute axes of a U or S joint miss each other "
            f"(most: {worst['name']}, {worst['axis_miss']:.3g} m, within the tolerance {worst['axis_tolerance']:.3g} m): "
            "analysed as ideal joints"
        )
    if info["home_outside_strokes"]:
        names = info["home_outside_strokes"]
        print(
            f"home pose: outside the strokes of {', '.join(names[:4])}{f' and {len(names) - 4} more' if len(names) > 4 else ''} "
            "(their slides' limits exclude the zero configuration): analyse at a --pose inside them"
        )
    if info["singular_design"]:
        print(f"design: singular everywhere: {info['singular_design_message']}")
    return 0
