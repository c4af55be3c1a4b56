"""Offset Cardans and cranks held at their commanded actuators: their exact resistance and tangent stiffness (plain numpy).

Both legs end in a ball at B, so what a leg does to the platform depends on B alone: its
strain energy E(B) [J], the force it resists with, g = dE/dB [N] (applied at B; for a
two-force leg g = t s, tension positive), and the Hessian H = d^2 E / dB^2 [N/m]. On the
platform, with the lever b = B - P and D = (dp; dtheta) as in :mod:`.tangent`,

    rho = (g; b x g),   d rho / dD = [[H, -H [b]x], [[b]x H, [g]x [b]x - [b]x H [b]x]]

(the two-force leg's K_e + K_g of :mod:`.tangent` with g = t s and H = k s s^T + t Pi / L).

- Offset Cardan (2R-P-S): the slide locked at its commanded coordinate d0 with the stiffness
  k of the leg's components at the commanded |A B| (as the linear analysis takes it):
  E = k (d(B) - d0)^2 / 2 with d(B) the closed form of :mod:`parastiff.batch.offset_cardans`.
  The gradient of d is the force f a unit slide force puts through B, signed by the slide:
  grad d = sigma f with sigma = sign(f . u'), so t = sigma k (d - d0) is the slide's force,
  g = t f and H = k f f^T + t df/dB, df/dB by central differences of the closed form with a
  step of :data:`HESSIAN_STEP` times |A B| (symmetrised).
- Crank (R-S-S): the motor locked at its commanded angle theta0 with k_theta [N m/rad], the
  rod of rest length l0 and axial stiffness k_r = 1 / c_rod [N/m]: the crank turns
  elastically under the rod's pull, E(B) = min over theta of
  k_theta (theta - theta0)^2 / 2 + k_r (|B - S(theta)| - l0)^2 / 2. At the minimum (Newton in
  theta from the rigid rod's angle) g = t n, t the rod's force and n its unit vector S -> B;
  with H_r = k_r n n^T + t (I - n n^T) / l, S' = dS/dtheta = a x (S - c) and S'' = a x S',

      e_tt = k_theta + S'^T H_r S' - t n . S'',     H = H_r - (H_r S')(H_r S')^T / e_tt.

  Unloaded, H = k n n^T with 1/k = c_rod + m^2 / k_theta (m = n . S', the rod's moment arm
  about the crank axis): the K of :mod:`parastiff.batch.crank_legs`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..batch.crank_legs import K_A, K_C, K_INV_THETA, K_ROD, K_ROD_COMPLIANCE, K_V, CrankLegs, crank_angles
from ..batch.offset_cardans import OffsetCardans, offset_forces, offset_joints, offset_slides
from ..errors import EquilibriumError
from ..spatial import skew

Matrix = NDArray[np.float64]
Vector = NDArray[np.float64]

HESSIAN_STEP = 5e-6
"""Central-difference step of df/dB [fraction of |A B|]: near eps^(1/3), where truncation
(step^2 |f'''| / 6) and rounding (eps |f| / step) are both ~1e-11 of df/dB."""

JOINT_TOLERANCE = 1e-9
"""Accepted excursion past a joint limit along a load path [m or rad]."""

ROUNDING = 2.2e-16
"""One unit in the last place (eps), relative to a leg's size: see :attr:`GeneralLegs.rounding_floor`."""

CRANK_ITERATIONS = 30
CRANK_STEP_TOLERANCE = 1e-15
"""Newton in the crank angle stops when its step is below this [rad]."""


@dataclass(frozen=True)
class _Offset:
    legs: OffsetCardans
    base_points: Matrix  # A (m x 3) [m]
    local_points: Matrix  # B, platform frame about the analysis point (m x 3) [m]
    rest: Vector  # d0 [m]
    stiffness: Vector  # k [N/m]
    steps: Vector  # central-difference steps [m]


@dataclass(frozen=True)
class _Crank:
    legs: CrankLegs
    local_points: Matrix
    rest: Vector  # theta0 [rad]


@dataclass(frozen=True)
class GeneralLegs:
    """A mechanism's offset Cardans and cranks, locked at the commanded pose (see the module docstring).

    Build with :func:`locked_general_legs`; ``rows`` are their indices among the limbs.
    """

    offset: _Offset | None
    crank: _Crank | None
    names: tuple[str, ...]

    @property
    def rounding_floor(self) -> float:
        """How closely [N] rounding lets the legs' forces balance a load: :data:`ROUNDING` of sum k l.

        A leg's force is a stiffness times a difference of coordinates of its own size
        (k (d - d0), k_r (l - l0)), each known to a few units in the last place of that size;
        a soft crank servo behind a stiff rod leaves the Newton steps at this floor.
        """
        total = 0.0
        if self.offset is not None:
            total += float((self.offset.stiffness * self.offset.steps / HESSIAN_STEP).sum())
        if self.crank is not None:
            table = self.crank.legs.table
            total += float((table[:, K_ROD] / table[:, K_ROD_COMPLIANCE]).sum())
        return ROUNDING * total

    @property
    def rows(self) -> NDArray[np.intp]:
        """Their rows among the mechanism's limbs (offset Cardans first, then cranks)."""
        parts = [part.legs.rows for part in (self.offset, self.crank) if part is not None]
        return np.concatenate(parts) if parts else np.zeros(0, dtype=np.intp)

    def resistance(self, rotation: Matrix, position: Vector, tensions: Vector | None = None) -> tuple[Vector, Vector, Matrix]:
        """(t, sum rho, sum d rho / dD) of the legs with the platform at (R, P): forces [N], wrench [N, N m], 6 x 6 [SI].

        With ``tensions`` (one per row of :attr:`rows`) the forces are taken as given and the
        geometry stays that of the commanded pose: the first-order K_T of the commanded pose.

        Raises:
            EquilibriumError: no configuration of a leg's joints reaches its ball within the
                joints' limits, or a crank turns unstable under its rod's pull.

        """
        parts: list[tuple[Vector, Matrix, NDArray[np.float64], Matrix]] = []
        given = None if tensions is None else np.asarray(tensions, dtype=np.float64)
        start = 0
        if self.offset is not None:
            count = self.offset.legs.rows.size
            part = None if given is None else given[:count]
            parts.append(self._offset_resistance(self.offset, rotation, position, part))
            start = count
        if self.crank is not None:
            part = None if given is None else given[start:]
            parts.append(self._crank_resistance(self.crank, rotation, position, part))
        t_all, g_all, h_all, balls = (np.concatenate([p[k] for p in parts]) for k in range(4))
        levers = balls - position
        wrench = np.concatenate([g_all.sum(axis=0), np.cross(levers, g_all).sum(axis=0)])
        return t_all, wrench, sum((ball_tangent(g, h, b) for g, h, b in zip(g_all, h_all, levers, strict=True)), np.zeros((6, 6)))

    def _offset_resistance(
        self, legs: _Offset, rotation: Matrix, position: Vector, given: Vector | None
    ) -> tuple[Vector, Matrix, NDArray[np.float64], Matrix]:
        balls = legs.local_points @ rotation.T + position
        t1, t2, d, reached = offset_joints(legs.legs, balls, JOINT_TOLERANCE)
        _refuse_unreached(reached, legs.legs.names, "its Cardan and slide")
        f = offset_forces(legs.legs, legs.base_points, balls, t1, t2)
        sigma = np.sign((f * offset_slides(legs.legs, t1, t2)).sum(axis=1))
        t = sigma * legs.stiffness * (d - legs.rest) if given is None else given
        jacobian = np.zeros((balls.shape[0], 3, 3))
        for axis in range(3):
            step = np.zeros_like(balls)
            step[:, axis] = legs.steps
            plus, minus = balls + step, balls - step
            fp = offset_forces(legs.legs, legs.base_points, plus, *offset_joints(legs.legs, plus, np.inf)[:2])
            fm = offset_forces(legs.legs, legs.base_points, minus, *offset_joints(legs.legs, minus, np.inf)[:2])
            jacobian[:, :, axis] = (fp - fm) / (2.0 * legs.steps[:, None])
        jacobian = 0.5 * (jacobian + jacobian.transpose(0, 2, 1))
        hessian = legs.stiffness[:, None, None] * f[:, :, None] * f[:, None, :] + t[:, None, None] * jacobian
        return t, t[:, None] * f, hessian, balls

    def _crank_resistance(
        self, legs: _Crank, rotation: Matrix, position: Vector, given: Vector | None
    ) -> tuple[Vector, Matrix, NDArray[np.float64], Matrix]:
        table = legs.legs.table
        balls = legs.local_points @ rotation.T + position
        a, c, v = table[:, K_A : K_A + 3], table[:, K_C : K_C + 3], table[:, K_V : K_V + 3]
        rest_length, k_theta, k_rod = table[:, K_ROD], 1.0 / table[:, K_INV_THETA], 1.0 / table[:, K_ROD_COMPLIANCE]
        along = (a * v).sum(axis=1)[:, None] * a
        v_perp = v - along
        w = np.cross(a, v_perp)
        if given is None:
            theta, _, reached = crank_angles(legs.legs, balls, JOINT_TOLERANCE)
            _refuse_unreached(reached, legs.legs.names, "its crank")
            for _ in range(CRANK_ITERATIONS):
                s, ds, dds, n, length, t, h_rod = _crank_state(theta, balls, c, along, v_perp, w, rest_length, k_rod)
                curvature = k_theta + np.einsum("ki,kij,kj->k", ds, h_rod, ds) - t * (n * dds).sum(axis=1)
                if (curvature <= 0.0).any():
                    names = [legs.legs.names[i] for i in np.flatnonzero(curvature <= 0.0)]
                    raise EquilibriumError(f"the crank of leg {names[0]} turns unstable under its rod's pull (no equilibrium of the crank)")
                step = -(k_theta * (theta - legs.rest) - t * (n * ds).sum(axis=1)) / curvature
                theta = theta + step
                if np.abs(step).max() <= CRANK_STEP_TOLERANCE:
                    break
            s, ds, dds, n, length, t, h_rod = _crank_state(theta, balls, c, along, v_perp, w, rest_length, k_rod)
        else:  # the commanded geometry, the forces given
            s, ds, dds, n, length, _, _ = _crank_state(legs.rest, balls, c, along, v_perp, w, rest_length, k_rod)
            t = given
            h_rod = k_rod[:, None, None] * n[:, :, None] * n[:, None, :] + (t / length)[:, None, None] * (
                np.eye(3)[None] - n[:, :, None] * n[:, None, :]
            )
        curvature = k_theta + np.einsum("ki,kij,kj->k", ds, h_rod, ds) - t * (n * dds).sum(axis=1)
        coupling = np.einsum("kij,kj->ki", h_rod, ds)
        hessian = h_rod - coupling[:, :, None] * coupling[:, None, :] / curvature[:, None, None]
        return t, t[:, None] * n, hessian, balls


def _crank_state(
    theta: Vector, balls: Matrix, c: Matrix, along: Matrix, v_perp: Matrix, w: Matrix, rest_length: Vector, k_rod: Vector
) -> tuple[Matrix, Matrix, Matrix, Matrix, Vector, Vector, NDArray[np.float64]]:
    """S, S', S'', n, l, t = k_r (l - l0) and H_r of every crank at angles ``theta``."""
    cos_t, sin_t = np.cos(theta)[:, None], np.sin(theta)[:, None]
    s = c + along + v_perp * cos_t + w * sin_t
    ds = -v_perp * sin_t + w * cos_t
    dds = -v_perp * cos_t - w * sin_t
    rod = balls - s
    length = np.sqrt((rod * rod).sum(axis=1))
    n = rod / length[:, None]
    t = k_rod * (length - rest_length)
    outer = n[:, :, None] * n[:, None, :]
    h_rod = k_rod[:, None, None] * outer + (t / length)[:, None, None] * (np.eye(3)[None] - outer)
    return s, ds, dds, n, length, t, h_rod


def ball_tangent(gradient: Vector, hessian: Matrix, lever: Vector) -> Matrix:
    """The tangent d rho / dD (6 x 6) of a leg resisting with ``gradient`` g [N] at a ball of lever b [m], H = ``hessian`` [N/m]."""
    b = skew(lever)
    out = np.empty((6, 6))
    out[:3, :3] = hessian
    out[:3, 3:] = -hessian @ b
    out[3:, :3] = b @ hessian
    out[3:, 3:] = skew(gradient) @ b - b @ hessian @ b
    return out


def _refuse_unreached(reached: NDArray[np.bool_], names: tuple[str, ...], what: str) -> None:
    if not reached.all():
        name = names[int(np.flatnonzero(~reached)[0])]
        raise EquilibriumError(f"leg {name} cannot follow the platform: no configuration of {what} within its limits reaches its ball")


def locked_general_legs(
    offset: OffsetCardans | None,
    crank: CrankLegs | None,
    base_points: Matrix,
    platform_points: Matrix,
    compliances: Vector,
    rotation: Matrix,
    position: Vector,
) -> GeneralLegs:
    """The legs of ``offset`` and ``crank`` locked at the commanded pose (R, P) [m].

    Args:
        offset: the mechanism's offset-Cardan constants (:func:`parastiff.kinematics.record.offset_cardans`).
        crank: its cranks' constants (:func:`parastiff.kinematics.record.crank_legs`).
        base_points: every limb's A at the commanded pose (n x 3) [m].
        platform_points: every limb's B there (n x 3) [m].
        compliances: every limb's axial compliance at its commanded |A B| [m/N] (the offset
            Cardans' slide stiffness is its inverse).
        rotation: the platform's orientation at the commanded pose.
        position: the analysis' point there [m]; levers are taken from it.

    """
    off = None
    names: list[str] = []
    if offset is not None:
        rows = offset.rows
        balls, base = platform_points[rows], base_points[rows]
        t1, t2, d, _ = offset_joints(offset, balls, np.inf)
        lengths = np.linalg.norm(balls - base, axis=1)
        off = _Offset(offset, base, (balls - position) @ rotation, d, 1.0 / compliances[rows], HESSIAN_STEP * lengths)
        names += offset.names
    cr = None
    if crank is not None:
        balls = platform_points[crank.rows]
        theta, _, _ = crank_angles(crank, balls, np.inf)
        cr = _Crank(crank, (balls - position) @ rotation, theta)
        names += crank.names
    return GeneralLegs(off, cr, tuple(names))
