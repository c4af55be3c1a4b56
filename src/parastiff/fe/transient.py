"""The FE transient check: the platform on its damped legs under a harmonic force, by OpenSees's Newmark, against the exact response.

The FE model is the modal check's with massless legs (:mod:`parastiff.fe.modal`: the platform's
and payload's rigid body as lumped masses tied to a master node at P), each leg a ``Truss``
of a ``Parallel`` material: ``Elastic`` E = k_i L_i and ``Viscous`` C = c_i L_i (area 1), so
that the leg pulls with k_i dL + c_i dL/dt along itself. From rest, a force F sin(w t) at P
(``Trig`` time series) is integrated by ``Newmark`` with gamma = 1/2, beta = 1/4 (the average
acceleration: unconditionally stable, second order) in N steps of dt.

The reference is the exact solution of M q'' + C q' + K q = F sin(w t) from rest with the
analytic M (legs massless), K and C (:func:`parastiff.modes.frf.frequency_response`): with
x = (q; q'), x' = A x + b sin(w t), the particular solution x_p(t) = Im((j w I - A)^-1 b e^{j w t})
and x(t) = x_p(t) + e^{A t} (x(0) - x_p(0)). The FE displacement at P differs from it by the
integrator's error alone: O(dt^2), a quarter each time dt halves.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import FEAnalysisError
from ..loads.pose import two_force_legs
from ..model.native_output import captured_native_output
from ..modes.body_inertia import configuration_bodies
from ..modes.frf import frequency_response, leg_dampings
from .engine import opensees
from .modal import _Builder

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..payload import Payload

Array = NDArray[np.float64]


def fe_transient(
    cfg: Configuration,
    force: ArrayLike,
    frequency: float,
    duration: float,
    steps: int,
    leg_damping: ArrayLike | None = None,
    payload: Payload | None = None,
) -> Array:
    """P's displacement (steps + 1 x 6 [m, rad], from t = 0) under ``force`` sin(2 pi ``frequency`` t) [N, N m] by OpenSees's Newmark.

    Raises:
        FEAnalysisError: OpenSees fails.
        InvalidInputError: legs that are not two-force legs, a bad damping.

    """
    ops = opensees()
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    b = _Builder(ops)
    legs = two_force_legs(cfg, analysis="the FE transient check")
    c = leg_dampings(cfg.mechanism, leg_damping)
    tips = np.array([lk.platform_point for lk in cfg.limbs])
    platform_body, _ = configuration_bodies(cfg, payload)
    stiffness = 1.0 / np.asarray(legs.compliances)
    master = b.node(cfg.reference_point)
    b.body(master, platform_body)
    for i, (base, tip) in enumerate(zip(legs.base_points, tips, strict=True)):
        length = float(np.linalg.norm(tip - base))
        joint = b.node(tip)
        b.tie(master, joint)
        ground = b.node(base)
        b.fix(ground, 1, 1, 1, 1, 1, 1)
        elastic = b.material(stiffness[i] * length)
        b.material_tag += 1
        viscous = b.material_tag
        ops.uniaxialMaterial("Viscous", viscous, float(c[i] * length), 1.0)
        b.material_tag += 1
        ops.uniaxialMaterial("Parallel", b.material_tag, elastic, viscous)
        b.element("Truss", ground, joint, 1.0, b.material_tag)
    period = 1.0 / frequency
    ops.timeSeries("Trig", 1, 0.0, duration * 2.0, period)
    ops.pattern("Plain", 1, 1)
    ops.load(master, *np.asarray(force, dtype=float).tolist())
    ops.constraints("Transformation")
    ops.numberer("Plain")
    ops.system("FullGeneral")
    ops.test("NormDispIncr", 1e-14, 20)
    ops.algorithm("Linear")
    ops.integrator("Newmark", 0.5, 0.25)
    ops.analysis("Transient")
    dt = duration / steps
    out = np.zeros((steps + 1, 6))
    try:
        with captured_native_output():
            for k in range(1, steps + 1):
                if ops.analyze(1, dt) != 0:
                    raise FEAnalysisError(f"the FE transient analysis failed at step {k} of {steps}")
                out[k] = ops.nodeDisp(master)
    except FEAnalysisError:
        ops.wipe()
        raise
    except Exception as exc:  # OpenSees raises plain RuntimeErrors
        ops.wipe()
        raise FEAnalysisError(f"the FE transient analysis failed: {exc}") from exc
    ops.wipe()
    return out


def exact_transient(
    cfg: Configuration,
    force: ArrayLike,
    frequency: float,
    times: ArrayLike,
    leg_damping: ArrayLike | None = None,
    payload: Payload | None = None,
) -> Array:
    """The exact response from rest of the analytic model (legs massless) at ``times`` [s] (T x 6 [m, rad]; module docstring)."""
    response = frequency_response(cfg, [frequency], leg_damping, payload, leg_inertia=False)
    m, k, c = np.asarray(response.mass), np.asarray(response.stiffness), np.asarray(response.damping)
    inverse = np.linalg.inv(m)
    a = np.block([[np.zeros((6, 6)), np.eye(6)], [-inverse @ k, -inverse @ c]])
    b = np.concatenate([np.zeros(6), inverse @ np.asarray(force, dtype=np.float64)])
    omega = 2.0 * np.pi * frequency
    amplitude = np.linalg.solve(1j * omega * np.eye(12) - a, b)  # x_p(t) = Im(amplitude e^{j w t})
    t = np.asarray(times, dtype=np.float64)
    particular = np.imag(amplitude[None, :] * np.exp(1j * omega * t)[:, None])
    start = -particular[0]
    step = _exponential(a, t[1] - t[0]) if t.size > 1 else np.eye(12)
    homogeneous = np.empty((t.size, 12))
    state = start
    for i in range(t.size):  # e^{A t_i} (x(0) - x_p(0)) by repeated steps of the uniform grid
        homogeneous[i] = state
        state = step @ state
    return np.asarray((particular + homogeneous)[:, :6], dtype=np.float64)


def _exponential(a: Array, dt: float) -> Array:
    """e^{A dt} by A's eigenvectors (a damped structure's A has distinct eigenvalues, conjugate pairs)."""
    values, vectors = np.linalg.eig(a)
    return np.asarray(np.real(vectors @ np.diag(np.exp(values * dt)) @ np.linalg.inv(vectors)), dtype=np.float64)


@dataclass(frozen=True)
class TransientComparison:
    """OpenSees's Newmark against the exact response at P, for each step count.

    Attributes:
        steps: the step counts (each halving dt).
        errors: max over time of |q_FE - q| / max |q| (translations), one per step count.

    """

    steps: tuple[int, ...]
    errors: tuple[float, ...]

    @property
    def ratios(self) -> tuple[float, ...]:
        """Each error over the next (4 for a second-order integrator)."""
        return tuple(a / b for a, b in zip(self.errors, self.errors[1:], strict=False))

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return {"steps": list(self.steps), "errors": list(self.errors), "ratios": list(self.ratios)}


def compare_transient(
    cfg: Configuration,
    force: ArrayLike,
    frequency: float,
    duration: float,
    steps: tuple[int, ...] = (200, 400, 800),
    leg_damping: ArrayLike | None = None,
    payload: Payload | None = None,
) -> TransientComparison:
    """The FE transient at each of ``steps`` over ``duration`` [s] against :func:`exact_transient`."""
    errors = []
    for n in steps:
        fe = fe_transient(cfg, force, frequency, duration, n, leg_damping, payload)
        exact = exact_transient(cfg, force, frequency, np.linspace(0.0, duration, n + 1), leg_damping, payload)
        scale = np.abs(exact[:, :3]).max()
        errors.append(float(np.abs(fe[:, :3] - exact[:, :3]).max() / scale))
    return TransientComparison(tuple(steps), tuple(errors))
