"""Design synthesis: the spec, the candidates (xacro's own output), the indices, the gradients, and optima checked independently.

The brute-force oracle takes from parastiff only the joint points of one rendered candidate
(checked to scale with the platform radius against a second rendering) and computes its own
K = sum E A / L s s^T with numpy over a grid of the two variables.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.synthesis import design, read_spec
from parastiff.synthesis.candidates import CandidateCache
from parastiff.synthesis.evaluate import evaluate
from parastiff.synthesis.optimize import STEP, Problem
from parastiff.workspace.map_indices import MAP_INDICES, MapLoad

SPS = "SPS,SPS,SPS,SPS,SPS,SPS"
PROBLEM = {
    "template": "stewart_gough",
    "args": {"limb_types": SPS, "min_length": 0.05, "max_length": 1.0},
    "variables": {"height": [0.1, 0.5], "platform_radius": [0.08, 0.2]},
    "workspace": {"x": [-0.01, 0.01, 3], "yaw": [-0.05, 0.05, 3]},
    "objective": {"maximize": "stiffness_x"},
    "constraint": [{"index": "stiffness_z", "min": 9.5e9}],
}
"""Stiff sideways against stiff upwards: lowering the platform trades one for the other, so the bound on
stiffness_z is active at the optimum."""

ROD_AREA = math.pi * 0.06**2 / 4  # the template's default diameter
YOUNG = 2.1e11


def rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def own_stiffness(base: np.ndarray, local: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """K = sum E A / L $ $^T of SPS legs at a pose (the paper's eq. 11, the test's own numpy)."""
    rotation, p = rpy(*pose[3:]), pose[:3]
    tips = local @ rotation.T + p
    axis = tips - base
    lengths = np.linalg.norm(axis, axis=1)
    s = axis / lengths[:, None]
    lines = np.hstack([s, np.cross(tips - p, s)])
    return (lines.T * (YOUNG * ROD_AREA / lengths)) @ lines


def test_a_candidate_is_xacros_own_output_rendered_once():
    spec = read_spec(PROBLEM)
    cache = CandidateCache(spec)
    values = {"height": 0.31, "platform_radius": 0.137}
    candidate = cache.candidate(values)
    assert cache.candidate(dict(values)) is candidate and cache.renders == 1  # cached by arguments
    command = [str(Path(sys.executable).parent / "xacro"), str(spec.template), *(f"{k}:={v}" for k, v in spec.arguments(values).items())]
    text = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    # the same document: every element and attribute (comments aside) of xacro's command line and of the candidate
    assert elements(candidate.urdf) == elements(text)


def elements(text: str) -> list[tuple[str, list[tuple[str, str]]]]:
    import xml.etree.ElementTree as ET

    return [(e.tag, sorted(e.attrib.items())) for e in ET.fromstring(text).iter()]


def test_the_stiffness_indices_are_those_of_the_single_pose_k():
    """Every K index of the registry at three poses against the single-pose path's K (1e-12: the batch agrees to rounding)."""
    mech = parastiff.load("paper_6sps")
    poses = mech.home_pose.as_vector() + np.array(
        [[0, 0, 0, 0, 0, 0], [0.02, -0.01, 0.01, 0.05, 0, 0.1], [-0.01, 0.02, -0.02, 0, -0.08, 0]]
    )
    load = MapLoad(np.array([0, 0, -1.0, 0, 0, 0]))
    for row, pose in enumerate(poses):
        k = mech.at(pose).stiffness_matrix
        c = np.linalg.inv(k)
        s = np.diag([1, 1, 1, 1 / mech.characteristic_length, 1 / mech.characteristic_length, 1 / mech.characteristic_length])
        expected = {
            "min_translational_stiffness": np.linalg.eigvalsh(k[:3, :3])[0],
            "min_rotational_stiffness": np.linalg.eigvalsh(k[3:, 3:])[0],
            "translational_condition": np.linalg.cond(k[:3, :3]),
            "rotational_condition": np.linalg.cond(k[3:, 3:]),
            "condition": np.linalg.cond(s @ k @ s),
            **{f"stiffness_{a}": 1.0 / c[j, j] for j, a in enumerate(["x", "y", "z", "rx", "ry", "rz"])},
        }
        for name, value in expected.items():
            got = np.asarray(MAP_INDICES[name].evaluate(mech, poses, load)[0])[row]
            got = got.min() if np.ndim(got) else got
            assert got == pytest.approx(value, rel=1e-9), name


def test_the_leg_indices_are_those_of_the_configuration():
    mech = parastiff.load("paper_6sps")
    pose = mech.home_pose.as_vector() + [0.03, -0.02, 0.02, 0.1, -0.05, 0.2]
    cfg = mech.at(pose)
    load = MapLoad(np.array([0, 0, -1.0, 0, 0, 0]))
    lengths = MAP_INDICES["leg_length"].evaluate(mech, pose[None], load)[0][0]
    assert np.allclose(lengths, cfg.limb_lengths(), rtol=0, atol=1e-12)
    home = mech.home()
    d0 = np.array([np.subtract(lk.platform_point, lk.base_point) for lk in home.limbs])
    d = np.array([np.subtract(lk.platform_point, lk.base_point) for lk in cfg.limbs])
    d0, d = d0 / np.linalg.norm(d0, axis=1)[:, None], d / np.linalg.norm(d, axis=1)[:, None]
    base_angle = np.degrees(np.arccos((d * d0).sum(axis=1)))
    platform_angle = np.degrees(np.arccos(((d @ cfg.pose.rotation) * (d0 @ home.pose.rotation)).sum(axis=1)))
    angles = MAP_INDICES["joint_angle"].evaluate(mech, pose[None], load)[0][0]
    assert np.allclose(angles, np.concatenate([base_angle, platform_angle]), rtol=0, atol=1e-9)
    # the smallest distance between two legs, by sampling each pair of segments densely (error below the sample step squared)
    t = np.linspace(0.0, 1.0, 801)
    points = [np.asarray(lk.base_point) + t[:, None] * np.subtract(lk.platform_point, lk.base_point) for lk in cfg.limbs]
    sampled = min(np.linalg.norm(points[i][:, None] - points[j][None], axis=2).min() for i in range(6) for j in range(i + 1, 6))
    clearance = MAP_INDICES["leg_clearance"].evaluate(mech, pose[None], load)[0][0]
    assert clearance <= sampled + 1e-12 and sampled - clearance < 1e-6


def test_the_limited_batchs_k_is_the_relaxed_records_where_every_pose_is_reachable():
    # the evaluation reads K from the batch with every limit on when all its poses pass (one
    # batch instead of two): the limits decide the status, not K, so the two are equal bit for bit
    from parastiff.batch import analyze_many
    from parastiff.synthesis.evaluate import Memo, evaluate

    spec = read_spec({**PROBLEM, "workspace": {"x": [-0.02, 0.02, 5], "y": [-0.02, 0.02, 5], "yaw": [-0.1, 0.1, 5]}})
    candidate = CandidateCache(spec).candidate({"height": 0.3, "platform_radius": 0.15})
    poses = candidate.poses(spec.offsets)
    limited = analyze_many(candidate.mechanism.batch_geometry, poses, spec.wrench, stiffness=True)
    relaxed = analyze_many(candidate.relaxed, poses, spec.wrench, stiffness=True)
    assert (np.asarray(limited.status) == 0).all()
    np.testing.assert_array_equal(limited.stiffness_matrix, relaxed.stiffness_matrix)
    memo = Memo()
    shared = evaluate(candidate, spec, memo=memo)
    assert shared.unreachable is None and "stiffness" in memo.shared
    own = Memo(shared={"stiffness": (np.asarray(relaxed.stiffness_matrix), np.asarray(relaxed.status))})
    np.testing.assert_array_equal(evaluate(candidate, spec, memo=own).margins, shared.margins)


def test_f1_from_the_evaluations_batch_is_frequencies_manys_first():
    # f1 reads K and the statuses from the evaluation's batch with every limit on (its
    # wrench plays no part in either) instead of analysing the poses again, and takes the
    # smallest omega^2 alone by Laguerre's iteration: frequencies_many's first column to
    # rounding (1e-15 measured, 1e-12 asserted), and the same NaN where a pose is beyond a stroke
    from parastiff.synthesis.evaluate import Memo, index_values

    spec = read_spec(
        {
            **PROBLEM,
            "args": {**PROBLEM["args"], "max_length": 0.33},
            "workspace": {"z": [-0.04, 0.04, 5], "yaw": [-0.1, 0.1, 3]},
            "load": {"wrench": [30.0, -20.0, 400.0, 1.0, -2.0, 3.0]},
            "constraint": [{"index": "f1", "min": 10.0}],
        }
    )
    candidate = CandidateCache(spec).candidate({"height": 0.3, "platform_radius": 0.15})
    poses = candidate.poses(spec.offsets)
    memo = Memo()
    evaluation = evaluate(candidate, spec, memo=memo)
    assert "batch" in memo.shared and evaluation.unreachable is not None  # the highest poses are beyond the stroke
    reference = candidate.mechanism.frequencies_many(poses, payload=spec.payload)
    f1 = index_values(candidate, "f1", poses, spec, memo)[:, 0]
    assert np.isnan(f1).any() and np.isfinite(f1).any()
    np.testing.assert_array_equal(np.isnan(f1), np.isnan(reference.frequencies[:, 0]))
    np.testing.assert_allclose(f1, reference.frequencies[:, 0], rtol=1e-12)


def test_the_compiled_margins_are_the_numpy_ones_bit_for_bit(monkeypatch):
    # one pass a bound (batch/kernels/compiled_margins.py) against numpy's passes: the same
    # operations element by element, so the same bits; with NaN and infinite values the
    # failed margin and the largest float, and the first NaN the worst, as numpy's
    pytest.importorskip("numba")
    import parastiff.synthesis.evaluate as evaluation
    from parastiff.synthesis.spec import Constraint

    spec = read_spec(
        {
            **PROBLEM,
            "args": {**PROBLEM["args"], "base_cone": 60, "platform_cone": 75},
            "workspace": {"x": [-0.02, 0.02, 4], "y": [-0.02, 0.02, 3], "yaw": [-0.1, 0.1, 3]},
            "constraint": [
                {"index": "stiffness_z", "min": 9.5e9},
                {"index": "joint_angle", "max": 30.0},
                {"index": "min_rotational_stiffness", "min": 1e5, "max": 1e9},
                {"index": "leg_clearance", "min": 0.01},
            ],
        }
    )
    candidate = CandidateCache(spec).candidate({"height": 0.3, "platform_radius": 0.15})
    compiled_kernels = evaluation.margin_kernels
    assert compiled_kernels() is not None
    compiled = evaluate(candidate, spec)
    monkeypatch.setattr(evaluation, "margin_kernels", lambda: None)
    reference = evaluate(candidate, spec)
    np.testing.assert_array_equal(compiled.margins, reference.margins)
    assert compiled.bounds == reference.bounds
    rng = np.random.default_rng(3)
    for trial in range(60):  # NaN and infinities through both paths
        values = rng.normal(size=(int(rng.integers(1, 30)), int(rng.integers(1, 5)))) * 10.0 ** float(rng.integers(-3, 9))
        values[rng.random(values.shape) < 0.1] = np.nan
        values[rng.random(values.shape) < 0.05] = np.inf * rng.choice([-1.0, 1.0])
        bound = float(rng.normal())
        constraint = Constraint("stiffness_x", min=bound) if trial % 2 else Constraint("stiffness_x", max=bound)
        found = []
        for kernels in (compiled_kernels, lambda: None):
            monkeypatch.setattr(evaluation, "margin_kernels", kernels)
            bounds, margins = [], []
            evaluation._bound_margins(constraint, values, None, bounds, margins)
            found.append((bounds[0], margins[0]))
        (fast, fast_margin), (slow, slow_margin) = found
        np.testing.assert_array_equal(fast_margin, slow_margin)
        assert fast.pose == slow.pose and (fast.value == slow.value or (np.isnan(fast.value) and np.isnan(slow.value)))


def test_forward_differences_agree_with_central_ones():
    spec = read_spec(PROBLEM)
    problem = Problem(spec, CandidateCache(spec))
    u = np.array([0.37, 0.61])
    forward = np.vstack(problem.jacobians(u))
    central = np.zeros_like(forward)
    h = 1e-5
    for j in range(2):
        step = np.zeros(2)
        step[j] = h
        plus = np.concatenate([problem.samples(u + step), problem.margins(u + step)])
        minus = np.concatenate([problem.samples(u - step), problem.margins(u - step)])
        central[:, j] = (plus - minus) / (2 * h)
    # forward differences are first order: the error is ~STEP times the second derivative (~1e-6 relative here)
    assert np.abs(forward - central).max() < 100 * STEP * np.abs(central).max()


@pytest.fixture(scope="module")
def optimum():
    return design(PROBLEM)


@pytest.mark.slow  # ~9000 grid points of the own numpy stiffness
def test_the_optimum_beats_a_brute_force_grid_of_the_tests_own_stiffness(optimum):
    assert optimum.optimal, optimum.status
    spec = read_spec(PROBLEM)
    cache = CandidateCache(spec)
    probe = cache.candidate({"height": 0.3, "platform_radius": 0.1}).mechanism.batch_geometry
    other = cache.candidate({"height": 0.3, "platform_radius": 0.15}).mechanism.batch_geometry
    assert np.allclose(other.platform_points, probe.platform_points * 1.5, rtol=0, atol=1e-14)  # the joints scale with the radius
    assert np.allclose(other.base_points, probe.base_points, rtol=0, atol=1e-15)  # rounding of the frames only
    base = np.asarray(probe.base_points)

    def grid_best(heights: np.ndarray, radii: np.ndarray) -> tuple[float, float, float]:
        best = (-np.inf, 0.0, 0.0)
        for h in heights:
            for r in radii:
                local = np.asarray(probe.platform_points) * (r / 0.1)
                worst_x, worst_z = np.inf, np.inf
                for offset in spec.offsets:
                    c = np.linalg.inv(own_stiffness(base, local, np.array([0, 0, h, 0, 0, 0]) + offset))
                    worst_x, worst_z = min(worst_x, 1 / c[0, 0]), min(worst_z, 1 / c[2, 2])
                if worst_z >= 9.5e9 and worst_x > best[0]:
                    best = (worst_x, h, r)
        return best

    coarse = grid_best(np.linspace(0.1, 0.5, 81), np.linspace(0.08, 0.2, 61))
    # the optimum sits on the steep boundary worst stiffness_z = 9.5e9: a finer grid about the coarse best
    fine = grid_best(np.linspace(coarse[1] - 0.005, coarse[1] + 0.005, 101), np.linspace(coarse[2] - 0.004, coarse[2] + 0.004, 41))
    assert fine[0] >= coarse[0]
    assert optimum.objective >= fine[0] * (1 - 1e-9)  # no grid point does better
    assert optimum.objective <= fine[0] * (1 + 2e-3)  # and the fine grid comes within its spacing of it
    assert abs(optimum.variables["height"] - fine[1]) <= 2e-4


def test_kkt_holds_at_the_active_constraint(optimum):
    """At the optimum the objective's gradient is a non-negative multiple of the active bound's (two variables)."""
    spec = read_spec(PROBLEM)
    problem = Problem(spec, CandidateCache(spec))
    u = problem.scaled(optimum.variables)
    bound = optimum.evaluation.bounds[0]
    assert bound.index == "stiffness_z" and optimum.as_dict()["constraints"][0]["active"]
    n = spec.offsets.shape[0]
    js, jm = problem.jacobians(u)
    objective_grad = js[optimum.evaluation.worst_pose]
    constraint_grad = jm[bound.pose]  # the stiffness_z margin at its worst pose (the first n margins)
    assert bound.pose < n
    multiplier = float(objective_grad @ constraint_grad) / float(constraint_grad @ constraint_grad)
    assert multiplier < 0.0  # maximising f with g = (value - bound) / |bound| >= 0: grad f = -mu grad g, mu >= 0
    residual = objective_grad - multiplier * constraint_grad
    assert np.linalg.norm(residual) < 1e-3 * np.linalg.norm(objective_grad)


def test_the_command_line_prints_the_stable_json_and_writes_the_files(tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text(
        """template = "stewart_gough"
[args]
limb_types = "SPS,SPS,SPS,SPS,SPS,SPS"
min_length = 0.05
max_length = 1.0
[variables]
height = [0.1, 0.5]
platform_radius = [0.08, 0.2]
[workspace]
poses = "home"
[objective]
maximize = "stiffness_x"
[[constraint]]
index = "stiffness_z"
min = 9.5e9
""",
        encoding="utf-8",
    )
    assert main(["design", str(spec), "--json", "-o", str(tmp_path / "out")]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "optimal"
    assert set(out) >= {"status", "variables", "objective", "constraints", "evaluations", "initial"}
    assert set(out["variables"]) == {"height", "platform_radius"} and out["initial"]["variables"]["height"] == pytest.approx(0.3)
    assert out["constraints"][0]["index"] == "stiffness_z" and out["constraints"][0]["active"]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["convergence.png", "design.toml", "report.md", "stewart_gough.urdf"]
    chosen = (tmp_path / "out" / "design.toml").read_text(encoding="utf-8")
    assert f"height = {out['variables']['height']!r}" in chosen
    # the objective printed is the worst case recomputed at the variables: the written URDF gives it again
    mech = parastiff.load(tmp_path / "out" / "stewart_gough.urdf")
    k = mech.home().stiffness_matrix
    assert 1.0 / np.linalg.inv(k)[0, 0] == pytest.approx(out["objective"]["value"], rel=1e-12)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"constraint": [{"index": "f2", "min": 1}]}, "[[constraint]] 1 index 'f2' is unknown; indices: vwi"),
        ({"variables": {"height": [0.5, 0.1]}}, "[variables] height = [0.5, 0.1] is empty"),
        ({"variables": {"heigth": [0.1, 0.5]}}, "'heigth' is not an argument of stewart_gough.urdf.xacro"),
        ({"objective": {"maximize": "vwi", "minimize": "f1"}}, "[objective] takes one of maximize"),
        ({"workspace": {"z": [0, 1, 2], "w": [0, 1, 2]}}, "[workspace] 'w' is not an axis"),
    ],
)
def test_a_bad_spec_is_one_line_naming_the_key(tmp_path, capsys, change, message):
    spec = {**PROBLEM, **change}
    path = tmp_path / "spec.toml"
    path.write_text(_toml(spec), encoding="utf-8")
    assert main(["design", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]


def test_an_infeasible_spec_ends_infeasible_naming_the_constraint(tmp_path, capsys):
    spec = {**PROBLEM, "constraint": [{"index": "stiffness_z", "min": 1e12}]}
    path = tmp_path / "spec.toml"
    path.write_text(_toml(spec), encoding="utf-8")
    assert main(["design", str(path)]) == 1
    out = capsys.readouterr().out
    assert "status: infeasible: stiffness_z >= 1e+12 is not met" in out


def _toml(spec: dict) -> str:
    """A small TOML writer for these specs (strings, numbers, lists, tables, one array of tables)."""

    def value(v: object) -> str:
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(v)

    lines = [f"template = {value(spec['template'])}"]
    for key in ("args", "variables", "workspace", "objective"):
        lines.append(f"[{key}]")
        lines += [f"{k} = {value(v)}" for k, v in spec[key].items()]
    for c in spec.get("constraint", []):
        lines.append("[[constraint]]")
        lines += [f"{k} = {value(v)}" for k, v in c.items()]
    return "\n".join(lines) + "\n"


PARETO = {**{k: v for k, v in PROBLEM.items() if k not in ("objective", "constraint")}, "workspace": {"poses": "home"}}
PARETO["objective"] = {"pareto": ["stiffness_x", "stiffness_z"]}
PARETO["optimizer"] = {"population": 8, "generations": 3, "seed": 7}


@pytest.mark.slow  # two NSGA-II runs of 8 x 3 candidates
def test_the_pareto_front_has_no_dominated_point_and_is_reproducible():
    pytest.importorskip("pymoo")
    first = design(PARETO)
    assert first.optimal and len(first.front) >= 2
    points = np.array([[p.objectives["stiffness_x"], p.objectives["stiffness_z"]] for p in first.front])  # both maximised
    for i, a in enumerate(points):
        for j, b in enumerate(points):
            if i != j:
                assert not (np.all(b >= a) and np.any(b > a)), (a, b)
    # each point's objectives are its worst cases, recomputed: the test's own K of the design gives them
    spec = read_spec(PARETO)
    probe = CandidateCache(spec).candidate(first.front[0].variables).mechanism
    c = np.linalg.inv(probe.home().stiffness_matrix)
    assert 1 / c[0, 0] == pytest.approx(first.front[0].objectives["stiffness_x"], rel=1e-9)
    assert 1 / c[2, 2] == pytest.approx(first.front[0].objectives["stiffness_z"], rel=1e-9)
    calls: list[tuple[int, int | None]] = []
    again = design(PARETO, progress=lambda count, total: calls.append((count, total)))
    assert [p.variables for p in again.front] == [p.variables for p in first.front]  # the seed fixes the run
    spec = read_spec(PARETO)
    assert {total for _, total in calls} == {spec.population * spec.generations}  # the bar's total, known beforehand
    assert [count for count, _ in calls] == sorted(count for count, _ in calls) and calls[-1][0] == again.evaluations


def test_the_progress_bar_counts_candidates():
    import io

    from parastiff.workspace.progress import ProgressBar

    stream = io.StringIO()
    bar = ProgressBar("design ", stream=stream, width=10, unit="candidates")
    bar(25, 100)
    bar(100, 100)
    lines = stream.getvalue()
    assert "[##........]  25%  25/100 candidates" in lines and lines.endswith("s\n")


def test_a_pareto_spec_lists_two_or_three_distinct_indices():
    for objective, message in (
        ({"pareto": ["vwi"]}, "two or three indices"),
        ({"pareto": ["vwi", "vwi"]}, "names an index twice"),
        ({"pareto": ["vwi", "f1"], "maximize": "vwi"}, "and alone"),
    ):
        with pytest.raises(parastiff.InvalidInputError, match=message):
            read_spec({**PARETO, "objective": objective})


EXAMPLES = Path(__file__).parents[1] / "examples" / "design"


def test_the_example_specs_parse():
    for path in sorted(EXAMPLES.glob("*.toml")):
        assert read_spec(path).variables, path


@pytest.mark.slow  # 16 candidates, f1 pose by pose (~12 s)
def test_the_precision_hexapod_of_docs_design_md_ends_as_the_page_says():
    result = design(EXAMPLES / "precision_hexapod.toml")
    assert result.optimal, result.status
    active = {b["index"] for b in result.as_dict()["constraints"] if b["active"]}
    assert active == {"stiffness_z", "leg_clearance"}
    # the page quotes 1.19402e+07 N/m at beta0 107.699 deg, height 0.219528 m; SLSQP's tolerance
    # (ftol 1e-8 on the scaled objective) leaves the last digits free
    assert result.objective == pytest.approx(1.19402e7, rel=1e-4)
    assert result.variables["platform_beta0"] == pytest.approx(107.699, abs=0.05)


@pytest.mark.slow  # a Dask cluster and two NSGA-II runs
def test_a_pareto_run_on_dask_gives_the_local_front():
    pytest.importorskip("pymoo")
    require = pytest.importorskip("distributed")
    local = design(PARETO)
    with require.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        remote = design(PARETO, scheduler=cluster.scheduler_address)
    assert [p.variables for p in remote.front] == [p.variables for p in local.front]
    assert [p.objectives for p in remote.front] == [p.objectives for p in local.front]  # the same candidates, the same numbers


def test_a_cluster_without_workers_ends_the_design_in_one_line(tmp_path, capsys, monkeypatch):
    pytest.importorskip("pymoo")
    require = pytest.importorskip("distributed")
    from parastiff.workspace import distributed as runner

    monkeypatch.setattr(runner, "NO_WORKER_TIMEOUT", 1.0)
    path = tmp_path / "spec.toml"
    path.write_text(_toml(PARETO), encoding="utf-8")
    with require.LocalCluster(n_workers=0, processes=False, dashboard_address=None) as cluster:
        code = main(["design", str(path), "--scheduler", cluster.scheduler_address])
    err = capsys.readouterr().err.strip()
    assert code != 0 and len(err.splitlines()) == 1
    assert "no Dask worker at" in err and "for 1 s" in err


def test_a_scheduler_with_one_objective_is_refused_in_one_line(tmp_path, capsys):
    path = tmp_path / "spec.toml"
    path.write_text(_toml(PROBLEM), encoding="utf-8")
    assert main(["design", str(path), "--scheduler", "tcp://127.0.0.1:1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--scheduler evaluates a Pareto spec's populations on Dask" in err[0]


EIGEN = {
    "template": "stewart_gough",
    "args": {"limb_types": SPS, "min_length": 0.05, "max_length": 1.0},
    "variables": {"height": [0.05, 0.3], "platform_radius": [0.08, 0.2]},
    "workspace": {"poses": "home"},
    "objective": {"maximize": "min_translational_stiffness"},
}
"""The sideways and the vertical stiffness meet at the optimum: two eigenvalues of K_tt cross there."""


@pytest.mark.slow  # ~25 candidates, then a grid of the test's own stiffness
def test_an_eigenvalue_objective_converges_where_two_eigenvalues_cross():
    result = design(EIGEN)
    assert result.optimal, result.status
    assert result.evaluations <= 60  # sorted eigenvalues differenced across the crossing took 462 (docs/design.md)
    spec = read_spec(EIGEN)
    probe = CandidateCache(spec).candidate({"height": 0.2, "platform_radius": 0.1}).mechanism.batch_geometry
    base, local = np.asarray(probe.base_points), np.asarray(probe.platform_points)

    def grid_best(heights: np.ndarray, radii: np.ndarray) -> tuple[float, float, float]:
        return max(
            (np.linalg.eigvalsh(own_stiffness(base, local * (r / 0.1), np.array([0, 0, h, 0, 0, 0]))[:3, :3])[0], h, r)
            for h in heights
            for r in radii
        )

    coarse = grid_best(np.linspace(0.05, 0.3, 101), np.linspace(0.08, 0.2, 61))
    fine = grid_best(np.linspace(coarse[1] - 0.005, coarse[1] + 0.005, 101), np.linspace(coarse[2] - 0.004, coarse[2] + 0.004, 41))
    assert result.objective >= fine[0] * (1 - 1e-9)  # no grid point does better
    assert result.objective <= fine[0] * (1 + 1e-4)  # and the fine grid comes within its spacing
    k = np.linalg.eigvalsh(CandidateCache(spec).candidate(result.variables).mechanism.home().stiffness_matrix[:3, :3])
    assert k[0] == pytest.approx(k[2], rel=1e-3)  # at the optimum the smallest eigenvalue is a crossing (here all three meet)


def test_eigenvalue_derivatives_along_eigenvectors_agree_with_central_differences_away_from_a_crossing():
    spec = read_spec(EIGEN)
    problem = Problem(spec, CandidateCache(spec))
    u = np.array([0.6, 0.3])  # height 0.2 m: the sideways stiffness well below the vertical
    forward = problem.jacobians(u)[0]
    central = np.zeros_like(forward)
    for j in range(2):
        step = np.zeros(2)
        step[j] = 1e-5
        central[:, j] = (problem.samples(u + step) - problem.samples(u - step)) / 2e-5
    assert np.abs(forward - central).max() < 100 * STEP * np.abs(central).max()


def test_the_worst_value_is_the_first_nan_where_there_is_one():
    from parastiff.synthesis.evaluate import worst

    values = np.array([[3.0, 1.0], [2.0, 5.0], [np.nan, 4.0], [0.5, 9.0], [7.0, np.nan]])
    for kind in ("max", "min"):
        value, row = worst(values, kind)
        assert np.isnan(value) and row == 2  # a pose not analysed is the worst, the first of them reported
    clean = values[[0, 1, 3]]
    assert worst(clean, "max") == (0.5, 2) and worst(clean, "min") == (9.0, 2)
    assert worst(clean[:, :1], "max") == (0.5, 2) and worst(clean[:, 1:], "min") == (9.0, 2)
    rng = np.random.default_rng(7)  # ties and NaN: the first pose whose own extreme is the worst, as the definition reads
    for _ in range(200):
        values = rng.integers(0, 6, size=(int(rng.integers(1, 9)), int(rng.integers(1, 5)))).astype(float)
        values[rng.random(values.shape) < 0.05] = np.nan
        for kind, own in (("max", np.min), ("min", np.max)):
            per_pose = own(values, axis=1)  # NaN where a row holds one
            row = (
                int(np.flatnonzero(np.isnan(per_pose))[0])
                if np.isnan(per_pose).any()
                else int(np.flatnonzero(per_pose == own(per_pose))[0])
            )
            value, at = worst(values, kind)
            assert at == row and (value == per_pose[row] or (np.isnan(value) and np.isnan(per_pose[row])))
