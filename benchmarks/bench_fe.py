"""Time per pose of the FE cross-check against the analytic model, measured in one run.

    .venv/bin/python benchmarks/bench_fe.py [--repeat N]

For each of the paper's five Table 2 cases on paper_6sps: the analytic model
(``mech.at(pose).analyze(W)``: loop closure, wrench systems, K, D, forces) and the FE
check (``fe.solve`` on the same configuration: OpenSees model build, solve, read back;
rigid platform, beam limbs), each repeated N times; medians over all runs, and their
ratio. A shell platform (h = 30 mm, default mesh) is timed too. Prints the machine.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import parastiff
from parastiff import fe
from parastiff.model.paper import TABLE2


def _time(fn, repeat):
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args()
    mech = parastiff.load("paper_6sps")
    analytic, fe_rigid, fe_shell = [], [], []
    shell = fe.FEOptions(platform=fe.ShellPlatform(0.03))
    for case in TABLE2:
        analytic += _time(lambda case=case: mech.at(case.pose).analyze(case.wrench), args.repeat)
        cfg = mech.at(case.pose)
        fe_rigid += _time(lambda cfg=cfg, case=case: fe.solve(cfg, case.wrench), args.repeat)
        fe_shell += _time(lambda cfg=cfg, case=case: fe.solve(cfg, case.wrench, shell), max(1, args.repeat // 4))
    a, r, s = (statistics.median(x) for x in (analytic, fe_rigid, fe_shell))
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}")
    print(f"paper_6sps, 5 poses x {args.repeat} runs (shell: x {max(1, args.repeat // 4)}), medians per pose:")
    print(f"  analytic model (at + analyze)          {a * 1e3:9.3f} ms")
    print(f"  FE check, rigid platform, beam limbs   {r * 1e3:9.3f} ms   ratio FE/analytic {r / a:7.1f}")
    print(f"  FE check, shell platform h=30 mm       {s * 1e3:9.3f} ms   ratio FE/analytic {s / a:7.1f}")


if __name__ == "__main__":
    main()
