"""MJCF ``<equality>`` constraints as closures, with MuJoCo's meaning of their attributes.

- ``<connect body1 body2 anchor>``: spherical; ``anchor`` is the point in body1's
  frame, and body2's point is where it sits at qpos0 (left None: the assembly
  configuration, qpos0 unless the sidecar's [assembly] says otherwise);
- ``<connect site1 site2>``: spherical; the two sites' positions are the points;
- ``<weld body1 body2 relpose anchor>``: fixed; ``relpose`` (x y z qw qx qy qz) is
  the frame in body1 that coincides with body2's frame moved to ``anchor``
  (body2's point; 0 by default): with ``anchor`` 0, the pose of body2 in body1's
  frame. A ``relpose`` whose quaternion is all zeros (the default) means "as at
  qpos0": body2's offsets are left None and the assembly gives them;
- ``<weld site1 site2>``: fixed; the two site frames coincide;
- a weld with ``torquescale="0"`` holds no rotation (MuJoCo makes it a connect):
  spherical at the weld point.

body2 left out is the world. Inactive constraints (``active="false"``) and the
other kinds (joint, tendon, flex) are left out, with a note.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING
from xml.etree.ElementTree import Element

import numpy as np

from ..errors import ModelFormatError
from ..model.spec import ClosureSpec, Point
from ..spatial import matrix_to_rpy
from .mjcf_document import Matrix, describe, reals

if TYPE_CHECKING:
    from .mjcf import Body, BodyTree

LISTED = 12
"""At most this many known names are listed in a message."""


def equality_closures(root: Element, tree: BodyTree, source: str) -> tuple[tuple[ClosureSpec, ...], list[str]]:
    """The closures of every ``<connect>`` and ``<weld>`` of the file, and the notes on what was left out."""
    closures: list[ClosureSpec] = []
    inactive: list[str] = []
    other: dict[str, int] = {}
    index = 0
    for section in root.findall("equality"):
        for element in section:
            if not isinstance(element.tag, str):
                continue
            index += 1
            if element.tag not in ("connect", "weld"):
                other[element.tag] = other.get(element.tag, 0) + 1
                continue
            attributes = tree.defaults.attributes(element, "equality", "main")
            name = element.get("name") or f"{element.tag}{index}"
            where = describe(element) if element.get("name") else f"<{element.tag}> #{index} in <equality>"
            if attributes.get("active", "true") == "false":
                inactive.append(name)
                continue
            reader = _connect if element.tag == "connect" else _weld
            closures.append(reader(attributes, name, where, tree, source))
    names = [c.name for c in closures]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ModelFormatError(f"{source}: equality constraints share the names {', '.join(twice)}")
    notes = []
    if inactive:
        notes.append(f"inactive equality constraints left out: {', '.join(inactive)}")
    if other:
        notes.append("equality constraints other than connect and weld ignored: " + ", ".join(f"{n} <{t}>" for t, n in other.items()))
    return tuple(closures), notes


def _connect(attributes: dict[str, str], name: str, where: str, tree: BodyTree, source: str) -> ClosureSpec:
    if _by_sites(attributes, where, source):
        link1, frame1 = _site(attributes, "site1", where, tree, source)
        link2, frame2 = _site(attributes, "site2", where, tree, source)
        return ClosureSpec(name, "spherical", link1, _point(frame1[:3, 3]), link2, _point(frame2[:3, 3]), where=where)
    if "anchor" not in attributes:
        raise ModelFormatError(f"{source}: {where}: a connect by bodies needs anchor (the point in body1's frame)")
    body1 = _body(attributes, "body1", where, tree, source)
    body2 = _body(attributes, "body2", where, tree, source)
    anchor = body1.offset @ np.array([*reals(attributes["anchor"], 3, source, f"{where} anchor"), 1.0])
    return ClosureSpec(name, "spherical", body1.link, _point(anchor[:3]), body2.link, None, where=where)


def _weld(attributes: dict[str, str], name: str, where: str, tree: BodyTree, source: str) -> ClosureSpec:
    torquescale = reals(attributes.get("torquescale", "1"), 1, source, f"{where} torquescale")[0]
    kind = "spherical" if torquescale == 0.0 else "fixed"
    if _by_sites(attributes, where, source):
        link1, frame1 = _site(attributes, "site1", where, tree, source)
        link2, frame2 = _site(attributes, "site2", where, tree, source)
        return _closure(name, kind, link1, frame1, link2, frame2, where)
    body1 = _body(attributes, "body1", where, tree, source)
    body2 = _body(attributes, "body2", where, tree, source)
    relpose = reals(attributes.get("relpose", "0 1 0 0 0 0 0"), 7, source, f"{where} relpose")
    at_anchor = np.eye(4)
    at_anchor[:3, 3] = reals(attributes.get("anchor", "0 0 0"), 3, source, f"{where} anchor")
    if not any(relpose[3:]):  # as at qpos0: body1's point is the anchor's place there
        point1 = body1.offset @ np.linalg.solve(body1.world, body2.world @ at_anchor[:, 3])
        return ClosureSpec(name, kind, body1.link, _point(point1[:3]), body2.link, None, where=where)
    relative = tree.compiler.frame({"pos": " ".join(map(repr, relpose[:3])), "quat": " ".join(map(repr, relpose[3:]))}, f"{where} relpose")
    return _closure(name, kind, body1.link, body1.offset @ relative, body2.link, body2.offset @ at_anchor, where)


def _closure(name: str, kind: str, link1: str, frame1: Matrix, link2: str, frame2: Matrix, where: str) -> ClosureSpec:
    """A closure making ``frame1`` (in link1) and ``frame2`` (in link2) coincide; only their origins when spherical."""
    fixed = kind == "fixed"
    return ClosureSpec(
        name,
        kind,
        link1,
        _point(frame1[:3, 3]),
        link2,
        _point(frame2[:3, 3]),
        rpy1=_point(matrix_to_rpy(frame1[:3, :3])) if fixed else None,
        rpy2=_point(matrix_to_rpy(frame2[:3, :3])) if fixed else None,
        where=where,
    )


def _by_sites(attributes: dict[str, str], where: str, source: str) -> bool:
    sites: list[str] = [key for key in ("site1", "site2") if key in attributes]
    bodies: list[str] = [key for key in ("body1", "body2") if key in attributes]
    if sites and bodies:
        raise ModelFormatError(f"{source}: {where}: give body1 (and body2) or site1 and site2, not both ({', '.join(sites + bodies)})")
    if len(sites) == 1:
        raise ModelFormatError(f"{source}: {where}: {sites[0]} given without {'site2' if sites[0] == 'site1' else 'site1'}")
    if not sites and not bodies:
        raise ModelFormatError(f"{source}: {where}: names neither body1 nor site1 and site2")
    return bool(sites)


def _site(attributes: dict[str, str], key: str, where: str, tree: BodyTree, source: str) -> tuple[str, Matrix]:
    name = attributes[key]
    if name not in tree.sites:
        raise ModelFormatError(f"{source}: {where} {key} names site {name!r}, which is not in the file; sites: {_listed(tree.sites)}")
    return tree.sites[name]


def _body(attributes: dict[str, str], key: str, where: str, tree: BodyTree, source: str) -> Body:
    name = attributes.get(key, "world")
    if name not in tree.bodies:
        raise ModelFormatError(f"{source}: {where} {key} names body {name!r}, which is not in the file; bodies: {_listed(tree.bodies)}")
    return tree.bodies[name]


def _listed(names: Mapping[str, object]) -> str:
    shown = list(names)[:LISTED]
    return (", ".join(shown) or "none") + (f" and {len(names) - LISTED} more" if len(names) > LISTED else "")


def _point(values: Matrix) -> Point:
    x, y, z = (float(v) + 0.0 for v in values)
    return (x, y, z)
