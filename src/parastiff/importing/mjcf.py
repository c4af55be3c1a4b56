"""MuJoCo MJCF descriptions in URDF terms: the body tree as links and joints, ``connect`` and ``weld`` as closures.

The URDF's root link is the world body (``world``); every body directly under
``<worldbody>`` hangs from it, by a fixed joint when it has no joint of its own
(Pinocchio 4.1's MJCF reader keeps only the first of them). Each body is a link
of its name; a body without joints is fixed to its parent. Joints:

- ``hinge`` -> revolute, ``slide`` -> prismatic, about ``axis`` through ``pos``
  (body frame); several joints in one body are applied in order, with massless
  links ``<body>__<joint>`` between them (MuJoCo composes them the same way);
- ``ball`` -> three revolute joints ``<name>_x``, ``_y``, ``_z`` through ``pos``;
- ``free`` (or ``<freejoint>``) -> the URDF floating joint; its body is the platform.

A link's frame sits at its body's last hinge or ball ``pos`` (the joint's axis
passes through the link origin in URDF): a point p of the body frame is
p - pos in the link frame. Joint value 0 is MuJoCo's ``qpos0``, the configuration
the file is written in: a hinge or slide turns by its value minus ``ref``, and the
free joint starts at its body's pose. ``range`` (degrees unless
``<compiler angle="radian">``) becomes the URDF limits, shifted by ``ref``;
joints without limits get +-1e4.

Equality constraints (:mod:`.mjcf_closures`): ``connect`` -> spherical closure,
``weld`` -> fixed closure. Geoms become visuals (:mod:`.mjcf_visuals`); tendons,
actuators, sensors, contacts, cameras, lights and assets are left out, with a note.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from xml.etree.ElementTree import Element, SubElement

import numpy as np

from ..errors import ModelFormatError, ModelTopologyError
from .load import ForeignDescription
from .mjcf_closures import equality_closures
from .mjcf_document import Compiler, Defaults, Matrix, describe, origin_attributes, read_document, reals
from .mjcf_visuals import add_inertial, add_visual
from .urdf_tree import WIDE_LIMIT

WORLD = "world"
"""The URDF root link: MuJoCo's world body."""

JOINT_TYPES = ("hinge", "slide", "ball", "free")

IGNORED_SECTIONS = (
    "option",
    "size",
    "visual",
    "statistic",
    "asset",
    "contact",
    "tendon",
    "actuator",
    "sensor",
    "keyframe",
    "custom",
    "extension",
    "deformable",
)
"""Top-level sections that play no part in stiffness."""

LISTED = 6
"""At most this many names are listed in a note."""

REFUSED = ("replicate", "attach", "composite", "flexcomp")
"""Elements that generate bodies, which this reader does not expand."""


@dataclass
class Body:
    """A body as written into the URDF: its link, the body frame in the link frame, and its world pose at qpos0 (4x4)."""

    link: str
    offset: Matrix
    world: Matrix


def read(path: Path, package_dirs: tuple[str, ...] = ()) -> ForeignDescription:
    """Read an MJCF file (see the module docstring).

    Raises:
        ModelFormatError: unreadable XML, a value that does not parse, an unknown
            class, body, site or joint type, a body-generating element.
        ModelTopologyError: a free joint that cannot be the platform's.

    """
    source = str(path)
    root = read_document(path, package_dirs)
    tree = BodyTree(source, Compiler.of(root, source), Defaults.of(root, source), root.get("model") or path.stem)
    for worldbody in root.findall("worldbody"):
        tree.world(worldbody)
    closures, closure_notes = equality_closures(root, tree, source)
    ignored = [f"<{el.tag}>" for el in root if el.tag in IGNORED_SECTIONS]
    ignored += [f"{what} ({n})" for what, n in tree.ignored.items()]
    notes = tree.notes()
    if ignored:
        notes.append("ignored (no part in stiffness): " + ", ".join(dict.fromkeys(ignored)))
    return ForeignDescription(robot=tree.robot, closures=closures, platform=tree.platform, notes=tuple(notes + closure_notes))


class BodyTree:
    """The URDF tree of an MJCF body tree, built body by body."""

    def __init__(self, source: str, compiler: Compiler, defaults: Defaults, name: str) -> None:
        self.source, self.compiler, self.defaults = source, compiler, defaults
        self.robot = Element("robot", {"name": name})
        self.links: dict[str, Element] = {}
        self.joint_names: set[str] = set()
        self.bodies: dict[str, Body] = {}
        self.sites: dict[str, tuple[str, Matrix]] = {}
        self.platform: str | None = None
        self.ignored: dict[str, int] = {}
        self.balls: list[str] = []
        self.referenced: list[str] = []
        self.shifted: list[str] = []
        self.weighed: set[str] = set()
        self.grounded: set[str] = set()
        self.top_level = 0
        self._add_link(WORLD)
        self.bodies[WORLD] = Body(WORLD, np.eye(4), np.eye(4))

    def notes(self) -> list[str]:
        """One line per choice made in reading the tree."""
        out = []
        if self.top_level > 1:
            out.append(f"{self.top_level} bodies directly under <worldbody>: all kept, hung from the root link {WORLD!r}")
        if self.platform is not None:
            out.append(f"the free body {self.platform!r} is the platform; its free joint starts at the body's pose (qpos0)")
        if self.balls:
            out.append(f"ball joints read as three revolute joints about x, y, z: {', '.join(self.balls)}")
        if self.referenced:
            out.append(f"joint values counted from ref (qpos0 is the configuration written): {', '.join(self.referenced)}")
        if self.shifted:
            shown = ", ".join(self.shifted[:LISTED]) + (f" and {len(self.shifted) - LISTED} more" if len(self.shifted) > LISTED else "")
            out.append(
                f"{len(self.shifted)} link frames at their joint's pos (a point p of the body frame is p - pos in the link): {shown}"
            )
        moving = [b.link for name, b in self.bodies.items() if name != WORLD and b.link not in self.grounded]
        weightless = [link for link in moving if link not in self.weighed]
        if weightless:
            out.append(
                f"{len(weightless)} of the {len(moving)} moving bodies have no <inertial> and weigh nothing here "
                "(MuJoCo would infer their mass from their geoms; gravity and frequencies need it written)"
            )
        return out

    def world(self, worldbody: Element) -> None:
        """Read a ``<worldbody>``."""
        world = self.bodies[WORLD]
        for element, frame, childclass in self._items(worldbody, np.eye(4), "main"):
            if element.tag in ("joint", "freejoint"):
                raise ModelFormatError(f"{self.source}: {describe(element)} is directly in <worldbody>; the world body takes no joints")
            if element.tag == "body":
                self.top_level += 1
            self._child(element, world, frame, childclass)

    def _items(self, parent: Element, frame: Matrix, childclass: str):
        """The children of ``parent`` with ``<frame>`` elements flattened: (element, its frame in the body frame, childclass)."""
        for element in parent:
            if not isinstance(element.tag, str):
                continue
            if element.tag == "frame":
                inner = element.get("childclass", childclass)
                self.defaults.require(inner, f"{describe(element)} childclass")
                yield from self._items(element, frame @ self.compiler.frame(element.attrib, describe(element)), inner)
            else:
                yield element, frame, childclass

    def _child(self, element: Element, body: Body, frame: Matrix, childclass: str) -> None:
        tag = element.tag
        if tag == "body":
            self._body(element, body, frame, childclass)
        elif tag == "site":
            attributes = self.defaults.attributes(element, "site", childclass)
            name = element.get("name")
            if name:
                self.sites[name] = (body.link, body.offset @ frame @ self.compiler.frame(attributes, describe(element)))
        elif tag == "geom":
            attributes = self.defaults.attributes(element, "geom", childclass)
            link = self.links[body.link]
            if not add_visual(link, attributes, body.offset @ frame, self.compiler, describe(element), len(link.findall("visual"))):
                self._ignore(f"{attributes.get('type', 'sphere')} geoms")
        elif tag == "inertial":
            attributes = dict(element.attrib)
            add_inertial(self.links[body.link], attributes, body.offset @ frame, self.compiler, describe(element))
            self.weighed.add(body.link)
        elif tag in REFUSED:
            raise ModelFormatError(
                f"{self.source}: <{tag}> generates bodies, which this reader does not expand; expand it in MuJoCo first (save the model)"
            )
        elif tag not in ("joint", "freejoint"):
            self._ignore(f"<{tag}>")

    def _ignore(self, what: str) -> None:
        self.ignored[what] = self.ignored.get(what, 0) + 1

    def _body(self, element: Element, parent: Body, frame: Matrix, childclass: str) -> None:
        name = element.get("name") or f"body{len(self.bodies)}"
        if name in self.bodies:
            raise ModelFormatError(f"{self.source}: two bodies are called {name!r}" + (" (the world body's name)" if name == WORLD else ""))
        childclass = element.get("childclass", childclass)
        self.defaults.require(childclass, f"{describe(element)} childclass")
        local = frame @ self.compiler.frame(element.attrib, describe(element))
        items = list(self._items(element, np.eye(4), childclass))
        joints = [(el, f, c) for el, f, c in items if el.tag in ("joint", "freejoint")]
        placement = parent.offset @ local  # the body frame at qpos0 in the parent link's frame
        if not joints:
            self._add_link(name)
            self._add_joint(f"{name}_fixed", "fixed", parent.link, name, placement)
            offset = np.eye(4)
            if parent.link == WORLD or parent.link in self.grounded:
                self.grounded.add(name)  # welded to the world: its mass never moves
        else:
            offset = self._joints(name, joints, parent, placement)
        body = Body(name, offset, parent.world @ local)
        self.bodies[name] = body
        for child, child_frame, child_class in items:
            self._child(child, body, child_frame, child_class)

    def _joints(self, body: str, joints: list[tuple[Element, Matrix, str]], parent: Body, placement: Matrix) -> Matrix:
        """Write the joints of ``body`` in order; return the body frame in the last link's frame."""
        link = parent.link
        limits = (-WIDE_LIMIT, WIDE_LIMIT)
        for index, (element, frame, childclass) in enumerate(joints):
            attributes = {} if element.tag == "freejoint" else self.defaults.attributes(element, "joint", childclass)
            kind = "free" if element.tag == "freejoint" else attributes.get("type", "hinge")
            name = element.get("name") or f"{body}_joint{index + 1}"
            where = f'<joint name="{name}"> in body {body!r}'
            if kind not in JOINT_TYPES:
                raise ModelFormatError(
                    f"{self.source}: {where}: type {kind!r} is not a joint type; expected one of {', '.join(JOINT_TYPES)}"
                )
            if kind == "free":
                self._free(body, name, parent, len(joints), where)
                self._add_link(body)
                self._add_joint(name, "floating", link, body, placement)
                return np.eye(4)
            last = index == len(joints) - 1
            pos = frame[:3, :3] @ reals(attributes.get("pos", "0 0 0"), 3, self.source, f"{where} pos") + frame[:3, 3]
            if kind == "slide":
                child = body if last else f"{body}__{name}"
                self._add_link(child)
                self._add_joint(
                    name,
                    "prismatic",
                    link,
                    child,
                    placement,
                    self._axis(attributes, frame, where),
                    self._limits(attributes, False, where, name),
                )
                link, placement = child, np.eye(4)
                continue
            shift = np.eye(4)
            shift[:3, 3] = pos
            placement = placement @ shift
            if kind == "ball":
                self.balls.append(name)
                limits = (-WIDE_LIMIT, WIDE_LIMIT)  # a ball's range bounds its rotation angle, no single axis
                axes = [("x", np.eye(3)[0]), ("y", np.eye(3)[1]), ("z", np.eye(3)[2])]
                steps = [(f"{name}_{letter}", axis, f"{body}__{name}_{letter}") for letter, axis in axes]
            else:
                steps = [(name, self._axis(attributes, frame, where), f"{body}__{name}")]
                limits = self._limits(attributes, True, where, name)
            for step, (joint, axis, child) in enumerate(steps):
                child = body if last and step == len(steps) - 1 else child
                self._add_link(child)
                self._add_joint(joint, "revolute", link, child, placement, axis, limits)
                link, placement = child, np.eye(4)
            placement = np.eye(4)
            placement[:3, 3] = -pos
        if np.any(placement[:3, 3] != 0.0):
            self.shifted.append(body)
        return placement

    def _free(self, body: str, joint: str, parent: Body, count: int, where: str) -> None:
        if parent.link != WORLD:
            raise ModelTopologyError(f"{self.source}: {where}: a free joint must be in a body directly under <worldbody>")
        if count > 1:
            raise ModelTopologyError(f"{self.source}: {where}: a body with a free joint can have no other joint")
        if self.platform is not None:
            raise ModelTopologyError(
                f"{self.source}: two free bodies, {self.platform!r} and {body!r}: the platform is the one free body; fix the others to the world"
            )
        self.platform = body

    def _axis(self, attributes: dict[str, str], frame: Matrix, where: str) -> Matrix:
        axis = np.asarray(reals(attributes.get("axis", "0 0 1"), 3, self.source, f"{where} axis"))
        length = float(np.linalg.norm(axis))
        if length < 1e-14:
            raise ModelFormatError(f"{self.source}: {where} axis: a zero vector has no direction")
        return frame[:3, :3] @ (axis / length)

    def _limits(self, attributes: dict[str, str], angular: bool, where: str, name: str) -> tuple[float, float]:
        """The URDF limits of a hinge or slide: its range, shifted by ref; +-1e4 when it is not limited."""
        scale = self.compiler.angle if angular else float
        ref = scale(reals(attributes.get("ref", "0"), 1, self.source, f"{where} ref")[0])
        if ref != 0.0:
            self.referenced.append(name)
        limited = attributes.get("limited", "auto")
        if limited not in ("true", "false", "auto"):
            raise ModelFormatError(f'{self.source}: {where} limited="{limited}": expected "true", "false" or "auto"')
        if limited == "auto" and "range" in attributes and not self.compiler.autolimits:
            raise ModelFormatError(f'{self.source}: {where}: a range without limited="true" while <compiler autolimits="false">')
        if limited == "false" or (limited == "auto" and "range" not in attributes):
            return -WIDE_LIMIT, WIDE_LIMIT
        low, high = (scale(v) for v in reals(attributes.get("range", "0 0"), 2, self.source, f"{where} range"))
        if low > high:
            raise ModelFormatError(f"{self.source}: {where} range={attributes.get('range')!r}: the lower limit exceeds the upper")
        return low - ref, high - ref

    def _add_link(self, name: str) -> None:
        if name in self.links:
            raise ModelFormatError(f"{self.source}: the URDF link name {name!r} would be used twice (a body or a generated joint link)")
        self.links[name] = SubElement(self.robot, "link", {"name": name})

    def _add_joint(
        self,
        name: str,
        kind: str,
        parent: str,
        child: str,
        placement: Matrix,
        axis: Matrix | None = None,
        limits: tuple[float, float] | None = None,
    ) -> None:
        if name in self.joint_names:
            raise ModelFormatError(f"{self.source}: two joints are called {name!r}")
        self.joint_names.add(name)
        joint = SubElement(self.robot, "joint", {"name": name, "type": kind})
        SubElement(joint, "origin", origin_attributes(placement))
        SubElement(joint, "parent", {"link": parent})
        SubElement(joint, "child", {"link": child})
        if axis is not None:
            SubElement(joint, "axis", {"xyz": " ".join(f"{float(v) + 0.0:.17g}" for v in axis)})
        if limits is not None:
            SubElement(joint, "limit", {"lower": f"{limits[0]:.17g}", "upper": f"{limits[1]:.17g}", "effort": "0", "velocity": "0"})
