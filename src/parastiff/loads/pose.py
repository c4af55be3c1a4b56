"""A configuration under real loads: gravity, a payload, the load-dependent and nonlinear response.

``analyze_loaded(cfg, W, gravity=..., payload=...)`` puts together

- the linear result of the paper under W alone (``external``) and the static load
  under gravity (:mod:`.statics`: the leg forces, the joint reactions);
- the sag D_g = K^-1 W_g, with W_g the wrench the legs' axial forces hold under
  gravity (the platform's and payload's weight plus the legs' transverse reactions);
- the exact equilibrium with the actuators locked at the commanded lengths
  (:mod:`..loads.equilibrium`), the tangent stiffness K_T there
  (:mod:`..loads.tangent`), and how far the linear deflection K^-1 (W + W_g)
  is from the exact one;
- K_T at the commanded pose with the leg forces of the linear statics (first order
  in the load: what the batched path evaluates, :mod:`..loads.batch_arrays`);
- every leg's buckling load, yield force and safety factor under those leg forces
  at the commanded lengths (:mod:`..loads.strength`; the exact equilibrium's
  forces differ from them by the order of the leg strain).

Gravity enters the exact equilibrium as point forces fixed in direction at points
fixed in the platform: the platform body's weight at its centre of mass and every
leg's transverse reaction at its platform joint (taken at the commanded pose; a
leg's own turning under load changes its reaction only at second order in its
weight times the rotation). SI units, base-frame axes, moments about the platform
reference point P; or, with ``about``, about another point Q fixed in the platform, the
external wrench then being applied at Q (fixed in base axes). About Q the exact
equilibrium is solved with the legs' levers and gravity's points taken from Q (so its
K_T is about Q for the load at Q), and the commanded K_T is moved from P by the
conservative congruence transformation (:func:`..stiffness.reference_point.move_tangent_stiffness`):
a loaded K_T does not move by T^T K T.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import EquilibriumError, InvalidInputError, renamed_names
from ..payload import Payload
from ..stiffness.reference_point import ReferencePoint, move_tangent_stiffness, move_twist, move_wrench
from ..stiffness.results import StiffnessResult
from ..validation import finite_vector
from .buckling_curve import BucklingCurve, buckling_curve
from .equilibrium import Equilibrium, Legs, PointLoads, solve_equilibrium
from .general_legs import locked_general_legs
from .statics import StaticLoad, axial_compliance, solve_gravity_statics
from .strength import LegLimit, leg_limit
from .tangent import asymmetry, elastic_stiffness, geometric_stiffness, symmetric_part

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..kinematics.mechanism import Mechanism

Vector = NDArray[np.float64]
Matrix = NDArray[np.float64]


@dataclass(frozen=True, repr=False)
class LoadedResult:
    """The response to an external wrench together with gravity (SI, base axes, about P).

    Attributes:
        external: the paper's linear result under the external wrench alone.
        gravity: the static load under gravity, or None when gravity was not asked for.
        forces_external, forces_gravity, forces_total: leg axial forces [N] (tension
            positive) from the wrench alone, gravity alone, and both (linear superposition).
        sag: D_g = K^-1 W_g [m, rad], the deflection under gravity alone (zeros without gravity).
        linear_deflection: K^-1 (W + W_g) [m, rad].
        equilibrium: the exact equilibrium with the actuators locked.
        nonlinear_deflection: its displacement from the commanded pose (dp; theta) [m, rad].
        tangent_stiffness: K_T at that equilibrium (6 x 6; not symmetric under a moment).
        tangent_asymmetry: |K_T - K_T^T| / |K_T + K_T^T|.
        linearity_error: |nonlinear - linear deflection| / |nonlinear deflection| (translations
            and rotations scaled by the mechanism's characteristic length).
        tangent_stiffness_commanded: K_e + K_g(t) - G at the commanded pose with t =
            ``forces_total`` (6 x 6; first order in the load, the batched path's K_T).
        limits: every leg's buckling load, yield force and safety factor under
            ``forces_total`` at its commanded length.
        about: the point the wrench is applied at and W, D and K_T are about, or None
            for the platform reference point.

    """

    external: StiffnessResult
    gravity: StaticLoad | None
    forces_external: Vector
    forces_gravity: Vector
    forces_total: Vector
    sag: Vector
    linear_deflection: Vector
    equilibrium: Equilibrium
    nonlinear_deflection: Vector
    tangent_stiffness: Matrix
    tangent_asymmetry: float
    linearity_error: float
    tangent_stiffness_commanded: Matrix
    limits: tuple[LegLimit, ...]
    about: ReferencePoint | None = None

    @property
    def weight_wrenches(self) -> tuple[Vector, Vector] | None:
        """Gravity's weight wrench and the wrench the legs hold under it (F [N]; M [N m]), about the analysis' point."""
        if self.gravity is None:
            return None
        r = np.zeros(3) if self.about is None else self.about.offset
        return move_wrench(self.gravity.weight_wrench, r), move_wrench(self.gravity.equivalent_wrench, r)

    @property
    def safety_factor(self) -> float | None:
        """The smallest safety factor of the legs (inf: no leg loaded), or None when no leg's limit is known."""
        known = [lim.safety_factor for lim in self.limits if lim.safety_factor is not None]
        return min(known) if known else None

    @property
    def over_limit(self) -> tuple[int, ...]:
        """Indices of the legs over their limit (buckled or yielded)."""
        return tuple(i for i, lim in enumerate(self.limits) if lim.over_limit)

    @property
    def tangent_stiffness_symmetric(self) -> Matrix:
        """(K_T + K_T^T) / 2."""
        return symmetric_part(self.tangent_stiffness)

    def __repr__(self) -> str:
        """One line: the safety factor, the linearity error, the largest translation."""
        from ..display.tables import short_repr

        sf = self.safety_factor
        return short_repr(
            "LoadedResult",
            safety_factor=float("nan") if sf is None else sf,
            linearity_error=self.linearity_error,
            max_translation=float(np.abs(self.nonlinear_deflection[:3]).max()),
        )

    def _repr_html_(self) -> str:
        """The deflections, K_T and every leg's forces and margin, as HTML tables."""
        from ..display.tables import TWIST, WRENCH, block, matrix, table

        components = ["x [m]", "y [m]", "z [m]", "θx [rad]", "θy [rad]", "θz [rad]"]
        deflections = table(
            ["component", "sag", "linear", "exact"],
            zip(components, self.sag, self.linear_deflection, self.nonlinear_deflection, strict=True),
            "deflection under gravity alone, linear, exact (actuators locked)",
        )
        names = [limb.name for limb in self.external.limbs]
        legs = table(
            ["limb", "wrench [N]", "gravity [N]", "total [N]", "", "safety factor", "governing"],
            (
                [n, fe, fg, ft, "tension" if ft > 0 else "compression" if ft < 0 else "none",
                 float("nan") if lim.safety_factor is None else lim.safety_factor, lim.governing or "unknown"]
                for n, fe, fg, ft, lim in zip(names, self.forces_external, self.forces_gravity, self.forces_total, self.limits, strict=True)
            ),
            "leg forces (tension positive) and margins",
        )  # fmt: skip
        kt = matrix(self.tangent_stiffness, WRENCH, TWIST, "K_T at the exact equilibrium [N/m, N/rad; N, N m/rad]")
        sf = self.safety_factor
        indices = table(
            ["index", "value"],
            [["safety factor [1]", float("nan") if sf is None else sf], ["linearity error [1]", self.linearity_error],
             ["K_T asymmetry [1]", self.tangent_asymmetry]],
            "indices",
        )  # fmt: skip
        return block("LoadedResult", deflections, legs, kt, indices)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping of what the load adds to the linear result (SI)."""
        out: dict[str, Any] = {
            "nonlinear_deflection": self.nonlinear_deflection.tolist(),
            "linear_deflection": self.linear_deflection.tolist(),
            "linearity_error": self.linearity_error,
            "tangent_stiffness": self.tangent_stiffness.tolist(),
            "tangent_stiffness_symmetric": self.tangent_stiffness_symmetric.tolist(),
            "tangent_asymmetry": self.tangent_asymmetry,
            "newton_iterations": self.equilibrium.iterations,
            "leg_forces": {
                "external": self.forces_external.tolist(),
                "gravity": self.forces_gravity.tolist(),
                "total": self.forces_total.tolist(),
                "nonlinear": self.equilibrium.tensions.tolist(),
            },
            "tangent_stiffness_commanded": self.tangent_stiffness_commanded.tolist(),
            "leg_limits": [lim.as_dict() for lim in self.limits],
            "safety_factor": None if self.safety_factor is None or np.isinf(self.safety_factor) else self.safety_factor,
            "over_limit": [self.external.limbs[i].name for i in self.over_limit],
        }
        wrenches = self.weight_wrenches
        if self.gravity is not None and wrenches is not None:
            g = self.gravity
            out["gravity"] = {
                "vector": g.gravity.tolist(),
                "moving_mass": g.moving_mass,
                "weight_wrench": wrenches[0].tolist(),
                "equivalent_wrench": wrenches[1].tolist(),
                "actuator_forces": [None if np.isnan(f) else float(f) for f in g.actuator_forces],
                "transverse_reactions": g.transverse_reactions.tolist(),
                "statically_determinate": g.statically_determinate,
                "sag": self.sag.tolist(),
            }
        return out


@dataclass(frozen=True, repr=False)
class LoadCurve:
    """Deflection under a load scaled from ``scales[0]`` to ``scales[-1]`` (SI, base axes, about P).

    Attributes:
        scales: the load factors lambda (m); the load is lambda W (gravity, when on, stays 1 g).
        linear: K^-1 (lambda W + W_g) (m x 6) [m, rad].
        nonlinear: the exact equilibrium's displacement (m x 6) [m, rad]; NaN rows past ``limit``.
        tensions: the legs' forces at the exact equilibrium (m x n) [N]; NaN rows past ``limit``.
        limit: the first load factor at which the path meets a limit, or None; the exact
            columns stop before it.
        limit_kind: which limit: "equilibrium" (no equilibrium: K_T singular or Newton
            lost), "length" (a leg outside its length range by more than
            :data:`LENGTH_OVERSHOOT` of its length, or its fixed segments overlapping),
            "yield" or "buckling" (a leg's safety factor below 1); None without a limit.
        limit_limb: the leg that meets it (the first in limb order), or None.
        limit_reason: one line saying what was met, or None.

    """

    scales: Vector
    linear: Matrix
    nonlinear: Matrix
    tensions: Matrix
    limit: float | None
    limit_kind: str | None = None
    limit_limb: str | None = None
    limit_reason: str | None = None

    def __repr__(self) -> str:
        """One line: the load factors and the limit met."""
        return f"LoadCurve({len(self.scales)} load factors {float(self.scales[0]):.4g} to {float(self.scales[-1]):.4g}, limit={self.limit_kind or 'none'})"

    def _repr_png_(self) -> bytes | None:
        """The curve as its plot (``parastiff curve``'s PNG); None without matplotlib (the plain repr then)."""
        from ..display.views import png_view

        return png_view("load_curve_png", self, "load-deflection curve: linear against exact")


LENGTH_OVERSHOOT = 1e-3
"""How far [fraction of its length] a leg may be stretched or shortened past its length range
(its stroke, or its fixed length) along a load path before the path stops: the elastic
strain of a steel rod at yield is 1.7e-3, so a leg with a stated strength meets its yield
limit first."""


def load_deflection_curve(
    cfg: Configuration,
    wrench: ArrayLike,
    scales: ArrayLike,
    gravity: ArrayLike | bool | None = None,
    payload: Payload | None = None,
) -> LoadCurve:
    """Linear and exact deflection under lambda ``wrench`` for every lambda of ``scales`` (ascending), following the path.

    The exact path stops at the first limit it meets (:class:`LoadCurve`: no equilibrium, a
    leg's length, its yield or buckling load).

    Raises:
        EquilibriumError: the first load of the path already meets a limit (no
            configuration carries it).

    """
    w = finite_vector(wrench, 6, "wrench")
    lam = np.asarray(scales, dtype=np.float64)
    static = _gravity_statics(cfg, gravity, payload)
    legs = locked_legs(cfg)
    k = cfg.analyze(w).stiffness_matrix  # analyze: a singular pose is refused before the curve
    w_g = np.zeros(6) if static is None else np.asarray(static.equivalent_wrench)
    loads = None if static is None else gravity_loads(cfg, static)
    linear = np.asarray(np.linalg.solve(k, (lam[:, None] * w[None, :] + w_g).T).T, dtype=np.float64)
    nonlinear = np.full((lam.size, 6), np.nan)
    tensions = np.full((lam.size, len(cfg.mechanism.limbs)), np.nan)
    rotation, position = cfg.pose.rotation, np.array(cfg.reference_point)
    start: tuple[Matrix, Vector] | None = None
    curves = buckling_curves(cfg.mechanism)
    for i, factor in enumerate(lam):
        try:
            eq = solve_equilibrium(legs, rotation, position, factor * w, loads, cfg.mechanism.name, start=start)
        except EquilibriumError as exc:
            met: tuple[str, str | None, str] | None = ("equilibrium", None, f"no equilibrium ({str(exc).split(': ', 1)[-1]})")
        else:
            met = _limit_met(cfg, legs, eq, curves)
        if met is not None:
            kind, limb, what = met
            if i == 0:
                raise EquilibriumError(
                    f"{cfg.mechanism.name}: no configuration carries the first load of the path (lambda = {factor:.6g}): {what}"
                )
            return LoadCurve(lam, linear, nonlinear, tensions, float(factor), kind, limb, f"at lambda = {factor:.6g}, {what}")
        nonlinear[i], tensions[i] = eq.displacement, eq.tensions
        start = (eq.rotation, eq.position)
    return LoadCurve(lam, linear, nonlinear, tensions, None)


def _limit_met(cfg: Configuration, legs: Legs, eq: Equilibrium, curves: list[BucklingCurve | None]) -> tuple[str, str | None, str] | None:
    """The first limit (kind, leg, what) an equilibrium passes, legs in limb order, lengths before strength; or None."""
    mech = cfg.mechanism
    lengths = np.linalg.norm(legs.platform_points(eq.rotation, eq.position) - legs.base_points, axis=1)
    low, high = mech.length_limits
    for i, limb in enumerate(mech.limbs):
        if limb.general:  # its joints' limits are checked as it follows the platform (:mod:`.general_legs`)
            continue
        length, margin = float(lengths[i]), LENGTH_OVERSHOOT * float(legs.rest_lengths[i])
        if not np.isfinite(length) or length <= float(mech.segment_floor[i]):
            return "length", limb.name, f"leg {limb.name} would be {length:.6g} m long, no longer than its fixed segments"
        if not low[i] - margin <= length <= high[i] + margin:
            return "length", limb.name, f"leg {limb.name} would be {length:.6g} m long, outside its range [{low[i]:.6g}, {high[i]:.6g}] m"
    for limb, length, force, curve in zip(mech.limbs, lengths, eq.tensions, curves, strict=True):
        strength = leg_limit(limb.leg, float(length), float(force), limb.name, curve)
        factor = strength.safety_factor
        if factor is not None and factor < 1.0:
            what = f"leg {limb.name} carries {force:.6g} N: {strength.governing} (safety factor {factor:.3g})"
            return str(strength.governing), limb.name, what
    return None


def two_force_legs(cfg: Configuration, about: ReferencePoint | None = None, analysis: str = "this analysis") -> Legs:
    """The configuration's limbs as two-force legs locked at their current lengths, levers from P (or ``about``).

    ``analysis`` names the caller in the refusal of a general leg.

    Raises:
        InvalidInputError: a limb is a general leg, or carries more than its axial force (its
            wrench system has several screws).

    """
    mech = cfg.mechanism
    offset = [f"{limb.name} ({limb.type})" for limb in mech.limbs if limb.general]
    if offset:
        raise InvalidInputError(
            f"{mech.name}: {analysis} needs two-force legs; limbs {', '.join(offset[:3])}"
            f"{f' and {len(offset) - 3} more' if len(offset) > 3 else ''} are general legs (joint axes that miss each other)"
        )
    return locked_legs(cfg, about)


def locked_legs(cfg: Configuration, about: ReferencePoint | None = None) -> Legs:
    """The configuration's legs locked at their commanded actuators, levers from P (or ``about``).

    Two-force legs are held at their current lengths; offset Cardans and cranks at their
    slides' and cranks' coordinates (:mod:`.general_legs`).

    Raises:
        InvalidInputError: a limb carries more than its axial force (its wrench system has
            several screws), or is a general leg other than an offset Cardan or a crank.

    """
    mech = cfg.mechanism
    general = [limb.name for limb, lk in zip(mech.limbs, cfg.limbs, strict=True) if lk.wrench_system.shape[1] != 1]
    if general:
        raise InvalidInputError(
            f"{mech.name}: the loaded and nonlinear analysis needs legs that transmit one force; limbs {', '.join(general)} carry moments"
        )
    rotation, position = cfg.pose.rotation, _point(cfg, about)
    base = np.array([lk.base_point for lk in cfg.limbs])
    tips = np.array([lk.platform_point for lk in cfg.limbs])
    lengths = np.linalg.norm(tips - base, axis=1)
    compliance = np.array([axial_compliance(limb, float(length)) for limb, length in zip(mech.limbs, lengths, strict=True)])
    legs = None
    if mech.has_general_legs:
        offset, cranks = mech.general_leg_constants(
            "the loaded and nonlinear analyses", "its linear stiffness is mech.at(pose).analyze(wrench)"
        )
        legs = locked_general_legs(offset, cranks, base, tips, compliance, rotation, position)
    return Legs(base, (tips - position) @ rotation, lengths, compliance, legs)


def _gravity_statics(cfg: Configuration, gravity: ArrayLike | bool | None, payload: Payload | None) -> StaticLoad | None:
    """The static load under ``gravity`` (None when it is off)."""
    if gravity is None or gravity is False:
        return None
    return solve_gravity_statics(cfg, None if gravity is True else gravity, payload)


def _point(cfg: Configuration, about: ReferencePoint | None) -> Vector:
    """The point the analysis is about, base frame [m]: P, or ``about``."""
    return np.array(cfg.reference_point if about is None else about.position, dtype=np.float64)


def gravity_loads(cfg: Configuration, load: StaticLoad, about: ReferencePoint | None = None) -> PointLoads:
    """The platform body's weight at its centre of mass and the legs' transverse reactions at their joints, as point loads.

    Their points are in the platform frame about P, or about ``about``.
    """
    rotation, position = cfg.pose.rotation, _point(cfg, about)
    force = load.weight_wrench[:3]
    lever = load.platform_centre_of_mass - position
    tips = np.array([lk.platform_point for lk in cfg.limbs])
    axes = tips - np.array([lk.base_point for lk in cfg.limbs])
    axes /= np.linalg.norm(axes, axis=1)[:, None]
    transverse = load.joint_reactions - (load.joint_reactions * axes).sum(axis=1)[:, None] * axes
    forces = np.vstack([force[None], transverse])
    points = np.vstack([lever[None], tips - position]) @ rotation
    return PointLoads(forces, points)


def analyze_loaded(
    cfg: Configuration,
    wrench: ArrayLike,
    gravity: ArrayLike | bool | None = None,
    payload: Payload | None = None,
    about: str | ArrayLike | ReferencePoint | None = None,
) -> LoadedResult:
    """The configuration under ``wrench`` (F [N]; M [N m] about P, or about ``about``) and, when asked, gravity.

    Args:
        cfg: the commanded (unloaded) configuration.
        wrench: the external wrench, fixed in base axes, applied at the reference point (or at ``about``).
        gravity: None or False: no gravity; True: 9.81 m/s^2 along -z; or a vector [m/s^2].
        payload: carried by the platform (it weighs only with gravity).
        about: a point fixed in the platform (``Configuration.reference``): the wrench is
            applied there, and W, D and K_T are about it.

    Raises:
        EquilibriumError: no equilibrium exists under the load (a free joint is driven,
            or K_T turns singular: snap-through, a load beyond the limit point).

    """
    w = finite_vector(wrench, 6, "wrench")
    point = None if about is None else cfg.reference(about)
    offset = np.zeros(3) if point is None else point.offset
    external = cfg.analyze(w, about=point)
    k = external.stiffness_matrix if point is None else cfg.stiffness_matrix
    n = len(cfg.mechanism.limbs)
    static = _gravity_statics(cfg, gravity, payload)
    legs = locked_legs(cfg)
    if static is None:
        forces_gravity, sag, loads = np.zeros(n), np.zeros(6), None
    else:
        forces_gravity = np.array(static.limb_tensions)
        sag = move_twist(np.linalg.solve(k, static.equivalent_wrench), offset)
        loads = gravity_loads(cfg, static)
    forces_external = np.array(external.forces)
    forces_total = forces_external + forces_gravity
    linear = np.array(external.deflection) + sag
    equilibrium = solve_equilibrium(
        locked_legs(cfg, point),
        cfg.pose.rotation,
        _point(cfg, point),
        w,
        None if static is None else gravity_loads(cfg, static, point),
        cfg.mechanism.name,
    )
    scale = np.concatenate([np.ones(3), np.full(3, cfg.mechanism.characteristic_length)])
    nonlinear = equilibrium.displacement
    size = float(np.linalg.norm(nonlinear * scale))
    error = float(np.linalg.norm((nonlinear - linear) * scale)) / size if size > 0.0 else 0.0
    return LoadedResult(
        external=external,
        gravity=static,
        forces_external=forces_external,
        forces_gravity=forces_gravity,
        forces_total=forces_total,
        sag=sag,
        linear_deflection=linear,
        equilibrium=equilibrium,
        nonlinear_deflection=nonlinear,
        tangent_stiffness=equilibrium.tangent_stiffness,
        tangent_asymmetry=asymmetry(equilibrium.tangent_stiffness),
        linearity_error=error,
        tangent_stiffness_commanded=move_tangent_stiffness(commanded_tangent(cfg, legs, forces_total, loads), offset, w[:3]),
        limits=leg_limits(cfg, forces_total),
        about=point,
    )


def commanded_tangent(cfg: Configuration, legs: Legs, tensions: Vector, loads: PointLoads | None) -> Matrix:
    """K_e + K_g(t) - G [SI] at the commanded pose for leg forces ``tensions`` [N] (and gravity's point loads)."""
    rotation, position = cfg.pose.rotation, np.array(cfg.reference_point)
    tips = legs.platform_points(rotation, position)
    rows = legs.two_force_rows
    base, tips = legs.base_points[rows], tips[rows]
    k = elastic_stiffness(base, tips, position, 1.0 / legs.compliances[rows])
    k = k + geometric_stiffness(base, tips, position, tensions[rows])
    if legs.general is not None:
        k = k + legs.general.resistance(rotation, position, tensions[legs.general.rows])[2]
    return k if loads is None else k - loads.stiffness(rotation)


def leg_limits(cfg: Configuration, forces: Vector) -> tuple[LegLimit, ...]:
    """Every leg's margin (:func:`..loads.strength.leg_limit`) under ``forces`` [N] at its commanded length."""
    out = []
    curves = buckling_curves(cfg.mechanism)
    for limb, lk, force, curve in zip(cfg.mechanism.limbs, cfg.limbs, forces, curves, strict=True):
        length = float(np.linalg.norm(np.asarray(lk.platform_point) - np.asarray(lk.base_point)))
        out.append(leg_limit(limb.leg, length, float(force), limb.name, curve))
    return tuple(out)


def buckling_curves(mech: Mechanism) -> list[BucklingCurve | None]:
    """Every limb's P_cr(L) over its stroke (its home length for a limb of fixed length), :mod:`..loads.buckling_curve`."""
    out = []
    for limb in mech.limbs:
        stroke = mech.stroke(limb.name)
        low, high = (limb.home_length, limb.home_length) if stroke is None else stroke
        out.append(buckling_curve(limb.leg, float(low), float(high), limb.name))
    return out


if not TYPE_CHECKING:  # the old names, for one release
    __getattr__ = renamed_names(__name__, {"LoadedAnalysis": "LoadedResult"}, globals())
