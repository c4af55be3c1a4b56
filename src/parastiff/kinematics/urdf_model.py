"""Pinocchio's model of a URDF text, with urdfdom's refusals turned into one-line errors."""

from __future__ import annotations

import pinocchio as pin

from ..errors import ModelFormatError
from ..model.native_output import captured_native_output, native_error_summary


def build_pinocchio_model(text: str, source: str) -> pin.Model:
    """``pin.buildModelFromXML(text)``, or :class:`ModelFormatError` naming ``source`` and the cause.

    A ``floating`` joint loads as a free-flyer; the base is fixed. What urdfdom
    prints on the C++ side is captured (it never reaches the terminal) and its
    error lines become the cause in the message. urdfdom reports some faults and
    goes on without the element (an ``<inertial>`` missing a component is dropped):
    such a model is refused too, so that nothing is lost without a word.
    """
    failure: Exception | None = None
    with captured_native_output() as printed:
        try:
            model = pin.buildModelFromXML(text)
        except (RuntimeError, ValueError) as exc:
            failure = exc
    cause = native_error_summary(printed.text)
    if failure is None and not cause:
        return model
    cause = cause or str(failure).strip()
    raise ModelFormatError(f"{source}: Pinocchio cannot read the URDF: {cause[:200]}") from failure
