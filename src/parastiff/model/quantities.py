"""Quantities written with their unit, as datasheets give them: ``"20 N/um"``, ``"210 GPa"``, ``"300 mm"``.

Wherever a model file expects a number it may give a plain number (SI, the
default) or a string holding a number and a unit of the dimension that is
expected there. :data:`UNITS` lists, per dimension, every unit read and its size
in SI; a unit of another dimension (a length where a stiffness is expected) or
one not listed is refused with the accepted units named. Spaces between the
number and the unit, and inside the unit (``"N m/rad"``, ``"Nm/rad"``), are
optional; ``u`` and ``µ`` both mean micro.
"""

from __future__ import annotations

import math
import re
from typing import Any

from ..errors import InvalidInputError
from ..validation import quoted

UNITS: dict[str, dict[str, float]] = {
    "stiffness": {"N/m": 1.0, "kN/m": 1e3, "N/mm": 1e3, "MN/m": 1e6, "N/um": 1e6, "kN/mm": 1e6, "N/nm": 1e9, "kN/um": 1e9},
    "modulus": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9, "N/m^2": 1.0, "N/mm^2": 1e6},
    "stress": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9, "N/m^2": 1.0, "N/mm^2": 1e6},
    "length": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6},
    "area": {"m^2": 1.0, "cm^2": 1e-4, "mm^2": 1e-6},
    "second moment": {"m^4": 1.0, "cm^4": 1e-8, "mm^4": 1e-12},
    "rotational stiffness": {
        "Nm/rad": 1.0,
        "Nmm/rad": 1e-3,
        "Nm/mrad": 1e3,
        "Nm/urad": 1e6,
        "Nm/deg": 180.0 / math.pi,
        "Nmm/mrad": 1.0,
    },
    "angle": {"rad": 1.0, "mrad": 1e-3, "deg": math.pi / 180.0},
    "damping": {"Ns/m": 1.0, "kNs/m": 1e3, "Ns/mm": 1e3, "Ns/um": 1e6},
}
"""Dimension -> unit (written without spaces, ``u`` for micro) -> its size in SI (N/m, Pa, m, m^2, m^4, N m/rad, N s/m); a stress
(yield strength) is written as a modulus is."""

SI_UNIT = {dimension: next(iter(units)) for dimension, units in UNITS.items()}
"""The SI unit of every dimension (a plain number is in it)."""

_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def _normalised_unit(text: str) -> str:
    return text.replace("µ", "u").replace("μ", "u").replace(" ", "").replace("·", "").replace("*", "").replace("²", "^2").replace("⁴", "^4")


def accepted_units(dimension: str) -> str:
    """The units of ``dimension`` as a message lists them."""
    return ", ".join(UNITS[dimension])


def parse_quantity(value: Any, dimension: str, what: str) -> float:
    """The value [SI] of a number or of a ``"<number> <unit>"`` string of ``dimension`` (a key of :data:`UNITS`).

    ``what`` names the field for messages. A string without a unit is a number in SI.
    Range checks are left to the caller (and positivity to the records).

    Raises:
        InvalidInputError: not a number, an unknown unit, or a unit of another dimension.

    """
    if isinstance(value, bool):
        raise InvalidInputError(f"{what} must be a number or a quantity such as '20 N/um', got {quoted(value)}")
    if isinstance(value, int):
        if abs(value) > 2**1023:  # float() would overflow
            raise InvalidInputError(f"{what} is out of range, got {quoted(value)}")
        return float(value)
    if isinstance(value, float):
        return value
    if not isinstance(value, str):
        raise InvalidInputError(f"{what} must be a number or a quantity such as '20 N/um', got {quoted(value)}")
    match = _QUANTITY.match(value)
    if match is None:
        try:
            return float(value)  # nan, inf: refused by the callers with their own message
        except ValueError:
            raise InvalidInputError(
                f"{what} must be a number [{SI_UNIT[dimension]}] or a number and a unit ({accepted_units(dimension)}), got {quoted(value)}"
            ) from None
    number, unit = float(match.group(1)), _normalised_unit(match.group(2))
    if not unit:
        return number
    units = UNITS[dimension]
    if unit in units:
        return number * units[unit]
    others = [d for d, table in UNITS.items() if unit in table]
    found = f": {quoted(match.group(2), 20)} is a unit of {others[0]}" if others else f": unknown unit {quoted(match.group(2), 20)}"
    raise InvalidInputError(f"{what} must be a {dimension}{found}; units of {dimension}: {accepted_units(dimension)}")


__all__ = ["SI_UNIT", "UNITS", "accepted_units", "parse_quantity"]
