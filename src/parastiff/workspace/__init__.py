"""Stiffness over the workspace: grids, VWI maps and plots, design sweeps (local or Dask).

    >>> import parastiff
    >>> from parastiff.workspace import vwi_map, plot_map
    >>> mech = parastiff.load("paper_6sps")
    >>> m = vwi_map(mech, "xy", (-0.2, 0.2, -0.2, 0.2), steps=201, wrench=[0, 0, -1, 0, 0, 0])
    >>> m.best()                                      # (x [m], y [m], VWI [1/J])
    >>> plot_map(m, "vwi_xy.png")                     # needs parastiff[plot]

Modules: :mod:`.grid` (pose grids), :mod:`.maps` (VWI maps, .npz/.csv, all files of a map together),
:mod:`.plot` (PNG heatmaps), :mod:`.progress` (progress bar), :mod:`.designs`
(design variants of a template), :mod:`.tasks` (the unit of work of a sweep),
:mod:`.sweep` (worst/mean VWI per design), :mod:`.distributed` (Dask),
:mod:`.figure7` (the paper's Figure 7).
"""

from __future__ import annotations

from .designs import design_geometry, design_grid
from .grid import PLANES, UNITS, WorkspaceGrid, plane_grid
from .maps import WorkspaceMap, save_csv, save_map, save_npz, vwi_map
from .progress import ProgressBar
from .sweep import DesignResult, sweep_designs


def plot_map(*args, **kwargs):
    """Draw a map into a PNG; see :func:`parastiff.workspace.plot.plot_map` (needs matplotlib)."""
    from .plot import plot_map as _plot_map

    return _plot_map(*args, **kwargs)


__all__ = [
    "PLANES",
    "UNITS",
    "DesignResult",
    "ProgressBar",
    "WorkspaceGrid",
    "WorkspaceMap",
    "design_geometry",
    "design_grid",
    "plane_grid",
    "plot_map",
    "save_csv",
    "save_map",
    "save_npz",
    "sweep_designs",
    "vwi_map",
]
