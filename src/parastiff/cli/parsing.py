"""Parsing the CLI's number options: poses, wrenches, counts and tolerances.

Each function names the option in its error (an
:class:`~parastiff.errors.InvalidInputError`, printed as one line, exit status 2).
Options that argparse reads as ``type=float`` or ``int`` are checked after parsing
with :func:`check_number` and :func:`check_count` (finite, in range).

numpy is imported by the functions that return arrays, not here: building the
parser must not import it (start-up time of ``parastiff --help``).
"""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING

from ..conventions import POSE_COORDINATES
from ..errors import InvalidInputError

if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import NDArray

    from ..payload import Payload

GRAVITY_ALONE = "default"
"""What argparse stores for ``--gravity`` given without a vector (9.81 m/s^2 along -z)."""

_PI_TERM = re.compile(r"^(?P<sign>[+-]?)(?P<factor>\d*\.?\d*(?:e[+-]?\d+)?)\*?pi(?:/(?P<div>\d+\.?\d*))?$")


def parse_number(text: str, what: str) -> float:
    """A float, or a multiple of pi such as ``pi/9``, ``-2pi/3``, ``0.5*pi``."""
    token = text.strip().lower()
    try:
        value = float(token)
    except ValueError:
        match = _PI_TERM.match(token)
        if not match:
            raise InvalidInputError(f"{what}: cannot read {text!r} as a number (use e.g. 0.43, -1e3, pi/9)") from None
        factor = float(match["factor"]) if match["factor"] else 1.0
        divisor = float(match["div"]) if match["div"] else 1.0
        if divisor == 0.0:
            raise InvalidInputError(f"{what}: {text!r} divides by zero") from None
        value = (-1.0 if match["sign"] == "-" else 1.0) * factor * math.pi / divisor
    if not math.isfinite(value):
        raise InvalidInputError(f"{what}: {text!r} is not finite")
    return value


def parse_vector(text: str, length: int, what: str) -> NDArray[np.float64]:
    """``"a,b,c,..."`` into ``length`` finite numbers."""
    import numpy as np

    parts = [p for p in text.split(",")]
    if len(parts) != length:
        raise InvalidInputError(f"{what} needs {length} comma-separated numbers, got {len(parts)} in {text!r}")
    return np.array([parse_number(p, what) for p in parts])


def parse_pose(text: str, what: str = "--pose") -> NDArray[np.float64] | dict[str, float]:
    """``x,y,z,roll,pitch,yaw`` [m, rad], or ``name=value,...`` for some coordinates; ``what`` names the option in errors."""
    if "=" not in text:
        return parse_vector(text, 6, what)
    values: dict[str, float] = {}
    for item in text.split(","):
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or key not in POSE_COORDINATES:
            raise InvalidInputError(f"{what}: {item!r} is not name=value with name in {', '.join(POSE_COORDINATES)}")
        if key in values:
            raise InvalidInputError(f"{what}: {key} is given twice in {text!r}")
        values[key] = parse_number(value, f"{what} {key}")
    return values


def parse_about(text: str | None, what: str = "--about") -> NDArray[np.float64] | str | None:
    """``x,y,z`` [m] (three numbers: a point of the platform frame), or a link's name; None stays None."""
    if text is None:
        return None
    name = text.strip()
    if not name:
        raise InvalidInputError(f"{what} needs x,y,z [m] in the platform frame or a link name, got {text[:80]!r}")
    if "," in name or _is_number(name):
        return parse_vector(name, 3, what)
    return name


def _is_number(text: str) -> bool:
    """Whether ``text`` reads as one number, finite or not (``0.1``, ``nan``, ``pi/9``)."""
    try:
        float(text)
    except ValueError:
        return _PI_TERM.match(text.lower()) is not None
    return True


def parse_count(text: str, what: str, minimum: int, maximum: int) -> int:
    """An integer in ``minimum..maximum`` (``what`` names it in errors)."""
    try:
        value = int(text.strip())
    except ValueError:
        raise InvalidInputError(f"{what}: {text[:80]!r} is not an integer") from None
    return check_count(value, what, minimum, maximum)


def check_number(value: float | None, what: str, minimum: float, *, inclusive: bool = True) -> float | None:
    """``value`` (None passes) after checking it is finite and >= ``minimum`` (> with ``inclusive=False``)."""
    if value is None:
        return None
    bound = f">= {minimum:g}" if inclusive else f"> {minimum:g}"
    if not math.isfinite(value) or value < minimum or (not inclusive and value == minimum):
        raise InvalidInputError(f"{what} needs a finite number {bound}, got {value!r}")
    return value


def check_count(value: int, what: str, minimum: int, maximum: int) -> int:
    """``value`` after checking it is in ``minimum..maximum``."""
    if not minimum <= value <= maximum:
        raise InvalidInputError(f"{what}: {value} is outside {minimum}..{maximum:,}")
    return value


def parse_sampling(text: str, what: str, names: tuple[str, str, str], example: str, minimum: int, maximum: int) -> tuple[float, float, int]:
    """``START:STOP:COUNT`` of option ``what`` (its parts called ``names`` in messages) -> (start, stop, count).

    The count is a whole number from ``minimum`` to ``maximum`` and STOP is not below START.
    """
    first, last, number = names
    parts = str(text).split(":")
    if len(parts) != 3:
        raise InvalidInputError(f"{what} must be {first}:{last}:{number}, e.g. {example}; got {str(text)[:80]!r}")
    start, stop = (parse_vector(part, 1, what)[0] for part in parts[:2])
    try:
        count = int(parts[2])
    except ValueError:
        raise InvalidInputError(f"{what} {number} must be a whole number, got {parts[2][:40]!r}") from None
    if not minimum <= count <= maximum:
        raise InvalidInputError(f"{what} {number} must be from {minimum} to {maximum}, got {count}")
    if stop < start:
        raise InvalidInputError(f"{what} {last} must not be below {first}, got {start:g}:{stop:g}")
    return float(start), float(stop), count


def parse_gravity(text: str | None) -> NDArray[np.float64] | bool | None:
    """``--gravity``'s value: None when not given, True when given alone (9.81 m/s^2 along -z), else the vector [m/s^2]."""
    if text is None:
        return None
    return True if text == GRAVITY_ALONE else parse_vector(text, 3, "--gravity")


def parse_payload(text: str | None, gravity: object = None, needs_gravity: bool = True) -> Payload | None:
    """``--payload``'s value (see :data:`parastiff.payload.PAYLOAD_FORMAT`); with ``needs_gravity``, refused without --gravity."""
    from ..payload import Payload

    if text is None:
        return None
    if needs_gravity and gravity is None:
        raise InvalidInputError("--payload weighs only under gravity: add --gravity (9.81 m/s^2 along -z) or --gravity GX,GY,GZ")
    return Payload.parse(text)
