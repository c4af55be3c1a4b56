"""Strict JSON output: the one place that says how a number that does not exist is written.

The rule (every ``--json`` of the CLI follows it, and so will every other JSON
parastiff writes):

* A number that does not exist (an index undefined for this input, a result that
  was not computed, NaN or infinity) is written ``null``, never ``NaN`` or
  ``Infinity`` (which are not JSON).
* The object holding it gets a ``status`` field, an object mapping the key to a
  one-line reason: ``"vwi": null, "status": {"vwi": "zero wrench: ..."}``.
  A list holding such numbers gets one reason under the list's key.
* A caller that knows why gives the reason with :func:`undefined`; a non-finite
  number left in the payload is still written ``null``, with the generic reason
  :data:`NOT_FINITE`.
* The text is produced by ``json.dumps(..., allow_nan=False)``: NaN or infinity
  cannot reach the output even if the walk above missed one.

numpy scalars and arrays become plain numbers and lists.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Mapping
from typing import Any

STATUS = "status"
"""Key of the object of reasons beside the numbers that do not exist."""

NOT_FINITE = "not a finite number (NaN or infinity)"
"""Reason given for a non-finite number nobody explained."""

ZERO_WRENCH_VWI = "zero wrench: the virtual work W^T K^-1 W is 0, so the VWI 1/(W^T K^-1 W) is undefined"
"""Why the VWI (eq. 17) does not exist for W = 0 (every pose may still be reachable and regular)."""

NO_ENERGY_SHARES = "zero wrench: no strain energy is stored, so its shares (energy / total) are undefined"
"""Why the shares of the strain-energy breakdown do not exist for W = 0."""

NO_REGULAR_POSE = "no pose of the grid is reachable and regular"
"""Why the worst/mean/best VWI of a grid does not exist."""


def vwi_reason(vwi: float) -> str | None:
    """Why a VWI [1/J] does not exist, or None when it does: infinite for a zero wrench, NaN where no pose had a result."""
    if math.isinf(vwi):
        return ZERO_WRENCH_VWI
    if math.isnan(vwi):
        return NO_REGULAR_POSE
    return None


def undefined(payload: dict[str, Any], key: str, reason: str) -> dict[str, Any]:
    """Write ``payload[key]`` as a number that does not exist: ``null`` and ``payload["status"][key] = reason``; return ``payload``."""
    payload[key] = None
    payload.setdefault(STATUS, {})[key] = reason
    return payload


def _plain(value: Any) -> Any:
    """Numpy scalars and arrays as Python numbers and lists; anything else unchanged."""
    tolist = getattr(value, "tolist", None)
    if tolist is not None and type(value).__module__.startswith("numpy"):
        return tolist()
    return value


def _has_nonfinite(value: Any) -> bool:
    """Whether ``value`` is, or a list/tuple (at any depth) holds, a non-finite float."""
    if isinstance(value, float):
        return not math.isfinite(value)
    return isinstance(value, list | tuple) and any(_has_nonfinite(_plain(v)) for v in value)


def strict(value: Any) -> Any:
    """``value`` with the rule above applied: plain types, non-finite numbers as ``null`` with a reason in ``status``.

    ``status`` is reserved: in a mapping it must hold the reasons (a mapping of key to text).
    """
    value = _plain(value)
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, list | tuple):
        return [strict(v) for v in value]
    if not isinstance(value, Mapping):
        return value
    reasons = {str(k): str(v) for k, v in dict(value.get(STATUS) or {}).items()}
    out: dict[str, Any] = {}
    for key, item in value.items():
        if key == STATUS:
            continue
        if _has_nonfinite(_plain(item)):
            reasons.setdefault(str(key), NOT_FINITE)
        out[str(key)] = strict(item)
    if reasons:
        out[STATUS] = reasons
    return out


def dumps(payload: Any) -> str:
    """The payload as strict JSON text (see the module docstring), indented by 2."""
    return json.dumps(strict(payload), indent=2, allow_nan=False)


def print_json(payload: Any) -> None:
    """One strict JSON value on stdout."""
    sys.stdout.write(dumps(payload) + "\n")
