"""analyze_many refuses what it cannot analyse by name, and refuses outputs that would not fit in memory before allocating them."""

from __future__ import annotations

import tempfile
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from parastiff.batch import analyze_many, memory
from parastiff.errors import InvalidInputError, MemoryLimitError, ParastiffError

W = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0]


@pytest.fixture(scope="module")
def home(paper_mech) -> np.ndarray:
    return np.tile(paper_mech.home_pose.as_vector(), (3, 1))


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda h: h + 0j, "got a complex array"),
        (lambda h: h.astype(bool), "got a bool array"),
        (lambda h: np.ma.masked_array(h, mask=np.eye(3, 6, dtype=bool)), "masked array"),
        (lambda h: np.ma.masked_array(h), "masked array"),  # even unmasked: its mask would be dropped silently elsewhere
        (lambda h: h.astype(object), "got an object array"),
        (lambda h: h.astype(str), "got a string array"),
        (lambda h: h[None], r"got shape \(1, 3, 6\)"),
        (lambda h: h[:, :5], r"got shape \(3, 5\)"),
        (lambda h: [[1.0, 2.0], [3.0]], "N x 6 array of real numbers"),
    ],
)
def test_poses_of_the_wrong_kind_are_refused_by_name(paper_mech, home, make, message):
    with pytest.raises(InvalidInputError, match=rf"^poses must .*{message}"):
        paper_mech.analyze_many(make(home), W)


def test_integer_and_single_precision_poses_are_accepted(paper_mech, home):
    reference = analyze_many(paper_mech, home, W)
    # float32 rounds the pose (~1e-8 relative): the VWI of these home poses moves by less than 1e-6 relative
    np.testing.assert_allclose(analyze_many(paper_mech, home.astype(np.float32), W).vwi, reference.vwi, rtol=1e-6)
    assert analyze_many(paper_mech, np.zeros((2, 6), dtype=np.int32), W).unreachable.all()  # the base plane: out of reach


@pytest.mark.parametrize("wrench", [np.array(W) + 0j, np.array(W, dtype=bool), np.ma.masked_array(W), np.array(W, dtype=object)])
def test_wrench_of_the_wrong_kind_is_refused(paper_mech, home, wrench):
    with pytest.raises(InvalidInputError, match="^wrench must"):
        analyze_many(paper_mech, home, wrench)


@pytest.mark.parametrize(
    "option, value, message",
    [
        ("stiffness", 1, "stiffness must be True or False, got 1"),
        ("forces", "yes", "forces must be True or False, got 'yes'"),
        ("parallel", None, "parallel must be True or False"),
        ("solve", "xyz", "solve must be a sequence of pose coordinate names"),
        ("solve", 3, "solve must be a sequence"),
        ("solve", ("x", "x"), "named twice"),
        ("solve", ("w",), "unknown pose coordinates w"),
        ("max_condition", -1.0, "max_condition must be a positive finite number, got -1.0"),
        ("max_condition", float("nan"), "max_condition must be a positive finite number"),
        ("max_condition", float("inf"), "max_condition must be a positive finite number"),
        ("max_condition", "1e8", "max_condition must be a positive finite number, got '1e8'"),
        ("max_condition", True, "max_condition must be a positive finite number"),
        ("backend", 3, "backend must be one of auto, numba, numpy, got 3"),
        ("backend", "gpu", "backend must be one of auto, numba, numpy, got 'gpu'"),
        ("chunk_size", 0, "chunk_size must be a positive integer, got 0"),
        ("chunk_size", 2.5, "chunk_size must be a positive integer, got 2.5"),
        ("chunk_size", "4", "chunk_size must be a positive integer"),
        ("chunk_size", True, "chunk_size must be a positive integer, got True"),
        ("progress", 3, "progress must be a callable"),
    ],
)
def test_options_of_the_wrong_type_or_value_raise_invalid_input(paper_mech, home, option, value, message):
    with pytest.raises(InvalidInputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        analyze_many(paper_mech, home, W, **{option: value})


def test_numpy_scalars_are_accepted_as_options(paper_mech, home):
    res = analyze_many(paper_mech, home, W, stiffness=np.bool_(True), chunk_size=np.int64(2), max_condition=np.float64(1e8))
    assert res.ok.all() and res.stiffness_matrix is not None


def fake_system(tmp_path, monkeypatch, meminfo_kb: int | None, v2: tuple[str, str] | None = None, v1: tuple[str, str] | None = None):
    """Point the memory module at files in a new folder under tmp_path; a None leaves its files absent."""
    folder = Path(tempfile.mkdtemp(dir=tmp_path))
    meminfo = folder / "meminfo"
    if meminfo_kb is not None:
        meminfo.write_text(f"MemTotal: 99 kB\nMemAvailable:   {meminfo_kb} kB\n")
    monkeypatch.setattr(memory, "MEMINFO", meminfo)
    for attr, values in (("CGROUP_V2", v2), ("CGROUP_V1", v1)):
        files = (folder / f"{attr}.limit", folder / f"{attr}.usage")
        if values is not None:
            for f, v in zip(files, values, strict=True):
                f.write_text(v + "\n")
        monkeypatch.setattr(memory, attr, files)


def test_available_memory_is_the_least_of_meminfo_and_the_cgroup(tmp_path, monkeypatch):
    fake_system(tmp_path, monkeypatch, 8_000_000, v2=("4000000000", "3000000000"))
    assert memory.available_bytes() == 1_000_000_000  # cgroup v2: 4e9 limit - 3e9 used < 8e9 B MemAvailable
    fake_system(tmp_path, monkeypatch, 8_000_000, v2=("max", "3000000000"))
    assert memory.available_bytes() == 8_192_000_000  # no v2 limit: MemAvailable, 8e6 kB x 1024
    fake_system(tmp_path, monkeypatch, 8_000_000, v1=("9223372036854771712", "1876000768"))
    assert memory.available_bytes() == 8_192_000_000  # v1's "no limit" is a number near 2^63
    fake_system(tmp_path, monkeypatch, 8_000_000, v1=("2000000000", "500000000"))
    assert memory.available_bytes() == 1_500_000_000
    fake_system(tmp_path, monkeypatch, None)
    assert memory.available_bytes() is None  # nothing readable: no bound, no check


def test_outputs_that_do_not_fit_are_refused_before_allocating(paper_mech, tmp_path, monkeypatch):
    # 1e8 poses with K: 1e8 x (65 + 288 + 48 for the copy of a broadcast input) B = 40.1 GB > 16.4 GB
    fake_system(tmp_path, monkeypatch, 16_000_000, v2=("max", "0"))
    poses = np.broadcast_to(paper_mech.home_pose.as_vector(), (100_000_000, 6))
    tracemalloc.start()
    with pytest.raises(
        MemoryLimitError, match=r"^analyze_many of 100000000 poses with stiffness needs 40\.1 GB but 16\.4 GB is available"
    ) as info:
        analyze_many(paper_mech, poses, W, stiffness=True)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 1_000_000, f"{peak} B allocated before the refusal"  # nothing of size N (N x 8 B would be 800 MB)
    assert info.value.required == 100_000_000 * (65 + 288 + 48) and info.value.available == 16_384_000_000
    assert isinstance(info.value, ParastiffError) and "\n" not in str(info.value)
    # the same call's outputs without K (65 B/pose + the copy: 11.3 GB) fit and are not refused by the check
    assert (
        memory.required_bytes(
            100_000_000, 6, stiffness=False, forces=False, copied=True, solved=False, chunk_size=1 << 22, numpy_chunk=None
        )
        < 16.4e9
    )


def test_a_hundred_million_poses_with_stiffness_are_refused_on_this_machine(paper_mech):
    need = memory.required_bytes(
        100_000_000, 6, stiffness=True, forces=False, copied=True, solved=False, chunk_size=1 << 22, numpy_chunk=None
    )
    free = memory.available_bytes()
    if free is None or free >= need:
        pytest.skip(f"this machine has {free} B available, enough for {need} B")
    poses = np.broadcast_to(paper_mech.home_pose.as_vector(), (100_000_000, 6))
    with pytest.raises(MemoryLimitError, match="needs 40.1 GB but"):
        analyze_many(paper_mech, poses, W, stiffness=True)


def test_numpy_backend_counts_its_chunk_temporaries():
    # 32768-pose chunks of 600 + 400 n B a pose (measured ~2400 B for 6 limbs, tracemalloc)
    base = memory.required_bytes(10**6, 6, stiffness=False, forces=False, copied=False, solved=False, chunk_size=1 << 22, numpy_chunk=None)
    with_numpy = memory.required_bytes(
        10**6, 6, stiffness=False, forces=False, copied=False, solved=False, chunk_size=1 << 22, numpy_chunk=32768
    )
    assert base == 10**6 * 65 and with_numpy - base == 32768 * 3000


def test_a_call_takes_at_most_half_of_the_available_memory_unless_told(paper_mech, tmp_path, monkeypatch):
    # 3e7 poses with K and a copied input: 3e7 x 401 B = 12.0 GB of 16.4 GB available: over the default
    # half (8.2 GB), under a share of 0.9 (the call then runs its check and goes on, so only the check
    # is called here).
    fake_system(tmp_path, monkeypatch, 16_000_000, v2=("max", "0"))
    need = 30_000_000 * (65 + 288 + 48)
    monkeypatch.delenv("PARASTIFF_MEMORY_SHARE", raising=False)
    with pytest.raises(MemoryLimitError, match=r"needs 12\.0 GB but 16\.4 GB is available .* may take 50 % \(PARASTIFF_MEMORY_SHARE\)"):
        memory.require_memory(need, "analyze_many of 30000000 poses")
    monkeypatch.setenv("PARASTIFF_MEMORY_SHARE", "0.9")
    memory.require_memory(need, "analyze_many of 30000000 poses")  # 12.0 <= 0.9 x 16.4 GB: accepted
    for bad in ("0", "1.5", "half", "nan"):
        monkeypatch.setenv("PARASTIFF_MEMORY_SHARE", bad)
        with pytest.raises(InvalidInputError, match="PARASTIFF_MEMORY_SHARE"):
            memory.require_memory(need, "analyze_many")
