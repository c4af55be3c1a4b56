"""A mode shape as an animation: one period of the platform swinging along phi_r, exaggerated.

Frame k of ``frames`` is the pose reached by the twist a_k phi_r from the pose of the
analysis, a_k = c sin(2 pi k / frames): p_k = p + a_k dp, R_k = exp(a_k [dtheta]x) R.
The loops are closed at every frame (the legs follow exactly); c is chosen so that
the largest displacement of a platform joint centre, |dp + dtheta x b_i| c, is the
amplitude asked for, and reported, since a mode's own amplitude is arbitrary.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError
from ..spatial import matrix_to_rpy, rotation_vector_to_matrix
from .animation import Sweep, build_sweep
from .scene import SceneOptions

if TYPE_CHECKING:
    from ..kinematics import Configuration
    from ..modes.pose import ModesResult
    from .visual_model import VisualModel

DEFAULT_AMPLITUDE_FRACTION = 0.1
"""Default largest platform-joint displacement drawn, as a fraction of the mechanism's characteristic length."""


@dataclass(frozen=True)
class ModeAnimation:
    """The frames of one mode and what they exaggerate.

    Attributes:
        sweep: the frames (closed-loop configurations, scenes).
        mode: the mode's number (1 = lowest).
        frequency: its frequency [Hz].
        motion: its dominant motion, named.
        factor: c, the multiple of the mass-normalised shape drawn [sqrt(kg)].
        amplitude: the largest platform-joint displacement drawn [m].

    """

    sweep: Sweep
    mode: int
    frequency: float
    motion: str
    factor: float
    amplitude: float

    def caption(self) -> str:
        """One line: which mode, and the exaggeration."""
        return (
            f"mode {self.mode}: {self.frequency:.6g} Hz ({self.motion}); shape drawn x {self.factor:.4g} "
            f"(largest platform joint displacement {1e3 * self.amplitude:.3g} mm; a mode's own amplitude is arbitrary)"
        )


def mode_factor(cfg: Configuration, shape: ArrayLike, amplitude: float) -> float:
    """C such that max_i |c (dp + dtheta x b_i)| = ``amplitude`` [m] for ``shape`` = (dp; dtheta)."""
    phi = np.asarray(shape, dtype=np.float64)
    arms = np.array([lk.platform_point for lk in cfg.limbs]) - np.asarray(cfg.reference_point)
    moves = phi[:3] + np.cross(phi[3:], arms)
    largest = float(np.linalg.norm(moves, axis=1).max())
    if not largest > 0.0:
        raise InvalidInputError("the mode shape does not move the platform joints")
    return amplitude / largest


def mode_poses(cfg: Configuration, shape: ArrayLike, factor: float, frames: int) -> NDArray[np.float64]:
    """The ``frames`` poses (frames x 6) of one period of ``factor`` sin(2 pi k / frames) ``shape`` about ``cfg``'s pose."""
    if frames < 4:
        raise InvalidInputError(f"--frames must be at least 4 for a mode's period, got {frames}")
    phi = np.asarray(shape, dtype=np.float64)
    rotation = cfg.pose.rotation
    position = np.asarray(cfg.reference_point)
    out = np.empty((frames, 6))
    for k in range(frames):
        a = factor * np.sin(2.0 * np.pi * k / frames)
        out[k, :3] = position + a * phi[:3]
        out[k, 3:] = matrix_to_rpy(rotation_vector_to_matrix(a * phi[3:]) @ rotation)
    return out


def build_mode_animation(
    cfg: Configuration,
    modes: ModesResult,
    mode: int,
    wrench: ArrayLike,
    options: SceneOptions | None = None,
    *,
    amplitude: float | None = None,
    frames: int = 30,
    fps: float = 10.0,
    visuals: VisualModel | None = None,
) -> ModeAnimation:
    """The animation of mode ``mode`` (1..6) of ``modes`` at ``cfg``; ``amplitude`` [m] the largest joint displacement drawn."""
    if not 1 <= mode <= 6:
        raise InvalidInputError(f"--mode must be 1 to 6 (modes numbered from the lowest frequency), got {mode}")
    mech = cfg.mechanism
    drawn = DEFAULT_AMPLITUDE_FRACTION * mech.characteristic_length if amplitude is None else float(amplitude)
    if not (np.isfinite(drawn) and drawn > 0.0):
        raise InvalidInputError(f"--mode-amplitude must be a positive length [m], got {amplitude!r}")
    shape = modes.modal.mode_shapes[mode - 1]
    factor = mode_factor(cfg, shape, drawn)
    poses = mode_poses(cfg, shape, factor, frames)
    sweep = build_sweep(mech, list(poses), wrench, options, fps=fps, visuals=visuals)
    return ModeAnimation(sweep, mode, float(modes.frequencies[mode - 1]), modes.modal.dominant_motions[mode - 1], factor, drawn)
