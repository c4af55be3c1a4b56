"""Every analysis of every built-in model at random poses, saved to one .npz, and two such files compared.

A move or rename of modules must not change a result. Run ``dump`` on the tree before
the change and on the tree after it, on the same machine, then ``compare``:

    python scripts/result_snapshot.py dump before.npz      # with PYTHONPATH=<old tree>/src
    python scripts/result_snapshot.py dump after.npz
    python scripts/result_snapshot.py compare before.npz after.npz

It uses the public API only (``parastiff.load``, ``Mechanism.at``, ``Configuration.analyze``,
``analyze_loaded``, ``modes``, ``Mechanism.analyze_many``, ``analyze_many_loaded``,
``frequencies_many``), so the same script runs on either tree.

Tolerances (the issue's rule): K and limb forces within 1e-15 relative to the largest
entry; everything else (D, VWI, K_T, frequencies, batch outputs) within 1e-15 times
the condition number of K at that pose, since a merged kernel may sum in another
order. NaN must stay NaN at the same places, status codes must be equal.
"""

from __future__ import annotations

import sys
import warnings

import numpy as np

POSES_PER_MODEL = 4
SEED = 20261223
WRENCH = np.array([3.0, -2.0, -40.0, 0.5, -0.3, 0.2])
EPS = 1e-15


def _poses(mech, rng: np.random.Generator) -> np.ndarray:
    home = np.asarray(mech.home_pose.as_vector(), dtype=float)
    offsets = rng.uniform(-1.0, 1.0, size=(POSES_PER_MODEL, 6)) * np.array([0.004, 0.004, 0.004, 0.02, 0.02, 0.02])
    return home + offsets


def dump(path: str) -> None:
    import parastiff

    warnings.simplefilter("ignore")
    rng = np.random.default_rng(SEED)
    out: dict[str, np.ndarray] = {}
    for name in parastiff.builtin_names():
        mech = parastiff.load(name)
        poses = _poses(mech, rng)
        for i, pose in enumerate(poses):
            key = f"{name}/{i}"
            try:
                solved = mech.batch_geometry.solved_by_default or ()
                cfg = mech.at({c: float(v) for c, v in zip(("x", "y", "z", "roll", "pitch", "yaw"), pose, strict=True) if c not in solved})
                res = cfg.analyze(WRENCH)
            except parastiff.ParastiffError as exc:
                out[f"{key}/error"] = np.array(type(exc).__name__)
                continue
            out[f"{key}/K"] = np.asarray(res.stiffness_matrix)
            out[f"{key}/forces"] = np.array([limb.force for limb in res.limbs])
            out[f"{key}/D"] = np.asarray(res.deflection)
            out[f"{key}/vwi"] = np.array(res.vwi)
            out[f"{key}/cond"] = np.array(np.linalg.cond(np.asarray(res.stiffness_matrix)))
            for what, call in (
                ("loaded", lambda cfg=cfg: cfg.analyze_loaded(WRENCH, gravity=True)),
                ("modes", lambda cfg=cfg: cfg.modes()),
            ):
                try:
                    value = call()
                except parastiff.ParastiffError as exc:
                    out[f"{key}/{what}/error"] = np.array(type(exc).__name__)
                    continue
                if what == "loaded":
                    out[f"{key}/loaded/KT"] = np.asarray(value.tangent_stiffness)
                    out[f"{key}/loaded/forces"] = np.asarray(value.forces_total)
                    out[f"{key}/loaded/D"] = np.asarray(value.nonlinear_deflection)
                else:
                    out[f"{key}/modes/f"] = np.asarray(value.frequencies)
        for what, call in (
            ("many", lambda mech=mech, poses=poses: mech.analyze_many(poses, WRENCH, stiffness=True)),
            ("many_loaded", lambda mech=mech, poses=poses: mech.analyze_many_loaded(poses, WRENCH, stiffness=True)),
            ("many_modes", lambda mech=mech, poses=poses: mech.frequencies_many(poses)),
        ):
            try:
                value = call()
            except parastiff.ParastiffError as exc:
                out[f"{name}/{what}/error"] = np.array(type(exc).__name__)
                continue
            for field in (
                "status",
                "deflection",
                "vwi",
                "stiffness_matrix",
                "tangent_stiffness",
                "forces",
                "safety_factors",
                "frequencies",
            ):
                if hasattr(value, field) and getattr(value, field) is not None:
                    out[f"{name}/{what}/{field}"] = np.asarray(getattr(value, field))
    np.savez(path, **out)
    print(f"{path}: {len(out)} arrays from {len(parastiff.builtin_names())} models")


def _condition(before, key: str) -> float:
    parts = key.split("/")
    cond_key = f"{parts[0]}/{parts[1]}/cond"
    if cond_key in before:
        return float(before[cond_key])
    conds = [float(before[k]) for k in before.files if k.startswith(parts[0] + "/") and k.endswith("/cond")]
    return max(conds) if conds else 1.0


def compare(first: str, second: str) -> int:
    before, after = np.load(first), np.load(second)
    problems = []
    if set(before.files) != set(after.files):
        problems.append(
            f"keys differ: only before {sorted(set(before.files) - set(after.files))[:5]}, only after {sorted(set(after.files) - set(before.files))[:5]}"
        )
    worst = 0.0
    for key in sorted(set(before.files) & set(after.files)):
        a, b = before[key], after[key]
        if a.dtype.kind in "US" or key.endswith("status"):
            if not np.array_equal(a, b):
                problems.append(f"{key}: {a} != {b}")
            continue
        if a.shape != b.shape or not np.array_equal(np.isnan(a), np.isnan(b)):
            problems.append(f"{key}: shapes or NaN positions differ")
            continue
        finite = np.isfinite(a)
        if not np.array_equal(finite, np.isfinite(b)) or not np.array_equal(a[~finite & ~np.isnan(a)], b[~finite & ~np.isnan(b)]):
            problems.append(f"{key}: infinities differ")
            continue
        if not finite.any():
            continue
        scale = float(np.abs(a[finite]).max()) or 1.0
        error = float(np.abs(a[finite] - b[finite]).max()) / scale
        strict = key.endswith("/K") or key.endswith("/forces") and "/loaded/" not in key and "many" not in key
        bound = EPS if strict else EPS * _condition(before, key)
        worst = max(worst, error / bound if bound else 0.0)
        if error > bound:
            problems.append(f"{key}: relative difference {error:.3g} > {bound:.3g}")
    print(f"{len(before.files)} arrays compared; largest difference {worst:.3g} of its bound")
    for line in problems:
        print(line)
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "dump":
        dump(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2], sys.argv[3]))
    else:
        sys.exit("usage: result_snapshot.py dump OUT.npz | compare BEFORE.npz AFTER.npz")
