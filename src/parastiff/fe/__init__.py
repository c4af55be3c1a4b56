"""Independent finite-element cross-check of the analytic stiffness model (OpenSeesPy, extra ``[fe]``).

    >>> import parastiff
    >>> from parastiff import fe
    >>> cfg = parastiff.load("paper_6sps").at([0, 0, 0.43, 0, 0, 0])
    >>> check = fe.compare(cfg, [0, 0, -1, 0, 0, 0])          # analytic vs FE, rigid platform
    >>> check.max_error                                       # ~1e-15
    >>> fe.compare(cfg, [0, 0, -1, 0, 0, 0], fe.FEOptions(platform=fe.ShellPlatform(0.02)))

Modules: ``options`` (what the model holds), ``geometry`` (what it is built from),
``builder``/``limbs``/``platform`` (the OpenSees model), ``solve`` (run and read
back), ``compare`` (errors against the analytic model), ``paper`` (Table 2/3),
``report`` (the Table-3 layout). OpenSeesPy is imported on first use only.
"""

from __future__ import annotations

from .compare import Comparison, analytic_with_joint_compliance, compare, relative_errors
from .geometry import FEGeometry, LimbGeometry
from .options import ELEMENT_KINDS, FEOptions, FramePlatform, RigidPlatform, ShellPlatform
from .solve import FEAnalysisError, FEResult, solve, solve_geometry

__all__ = [
    "ELEMENT_KINDS",
    "Comparison",
    "FEAnalysisError",
    "FEGeometry",
    "FEOptions",
    "FEResult",
    "FramePlatform",
    "LimbGeometry",
    "RigidPlatform",
    "ShellPlatform",
    "analytic_with_joint_compliance",
    "compare",
    "relative_errors",
    "solve",
    "solve_geometry",
]
