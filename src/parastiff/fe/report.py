"""Text tables of FE comparisons in the layout of the paper's Table 3 (display units only)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from .compare import Comparison
from .paper import PaperRow, error_range

COMPONENTS = ("dx", "dy", "dz", "dthx", "dthy", "dthz")


def _units(unit: str) -> tuple[np.ndarray, str]:
    f = 1000.0 if unit == "mm" else 1.0
    return np.array([f, f, f, 1.0, 1.0, 1.0]), unit


def _row(label: str, values: Sequence[float] | np.ndarray, width: int = 13) -> str:
    return f"  {label:<22}" + "".join(f"{v:>{width}.5g}" for v in values)


def _error_row(label: str, errors: np.ndarray, near_zero: np.ndarray | None = None, width: int = 13) -> str:
    cells = []
    for k, e in enumerate(errors):
        if not np.isfinite(e):
            cells.append(f"{'-':>{width}}")
        else:
            mark = "*" if near_zero is not None and near_zero[k] else " "
            cells.append(f"{100 * e:>{width - 1}.3g}{mark}")
    return f"  {label:<22}" + "".join(cells)


def comparison_table(checks: Sequence[Comparison], unit: str = "m", paper: Sequence[PaperRow] | None = None) -> str:
    """Per pose: analytic, FE and relative error of D and of the limb forces (and the paper's rows)."""
    factors, length = _units(unit)
    paper_by_label = {f"pose {row.number}": row for row in paper or ()}
    lines = []
    for check in checks:
        lines.append(f"{check.label or 'pose'}: wrench {', '.join(f'{w:g}' for w in check.wrench)} [N, N m]; FE {check.options.describe()}")
        heads = [f"{c} [{length if k < 3 else 'rad'}]" for k, c in enumerate(COMPONENTS)]
        lines.append(f"  {'':<22}" + "".join(f"{h:>13}" for h in heads))
        errors, near_zero = check.deflection_errors
        lines.append(_row("analytic (parastiff)", check.analytic_deflection * factors))
        lines.append(_row("FE (OpenSees)", check.fe_deflection * factors))
        lines.append(_error_row("relative error (%)", errors, near_zero))
        row = paper_by_label.get(check.label)
        if row is not None:
            lines.append(_row("paper: theoretical", row.theory * factors))
            lines.append(_row("paper: FEA (ANSYS)", row.fea * factors))
            lines.append(_error_row("paper: rel. error (%)", row.relative_error))
        f_errors, f_small = check.force_errors
        lines.append(f"  {'limb forces [N]':<22}" + "".join(f"{name:>13}" for name in check.limb_names))
        lines.append(_row("analytic (parastiff)", check.analytic_forces))
        lines.append(_row("FE (OpenSees)", check.fe_forces))
        lines.append(_error_row("relative error (%)", f_errors, f_small))
        lines.append("")
    worst = max((c.max_error for c in checks), default=0.0)
    lines.append(f"largest relative error: {100 * worst:.3g} %  (* = near-zero component, error against the vector's norm)")
    return "\n".join(lines)


def effects_table(effects: Mapping[str, Sequence[Comparison]]) -> str:
    """Per variant and pose: the range (min-max over components) of the relative change of D [%]."""
    names = list(effects)
    labels = [c.label for c in next(iter(effects.values()))] if effects else []
    lines = [f"  {'FE model vs ideal analytic':<26}" + "".join(f"{label:>17}" for label in labels)]
    for name in names:
        cells = []
        for check in effects[name]:
            low, high = error_range(check)
            cells.append(f"{_pct(low)}-{_pct(high)}".rjust(17))
        lines.append(f"  {name:<26}" + "".join(cells))
    lines.append("  (relative change of dx..dthz in %, smallest-largest over the components that are not near zero;")
    lines.append("   limb forces do not change: six two-force legs on one body are statically determinate)")
    return "\n".join(lines)


def _pct(value: float) -> str:
    pct = 100 * value
    return f"{pct:.3g}" if pct < 1000 else f"{pct:.0f}"
