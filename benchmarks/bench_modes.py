"""Benchmark of the natural frequencies (not a test): time per pose, single and batched, beside the stiffness alone.

Run: .venv/bin/python benchmarks/bench_modes.py [--repeat 7] [--poses 20000] [--model paper_6sps]

Single pose: ``mech.at(pose)`` then ``cfg.analyze(W)`` (the stiffness), against
``mech.at(pose)`` then ``cfg.modes()`` (M_x by Pinocchio's CRBA on the closure null
space, K, the generalized eigenproblem, leg energy shares). Batched:
``mech.analyze_many(poses, W, stiffness=True)`` against ``mech.frequencies_many(poses)``
(the same K plus M_x by the legs' products of exponentials and a stacked eigensolve), in numpy
and compiled (batch/kernels/compiled_modes.py, numba's threads).
Medians over ``--repeat`` runs with their spread; the machine may be shared.
Numbers measured on the project's machine are in docs/modes.md.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable

import numpy as np

import parastiff


def timed(call: Callable[[], object], repeat: int) -> tuple[float, float, float]:
    """Median, min and max wall time of ``call`` [s] over ``repeat`` runs after one warm-up."""
    call()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times), max(times)


def poses_around_home(mech: parastiff.Mechanism, count: int, seed: int = 0) -> np.ndarray:
    """``count`` poses around home within 2 cm and 0.05 rad."""
    rng = np.random.default_rng(seed)
    return mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (count, 6)) * np.array([0.02, 0.02, 0.02, 0.05, 0.05, 0.05])


def main() -> None:
    """Print the per-pose times."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--poses", type=int, default=20000)
    parser.add_argument("--single", type=int, default=50, help="poses of the single-pose loop")
    parser.add_argument("--model", default="paper_6sps")
    args = parser.parse_args()
    mech = parastiff.load(args.model)
    wrench = np.array([100.0, 0, 0, 0, 0, 0])
    single = poses_around_home(mech, args.single)
    batch = poses_around_home(mech, args.poses, seed=1)
    print(f"{args.model}, load average {os.getloadavg()[0]:.2f}; medians of {args.repeat} runs (min..max), per pose")
    rows = [
        ("single pose: at + analyze (stiffness)", lambda: [mech.at(p).analyze(wrench) for p in single], len(single)),
        ("single pose: at + modes", lambda: [mech.at(p).modes() for p in single], len(single)),
        ("batched: analyze_many(stiffness=True)", lambda: mech.analyze_many(batch, wrench, stiffness=True), len(batch)),
        ("batched: frequencies_many (numpy)", lambda: mech.frequencies_many(batch, backend="numpy"), len(batch)),
        ("batched: frequencies_many (compiled)", lambda: mech.frequencies_many(batch), len(batch)),
    ]
    for label, call, count in rows:
        median, low, high = timed(call, args.repeat)
        print(f"  {label:<40} {1e6 * median / count:10.2f} us  ({1e6 * low / count:.2f}..{1e6 * high / count:.2f})")
    print(f"load average at the end {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
