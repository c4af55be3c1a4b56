"""Every option and argument checked up front with a message naming it; strict JSON; one-line errors, exit 2."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.cli import main
from parastiff.errors import InvalidInputError
from parastiff.reports.jsonout import NOT_FINITE, ZERO_WRENCH_VWI, dumps, strict, undefined
from parastiff.spatial import Pose
from parastiff.workspace.grid import WorkspaceGrid, plane_grid
from parastiff.workspace.maps import MAX_MAP_POSES, map_steps, vwi_map

from .conftest import require_module

HOME = [0.0, 0.0, 0.43, 0.0, 0.0, 0.0]
"""The paper 6-SPS's home pose (Table 2 pose 1) [m, rad]."""

ZERO = "0,0,0,0,0,0"
"""A zero wrench [N, N m]."""


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def strict_json(text: str):
    """Parse ``text`` refusing NaN, Infinity and -Infinity (which json.loads accepts by default)."""

    def refuse(constant: str) -> None:
        raise AssertionError(f"not JSON: {constant}")

    return json.loads(text, parse_constant=refuse)


def assert_one_line_error(code, err, *fragments):
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("parastiff") and "Traceback" not in err, err
    for fragment in fragments:
        assert fragment in err, err


# --- Failures measured before: each now refused with one line naming the option -----------------------------


def test_pose_dividing_by_zero(capsys):
    # Before: ZeroDivisionError traceback.
    code, _, err = run(capsys, "analyze", "--pose", "0,0,0.43,pi/0,0,0")
    assert_one_line_error(code, err, "--pose", "'pi/0' divides by zero")


def test_pose_coordinate_given_twice(capsys):
    code, _, err = run(capsys, "analyze", "spherical_3ups_3us", "--pose", "roll=0.1,roll=0.2")
    assert_one_line_error(code, err, "--pose", "roll is given twice")


def test_map_steps_too_large_is_refused_before_any_allocation(capsys):
    # Before: numpy tried to allocate 74.5 GiB. The check comes before the model is loaded.
    code, _, err = run(capsys, "map", "--steps", "100000", "--no-png")
    assert_one_line_error(code, err, "--steps 100000,100000", "10,000,000,000 poses", "TiB of memory", f"{MAX_MAP_POSES:,}")


@pytest.mark.parametrize(("steps", "fragment"), [("1", ">= 2"), ("0,5", ">= 2"), ("3,4,5", "one or two"), ("a", "integers")])
def test_map_steps_malformed(capsys, steps, fragment):
    code, _, err = run(capsys, "map", "--steps", steps, "--no-png")
    assert_one_line_error(code, err, "--steps", fragment)


@pytest.mark.parametrize("value", ["0", "0.1,-0.1", "0.1,0.2,0.3,0.3"])
def test_map_range_not_increasing(capsys, value):
    code, _, err = run(capsys, "map", "--range", value, "--steps", "3", "--no-png")
    assert_one_line_error(code, err, "--range", "increasing")


def test_vwi_map_api_refuses_too_many_poses_and_bad_steps(paper_mech):
    with pytest.raises(InvalidInputError, match=r"steps 100000,100000 asks for 10,000,000,000 poses"):
        vwi_map(paper_mech, "xy", (-0.1, 0.1, -0.1, 0.1), 100000)
    assert map_steps(4000) == (4000, 4000)  # the limit itself is allowed
    with pytest.raises(InvalidInputError, match="steps must be one or two integers >= 2"):
        vwi_map(paper_mech, "xy", (-0.1, 0.1, -0.1, 0.1), 2.5)
    with pytest.raises(InvalidInputError, match="progress must be a callable"):
        vwi_map(paper_mech, "xy", (-0.1, 0.1, -0.1, 0.1), 3, progress="yes")


@pytest.mark.parametrize("steps", [2.5, "abc", True, [3, 4, 5], [1, 3], None])
def test_plane_grid_steps(steps):
    with pytest.raises(InvalidInputError, match="steps must be one or two integers >= 2"):
        plane_grid("xy", HOME, (-0.1, 0.1, -0.1, 0.1), steps)


def test_plane_grid_and_workspace_grid_argument_types():
    with pytest.raises(InvalidInputError, match="unknown plane"):
        plane_grid(["xy"], HOME, (-0.1, 0.1, -0.1, 0.1), 3)  # type: ignore[arg-type]
    with pytest.raises(InvalidInputError, match="mapping of coordinate names"):
        WorkspaceGrid.product([("x", [0.0, 1.0])], HOME)  # type: ignore[arg-type]
    with pytest.raises(InvalidInputError, match="grid axis x: values must be numbers"):
        WorkspaceGrid.product({"x": ["a", "b"]}, HOME)
    grid = WorkspaceGrid.product({"x": [0.0, 0.01]}, HOME)
    for size in ("2", 1.5, 0, True):
        with pytest.raises(InvalidInputError, match="chunk size must be a positive integer"):
            list(grid.chunks(size))  # type: ignore[arg-type]
    assert list(grid.chunks(np.int64(1))) == [(0, 1), (1, 2)]


@pytest.mark.parametrize(
    ("axis", "fragment"),
    [
        ("x=0:1:-5", "-5 is outside 1..10,000,000"),
        ("x=0:1:0", "0 is outside"),
        ("x=0:1:20000000", "outside"),
        ("x=0:1:2.5", "not an integer"),
        ("x=0:pi/0:3", "divides by zero"),
    ],
)
def test_sweep_axis_counts(capsys, axis, fragment):
    # Before: ValueError traceback from numpy.linspace for a negative N.
    code, _, err = run(capsys, "sweep", "--axis", axis)
    assert_one_line_error(code, err, "--axis x", fragment)


def test_sweep_axis_given_twice_and_chunk(capsys):
    code, _, err = run(capsys, "sweep", "--axis", "x=0:0.01:3", "--axis", "x=0:0.02:3")
    assert_one_line_error(code, err, "--axis coordinate once")
    for chunk in ("0", "-3", str(1 << 30)):
        code, _, err = run(capsys, "sweep", "--axis", "x=0:0.01:3", "--chunk", chunk)
        assert_one_line_error(code, err, "--chunk", "outside 1..8,388,608")


@pytest.mark.parametrize(
    "address",
    ["foo", "localhost:8786", "http://localhost:8786", "tcp://localhost", "tcp://localhost:0", "tcp://localhost:99999", "tcp://a b:1"],
)
def test_scheduler_address_form_is_checked_up_front(capsys, address):
    code, _, err = run(capsys, "sweep", "--axis", "x=0:0.01:3", "--scheduler", address)
    assert_one_line_error(code, err, "--scheduler needs a Dask scheduler address", "tcp://127.0.0.1:8786", repr(address))


@pytest.mark.parametrize(
    "fault",
    [OSError("Timed out trying to connect to tcp://127.0.0.1:1 after 30 s\nsecond line"), MemoryError("Unable to allocate 3.00 EiB")],
)
def test_whatever_dask_raises_is_one_line(capsys, monkeypatch, fault):
    # Connecting is Dask's job; whatever it raises (a timeout, garbage from a server that is not a scheduler) is one line.
    import parastiff.workspace.distributed as distributed

    def failing(*args, **kwargs):
        raise fault

    monkeypatch.setattr(distributed, "run_tasks", failing)
    code, _, err = run(capsys, "sweep", "--axis", "x=0:0.01:3", "--scheduler", "tcp://127.0.0.1:1")
    assert_one_line_error(code, err, "--scheduler tcp://127.0.0.1:1:", f"{type(fault).__name__}: {str(fault).splitlines()[0]}")


@pytest.mark.parametrize(
    ("option", "value", "fragment"),
    [
        ("--tolerance", "nan", "--tolerance"),
        ("--tolerance", "inf", "--tolerance"),
        ("--tolerance", "-0.01", "--tolerance"),
        ("--elements-per-limb", "0", "--elements-per-limb: 0 is outside 1..1,000"),
        ("--elements-per-limb", "100000", "--elements-per-limb: 100000 is outside"),
        ("--thickness", "nan", "--thickness [m] needs a finite number > 0"),
        ("--frame-diameter", "0", "--frame-diameter [m] needs a finite number > 0"),
        ("--joint-stiffness", "-5", "--joint-stiffness [N/m] needs a finite number > 0"),
    ],
)
def test_validate_options(capsys, option, value, fragment):
    # Before: --tolerance nan exited 0 (every comparison with NaN is false, so the check was off).
    code, _, err = run(capsys, "validate", option, value)
    assert_one_line_error(code, err, fragment)


def test_validate_tolerance_zero_is_accepted_as_a_bound(capsys):
    require_module("openseespy.opensees", "install it with `pip install parastiff[fe]`")
    code, out, _ = run(capsys, "validate", "--element", "truss", "--tolerance", "0", "--json")
    payload = strict_json(out)
    assert code == (0 if payload["max_relative_error"] == 0 else 1)  # 0 is a legal (strict) tolerance


# --- Strict JSON and the zero wrench -----------------------------------------------------------------


def test_jsonout_rule():
    payload = {"a": 1.0, "b": float("inf"), "c": [1.0, float("nan")], "d": {"e": np.float64("-inf")}, "n": np.int64(3), "arr": np.ones(2)}
    undefined(payload, "vwi", "why")
    out = strict(payload)
    assert out["b"] is None and out["c"] == [1.0, None] and out["d"] == {"e": None, "status": {"e": NOT_FINITE}}
    assert out["vwi"] is None and out["n"] == 3 and out["arr"] == [1.0, 1.0]
    assert out["status"] == {"vwi": "why", "b": NOT_FINITE, "c": NOT_FINITE}
    assert strict_json(dumps(payload)) == out
    assert dumps([float("nan")]) == "[\n  null\n]"  # no object to hold a reason: still null, never NaN
    assert "status" not in strict({"a": 1.0})


def test_analyze_zero_wrench(capsys):
    # Before: --json printed "vwi": Infinity (not JSON) and the report "VWI = ... inf 1/J".
    code, out, _ = run(capsys, "analyze", "--wrench", ZERO, "--json")
    payload = strict_json(out)
    assert code == 0 and payload["vwi"] is None and payload["status"] == {"vwi": ZERO_WRENCH_VWI}
    assert payload["deflection"] == [0.0] * 6
    code, out, _ = run(capsys, "analyze", "--wrench", ZERO)
    assert code == 0 and f"VWI: undefined ({ZERO_WRENCH_VWI})" in out and "inf" not in out


def test_analyze_json_with_a_load_has_no_status(capsys):
    code, out, _ = run(capsys, "analyze", "--json")
    payload = strict_json(out)
    assert code == 0 and "status" not in payload and payload["vwi"] > 0


def test_map_zero_wrench_says_every_pose_is_fine(capsys, tmp_path):
    # Before: "reachable and regular: 0.0 % of 25 poses" although every pose is reachable and regular.
    base = tmp_path / "m"
    code, out, _ = run(capsys, "map", "--wrench", ZERO, "--steps", "5", "--no-png", "--out", str(base))
    assert code == 0 and "reachable and regular: 100.0 % of 25 poses" in out and f"VWI: undefined at every pose ({ZERO_WRENCH_VWI})" in out
    code, out, _ = run(capsys, "map", "--wrench", ZERO, "--steps", "5", "--no-png", "--out", str(base), "--json")
    summary = strict_json(out)
    assert summary["reachable_fraction"] == 1.0 and summary["best"] is None and summary["status"] == {"best": ZERO_WRENCH_VWI}


def test_map_json_summary(capsys, tmp_path):
    base = tmp_path / "m"
    code, out, _ = run(capsys, "map", "--steps", "3", "--no-png", "--out", str(base), "--json")
    summary = strict_json(out)
    assert code == 0 and summary["files"] == [str(base.with_suffix(".npz")), str(base.with_suffix(".csv"))]
    assert summary["poses"] == 9 and summary["reachable_fraction"] == 1.0 and "status" not in summary
    assert summary["best"]["vwi"] > 0 and set(summary["best"]) == {"x", "y", "vwi"}


def test_map_unreachable_plane_reports_no_best(capsys, tmp_path):
    code, out, _ = run(capsys, "map", "--z", "2", "--steps", "3", "--no-png", "--out", str(tmp_path / "m"), "--json")
    summary = strict_json(out)
    assert code == 0 and summary["reachable_fraction"] == 0.0 and summary["best"] is None and "reachable" in summary["status"]["best"]


def test_sweep_zero_wrench_and_unreachable_grid(capsys):
    code, out, _ = run(capsys, "sweep", "--axis", "x=0:0.01:3", "--wrench", ZERO, "--json")
    result = strict_json(out)["results"][0]
    assert code == 0 and result["worst_vwi"] is None and result["mean_vwi"] is None and result["reachable_fraction"] == 1.0
    assert result["status"] == {"worst_vwi": ZERO_WRENCH_VWI, "mean_vwi": ZERO_WRENCH_VWI} and result["worst_pose"] == HOME
    code, out, _ = run(capsys, "sweep", "--axis", "x=0:0.01:3", "--wrench", ZERO)
    assert code == 0 and "VWI undefined (zero wrench)" in out and "inf" not in out
    code, out, _ = run(capsys, "sweep", "--axis", "z=2:2.1:3", "--json")  # no pose reachable: NaN before, null now
    result = strict_json(out)["results"][0]
    assert result["worst_vwi"] is None and result["worst_pose"] is None and result["reachable_fraction"] == 0.0
    assert set(result["status"]) == {"worst_vwi", "mean_vwi", "worst_pose"}


@pytest.mark.parametrize(
    "argv",
    [["analyze", "--json"], ["info", "--json"], ["info", "mixed_5ups_1us", "--json"], ["sweep", "--axis", "x=0:0.01:3", "--json"]],
)
def test_every_json_output_is_strict(capsys, argv):
    code, out, _ = run(capsys, *argv)
    assert code == 0
    strict_json(out)


def test_check_json_is_strict(capsys):
    path = Path(parastiff.load("paper_6sps").source)
    code, out, _ = run(capsys, "check", str(path), "--json")
    assert code == 0 and strict_json(out)["loads"] is True


def test_validate_json_is_strict(capsys):
    require_module("openseespy.opensees", "install it with `pip install parastiff[fe]`")
    code, out, _ = run(capsys, "validate", "--element", "truss", "--json")
    assert code == 0
    strict_json(out)


# --- The API: wrong types are parastiff errors naming the argument ------------------------------------------


@pytest.mark.parametrize("model", [None, 123, b"paper_6sps", 1.5, ["paper_6sps"]])
def test_load_model_type(model):
    # Before: TypeError from pathlib.
    with pytest.raises(InvalidInputError, match="^model must be a built-in model name or a path"):
        parastiff.load(model)  # type: ignore[arg-type]


def test_load_keyword_types():
    with pytest.raises(InvalidInputError, match="^sidecar must be a path"):
        parastiff.load("paper_6sps", sidecar=3)  # type: ignore[arg-type]
    for dirs in ("models", 5, [None]):
        with pytest.raises(InvalidInputError, match="^package_dirs must be a list of folder paths"):
            parastiff.load("paper_6sps", package_dirs=dirs)  # type: ignore[arg-type]
    assert parastiff.load("paper_6sps", package_dirs=iter([os.getcwd()])).name == "paper_6sps"  # an iterator is read once


@pytest.mark.parametrize(
    "pose",
    [
        np.zeros((2, 3)),
        np.array([HOME]),
        None,
        "0,0,0.43,0,0,0",
        [0, 0, 0.43, 0, 0, "0"],
        [True] * 6,
        np.array(HOME, dtype=object),
        [[0, 0, 0.43], [0, 0, 0]],
    ],
)
def test_at_refuses_what_is_not_six_numbers_in_a_flat_sequence(paper_mech, pose):
    # Before: a 2 x 3 array was flattened into a pose.
    with pytest.raises(InvalidInputError, match="pose must be a Pose, a mapping of coordinate names to numbers, or six real numbers"):
        paper_mech.at(pose)


def test_at_mapping_values_and_keys(all_mechs):
    mech = all_mechs["spherical_3ups_3us"]
    with pytest.raises(InvalidInputError, match="pose coordinate roll must be a real number"):
        mech.at({"roll": "0.1"})
    with pytest.raises(InvalidInputError, match="pose coordinate roll must be a real number"):
        mech.at({"roll": True})
    with pytest.raises(InvalidInputError, match="unknown pose coordinates 1, 'rol'"):
        mech.at({1: 0.1, "rol": 0.1})


def test_at_still_accepts_every_documented_form(paper_mech):
    expected = np.array(HOME)
    for pose in (
        HOME,
        tuple(HOME),
        np.array(HOME),
        np.array(HOME, dtype=np.float32),
        [0, 0, np.float32(0.43), 0, 0, np.int64(0)],
        Pose.from_vector(HOME),
    ):
        # float32 0.43 differs from the float64 0.43 by ~1e-8 m: the tolerance allows that rounding.
        assert np.abs(paper_mech.at(pose).pose.as_vector() - expected).max() < 1e-7
    assert (
        np.abs(paper_mech.at(dict(zip(("x", "y", "z", "roll", "pitch", "yaw"), HOME, strict=True))).pose.as_vector() - expected).max()
        < 1e-12
    )


def test_compare_argument_types(paper_mech):
    from parastiff.fe import compare

    cfg = paper_mech.home()
    for kwargs, fragment in [
        ({"options": "beam"}, "options must be an FEOptions"),
        ({"analytic": 3}, "analytic must be a StiffnessResult"),
        ({"label": 3}, "label must be a string"),
    ]:
        with pytest.raises(InvalidInputError, match=fragment):
            compare(cfg, (0, 0, -1, 0, 0, 0), **kwargs)
    with pytest.raises(InvalidInputError, match="cfg must be a Configuration"):
        compare(paper_mech, (0, 0, -1, 0, 0, 0))  # type: ignore[arg-type]


# --- Every subcommand's error path: exit 2, one line, no traceback -------------------------------------------


@pytest.fixture
def bad_files(tmp_path):
    (tmp_path / "junk.urdf").write_text("not xml")
    (tmp_path / "bare.urdf").write_text('<robot name="x"><link name="a"/></robot>')
    return tmp_path


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["analyze", "{d}/junk.urdf"], "malformed XML"),
        (["analyze", "{d}/bare.urdf"], "no sidecar"),
        (["analyze", "--sidecar", "{d}/none.toml", "{d}/bare.urdf"], "cannot read sidecar"),
        (["analyze", "--wrench", "a,b,c,d,e,f"], "--wrench"),
        (["info", "{d}/junk.urdf"], "malformed XML"),
        (["info", "nope"], "no built-in model named 'nope'"),
        (["check", "{d}/none.urdf"], "cannot read model file"),
        (["check", "{d}"], "it is a folder, not a regular file"),
        (["import", "{d}/bare.urdf", "-o", "{d}/out.urdf"], "no sidecar"),
        (["build", "nope"], "unknown built-in models nope"),
        (["map", "--x", "nan", "--steps", "3"], "--x: 'nan' is not finite"),
        (["map", "--roll", "pi/0", "--steps", "3"], "--roll"),
        (["map", "--steps", "3", "--no-png", "--out", "{d}/none/m"], "its folder does not exist"),
        (["sweep", "nope", "--axis", "x=0:1:3"], "no built-in model named 'nope'"),
        (["sweep", "--axis", "x=0:1:3", "--pose", "x=pi/0"], "--pose x"),
        (["sweep", "--axis", "q=0:1:3"], "--axis needs COORD=MIN:MAX:N"),
        (["sweep", "--axis", "x=0:0.01:3", "--param", "nope=1,2"], "nope"),
        (["validate", "--pose", "0,0,0.43,pi/0,0,0"], "--pose"),
    ],
)
def test_error_paths_are_one_line(capsys, bad_files, argv, fragment):
    code, _, err = run(capsys, *[a.format(d=bad_files) for a in argv])
    assert_one_line_error(code, err, fragment.format(d=bad_files))


@pytest.mark.parametrize(
    "argv",
    [
        ["analyze", "{d}/junk.urdf"],
        ["map", "--steps", "100000"],
        ["sweep", "--axis", "x=0:1:-5"],
        ["sweep", "--axis", "x=0:0.01:3", "--scheduler", "http://localhost:8786"],
        ["validate", "--tolerance", "nan"],
        ["analyze", "--pose", "0,0,0.43,pi/0,0,0"],
    ],
)
def test_error_in_a_process_is_one_line_without_native_output(bad_files, argv):
    src = Path(parastiff.__file__).resolve().parents[1]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(src), os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run(
        [sys.executable, "-m", "parastiff", *[a.format(d=bad_files) for a in argv]],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
        cwd=bad_files,
    )
    assert done.returncode == 2, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("parastiff: error: "), done.stderr
    assert done.stdout == ""


def test_strict_json_catches_what_plain_json_lets_through():
    # The reason for allow_nan=False and the walk: json.dumps writes these by default, and json.loads reads them back.
    assert json.dumps({"v": math.inf}) == '{"v": Infinity}'
    with pytest.raises(AssertionError, match="not JSON: Infinity"):
        strict_json('{"v": Infinity}')


def test_out_of_memory_is_one_line(capsys, monkeypatch):
    from parastiff.cli.commands import info

    def exhausted(args):
        raise MemoryError("Unable to allocate 74.5 GiB for an array with shape (10000000000,) and data type int64")

    monkeypatch.setattr(info, "run", exhausted)
    code, _, err = run(capsys, "info")
    assert_one_line_error(code, err, "out of memory (Unable to allocate 74.5 GiB")


def test_map_out_naming_a_device_or_fifo_is_refused_before_anything_is_written(tmp_path, capsys):
    # --out /dev/full used to put /dev/full.npz, .csv and .png beside the device node; a FIFO
    # made in tmp_path stands for it here (no test touches /dev): refused, one line, nothing written.
    import os

    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    assert main(["map", "--steps", "5", "--out", str(fifo)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is a device, FIFO or socket" in err[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pipe"]


@pytest.mark.parametrize(
    "argv",
    [
        ["check", "{fifo}"],
        ["import", "{fifo}", "-o", "{out}"],
        ["analyze", "{fifo}"],
        ["info", "{fifo}"],
        ["check", "{urdf}", "--sidecar", "{fifo}"],
        ["import", "{urdf}", "--sidecar", "{fifo}", "-o", "{out}"],
        ["analyze", "{urdf}", "--sidecar", "{fifo}"],
    ],
    ids=["check", "import", "analyze", "info", "check-sidecar", "import-sidecar", "analyze-sidecar"],
)
def test_a_fifo_as_model_or_sidecar_is_refused_before_it_is_opened(tmp_path, argv):
    # Opening a FIFO blocks until a writer comes: each command refuses it from its file type, in one
    # line with status 2 (check: unreadable), within the timeout rather than forever.
    fifo = tmp_path / "robot.urdf.fifo"
    os.mkfifo(fifo)
    urdf = Path(__file__).resolve().parent / "data" / "third_party" / "mlayek21_stewart" / "Stewart.urdf"
    args = [a.format(fifo=fifo, urdf=urdf, out=tmp_path / "out.urdf") for a in argv]
    done = subprocess.run([sys.executable, "-m", "parastiff", *args], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, (done.returncode, done.stdout, done.stderr)
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and ("not a regular file" in lines[0] or "no model file" in lines[0]), lines  # info, analyze: not a file
    assert not (tmp_path / "out.urdf").exists()


def test_a_map_into_a_missing_folder_is_refused_before_it_is_computed(capsys, monkeypatch, tmp_path):
    # The folder is checked first: the computation (here replaced by a failure) never starts.
    import parastiff.workspace.maps as maps

    def computed(*args, **kwargs):
        raise AssertionError("the map was computed before its output folder was checked")

    monkeypatch.setattr(maps, "vwi_map", computed)
    code, _, err = run(capsys, "map", "--steps", "2001", "--out", str(tmp_path / "none" / "m"))
    assert_one_line_error(code, err, "its folder does not exist")


@pytest.mark.parametrize("wrench", ["1e300,0,0,0,0,0", "1e308,1e308,-1e308,1e308,1e308,1e308"])
def test_an_overflowing_wrench_gives_no_traceback(tmp_path, wrench):
    # The strain energies overflow to infinity: the weak-link ranking (which treats energies tied to
    # 1e-9 as equal) must still order them, not fail on inf / inf.
    done = subprocess.run(
        [sys.executable, "-m", "parastiff", "analyze", "--wrench", wrench, "--json", "--breakdown"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert "Traceback" not in done.stderr and done.returncode in (0, 2), (done.returncode, done.stderr[-800:])
