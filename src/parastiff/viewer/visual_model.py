"""The URDF's own visual geometry, placed at a closed-loop configuration; primitives where it is missing.

Pinocchio reads the ``<visual>`` elements (``pin.buildGeomFromUrdfString``) into a
geometry model; every object is sorted into the limb it moves with, the platform
or the fixed part, and turned into a plain :class:`Shape` (plain data, no
Pinocchio type) so that the viewer can build and inspect a scene without either
Pinocchio or Meshcat.

A missing mesh never stops the drawing. :mod:`.visual_reader` resolves every
``<mesh filename>`` (``package://`` through ``package_dirs``, ``ROS_PACKAGE_PATH``
and the folders above the URDF; ``file://`` and relative paths from the URDF's
folder) and leaves out the visuals whose mesh is not found or cannot be loaded,
with the C++ reader's output captured. Each owner (a limb, the platform, the base)
that lost a visual, has one the viewer cannot draw, or has none at all, is drawn
with the primitives of :mod:`.visual_primitives` besides what it kept. When
anything was missing, one :class:`~parastiff.errors.VisualGeometryWarning` says
what and how many (it is also kept in :attr:`VisualModel.warnings`).
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from ..errors import VisualGeometryWarning
from ..model.package_paths import PackageResolver
from .visual_parts import STAND_IN, UNIT_CONE, UNIT_CYLINDER, Z_TO_Y, Matrix, Shape, VisualPart
from .visual_primitives import StandIn, stand_in_placements, stand_ins
from .visual_reader import VisualGeometry, read_visual_geometry

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..kinematics.mechanism import Mechanism

__all__ = ["STAND_IN", "UNIT_CONE", "UNIT_CYLINDER", "Shape", "VisualModel", "VisualPart"]

MESH_SUFFIXES = (".stl", ".obj", ".dae")
"""Mesh files the viewer draws."""


def _quoted(text: str, limit: int = 80) -> str:
    return repr(text if len(text) <= limit else text[: limit - 3] + "...")


def _count(n: int, word: str, plural: str | None = None) -> str:
    return f"{n} {word if n == 1 else plural or word + 's'}"


class VisualModel:
    """The visual geometry of a mechanism, ready to be placed at configurations.

    Args:
        mechanism: the mechanism.
        package_dirs: folders searched first for the packages of ``package://``
            meshes (the CLI's ``--package-dir``).
        urdf_text: the URDF to read the visuals from (default: the file
            ``mechanism.source``); relative mesh paths are taken from the folder of
            ``mechanism.source`` either way.

    Attributes:
        parts: what is drawn: the URDF's visuals, then the stand-in primitives.
        stand_ins: the primitives and their placement rules.
        missing: (link, filename) of every visual whose mesh was not found.
        unreadable: (link, filename, reason) of every visual whose mesh file could
            not be loaded.
        skipped: names of the visuals of a kind the viewer cannot draw.
        warnings: the message of the :class:`~parastiff.errors.VisualGeometryWarning`
            emitted (empty when nothing was missing).
        native_output: what Pinocchio's URDF reader printed while reading.

    """

    def __init__(self, mechanism: Mechanism, package_dirs: Iterable[str | os.PathLike[str]] = (), urdf_text: str | None = None) -> None:
        self.mechanism = mechanism
        source = str(mechanism.source)
        if urdf_text is None:
            urdf_text = mechanism.urdf_text
        base_dir = Path(source).parent if Path(source).is_file() else None
        resolver = PackageResolver(package_dirs, base_dir)
        if urdf_text is None and base_dir is None:
            read = VisualGeometry(pin.GeometryModel(), problem=f"no URDF file to read it from (source {_quoted(source)})")
        else:
            try:
                text = Path(source).read_text(encoding="utf-8") if urdf_text is None else urdf_text
            except (OSError, UnicodeDecodeError) as exc:
                read = VisualGeometry(pin.GeometryModel(), problem=f"cannot read {_quoted(source)} ({exc})")
            else:
                read = read_visual_geometry(mechanism.model, text, source, resolver)
        self.geometry_model = read.geometry_model
        self.missing = read.missing
        self.unreadable = read.unreadable
        self.native_output = read.native_output
        parts = [_part(mechanism, obj, k) for k, obj in enumerate(self.geometry_model.geometryObjects)]
        self.skipped = tuple(p.name for p in parts if p.shape.kind == "unsupported")
        kept = [p for p in parts if p.shape.kind != "unsupported"]
        owners = {limb.name for limb in mechanism.limbs} | {"platform", "fixed"}
        lost = {_link_owner(mechanism, item[0]) for item in (*self.missing, *self.unreadable)}
        lost |= {p.owner for p in parts if p.shape.kind == "unsupported"}
        bare = owners - {p.owner for p in kept}
        self.stand_ins: tuple[StandIn, ...] = stand_ins(mechanism, owners if read.problem else lost | bare)
        self.parts = tuple(kept) + tuple(item.part for item in self.stand_ins)
        message = self._message(read.problem)
        self.warnings: tuple[str, ...] = () if message is None else (message,)
        if message is not None:
            warnings.warn(message, VisualGeometryWarning, stacklevel=2)

    def _message(self, problem: str | None) -> str | None:
        """The one warning line (None when nothing was missing or unreadable)."""
        reasons = []
        if problem is not None:
            reasons.append(f"the visual geometry is not drawn: {problem}")
        if self.missing:
            names = list(dict.fromkeys(filename for _, filename in self.missing))
            shown = ", ".join(_quoted(n) for n in names[:2]) + (f" and {len(names) - 2} more" if len(names) > 2 else "")
            reasons.append(f"{_count(len(self.missing), 'mesh', 'meshes')} not found ({shown})")
        if self.unreadable:
            _, name, why = self.unreadable[0]
            more = f" and {len(self.unreadable) - 1} more" if len(self.unreadable) > 1 else ""
            reasons.append(f"{_count(len(self.unreadable), 'mesh', 'meshes')} unreadable ({_quoted(name)}: {why}{more})")
        if self.skipped:
            reasons.append(
                f"{_count(len(self.skipped), 'visual')} of a kind the viewer cannot draw (it draws primitives and {', '.join(MESH_SUFFIXES)} meshes)"
            )
        if not reasons:
            return None
        owners = {item.part.owner for item in self.stand_ins}
        limbs = [limb.name for limb in self.mechanism.limbs if limb.name in owners]
        what = ([f"limb {limbs[0]}"] if len(limbs) == 1 else [_count(len(limbs), "limb")]) if limbs else []
        what += [name for key, name in (("platform", "the platform"), ("fixed", "the base")) if key in owners]
        listed = ", ".join(what[:-1]) + " and " + what[-1] if len(what) > 1 else "".join(what)
        drawn = f"primitives drawn for {listed}" if what else "nothing drawn in their place"
        hint = any(f.startswith("package://") for _, f in self.missing)
        return f"{self.mechanism.name}: {'; '.join(reasons)}; {drawn}" + (
            "; --package-dir DIR (package_dirs in Python) adds a folder to look for packages in" if hint else ""
        )

    def placements(self, cfg: Configuration) -> dict[str, Matrix]:
        """4x4 placement [m] of every part's shape in the base frame at ``cfg``."""
        mech = self.mechanism
        model = mech.model
        data = model.createData()
        gdata = pin.GeometryData(self.geometry_model)
        pin.forwardKinematics(model, data, np.asarray(cfg.q))
        pin.updateGeometryPlacements(model, data, self.geometry_model, gdata)
        out = {p.name: gdata.oMg[p.index].homogeneous @ p.offset for p in self.parts if not p.stand_in}
        if self.stand_ins:
            platform = pin.updateFramePlacement(model, data, mech.platform_frame_id).homogeneous
            out.update(stand_in_placements(mech, self.stand_ins, platform))
        return out


def _owner(mechanism: Mechanism, link: str, joint_id: int) -> str:
    if link == mechanism.extension.platform.link:
        return "platform"
    for limb in mechanism.limbs:
        if joint_id in limb.joint_ids:
            return limb.name
    return "fixed"


def _link_owner(mechanism: Mechanism, link: str) -> str:
    """The owner of a URDF link (by its parent joint)."""
    model = mechanism.model
    joint = model.frames[model.getBodyId(link)].parentJoint if model.existBodyName(link) else 0
    return _owner(mechanism, link, int(joint))


def _part(mechanism: Mechanism, obj: Any, index: int) -> VisualPart:
    link = mechanism.model.frames[obj.parentFrame].name
    shape, offset = _shape(obj)
    color = tuple(float(c) for c in obj.meshColor)
    return VisualPart(obj.name, link, _owner(mechanism, link, int(obj.parentJoint)), shape, offset, color, index)  # type: ignore[arg-type]


def _shape(obj: Any) -> tuple[Shape, Matrix]:
    geom = obj.geometry
    kind = type(geom).__name__
    if kind == "Cylinder":
        h, r = 2.0 * float(geom.halfLength), float(geom.radius)
        return Shape("cylinder", (h, r, r)), Z_TO_Y
    if kind == "Cone":
        h, r = 2.0 * float(geom.halfLength), float(geom.radius)
        return Shape("cone", (h, r, 0.0)), Z_TO_Y
    if kind == "Box":
        return Shape("box", tuple(2.0 * float(x) for x in geom.halfSide)), np.eye(4)
    if kind == "Sphere":
        return Shape("sphere", (float(geom.radius),)), np.eye(4)
    if kind == "Capsule":  # drawn as its cylinder; the end caps are left out
        h, r = 2.0 * float(geom.halfLength), float(geom.radius)
        return Shape("cylinder", (h, r, r)), Z_TO_Y
    mesh = str(obj.meshPath)
    if mesh and Path(mesh).suffix.lower() in MESH_SUFFIXES and Path(mesh).is_file():
        return Shape("mesh", tuple(float(s) for s in obj.meshScale), mesh), np.eye(4)
    return Shape("unsupported", ()), np.eye(4)
