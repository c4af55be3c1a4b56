"""The inspector's weak-link breakdown panel: which limb and which of its components store the strain energy.

The component rows themselves are the analysis's ``"breakdown"`` (the object
``parastiff analyze --json`` prints: :meth:`~parastiff.stiffness.StiffnessResult.weakest_links`,
largest share first); the panel's data adds what the page shows beside them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ..reports.jsonout import NO_ENERGY_SHARES, STATUS

if TYPE_CHECKING:
    from ..stiffness import StiffnessResult


def breakdown_panel(result: StiffnessResult) -> dict[str, Any]:
    """``panels.breakdown`` of an ``/api/inspect`` answer (SI).

    Keys: ``strain_energy`` U = W.D / 2 [J]; ``limb_shares``, every limb's
    U_i / U; ``weakest``, the limb and component of the largest share. When U = 0
    the shares are None and ``weakest`` None, with the reason under ``status``
    (strict JSON, :mod:`parastiff.reports.jsonout`). The rows are the answer's
    ``analysis.breakdown``.
    """
    total = 0.5 * result.work
    if not total > 0:
        shares: dict[str, float | None] = {limb.name: None for limb in result.limbs}
        return {
            "strain_energy": total,
            "limb_shares": shares,
            "weakest": None,
            STATUS: {"limb_shares": NO_ENERGY_SHARES, "weakest": NO_ENERGY_SHARES},
        }
    top = result.weakest_links()[0]
    return {
        "strain_energy": total,
        "limb_shares": dict(result.limb_shares()),
        "weakest": {"limb": top.limb, "component": top.component, "share": top.share},
    }
