"""The FE modal check: the platform on its legs as an OpenSees model, ``eigen -fullGenLapack``.

An OpenSees model built from the configuration's joint centres, leg stiffnesses and
rigid bodies (:func:`parastiff.modes.body_inertia.configuration_bodies`), not
from M_x. OpenSees's ``mass`` is diagonal in global axes, so a rigid body of mass m
and inertia I_c (principal moments I_1..I_3 along e_1..e_3) is carried by m/2 at a
centre-of-mass node and, at +/- d e_j, point masses mu_j with
2 mu_j d^2 (I - e_j e_j^T) summing to I_c: mu_j = (I_k + I_l - I_j) / (4 d^2) and
d^2 = (I_1 + I_2 + I_3) / m so that they sum to m/2 (mu_j >= 0 by the triangle
inequality); every node of a body hangs from its master node by ``rigidLink beam``.
The default eigen solver fails for six modes on six mass DOFs; ``-fullGenLapack``
(LAPACK's dense generalized solver) does not.

- Massless legs: ``Truss`` legs (E A = k_i L_i, k_i the leg's axial stiffness) from
  fixed base nodes to the platform's joint nodes. The model is the analytic one
  (K = sum k_i $_i $_i^T, the platform's rigid-body mass): agreement to rounding.
- With leg masses: each leg is its two rigid bodies, as in the analytic model: the
  turning body hangs from a master node at A (translations fixed; a U joint's
  rotation about u1 x u2 held by a ``zeroLength`` spring), the sliding body from a
  master node at B; a ``zeroLength`` element along the leg at its middle joins
  them: k_i axially, :data:`PENALTY` times stiffer across and in rotation (the
  prismatic joint); another joins the sliding body to the platform at B in
  translation only (the S joint). A constant-length leg is one turning body whose
  stretch element sits at B (the virtual stretch). The penalty springs in series
  with the legs lower the six platform frequencies by about k_i / (2 k_penalty)
  relative (:data:`PENALTY`); an SPS leg's free spin is a mode of zero frequency (one
  per leg with an S base joint, the lowest ones, dropped), and the penalty modes lie
  about sqrt(PENALTY) = 1e3 times above the platform's.

The FE legs here are rigid bodies in bending: a continuous leg's own bending modes
(pinned-pinned, f_n = n^2 pi / (2 L^2) sqrt(E I / (rho A))) are left out, see
docs/modes.md for where they lie against the platform modes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..errors import FEAnalysisError
from ..loads.pose import two_force_legs
from ..model.native_output import captured_native_output
from ..modes.body_inertia import RigidBody, configuration_bodies
from .engine import opensees
from .geometry import perpendicular

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..payload import Payload

Vector = NDArray[np.float64]

PENALTY = 1e6
"""Stiffness of the joints' penalty springs over the stiffest leg's (rotations: times L^2).

The platform frequencies come out lower by about k_i / (2 k_penalty) = 5e-7 relative
(measured: 4.7e-6 at 1e5, 4.9e-7 at 1e6); above 1e7 the dense solver's rounding
(~1e-16 times the penalty modes' omega^2) takes over (1e-7 to 1e-5 measured at 1e8, 1e9).
"""


@dataclass(frozen=True)
class FEModes:
    """The FE model's frequencies [Hz]: the six platform modes, all it computed, and how many idle spins were dropped.

    ``shapes``: with massless legs and when asked, OpenSees's eigenvectors at the platform's
    master node (6 x 6, column r the r-th mode: x, y, z [m], rx, ry, rz [rad] about P, as
    OpenSees scales them), else None.
    """

    frequencies: Vector
    all_frequencies: Vector
    idle_modes: int
    shapes: NDArray[np.float64] | None = None


class _Builder:
    """Node and element tags handed out in order."""

    def __init__(self, ops: Any) -> None:
        self.ops = ops
        self.node_tag = 0
        self.element_tag = 0
        self.material_tag = 0
        self.constrained = 0  # DOFs of slave nodes and fixed DOFs: not in the eigenproblem

    def tie(self, master: int, slave: int) -> None:
        """``slave`` moves rigidly with ``master`` (rigidLink beam)."""
        self.ops.rigidLink("beam", master, slave)
        self.constrained += 6

    def fix(self, node: int, *flags: int) -> None:
        """Fix the DOFs flagged 1."""
        self.ops.fix(node, *flags)
        self.constrained += sum(flags)

    @property
    def free_dofs(self) -> int:
        """DOFs left to the eigenproblem."""
        return 6 * self.node_tag - self.constrained

    def node(self, point: Vector) -> int:
        self.node_tag += 1
        self.ops.node(self.node_tag, *np.asarray(point, dtype=float).tolist())
        return self.node_tag

    def element(self, *args: Any) -> None:
        self.element_tag += 1
        self.ops.element(args[0], self.element_tag, *args[1:])

    def material(self, stiffness: float) -> int:
        self.material_tag += 1
        self.ops.uniaxialMaterial("Elastic", self.material_tag, float(stiffness))
        return self.material_tag

    def body(self, master: int, body: RigidBody) -> None:
        """The rigid body's masses on nodes tied to ``master``."""
        if body.mass <= 0.0:
            return
        moments, axes = np.linalg.eigh(0.5 * (body.inertia + body.inertia.T))
        moments = np.maximum(moments, 0.0)
        centre = self.node(body.centre)
        self.tie(master, centre)
        total = float(moments.sum())
        if total <= 0.0:
            self.ops.mass(centre, body.mass, body.mass, body.mass, 0.0, 0.0, 0.0)
            return
        half = 0.5 * body.mass
        self.ops.mass(centre, half, half, half, 0.0, 0.0, 0.0)
        d = np.sqrt(total / body.mass)
        for j in range(3):
            mu = (total - 2.0 * moments[j]) / (4.0 * d * d)
            for sign in (1.0, -1.0):
                point = self.node(body.centre + sign * d * axes[:, j])
                self.tie(master, point)
                self.ops.mass(point, mu, mu, mu, 0.0, 0.0, 0.0)

    def spring(self, a: int, b: int, axis: Vector, axial: float, across: float, rotation: float | None) -> None:
        """A zeroLength element from node a to b: ``axial`` along ``axis``, ``across`` it, ``rotation`` in all three (None: free)."""
        other = perpendicular(axis)
        mats = [self.material(axial), self.material(across), self.material(across)]
        dirs = [1, 2, 3]
        if rotation is not None:
            mats += [self.material(rotation)] * 3
            dirs += [4, 5, 6]
        self.element("zeroLength", a, b, "-mat", *mats, "-dir", *dirs, "-orient", *axis.tolist(), *other.tolist())


def fe_modes(cfg: Configuration, payload: Payload | None = None, leg_masses: bool = True, shapes: bool = False) -> FEModes:
    """The FE model's six platform frequencies [Hz] at ``cfg`` (see the module docstring); ``shapes`` with massless legs: the eigenvectors too.

    Raises:
        FEAnalysisError: the eigen solve fails or gives fewer than six platform modes.

    """
    ops = opensees()
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    b = _Builder(ops)
    legs = two_force_legs(cfg, analysis="the FE modal check")
    tips = np.array([lk.platform_point for lk in cfg.limbs])
    platform_body, limb_bodies = configuration_bodies(cfg, payload)
    stiffness = 1.0 / np.asarray(legs.compliances)
    scale = float(stiffness.max())
    length = cfg.mechanism.characteristic_length
    master = b.node(cfg.reference_point)
    b.body(master, platform_body)
    for i, (base, tip) in enumerate(zip(legs.base_points, tips, strict=True)):
        leg = tip - base
        axis = leg / np.linalg.norm(leg)
        joint = b.node(tip)
        b.tie(master, joint)
        ground = b.node(base)
        b.fix(ground, 1, 1, 1, 1, 1, 1)
        if not leg_masses:
            b.element("Truss", ground, joint, 1.0, b.material(stiffness[i] * float(np.linalg.norm(leg))))
            continue
        bodies = limb_bodies[i]
        pivot = b.node(base)
        b.fix(pivot, 1, 1, 1, 0, 0, 0)
        b.body(pivot, bodies.turning)
        if bodies.locked_spin is not None:  # the U joint holds the turn about u1 x u2
            b.element("zeroLength", ground, pivot, "-mat", b.material(PENALTY * scale * length**2), "-dir", 4,
                      "-orient", *bodies.locked_spin.tolist(), *perpendicular(bodies.locked_spin).tolist())  # fmt: skip
        penalty_rotation = PENALTY * scale * length**2
        if cfg.mechanism.limbs[i].actuated:
            slider = b.node(tip)
            b.body(slider, bodies.sliding)
            middle = 0.5 * (base + tip)
            lower, upper = b.node(middle), b.node(middle)
            b.tie(pivot, lower)
            b.tie(slider, upper)
            b.spring(lower, upper, axis, stiffness[i], PENALTY * scale, penalty_rotation)
            b.spring(slider, joint, axis, PENALTY * scale, PENALTY * scale, None)
        else:
            end = b.node(tip)
            b.tie(pivot, end)
            b.spring(end, joint, axis, stiffness[i], PENALTY * scale, None)
    ops.constraints("Transformation")
    ops.numberer("Plain")
    ops.system("FullGeneral")
    count = b.free_dofs
    try:
        with captured_native_output():  # the dense solver reports every infinite eigenvalue (massless DOFs) on stderr
            values = np.array(ops.eigen("-fullGenLapack", count), dtype=np.float64)
        vectors = (
            np.array([ops.nodeEigenvector(master, r + 1) for r in range(6)], dtype=np.float64).T if shapes and not leg_masses else None
        )
    except Exception as exc:  # OpenSees raises plain RuntimeErrors
        ops.wipe()
        raise FEAnalysisError(f"the FE modal analysis failed: {exc}") from exc
    ops.wipe()
    omega = np.sqrt(np.abs(values)) * np.sign(values)
    frequencies = omega / (2.0 * np.pi)
    finite = frequencies[np.isfinite(frequencies) & (frequencies < 1e100)]  # massless DOFs: infinite eigenvalues
    # An S base joint leaves the leg's spin free in the FE model: no stiffness, the lowest modes.
    idle = sum(1 for limb in cfg.mechanism.limbs if limb.groups[0].kind == "S") if leg_masses else 0
    ordered = np.sort(finite)
    if ordered.size < idle + 6:
        raise FEAnalysisError(f"the FE modal analysis gave {ordered.size} frequencies, fewer than {idle} spins and six platform modes")
    if vectors is not None:  # massless legs: six DOFs, six modes in OpenSees's (ascending) order
        return FEModes(frequencies[:6], ordered, 0, vectors)
    return FEModes(ordered[idle : idle + 6], ordered, idle)


@dataclass(frozen=True)
class ModalComparison:
    """The analytic frequencies against the FE model's, with massless legs and with the legs' inertia [Hz].

    Attributes:
        massless_analytic, massless_fe: the platform (and payload) on massless legs.
        analytic, fe: with every leg link's inertia.
        idle_modes: the FE model's free spins dropped (SPS legs).
        leg_bending: each leg's first bending frequency as a uniform pinned-pinned rod of its
            section and mass per length [Hz] (NaN without a rod section): the legs' own
            modes, which the rigid-leg models leave out.

    """

    massless_analytic: Vector
    massless_fe: Vector
    analytic: Vector
    fe: Vector
    idle_modes: int
    leg_bending: Vector

    @property
    def massless_error(self) -> float:
        """Max |f_FE / f - 1| with massless legs."""
        return float(np.abs(self.massless_fe / self.massless_analytic - 1.0).max())

    @property
    def error(self) -> float:
        """Max |f_FE / f - 1| with the legs' inertia."""
        return float(np.abs(self.fe / self.analytic - 1.0).max())

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (Hz, errors as fractions)."""
        return {
            "massless_legs": {
                "analytic": self.massless_analytic.tolist(),
                "fe": self.massless_fe.tolist(),
                "max_relative_error": self.massless_error,
            },
            "with_leg_inertia": {"analytic": self.analytic.tolist(), "fe": self.fe.tolist(), "max_relative_error": self.error},
            "fe_idle_spins_dropped": self.idle_modes,
            "leg_first_bending": [None if not np.isfinite(f) else float(f) for f in self.leg_bending],
            "penalty_ratio": PENALTY,
        }


def leg_bending_frequencies(cfg: Configuration) -> Vector:
    """Each leg's first bending frequency f_1 = pi / (2 L^2) sqrt(E I / mu) [Hz], NaN without a single rod section.

    A pinned-pinned uniform rod of the leg's section (I = A^2 / (4 pi) for a solid one) and
    its mass per length mu = (leg mass) / L.
    """
    _, bodies = configuration_bodies(cfg)
    out = np.full(len(cfg.mechanism.limbs), np.nan)
    for i, (limb, kin) in enumerate(zip(cfg.mechanism.limbs, cfg.limbs, strict=True)):
        rod = limb.rod
        mass = bodies[i].turning.mass + bodies[i].sliding.mass
        if rod is None or mass <= 0.0:
            continue
        length = kin.length
        second_moment = rod.second_moment if rod.second_moment is not None else rod.area**2 / (4.0 * np.pi)
        out[i] = np.pi / (2.0 * length**2) * np.sqrt(rod.young * second_moment / (mass / length))
    return out


def compare_modes(cfg: Configuration, payload: Payload | None = None) -> ModalComparison:
    """Analytic against FE frequencies at ``cfg``, legs massless and with their inertia."""
    with_legs = fe_modes(cfg, payload, leg_masses=True)
    return ModalComparison(
        massless_analytic=np.asarray(cfg.modes(payload=payload, leg_inertia=False).frequencies),
        massless_fe=fe_modes(cfg, payload, leg_masses=False).frequencies,
        analytic=np.asarray(cfg.modes(payload=payload).frequencies),
        fe=with_legs.frequencies,
        idle_modes=with_legs.idle_modes,
        leg_bending=leg_bending_frequencies(cfg),
    )
