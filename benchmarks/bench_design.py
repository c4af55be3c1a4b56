"""Benchmark of design synthesis (not a test): a candidate's rendering, its evaluation over 1000 poses, a whole run.

- candidate: a new set of arguments made a model, by xacro in the process (the template's
  full expansion) and by the traced template's replay (model/xacro_trace.py), each then
  loaded (the candidate's cost, paid once per distinct set of arguments);
- evaluate: one candidate over a 1000-pose workspace with the objective and constraints
  of stiffness, leg clearance, joint angle, strokes and cones (no f1), then with f1;
- run: the two-variable gradient problem of examples/design/stewart_gough_stiffness.toml from the
  command line (``parastiff design``, the interpreter's start included);
- with ``--nsga``: NSGA-II, 100 x 50 generations over 100 poses, two objectives, from the
  command line (about a minute);
- with ``--dask``: the same on a Dask ``LocalCluster`` of one single-threaded worker process a
  core, started before the clock (``parastiff design --scheduler ADDRESS``).

Run: .venv/bin/python benchmarks/bench_design.py [--repeat 7] [--nsga] [--dask]

Medians over ``--repeat`` runs after a warm-up (the evaluations over :data:`EVALUATIONS`),
with the load average at the start and the end (the machine may be shared). Results: docs/design.md, "Speed".
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from parastiff.synthesis import read_spec
from parastiff.synthesis.candidates import CandidateCache
from parastiff.synthesis.evaluate import evaluate

ROOT = Path(__file__).resolve().parents[1]
SPS = "SPS,SPS,SPS,SPS,SPS,SPS"
WORKSPACE = {"x": [-0.02, 0.02, 10], "y": [-0.02, 0.02, 10], "yaw": [-0.05, 0.05, 10]}  # 1000 poses
CONSTRAINTS = [
    {"index": "stiffness_z", "min": 1e8},
    {"index": "min_rotational_stiffness", "min": 1e5},
    {"index": "leg_clearance", "min": 0.01},
    {"index": "joint_angle", "max": 40.0},
    {"index": "condition", "max": 1e3},
]
CLI_SPEC = ROOT / "examples" / "design" / "stewart_gough_stiffness.toml"
EVALUATIONS = 300
"""Runs of each evaluation timed (a few ms each: enough for a median that a burst on the shared host does not move)."""


def median_ms(function, repeat: int) -> tuple[float, float, float]:  # type: ignore[no-untyped-def]
    function()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times), 1e3 * min(times), 1e3 * max(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--nsga", action="store_true", help="also time NSGA-II 100 x 50 over 100 poses (about a minute)")
    parser.add_argument("--dask", action="store_true", help="and NSGA-II on a LocalCluster of one worker process a core")
    args = parser.parse_args()
    print(f"load average at the start: {os.getloadavg()[0]:.2f}; {os.cpu_count()} cores")
    base = {
        "template": "stewart_gough",
        "args": {"limb_types": SPS, "base_cone": 60, "platform_cone": 75},
        "variables": {"height": [0.35, 0.5], "platform_radius": [0.1, 0.18]},
        "workspace": WORKSPACE,
        "objective": {"maximize": "min_translational_stiffness"},
        "constraint": CONSTRAINTS,
    }
    spec = read_spec(base)
    assert spec.offsets.shape[0] == 1000
    counter = iter(range(10**6))

    by_xacro, replayed = CandidateCache(spec, replay=False), CandidateCache(spec)
    for _ in range(3):  # the trace and the replays checked against xacro
        replayed.candidate({"height": 0.43 + 1e-7 * next(counter), "platform_radius": 0.15})

    def render() -> None:
        by_xacro.candidate({"height": 0.43 + 1e-7 * next(counter), "platform_radius": 0.15})

    def replay() -> None:
        replayed.candidate({"height": 0.43 + 1e-7 * next(counter), "platform_radius": 0.15})

    m, lo, hi = median_ms(render, args.repeat)
    print(f"candidate by xacro + load                 {m:8.2f} ms ({lo:.2f}..{hi:.2f})")
    m, lo, hi = median_ms(replay, 3 * args.repeat)
    print(f"candidate by the replay + load            {m:8.2f} ms ({lo:.2f}..{hi:.2f})")
    assert replayed.xacro_runs == 0
    candidate = CandidateCache(spec).candidate({"height": 0.43, "platform_radius": 0.15})
    m1, lo, hi = median_ms(lambda: evaluate(candidate, spec), EVALUATIONS)
    print(f"evaluate, 1000 poses, 5 constraints       {m1:8.2f} ms ({lo:.2f}..{hi:.2f})")
    with_f1 = read_spec({**base, "constraint": [*CONSTRAINTS, {"index": "f1", "min": 50.0}]})
    m2, lo, hi = median_ms(lambda: evaluate(candidate, with_f1), EVALUATIONS)
    print(f"evaluate, the same and f1                 {m2:8.2f} ms ({lo:.2f}..{hi:.2f})   f1's share {m2 - m1:.2f} ms")
    command = [sys.executable, "-m", "parastiff", "design", str(CLI_SPEC), "--json"]
    times = []
    for _ in range(3):
        start = time.perf_counter()
        out = subprocess.run(command, check=False, capture_output=True, text=True, cwd=ROOT)
        times.append(time.perf_counter() - start)
    assert out.returncode == 0, out.stderr
    print(f"parastiff design (two variables, 9 poses) {1e3 * statistics.median(times):8.0f} ms (of 3 runs; start included)")
    if args.nsga:
        nsga(base)
    if args.dask:
        from distributed import LocalCluster

        with LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
            nsga(base, cluster.scheduler_address)
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


def toml_text(spec: dict) -> str:  # type: ignore[type-arg]
    """The spec as TOML: top-level strings, then one table a key (strings, numbers and lists of them)."""
    lines = [f"{k} = {json.dumps(v)}" for k, v in spec.items() if not isinstance(v, dict)]
    for name, table in spec.items():
        if isinstance(table, dict):
            lines += [f"[{name}]", *(f"{k} = {json.dumps(v)}" for k, v in table.items())]
    return "\n".join(lines) + "\n"


def nsga(base: dict, scheduler: str | None = None) -> None:  # type: ignore[type-arg]
    """NSGA-II 100 x 50 over 100 poses from the command line, once (on the Dask ``scheduler`` when given)."""
    import tempfile

    spec = {
        **{k: v for k, v in base.items() if k not in ("objective", "constraint", "workspace")},
        "workspace": {"x": [-0.02, 0.02, 10], "yaw": [-0.05, 0.05, 10]},
        "objective": {"pareto": ["stiffness_x", "stiffness_z"]},
        "optimizer": {"population": 100, "generations": 50, "seed": 1},
    }
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "nsga.toml"
        path.write_text(toml_text(spec), encoding="utf-8")
        start = time.perf_counter()
        where = [] if scheduler is None else ["--scheduler", scheduler]
        out = subprocess.run(
            [sys.executable, "-m", "parastiff", "design", str(path), "--json", *where], check=False, capture_output=True, text=True
        )
        elapsed = time.perf_counter() - start
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    label = "NSGA-II 100 x 50, 100 poses" if scheduler is None else f"the same on {os.cpu_count()} Dask workers"
    print(f"{label:<42}{elapsed:8.1f} s  ({result['evaluations']} candidates, {len(result['front'])} on the front)")


if __name__ == "__main__":
    main()
