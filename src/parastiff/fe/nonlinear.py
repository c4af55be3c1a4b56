"""The FE cross-check of the loaded, nonlinear response: corotational legs under load-controlled steps.

An OpenSees model independent of the analytic one: the commanded configuration's
joint centres only. Each leg is a ``corotTruss`` from its base joint A_i (fixed) to
its platform joint B_i, unstressed at the commanded pose, of axial stiffness
1 / C_i (the leg's axial compliance at the commanded length: area L0 / C_i with
E = 1). The platform is a star of ``elasticBeamColumn`` elements with the
``Corotational`` transformation from the reference point P to every B_i, each
:data:`PLATFORM_STIFFNESS_RATIO` times stiffer than the stiffest leg (a
``rigidLink`` is a linear constraint and stretches under rotation). The wrench W
is a nodal load at P (fixed in global axes), applied in load-controlled Newton
steps. OpenSees's rotation at P is the sum of its increments, not the rotation
itself, so the platform's rotation is read from its arms' end points (Kabsch's fit).

Tolerance: the platform's own compliance is 1 / ratio of the legs' (1e-7 relative
with the default ratio) and Newton stops at 1e-13 m: the deflections agree to a
few 1e-7 relative; the FE's tangent by central differences (steps 1 % of |W|,
truncation ~1e-9 measured on the analytic side) to about 1e-6 (tests).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import FEAnalysisError
from ..spatial import matrix_to_rotation_vector, rotation_vector_to_matrix
from .engine import opensees
from .geometry import perpendicular

if TYPE_CHECKING:
    from ..loads.equilibrium import Legs

Vector = NDArray[np.float64]
Matrix = NDArray[np.float64]

PLATFORM_STIFFNESS_RATIO = 1e7
"""Axial and bending stiffness of the platform's beams over the stiffest leg's axial stiffness."""

COINCIDENT = 1e-9
"""A platform joint closer than this to P [m] is P's own node."""

CONVERGENCE = 1e-13
"""Newton's displacement-increment test [m, rad]."""


@dataclass(frozen=True)
class NonlinearFE:
    """The FE load path: the displacement of P (translations [m]; summed rotations [rad]) after each step."""

    scales: Vector
    displacements: Matrix


def corotational_path(legs: Legs, rotation: Matrix, position: Vector, wrench: Vector, steps: int = 10) -> NonlinearFE:
    """Load the FE model with ``wrench`` in ``steps`` equal increments and record P's displacement after each.

    Raises:
        FEAnalysisError: a load step does not converge.

    """
    ops = opensees()
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    tips = legs.platform_points(rotation, position)
    leg_stiffness = 1.0 / legs.compliances
    ops.node(1, *position.tolist())
    ops.uniaxialMaterial("Elastic", 1, 1.0)
    stiff = PLATFORM_STIFFNESS_RATIO * float(leg_stiffness.max())
    tip_nodes: list[int] = []
    for i, (a, b) in enumerate(zip(legs.base_points, tips, strict=True)):
        base_node = 100 + i
        ops.node(base_node, *a.tolist())
        ops.fix(base_node, 1, 1, 1, 1, 1, 1)
        arm = b - position
        length = float(np.linalg.norm(arm))
        tip_node = 1 if length < COINCIDENT else 200 + i  # a joint at P (the spherical model's US limbs) is P's node
        if tip_node != 1:
            ops.node(tip_node, *b.tolist())
        tip_nodes.append(tip_node)
        ops.element("corotTruss", 1000 + i, base_node, tip_node, float(legs.rest_lengths[i] * leg_stiffness[i]), 1)
        if tip_node == 1:
            continue
        vecxz = perpendicular(arm / length)
        ops.geomTransf("Corotational", 1 + i, *vecxz.tolist())
        # A stiff beam: EA = ratio * k_max * L, EI and GJ so that its bending is as stiff.
        ea = stiff * length
        ei = stiff * length**3
        ops.element("elasticBeamColumn", 2000 + i, 1, tip_node, ea, 1.0, 1.0, ei, ei, ei, 1 + i)
    ops.timeSeries("Linear", 1)
    ops.pattern("Plain", 1, 1)
    ops.load(1, *np.asarray(wrench, dtype=np.float64).tolist())
    ops.system("FullGeneral")
    ops.numberer("Plain")
    ops.constraints("Plain")
    ops.test("NormDispIncr", CONVERGENCE, 50, 0)
    ops.algorithm("Newton")
    ops.integrator("LoadControl", 1.0 / steps)
    ops.analysis("Static")
    displacements = np.zeros((steps + 1, 6))
    for step in range(1, steps + 1):
        if ops.analyze(1) != 0:
            ops.wipe()
            raise FEAnalysisError(f"the nonlinear FE model did not converge at load step {step} of {steps}")
        displacements[step] = _platform_displacement(ops, tips, position, tip_nodes)
    ops.wipe()
    return NonlinearFE(np.linspace(0.0, 1.0, steps + 1), displacements)


def _platform_displacement(ops: object, tips: Matrix, position: Vector, tip_nodes: list[int]) -> Vector:
    """(dp; theta) of the platform: P's translation and the rotation that best carries the star's arms (Kabsch).

    OpenSees's nodal rotation is a sum of increments; the arms' end points give the
    rotation itself, to the platform's own deformation (1 / ratio).
    """
    dp = np.array(ops.nodeDisp(1)[:3])  # type: ignore[attr-defined]
    before, after = [], []
    for node, b in zip(tip_nodes, tips, strict=True):
        if node == 1:
            continue
        before.append(b - position)
        after.append(b + np.array(ops.nodeDisp(node)[:3]) - position - dp)  # type: ignore[attr-defined]
    u, _, vt = np.linalg.svd(np.array(after).T @ np.array(before))
    fix = np.diag([1.0, 1.0, float(np.sign(np.linalg.det(u @ vt)))])
    rotation = u @ fix @ vt
    return np.concatenate([dp, matrix_to_rotation_vector(rotation)])


@dataclass(frozen=True)
class NonlinearComparison:
    """The FE load path against the exact equilibrium, and the FE's tangent stiffness against K_T.

    Attributes:
        model: the mechanism's name.
        wrench: the full load W (F [N]; M [N m]).
        scales: load factors of the steps.
        exact, fe: P's displacement after each step (steps x 6) [m, rad].
        path_error: per step, |fe - exact| / |exact| (rotations times the characteristic length).
        tangent_error: |C_fe K_T - I|_max with C_fe from central differences of the FE at W
            (steps of :data:`TANGENT_STEP` of |W|).

    """

    model: str
    wrench: Vector
    scales: Vector
    exact: Matrix
    fe: Matrix
    path_error: Vector
    tangent_error: float

    @property
    def max_error(self) -> float:
        """The largest of the path errors and the tangent error."""
        return float(max(self.path_error.max(initial=0.0), self.tangent_error))

    def as_dict(self) -> dict[str, object]:
        """JSON-ready mapping (SI; errors as fractions)."""
        return {
            "model": self.model,
            "wrench": self.wrench.tolist(),
            "scales": self.scales.tolist(),
            "exact_deflection": self.exact.tolist(),
            "fe_deflection": self.fe.tolist(),
            "path_error": self.path_error.tolist(),
            "tangent_error": self.tangent_error,
            "max_error": self.max_error,
        }


TANGENT_STEP = 1e-2
"""Central-difference step of the FE tangent, as a fraction of |W| (moments per metre of the legs' size)."""


def compare_nonlinear(cfg: object, wrench: Vector, steps: int = 10) -> NonlinearComparison:
    """Run the corotational FE model along W and at W +- h e_j; compare with the exact equilibrium and K_T.

    Raises:
        FEAnalysisError: an FE step does not converge.
        InvalidInputError: a limb is not a two-force leg, or the wrench is zero.

    """
    from ..errors import InvalidInputError
    from ..loads.equilibrium import solve_equilibrium
    from ..loads.pose import two_force_legs

    w = np.asarray(wrench, dtype=np.float64)
    if not np.abs(w).max() > 0.0:
        raise InvalidInputError("the nonlinear check needs a non-zero --wrench")
    mech = cfg.mechanism  # type: ignore[attr-defined]
    legs = two_force_legs(cfg, analysis="the FE nonlinear check")  # type: ignore[arg-type]
    rotation, position = cfg.pose.rotation, np.array(cfg.reference_point)  # type: ignore[attr-defined]
    path = corotational_path(legs, rotation, position, w, steps)
    scale = np.concatenate([np.ones(3), np.full(3, mech.characteristic_length)])
    exact = np.zeros_like(path.displacements)
    final = None
    for i, factor in enumerate(path.scales[1:], start=1):
        final = solve_equilibrium(
            legs, rotation, position, factor * w, name=mech.name, start=None if final is None else (final.rotation, final.position)
        )
        exact[i] = final.displacement
    errors = np.array(
        [np.linalg.norm((f - e) * scale) / np.linalg.norm(e * scale) for f, e in zip(path.displacements[1:], exact[1:], strict=True)]
    )
    assert final is not None
    size = float(np.linalg.norm(w[:3])) + float(np.linalg.norm(w[3:])) / mech.characteristic_length
    compliance = np.zeros((6, 6))
    for j in range(6):
        h = TANGENT_STEP * size * (1.0 if j < 3 else mech.characteristic_length)
        dw = np.zeros(6)
        dw[j] = h
        plus = corotational_path(legs, rotation, position, w + dw, steps).displacements[-1]
        minus = corotational_path(legs, rotation, position, w - dw, steps).displacements[-1]
        # The twist between the two states (R+ = exp([dtheta]x) R-), as K_T's rotations are; not theta+ - theta-.
        turn = matrix_to_rotation_vector(rotation_vector_to_matrix(plus[3:]) @ rotation_vector_to_matrix(minus[3:]).T)
        compliance[:, j] = np.concatenate([plus[:3] - minus[:3], turn]) / (2.0 * h)
    tangent_error = float(np.abs(compliance @ final.tangent_stiffness - np.eye(6)).max())
    return NonlinearComparison(mech.name, w, path.scales, exact, path.displacements, errors, tangent_error)
