"""Speed of the single-pose path: ``mech.at(pose).analyze(wrench)`` and the CLI.

Run: ``.venv/bin/python benchmarks/bench_core.py`` (prints medians; no assertion).
The issue's targets on a 2-core machine: at most 0.5 ms per pose including the
closure solve for a 6-limb model, and ``parastiff analyze --json`` under 2 s wall.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import parastiff

REPEATS = 7  # timing runs per case; the median is reported
POSES_PER_RUN = 400


def random_poses(mech: parastiff.Mechanism, count: int, seed: int = 0) -> list:
    """Reachable random poses around the home pose (x, y within 3 cm, angles within 0.15 rad)."""
    rng = np.random.default_rng(seed)
    home = mech.home_pose.as_vector()
    poses = []
    while len(poses) < count:
        pose = home + np.concatenate([rng.uniform(-0.03, 0.03, 3), rng.uniform(-0.15, 0.15, 3)])
        try:
            mech.at(pose)
        except parastiff.ParastiffError:
            continue
        poses.append(pose)
    return poses


def per_pose_ms(mech: parastiff.Mechanism, poses: list, wrench: list[float]) -> float:
    """Median over REPEATS runs of the mean time per pose [ms] of at(pose).analyze(wrench)."""
    runs = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        for pose in poses:
            mech.at(pose).analyze(wrench)
        runs.append((time.perf_counter() - start) / len(poses) * 1e3)
    return statistics.median(runs)


def cli_wall_s() -> float:
    """Median wall time [s] of ``parastiff analyze --json`` in a fresh process (imports included)."""
    exe = Path(sys.executable).with_name("parastiff")
    runs = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        subprocess.run([str(exe), "analyze", "--json"], check=True, capture_output=True, timeout=60)
        runs.append(time.perf_counter() - start)
    return statistics.median(runs)


def main() -> None:
    print(f"machine: {os.cpu_count()} cores; python {sys.version.split()[0]}; load average {os.getloadavg()[0]:.2f}")
    wrench = [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]
    for name in ("paper_6sps", "hexapod_6ups", "hexapod_6ups_hanging", "stewart_6_3"):
        mech = parastiff.load(name)
        poses = random_poses(mech, POSES_PER_RUN)
        print(
            f"{name:<22} at(pose).analyze(W): median {per_pose_ms(mech, poses, wrench):.3f} ms per pose ({REPEATS} runs x {POSES_PER_RUN} poses)"
        )
    print(f"parastiff analyze --json (fresh process): median {cli_wall_s():.3f} s wall ({REPEATS} runs)")


if __name__ == "__main__":
    main()
