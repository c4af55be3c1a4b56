"""K, W and D about another point: the screw transport, and the centre of stiffness (plain numpy).

Only the point moves; the axes stay the base frame's. With r = B - A [m] the vector
from the point A that a twist or wrench is about to the new point B:

* twist (velocity of the point; rotation): D_A = T D_B, T = [[I, [r]x], [0, I]],
  because the point A moves by dp_A = dp_B + dtheta x (A - B) = dp_B + r x dtheta;
* wrench (force; moment about the point): W_B = T^T W_A, i.e. F_B = F_A and
  M_B = M_A - r x F_A, because the work W.D of a wrench on a twist does not depend
  on the point both are about (W_B.D_B = W_A.(T D_B) for every D_B);
* stiffness: W_B = T^T K_A T D_B, so K_B = T^T K_A T (a congruence, hence K_B stays
  symmetric and positive definite with K_A); compliance C_B = T^-1 C_A T^-T, with
  T^-1 = [[I, -[r]x], [0, I]] (the transport by -r).

That is the transformation for an unloaded K. A loaded tangent stiffness K_T
(:mod:`..loads.tangent`) moves with one more term, :func:`move_tangent_stiffness`. With K = [[K_tt, K_tr], [K_rt, K_rr]]
about A, the blocks about B are K_tt, K_tr + K_tt [r]x and
K_rr + [r]x^T K_tt [r]x + [r]x^T K_tr + K_rt [r]x.

**Centre of stiffness** (J. Lončarić, "Normal forms of stiffness and compliance
matrices", IEEE Journal of Robotics and Automation 3(6), 1987): the point about
which the coupling block K_tr is symmetric. Moving the point by r adds K_tt [r]x
to K_tr, whose skew part is [(tr(K_tt) I - K_tt) r]x / 2 (K_tt symmetric), so the
centre is, from the point A that K is about,

    r_c = -2 (tr(K_tt) I - K_tt)^-1 k,   k = vee((K_tr - K_tr^T) / 2),

unique when K_tt is positive definite (tr(K_tt) I - K_tt then is). When some point
decouples K (K_tr = 0 there) it is that point. The coupling that remains there is
measured by the **residual coupling** rho = the largest singular value of
K_tt^-1/2 K_tr K_rr^-1/2 at the centre (dimensionless, 0 <= rho < 1 for a positive
definite K): with the translations left free, the stiffness of a rotation drops by
at most the factor 1 - rho^2 (the Schur complement K_rr - K_rt K_tt^-1 K_tr is at
least (1 - rho^2) K_rr), and the same for a translation with the rotations free.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError, SingularConfigurationError
from ..readonly import freeze
from ..spatial import cross, skew
from ..validation import finite_vector
from .assembly import scaled_condition_number
from .results import StiffnessResult

if TYPE_CHECKING:
    from collections.abc import Mapping

Matrix = NDArray[np.float64]
Vector = NDArray[np.float64]

PLATFORM_REFERENCE_POINT = "platform reference point"
"""The label of the point a result is about when none was asked for."""

CENTRE_DEFINITION = "the point about which the coupling block K_tr is symmetric (Loncaric 1987)"
"""What :func:`centre_of_stiffness` finds, in one line (for reports and JSON)."""


def load_stiffness(force: Vector, lever: Vector) -> Matrix:
    """G = [[0, 0], [0, [F]x [r]x]]: how a force F [N] at r = c - P [m] fixed in the platform changes its moment about P."""
    g = np.zeros((6, 6))
    g[3:, 3:] = skew(force) @ skew(lever)
    return g


def twist_transport(offset: ArrayLike) -> Matrix:
    """T = [[I, [r]x], [0, I]] (6 x 6): D_A = T D_B for the twist of a body about A and about B = A + r.

    ``offset`` is r = B - A [m], base-frame axes. Its transpose carries wrenches the
    other way, W_B = T^T W_A, and K_B = T^T K_A T.
    """
    t = np.eye(6)
    t[:3, 3:] = skew(finite_vector(offset, 3, "offset"))
    return t


def move_stiffness(k: ArrayLike, offset: ArrayLike) -> Matrix:
    """K_B = T^T K_A T [N/m, N; N, N m/rad]: the stiffness about B = A + r of a K about A (module docstring).

    Symmetrised against rounding, as the assembled K is.
    """
    t = twist_transport(offset)
    moved = t.T @ np.asarray(k, dtype=np.float64) @ t
    return 0.5 * (moved + moved.T)


def move_tangent_stiffness(k: ArrayLike, offset: ArrayLike, force: ArrayLike) -> Matrix:
    """K_T,Q = T^T K_T,P T - [[0, 0], [0, [F]x [r]x]] [SI]: a loaded tangent stiffness about B = A + r.

    The conservative congruence transformation for a change of reference point.
    ``k`` is K_T about A of a platform in equilibrium under an external load fixed in
    base axes whose force F [N] is applied at A (the legs' forces and any weight at
    points fixed in the platform included, :mod:`..loads.tangent`); the result is K_T about
    B for the same load applied at B (W_B = T^T W_A, the same equilibrium). Why: the
    platform's restoring wrench about B is W_B(x) = T(r(x))^T W_A(x), and r = B - A
    turns with the platform (dr = dtheta x r), so

        dW_B = T^T K_T,A T D_B + d(T^T) W_A,   d(T^T) W_A = (0; -dr x F) = -[F]x [r]x dtheta,

    with F the force part of W_A, the external force at equilibrium. The plain
    congruence T^T K T drops that term: it is right without a load (Chen and Kao 2000,
    "Conservative congruence transformation for joint and Cartesian stiffness matrices
    of robotic hands and fingers", Int. J. Robotics Research 19(9): K_theta =
    J^T K_p J + K_g with K_g = (dJ^T/dtheta) f, for the joint-to-Cartesian map; here
    the map is T, which depends on the platform's orientation). A pure moment (F = 0)
    moves by congruence. The term is -G(F, r) of :func:`load_stiffness`:
    applying F at B instead of A is a load at the lever r fixed in the platform.
    Not symmetrised: K_T is not symmetric under a moment.
    """
    r = finite_vector(offset, 3, "offset")
    t = twist_transport(r)
    return t.T @ np.asarray(k, dtype=np.float64) @ t - load_stiffness(finite_vector(force, 3, "force"), r)


def move_compliance(c: ArrayLike, offset: ArrayLike) -> Matrix:
    """C_B = T^-1 C_A T^-T [m/N, 1/N; 1/N, rad/(N m)], T^-1 the transport by -r."""
    t_inv = twist_transport(-finite_vector(offset, 3, "offset"))
    moved = t_inv @ np.asarray(c, dtype=np.float64) @ t_inv.T
    return 0.5 * (moved + moved.T)


def move_wrench(wrench: ArrayLike, offset: ArrayLike) -> Vector:
    """W_B = T^T W_A = (F; M - r x F) [N, N m]: the same load described about B = A + r."""
    w = finite_vector(wrench, 6, "wrench")
    w[3:] -= cross(finite_vector(offset, 3, "offset"), w[:3])
    return w


def move_twist(twist: ArrayLike, offset: ArrayLike) -> Vector:
    """D_B = T^-1 D_A = (dp + dtheta x r; dtheta) [m, rad]: the same small motion described about B = A + r."""
    d = finite_vector(twist, 6, "twist")
    d[:3] += cross(d[3:], finite_vector(offset, 3, "offset"))
    return d


@dataclass(frozen=True)
class ReferencePoint:
    """The point K, W and D are about, with the platform frame that names it.

    Make one with :meth:`of` (or :meth:`moved`, or ``Configuration.reference``).

    Attributes:
        label: how it was asked for: ``"platform reference point"``, ``"link NAME"``,
            ``"platform-frame point"``, ``"centre of stiffness"``.
        position: the point Q in the base frame [m].
        local: R^T (Q - P), the point in the platform frame [m].
        platform_origin: P, the platform reference point, in the base frame [m].
        platform_rotation: R, the platform frame's axes in the base frame (3 x 3).

    """

    label: str
    position: Vector
    local: Vector
    platform_origin: Vector
    platform_rotation: Matrix

    @classmethod
    def of(
        cls,
        label: str,
        platform_origin: ArrayLike,
        platform_rotation: ArrayLike,
        *,
        local: ArrayLike | None = None,
        position: ArrayLike | None = None,
    ) -> ReferencePoint:
        """The point given by its platform-frame coordinates ``local`` or its base-frame ``position`` [m] (exactly one)."""
        origin = freeze(finite_vector(platform_origin, 3, "platform origin"))
        rotation = freeze(np.array(platform_rotation, dtype=np.float64).reshape(3, 3))
        if local is not None and position is None:
            q = freeze(finite_vector(local, 3, "about (a point of the platform frame [m])"))
            return cls(label, freeze(origin + rotation @ q), q, origin, rotation)
        if position is not None and local is None:
            p = freeze(finite_vector(position, 3, "position"))
            return cls(label, p, freeze(rotation.T @ (p - origin)), origin, rotation)
        raise InvalidInputError("a reference point needs exactly one of local (platform frame) and position (base frame)")

    @property
    def offset(self) -> Vector:
        """The offset r = Q - P [m], base-frame axes: the transport from the platform reference point."""
        return self.position - self.platform_origin

    def moved(self, offset: ArrayLike, label: str) -> ReferencePoint:
        """The point ``offset`` [m] (base-frame axes) away from this one, on the same platform."""
        position = self.position + finite_vector(offset, 3, "offset")
        return ReferencePoint.of(label, self.platform_origin, self.platform_rotation, position=position)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping: label, base-frame and platform-frame coordinates [m]."""
        return {"label": self.label, "base_frame": self.position.tolist(), "platform_frame": self.local.tolist()}


@dataclass(frozen=True)
class StiffnessCentre:
    """The centre of stiffness of a K (see the module docstring).

    Attributes:
        offset: r_c from the point K is about to the centre [m], base-frame axes.
        residual_coupling: rho at the centre (dimensionless, 0 <= rho < 1).
        point: the centre as a :class:`ReferencePoint` when the point K is about is known, else None.

    """

    offset: Vector
    residual_coupling: float
    point: ReferencePoint | None = None

    def as_dict(self) -> Mapping[str, Any]:
        """JSON-ready mapping: the centre (base and platform frame [m] when known), rho and the definition."""
        out: dict[str, Any] = {"offset": self.offset.tolist(), "residual_coupling": self.residual_coupling, "definition": CENTRE_DEFINITION}
        if self.point is not None:
            out["base_frame"] = self.point.position.tolist()
            out["platform_frame"] = self.point.local.tolist()
        return out


def _vee(skew_matrix: Matrix) -> Vector:
    """The vector s of a 3 x 3 skew matrix [s]x."""
    return np.array([skew_matrix[2, 1], skew_matrix[0, 2], skew_matrix[1, 0]])


def _inverse_sqrt(block: Matrix, what: str) -> Matrix:
    """S^-1/2 of a symmetric positive definite 3 x 3 block."""
    eigenvalues, vectors = np.linalg.eigh(0.5 * (block + block.T))
    if not eigenvalues[0] > 0.0:
        raise SingularConfigurationError(f"{what} is not positive definite (smallest eigenvalue {eigenvalues[0]:.3g})")
    return (vectors / np.sqrt(eigenvalues)) @ vectors.T


def residual_coupling(k: ArrayLike) -> float:
    """The coupling rho = sigma_max(K_tt^-1/2 K_tr K_rr^-1/2) of K (dimensionless): 0 when block diagonal, < 1 when positive definite.

    Raises:
        SingularConfigurationError: K_tt or K_rr is not positive definite.

    """
    kk = np.asarray(k, dtype=np.float64)
    scaled = _inverse_sqrt(kk[:3, :3], "K_tt") @ kk[:3, 3:] @ _inverse_sqrt(kk[3:, 3:], "K_rr")
    return float(np.linalg.svd(scaled, compute_uv=False)[0])


def centre_of_stiffness(k: ArrayLike, about: ReferencePoint | None = None) -> StiffnessCentre:
    """The centre of stiffness of K (about a point A): r_c = -2 (tr(K_tt) I - K_tt)^-1 vee(skew(K_tr)) [m].

    Lončarić's definition (module docstring): about A + r_c the coupling block is
    symmetric. ``about`` (the point A, when known) places the centre on the platform.

    Raises:
        SingularConfigurationError: K_tt or K_rr is not positive definite.

    """
    kk = np.asarray(k, dtype=np.float64)
    k_tt, k_tr = kk[:3, :3], kk[:3, 3:]
    _inverse_sqrt(k_tt, "K_tt")  # positive definite, so tr(K_tt) I - K_tt is too
    offset = -2.0 * np.linalg.solve(np.trace(k_tt) * np.eye(3) - k_tt, _vee(0.5 * (k_tr - k_tr.T)))
    rho = residual_coupling(move_stiffness(kk, offset))
    point = None if about is None else about.moved(offset, "centre of stiffness")
    return StiffnessCentre(freeze(offset), rho, point)


def move_result(result: StiffnessResult, about: ReferencePoint, wrench: ArrayLike | None = None) -> StiffnessResult:
    """``result`` (about the platform reference point P) described about the point ``about``, r = Q - P.

    K_Q = T^T K_P T, D_Q = T^-1 D_P, W_Q = T^T W_P (or ``wrench``, the W_Q the caller
    gave, which the analysis turned into W_P); the condition number is that of K_Q.
    The limbs' forces and energies, the strain energy and the VWI are those of the
    same physical load, so they are kept: W_Q.D_Q = W_P.D_P.
    """
    r = about.offset
    w = move_wrench(result.wrench, r) if wrench is None else finite_vector(wrench, 6, "wrench")
    k = move_stiffness(result.stiffness_matrix, r)
    return StiffnessResult.of(
        stiffness_matrix=freeze(k),
        wrench=freeze(w),
        deflection=freeze(move_twist(result.deflection, r)),
        limb_sets=result.limb_sets,
        strain_energy_total=result.strain_energy_total,
        vwi=result.vwi,
        condition_number=scaled_condition_number(k, result.characteristic_length),
        characteristic_length=result.characteristic_length,
        about=about,
    )
