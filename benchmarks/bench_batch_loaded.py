"""Benchmark of the loaded batch (not a test): poses/s of analyze_many_loaded beside analyze_many, same poses, same run.

Run: .venv/bin/python benchmarks/bench_batch_loaded.py [--poses 2000000] [--repeat 7]

Per pose the loaded kernel does what the unloaded one does (closure, K_e, its Cholesky factor
and condition bound, a solve) and adds the legs' weight shares, the platform balance
(D = K_e^-1 (W + W_g), t = k $.D), K_g and G, the legs' margins and a second Cholesky
factorisation (stability of K_T's symmetric part); it writes K_T (288 bytes a pose, left out
with stiffness=False), the forces and margins (N x n each) and D (N x 6). Both kernels hold sub-blocks of poses
struct-of-arrays and vectorise across them. Medians of ``--repeat`` runs after a warm-up,
with their spread, the CPU time of the process per pose and the load average (the machine
may be shared).

Results on the project's machine (2 cores, 2 numba threads), paper_6sps, 2 M poses, medians
of 7, in a quiet moment (load average 1.4 at the start, 1.8 at the end: about one core busy
with other work):

    analyze_many (unloaded)                     11.58 M poses/s  (11.09..12.87)  CPU 0.084 us/pose
      the same with K and the leg forces         5.65 M poses/s  (2.62..6.15)  CPU 0.172 us/pose
    analyze_many_loaded (gravity, payload)       4.39 M poses/s  (1.31..4.59)  CPU 0.225 us/pose
      the same without K_T (stiffness=False)     6.62 M poses/s  (4.26..6.77)  CPU 0.153 us/pose
    ratio loaded / unloaded: 0.379 (with K and forces both: 0.778)

Before the loaded kernel was vectorised: 0.42 M poses/s at load average 7, 1.0-1.1 us of CPU a pose.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

import parastiff
from parastiff.batch import analyze_many
from parastiff.loads.batch import analyze_many_loaded, loaded_geometry
from parastiff.payload import Payload


def timed(fn, repeat):  # type: ignore[no-untyped-def]
    """Medians of ``repeat`` runs after a warm-up: (wall [s], its min, its max, CPU time of the process [s])."""
    fn()
    walls, cpus = [], []
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        fn()
        walls.append(time.perf_counter() - t)
        cpus.append(time.process_time() - c)
    return statistics.median(walls), min(walls), max(walls), statistics.median(cpus)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--poses", type=int, default=2_000_000)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--model", default="paper_6sps")
    args = parser.parse_args()
    mech = parastiff.load(args.model)
    rng = np.random.default_rng(0)
    poses = mech.home_pose.as_vector() + rng.uniform(-1, 1, (args.poses, 6)) * [0.05, 0.05, 0.05, 0.2, 0.2, 0.2]
    wrench = [100.0, 0.0, -1000.0, 0.0, 10.0, 0.0]
    geometry = loaded_geometry(mech, payload=Payload(20.0, np.array([0.0, 0.0, 0.05])))
    print(f"load average at the start {os.getloadavg()[0]:.2f}; {args.poses} poses of {args.model}, median of {args.repeat}")
    rates = []
    for label, fn in (
        ("analyze_many (unloaded)", lambda: analyze_many(mech, poses, wrench)),
        ("  the same with K and the leg forces", lambda: analyze_many(mech, poses, wrench, stiffness=True, forces=True)),
        ("analyze_many_loaded (gravity, payload)", lambda: analyze_many_loaded(geometry, poses, wrench, stiffness=True)),
        ("  the same without K_T (stiffness=False)", lambda: analyze_many_loaded(geometry, poses, wrench, stiffness=False)),
    ):
        median, low, high, cpu = timed(fn, args.repeat)
        rates.append(args.poses / median)
        print(
            f"{label:<42} {args.poses / median / 1e6:6.2f} M poses/s  ({args.poses / high / 1e6:.2f}..{args.poses / low / 1e6:.2f})"
            f"  CPU {cpu / args.poses * 1e6:.3f} us/pose"
        )
    print(f"ratio loaded / unloaded: {rates[2] / rates[0]:.3f} (with K and forces both: {rates[2] / rates[1]:.3f})")
    print(f"load average at the end {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
