"""The object ``parastiff analyze --json`` prints and the inspector's ``POST /api/analyze`` answers (SI)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..stiffness import ReferencePoint, centre_of_stiffness
from .jsonout import NO_ENERGY_SHARES, undefined, vwi_reason

if TYPE_CHECKING:
    from ..kinematics import Configuration
    from ..stiffness import StiffnessResult


def point_payload(point: ReferencePoint, k: np.ndarray) -> dict[str, Any]:
    """The JSON keys ``about`` (the point K, W and D are about) and ``centre_of_stiffness`` (SI)."""
    centre = centre_of_stiffness(k, point)
    return {"about": point.as_dict(), "centre_of_stiffness": dict(centre.as_dict())}


def analysis_payload(
    model: str, cfg: Configuration, result: StiffnessResult, point: ReferencePoint | None = None, loaded: Any = None
) -> dict[str, Any]:
    """The object ``parastiff analyze --json`` prints (SI), before strict JSON writing; the inspector's API answers it too.

    ``point`` is the point K, W and D are about (default: the platform reference
    point, ``cfg.reference()``); ``loaded`` the loaded analysis of the load options, if any.
    """
    payload = result.as_dict()
    if loaded is not None:
        payload.update(loaded.as_dict())
    payload["model"] = model
    payload["pose"] = cfg.pose.as_vector().tolist()
    payload["units"] = "SI: m, N, N m, rad, J; vwi in 1/J"
    payload.update(point_payload(cfg.reference() if point is None else point, result.stiffness_matrix))
    reason = vwi_reason(result.vwi)
    if reason is not None:
        undefined(payload, "vwi", reason)
    rows = [row.as_dict() for row in result.weakest_links()]
    payload["breakdown"] = rows if result.work > 0 else [undefined(row, "share", NO_ENERGY_SHARES) for row in rows]
    return payload
