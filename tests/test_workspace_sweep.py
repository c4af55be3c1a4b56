"""Design sweeps: reduction against a direct evaluation, and the Dask path against the local one."""

from __future__ import annotations

import ast
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.errors import ClusterError, InvalidInputError, ModelFormatError
from parastiff.model.builtin import builtin_models, xacro_dir
from parastiff.workspace import WorkspaceGrid, design_geometry, design_grid, sweep_designs
from parastiff.workspace.designs import declared_arguments
from parastiff.workspace.extremes import first_extreme
from parastiff.workspace.tasks import chunk_stats

from .conftest import require_module

KILL_TIMEOUT = 300
"""Seconds for two trials of the worker-loss script (~10 s each: a cluster of 2 processes started, a sweep, a worker restarted)."""
DESIGNS = design_grid({"beta0": [80, 110], "diameter": [0.05, 0.06]})


@pytest.fixture(scope="module")
def grid(paper_mech):
    axes = {"x": np.linspace(-0.15, 0.15, 31), "y": np.linspace(-0.15, 0.15, 31), "yaw": np.linspace(-0.4, 0.4, 9)}
    return WorkspaceGrid.product(axes, paper_mech.home_pose.as_vector())


@pytest.fixture(scope="module")
def geometries():
    return [design_geometry(d) for d in DESIGNS]


def test_the_worst_pose_is_the_same_with_either_backend(grid, geometries):
    # The numba and numpy kernels sum in different orders, so a symmetric pair of worst poses is
    # ordered differently by their last digits; the pose reported is the first of the tied ones.
    require_module("numba", "pip install parastiff[fast]")
    stats = [chunk_stats(geometries[0], grid, 0, grid.size, np.array([0, 0, -1.0, 0, 0, 0]), backend=b) for b in ("numpy", "numba")]
    assert stats[0].worst_index == stats[1].worst_index
    assert stats[0].worst == pytest.approx(stats[1].worst, rel=1e-12)  # two summation orders of one K


def test_first_extreme_takes_the_first_of_tied_values():
    assert first_extreme([3.0, 1.0 + 1e-15, 2.0, 1.0]) == 1  # 1e-15 apart: tied, the first wins
    assert first_extreme([3.0, 1.0 + 1e-9, 2.0, 1.0]) == 3  # 1e-9 apart: a real difference
    assert first_extreme([np.nan, 5.0, 5.0 * (1 - 1e-14)], largest=True) == 1
    assert first_extreme([np.nan, np.inf]) == -1


def test_design_grid_expands_aliases():
    assert DESIGNS[0] == {"base_beta0": "80", "platform_beta0": "80", "diameter": "0.05"}
    assert len(DESIGNS) == 4


def test_base_design_is_the_builtin_model(paper_mech):
    g = design_geometry({})
    np.testing.assert_allclose(g.base_points, np.array([limb.base_point for limb in paper_mech.limbs]), atol=1e-15)


def test_unknown_design_parameter_raises():
    with pytest.raises(InvalidInputError, match="not arguments of"):
        design_geometry({"radius": "0.3"})


def test_declared_arguments_of_the_stewart_gough_template():
    path = xacro_dir() / "stewart_gough.urdf.xacro"
    assert declared_arguments(path.read_text(encoding="utf-8"), str(path)) == {
        "limb_types", "base_radius", "platform_radius", "base_beta0", "platform_beta0", "phase", "height",
        "min_length", "max_length", "diameter", "young", "shear", "layout", "joint_range", "base_cone", "platform_cone",
        "cardan_offset",
    }  # fmt: skip


def test_every_builtin_model_sets_only_declared_arguments():
    for model in builtin_models():
        path = xacro_dir() / model.template
        assert set(model.args) <= declared_arguments(path.read_text(encoding="utf-8"), str(path)), model.name


def test_declared_arguments_read_as_xml_elements():
    text = (
        '<robot xmlns:xacro="http://www.ros.org/wiki/xacro">'
        '<!-- <xacro:arg name="commented"/> -->'
        '<xacro:arg default="1" name="after_default"/><xacro:arg name="plain"/>'
        '<group><xacro:arg name="nested"/></group><arg name="not_xacro"/><xacro:arg default="2"/>'
        "</robot>"
    )
    assert declared_arguments(text, "t.xacro") == {"after_default", "plain", "nested"}


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("<robot><xacro:arg name='a'/>", "t.xacro: malformed XML"),
        ('<!DOCTYPE robot [<!ENTITY big "x">]><robot>&big;</robot>', "t.xacro: refused unsafe XML construct"),
    ],
)
def test_declared_arguments_refuses_bad_xml(text, message):
    with pytest.raises(ModelFormatError, match=message):
        declared_arguments(text, "t.xacro")


def test_sweep_reduces_like_a_direct_evaluation(grid, geometries):
    # chunk_size 1000 splits every design's 8649 poses into 9 chunks
    results = sweep_designs(DESIGNS, grid, geometries=geometries, chunk_size=1000)
    for g, r in zip(geometries, results, strict=True):
        direct = parastiff.batch.analyze_many(g, grid.poses(), [0, 0, -1, 0, 0, 0])
        ok = direct.ok
        assert r.reachable_fraction == pytest.approx(ok.mean(), abs=0)
        assert r.worst_vwi == pytest.approx(direct.vwi[ok].min(), rel=1e-12)
        assert r.mean_vwi == pytest.approx(direct.vwi[ok].mean(), rel=1e-12)
        # the mirror-symmetric grid's worst points come in pairs equal to a few ulp: the first in grid order
        np.testing.assert_allclose(r.worst_pose, grid.poses()[first_extreme(np.where(ok, direct.vwi, np.nan))])
    # rod area scales every limb stiffness: VWI grows as d^2, (0.06/0.05)^2 = 1.44
    assert results[1].mean_vwi / results[0].mean_vwi == pytest.approx(1.44, rel=1e-12)


@pytest.mark.slow  # a Dask cluster
def test_dask_cluster_gives_the_local_result(grid, geometries):
    require_module("distributed", "pip install parastiff[distributed]")
    from distributed import LocalCluster

    local = sweep_designs(DESIGNS, grid, geometries=geometries, chunk_size=2000)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        remote = sweep_designs(DESIGNS, grid, geometries=geometries, chunk_size=2000, scheduler=cluster.scheduler_address)
    for a, b in zip(local, remote, strict=True):
        assert a.design == b.design
        assert a.worst_vwi == b.worst_vwi  # the same chunks, the same kernel: the minimum is bit-identical
        assert a.mean_vwi == b.mean_vwi  # chunk sums added in task order on both paths: bit-identical
        assert a.reachable_fraction == b.reachable_fraction
        np.testing.assert_array_equal(a.worst_pose, b.worst_pose)


@pytest.mark.slow  # a Dask cluster of processes, a worker killed
def test_a_worker_killed_mid_sweep_changes_nothing(tmp_path):
    # Two trials of benchmarks/dask_worker_loss.py (its default, 10 trials, is the full check):
    # 2 worker processes, SIGKILL to one after the first and second finished task, 4e5 poses in 16 tasks.
    require_module("distributed", "pip install parastiff[distributed]")
    script = Path(__file__).resolve().parents[1] / "benchmarks" / "dask_worker_loss.py"
    env = dict(os.environ, PYTHONPATH=str(Path(parastiff.__file__).resolve().parents[1]))
    try:
        done = subprocess.run(
            [sys.executable, str(script), "--trials", "2"], capture_output=True, text=True, timeout=KILL_TIMEOUT, env=env, cwd=tmp_path
        )
    except subprocess.TimeoutExpired as exc:
        pytest.fail(f"the sweep with a killed worker hung for {KILL_TIMEOUT} s: {exc.stdout!r}")
    assert done.returncode == 0, done.stdout + done.stderr[-2000:]
    assert "2 of 2 trials gave the local numbers bit for bit" in done.stdout


def unused_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.mark.slow  # Dask's connect timeout
def test_an_unreachable_scheduler_is_one_line_after_the_connect_timeout(grid, geometries, monkeypatch):
    require_module("distributed", "pip install parastiff[distributed]")
    from parastiff.workspace import distributed as runner

    monkeypatch.setattr(runner, "CONNECT_TIMEOUT", 2.0)
    address = f"tcp://127.0.0.1:{unused_port()}"
    start = time.monotonic()
    with pytest.raises(ClusterError, match=rf"^scheduler: cannot reach the Dask scheduler at '{address}' within 2 s") as info:
        sweep_designs(DESIGNS[:1], grid, geometries=geometries[:1], scheduler=address)
    assert time.monotonic() - start < 30  # the connect timeout, not distributed's default of 30 s or a hang
    assert "\n" not in str(info.value)


@pytest.mark.slow  # a Dask cluster
def test_a_cluster_without_workers_fails_in_one_line(grid, geometries, monkeypatch):
    require_module("distributed", "pip install parastiff[distributed]")
    from distributed import LocalCluster

    from parastiff.workspace import distributed as runner

    monkeypatch.setattr(runner, "NO_WORKER_TIMEOUT", 1.0)
    with LocalCluster(n_workers=0, processes=False, dashboard_address=None) as cluster:
        with pytest.raises(ClusterError, match=r"^no Dask worker left at \S+ for 1 s \(9 of 9 sweep tasks unfinished\)$"):
            sweep_designs(DESIGNS[:1], grid, geometries=geometries[:1], chunk_size=1000, scheduler=cluster.scheduler_address)


def test_sweep_and_distributed_share_tasks_without_importing_each_other():
    workspace = Path(parastiff.__file__).parent / "workspace"

    def imported(name: str, top_level_only: bool) -> set[str]:
        tree = ast.parse((workspace / f"{name}.py").read_text(encoding="utf-8"))
        nodes = tree.body if top_level_only else list(ast.walk(tree))
        return {n.module or "" for n in nodes if isinstance(n, ast.ImportFrom) and n.level == 1}

    assert "tasks" in imported("sweep", True) and "tasks" in imported("distributed", True)
    assert "sweep" not in imported("distributed", False)
    assert not imported("tasks", False) & {"sweep", "distributed"}
    assert "distributed" not in imported("sweep", True)  # dask is optional: imported only when a scheduler is given


@pytest.mark.slow  # Dask's connect timeout
def test_a_scheduler_address_that_never_answers_in_dasks_protocol_fails_in_one_line(monkeypatch):
    # An HTTP server on loopback accepts the TCP connection and never speaks Dask's protocol:
    # the connection must give up at the deadline (timeout + grace, here 1 s + 1 s) with a
    # ClusterError, not hang. Bounded: the server is ours, on 127.0.0.1, killed at the end.
    require_module("distributed", "pip install parastiff[distributed]")
    import socket
    import subprocess
    import sys
    import time

    from parastiff.errors import ClusterError
    from parastiff.workspace import distributed

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    server = subprocess.Popen(
        [sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    try:
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
                break
            except OSError:
                time.sleep(0.05)
        monkeypatch.setattr(distributed, "CONNECT_TIMEOUT", 1.0)
        monkeypatch.setattr(distributed, "CONNECT_GRACE", 1.0)
        start = time.monotonic()
        with pytest.raises(ClusterError, match=r"cannot reach the Dask scheduler at 'tcp://127\.0\.0\.1:\d+' within 1 s"):
            distributed.connect(f"tcp://127.0.0.1:{port}")
        assert time.monotonic() - start < 8.0
    finally:
        server.kill()
        server.wait(timeout=10)


@pytest.mark.slow  # a Dask scheduler and worker as processes, the scheduler killed
def test_a_scheduler_killed_mid_sweep_is_one_cluster_error(grid, geometries):
    require_module("distributed", "pip install parastiff[distributed]")
    port = unused_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    scheduler = subprocess.Popen(
        [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], **quiet
    )
    worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1", "--no-dashboard"], **quiet)
    big = WorkspaceGrid.product(
        {"x": np.linspace(-0.1, 0.1, 50), "y": np.linspace(-0.1, 0.1, 50), "yaw": np.linspace(-0.3, 0.3, 160)},
        parastiff.load("paper_6sps").home_pose.as_vector(),
    )
    killed: list[float] = []

    def kill_the_scheduler(done: int, total: int) -> None:  # after the first finished task: mid-sweep
        if not killed:
            scheduler.kill()
            killed.append(time.monotonic())

    try:
        with pytest.raises(ClusterError) as info:
            sweep_designs(DESIGNS[:1], big, geometries=geometries[:1], chunk_size=20000, scheduler=address, progress=kill_the_scheduler)
    finally:
        for process in (worker, scheduler):
            process.kill()
            process.wait(KILL_TIMEOUT)
    assert killed, "the sweep ended before a task finished"
    message = str(info.value)
    assert "\n" not in message and message.startswith("lost the connection to the Dask scheduler at tcp://127.0.0.1:")
    assert "sweep tasks unfinished" in message
