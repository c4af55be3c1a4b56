"""``parastiff design SPEC.toml``: the template's variables that give the best worst case under the constraints."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ...synthesis import ParetoResult
    from ...synthesis.spec import DesignSpec


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser(
        "design", help="design synthesis: the template's variables with the best worst case over a workspace (docs/design.md)"
    )
    p.add_argument("spec", help="the design spec (TOML: template, [args], [variables], [workspace], [objective], [[constraint]])")
    p.add_argument("--json", action="store_true", help="print status, variables, objective, constraints, evaluations and initial as JSON")
    p.add_argument("-o", "--out", default=None, metavar="DIR", help="write design.toml, the URDF, report.md and convergence.png into DIR")
    p.add_argument("--seed", type=int, default=None, help="seed of the random starts (overrides [optimizer] seed)")
    p.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDR",
        help="a Dask scheduler (tcp://host:8786): a Pareto spec's populations are evaluated there",
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand: exit 0 when the design is optimal, 1 when not (the reason is printed)."""
    from ...synthesis import ParetoResult, design, read_spec
    from ...synthesis.outputs import write_outputs
    from ...workspace.progress import ProgressBar

    spec = read_spec(Path(args.spec), args.seed)
    shown = not args.json and sys.stderr.isatty()
    bar = ProgressBar("design ", unit="candidates")
    counted = [False]

    def progress(count: int, total: int | None) -> None:
        if not shown:
            return
        if total:  # NSGA-II: population x generations
            bar(min(count, total), total)
        else:  # a gradient search: how many so far
            print(f"\rcandidates evaluated: {count}", end="", file=sys.stderr, flush=True)
            counted[0] = True

    result = design(spec, progress=progress, scheduler=args.scheduler)
    if counted[0]:
        print(file=sys.stderr)
    if isinstance(result, ParetoResult):
        return _report_front(args, spec, result)
    written = write_outputs(Path(args.out), spec, result) if args.out else []
    if args.json:
        out = result.as_dict()
        out["files"] = [str(p) for p in written]
        print(json.dumps(out, indent=2, allow_nan=False))  # its own keys: "status" is the run's, not a reasons map
    else:
        from ...workspace.map_indices import MAP_INDICES

        unit = f" {MAP_INDICES[result.objective_index].unit}"
        print(f"status: {result.status}")
        for name, value in result.variables.items():
            print(f"  {name} = {value:.6g}   (initial {result.initial_variables[name]:.6g})")
        sense = "maximised" if result.sense == "max" else "minimised"
        print(f"worst {result.objective_index} ({sense}): {result.objective:.6g}{unit}   (initial {result.initial.objective:.6g})")
        for b in result.evaluation.bounds:
            sign = ">=" if b.kind == "min" else "<="
            print(
                f"  {b.index} {sign} {b.bound:g}: worst {b.value:.6g}{'  (active)' if abs(b.value - b.bound) <= 1e-4 * max(abs(b.bound), 1.0) else ''}"
            )
        print(f"candidates evaluated: {result.evaluations}")
        for path in written:
            print(f"wrote {path}")
    return 0 if result.optimal else 1


def _report_front(args: argparse.Namespace, spec: DesignSpec, result: ParetoResult) -> int:
    """Print (and with -o write) a Pareto front; exit 0 when it holds a feasible design."""
    from ...synthesis.pareto import write_front

    names = spec.names
    written = write_front(Path(args.out), result, names) if args.out else []
    if args.json:
        out = result.as_dict()
        out["files"] = [str(p) for p in written]
        print(json.dumps(out, indent=2, allow_nan=False))
    else:
        print(f"status: {result.status}")
        heads = [*names, *(f"{n} ({s})" for n, s in result.objectives)]
        print("  " + "  ".join(f"{h:>22}" for h in heads))
        for p in result.front:
            row = [*(p.variables[n] for n in names), *(p.objectives[o] for o, _ in result.objectives)]
            print("  " + "  ".join(f"{v:>22.6g}" for v in row))
        print(f"candidates evaluated: {result.evaluations} ({result.population} x {result.generations} generations)")
        for path in written:
            print(f"wrote {path}")
    return 0 if result.optimal else 1
