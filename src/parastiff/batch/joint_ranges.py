"""The joints' angular ranges as plain arrays, and the poses whose joints leave them (numpy).

Two kinds of range, both read from the model (``kinematics/record.py`` builds the record):

- a **cone** at either end of a leg: the largest angle [rad] between the leg's direction and
  the joint's neutral axis, the leg's direction at home in the frame of the body the
  joint sits on (the base for the base joint, the platform for the platform joint). A
  ball or S joint's range is one cone (``base_cone``, ``platform_cone`` of a ``<limb>``);
- the **URDF limits of the two revolutes of a base joint** that turn the leg (a U joint's
  two axes; an S made of three revolutes has its spin free). With the axes a1 (fixed in
  the base), a2 (turning with a1) and the home direction e, all three orthogonal (a
  Cardan joint whose cross sits across the leg), and s = (a2 x e).a1 = +-1, the leg's
  direction d = R(a1, t1) R(a2, t2) e gives

      t2 = asin(s d.a1),   t1 = atan2(-s d.a2, d.e),

  the branch with |t2| <= pi/2, the one the closed form takes (nearest to zero). A base
  joint whose axes are not orthogonal so is not checked here (the single-pose path checks
  its revolutes' limits from Pinocchio's q).

Angles are compared with a slack of :data:`ANGLE_TOLERANCE`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..readonly import freeze, read_only

Array = NDArray[np.float64]

ANGLE_TOLERANCE = 1e-9
"""[rad] by which a joint may pass its range (rounding of the closure)."""


@dataclass(frozen=True, eq=False)
class JointRanges:
    """The angular ranges of a mechanism's joints (rad; base and platform frames; read-only).

    Attributes:
        limb_names: for messages.
        home_directions: n x 3, every leg's unit direction A -> B at home, base frame.
        home_directions_platform: n x 3, the same in the platform frame.
        base_cone, platform_cone: n, the cone of each end [rad]; inf where none is stated.
        axes: n x 3 x 3, rows a1, a2 and s e of each base joint's two turning axes (base frame, at home).
        angle_low, angle_high: n x 2, the URDF limits of t1 and t2 [rad]; -inf / inf where
            the joint is not limited or its axes are not orthogonal to each other and the leg.
        angle_names: n x 2 joint names (for messages).

    """

    limb_names: tuple[str, ...]
    home_directions: Array
    home_directions_platform: Array
    base_cone: Array
    platform_cone: Array
    axes: Array
    angle_low: Array
    angle_high: Array
    angle_names: tuple[tuple[str, str], ...]

    def __post_init__(self) -> None:
        for name in ("home_directions", "home_directions_platform", "base_cone", "platform_cone", "axes", "angle_low", "angle_high"):
            object.__setattr__(self, name, read_only(getattr(self, name)))

    @property
    def cones(self) -> bool:
        """Whether any cone is stated."""
        return bool(np.isfinite(self.base_cone).any() or np.isfinite(self.platform_cone).any())

    @property
    def angles(self) -> bool:
        """Whether any base joint's angle is limited."""
        return bool(np.isfinite(self.angle_low).any() or np.isfinite(self.angle_high).any())

    @property
    def limited(self) -> bool:
        """Whether any range binds at all (else nothing need be checked)."""
        return self.cones or self.angles


TWO_PI = 2.0 * np.pi


def within(angle: Array, low: Array, high: Array) -> NDArray[np.bool_]:
    """Whether ``angle`` [rad] lies in [low, high] up to whole turns (a URDF range may be [0, 2 pi], an angle is in (-pi, pi])."""
    with np.errstate(invalid="ignore"):  # an unlimited side: inf - inf
        past_low = np.mod(angle - low, TWO_PI)
        inside = (past_low <= high - low + ANGLE_TOLERANCE) | (TWO_PI - past_low <= ANGLE_TOLERANCE)
    return np.where(np.isfinite(low) & np.isfinite(high), inside, (angle >= low - ANGLE_TOLERANCE) & (angle <= high + ANGLE_TOLERANCE))


def cone_angles(ranges: JointRanges, rotations: Array, directions: Array) -> tuple[Array, Array]:
    """The angles [rad] of every leg to its base and platform cones' axes (each N x n).

    ``rotations``: N x 3 x 3 platform orientations; ``directions``: N x n x 3 unit leg directions (base frame).
    """
    base = np.einsum("pij,ij->pi", directions, ranges.home_directions)
    local = np.einsum("pji,pkj->pki", rotations, directions)  # R^T d per leg
    platform = np.einsum("pij,ij->pi", local, ranges.home_directions_platform)
    return np.arccos(np.clip(base, -1.0, 1.0)), np.arccos(np.clip(platform, -1.0, 1.0))


def base_angles(ranges: JointRanges, directions: Array) -> Array:
    """t1 and t2 [rad] of every base joint (N x n x 2) from the unit leg directions (N x n x 3)."""
    projected = np.einsum("pij,ikj->pik", directions, ranges.axes)  # d.a1, d.a2, d.(s e)
    sign = np.sign(np.einsum("ij,ij->i", ranges.axes[:, 2], ranges.home_directions))  # s
    t2 = np.arcsin(np.clip(sign * projected[..., 0], -1.0, 1.0))
    t1 = np.arctan2(-sign * projected[..., 1], sign * projected[..., 2])
    return np.stack([t1, t2], axis=-1)


def outside(ranges: JointRanges, rotations: Array, directions: Array) -> NDArray[np.bool_]:
    """N booleans: True where a joint of the pose is outside its range."""
    out = np.zeros(directions.shape[0], dtype=bool)
    if ranges.cones:
        base, platform = cone_angles(ranges, rotations, directions)
        out |= (base > ranges.base_cone + ANGLE_TOLERANCE).any(axis=1)
        out |= (platform > ranges.platform_cone + ANGLE_TOLERANCE).any(axis=1)
    if ranges.angles:
        angles = base_angles(ranges, directions)
        out |= (~within(angles, ranges.angle_low, ranges.angle_high)).any(axis=(1, 2))
    return freeze(out)


def first_outside(ranges: JointRanges, rotation: Array, directions: Array) -> str | None:
    """What the first joint outside its range is, in limb order (base cone, platform cone, angles), or None."""
    base, platform = cone_angles(ranges, rotation[None], directions[None])
    angles = base_angles(ranges, directions[None])[0]
    for i, limb in enumerate(ranges.limb_names):
        if base[0, i] > ranges.base_cone[i] + ANGLE_TOLERANCE:
            return f"limb {limb}'s base joint would turn {np.degrees(base[0, i]):.4g} deg off its axis, beyond its cone of {np.degrees(ranges.base_cone[i]):.4g} deg"
        if platform[0, i] > ranges.platform_cone[i] + ANGLE_TOLERANCE:
            return (
                f"limb {limb}'s platform joint would turn {np.degrees(platform[0, i]):.4g} deg off its axis, "
                f"beyond its cone of {np.degrees(ranges.platform_cone[i]):.4g} deg"
            )
        for k in range(2):
            low, high = ranges.angle_low[i, k], ranges.angle_high[i, k]
            if not within(angles[i, k], low, high):
                return (
                    f"limb {limb}'s joint {ranges.angle_names[i][k]} would be at {np.degrees(angles[i, k]):.4g} deg, "
                    f"outside its range [{np.degrees(low):.4g}, {np.degrees(high):.4g}] deg"
                )
    return None


# Columns of the compiled kernels' joint table (n x N_JOINT_COLUMNS, one row per leg): the comparisons of
# outside() written without transcendental functions, with the tolerance folded in.
(J_BX, J_BY, J_BZ, J_AX, J_AY, J_AZ) = range(6)  # b [m, platform frame], A [m]
(J_D0X, J_D0Y, J_D0Z, J_COS_BASE) = range(6, 10)  # the base cone's axis and cos(cone + tol) (-2: none)
(J_DPX, J_DPY, J_DPZ, J_COS_PLATFORM) = range(10, 14)  # the platform cone's axis (platform frame), its cosine
(J_A1X, J_A1Y, J_A1Z, J_A2X, J_A2Y, J_A2Z, J_EX, J_EY, J_EZ) = range(14, 23)  # a1, a2, s e
(J_TAN_LOW1, J_TAN_HIGH1, J_SIN_LOW2, J_SIN_HIGH2) = range(23, 27)  # tan of t1's limits, sin of t2's (+-inf: none)
N_JOINT_COLUMNS = 27


def algebraic(ranges: JointRanges) -> bool:
    """Whether every angle limit lies strictly within (-pi/2, pi/2), so that tan and sin compare as the angles do."""
    finite = np.concatenate([ranges.angle_low[np.isfinite(ranges.angle_low)], ranges.angle_high[np.isfinite(ranges.angle_high)]])
    return bool((np.abs(finite) < 0.5 * np.pi - 1e-6).all())


def joint_table(ranges: JointRanges, base_points: Array, platform_points: Array) -> Array:
    """The compiled kernels' per-leg joint table (columns ``J_*``) for ranges whose limits are :func:`algebraic`."""
    n = base_points.shape[0]
    out = np.empty((n, N_JOINT_COLUMNS))
    out[:, J_BX : J_BZ + 1], out[:, J_AX : J_AZ + 1] = platform_points, base_points
    out[:, J_D0X : J_D0Z + 1], out[:, J_DPX : J_DPZ + 1] = ranges.home_directions, ranges.home_directions_platform
    with np.errstate(invalid="ignore"):
        out[:, J_COS_BASE] = np.where(np.isfinite(ranges.base_cone), np.cos(np.minimum(ranges.base_cone + ANGLE_TOLERANCE, np.pi)), -2.0)
        out[:, J_COS_PLATFORM] = np.where(
            np.isfinite(ranges.platform_cone), np.cos(np.minimum(ranges.platform_cone + ANGLE_TOLERANCE, np.pi)), -2.0
        )
    out[:, J_A1X : J_EZ + 1] = ranges.axes.reshape(n, 9)
    low, high = ranges.angle_low, ranges.angle_high
    with np.errstate(invalid="ignore"):
        out[:, J_TAN_LOW1] = np.where(np.isfinite(low[:, 0]), np.tan(low[:, 0] - ANGLE_TOLERANCE), -np.inf)
        out[:, J_TAN_HIGH1] = np.where(np.isfinite(high[:, 0]), np.tan(high[:, 0] + ANGLE_TOLERANCE), np.inf)
        out[:, J_SIN_LOW2] = np.where(np.isfinite(low[:, 1]), np.sin(low[:, 1] - ANGLE_TOLERANCE), -np.inf)
        out[:, J_SIN_HIGH2] = np.where(np.isfinite(high[:, 1]), np.sin(high[:, 1] + ANGLE_TOLERANCE), np.inf)
    return out


@dataclass(frozen=True, eq=False)
class OnePoseCheck:
    """The comparisons of :func:`outside` for one pose, on Python floats (quicker than numpy for a handful of legs).

    ``outside_one`` is the quick test the single-pose path runs on every pose; only a pose it
    flags is looked at with :func:`first_outside` (the angles themselves, for the message).

    Attributes:
        rows: per leg, d0, s a1, -s a2, e (base frame), d0' (platform frame), cos of both cones
            (-2: none), sin of t2's limits and tan of t1's (+-inf: none); from :func:`joint_table`.
        angles: whether the base joints' limits are checked.

    """

    rows: tuple[tuple[float, ...], ...]
    angles: bool

    @classmethod
    def of(cls, ranges: JointRanges, base_points: Array, platform_points: Array) -> OnePoseCheck:
        """The check of ``ranges`` (angle limits compared through sin and tan: :func:`algebraic` ranges only)."""
        rows = []
        for c in joint_table(ranges, base_points, platform_points).tolist():
            e = c[J_EX : J_EZ + 1]
            sign = 1.0 if e[0] * c[J_D0X] + e[1] * c[J_D0X + 1] + e[2] * c[J_D0X + 2] >= 0.0 else -1.0
            rows.append(
                (
                    *c[J_D0X : J_D0Z + 1],
                    *(sign * v for v in c[J_A1X : J_A1Z + 1]),
                    *(-sign * v for v in c[J_A2X : J_A2Z + 1]),
                    *(sign * v for v in e),
                    *c[J_DPX : J_DPZ + 1],
                    c[J_COS_BASE],
                    c[J_COS_PLATFORM],
                    c[J_SIN_LOW2],
                    c[J_SIN_HIGH2],
                    c[J_TAN_LOW1],
                    c[J_TAN_HIGH1],
                )
            )
        return cls(tuple(rows), ranges.angles)

    def outside_one(self, rotation: Array, legs: Array, lengths: Array) -> bool:
        """Whether a joint leaves its range at platform orientation ``rotation`` with legs A_i -> B_i ``legs`` (n x 3) [m] of ``lengths``.

        On Python floats: for a handful of legs that is quicker than numpy's small products.
        """
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rotation.tolist()
        for (ux, uy, uz), length, row in zip(legs.tolist(), lengths.tolist(), self.rows, strict=True):
            (d0x, d0y, d0z, a1x, a1y, a1z, a2x, a2y, a2z, ex, ey, ez, px, py, pz, cos_base, cos_platform, s_low, s_high, t_low, t_high) = (
                row
            )
            if ux * d0x + uy * d0y + uz * d0z < cos_base * length:
                return True
            vx, vy, vz = ux * r00 + uy * r10 + uz * r20, ux * r01 + uy * r11 + uz * r21, ux * r02 + uy * r12 + uz * r22  # R^T u
            if vx * px + vy * py + vz * pz < cos_platform * length:
                return True
            if self.angles:
                turn, across, along = ux * a1x + uy * a1y + uz * a1z, ux * a2x + uy * a2y + uz * a2z, ux * ex + uy * ey + uz * ez
                if not (s_low * length <= turn <= s_high * length and along > 0.0 and t_low * along <= across <= t_high * along):
                    return True
        return False
