"""A configuration in a notebook: its 3-D scene embedded in the cell's output, offline, or Meshcat's live cell.

:func:`notebook_view` draws the configuration (under ``wrench``: the limbs coloured by tension
and compression, the force arrows; unloaded without one) on a Meshcat server that runs for the
time it takes, and embeds the static page it gives (Meshcat's ``static_html``: the scene and the
three.js viewer, no network) in an ``<iframe srcdoc>``. The output is plain HTML: a notebook
saved with it shows the scene again with no server and no parastiff. ``live=True`` draws into the
default session's server instead and returns Meshcat's own notebook cell (an iframe on that
server: interactive, and blank once the server stops).

``Configuration.show`` and ``Configuration._repr_html_`` call this module (they are wired by the
package's ``__init__``, as the kinematics below cannot import the viewer above it).
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from numpy.typing import ArrayLike

from .api import default_session, show, static_html
from .session import ViewerSession

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from .scene import SceneOptions

HEIGHT = 480
"""The embedded scene's height [px] (its width: the cell's)."""


@dataclass(frozen=True)
class NotebookView:
    """A scene for a notebook cell: ``html`` is what the cell shows (``_repr_html_``).

    Attributes:
        html: an ``<iframe>`` holding the static page (offline), or Meshcat's live cell.
        page: the static page itself (a whole HTML document), or "" for a live view.
        legend: the scene's legend (the load, the scales).

    """

    html: str
    page: str
    legend: str

    def _repr_html_(self) -> str:
        return self.html

    def save(self, path: Any) -> Any:
        """Write the static page to ``path`` (whole or not at all); returns the path."""
        from ..files import write_text

        if not self.page:
            raise ValueError("a live view has no page of its own: use live=False")
        write_text(path, self.page)
        return path


def notebook_view(
    cfg: Configuration, wrench: ArrayLike | None = None, live: bool = False, options: SceneOptions | None = None, height: int = HEIGHT
) -> NotebookView:
    """The scene of ``cfg`` under ``wrench`` [N, N m] (None: unloaded) for a notebook cell (module docstring)."""
    result = cfg.analyze([0.0] * 6 if wrench is None else wrench)
    if live:
        session = default_session()
        scene = show(cfg, result, viewer=session, options=options)
        return NotebookView(str(session.visualizer.jupyter_cell(height=height)._repr_html_()), "", scene.legend())
    with ViewerSession() as session:
        scene = show(cfg, result, viewer=session, options=options)
        page = static_html(session, legend=scene.legend())
    frame = (
        f'<iframe srcdoc="{html.escape(page, quote=True)}" style="width:100%;height:{int(height)}px;border:0" '
        f'title="{html.escape(scene.legend(), quote=True)}"></iframe>'
    )
    return NotebookView(frame, page, scene.legend())


def configuration_html(cfg: Configuration) -> str | None:
    """``cfg``'s unloaded scene as the cell's HTML; None where the viewer cannot run (meshcat missing), so the plain repr shows."""
    try:
        return notebook_view(cfg).html
    except ImportError:
        return None
