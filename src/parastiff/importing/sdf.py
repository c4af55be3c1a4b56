"""Gazebo SDF descriptions in URDF terms: a spanning tree of the joint graph, and the loops it cuts as closures.

:func:`read` (registered for ``.sdf`` in :data:`~.load.FOREIGN_READERS`):

1. the file is read into links and joints placed in the world frame at its initial
   configuration (:mod:`.sdf_graph`: poses, frames, nested models, includes);
2. **base**: the link the one ``fixed`` joint from ``world`` holds; else, when
   joints start at ``world``, a new link ``world``; else the model's canonical
   link (its first link), taken as fixed;
3. **platform**: a link that is no joint's child but has joints (besides the
   base) is free: the one with the most joints goes on a URDF ``floating`` joint
   under the base. Else the platform is the link most loop joints attach to. A
   link with no joints at all goes on a floating joint of its own;
4. **tree**: breadth-first over the joints from the base, either way along a
   joint, entering the platform only once nothing else can be reached (so the legs
   reach it from the base and their loops close at it);
5. **loops**: each joint left out of the tree closes a loop. A ``ball`` one is a
   spherical closure at the joint's centre (link1 the end away from the platform,
   its point in link1's frame; the other end's point left to the assembly), a
   ``fixed`` one a weld. Any other is moved into the tree: it carries a massless
   copy ``<link>__cut_<joint>`` of its end on the platform side (else its child),
   welded to that link by a ``fixed`` closure whose offsets are left to the assembly;
6. **URDF**: every SDF link keeps its own frame. A ``universal``/``revolute2``
   joint becomes two revolute joints (``<joint>__axis1``, ``__axis2``), a ``ball``
   three about the joint frame's x, y, z (``<joint>__x``, ``__y``, ``__z``), with
   massless links between them; a joint whose frame is not its child's origin
   ends in a link ``<joint>__frame`` bolted to the child by ``<joint>__offset``.
   A joint walked from its child to its parent has its axis reversed, so that its
   coordinate and limits keep their meaning.

Lengths are metres and angles radians, as SDF writes them. Inertias, visuals,
collisions, sensors and plugins are not read (no part in stiffness).
"""

from __future__ import annotations

import re
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from xml.etree.ElementTree import Element, SubElement

import numpy as np

from ..errors import ModelFormatError
from ..model.spec import ClosureSpec, Point
from .load import ForeignDescription
from .sdf_graph import WORLD, AxisLimit, Matrix, SdfGraph, SdfJoint, read_sdf_graph
from .urdf_tree import WIDE_LIMIT

SAME_FRAME = 1e-12
"""Largest difference [m, or rotation-matrix entry] between a joint frame and its child's frame for them to be one."""


@dataclass(frozen=True)
class _Edge:
    """A joint of the URDF tree: ``joint`` from the URDF ``parent`` to the URDF ``child`` (reversed: from its SDF child)."""

    joint: SdfJoint
    parent: str
    child: str
    reversed: bool


def read(path: Path, package_dirs: tuple[str, ...] = ()) -> ForeignDescription:
    """Read the SDF file ``path`` into a URDF ``<robot>`` tree and its closures (see the module docstring).

    Raises:
        ModelFormatError: the file cannot be read as SDF (see :func:`.sdf_graph.read_sdf_graph`),
            or a joint joins a link to itself.

    """
    graph = read_sdf_graph(Path(path), package_dirs)
    source = str(path)
    for joint in graph.joints:
        if joint.parent == joint.child:
            raise ModelFormatError(f"{source}: joint {joint.name!r} joins link {joint.child!r} to itself")
    notes = list(graph.repairs)
    if graph.includes:
        notes.append("included " + ", ".join(f"{uri} ({file})" for uri, file in graph.includes))
    base, dropped, base_note = _base(graph)
    notes.append(base_note)
    joints = [j for j in graph.joints if j is not dropped]
    frames = dict(graph.links)
    frames.setdefault(WORLD, np.eye(4))
    links = list(graph.links) + ([WORLD] if base == WORLD else [])
    children = {j.child for j in joints}
    free = [link for link in links if link not in children and link != base]
    platform = _platform(links, joints, base, free)
    edges, floating, loops = _spanning_tree(links, joints, base, platform, free)
    rigid = _rigidly_attached(platform, edges)
    closures: list[ClosureSpec] = []
    for joint in loops:
        edge, closure = _loop(joint, rigid, frames)
        closures.append(closure)
        if edge is not None:  # the loop is cut at a copy of link2
            frames[edge.child] = frames[closure.link2]
            edges.append(edge)
    robot = _urdf(graph.name, links, edges, floating, base, frames, source)
    notes += _notes(platform, floating, edges, loops, closures, joints)
    return ForeignDescription(robot=robot, closures=tuple(closures), platform=platform, notes=tuple(notes))


def _base(graph: SdfGraph) -> tuple[str, SdfJoint | None, str]:
    """The base link, the joint it replaces (the one fixed joint from the world), and the note saying so."""
    to_world = [j for j in graph.joints if j.parent == WORLD]
    if len(to_world) == 1 and to_world[0].type == "fixed":
        joint = to_world[0]
        return joint.child, joint, f"base: {joint.child} (fixed to the world by joint {joint.name})"
    if to_world:
        if WORLD in graph.links:
            raise ModelFormatError(f"model {graph.name!r}: a link is called {WORLD!r}, the name SDF keeps for the world")
        return WORLD, None, f"base: a new link {WORLD!r} (joints {_names([j.name for j in to_world])} start at the world)"
    return graph.canonical, None, f"base: {graph.canonical} (the model's canonical link; no joint attaches it to the world), held fixed"


def _platform(links: list[str], joints: list[SdfJoint], base: str, free: list[str]) -> str | None:
    """The free link with the most joints (at least one), else the link most loop joints of a first spanning tree attach to."""
    degree = {link: sum(link in (j.parent, j.child) for j in joints) for link in free}
    if any(degree.values()):
        return max(free, key=lambda link: degree[link])
    _, _, loops = _spanning_tree(links, joints, base, None, [])
    counts: dict[str, int] = {}
    for joint in loops:
        for link in (joint.parent, joint.child):
            if link != base:
                counts[link] = counts.get(link, 0) + 1
    return max(counts, key=lambda link: counts[link]) if counts else None


def _spanning_tree(
    links: list[str], joints: list[SdfJoint], base: str, platform: str | None, free: list[str]
) -> tuple[list[_Edge], list[str], list[SdfJoint]]:
    """Breadth-first tree from the base (the platform entered last); the links put on floating joints; the joints left out."""
    adjacency: dict[str, list[int]] = {link: [] for link in links}
    for index, joint in enumerate(joints):
        adjacency.setdefault(joint.parent, []).append(index)
        adjacency.setdefault(joint.child, []).append(index)
    reached = {base: 0}
    used: set[int] = set()
    edges: list[_Edge] = []
    floating: list[str] = []
    queue = deque([base])

    def other(index: int, link: str) -> str:
        joint = joints[index]
        return joint.child if joint.parent == link else joint.parent

    def add(index: int, parent: str) -> None:
        joint = joints[index]
        child = other(index, parent)
        used.add(index)
        edges.append(_Edge(joint, parent, child, reversed=joint.parent != parent))
        reached[child] = len(reached)
        queue.append(child)

    def grow(blocked: str | None) -> None:
        while queue:
            link = queue.popleft()
            for index in adjacency[link]:
                ahead = other(index, link)
                if index not in used and ahead not in reached and ahead != blocked:
                    add(index, link)

    def float_(link: str) -> None:
        floating.append(link)
        reached[link] = len(reached)
        queue.append(link)

    grow(platform)
    if platform is not None and platform not in reached:
        if platform in free:
            float_(platform)
        else:
            into = [i for i in adjacency[platform] if i not in used and other(i, platform) in reached]
            if into:
                first = min(into, key=lambda i: (reached[other(i, platform)], i))
                add(first, other(first, platform))
            else:
                float_(platform)
        grow(None)
    for link in links:
        if link not in reached:
            float_(link)
            grow(None)
    loops = [joint for index, joint in enumerate(joints) if index not in used]
    return edges, floating, loops


def _rigidly_attached(platform: str | None, edges: list[_Edge]) -> set[str]:
    """The platform and every link bolted to it by fixed tree joints."""
    if platform is None:
        return set()
    group = {platform}
    changed = True
    while changed:
        changed = False
        for edge in edges:
            if edge.joint.type == "fixed" and (edge.parent in group) != (edge.child in group):
                group |= {edge.parent, edge.child}
                changed = True
    return group


def _loop(joint: SdfJoint, rigid: set[str], frames: dict[str, Matrix]) -> tuple[_Edge | None, ClosureSpec]:
    """A loop joint as a closure: spherical (ball), weld (fixed), or moved into the tree and its loop welded at a copy."""
    on_platform = joint.child if joint.child in rigid else joint.parent if joint.parent in rigid else None
    far = joint.child if on_platform is None else on_platform  # the end that is link2 (or that is cut)
    near = joint.parent if far == joint.child else joint.child
    where = f"SDF joint {joint.name!r}"
    if joint.type in ("ball", "fixed"):
        point = np.linalg.solve(frames[near], np.append(joint.frame[:3, 3], 1.0))[:3]
        kind = "spherical" if joint.type == "ball" else "fixed"
        return None, ClosureSpec(joint.name, kind, near, _point(point), far, None, where=where)
    copy = f"{far}__cut_{joint.name}"
    edge = _Edge(joint, near, copy, reversed=near == joint.child)
    return edge, ClosureSpec(joint.name, "fixed", copy, (0.0, 0.0, 0.0), far, None, where=where)


def _moving_axes(edge: _Edge) -> list[tuple[str, str, Matrix, AxisLimit]]:
    """(URDF name, type, world axis, limit) of the 1-DOF joints an SDF joint becomes, in the URDF parent-to-child order."""
    joint = edge.joint
    wide = AxisLimit(-WIDE_LIMIT, WIDE_LIMIT)
    if joint.type == "ball":
        out = [(f"{joint.name}__{letter}", "revolute", joint.frame[:3, k], wide) for k, letter in enumerate("xyz")]
    elif joint.type in ("universal", "revolute2"):
        out = [(f"{joint.name}__axis{k + 1}", "revolute", joint.axes[k], joint.limits[k]) for k in range(2)]
    elif joint.type == "continuous":
        out = [(joint.name, "revolute", joint.axes[0], wide)]
    else:
        out = [(joint.name, joint.type, joint.axes[0], joint.limits[0])]
    if edge.reversed:
        out = [(name, kind, -axis, limit) for name, kind, axis, limit in reversed(out)]
    return out


def _urdf(
    name: str, links: list[str], edges: list[_Edge], floating: list[str], base: str, frames: dict[str, Matrix], source: str
) -> Element:
    """The ``<robot>`` tree: a link per SDF link (and per copy and intermediate), a joint chain per tree edge."""
    robot = Element("robot", {"name": name})
    names: set[str] = set()
    joint_names: set[str] = set()

    def link(link_name: str) -> None:
        if link_name in names:
            raise ModelFormatError(f"{source}: the link name {link_name!r} parastiff makes for a split joint is taken")
        names.add(link_name)
        SubElement(robot, "link", {"name": link_name})

    def joint(joint_name: str, kind: str, parent: str, child: str, origin: Matrix) -> Element:
        if joint_name in joint_names:
            raise ModelFormatError(f"{source}: the joint name {joint_name!r} is used twice (or made by parastiff for a split joint)")
        joint_names.add(joint_name)
        el = SubElement(robot, "joint", {"name": joint_name, "type": kind})
        SubElement(el, "origin", {"xyz": _format(origin[:3, 3]), "rpy": _format(_rpy(origin[:3, :3]))})
        SubElement(el, "parent", {"link": parent})
        SubElement(el, "child", {"link": child})
        return el

    for link_name in links:
        link(link_name)
    for platform in floating:
        joint(f"{platform}__floating", "floating", base, platform, _relative(frames[base], frames[platform]))
    for edge in edges:
        if edge.child not in names:
            link(edge.child)
        if edge.joint.type == "fixed":
            joint(edge.joint.name, "fixed", edge.parent, edge.child, _relative(frames[edge.parent], frames[edge.child]))
            continue
        at = edge.joint.frame
        offset = _relative(at, frames[edge.child])
        direct = bool(np.allclose(offset, np.eye(4), rtol=0.0, atol=SAME_FRAME))
        current, current_frame = edge.parent, frames[edge.parent]
        moving = _moving_axes(edge)
        for k, (joint_name, kind, axis, limit) in enumerate(moving):
            last = k == len(moving) - 1
            if last and direct:
                following = edge.child
            else:
                following = f"{edge.joint.name}__frame" if last else f"{edge.joint.name}__link{k + 1}"
                link(following)
            el = joint(joint_name, kind, current, following, _relative(current_frame, at))
            SubElement(el, "axis", {"xyz": _format(at[:3, :3].T @ axis)})
            lower = limit.lower if limit.lower is not None else -WIDE_LIMIT
            upper = limit.upper if limit.upper is not None else WIDE_LIMIT
            effort = limit.effort if limit.effort is not None and limit.effort >= 0 else 0.0
            velocity = limit.velocity if limit.velocity is not None and limit.velocity >= 0 else 0.0
            SubElement(
                el,
                "limit",
                {"lower": f"{lower:.17g}", "upper": f"{upper:.17g}", "effort": f"{effort:.17g}", "velocity": f"{velocity:.17g}"},
            )
            if limit.damping is not None and limit.damping > 0.0:  # viscous damping [N s/m, N m s/rad]: URDF's <dynamics>
                SubElement(el, "dynamics", {"damping": f"{limit.damping:.17g}"})
            current, current_frame = following, at
        if not direct:
            joint(f"{edge.joint.name}__offset", "fixed", current, edge.child, offset)
    return robot


def _notes(
    platform: str | None,
    floating: list[str],
    edges: list[_Edge],
    loops: list[SdfJoint],
    closures: list[ClosureSpec],
    joints: list[SdfJoint],
) -> list[str]:
    """One line per kind of choice made in reading the graph."""
    notes = []
    if platform is not None and platform in floating:
        notes.append(f"platform: {platform} (no joint's child), on a floating joint {platform}__floating under the base")
    elif platform is not None:
        carrier = next(e.joint.name for e in edges if e.child == platform)
        notes.append(
            f"platform: {platform} (the link most loop joints attach to), carried in the tree by joint {carrier} (give its limb carries_platform = true)"
        )
    others = [link for link in floating if link != platform]
    if others:
        notes.append(f"links {_names(others)} are attached to nothing: put on floating joints under the base")
    balls = [j.name for j in loops if j.type == "ball"]
    if balls:
        notes.append(f"loop joints {_names(balls)} read as spherical closures")
    welds = [j.name for j in loops if j.type == "fixed"]
    if welds:
        notes.append(f"fixed loop joints {_names(welds)} read as welds")
    moved = [j for j in loops if j.type not in ("ball", "fixed")]
    if moved:
        moved_kinds = sorted({j.type for j in moved})
        copies = [c.link1 for c in closures if c.name in {j.name for j in moved}]
        notes.append(
            f"the {'/'.join(moved_kinds)} loop joints {_names([j.name for j in moved])} moved into the tree, "
            f"their loops cut at welds of massless copies {_names(copies)}"
        )
    tree = [e.joint for e in edges]
    splits: tuple[tuple[tuple[str, ...], str], ...] = (
        (("ball",), "three revolute joints about the joint frame's x, y, z"),
        (("universal", "revolute2"), "two revolute joints"),
    )
    for kinds, what in splits:
        split = [j.name for j in tree if j.type in kinds]
        if split:
            notes.append(f"{'/'.join(kinds)} joints {_names(split)} in the tree read as {what}")
    continuous = [j.name for j in joints if j.type == "continuous"]
    if continuous:
        notes.append(f"continuous joints {_names(continuous)} read as revolute")
    for what in sorted({note for j in joints for note in j.notes}):
        notes.append(f"joints {_names([j.name for j in joints if what in j.notes])}: {what}")
    return notes


def _names(names: list[str]) -> str:
    """Names for a note: ``leg{1..6}_ball`` for names that differ in one consecutive number, at most four items."""
    groups: dict[tuple[str, str], list[tuple[int, str]]] = {}
    for name in names:
        match = re.fullmatch(r"(.*?)(\d+)(\D*)", name)
        key = (match.group(1), match.group(3)) if match else (name, "")
        groups.setdefault(key, []).append((int(match.group(2)) if match else -1, name))
    items = []
    for (prefix, suffix), members in groups.items():
        numbers = sorted(n for n, _ in members)
        if len(members) > 1 and numbers == list(range(numbers[0], numbers[0] + len(numbers))):
            items.append(f"{prefix}{{{numbers[0]}..{numbers[-1]}}}{suffix}")
        else:
            items += [name for _, name in members]
    if len(items) <= 4:
        return ", ".join(items)
    return f"{', '.join(items[:3])} and {len(items) - 3} more"


def _relative(frame: Matrix, other: Matrix) -> Matrix:
    """The pose of ``other`` in ``frame`` (both 4x4 in one frame)."""
    return np.asarray(np.linalg.solve(frame, other), dtype=np.float64)


def _rpy(rotation: Matrix) -> Matrix:
    """URDF roll-pitch-yaw [rad] with Rz(yaw) Ry(pitch) Rx(roll) = rotation, accurate at and near pitch = +-pi/2.

    yaw = atan2(r10, r00) (0 when both vanish); then Rz(-yaw) rotation = Ry(pitch) Rx(roll),
    whose entries give pitch and roll without dividing by cos(pitch).
    """
    yaw = float(np.arctan2(rotation[1, 0], rotation[0, 0])) if np.hypot(rotation[0, 0], rotation[1, 0]) > 1e-15 else 0.0
    c, s = np.cos(yaw), np.sin(yaw)
    rest = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]) @ rotation
    pitch = np.arctan2(-rest[2, 0], rest[0, 0])
    roll = np.arctan2(-rest[1, 2], rest[1, 1])
    return np.array([roll, pitch, yaw], dtype=np.float64) + 0.0


def _point(values: Matrix) -> Point:
    return (float(values[0]), float(values[1]), float(values[2]))


def _format(values: Matrix) -> str:
    return " ".join(f"{float(v):.17g}" for v in values)
