"""An SDF file read into a flat graph: every link and joint placed in the world frame at the file's initial configuration.

SDFormat 1.4 and later, as real files use it. Poses are ``x y z roll pitch yaw``
[m, rad] with R = Rz(yaw) Ry(pitch) Rx(roll) (1.9: ``degrees="true"`` and
``rotation_format="quat_xyzw"``), expressed in:

- ``relative_to`` when it is given (1.7+; ``frame`` in 1.5/1.6), a frame of the
  same model or, with ``::``, of a nested one;
- else the element's default frame: a model's (``//model/pose``, a nested model's,
  an ``<include>``'s) the parent model frame (the world for the top model); a
  link's the model frame; a ``<frame>``'s the frame it is attached to (default the
  model frame); a joint's the child link frame (every version).

A joint axis ``<xyz>`` is in the joint frame, except: in SDF 1.4 always in the
model frame; in 1.5/1.6 in the model frame with ``<use_parent_model_frame>``; in
1.7+ in the frame named by ``expressed_in``. A missing ``<xyz>`` is 0 0 1, as is a
missing ``<axis2>`` of a two-axis joint (SDFormat's defaults).

Nested ``<model>``s and ``<include>``s scope their names ``outer::inner``. An
``<include>``'s ``model://name`` is the folder ``name`` (holding model.config and
the SDF it names, or model.sdf) found in, in this order, ``package_dirs``, the
folders of ``GZ_SIM_RESOURCE_PATH``, ``IGN_GAZEBO_RESOURCE_PATH`` and
``GAZEBO_MODEL_PATH``, then the including file's folder and the one above it; a
plain path is taken from the including file's folder. Nothing is fetched over
the network. A ``<world>`` file is read when it holds one model (inline or
included, then read as that model). XML is parsed with defusedxml (no entities).
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlsplit
from xml.etree.ElementTree import Element

import numpy as np
from numpy.typing import NDArray

from ..errors import ModelFormatError
from ..model.xml_extension import parse_xml
from ..spatial import rpy_to_matrix
from .urdf_tree import _quaternion_matrix

WORLD = "world"
"""The world frame's name (a joint's parent ``world`` fixes its child)."""

JOINT_TYPES = ("revolute", "prismatic", "continuous", "ball", "universal", "revolute2", "fixed")
"""The SDF joint types read (``continuous`` as an unlimited revolute)."""

TWO_AXIS_TYPES = ("universal", "revolute2")

RESOURCE_PATH_VARIABLES = ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH")
"""Environment variables whose folders (os.pathsep separated) hold the models ``model://`` names."""

OLDEST_VERSION = (1, 4)
MAX_INCLUDE_DEPTH = 16

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class AxisLimit:
    """An axis's ``<limit>``: bounds [rad or m], effort [N m or N] and velocity, and its ``<dynamics><damping>`` [N s/m or N m s/rad]; None where the file gives none."""

    lower: float | None = None
    upper: float | None = None
    effort: float | None = None
    velocity: float | None = None
    damping: float | None = None


@dataclass(frozen=True)
class SdfJoint:
    """A joint of the graph.

    Attributes:
        name: its scoped name (``inner::joint`` in a nested model).
        type: its SDF type (one of :data:`JOINT_TYPES`).
        parent: the parent link's scoped name, or :data:`WORLD`.
        child: the child link's scoped name.
        frame: the joint frame's pose in the world [4x4, m] at the initial configuration.
        axes: the unit axis directions in the world frame (one, or two for universal/revolute2).
        limits: each axis's limit.
        notes: what reading it assumed (a default axis2, an axis2 ignored), for the reader's notes.

    """

    name: str
    type: str
    parent: str
    child: str
    frame: Matrix
    axes: tuple[Matrix, ...]
    limits: tuple[AxisLimit, ...]
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class SdfGraph:
    """Links and joints of one SDF model (and everything nested or included in it), placed in the world frame.

    Attributes:
        name: the top model's name.
        links: scoped link name -> its pose in the world [4x4, m], in document order.
        joints: the joints, in document order.
        canonical: the top model's canonical link (``canonical_link``, else its first link).
        includes: (uri, file) of every model included.
        repairs: what was repaired in reading the text (a malformed XML declaration).

    """

    name: str
    links: dict[str, Matrix]
    joints: tuple[SdfJoint, ...]
    canonical: str
    includes: tuple[tuple[str, str], ...] = ()
    repairs: tuple[str, ...] = ()


def read_sdf_graph(path: Path, package_dirs: Sequence[str] = ()) -> SdfGraph:
    """Read the SDF file ``path`` (see the module docstring).

    Raises:
        ModelFormatError: the file cannot be read, is not SDF 1.4+, has no single
            model, names a frame that does not exist, has a pose, number or joint
            type it cannot read, or includes a model that cannot be found.

    """
    return _Reader(path, tuple(package_dirs)).read()


@dataclass
class _Frame:
    """A frame's definition: its pose relative to another frame, and what it is attached to."""

    kind: str  # "link", "frame", "model", "joint"
    scope: _Scope
    relative_to: str | None  # a name in ``scope``, or None for the default in ``default``
    default: str | None  # the key of the default frame, or None for the world
    pose: Matrix
    where: str
    attached_to: str | None = None  # frames: the name (in scope) they are attached to
    placement: str | None = None  # models: the name of the placement frame (1.8+), in their own scope
    canonical: str | None = None  # models: the key of their canonical link
    inner: _Scope | None = None  # models: their own name space


@dataclass
class _Scope:
    """One model's name space: key prefix, model frame key, SDF version and source file."""

    prefix: str
    model_key: str
    version: tuple[int, int]
    source: str
    name: str
    aliases: dict[str, str] = field(default_factory=dict)  # nested model name -> its model frame key


class _Reader:
    def __init__(self, path: Path, package_dirs: tuple[str, ...]) -> None:
        self.path = path
        self.package_dirs = package_dirs
        self.frames: dict[str, _Frame] = {}
        self.links: list[str] = []
        self.joint_defs: list[tuple[str, Element, _Scope]] = []
        self.joint_frames: dict[str, str] = {}  # joint key -> its frame's key
        self.includes: list[tuple[str, str]] = []
        self.repairs: list[str] = []
        self._world: dict[str, Matrix] = {}
        self._resolving: list[str] = []

    # -- files -------------------------------------------------------------------------------------

    def read(self) -> SdfGraph:
        root, version = self._root(self.path)
        model = self._top_model(root, str(self.path))
        scope = self._model(model, "", None, version, str(self.path), None, None, 0)
        canonical = self.frames[scope.model_key].canonical
        assert canonical is not None
        links = {key: self._world_pose(key) for key in self.links}
        joints = tuple(self._joint(key, el, sc, self.joint_frames[key]) for key, el, sc in self.joint_defs)
        return SdfGraph(scope.name, links, joints, canonical, tuple(self.includes), tuple(self.repairs))

    def _root(self, path: Path) -> tuple[Element, tuple[int, int]]:
        from .load import read_description, repair_declaration

        text, repaired = repair_declaration(read_description(path))
        self.repairs += [note if path == self.path else f"{path}: {note}" for note in repaired]
        root = parse_xml(text, str(path))
        if root.tag != "sdf":
            raise ModelFormatError(f"{path}: the root element must be <sdf>, found <{root.tag}>")
        text_version = (root.get("version") or "").strip()
        try:
            major, minor = (int(v) for v in text_version.split(".")[:2])
        except ValueError:
            raise ModelFormatError(f'{path}: <sdf version={text_version[:20]!r}>: expected a version such as "1.9"') from None
        if (major, minor) < OLDEST_VERSION:
            raise ModelFormatError(f"{path}: SDF version {text_version}: parastiff reads SDF 1.4 and later")
        return root, (major, minor)

    def _top_model(self, root: Element, source: str) -> Element:
        models = root.findall("model")
        if len(models) == 1 and root.find("world") is None:
            return models[0]
        worlds = root.findall("world")
        if not models and len(worlds) == 1:
            inside = worlds[0].findall("model") + worlds[0].findall("include")
            if len(inside) == 1 and inside[0].tag == "model":
                return inside[0]
            if len(inside) == 1:  # a world that includes the model: read it as a model holding that include
                return _wrapper(inside[0])
            names = ", ".join((m.get("name") or m.findtext("uri") or "?").strip() for m in inside) or "none"
            raise ModelFormatError(f"{source}: the world holds {len(inside)} models ({names[:80]}); give the file of the mechanism's model")
        raise ModelFormatError(f"{source}: expected one <model> (or a <world> with one) under <sdf>, found {len(models)} models")

    def _resolve_uri(self, uri: str, including: str, where: str) -> Path:
        """The SDF file an ``<include>`` URI names (see the module docstring)."""
        base = Path(including).resolve().parent
        if uri.startswith("model://"):
            name, _, rest = uri[len("model://") :].partition("/")
            searched = self._search_dirs(base)
            for folder in searched:
                candidate = folder / name
                if candidate.is_dir():
                    return _model_file(candidate / rest if rest else candidate, where)
            shown = ", ".join(str(d) for d in searched[:4]) + (f" and {len(searched) - 4} more" if len(searched) > 4 else "")
            raise ModelFormatError(
                f"{where}: no model folder {name!r} for <uri>{uri[:80]}</uri> (searched {shown}); "
                f"pass the folder that holds it with --package-dir, or set {' or '.join(RESOURCE_PATH_VARIABLES[::2])}"
            )
        parts = urlsplit(uri)
        if parts.scheme == "file":
            target = Path(unquote(parts.path))
        elif parts.scheme and len(parts.scheme) > 1:
            raise ModelFormatError(f"{where}: <uri>{uri[:80]}</uri>: only model://, file:// and file paths are read (no network access)")
        else:
            target = base / uri
        if not target.exists():
            raise ModelFormatError(f"{where}: <uri>{uri[:80]}</uri> names {target}, which does not exist")
        return _model_file(target, where)

    def _search_dirs(self, base: Path) -> list[Path]:
        dirs = [Path(d).expanduser() for d in self.package_dirs]
        for variable in RESOURCE_PATH_VARIABLES:
            dirs += [Path(d).expanduser() for d in os.environ.get(variable, "").split(os.pathsep) if d]
        return dirs + [base, base.parent]

    # -- models ------------------------------------------------------------------------------------

    def _model(
        self,
        el: Element,
        prefix: str,
        parent: _Scope | None,
        version: tuple[int, int],
        source: str,
        name_override: str | None,
        pose_override: Element | None,
        depth: int,
        merge: bool = False,
    ) -> _Scope:
        """Register a model's frames, links and joints (nested ones too); return its scope."""
        name = name_override or (el.get("name") or "").strip()
        if not name:
            raise ModelFormatError(f"{source}: a <model> without a name")
        if merge and parent is not None:
            scope = _Scope(parent.prefix, f"{parent.prefix}_merged__{name}__model__", version, source, name, parent.aliases)
        else:
            scope = _Scope(prefix, f"{prefix}__model__", version, source, name)
        where = f"{source}: <model name={name!r}>"
        pose_el = pose_override if pose_override is not None else el.find("pose")
        relative_to, pose = _pose(pose_el, version, where)
        frame = _Frame("model", parent or scope, relative_to, None if parent is None else parent.model_key, pose, where)
        frame.placement = _text(el.find("placement_frame")) or el.get("placement_frame") or None
        frame.inner = scope
        self._add(scope.model_key, frame, where)
        if parent is not None and not merge:
            parent.aliases[parent.prefix + name] = scope.model_key
        for child in el:
            if not isinstance(child.tag, str):
                continue
            if child.tag == "link":
                key = self._named(child, scope, "link")
                self._add(key, self._link_frame(child, scope, key), key)
                self.links.append(key)
            elif child.tag == "frame":
                key = self._named(child, scope, "frame")
                fwhere = f"{source}: <frame name={key!r}>"
                attached = (child.get("attached_to") or "").strip() or None
                rel, fpose = _pose(child.find("pose"), version, fwhere)
                default = scope.model_key if attached is None else None
                self._add(
                    key, _Frame("frame", scope, rel if rel is not None else attached, default, fpose, fwhere, attached_to=attached), fwhere
                )
            elif child.tag == "joint":
                self.joint_defs.append((self._named(child, scope, "joint"), child, scope))
            elif child.tag == "model":
                nested = self._named(child, scope, "model")
                self._model(child, nested + "::", scope, version, source, None, None, depth)
            elif child.tag == "include":
                self._include(child, scope, depth)
        for key, child, sc in [d for d in self.joint_defs if d[2] is scope]:
            jwhere = f"{sc.source}: <joint name={key!r}>"
            frame_key = key + "#joint" if key in self.frames and sc.version < (1, 7) else key  # before 1.7 a joint may share a link's name
            self.joint_frames[key] = frame_key
            rel, jpose = _pose(child.find("pose"), sc.version, jwhere)
            child_name = _text(child.find("child"))
            if not child_name:
                raise ModelFormatError(f"{jwhere}: no <child>")
            frame = _Frame("joint", sc, rel if rel is not None else child_name, None, jpose, jwhere, attached_to=child_name)
            self._add(frame_key, frame, jwhere)
        self.frames[scope.model_key].canonical = self._canonical(el, scope, where)
        return scope

    def _link_frame(self, el: Element, scope: _Scope, key: str) -> _Frame:
        where = f"{scope.source}: <link name={key!r}>"
        rel, pose = _pose(el.find("pose"), scope.version, where)
        return _Frame("link", scope, rel, scope.model_key, pose, where)

    def _named(self, el: Element, scope: _Scope, tag: str) -> str:
        name = (el.get("name") or "").strip()
        if not name:
            raise ModelFormatError(f"{scope.source}: a <{tag}> without a name in model {scope.name!r}")
        return scope.prefix + name

    def _include(self, el: Element, scope: _Scope, depth: int) -> None:
        uri = _text(el.find("uri"))
        where = f"{scope.source}: <include> in model {scope.name!r}"
        if not uri:
            raise ModelFormatError(f"{where}: no <uri>")
        if depth >= MAX_INCLUDE_DEPTH:
            raise ModelFormatError(
                f"{where}: <uri>{uri[:80]}</uri>: includes nested more than {MAX_INCLUDE_DEPTH} deep (does a model include itself?)"
            )
        path = self._resolve_uri(uri, scope.source, where)
        self.includes.append((uri, str(path)))
        root, version = self._root(path)
        models = root.findall("model")
        if len(models) != 1:
            raise ModelFormatError(f"{path}: included by {scope.source}: expected one <model> under <sdf>, found {len(models)}")
        name = _text(el.find("name")) or (models[0].get("name") or "").strip()
        merge = (el.get("merge") or "").strip().lower() in ("true", "1")
        nested = self._model(models[0], scope.prefix + name + "::", scope, version, str(path), name, el.find("pose"), depth + 1, merge)
        placement = _text(el.find("placement_frame"))
        if placement:
            self.frames[nested.model_key].placement = placement

    def _canonical(self, el: Element, scope: _Scope, where: str) -> str:
        named = (el.get("canonical_link") or "").strip()
        if named:
            key = scope.prefix + named
            if key not in self.links:
                raise ModelFormatError(f"{where}: canonical_link {named!r} is not a link of the model")
            return key
        for child in el:
            if child.tag == "link":
                return scope.prefix + (child.get("name") or "").strip()
        for key, frame in self.frames.items():  # the first nested model's canonical link
            if frame.kind == "model" and frame.scope is scope and key != scope.model_key and frame.canonical is not None:
                return frame.canonical
        raise ModelFormatError(f"{where}: the model has no links")

    def _add(self, key: str, frame: _Frame, where: str) -> None:
        if key in self.frames:
            raise ModelFormatError(f"{where}: the name {key!r} is used twice in one model")
        self.frames[key] = frame

    # -- frames ------------------------------------------------------------------------------------

    def _key(self, name: str, scope: _Scope, where: str) -> str | None:
        """The key of the frame ``name`` refers to in ``scope`` (None: the world)."""
        if name == WORLD:
            return None
        if name == "__model__":
            return scope.model_key
        key = scope.prefix + name
        key = scope.aliases.get(key, key)
        if key not in self.frames and key + "#joint" not in self.frames:
            known = sorted(k[len(scope.prefix) :] for k, f in self.frames.items() if f.scope is scope and f.kind != "model")
            shown = ", ".join(known[:8]) + (", ..." if len(known) > 8 else "")
            raise ModelFormatError(f"{where}: names frame {name!r}, which is not in model {scope.name!r} (frames: {shown or 'none'})")
        return key if key in self.frames else key + "#joint"

    def _reference(self, frame: _Frame) -> str | None:
        if frame.relative_to is not None:
            return self._key(frame.relative_to, frame.scope, frame.where)
        return frame.default

    def _world_pose(self, key: str | None) -> Matrix:
        """The pose of frame ``key`` in the world [4x4] at the initial configuration."""
        if key is None:
            return np.eye(4)
        if key in self._world:
            return self._world[key]
        if key in self._resolving:
            cycle = " -> ".join(self._resolving[self._resolving.index(key) :] + [key])
            raise ModelFormatError(f"{self.frames[key].where}: its pose is relative to itself through {cycle[:200]}")
        self._resolving.append(key)
        frame = self.frames[key]
        reference = self._reference(frame)
        pose = self._world_pose(reference) @ self._local(key, frame)
        self._resolving.pop()
        self._world[key] = pose
        return pose

    def _local(self, key: str, frame: _Frame) -> Matrix:
        """A frame's pose in its reference frame; a model with a placement frame is placed by that frame."""
        if frame.kind != "model" or not frame.placement:
            return frame.pose
        assert frame.inner is not None
        placement = self._key(frame.placement, frame.inner, frame.where)
        return frame.pose @ np.linalg.inv(self._pose_in(placement, key))

    def _pose_in(self, key: str | None, anchor: str) -> Matrix:
        """The pose of frame ``key`` relative to frame ``anchor``, from the chain of relative poses."""
        pose = np.eye(4)
        while key != anchor:
            if key is None:
                raise ModelFormatError(f"{self.frames[anchor].where}: its placement frame is not placed relative to the model")
            frame = self.frames[key]
            pose = self._local(key, frame) @ pose
            key = self._reference(frame)
        return pose

    def _link_of(self, name: str, scope: _Scope, where: str) -> str:
        """The link a joint's parent or child names: a link, or the link a frame or nested model is attached to."""
        if name == WORLD:
            return WORLD
        key = self._key(name, scope, where)
        seen: list[str] = []
        while key is not None and key not in seen:
            seen.append(key)
            frame = self.frames[key]
            if frame.kind == "link":
                return key
            if frame.kind == "model":
                key = frame.canonical
            else:  # a frame (attached to its attached_to, default the model frame) or a joint (to its child)
                key = self._key(frame.attached_to, frame.scope, frame.where) if frame.attached_to else frame.scope.model_key
        if key is None:
            return WORLD
        raise ModelFormatError(f"{where}: {name!r} is attached to no link (attached_to forms a cycle)")

    # -- joints ------------------------------------------------------------------------------------

    def _joint(self, key: str, el: Element, scope: _Scope, frame_key: str) -> SdfJoint:
        where = f"{scope.source}: <joint name={key!r}>"
        kind = (el.get("type") or "").strip()
        if kind not in JOINT_TYPES:
            raise ModelFormatError(f"{where}: type {kind[:40]!r} is not read; parastiff reads the joint types {', '.join(JOINT_TYPES)}")
        parent_name, child_name = _text(el.find("parent")), _text(el.find("child"))
        if not parent_name:
            raise ModelFormatError(f"{where}: no <parent>")
        parent = self._link_of(parent_name, scope, where + " <parent>")
        child = self._link_of(child_name, scope, where + " <child>")
        if child == WORLD:
            raise ModelFormatError(f"{where}: <child> is the world; the world can only be a parent")
        frame = self._world_pose(frame_key)
        notes: list[str] = []
        axes, limits = [], []
        tags = ("axis", "axis2") if kind in TWO_AXIS_TYPES else ("axis",) if kind not in ("ball", "fixed") else ()
        for tag in tags:
            axis_el = el.find(tag)
            if axis_el is None and tag == "axis2":
                notes.append("axis2 0 0 1 (default)")
            axes.append(self._axis(axis_el, scope, frame, f"{where} <{tag}>"))
            limits.append(_limit(axis_el, f"{where} <{tag}>"))
        if kind not in TWO_AXIS_TYPES and el.find("axis2") is not None:
            notes.append("axis2 ignored")
        return SdfJoint(key, kind, parent, child, frame, tuple(axes), tuple(limits), tuple(notes))

    def _axis(self, el: Element | None, scope: _Scope, joint_frame: Matrix, where: str) -> Matrix:
        """The axis direction in the world frame (see the module docstring for the frame its ``<xyz>`` is in)."""
        xyz_el = el.find("xyz") if el is not None else None
        text = _text(xyz_el) or "0 0 1"
        direction = np.array(_numbers(text, 3, f"{where} <xyz>", "x y z"))
        if not np.linalg.norm(direction) > 0:
            raise ModelFormatError(f"{where} <xyz>: the axis {text[:80]!r} has zero length")
        expressed = joint_frame
        if scope.version < (1, 5) or (scope.version < (1, 7) and _flag(el.find("use_parent_model_frame") if el is not None else None)):
            expressed = self._world_pose(scope.model_key)
        elif xyz_el is not None and (xyz_el.get("expressed_in") or "").strip():
            expressed = self._world_pose(self._key(xyz_el.get("expressed_in", "").strip(), scope, where + " <xyz expressed_in>"))
        world = expressed[:3, :3] @ direction
        return world / np.linalg.norm(world)


def _wrapper(include: Element) -> Element:
    """A model holding a world file's one ``<include>``, merged: the included model's names stay unscoped."""
    uri = _text(include.find("uri")).rstrip("/")
    model = Element("model", {"name": _text(include.find("name")) or uri.rsplit("/", 1)[-1] or "model"})
    include.set("merge", "true")
    model.append(include)
    return model


def _model_file(target: Path, where: str) -> Path:
    """The SDF file of a model folder (the newest SDF its model.config lists, else model.sdf), or the file itself."""
    if target.is_file():
        return target
    config = target / "model.config"
    if config.is_file():
        from .load import read_description

        root = parse_xml(read_description(config), str(config))
        listed = [(_version(el.get("version")), _text(el)) for el in root.iter("sdf") if _text(el)]
        if listed:
            return target / max(listed)[1]
    if (target / "model.sdf").is_file():
        return target / "model.sdf"
    raise ModelFormatError(f"{where}: the model folder {target} has no model.config naming an SDF file and no model.sdf")


def _version(text: str | None) -> tuple[int, ...]:
    try:
        return tuple(int(v) for v in (text or "0").split("."))
    except ValueError:
        return (0,)


def _text(el: Element | None) -> str:
    return (el.text or "").strip() if el is not None else ""


def _flag(el: Element | None) -> bool:
    return _text(el).lower() in ("true", "1")


def _numbers(text: str, count: int, where: str, expected: str) -> list[float]:
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        values = []
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise ModelFormatError(f"{where}: expected {count} numbers {expected!r}, got {text[:80]!r}")
    return values


def _pose(el: Element | None, version: tuple[int, int], where: str) -> tuple[str | None, Matrix]:
    """A ``<pose>`` element: the frame it names (``relative_to``, or ``frame`` before 1.7), and the 4x4 pose [m]."""
    if el is None:
        return None, np.eye(4)
    relative_to = (el.get("relative_to") or el.get("frame") or "").strip() or None
    text = _text(el)
    pose = np.eye(4)
    if not text:
        return relative_to, pose
    if (el.get("rotation_format") or "euler_rpy").strip() == "quat_xyzw":
        x, y, z, qx, qy, qz, qw = _numbers(text, 7, f"{where} <pose>", "x y z qx qy qz qw")
        q = np.array([qx, qy, qz, qw])
        if not np.linalg.norm(q) > 0:
            raise ModelFormatError(f"{where} <pose>: the quaternion of {text[:80]!r} has zero length")
        pose[:3, :3] = _quaternion_matrix(q)
    else:
        x, y, z, roll, pitch, yaw = _numbers(text, 6, f"{where} <pose>", "x y z roll pitch yaw")
        angles = np.array([roll, pitch, yaw])
        if _flag_attribute(el.get("degrees")):
            angles = np.radians(angles)
        pose[:3, :3] = rpy_to_matrix(angles)
    pose[:3, 3] = (x, y, z)
    return relative_to, pose


def _flag_attribute(text: str | None) -> bool:
    return (text or "").strip().lower() in ("true", "1")


def _limit(axis: Element | None, where: str) -> AxisLimit:
    """An axis's ``<limit>`` and viscous damping; empty elements (``<effort/>``, ``<damping/>``) are left out, as SDFormat does."""
    limit = axis.find("limit") if axis is not None else None
    dynamics = axis.find("dynamics") if axis is not None else None
    damping_text = _text(dynamics.find("damping")) if dynamics is not None else None
    damping = _numbers(damping_text, 1, f"{where} <dynamics><damping>", "a number")[0] if damping_text else None
    if limit is None:
        return AxisLimit(damping=damping)
    values: dict[str, float | None] = {}
    for key in ("lower", "upper", "effort", "velocity"):
        text = _text(limit.find(key))
        values[key] = _numbers(text, 1, f"{where} <limit><{key}>", "a number")[0] if text else None
    return AxisLimit(**values, damping=damping)
