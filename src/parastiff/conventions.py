"""The conventions every layer shares: pose coordinates, their units and the tolerances of a closed loop.

Poses are ``[x, y, z, roll, pitch, yaw]``: the position of the platform reference
point in the base frame [m] and URDF roll-pitch-yaw of the platform frame [rad],
R = Rz(yaw) Ry(pitch) Rx(roll). Twists D = (dp; dtheta) and wrenches W = (F; M) are
ordered (translation; rotation), in base-frame axes, about the platform reference
point. SI units everywhere.
"""

from __future__ import annotations

POSE_COORDINATES = ("x", "y", "z", "roll", "pitch", "yaw")
"""Names of the six pose coordinates, in the order of a pose vector."""

DEFAULT_WRENCH = (0.0, 0.0, -1.0, 0.0, 0.0, 0.0)
"""The wrench [N, N m] analysed when none is given (the command line, the inspector): 1 N down at the reference point."""

POSE_UNITS = {"x": "m", "y": "m", "z": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}
"""SI unit of each pose coordinate."""

PLANES = {
    "xy": ("x", "y"),
    "xz": ("x", "z"),
    "yz": ("y", "z"),
    "roll-pitch": ("roll", "pitch"),
    "roll-yaw": ("roll", "yaw"),
    "pitch-yaw": ("pitch", "yaw"),
}
"""Planes of pose coordinates by name (VWI maps): the two coordinates that vary, the others held fixed."""

CLOSURE_TOLERANCE = 1e-10
"""Largest closure residual [m] (and platform pose error [m, rad]) accepted."""

LENGTH_TOLERANCE = 1e-9
"""Largest violation [m] of a US limb's fixed length or of a stroke limit accepted."""

MAX_CONDITION = 1e10
"""Largest scaled condition number of K accepted before a pose counts as singular."""

__all__ = ["CLOSURE_TOLERANCE", "LENGTH_TOLERANCE", "MAX_CONDITION", "PLANES", "POSE_COORDINATES", "POSE_UNITS"]

TWO_FORCE_TYPES = ("US", "UPS", "SS", "SPS")
"""Limb types with ideal U or S joints at both ends: each transmits one force along A_i B_i."""


REVOLUTE_KINDS = ("JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned")
"""Pinocchio's 1-DOF revolute joint models (``JointModel.shortname()``) a limb takes."""

PRISMATIC_KINDS = ("JointModelPX", "JointModelPY", "JointModelPZ", "JointModelPrismaticUnaligned")
"""Pinocchio's 1-DOF prismatic joint models a limb takes."""
