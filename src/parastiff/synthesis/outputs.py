"""The files of ``parastiff design -o DIR``: the chosen arguments, the URDF, a report and the convergence plot.

- ``design.toml``: the template and every argument of the chosen design (fixed and free),
  the input of ``parastiff build``-style rendering (xacro NAME:=VALUE);
- ``<template>.urdf``: the URDF xacro writes for them (the candidate that was evaluated);
- ``report.md``: the initial and the chosen design side by side: variables, the objective and
  every index of :data:`~parastiff.workspace.map_indices.MAP_INDICES` at its worst over the
  workspace (and where), every bound and whether it is active;
- ``convergence.png``: the worst case after every iteration.

The four are written together (:func:`parastiff.files.write_together`): all or none.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import ParastiffError
from ..files import make_folder, write_together
from ..workspace.map_indices import MAP_INDICES
from ..workspace.plot import _pyplot, figure_png
from .evaluate import Evaluation, index_values, worst
from .result import DesignResult, bound_dict
from .spec import DesignSpec


def _toml_value(text: str) -> str:
    try:
        number = float(text)
    except ValueError:
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return repr(number) if math.isfinite(number) else f'"{text}"'


def design_toml(spec: DesignSpec, result: DesignResult) -> str:
    """The chosen design's template and arguments as TOML."""
    arguments = spec.arguments(result.variables)
    lines = [
        f"# parastiff design: {result.status}; {result.objective_index} ({'max' if result.sense == 'max' else 'min'}imised) = {result.objective:.6g}",
        f'template = "{spec.template.name.removesuffix(".urdf.xacro")}"',
        "[args]",
    ]
    lines += [f"{name} = {_toml_value(value)}" for name, value in sorted(arguments.items())]
    return "\n".join(lines) + "\n"


def index_rows(e: Evaluation, spec: DesignSpec) -> dict[str, tuple[float, int]]:
    """Every registry index's worst case over the workspace at a candidate, and its pose (NaN where it cannot be had)."""
    rows: dict[str, tuple[float, int]] = {}
    if e.candidate.mechanism is None:
        return rows
    poses = e.candidate.poses(spec.offsets)
    for name, index in MAP_INDICES.items():
        try:
            rows[name] = worst(index_values(e.candidate, name, poses, spec), index.best)
        except ParastiffError:
            rows[name] = (float("nan"), -1)
    return rows


def report_markdown(spec: DesignSpec, result: DesignResult) -> str:
    """The report (module docstring)."""
    objective = result.objective_index
    out = [
        f"# Design report: {spec.template.name}",
        "",
        f"Status: **{result.status}**. Objective: {'maximise' if result.sense == 'max' else 'minimise'} the worst case of "
        f"`{objective}` over {spec.offsets.shape[0]} workspace poses; {result.evaluations} candidates evaluated, {result.starts} start(s).",
        "",
        "| variable | initial | chosen |",
        "|---|---|---|",
    ]
    out += [f"| {n} | {result.initial_variables[n]:.6g} | {result.variables[n]:.6g} |" for n in spec.names]
    out += ["", "Every index at its worst over the workspace (pose: the row of the workspace grid):", ""]
    out += ["| index | unit | best | initial | chosen |", "|---|---|---|---|---|"]
    first, chosen = index_rows(result.initial, spec), index_rows(result.evaluation, spec)
    for name, index in MAP_INDICES.items():
        was, now = first.get(name, (float("nan"), -1)), chosen.get(name, (float("nan"), -1))
        mark = " (objective)" if name == objective else ""
        out.append(f"| {name}{mark} | {index.unit} | {index.best} | {was[0]:.6g} (pose {was[1]}) | {now[0]:.6g} (pose {now[1]}) |")
    out += ["", "Bounds at the chosen design (the spec's constraints, then the template's strokes and cones):", ""]
    out += ["| index | bound | worst value | pose | active | met |", "|---|---|---|---|---|---|"]
    for b in result.evaluation.bounds:
        d = bound_dict(b)
        bound = f">= {b.bound:g}" if b.kind == "min" else f"<= {b.bound:g}"
        out.append(f"| {b.index} | {bound} | {b.value:.6g} | {b.pose} | {'yes' if d['active'] else 'no'} | {'yes' if d['met'] else 'NO'} |")
    return "\n".join(out) + "\n"


def convergence_png(result: DesignResult) -> bytes:
    """The worst case against the iteration of the chosen start."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.0, 3.6), dpi=120)
    values = [result.initial.objective, *result.history]
    ax.plot(np.arange(len(values)), values, "o-", color="#1f5fa8", markersize=3)
    ax.set_xlabel("iteration")
    ax.set_ylabel(f"worst {result.objective_index} [{MAP_INDICES[result.objective_index].unit}]")
    ax.grid(True, linewidth=0.3)
    ax.set_title(f"{result.status}: {result.objective:.6g}", fontsize=8)
    fig.tight_layout()
    return figure_png(plt, fig)


def write_outputs(folder: Path, spec: DesignSpec, result: DesignResult) -> list[Path]:
    """Write the four files into ``folder`` (made if missing), all or none."""
    make_folder(folder)
    name = spec.template.name.removesuffix(".urdf.xacro")
    payloads: dict[Path, str | bytes] = {
        folder / "design.toml": design_toml(spec, result),
        folder / f"{name}.urdf": result.evaluation.candidate.urdf,
        folder / "report.md": report_markdown(spec, result),
        folder / "convergence.png": convergence_png(result),
    }
    return write_together(payloads)
