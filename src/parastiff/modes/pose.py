"""Natural frequencies and mode shapes of a configuration: M_x from Pinocchio, K from the stiffness layer.

K phi = omega^2 M_x phi (:mod:`parastiff.modes.modal`) with M_x the platform's
mass matrix on its legs (:mod:`.mass_matrix`) and K the paper's stiffness about the
platform reference point; under gravity (a static preload) K is the symmetric part
of the tangent stiffness K_T at the loaded equilibrium (:mod:`..loads.pose`): the modes
are small oscillations about that equilibrium, and K_T's skew part (the moment of a
load fixed in direction) does no work on a closed cycle of the conservative part
and is left out. A payload always adds its mass; it weighs (changes K_T) only with gravity.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import renamed_names
from .mass_matrix import MassMatrix, mass_matrix
from .modal import ModalResult, modal_result

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..payload import Payload


@dataclass(frozen=True, repr=False)
class ModesResult:
    """The modes of one configuration and the matrices they come from.

    Attributes:
        modal: frequencies, shapes, effective masses, leg energy shares.
        mass: M_x and what each body's mass moves with.
        loaded: whether K is the symmetric part of the loaded K_T (gravity given).

    """

    modal: ModalResult
    mass: MassMatrix
    loaded: bool

    @property
    def frequencies(self) -> Any:
        """f_r [Hz], ascending."""
        return self.modal.frequencies

    def __repr__(self) -> str:
        """One line: the first and last frequency."""
        from ..display.tables import short_repr

        f = np.asarray(self.frequencies)
        return short_repr("ModesResult", f1=float(f[0]), f6=float(f[-1]), loaded=str(self.loaded))

    def _repr_html_(self) -> str:
        """Every mode's frequency, dominant motion and effective masses, as HTML tables."""
        from ..display.tables import block, table

        modal = self.modal
        masses = np.asarray(modal.effective_masses)
        rows = [[r + 1, f, *masses[r]] for r, f in enumerate(np.asarray(modal.frequencies))]
        headers = ["mode", "f [Hz]", "x [kg]", "y [kg]", "z [kg]", "θx [kg m²]", "θy [kg m²]", "θz [kg m²]"]
        stiffness = "symmetric part of the loaded K_T" if self.loaded else "K (unloaded)"
        return block(
            "ModesResult",
            table(headers, rows, f"natural frequencies and effective masses ({stiffness})"),
            table(
                ["", "value"],
                [["platform mass [kg]", self.mass.platform_mass], ["idle freedoms condensed", self.mass.idle_freedoms]],
                "mass",
            ),
        )

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (SI)."""
        out = self.modal.as_dict()
        out["stiffness"] = "symmetric part of the loaded tangent stiffness K_T" if self.loaded else "K (unloaded)"
        out["platform_mass"] = self.mass.platform_mass
        out["idle_freedoms_condensed"] = self.mass.idle_freedoms
        out["limb_masses"] = [
            {"name": m.name, "turning_with_leg": m.turning, "sliding_with_platform_joint": m.sliding, "virtual_stretch": m.virtual_stretch}
            for m in self.mass.limbs
        ]
        return out


def configuration_modes(
    cfg: Configuration, payload: Payload | None = None, gravity: ArrayLike | bool | None = None, leg_inertia: bool = True
) -> ModesResult:
    """The six undamped modes at ``cfg`` with ``payload`` (mass) and, when given, ``gravity`` (preload) [m/s^2].

    ``leg_inertia=False``: the legs massless (the platform and payload alone carry mass).

    Raises:
        SingularConfigurationError: K singular, or M_x not positive definite (the links named).
        EquilibriumError: no loaded equilibrium under gravity.

    """
    mech = cfg.mechanism
    mass = mass_matrix(cfg, payload, leg_inertia)
    loaded = gravity is not None and gravity is not False
    if loaded:
        k = cfg.analyze_loaded(np.zeros(6), gravity=gravity, payload=payload).tangent_stiffness_symmetric
    else:
        k = cfg.stiffness_matrix
    wrenches: list[Any] = [None] * len(mech.limbs)
    compliances: list[Any] = [None] * len(mech.limbs)
    for limb_set in cfg.limb_sets:
        for g, i in enumerate(limb_set.indices):
            wrenches[i] = limb_set.wrench_systems[g]
            compliances[i] = limb_set.compliances[g]
    modal = modal_result(np.asarray(k), np.asarray(mass.matrix), wrenches, compliances, mech.limb_names, mech.characteristic_length)
    return ModesResult(modal, mass, loaded)


if not TYPE_CHECKING:  # the old names, for one release
    __getattr__ = renamed_names(__name__, {"Modes": "ModesResult"}, globals())
