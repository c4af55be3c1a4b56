"""Benchmark of the batched analysis (not a test): poses/s, a 201 x 201 map, the per-pose ratio, sweep memory.

Legs of components in series (docs/legs.md): the paper model with every leg a tube,
a rod whose length follows the stroke and a ball screw, k_i = n_i / (a_i + b_i L_i)
per limb instead of E_i A_i / L_i (one more division per limb); medians of
``--repeat 7`` beside the paper model's uniform rods in the same run are in docs/legs.md.

Run: .venv/bin/python benchmarks/bench_batch.py [--repeat 7] [--full-sweep]

Medians over ``--repeat`` runs after a warm-up (numba compiled and cached). The
machine may be shared: every number is printed with its spread (min..max), and
the load average at the start and the end.

Results on the project's machine (2 cores, 2 numba threads, 2.6 GHz), one run of
``--repeat 7`` of this script on the base version and then on the current one,
back to back (load average 0.18 at the start, 0.55 at the end):

    mech.analyze_many, paper_6sps     before           after            ratio
    2 M poses                         18.91 M poses/s  29.95 M poses/s  1.58
    4 M poses                         16.48 M poses/s  29.11 M poses/s  1.77
    numpy backend, 200 000 poses      0.162 M poses/s  0.162 M poses/s  1.00

Before, the input was copied and then checked for NaN/inf, two passes over it
(~1/3 of a call); now a C-contiguous float64 input is used in place and the kernel
finds NaN/inf as it reads the poses. The 4 M-pose call is one chunk in both.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
import tracemalloc

import numpy as np

import parastiff
from parastiff.batch import analyze_many
from parastiff.batch.kernels.numba_backend import threading_layer
from parastiff.workspace import WorkspaceGrid, vwi_map
from parastiff.workspace.sweep import SWEEP_CHUNK, sweep_designs
from parastiff.workspace.tasks import chunk_stats

FLOPS_PER_POSE = 1020
"""Floating-point operations of one 6-limb pose in the fused kernel, counted by hand from
its source: polynomial sin/cos of three angles ~130 (range reduction and both
polynomials per angle) and R ~20; per limb ~93 (R b, B - A, length, $', k, and
k $' $'^T on the 21 lower entries of K': 6 + 2 x 21), 6 x 93 = 558; Cholesky 97,
L^-1 85, the two traces 46, D' = L^-T L^-1 W' 72, W'.D', VWI and outputs ~15.
The 12 square roots and 13 divisions count as one each."""


def timed(fn, repeat):
    fn()  # warm-up
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), min(times), max(times)


def random_poses(mech, n, seed=0):
    rng = np.random.default_rng(seed)
    return mech.home_pose.as_vector() + rng.uniform(-1, 1, (n, 6)) * [0.05, 0.05, 0.05, 0.2, 0.2, 0.2]


def component_legs(mech):
    """The paper model with every leg a steel tube (0.25 m, 80/60 mm), a rod of the rest (60 mm) and a 400 N/um ball screw."""
    import re

    text = re.sub(
        r"<material [^>]*/>\s*<section [^>]*/>",
        '<segment name="tube" length="0.25" young="210 GPa" shear="80 GPa" outer_diameter="80 mm" inner_diameter="60 mm"/>'
        '<spring name="screw" axial="400 N/um"/>'
        '<segment name="rod" variable="true" young="210 GPa" shear="80 GPa" diameter="60 mm"/>',
        mech.urdf_text,
    )
    return parastiff.load_mechanism_from_string(text)


def cpu_mhz():
    try:
        with open("/proc/cpuinfo") as f:
            return max(float(line.split(":")[1]) for line in f if line.startswith("cpu MHz"))
    except OSError:
        return float("nan")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--n", type=int, default=4_000_000)
    parser.add_argument("--full-sweep", action="store_true", help="also run a 10^8-pose sweep and report its peak memory")
    args = parser.parse_args()
    mech = parastiff.load("paper_6sps")
    geometry = mech.batch_geometry
    w = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0]
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"cores: {os.cpu_count()}, numba threads: {__import__('numba').get_num_threads()}, cpu MHz: {cpu_mhz():.0f}, load average {load}")
    mech.analyze_many(np.tile(mech.home_pose.as_vector(), (4096, 1)), [0, 0, -1, 0, 0, 0], backend="numba")
    print(f"numba threading layer after a parallel call: {threading_layer()}")

    poses = random_poses(mech, args.n)
    for n in (args.n // 2, args.n):  # the public call: geometry extraction, validation, kernel, result
        med, lo, hi = timed(lambda n=n: mech.analyze_many(poses[:n], w, backend="numba"), args.repeat)
        rate = n / med
        print(
            f"mech.analyze_many numba, {n} poses (closure, K, Cholesky solve, VWI, deflection): median {med:.3f} s = {rate / 1e6:.2f} M poses/s (runs {lo:.3f}..{hi:.3f} s)"
        )
    legs = component_legs(mech)
    for n in (args.n // 2, args.n):  # the same poses, legs of a tube, a rod whose length follows the stroke and a ball screw
        med, lo, hi = timed(lambda n=n: legs.analyze_many(poses[:n], w, backend="numba"), args.repeat)
        print(
            f"mech.analyze_many numba, paper model with component legs (tube + variable rod + screw), {n} poses: "
            f"median {med:.3f} s = {n / med / 1e6:.2f} M poses/s (runs {lo:.3f}..{hi:.3f} s)"
        )
    small = poses[:200_000]
    med_np, lo_np, hi_np = timed(lambda: analyze_many(geometry, small, w, backend="numpy"), max(3, args.repeat // 2))
    print(
        f"analyze_many numpy, {len(small)} poses: median {med_np:.3f} s = {len(small) / med_np / 1e6:.3f} M poses/s (runs {lo_np:.3f}..{hi_np:.3f} s)"
    )
    med_k, _, _ = timed(lambda: analyze_many(geometry, poses[:1_000_000], w, backend="numba", stiffness=True), args.repeat)
    print(
        f"analyze_many numba with K returned (288 B/pose more output), 1e6 poses: median {med_k:.3f} s = {1e6 / med_k / 1e6:.2f} M poses/s"
    )

    grid_poses = WorkspaceGrid.product({"x": np.linspace(-0.3, 0.3, 201), "y": np.linspace(-0.3, 0.3, 201)}, [0, 0, 0.43, 0, 0, 0]).poses()
    med_m, lo_m, hi_m = timed(lambda: analyze_many(geometry, grid_poses, w), args.repeat)
    med_full, _, _ = timed(lambda: vwi_map(mech, "xy", (-0.3, 0.3, -0.3, 0.3), 201, w, fixed=[0, 0, 0.43, 0, 0, 0]), args.repeat)
    print(
        f"201 x 201 map: kernel median {1e3 * med_m:.2f} ms (runs {1e3 * lo_m:.2f}..{1e3 * hi_m:.2f}); vwi_map with grid and reshaping {1e3 * med_full:.2f} ms"
    )

    loop_poses = random_poses(mech, 200, seed=1)

    def loop():
        for p in loop_poses:
            try:
                mech.at(p).analyze(w)
            except parastiff.ParastiffError:
                pass

    med_l, _, _ = timed(loop, 3)
    per_pose = med_l / len(loop_poses)
    print(
        f"per-pose loop over mech.at(pose).analyze(w): median {1e3 * per_pose:.3f} ms/pose = {1 / per_pose:.0f} poses/s; batched/loop ratio {rate * per_pose:.0f}x"
    )

    peak_flops = 2 * (os.cpu_count() or 1) * 2 * 8 * cpu_mhz() * 1e6  # 2 FMA units x 8 doubles x 2 flops per cycle per core
    print(
        f"arithmetic: ~{FLOPS_PER_POSE} flops/pose -> {rate * FLOPS_PER_POSE / 1e9:.1f} GFLOP/s; AVX-512 FMA peak ~{peak_flops / 1e9:.0f} GFLOP/s "
        f"({100 * rate * FLOPS_PER_POSE / peak_flops:.1f} % of it); scalar-FMA peak ~{peak_flops / 8 / 1e9:.0f} GFLOP/s"
    )

    grid = WorkspaceGrid.product(
        {"x": np.linspace(-0.1, 0.1, 1000), "y": np.linspace(-0.1, 0.1, 1000), "yaw": np.linspace(-0.3, 0.3, 100)},
        mech.home_pose.as_vector(),
    )
    chunk_stats(geometry, grid, 0, SWEEP_CHUNK, np.array(w), parallel=False)
    tracemalloc.start()
    chunk_stats(geometry, grid, 0, SWEEP_CHUNK, np.array(w), parallel=False)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    print(
        f"sweep task of {SWEEP_CHUNK} poses: peak traced allocation {peak / 2**20:.0f} MiB ({peak / SWEEP_CHUNK:.0f} B/pose); "
        f"a worker holds threads x this, independent of the grid size ({grid.size:.0e} poses here)"
    )
    print(f"load average at the end: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    if args.full_sweep:
        import resource

        t = time.perf_counter()
        (r,) = sweep_designs([{}], grid, w, geometries=[geometry])
        dt = time.perf_counter() - t
        rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(
            f"10^8-pose sweep here: {dt:.1f} s = {grid.size / dt / 1e6:.2f} M poses/s, peak RSS of the process {rss:.0f} MiB; worst VWI {r.worst_vwi:.4g} 1/J"
        )


if __name__ == "__main__":
    main()
