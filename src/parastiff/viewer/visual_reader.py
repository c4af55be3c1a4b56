"""Reading a URDF's ``<visual>`` geometry with Pinocchio, whatever meshes are missing.

``pin.buildGeomFromUrdfString`` fails as a whole on a single mesh it cannot find
or load. So, before it runs, every visual ``<mesh filename>`` is resolved with a
:class:`~parastiff.model.package_paths.PackageResolver` and rewritten as the absolute
path of its file, and the ``<visual>`` elements whose mesh does not resolve are
left out; a mesh that exists but cannot be loaded (named in Pinocchio's error) is
left out too and the reading tried again. What the C++ reader prints meanwhile is
captured (:mod:`parastiff.model.native_output`), never shown.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pinocchio as pin

from ..errors import ModelFormatError
from ..model import parse_urdf_xml
from ..model.native_output import captured_native_output, native_error_summary
from ..model.package_paths import PackageResolver

__all__ = ["VisualGeometry", "read_visual_geometry", "resolve_meshes"]

REASON_LIMIT = 120
"""Characters kept of Pinocchio's reason for failing."""
_UNLOADABLE = re.compile(r"Could not load resource (.+?)\s*$", re.MULTILINE)
_NOISE = re.compile(r"^(From file|in function|at line|Hint):")


@dataclass(frozen=True)
class VisualGeometry:
    """What :func:`read_visual_geometry` read.

    Attributes:
        geometry_model: Pinocchio's visual geometry model (empty when ``problem``).
        missing: (link, filename as written) of every visual whose mesh was not found.
        unreadable: (link, filename as written, reason) of every visual whose mesh
            file exists but could not be loaded.
        native_output: what the C++ reader printed.
        problem: why no visual geometry could be read at all, or None.

    """

    geometry_model: Any
    missing: tuple[tuple[str, str], ...] = ()
    unreadable: tuple[tuple[str, str, str], ...] = ()
    native_output: str = ""
    problem: str | None = None


def resolve_meshes(
    text: str, resolver: PackageResolver, source: str, drop: frozenset[str] = frozenset()
) -> tuple[str, list[tuple[str, str]], list[tuple[str, str, str]]]:
    """The URDF ``text`` with every visual mesh resolved, and the visuals left out.

    Args:
        text: the URDF.
        resolver: finds the files of ``package://``, ``file://`` and relative names.
        source: the file's name, for error messages.
        drop: absolute paths of mesh files to leave out although they exist.

    Returns:
        (the URDF text with each ``<visual>`` mesh filename replaced by the absolute
        path of its file, without the ``<visual>`` elements whose mesh does not
        resolve or is in ``drop``; (link, filename) of each visual not found;
        (link, filename, absolute path) of each visual dropped). The text is
        returned unchanged when it has no visual mesh.

    Raises:
        ModelFormatError: ``text`` is not a readable URDF.

    """
    if "<mesh" not in text:  # nothing to resolve: spare the parse
        return text, [], []
    robot = parse_urdf_xml(text, source)
    missing: list[tuple[str, str]] = []
    dropped: list[tuple[str, str, str]] = []
    changed = False
    for link in robot.findall("link"):
        for visual in link.findall("visual"):
            mesh = visual.find("geometry/mesh")
            if mesh is None:
                continue
            changed = True
            filename = mesh.get("filename", "")
            path = resolver.resolve(filename)
            if path is None or str(path) in drop:
                link.remove(visual)
                if path is None:
                    missing.append((link.get("name", ""), filename))
                else:
                    dropped.append((link.get("name", ""), filename, str(path)))
            else:
                mesh.set("filename", str(path))
    return (ET.tostring(robot, encoding="unicode") if changed else text), missing, dropped


def failure_reason(exc: BaseException) -> str:
    """One short line from a Pinocchio/coal exception (its ``message:`` lines, without file and line noise)."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip() and not _NOISE.match(line.strip())]
    lines = [re.sub(r"^message:\s*", "", line) for line in lines]
    informative = [line for line in lines if not line.startswith("Could not load resource")] or lines
    return native_error_summary("\n".join(f"error: {line}" for line in informative), limit=REASON_LIMIT) or type(exc).__name__


def read_visual_geometry(model: pin.Model, text: str, source: str, resolver: PackageResolver) -> VisualGeometry:
    """The visual geometry of the URDF ``text`` for ``model`` (see the module docstring); never raises for a mesh."""
    dirs = [str(d) for d in (*resolver.package_dirs, resolver.base_dir or Path.cwd())]
    drop: dict[str, str] = {}
    printed = ""
    while True:
        try:
            urdf, missing, dropped = resolve_meshes(text, resolver, source, frozenset(drop))
        except ModelFormatError as exc:
            return VisualGeometry(pin.GeometryModel(), problem=str(exc))
        with captured_native_output() as out:
            try:
                geometry = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.VISUAL, package_dirs=dirs)
                failure: BaseException | None = None
            except (RuntimeError, ValueError) as exc:
                failure = exc
        printed += out.text
        if failure is None:
            unreadable = tuple((link, name, drop[path]) for link, name, path in dropped)
            return VisualGeometry(geometry, tuple(missing), unreadable, printed)
        match = _UNLOADABLE.search(str(failure))
        path = match.group(1) if match else None
        if path is None or path in drop:  # not a mesh file, or one already left out: give up
            said = native_error_summary(printed)
            reason = f"Pinocchio cannot read it: {failure_reason(failure)}" + (f" ({said})" if said else "")
            return VisualGeometry(pin.GeometryModel(), tuple(missing), (), printed, reason)
        drop[path] = failure_reason(failure)
