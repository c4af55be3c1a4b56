"""Result records of a stiffness analysis: read-only arrays, SI units."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..errors import UnknownNameError, warn_renamed
from ..readonly import freeze
from .legs import LegModel, component_kind

TIED_SHARE = 1e-9
"""Relative difference of two strain energies below which :meth:`StiffnessResult.weakest_links` counts them as tied."""

if TYPE_CHECKING:
    from .reference_point import ReferencePoint, StiffnessCentre

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class EnergyShare:
    """One component's part of the strain energy stored under the analysed wrench (the weak link).

    Attributes:
        limb: the limb's name.
        component: the component's name in its leg ("" for a limb without leg data).
        kind: "segment", "spring", "joint" (or "limb" for a limb without leg data).
        energy: U_k = f^2 c_k / 2 [J], f the leg's axial force and c_k the component's
            axial compliance at the leg's length (Castigliano: the compliances of
            components in series add, so do their energies).
        share: U_k / U, U = W^T D / 2 the total strain energy (NaN when U = 0).

    """

    limb: str
    component: str
    kind: str
    energy: float
    share: float

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (SI)."""
        return {"limb": self.limb, "component": self.component, "kind": self.kind, "energy": self.energy, "share": self.share}


@dataclass(frozen=True)
class LimbResult:
    """One limb under the analysed wrench.

    Attributes:
        name: limb name from the model.
        type: limb type inferred from its joints (US, UPS, SS, SPS, or a general leg's, e.g. 2R-P-S).
        length: distance A->B [m].
        force: axial force in the rod [N], tension positive (a general leg: its slide's force; a
            crank-driven one: its rod's).
        wrench_magnitudes: f_i, the magnitudes of the limb's unit screws (eq. 13) [N].
        strain_energy: U_i = f_i^T C_i f_i / 2 [J] (eq. 2).
        base_point: A, the base joint centre in the base frame [m].
        platform_point: B, the platform joint centre in the base frame [m].
        compliance: C_i [m/N for a line wrench] (eq. 5).
        actuated: whether the limb has an actuated (prismatic) joint.

    """

    name: str
    type: str
    length: float
    force: float
    wrench_magnitudes: Vector
    strain_energy: float
    base_point: Vector
    platform_point: Vector
    compliance: NDArray[np.float64]
    actuated: bool

    @property
    def deformation(self) -> Vector:
        """delta_i = C_i f_i, the rod's deformation along its screws (eq. 4) [m for a line wrench]."""
        return self.compliance @ self.wrench_magnitudes

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (SI)."""
        return {
            "name": self.name,
            "type": self.type,
            "length": self.length,
            "force": self.force,
            "strain_energy": self.strain_energy,
            "base_point": self.base_point.tolist(),
            "platform_point": self.platform_point.tolist(),
            "actuated": self.actuated,
        }


@dataclass(frozen=True)
class LimbSetResult:
    """The response of one stack of g limbs (a :class:`~parastiff.stiffness.LimbSet`), arrays over the stack (SI).

    Attributes:
        indices: positions of the limbs in the mechanism's limb order.
        names, types, actuated: as in :class:`LimbResult`.
        lengths: |A_i B_i| (g) [m].
        forces: axial forces (g) [N], tension positive.
        wrench_magnitudes: f_i (g x n) [N] (eq. 13).
        strain_energies: U_i (g) [J] (eq. 2).
        strain_energy_total: their sum [J].
        base_points, platform_points: A_i and B_i (g x 3) [m].
        compliances: C_i (g x n x n) (eq. 5).
        legs: the limbs' components in series (for the energy breakdown), or None.
        component_compliances: every component's share of C_i for legs with several
            screws (g x k x n x n), or None.

    """

    indices: tuple[int, ...]
    names: tuple[str, ...]
    types: tuple[str, ...]
    actuated: tuple[bool, ...]
    lengths: Vector
    forces: Vector
    wrench_magnitudes: NDArray[np.float64]
    strain_energies: Vector
    strain_energy_total: float
    base_points: NDArray[np.float64]
    platform_points: NDArray[np.float64]
    compliances: NDArray[np.float64]
    legs: tuple[LegModel, ...] | None = None
    component_compliances: NDArray[np.float64] | None = None

    def energy_shares(self, total: float) -> list[tuple[int, EnergyShare]]:
        """(limb index, share) of every component of every limb of the stack; ``total`` = U [J].

        For a leg with one screw (a two-force leg) the axial force f_i runs through
        every component in series: U_k = f_i^2 c_k(L_i) / 2, summing to U_i. A leg with
        several screws (flexure joints) stores U_k = f_i^T C_ik f_i / 2 in component k,
        C_ik its share of C_i. A limb without leg data is one row of its own energy.
        """
        out = []
        for g, index in enumerate(self.indices):
            leg = None if self.legs is None else self.legs[g]
            parts = self.component_compliances
            if leg is not None and self.compliances.shape[1] != 1 and parts is not None:
                f = self.wrench_magnitudes[g]
                for c, part in zip(leg.components, parts[g], strict=True):
                    energy = 0.5 * float(f @ part @ f)
                    out.append(
                        (
                            index,
                            EnergyShare(self.names[g], c.name, component_kind(c), energy, energy / total if total > 0 else float("nan")),
                        )
                    )
                continue
            if leg is None or self.compliances.shape[1] != 1:
                energy = float(self.strain_energies[g])
                out.append((index, EnergyShare(self.names[g], "", "limb", energy, energy / total if total > 0 else float("nan"))))
                continue
            force = float(self.wrench_magnitudes[g, 0])
            for c, compliance in zip(leg.components, leg.axial_compliances(float(self.lengths[g]), self.names[g]), strict=True):
                energy = 0.5 * force * force * compliance
                out.append(
                    (index, EnergyShare(self.names[g], c.name, component_kind(c), energy, energy / total if total > 0 else float("nan")))
                )
        return out

    @classmethod
    def of(cls, **fields: Any) -> LimbSetResult:
        """Make one from read-only arrays without the per-field cost of a frozen dataclass's __init__."""
        return _fast_new(cls, fields)


class LineLimbSetResult(LimbSetResult):
    """A :class:`LimbSetResult` of two-force limbs whose strain energies and compliances are made when first read.

    Besides the fields it holds sqrt(k_i) delta_i (``_stretch``) and k_i
    (``_stiffnesses``) [N/m]: U_i = (sqrt(k_i) delta_i)^2 / 2 (eq. 2) and C_i = 1 / k_i.
    """

    @cached_property
    def strain_energies(self) -> Vector:
        """U_i = f_i^2 C_i / 2 (g) [J] (eq. 2)."""
        stretch = self.__dict__["_stretch"]
        return freeze(0.5 * stretch * stretch)

    @cached_property
    def compliances(self) -> NDArray[np.float64]:
        """C_i = 1 / k_i (g x 1 x 1) [m/N] (eq. 5)."""
        return freeze((1.0 / self.__dict__["_stiffnesses"])[:, None, None])


def _fast_new(cls: type[Any], fields: dict[str, Any]) -> Any:
    """A frozen dataclass instance filled from ``fields`` (every field given; still frozen to its users)."""
    instance = object.__new__(cls)
    instance.__dict__.update(fields)
    return instance


@dataclass(frozen=True, repr=False)
class StiffnessResult:
    """Stiffness of a configuration and its response to one wrench.

    Attributes:
        stiffness_matrix: K (6 x 6) mapping the twist D = (dp; dtheta) to the wrench
            W = (F; M), base-frame axes, about the point :attr:`about` (eq. 11).
            Blocks: [N/m, N/rad; N, N m/rad].
        wrench: W = (F [N]; M [N m]).
        deflection: D = K^-1 W = (dp [m]; dtheta [rad]) (eq. 12).
        limb_sets: the limbs' response, one record per stack of limbs (read-only arrays);
            :attr:`limbs` gives one :class:`LimbResult` per limb in the mechanism's order.
        strain_energy_total: sum of the limbs' strain energies [J] (eq. 3); equals W.D/2.
        vwi: virtual work stiffness index 1 / (W^T K^-1 W) [1/J] (eq. 17).
        condition_number: 2-norm condition number of K after scaling its rotational
            rows and columns by the characteristic length (dimensionless).
        about: the point K, W and D are about (a
            :class:`~parastiff.stiffness.reference_point.ReferencePoint`); None for
            the platform reference point, the default of every analysis.

    """

    stiffness_matrix: NDArray[np.float64]
    wrench: Vector
    deflection: Vector
    limb_sets: tuple[LimbSetResult, ...]
    strain_energy_total: float
    vwi: float
    condition_number: float
    characteristic_length: float = field(default=1.0)
    about: ReferencePoint | None = field(default=None)

    @classmethod
    def of(cls, **fields: Any) -> StiffnessResult:
        """Make one from read-only arrays without the per-field cost of a frozen dataclass's __init__."""
        return _fast_new(cls, {"characteristic_length": 1.0, "about": None, **fields})

    def __repr__(self) -> str:
        """One line: the indices and the largest translation and rotation."""
        from ..display.tables import short_repr

        return short_repr(
            "StiffnessResult",
            vwi=self.vwi,
            condition_number=self.condition_number,
            max_translation=float(np.abs(self.deflection[:3]).max()),
            max_rotation=float(np.abs(self.deflection[3:]).max()),
            limbs=len(self.limbs),
        )

    def _repr_html_(self) -> str:
        """K, D, the limbs (tension or compression) and the indices as HTML tables (SI, units in the headers)."""
        from ..display.tables import TWIST, WRENCH, block, matrix, table

        where = "P" if self.about is None else "the analysis point"
        k = matrix(self.stiffness_matrix, WRENCH, TWIST, f"K about {where}: row's unit per column's [N/m, N/rad; N, N m/rad]")
        w = table(["component", "W", "D"], zip(["x", "y", "z", "θx", "θy", "θz"], self.wrench, self.deflection, strict=True),
                  "W [N, N m] and D = K⁻¹W [m, rad]")  # fmt: skip
        limbs = table(
            ["limb", "type", "length [m]", "force [N]", "", "strain energy [J]"],
            (
                [m.name, m.type, m.length, m.force, "tension" if m.force > 0 else "compression" if m.force < 0 else "none", m.strain_energy]
                for m in self.limbs
            ),
            "limbs (force positive in tension)",
        )
        indices = table(
            ["index", "value"],
            [["VWI [1/J]", self.vwi], ["condition number [1]", self.condition_number], ["strain energy [J]", self.strain_energy_total]],
            "indices",
        )
        return block("StiffnessResult", k, w, limbs, indices)

    @cached_property
    def centre_of_stiffness(self) -> StiffnessCentre:
        """Where the coupling block of K is symmetric (Loncaric 1987), and the coupling left there.

        See :mod:`parastiff.stiffness.reference_point`; the centre's ``point`` is set when :attr:`about` is.
        """
        from .reference_point import centre_of_stiffness

        return centre_of_stiffness(self.stiffness_matrix, self.about)

    @cached_property
    def limbs(self) -> tuple[LimbResult, ...]:
        """Per-limb forces and strain energies (eq. 13, eq. 2), in the mechanism's limb order."""
        found: dict[int, LimbResult] = {}
        for s in self.limb_sets:
            for g, index in enumerate(s.indices):
                found[index] = LimbResult(
                    name=s.names[g],
                    type=s.types[g],
                    length=float(s.lengths[g]),
                    force=float(s.forces[g]),
                    wrench_magnitudes=s.wrench_magnitudes[g],
                    strain_energy=float(s.strain_energies[g]),
                    base_point=s.base_points[g],
                    platform_point=s.platform_points[g],
                    compliance=s.compliances[g],
                    actuated=s.actuated[g],
                )
        return tuple(found[i] for i in sorted(found))

    def _per_limb(self, key: str) -> Vector:
        out = np.empty(sum(len(s.indices) for s in self.limb_sets))
        for s in self.limb_sets:
            out[list(s.indices)] = getattr(s, key)
        return freeze(out)

    @property
    def forces(self) -> Vector:
        """Axial force of every limb [N], tension positive, in the mechanism's limb order."""
        return self._per_limb("forces")

    @property
    def limb_forces(self) -> Vector:
        """Deprecated name of :attr:`forces` (one release)."""
        warn_renamed("StiffnessResult.limb_forces", "forces")
        return self.forces

    @property
    def limb_strain_energies(self) -> Vector:
        """Strain energy U_i of every limb [J], in the mechanism's limb order."""
        return self._per_limb("strain_energies")

    def limb(self, name: str) -> LimbResult:
        """Return the result of the limb called ``name``."""
        for limb in self.limbs:
            if limb.name == name:
                return limb
        raise UnknownNameError("limb", name, [limb.name for limb in self.limbs])

    @cached_property
    def breakdown(self) -> tuple[EnergyShare, ...]:
        """Every component's share of the strain energy U = W^T D / 2, limbs in the mechanism's order, components base first.

        The shares sum to 1 (U > 0); :meth:`weakest_links` sorts them.
        """
        total = 0.5 * self.work
        rows = [row for s in self.limb_sets for row in s.energy_shares(total)]
        rows.sort(key=lambda r: r[0])  # stable: components keep their order within a limb
        return tuple(share for _, share in rows)

    def weakest_links(self) -> tuple[EnergyShare, ...]:
        """:attr:`breakdown` sorted by share, largest first (the weak link first).

        Energies equal to ``TIED_SHARE`` of the largest (a symmetric pose's legs agree to a few
        ulp, in an order that follows the last digits of the arithmetic) keep the mechanism's order.
        """
        largest = max((r.energy for r in self.breakdown if math.isfinite(r.energy)), default=0.0)
        unit = largest * TIED_SHARE if largest > 0 else 1.0

        def rank(row: EnergyShare) -> float:  # larger first; an infinite energy (an overflowing load) first, NaN last
            if math.isnan(row.energy):
                return math.inf
            quantum = row.energy / unit
            return -float(round(quantum)) if math.isfinite(quantum) else -quantum

        return tuple(sorted(self.breakdown, key=rank))

    def limb_shares(self) -> dict[str, float]:
        """Every limb's share of the strain energy U_i / U (NaN when U = 0), in the mechanism's order."""
        total = 0.5 * self.work
        return {limb.name: (limb.strain_energy / total if total > 0 else float("nan")) for limb in self.limbs}

    @property
    def work(self) -> float:
        """Virtual work W.D [J] of the wrench on the deflection (eq. 16)."""
        return float(self.wrench @ self.deflection)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping with the keys of the CLI's ``--json`` output (SI)."""
        return {
            "stiffness_matrix": self.stiffness_matrix.tolist(),
            "deflection": self.deflection.tolist(),
            "limbs": [limb.as_dict() for limb in self.limbs],
            "strain_energy_total": self.strain_energy_total,
            "vwi": self.vwi,
            "wrench": self.wrench.tolist(),
            "condition_number": self.condition_number,
            **({} if self.about is None else {"about": self.about.as_dict()}),
        }
