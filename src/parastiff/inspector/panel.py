"""The inspector's pose-and-wrench panel as notebook widgets (ipywidgets, the ``notebook`` extra), for those who never leave Jupyter.

``panel(mech)`` gives six pose sliders (x, y, z [m] about home; roll, pitch, yaw [rad]) and six
wrench fields (Fx, Fy, Fz [N], Mx, My, Mz [N m]) above the analysis the inspector shows: at every
change the pose is closed, K and D computed, and the result's tables (``StiffnessResult._repr_html_``)
replace the previous ones; an unreachable or singular pose shows its one-line reason instead. The
3-D scene (``Configuration.show``, offline) is drawn below when its box is ticked (it takes ~1 s).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import OptionalDependencyError, ParastiffError

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism

POSE_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")
WRENCH_NAMES = ("Fx [N]", "Fy [N]", "Fz [N]", "Mx [N m]", "My [N m]", "Mz [N m]")
TRAVEL = (0.1, 0.1, 0.1, 0.5, 0.5, 0.5)
"""Each pose slider's half-range about home [m, m, m, rad, rad, rad]."""


@dataclass
class Panel:
    """The widgets of :func:`panel` (``widget`` is what a cell shows) and what they analysed last.

    Attributes:
        widget: the whole panel (an ipywidgets VBox).
        pose_sliders, wrench_fields: the inputs, in pose and wrench order.
        tables: the HTML widget holding the result's tables (or the reason a pose fails).
        scene: the HTML widget holding the 3-D scene when asked for.
        result: the last StiffnessResult, or None when the last pose failed.

    """

    widget: Any
    pose_sliders: tuple[Any, ...]
    wrench_fields: tuple[Any, ...]
    tables: Any
    scene: Any
    show_scene: Any
    mechanism: Mechanism
    result: Any = None

    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        return self.widget._repr_mimebundle_(**kwargs)

    def pose(self) -> np.ndarray:
        """The sliders' pose [m, rad]."""
        return np.array([s.value for s in self.pose_sliders], dtype=np.float64)

    def wrench(self) -> np.ndarray:
        """The fields' wrench [N, N m]."""
        return np.array([f.value for f in self.wrench_fields], dtype=np.float64)

    def update(self, *_: Any) -> None:
        """Analyse the current pose and wrench and show it (called on every change)."""
        try:
            cfg = self.mechanism.at(self.pose())
            self.result = cfg.analyze(self.wrench())
        except ParastiffError as exc:
            self.result = None
            self.tables.value = f"<pre>{_escaped(str(exc).splitlines()[0])}</pre>"
            self.scene.value = ""
            return
        self.tables.value = self.result._repr_html_()
        self.scene.value = cfg.show(self.wrench(), height=420).html if self.show_scene.value else ""


def _escaped(text: str) -> str:
    import html

    return html.escape(text)


def panel(mech: Mechanism, wrench: ArrayLike = (0.0, 0.0, -1000.0, 0.0, 0.0, 0.0)) -> Panel:
    """The pose-and-wrench panel of ``mech`` (module docstring), first at home under ``wrench`` [N, N m].

    Raises:
        OptionalDependencyError: ipywidgets is not installed (``pip install parastiff[notebook]``).

    """
    try:
        import ipywidgets as widgets
    except ImportError as exc:
        raise OptionalDependencyError("the notebook panel needs ipywidgets: pip install parastiff[notebook]") from exc
    home = np.asarray(mech.home_pose.as_vector(), dtype=np.float64)
    sliders = tuple(
        widgets.FloatSlider(value=float(h), min=float(h - t), max=float(h + t), step=t / 100.0, description=name, readout_format=".4f",
                            continuous_update=False)
        for name, h, t in zip(POSE_NAMES, home, TRAVEL, strict=True)
    )  # fmt: skip
    load = np.asarray(wrench, dtype=np.float64)
    fields = tuple(widgets.FloatText(value=float(v), description=name) for name, v in zip(WRENCH_NAMES, load, strict=True))
    tables, scene = widgets.HTML(), widgets.HTML()
    show_scene = widgets.Checkbox(value=False, description="3-D scene")
    box = widgets.VBox([widgets.HBox([widgets.VBox(list(sliders)), widgets.VBox([*fields, show_scene])]), tables, scene])
    made = Panel(box, sliders, fields, tables, scene, show_scene, mech)
    for w in (*sliders, *fields, show_scene):
        w.observe(made.update, names="value")
    made.update()
    return made
