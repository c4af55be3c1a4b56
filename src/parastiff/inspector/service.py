"""What the inspector answers, without HTTP: one mechanism, analysed pose by pose and over planes.

:class:`Inspector` turns checked requests (:mod:`.requests`) into JSON-ready
objects (SI units):

- :meth:`~Inspector.analyze`: the object ``parastiff analyze --json`` prints (the
  same builder, :func:`parastiff.reports.analysis.analysis_payload`);
- :meth:`~Inspector.inspect`: that object under ``"analysis"``, with what the page
  shows beside it: the directional stiffnesses of K, the compliance ellipsoids,
  each limb's stroke used and share of the strain energy, the slider ranges;
  and ``"panels"``, the data of the panels that slot into the page:
  ``"breakdown"`` (the weak-link breakdown of the legs, :mod:`.breakdown`) and
  ``"modes"`` (the natural frequencies of the pose, :mod:`.modes_panel`);
- :meth:`~Inspector.map`: the VWI over a plane through the pose (the batch path,
  :func:`parastiff.workspace.maps.vwi_map`); ``pose_status`` holds the codes of
  :mod:`parastiff.batch.kernels.status` (0 ok, 1 unreachable, 2 singular).

A pose the mechanism cannot take raises :class:`PoseRefused`, which carries what
the page shows (the message, the limb to blame).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..batch.geometry import BatchGeometry
from ..conventions import DEFAULT_WRENCH, PLANES, POSE_COORDINATES, POSE_UNITS
from ..errors import InconsistentPoseError, ParastiffError, SingularConfigurationError, UnreachablePoseError
from ..reports.analysis import analysis_payload
from ..stiffness.indices import compliance_ellipsoids, rotational_stiffness, stiffness_range, translational_stiffness
from ..viewer.ellipsoids import drawn_factor
from ..workspace.maps import vwi_map
from .breakdown import breakdown_panel
from .modes_panel import modes_panel
from .reach import coordinate_ranges
from .requests import BadRequest, Request

if TYPE_CHECKING:
    from ..kinematics import Configuration, Mechanism
    from ..stiffness import StiffnessResult

WRENCH = DEFAULT_WRENCH
"""The wrench of a request that gives none: the CLI's default, 1 N downwards [N, N m]."""
ELLIPSOID_LENGTH = 0.6
"""Drawn length of the largest semi-axis of each ellipsoid at the home pose under no load, as a share of the characteristic length."""
AXES = ("x", "y", "z")


class PoseRefused(ParastiffError):
    """The mechanism cannot take the pose (unreachable, inconsistent, singular, closure failed).

    Attributes:
        reason: "unreachable", "inconsistent", "singular" or "closure".
        limbs: the limbs to blame, when the error names them.

    """

    def __init__(self, message: str, reason: str, limbs: tuple[str, ...] = ()) -> None:
        super().__init__(message)
        self.reason = reason
        self.limbs = limbs

    def as_dict(self) -> dict[str, Any]:
        """What the API answers (status 422)."""
        return {"error": str(self), "reason": self.reason, "limbs": list(self.limbs)}


@dataclass
class Inspector:
    """One mechanism served to a page (not thread-safe, as the :class:`~parastiff.Mechanism` it holds).

    Attributes:
        mechanism: the mechanism.
        model_argument: how the model was named (a built-in name or the URDF path), for the command lines the page writes.
        geometry: its batch geometry (slider ranges, maps).
        free: the pose coordinates the user sets; the others are solved (a mechanism with fewer than six DOF).
        ellipsoid_factors: drawn length per unit of compliance of the (translational [m per m/N],
            rotational [m per rad/(N m)]) ellipsoid, fixed at the home pose.

    """

    mechanism: Mechanism
    model_argument: str
    geometry: BatchGeometry = field(init=False)
    free: tuple[str, ...] = field(init=False)
    ellipsoid_factors: tuple[float, float] = field(init=False)

    def __post_init__(self) -> None:
        self.geometry = self.mechanism.batch_geometry
        self.free = tuple(c for c in POSE_COORDINATES if c not in self.geometry.default_solved)
        home = self.mechanism.home()
        translation, rotation = compliance_ellipsoids(home.stiffness_matrix)
        length = ELLIPSOID_LENGTH * self.mechanism.characteristic_length
        self.ellipsoid_factors = (drawn_factor(translation.semi_axes, length), drawn_factor(rotation.semi_axes, length))

    @property
    def name(self) -> str:
        """The model's name."""
        return self.mechanism.name

    def describe(self) -> dict[str, Any]:
        """The model as the page needs it first: coordinates, home pose, limbs, planes, defaults."""
        home = self.mechanism.home_pose.as_vector().tolist()
        return {
            "model": self.name,
            "model_argument": self.model_argument,
            "coordinates": list(POSE_COORDINATES),
            "units": POSE_UNITS,
            "free": list(self.free),
            "home_pose": home,
            "default_wrench": list(WRENCH),
            "ranges": self._ranges(home, WRENCH),
            "limbs": [{"name": limb.name, "stroke": self.mechanism.stroke(limb.name)} for limb in self.mechanism.limbs],
            "planes": [name for name, (u, v) in PLANES.items() if u in self.free and v in self.free],
            "ellipsoid_factors": {"translation": self.ellipsoid_factors[0], "rotation": self.ellipsoid_factors[1]},
            "characteristic_length": self.mechanism.characteristic_length,
            "panels": {"breakdown": None, "modes": None},
        }

    def configuration(self, request: Request) -> tuple[Configuration, StiffnessResult]:
        """The closed configuration of the request's pose and its analysis under the request's wrench.

        Raises:
            PoseRefused: the pose cannot be taken.

        """
        pose = self.mechanism.home_pose.as_vector() if request.pose is None else np.array(request.pose)
        target: Any = pose if len(self.free) == 6 else {c: float(pose[POSE_COORDINATES.index(c)]) for c in self.free}
        wrench = WRENCH if request.wrench is None else request.wrench
        try:
            cfg = self.mechanism.at(target)
            return cfg, cfg.analyze(wrench)
        except UnreachablePoseError as exc:
            raise PoseRefused(str(exc), "unreachable", () if exc.limb is None else (exc.limb,)) from None
        except InconsistentPoseError as exc:
            raise PoseRefused(str(exc), "inconsistent", () if exc.limb is None else (exc.limb,)) from None
        except SingularConfigurationError as exc:
            raise PoseRefused(str(exc), "singular", exc.limbs) from None
        except ParastiffError as exc:  # the closure did not converge
            raise PoseRefused(str(exc), "closure") from None

    def analyze(self, request: Request) -> dict[str, Any]:
        """The object ``parastiff analyze --json`` prints for the request's pose and wrench."""
        cfg, result = self.configuration(request)
        return analysis_payload(self.name, cfg, result)

    def inspect(self, request: Request) -> tuple[dict[str, Any], Configuration, StiffnessResult]:
        """(the page's answer, the configuration, its analysis): see the module docstring."""
        cfg, result = self.configuration(request)
        k = result.stiffness_matrix
        translation, rotation = compliance_ellipsoids(k)
        extremes = stiffness_range(k)
        total = result.strain_energy_total
        limbs = []
        for limb, (low, high) in zip(result.limbs, zip(*self.mechanism.length_limits, strict=True), strict=True):
            stroked = high > low
            limbs.append(
                {
                    "name": limb.name,
                    "stroke": [float(low), float(high)] if stroked else None,
                    "stroke_used": float((limb.length - low) / (high - low)) if stroked else None,
                    "energy_share": float(limb.strain_energy / total) if total > 0 else None,
                }
            )
        answer: dict[str, Any] = {
            "analysis": analysis_payload(self.name, cfg, result),
            "stiffness": {
                "translational": {a: float(translational_stiffness(k, np.eye(3)[i])) for i, a in enumerate(AXES)},
                "rotational": {a: float(rotational_stiffness(k, np.eye(3)[i])) for i, a in enumerate(AXES)},
                "translational_range": [float(extremes.translation_min), float(extremes.translation_max)],
                "rotational_range": [float(extremes.rotation_min), float(extremes.rotation_max)],
                "units": {"translational": "N/m", "rotational": "N m/rad"},
            },
            "ellipsoids": {
                "translation": {"semi_axes": translation.semi_axes.tolist(), "axes": translation.axes.tolist(), "unit": translation.unit},
                "rotation": {"semi_axes": rotation.semi_axes.tolist(), "axes": rotation.axes.tolist(), "unit": rotation.unit},
                "factors": {"translation": self.ellipsoid_factors[0], "rotation": self.ellipsoid_factors[1]},
            },
            "limbs": limbs,
            "panels": {"breakdown": breakdown_panel(result), "modes": modes_panel(cfg)},
        }
        if request.ranges:
            answer["ranges"] = self._ranges(cfg.pose.as_vector().tolist(), result.wrench.tolist())
        return answer, cfg, result

    def _ranges(self, pose: list[float], wrench: Any) -> dict[str, list[float]]:
        return {c: list(r) for c, r in coordinate_ranges(self.geometry, pose, wrench, self.free).items()}

    def map(self, request: Request) -> dict[str, Any]:
        """The VWI over the request's plane through its pose (ranges: the request's, else the sliders')."""
        return self.map_plan(request)()

    def map_plan(self, request: Request) -> Callable[[], dict[str, Any]]:
        """Check a map request and place its plane (quick; Pinocchio, on the caller's thread); return the map's computation.

        The computation reads only the mechanism's plain-array record (the batched path,
        no Pinocchio), so a server may run it on another thread.
        """
        if request.plane is None:
            raise BadRequest(f"a map needs a plane; planes: {', '.join(PLANES)}")
        plane = request.plane
        u_name, v_name = PLANES[plane]
        if u_name not in self.free or v_name not in self.free:
            raise BadRequest(f"plane {plane} is not free for {self.name}; its free coordinates are {', '.join(self.free)}")
        cfg, result = self.configuration(request)  # the plane passes through a pose the mechanism takes
        pose = cfg.pose.as_vector()
        wrench = result.wrench
        if request.range is None:
            ranges = self._ranges(pose.tolist(), wrench)
            bounds = [*ranges[u_name], *ranges[v_name]]
            for k in (0, 2):
                if not bounds[k] < bounds[k + 1]:  # a coordinate locked at this pose: a small window around it
                    bounds[k : k + 2] = [bounds[k] - 1e-3, bounds[k] + 1e-3]
        else:
            bounds = list(request.range)

        def compute() -> dict[str, Any]:
            started = time.perf_counter()
            m = vwi_map(self.mechanism, plane, bounds, request.steps, wrench, fixed=pose)
            elapsed = time.perf_counter() - started
            finite = np.isfinite(m.vwi)
            return {
                "model": self.name,
                "plane": m.plane,
                "u_name": m.u_name,
                "v_name": m.v_name,
                "u": m.u.tolist(),
                "v": m.v.tolist(),
                "fixed": m.fixed.tolist(),
                "wrench": m.wrench.tolist(),
                "vwi": np.where(finite, m.vwi, np.nan).tolist(),
                "pose_status": m.status.tolist(),
                "vwi_range": [float(m.vwi[finite].min()), float(m.vwi[finite].max())] if finite.any() else None,
                "reachable_fraction": m.reachable_fraction,
                "seconds": elapsed,
                "units": m.units(),
            }

        return compute
