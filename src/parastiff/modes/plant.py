"""What a controller designer needs besides G: transmissibility from base motion, the actuator plant and its state space.

With W = [w_1 ... w_n] (6 x n) the legs' wrenches of a unit actuator force (the line
wrenches of two-force legs) and the matrices of :mod:`.frf` (about P, base axes):

- **transmissibility**: the base moving as a rigid body by a small twist x_b (about P) with
  the platform free, every leg stretches by w_i^T (x - x_b), so
  (K - w^2 M + j w C) x = (K + j w C) x_b and T(w) = G(w) (K + j w C) (6 x 6; T(0) = I);
- **actuator plant**: a force u_i in every actuator (n), read by every leg's length sensor,
  dl = W^T x: P(w) = W^T G(w) W (n x n);
- **state space** of x = (q; q'), q the platform's displacement [m, rad]:
  A = [[0, I], [-M^-1 K, -M^-1 C]], B = [[0, 0], [M^-1 W, M^-1]] (inputs: the n actuator
  forces [N], then the external wrench [N, N m]), C = [[W^T, 0], [I, 0]] (outputs: the n
  leg stretches [m], then q), D = 0; ``C (j w I - A)^-1 B`` is P (its first n x n block)
  and G (its last 6 x 6 block).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from .frf import FrequencyResponse

Matrix = NDArray[np.float64]


def actuator_wrenches(cfg: Configuration) -> Matrix:
    """W (6 x n): every leg's wrench of a unit actuator force, in the mechanism's limb order.

    A leg that transmits several wrenches (flexure joints) is driven along its strut, the line
    A_i B_i (:func:`.frf.strut_lines`): its actuator in series with the strut.
    """
    from .frf import strut_lines

    n = len(cfg.mechanism.limbs)
    out = np.zeros((6, n))
    for limb_set in cfg.limb_sets:
        if limb_set.wrench_systems.shape[2] != 1:
            out[:, list(limb_set.indices)] = strut_lines(cfg, limb_set.indices).T
        else:
            out[:, list(limb_set.indices)] = limb_set.wrench_systems[:, :, 0].T
    return out


def transmissibility(response: FrequencyResponse) -> NDArray[np.complex128]:
    """T(w) = G(w) (K + j w C) (F x 6 x 6): the platform's motion per rigid base motion (module docstring)."""
    omega = 2.0 * np.pi * response.frequencies
    coupling = response.stiffness[None] + 1j * omega[:, None, None] * response.damping[None]
    return np.asarray(response.compliance @ coupling, dtype=np.complex128)


def actuator_plant(cfg: Configuration, response: FrequencyResponse) -> NDArray[np.complex128]:
    """P(w) = W^T G(w) W (F x n x n): the legs' stretches [m] per actuator force [N]."""
    w = actuator_wrenches(cfg)
    return np.asarray(w.T[None] @ response.compliance @ w[None], dtype=np.complex128)


@dataclass(frozen=True)
class StateSpace:
    """x' = A x + B u, y = C x + D u (module docstring); SI."""

    a: Matrix
    b: Matrix
    c: Matrix
    d: Matrix
    legs: int

    def response(self, frequencies: NDArray[np.float64]) -> NDArray[np.complex128]:
        """C (j w I - A)^-1 B + D at ``frequencies`` [Hz] (F x outputs x inputs)."""
        eye = np.eye(self.a.shape[0])
        out = [
            self.c @ np.linalg.solve(1j * 2.0 * np.pi * f * eye - self.a, self.b) + self.d
            for f in np.asarray(frequencies, dtype=np.float64)
        ]
        return np.asarray(out, dtype=np.complex128)

    def save(self, path: Path) -> Path:
        """Write A, B, C, D and the inputs' and outputs' names to ``path`` (.npz), whole or not at all."""
        import io

        from ..files import write_bytes

        buffer = io.BytesIO()
        names_in = [f"actuator_{i + 1}" for i in range(self.legs)] + ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
        names_out = [f"stretch_{i + 1}" for i in range(self.legs)] + ["x", "y", "z", "rx", "ry", "rz"]
        np.savez(buffer, A=self.a, B=self.b, C=self.c, D=self.d, inputs=np.array(names_in), outputs=np.array(names_out))
        return write_bytes(path, buffer.getvalue())

    def control(self) -> Any:
        """The same system as python-control's ``ss`` (extra: ``pip install control``)."""
        try:
            import control
        except ImportError:
            from ..errors import OptionalDependencyError

            raise OptionalDependencyError("python-control is not installed: pip install control") from None
        return control.ss(self.a, self.b, self.c, self.d)


def state_space(cfg: Configuration, response: FrequencyResponse) -> StateSpace:
    """The state space of the configuration with the response's K, M and C (module docstring)."""
    w = actuator_wrenches(cfg)
    n = w.shape[1]
    k, m, c = response.stiffness, response.mass, response.damping
    m_inv = np.linalg.inv(m)
    a = np.block([[np.zeros((6, 6)), np.eye(6)], [-m_inv @ k, -m_inv @ c]])
    b = np.block([[np.zeros((6, n)), np.zeros((6, 6))], [m_inv @ w, m_inv]])
    out = np.block([[w.T, np.zeros((n, 6))], [np.eye(6), np.zeros((6, 6))]])
    return StateSpace(a, b, out, np.zeros((n + 6, n + 6)), n)
