"""Run the FE model of a configuration under a wrench and read back deflection and limb forces."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import FEAnalysisError, InvalidInputError, warn_renamed
from ..readonly import read_only
from ..validation import finite_vector
from .builder import DomainBuilder
from .engine import opensees
from .general_legs import STIFFNESS_FACTORS, build_general_leg, extrapolate
from .geometry import FEGeometry
from .limbs import build_limb, limb_axial_force
from .options import FEOptions
from .platform import build_platform

if TYPE_CHECKING:
    from ..kinematics import Configuration

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class FEResult:
    """The FE model's response to one wrench (SI).

    Attributes:
        deflection: (dp [m]; dtheta [rad]) of the reference node, base-frame axes.
        limb_names: limb names in the mechanism's order.
        forces: axial force of each rod [N], tension positive (``limb_forces``: its old name, one release).
        options: the model that produced it.
        nodes, elements: size of the FE model.

    """

    deflection: Vector
    limb_names: tuple[str, ...]
    forces: Vector
    options: FEOptions
    nodes: int
    elements: int

    @property
    def limb_forces(self) -> Vector:
        """Deprecated name of :attr:`forces` (one release)."""
        warn_renamed("FEResult.limb_forces", "forces")
        return self.forces

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (SI)."""
        return {
            "deflection": self.deflection.tolist(),
            "limb_forces": dict(zip(self.limb_names, self.forces.tolist(), strict=True)),
            "model": self.options.describe(),
            "nodes": self.nodes,
            "elements": self.elements,
        }


def solve_geometry(geometry: FEGeometry, wrench: ArrayLike, options: FEOptions | None = None) -> FEResult:
    """Build the FE model of ``geometry``, apply ``wrench`` = (F [N]; M [N m]) at P, solve a linear static step.

    With offset Cardans or cranks the model is solved three times, their links ever stiffer,
    and the results taken to rigid links (:mod:`.general_legs`). The OpenSees domain is
    wiped before the model is built and after it is read.

    Raises:
        OptionalDependencyError: when OpenSeesPy is not usable.
        FEAnalysisError: when OpenSees reports a failed analysis.
        InvalidInputError: joint springs asked for with general legs.

    """
    options = options or FEOptions()
    w = finite_vector(wrench, 6, "wrench")
    if not geometry.has_general_legs:
        deflection, forces, nodes, elements = _solve_once(geometry, w, options, None)
    else:
        if options.joint_stiffness is not None:
            raise InvalidInputError("joint springs of the FE options apply to legs whose joint axes meet, not to offset Cardans or cranks")
        runs = [_solve_once(geometry, w, options, factor) for factor in STIFFNESS_FACTORS]
        deflection, forces = extrapolate([r[0] for r in runs]), extrapolate([r[1] for r in runs])
        nodes, elements = runs[0][2], runs[0][3]
    return FEResult(
        deflection=read_only(deflection),
        limb_names=tuple(limb.name for limb in geometry.limbs),
        forces=read_only(forces),
        options=options,
        nodes=nodes,
        elements=elements,
    )


def _solve_once(geometry: FEGeometry, w: Vector, options: FEOptions, factor: float | None) -> tuple[Vector, Vector, int, int]:
    """(deflection, forces, nodes, elements) of one linear static solve; general legs' links ``factor`` times stiff."""
    ops = opensees()
    builder = DomainBuilder(ops)
    try:
        reference = builder.node(geometry.reference_point)
        attach = build_platform(builder, geometry, options.platform, reference)
        elements = [
            build_limb(builder, limb, node, options) if limb.chain is None else build_general_leg(builder, limb, node, float(factor or 0.0))
            for limb, node in zip(geometry.limbs, attach, strict=True)
        ]
        ops.timeSeries("Constant", 1)
        ops.pattern("Plain", 1, 1)
        ops.load(reference, *(float(v) for v in w))
        ops.constraints("Transformation")
        ops.numberer("RCM")
        ops.system("UmfPack")
        ops.algorithm("Linear")
        ops.integrator("LoadControl", 1.0)
        ops.analysis("Static")
        status = ops.analyze(1)
        if status != 0:
            raise FEAnalysisError(f"OpenSees analysis failed (status {status}) for the FE model ({options.describe()})")
        deflection = np.array(ops.nodeDisp(reference), dtype=float)
        forces = np.array([limb_axial_force(builder, e) for e in elements])
        if not (np.all(np.isfinite(deflection)) and np.all(np.isfinite(forces))):
            raise FEAnalysisError(f"OpenSees returned non-finite results for the FE model ({options.describe()}): the model is singular")
        return deflection, forces, builder.node_count, builder.element_count
    finally:
        ops.wipe()


def solve(cfg: Configuration, wrench: ArrayLike, options: FEOptions | None = None) -> FEResult:
    """FE deflection and limb forces of a configuration under ``wrench`` = (F [N]; M [N m]) at its reference point."""
    return solve_geometry(FEGeometry.from_configuration(cfg), wrench, options)
