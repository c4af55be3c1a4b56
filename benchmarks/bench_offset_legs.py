"""Benchmark of the batched analysis with general legs (not a test): offset Cardans and cranks beside the ideal joints' figure.

``offset_cardan_hexapod`` (six 2R-P-S legs: each U joint's second axis 20 mm along the leg
from its first) against ``hexapod_6ups`` (the same geometry with ideal U joints), in the
same run: the offset legs' kernel solves each leg's closed form (two angles and the slide,
:mod:`parastiff.batch.offset_cardans`) where the ideal one reads |B - A|. Also the
pose-by-pose path of the offset model (Newton on Pinocchio's closures) for the ratio.

Run: .venv/bin/python benchmarks/bench_offset_legs.py [--repeat 7] [--n 2000000]

Medians over ``--repeat`` runs after a warm-up (numba compiled and cached), with the
spread (min..max) and the load average at the start and the end: the machine may be shared.

Results on the project's machine (AMD EPYC, AVX2, 2 cores, 2 numba threads), one run of
``--repeat 7`` (load average 1.04 at the start, 1.26 at the end):

    hexapod_6ups (ideal U joints)       14.47 M poses/s (9.78..15.92)
    offset_cardan_hexapod (2R-P-S)       1.87 M poses/s (1.67..2.01)     offset / ideal 0.13
    offset_cardan_hexapod pose by pose   790 poses/s                     batch / pose 2362

A later run with the 6-RSS after ArchiRob's model (tests/data/third_party/rotary_drone_sdf; its
poses within 5 mm and 0.02 rad of home) added, the machine busier (load average 1.32 -> 1.55):

    hexapod_6ups                        10.41 M poses/s (9.91..10.97)
    offset_cardan_hexapod                1.40 M poses/s (1.27..1.57)     offset / ideal 0.13
    6-RSS (R-S-S cranks)                 1.83 M poses/s (1.69..2.04)
    offset_cardan_hexapod pose by pose   557 poses/s                     batch / pose 2520

A first version of the offset kernel that took t1 from atan2 and acos and wrapped both
roots with atan2(sin, cos) ran at 1.19 M poses/s in the same conditions; the cosine and
sine of t1 and t2 are now written from the closed form's own numbers (two atan2 a leg left,
for the joint limits).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

import parastiff


def timed(fn, repeat: int) -> list[float]:
    fn()  # warm-up
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return times


def poses_near_home(mech: parastiff.Mechanism, n: int) -> np.ndarray:
    rng = np.random.default_rng(0)
    return mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (n, 6)) * [0.02, 0.02, 0.02, 0.05, 0.05, 0.05]


def load_rotary() -> parastiff.Mechanism:
    """The 6-RSS after ArchiRob's Gazebo model (tests/data/third_party/rotary_drone_sdf), its sidecar's servos of 50 N m/rad."""
    import warnings
    from pathlib import Path

    path = (
        Path(__file__).resolve().parents[1]
        / "tests"
        / "data"
        / "third_party"
        / "rotary_drone_sdf"
        / "models"
        / "rotary_stewart"
        / "model.sdf"
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", parastiff.ModelRepairWarning)
        return parastiff.load(path)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--n", type=int, default=2_000_000)
    args = parser.parse_args()
    print(f"cores: {os.cpu_count()}, load average at the start: {os.getloadavg()[0]:.2f}")
    wrench = np.array([10.0, -20.0, -100.0, 1.0, 2.0, 3.0])
    rates = {}
    for name in ("hexapod_6ups", "offset_cardan_hexapod"):
        mech = parastiff.load(name)
        poses = poses_near_home(mech, args.n)
        result = mech.analyze_many(poses, wrench)
        assert (result.status == 0).all(), name
        times = timed(lambda mech=mech, poses=poses: mech.analyze_many(poses, wrench), args.repeat)
        rates[name] = args.n / statistics.median(times)
        print(
            f"{name:<24} analyze_many {args.n} poses: {rates[name] / 1e6:.2f} M poses/s "
            f"(median of {args.repeat}; {args.n / max(times) / 1e6:.2f}..{args.n / min(times) / 1e6:.2f})"
        )
    print(f"offset / ideal: {rates['offset_cardan_hexapod'] / rates['hexapod_6ups']:.2f}")
    rotary = load_rotary()
    poses = rotary.home_pose.as_vector() + np.random.default_rng(0).uniform(-1.0, 1.0, (args.n, 6)) * [
        0.005,
        0.005,
        0.005,
        0.02,
        0.02,
        0.02,
    ]
    assert (rotary.analyze_many(poses, wrench).status == 0).all()
    times = timed(lambda: rotary.analyze_many(poses, wrench), args.repeat)
    rate = args.n / statistics.median(times)
    print(
        f"{'6-RSS (R-S-S cranks)':<24} analyze_many {args.n} poses: {rate / 1e6:.2f} M poses/s ({args.n / max(times) / 1e6:.2f}..{args.n / min(times) / 1e6:.2f})"
    )
    mech = parastiff.load("offset_cardan_hexapod")
    few = poses_near_home(mech, 200)
    times = timed(lambda: [mech.at(p).analyze(wrench) for p in few], max(1, args.repeat // 3))
    per_pose = len(few) / statistics.median(times)
    print(
        f"offset_cardan_hexapod pose by pose (Newton through Pinocchio): {per_pose:.0f} poses/s; batch / pose: {rates['offset_cardan_hexapod'] / per_pose:.0f}"
    )
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
