"""The numba backend after a fork and under concurrent threads: no hang, no abort, the same numbers.

Each check runs in a child interpreter with a hard timeout, so that a hang (GNU
OpenMP after fork) or an abort (workqueue entered by two threads) fails the test
instead of taking the test session down with it. Both layers parastiff may pick are
checked: TBB (the ``fast`` extra installs it) and, as without TBB, "forksafe".
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

import parastiff

from .conftest import require_module

TIMEOUT = 240
"""Seconds for the child: a compile of the parallel kernel (~10 s on a cold cache) and the checks (~2 s) with room for a loaded machine."""

CHILD = r"""
import multiprocessing, sys, threading
import numpy as np
import parastiff
from parastiff.batch import analyze_many
from parastiff.batch.kernels import numba_backend as kernel_numba

if sys.argv[1] == "forksafe":
    kernel_numba.load_tbb = lambda: False  # as on a machine without TBB
mech = parastiff.load("paper_6sps")
geometry = mech.batch_geometry
rng = np.random.default_rng(7)
poses = mech.home_pose.as_vector() + rng.uniform(-1, 1, (120_000, 6)) * [0.05, 0.05, 0.05, 0.2, 0.2, 0.2]
W = [10.0, -20.0, -900.0, 3.0, 1.0, -2.0]


def vwi(rows):
    return analyze_many(geometry, poses[rows], W, forces=True, chunk_size=20_000).vwi


reference = analyze_many(geometry, poses, W, forces=True, chunk_size=20_000)  # the parent runs the parallel kernel first
print("layer", kernel_numba.threading_layer(), flush=True)
parts = [slice(k, None, 4) for k in range(4)]
with multiprocessing.get_context("fork").Pool(2) as pool:
    forked = pool.map(vwi, parts)
for rows, values in zip(parts, forked):
    assert np.array_equal(values, reference.vwi[rows], equal_nan=True)
print("fork identical", flush=True)
results = {}


def run(k):
    results[k] = analyze_many(geometry, poses, W, forces=True, chunk_size=20_000)


for _ in range(3):
    threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results.values():
        assert np.array_equal(r.vwi, reference.vwi, equal_nan=True) and np.array_equal(r.forces, reference.forces, equal_nan=True)
print("threads identical", flush=True)
"""


@pytest.mark.parametrize("mode, layer", [pytest.param("tbb", "tbb", marks=pytest.mark.slow), ("forksafe", "workqueue")])  # one layer daily
def test_forked_children_and_concurrent_threads_give_the_parents_numbers(tmp_path, mode, layer):
    require_module("numba", "pip install parastiff[fast]")
    if mode == "tbb":
        from parastiff.batch.kernels.numba_backend import load_tbb

        if not load_tbb():
            require_module("tbb", "pip install parastiff[fast] (TBB, numba's fork- and thread-safe layer)")
    script = tmp_path / "child.py"
    script.write_text(CHILD, encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_THREADING_LAYER"}  # parastiff chooses
    env["PYTHONPATH"] = str(Path(parastiff.__file__).resolve().parents[1])
    try:
        done = subprocess.run([sys.executable, str(script), mode], capture_output=True, text=True, timeout=TIMEOUT, env=env, cwd=tmp_path)
    except subprocess.TimeoutExpired as exc:
        pytest.fail(f"hung for {TIMEOUT} s (output so far: {exc.stdout!r} {exc.stderr!r})")
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.split() == ["layer", layer, "fork", "identical", "threads", "identical"]


def test_both_kernels_launch_under_the_lock_when_the_layer_is_not_thread_safe(monkeypatch):
    # workqueue aborts the process on two concurrent launches: the unloaded and the loaded kernels
    # share one guard, the lock under workqueue (or a layer not yet started), nothing under tbb/omp.
    import contextlib

    from parastiff.batch.kernels import numba_backend as kernel_numba

    monkeypatch.setattr(kernel_numba, "_layer", "workqueue")
    assert kernel_numba.launch_guard() is kernel_numba._LAUNCH_LOCK
    monkeypatch.setattr(kernel_numba, "_layer", "tbb")
    assert isinstance(kernel_numba.launch_guard(), contextlib.nullcontext)
