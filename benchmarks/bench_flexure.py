"""Speed of legs with flexure joints, single-pose and batched, beside the same model with ideal joints.

Run: ``.venv/bin/python benchmarks/bench_flexure.py [--poses N] [--repeats R] [--batch N ...]``
(prints medians; no assertion).

Single pose: both analyses run on paper_6sps at the same random poses, interleaved so
that a busy machine slows both alike: ``mech.at(pose).analyze(W)`` with the built-in
rods (two-force legs, one line wrench each), and with every leg given flexures at both
ends, a tube, a rod and an actuator spring (six screws per leg, C_i = J^T C_tip J).

Batched (``--batch``, poses per call): ``mech.analyze_many(poses, W)`` with the numba
backend on all cores, the same three machines interleaved: paper_6sps with its rods
(the two-force kernel), with the flexure legs above (the kernel of
``batch/kernels/compiled_flexure.py``: per leg the axial term and the bending planes' and
torsion's stiffness in closed form), and the precision_hexapod model (struts between
flexures). Medians of ``--repeats`` calls after a warm-up (compiled, cached).
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time

import numpy as np

import parastiff
from parastiff.stiffness.legs import JointCompliance, LegModel, Segment, Spring

STEEL, STEEL_G = 2.1e11, 8.0e10


def flexure_leg() -> LegModel:
    """Flexures at both ends, a tube, a rod and an actuator spring (numbers chosen, of the size of a small hexapod's)."""
    return LegModel(
        (
            JointCompliance("base flexure", "base", axial=5e8, shear=3e7, bending=400.0, torsion=150.0),
            Segment.tube("tube", 0.05, 0.04, STEEL, shear=STEEL_G, length=0.2),
            Segment.tube("rod", 0.03, 0.0, STEEL, shear=STEEL_G),
            Spring("actuator", 1.2e8),
            JointCompliance("platform flexure", "platform", axial=8e8, shear=2e7, bending=250.0, torsion=120.0),
        )
    )


def main() -> None:
    """Time both analyses and print the median time per pose of each."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--batch", type=int, nargs="*", default=[], help="poses per analyze_many call (none: skip)")
    args = parser.parse_args()
    ideal = parastiff.load("paper_6sps")
    flexure = dataclasses.replace(ideal, limbs=tuple(dataclasses.replace(limb, leg=flexure_leg()) for limb in ideal.limbs))
    rng = np.random.default_rng(0)
    spread = np.array([0.02, 0.02, 0.02, 0.1, 0.1, 0.1])
    poses = [np.array([0, 0, 0.43, 0, 0, 0]) + rng.uniform(-1, 1, 6) * spread for _ in range(args.poses)]
    wrench = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    times: dict[str, list[float]] = {"ideal joints": [], "flexure joints": []}
    for _ in range(args.repeats):
        for name, mech in (("ideal joints", ideal), ("flexure joints", flexure)):
            start = time.perf_counter()
            for pose in poses:
                mech.at(pose).analyze(wrench)
            times[name].append((time.perf_counter() - start) / len(poses))
    for name, values in times.items():
        median = statistics.median(values)
        print(f"{name:15s} median {median * 1e3:.3f} ms/pose ({1.0 / median:,.0f} poses/s)")
    machines = {"paper_6sps, rods": ideal, "paper_6sps, flexure legs": flexure, "precision_hexapod": parastiff.load("precision_hexapod")}
    for n in args.batch:
        batches = {name: mech.home_pose.as_vector() + rng.uniform(-1, 1, (n, 6)) * spread for name, mech in machines.items()}
        for name, mech in machines.items():
            mech.analyze_many(batches[name][:1000], wrench, backend="numba")  # compiled (or read from the cache)
        spent: dict[str, list[float]] = {name: [] for name in machines}
        for _ in range(args.repeats):
            for name, mech in machines.items():
                start = time.perf_counter()
                out = mech.analyze_many(batches[name], wrench, backend="numba")
                spent[name].append(time.perf_counter() - start)
                assert out.ok.mean() > 0.9, name
        for name, values in spent.items():
            median = statistics.median(values)
            print(
                f"analyze_many, {n:,} poses, {name:26s} median {median:.3f} s ({n / median / 1e6:.2f} M poses/s; {min(values):.3f}-{max(values):.3f} s)"
            )


if __name__ == "__main__":
    main()
