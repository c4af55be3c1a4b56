"""parastiff.viewer: a mechanism, its limb forces and its deflection in Meshcat.

    >>> import parastiff
    >>> from parastiff.viewer import show, ViewerSession
    >>> cfg = parastiff.load("paper_6sps").at([0, 0, 0.43, 0.349, 0.349, 0])
    >>> res = cfg.analyze([1, 1, -1, 1, 1, 1])
    >>> with ViewerSession() as session:            # a Meshcat server, stopped on exit
    ...     scene = show(cfg, res, viewer=session)   # prints nothing; session.url is the page
    ...     print(scene.legend())

Limbs are coloured red in tension and blue in compression (intensity by |f|); an
arrow at each limb's platform joint B shows the force the platform exerts on the
limb (away from it in tension, into it in compression), all at one scale [m/N];
the external force and moment (double head) act at the platform reference point;
a see-through ghost shows the platform deflected, magnified by a stated factor.

The scene is plain data (:func:`build_scene`); Meshcat is imported only to draw it
(``pip install parastiff[viewer]``). The core package never imports this one.
"""

from __future__ import annotations

from .animation import Sweep, build_sweep, interpolate_poses
from .api import close_default_session, default_session, show, show_sweep, static_html, write_static_html, write_static_sweep
from .arrows import Arrow, ArrowStyle
from .colors import COMPRESSION, TENSION, ForceColormap
from .scene import Scales, Scene, SceneObject, SceneOptions, build_scene
from .session import ViewerServerError, ViewerSession
from .visual_model import VisualModel

__all__ = [
    "Arrow",
    "ArrowStyle",
    "COMPRESSION",
    "ForceColormap",
    "Scales",
    "Scene",
    "SceneObject",
    "SceneOptions",
    "Sweep",
    "TENSION",
    "ViewerServerError",
    "ViewerSession",
    "VisualModel",
    "build_scene",
    "build_sweep",
    "close_default_session",
    "default_session",
    "interpolate_poses",
    "show",
    "show_sweep",
    "static_html",
    "write_static_html",
    "write_static_sweep",
]
