"""The viewer's Python API: draw an analysis in a running Meshcat, or into one HTML file (through :mod:`.send`)."""

from __future__ import annotations

import html
import os
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..files import write_text
from .animation import Sweep
from .scene import Scene, SceneOptions, build_scene, joint_points
from .send import camera_framing, send_scene, send_sweep, set_camera, static_page
from .session import ViewerSession

if TYPE_CHECKING:
    from ..kinematics import Configuration
    from ..stiffness import StiffnessResult
    from .visual_model import VisualModel

_DEFAULT_SESSION: ViewerSession | None = None


def default_session() -> ViewerSession:
    """The session :func:`show` uses when given no viewer: started on first use, reused after.

    It is stopped when the interpreter exits (or by :func:`close_default_session`).
    """
    global _DEFAULT_SESSION
    if _DEFAULT_SESSION is None or not _DEFAULT_SESSION.running:
        _DEFAULT_SESSION = ViewerSession()
    return _DEFAULT_SESSION


def close_default_session() -> None:
    """Stop the server of :func:`default_session`, if one runs."""
    global _DEFAULT_SESSION
    if _DEFAULT_SESSION is not None:
        _DEFAULT_SESSION.close()
        _DEFAULT_SESSION = None


def _visualizer(viewer: Any) -> Any:
    if viewer is None:
        return default_session().visualizer
    if isinstance(viewer, ViewerSession):
        return viewer.visualizer
    return viewer  # a meshcat.Visualizer (or a sub-tree of one)


def show(
    cfg: Configuration,
    result: StiffnessResult,
    viewer: Any = None,
    options: SceneOptions | None = None,
    *,
    visuals: VisualModel | None = None,
    package_dirs: Iterable[str | os.PathLike[str]] = (),
) -> Scene:
    """Draw ``cfg`` under the load analysed in ``result`` and return the scene drawn.

    The previous parastiff scene in that viewer is replaced. In a notebook,
    ``default_session().visualizer.jupyter_cell()`` embeds the page.

    Args:
        cfg: the closed-loop configuration.
        result: ``cfg.analyze(wrench)``.
        viewer: a :class:`ViewerSession`, a ``meshcat.Visualizer`` already running
            (e.g. in a notebook), or None for a server started on the first call
            and reused by the next ones (its URL: ``default_session().url``).
        options: scales and switches (:class:`SceneOptions`).
        visuals: the mechanism's visual model (made from its URDF when None).
        package_dirs: folders searched first for the packages of ``package://``
            meshes when ``visuals`` is None; a mesh not found is drawn as primitives
            (:class:`~parastiff.viewer.VisualModel`).

    """
    scene = build_scene(cfg, result, options, visuals, package_dirs=package_dirs)
    vis = _visualizer(viewer)
    send_scene(vis, scene)
    set_camera(vis, *camera_framing(joint_points(cfg), float(cfg.reference_point[2])))
    return scene


def show_sweep(sweep: Sweep, viewer: Any = None, play: bool = True, repetitions: int = 1) -> None:
    """Draw the animation of ``sweep`` (see :func:`parastiff.viewer.build_sweep`) in a viewer as :func:`show` does."""
    vis = _visualizer(viewer)
    send_sweep(vis, sweep, play=play, repetitions=repetitions)
    first = sweep.configurations[0]
    set_camera(vis, *camera_framing(joint_points(first), float(first.reference_point[2])))


def static_html(viewer: Any, legend: str | None = None) -> str:
    """The viewer's current scene as one self-contained HTML page, with ``legend`` shown over it."""
    page = static_page(_visualizer(viewer))
    if legend:
        caption = (
            '<div id="parastiff-legend" style="position:fixed;left:8px;bottom:8px;z-index:10;max-width:70%;'
            'font:13px sans-serif;background:rgba(255,255,255,0.85);padding:4px 8px;border-radius:4px">'
            f"{html.escape(legend)}</div>"
        )
        page = page.replace("</body>", caption + "</body>", 1) if "</body>" in page else page + caption
    return page


def write_static_html(
    path: str | Path,
    cfg: Configuration,
    result: StiffnessResult,
    options: SceneOptions | None = None,
    *,
    visuals: VisualModel | None = None,
    package_dirs: Iterable[str | os.PathLike[str]] = (),
) -> Scene:
    """Write the scene of ``cfg`` under ``result`` to ``path`` as one HTML file (no network needed to view it).

    A Meshcat server runs for the time it takes to build the page. The file is
    written whole or not at all. ``visuals`` and ``package_dirs`` as in :func:`show`.
    """
    with ViewerSession() as session:
        scene = show(cfg, result, viewer=session, options=options, visuals=visuals, package_dirs=package_dirs)
        page = static_html(session, legend=scene.legend())
    write_text(path, page)
    return scene


def write_static_sweep(path: str | Path, sweep: Sweep, repetitions: int = 1, caption: str | None = None) -> None:
    """Write the animation of ``sweep`` to ``path`` as one HTML file (written whole or not at all).

    ``repetitions``: how many times the page plays it; ``caption``: a line put before the legend.
    """
    with ViewerSession() as session:
        show_sweep(sweep, viewer=session, repetitions=repetitions)
        legend = sweep.scenes[0].legend() + f"; {len(sweep.scenes)} frames at {sweep.fps:g} fps"
        page = static_html(session, legend=legend if caption is None else f"{caption}; {legend}")
    write_text(path, page)
