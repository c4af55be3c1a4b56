"""The inspector API's request bodies: strict JSON objects, checked field by field before any analysis.

Every fault is a :class:`BadRequest` (an :class:`~parastiff.errors.InvalidInputError`)
whose one-line message names the field and what it accepts; the server answers it
with status 400 and keeps serving. Accepted bodies (SI units):

- ``{"pose": [x, y, z, roll, pitch, yaw], "wrench": [fx, fy, fz, mx, my, mz]}``
  [m, rad; N, N m], both optional (the home pose; 1 N downwards);
- ``"model"``: optional, must name the model the server holds;
- ``"show"``: ``{"arrows": bool, "ghost": bool, "ellipsoids": bool}`` (the scene's toggles);
- ``"ranges"``: bool, also return the slider ranges (POST /api/inspect);
- ``"plane"``, ``"range"`` [umin, umax, vmin, vmax], ``"steps"`` (n or [nu, nv]) for POST /api/map;
- ``"mode"`` (an integer 1..6, 1 = lowest frequency) and ``"amplitude"`` [m] for POST /api/mode.

JSON's own limits are tightened: ``NaN``, ``Infinity`` and numbers that overflow to
infinity (``1e400``) are refused, as are values beyond :data:`MAX_POSE` and
:data:`MAX_WRENCH`, bodies over :data:`MAX_BODY` bytes and unknown fields.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from typing import Any

from ..conventions import PLANES
from ..errors import InvalidInputError

MAX_BODY = 64 * 1024
"""Largest request body [bytes]: a request is a few hundred bytes."""
MAX_POSE = 1.0e3
"""Largest |pose coordinate| accepted [m or rad]: a kilometre or ~160 turns is no mechanism's pose."""
MAX_WRENCH = 1.0e12
"""Largest |wrench component| accepted [N or N m]: squares of larger loads (the work W.D) overflow soonest."""
MAX_MAP_STEPS = 401
"""Most samples per axis of a map served to a page (the CLI's ``parastiff map`` has no such limit)."""
DEFAULT_MAP_STEPS = 101
"""Samples per axis of a map when the request gives none."""
SHOW_KEYS = ("arrows", "ghost", "ellipsoids")
"""The scene's toggles (labels are drawn by the page itself)."""
MODES = 6
"""How many natural modes a mechanism has (one per platform twist component): modes are numbered 1..6."""
FIELDS = ("model", "pose", "wrench", "show", "ranges", "plane", "range", "steps", "mode", "amplitude")
"""Every field a body may hold."""


class BadRequest(InvalidInputError):
    """A request body the API does not accept (answered with status 400)."""


@dataclass(frozen=True)
class Request:
    """A checked request (SI).

    Attributes:
        pose: six numbers [m, rad], or None for the home pose.
        wrench: six numbers [N, N m], or None for the default wrench.
        show: toggle name -> on.
        ranges: whether the slider ranges are asked for.
        plane: a plane of :data:`~parastiff.conventions.PLANES`, or None.
        range: (umin, umax, vmin, vmax) [m or rad], or None for the slider ranges.
        steps: (nu, nv) samples of a map.
        mode: the natural mode to animate (1 = lowest frequency), or None.
        amplitude: the largest platform-joint displacement drawn for the mode [m], or None for the default.

    """

    pose: tuple[float, ...] | None = None
    wrench: tuple[float, ...] | None = None
    show: dict[str, bool] = field(default_factory=lambda: dict.fromkeys(SHOW_KEYS, True))
    ranges: bool = False
    plane: str | None = None
    range: tuple[float, ...] | None = None
    steps: tuple[int, int] = (DEFAULT_MAP_STEPS, DEFAULT_MAP_STEPS)
    mode: int | None = None
    amplitude: float | None = None


def _refuse_constant(name: str) -> Any:
    raise BadRequest(f"the request holds {name}, which is not a number JSON allows; give finite numbers")


MAX_INT_DIGITS = 30
"""Digits of a JSON integer read as a number; a longer one (1e30 and beyond as an integer) is refused with 400."""


def _bounded_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise BadRequest(f"the integer {text[:20]}... has {len(text.lstrip('-'))} digits; at most {MAX_INT_DIGITS} are read")
    return int(text)


def parse_body(body: bytes, model: str) -> Request:
    """Check ``body`` (UTF-8 JSON text; empty means ``{}``) for the server holding ``model``.

    Raises:
        BadRequest: see the module docstring.

    """
    if len(body) > MAX_BODY:
        raise BadRequest(f"the request body has {len(body):,} bytes; at most {MAX_BODY:,} are accepted")
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError:
        raise BadRequest("the request body is not UTF-8 text; send a JSON object") from None
    if not text.strip():
        data: Any = {}
    else:
        try:
            data = json.loads(text, parse_constant=_refuse_constant, parse_int=_bounded_int)
        except json.JSONDecodeError as exc:
            raise BadRequest(
                f"the request body is not JSON ({exc.msg} at line {exc.lineno} column {exc.colno}); send a JSON object"
            ) from None
        except BadRequest:
            raise
        except ValueError as exc:  # an integer of thousands of digits (Python's own limit on int())
            raise BadRequest(f"the request body holds a number that cannot be read ({str(exc)[:80]}); send plain numbers") from None
        except RecursionError:
            raise BadRequest("the request body nests too deeply; send a flat JSON object") from None
    if not isinstance(data, dict):
        raise BadRequest(f"the request body must be a JSON object with fields such as pose and wrench, got {type(data).__name__}")
    unknown = [str(k) for k in data if k not in FIELDS]
    if unknown:
        raise BadRequest(f"unknown field {unknown[0][:80]!r}; fields: {', '.join(FIELDS)}")
    if "model" in data and data["model"] != model:
        raise BadRequest(
            f"unknown model {str(data['model'])[:80]!r}: this inspector serves {model!r} (start another with parastiff inspect MODEL)"
        )
    steps = data.get("steps", DEFAULT_MAP_STEPS)
    return Request(
        pose=None if data.get("pose") is None else numbers(data["pose"], 6, "pose", MAX_POSE, "m, rad"),
        wrench=None if data.get("wrench") is None else numbers(data["wrench"], 6, "wrench", MAX_WRENCH, "N, N m"),
        show=_show(data.get("show", {})),
        ranges=_flag(data.get("ranges", False), "ranges"),
        plane=None if data.get("plane") is None else _plane(data["plane"]),
        range=None if data.get("range") is None else _range(data["range"]),
        steps=_steps(steps),
        mode=None if data.get("mode") is None else _mode(data["mode"]),
        amplitude=None if data.get("amplitude") is None else _amplitude(data["amplitude"]),
    )


def numbers(value: Any, length: int, what: str, limit: float, units: str) -> tuple[float, ...]:
    """``value`` as ``length`` finite floats of magnitude <= ``limit`` (``units`` for the message)."""
    if not isinstance(value, list) or len(value) != length:
        got = f"{len(value)} values" if isinstance(value, list) else type(value).__name__
        raise BadRequest(f"{what} must be a list of {length} numbers [{units}], got {got}")
    out = []
    for k, item in enumerate(value):
        if isinstance(item, bool) or not isinstance(item, int | float):
            raise BadRequest(f"{what}[{k}] must be a number, got {json.dumps(item)[:80]}")
        number = float(item)
        if not math.isfinite(number):
            raise BadRequest(f"{what}[{k}] is not finite (a number too large for a float); give a finite number [{units}]")
        if abs(number) > limit:
            raise BadRequest(f"{what}[{k}] = {number:.6g} is beyond the accepted magnitude {limit:g} [{units}]")
        out.append(number)
    return tuple(out)


def _flag(value: Any, what: str) -> bool:
    if not isinstance(value, bool):
        raise BadRequest(f"{what} must be true or false, got {json.dumps(value)[:80]}")
    return value


def _show(value: Any) -> dict[str, bool]:
    if not isinstance(value, dict):
        raise BadRequest(f"show must be an object of toggles ({', '.join(SHOW_KEYS)}), got {json.dumps(value)[:80]}")
    unknown = [str(k) for k in value if k not in SHOW_KEYS]
    if unknown:
        raise BadRequest(f"show: unknown toggle {unknown[0][:80]!r}; toggles: {', '.join(SHOW_KEYS)}")
    return {key: _flag(value.get(key, True), f"show.{key}") for key in SHOW_KEYS}


def _plane(value: Any) -> str:
    if not isinstance(value, str) or value not in PLANES:
        raise BadRequest(f"plane {json.dumps(value)[:80]} is not a plane; planes: {', '.join(PLANES)}")
    return value


def _range(value: Any) -> tuple[float, ...]:
    r = numbers(value, 4, "range", MAX_POSE, "m or rad")
    if not (r[0] < r[1] and r[2] < r[3]):
        raise BadRequest(f"range must be [umin, umax, vmin, vmax] with umin < umax and vmin < vmax, got {list(r)}")
    return r


def _steps(value: Any) -> tuple[int, int]:
    values = value if isinstance(value, list) else [value]
    if len(values) == 1:
        values = values * 2
    if len(values) != 2 or any(isinstance(n, bool) or not isinstance(n, int) or not 2 <= n <= MAX_MAP_STEPS for n in values):
        raise BadRequest(f"steps must be one or two integers in 2..{MAX_MAP_STEPS}, got {json.dumps(value)[:80]}")
    return int(values[0]), int(values[1])


def _mode(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= MODES:
        raise BadRequest(f"mode must be an integer from 1 to {MODES} (1 = lowest frequency), got {json.dumps(value)[:80]}")
    return value


def _amplitude(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(float(value)):
        raise BadRequest(f"amplitude must be a finite number [m], got {json.dumps(value)[:80]}")
    if not 0 < value <= MAX_POSE:
        raise BadRequest(
            f"amplitude = {float(value):.6g} must be a positive length up to {MAX_POSE:g} [m] (the largest platform-joint displacement drawn)"
        )
    return float(value)
