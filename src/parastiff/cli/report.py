"""Human-readable report of a stiffness analysis (display units only)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..reports.jsonout import vwi_reason
from ..spatial import Pose
from ..stiffness import ReferencePoint, StiffnessResult, centre_of_stiffness

LENGTH_UNITS = {"m": 1.0, "mm": 1e3, "um": 1e6}
"""The display units of length of ``parastiff analyze --unit`` and their factor from metres
(``um``: micrometres, the unit of a datasheet's N/um)."""


@dataclass(frozen=True)
class DisplayUnits:
    """Factors from SI to the display unit of length (a key of :data:`LENGTH_UNITS`)."""

    length: str

    @property
    def factor(self) -> float:
        """Metres to the display length unit."""
        return LENGTH_UNITS[self.length]


def format_matrix(matrix: np.ndarray, indent: str = "  ") -> str:
    """Rows of a matrix in engineering notation."""
    return "\n".join(indent + " ".join(f"{v: .4e}" for v in row) for row in matrix)


def _triple(values: np.ndarray, fmt: str = ".6g") -> str:
    return ", ".join(f"{v:{fmt}}" for v in values)


def about_line(point: ReferencePoint, unit: str) -> str:
    """Where K, W and D are about, in the platform and the base frame (display unit of length)."""
    f = DisplayUnits(unit).factor
    return (
        f"about: {point.label}, x, y, z = {_triple(point.local * f)} {unit} in the platform frame "
        f"({_triple(point.position * f)} {unit} in the base frame); axes: base frame"
    )


def centre_line(point: ReferencePoint, k: np.ndarray, unit: str) -> str:
    """The centre of stiffness of K (about ``point``) and the residual coupling there."""
    f = DisplayUnits(unit).factor
    centre = centre_of_stiffness(k)
    at = point.moved(centre.offset, "centre of stiffness")
    return (
        f"centre of stiffness (where K_tr is symmetric, Loncaric 1987): x, y, z = {_triple(at.local * f)} {unit} in the platform frame "
        f"({_triple(at.position * f)} {unit} in the base frame); residual coupling {centre.residual_coupling:.3g}"
    )


def datasheet_lines(k: np.ndarray, unit: str) -> list[str]:
    """Stiffness along and about each base axis under a force or moment alone, 1 / C_ii: in the display unit, beside SI."""
    f = DisplayUnits(unit).factor
    diagonal = 1.0 / np.diag(np.linalg.inv(k))
    translation = f"stiffness along x, y, z (a force alone, 1/C_ii): {_triple(diagonal[:3] / f, '.4g')} N/{unit}"
    rotation = f"stiffness about x, y, z (a moment alone, 1/C_ii): {_triple(diagonal[3:] * f, '.4g')} N {unit}/rad"
    if unit != "m":
        translation += f" (SI: {_triple(diagonal[:3], '.4g')} N/m)"
        rotation += f" (SI: {_triple(diagonal[3:], '.4g')} N m/rad)"
    return [translation, rotation]


def stiffness_report(model: str, pose: Pose, result: StiffnessResult, unit: str = "m", point: ReferencePoint | None = None) -> str:
    """Report K, D, the limb table and VWI; ``unit="mm"`` prints the paper's units (N, mm), ``"um"`` a datasheet's (N/um).

    ``point``: where K is about (default: the platform reference point, unnamed), printed with the centre of stiffness.
    """
    u = DisplayUnits(unit)
    f = u.factor
    L = u.length
    # K blocks: [N/m, N/rad; N, N m/rad] -> [N/mm, N/rad; N, N mm/rad]
    scale = np.array([1 / f] * 3 + [1.0] * 3)
    k = result.stiffness_matrix * np.outer(np.array([1.0, 1.0, 1.0, f, f, f]), scale)
    d = result.deflection * np.array([f, f, f, 1.0, 1.0, 1.0])
    w = result.wrench * np.array([1.0, 1.0, 1.0, f, f, f])
    lines = [
        f"model: {model}",
        f"pose: x, y, z = {', '.join(f'{v * f:.6g}' for v in pose.position)} {L}; roll, pitch, yaw = {', '.join(f'{v:.6g}' for v in pose.rpy)} rad",
        f"wrench: F = {', '.join(f'{v:.6g}' for v in w[:3])} N; M = {', '.join(f'{v:.6g}' for v in w[3:])} N {L}",
        "",
        *([] if point is None else [about_line(point, unit)]),
        f"stiffness matrix K (base axes, about {'the platform reference point' if point is None else 'that point'}) "
        f"[N/{L}, N/rad; N, N {L}/rad]:",
        format_matrix(k),
        f"  condition number (rotations scaled by {result.characteristic_length:.4g} m): {result.condition_number:.4g}",
        *([] if point is None else [centre_line(point, result.stiffness_matrix, unit)]),
        *datasheet_lines(result.stiffness_matrix, unit),
        "",
        f"deflection D: dx, dy, dz = {', '.join(f'{v: .6e}' for v in d[:3])} {L}",
        f"              dthx, dthy, dthz = {', '.join(f'{v: .6e}' for v in d[3:])} rad",
        "",
        f"{'limb':<10} {'type':<5} {'length [' + L + ']':>14} {'force [N]':>14} {'strain energy [J]':>18}",
    ]
    for limb in result.limbs:
        state = "tension" if limb.force > 0 else "compression" if limb.force < 0 else ""
        lines.append(f"{limb.name:<10} {limb.type:<5} {limb.length * f:>14.6g} {limb.force:>14.6g} {limb.strain_energy:>18.6e}  {state}")
    vwi = result.vwi / f
    vwi_unit = {"m": "1/J", "mm": "1/(N mm) (virtual work in 0.001 J, as in the paper)", "um": "1/(N um) (virtual work in 1e-6 J)"}[unit]
    reason = vwi_reason(result.vwi)
    lines += [
        "",
        f"strain energy total: {result.strain_energy_total:.6e} J (W.D/2 = {0.5 * result.work:.6e} J)",
        f"VWI = 1/(W^T K^-1 W): {vwi:.6e} {vwi_unit}" if reason is None else f"VWI: undefined ({reason})",
        "forces: positive = tension",
    ]
    return "\n".join(lines)


def breakdown_report(result: StiffnessResult) -> str:
    """The weak-link table: every component's share of the strain energy U = W.D/2, largest first."""
    rows = result.weakest_links()
    total = 0.5 * result.work
    if not total > 0:
        return "strain energy by component: none stored (zero wrench)"
    lines = [
        f"strain energy by component (U = W.D/2 = {total:.6e} J), largest share first:",
        f"{'limb':<10} {'component':<18} {'kind':<8} {'energy [J]':>14} {'share':>8} {'limb share':>11}",
    ]
    limb_share = result.limb_shares()
    for r in rows:
        lines.append(
            f"{r.limb:<10} {(r.component or '-'):<18} {r.kind:<8} {r.energy:>14.6e} {100 * r.share:>7.2f}% {100 * limb_share[r.limb]:>10.2f}%"
        )
    return "\n".join(lines)
