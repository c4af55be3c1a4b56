"""The inspector's Meshcat scene: today's viewer scene plus the compliance ellipsoids, redrawn as the page moves.

The first drawing sends every object (:func:`parastiff.viewer.send.send_scene`);
later ones, whose objects have the same paths, send only transforms and colours
(:func:`~parastiff.viewer.send.update_scene`), which is what keeps a slider move
cheap. Arrows keep their objects at zero length (``keep_empty``), so the object
set of one mechanism never changes. The toggles hide whole folders of the scene
tree. Everything here runs on the server's one thread.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

from ..viewer.ellipsoids import PATH as ELLIPSOIDS
from ..viewer.ellipsoids import ellipsoid_objects
from ..viewer.scene import ROOT, Scene, SceneOptions, build_scene, joint_points
from ..viewer.send import camera_framing, send_scene, set_camera, set_visible, update_scene

if TYPE_CHECKING:
    from ..kinematics import Configuration
    from ..stiffness import StiffnessResult
    from ..viewer.session import ViewerSession
    from ..viewer.visual_model import VisualModel

TOGGLED = {
    "arrows": (f"{ROOT}/limb_forces", f"{ROOT}/wrench"),
    "ghost": (f"{ROOT}/ghost",),
    "ellipsoids": (ELLIPSOIDS,),
}
"""The scene-tree folders each toggle of the page shows or hides."""
CAMERA_POSITION = (0.75, 0.45, 0.75)
"""The camera in Meshcat's y-up frame [m]: farther than the viewer's own, as the page's scene pane is wide and low."""


class SceneDrawer:
    """Draws configurations in one Meshcat session, sending only what changed.

    Args:
        session: the running Meshcat server.
        visuals: the mechanism's visual model (made once).
        ellipsoid_factors: see :class:`~parastiff.inspector.service.Inspector`.

    """

    def __init__(self, session: ViewerSession, visuals: VisualModel, ellipsoid_factors: tuple[float, float]) -> None:
        self.session = session
        self.visuals = visuals
        self.ellipsoid_factors = ellipsoid_factors
        self.options = SceneOptions(keep_empty=True)
        self._paths: list[str] | None = None
        self._shown: dict[str, bool] = {}
        self.drawn = 0
        """How many drawings were sent (the page's scene is up to date when it has received them)."""
        self.legend = ""

    def scene(self, cfg: Configuration, result: StiffnessResult, ellipsoids: dict[str, Any]) -> Scene:
        """The viewer's scene of ``cfg`` under ``result`` with the two ellipsoids of the inspector's answer."""
        scene = build_scene(cfg, result, self.options, self.visuals)
        extra = ellipsoid_objects(
            cfg.reference_point,
            (ellipsoids["translation"]["semi_axes"], ellipsoids["translation"]["axes"]),
            (ellipsoids["rotation"]["semi_axes"], ellipsoids["rotation"]["axes"]),
            self.ellipsoid_factors,
        )
        return replace(scene, objects=scene.objects + extra)

    def draw(self, cfg: Configuration, result: StiffnessResult, ellipsoids: dict[str, Any], show: dict[str, bool]) -> Scene:
        """Draw (or move and recolour) the scene and apply the toggles; return the scene."""
        scene = self.scene(cfg, result, ellipsoids)
        vis = self.session.visualizer
        if scene.paths() != self._paths:
            send_scene(vis, scene)
            set_camera(vis, *camera_framing(joint_points(cfg), float(cfg.reference_point[2]), CAMERA_POSITION))
            self._paths, self._shown = scene.paths(), {}
        else:
            update_scene(vis, scene)
        for key, folders in TOGGLED.items():
            if self._shown.get(key) != show.get(key, True):
                for folder in folders:
                    set_visible(vis, folder, show.get(key, True))
                self._shown[key] = show.get(key, True)
        self.drawn += 1
        self.legend = scene.legend()
        return scene
