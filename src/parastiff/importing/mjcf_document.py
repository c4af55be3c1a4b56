"""An MJCF file read the way MuJoCo's compiler reads it, up to the kinematic tree: includes, compiler settings, default classes, frames.

- :func:`read_document`: the ``<mujoco>`` element with every ``<include file=...>``
  replaced by the children of the included file's root (relative to the including
  file, then the main file, then ``package_dirs``; a file at most once), parsed
  with defusedxml (no entities, no network);
- :class:`Compiler`: ``<compiler angle eulerseq autolimits>``; MuJoCo's angle unit
  is the degree unless ``angle="radian"``;
- :class:`Defaults`: the ``<default>`` classes, nested (a class starts as a copy of
  its parent), all top-level ``<default>`` blocks being the class "main"; an
  element takes its own ``class``, else the nearest ``childclass`` of the bodies
  and frames around it, else "main";
- :meth:`Compiler.frame`: the 4x4 pose of ``pos`` and one of ``quat`` (w x y z),
  ``axisangle``, ``euler`` (``eulerseq``: lower case about the moving axes,
  upper case about the fixed ones), ``xyaxes``, ``zaxis``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from xml.etree.ElementTree import Element

import numpy as np
from numpy.typing import NDArray

from ..errors import ModelFormatError
from ..model.limits import read_model_text
from ..model.package_paths import resolve_package_uri
from ..model.xml_extension import parse_xml
from ..spatial import matrix_to_rpy, rotation_between

ORIENTATIONS = ("quat", "axisangle", "euler", "xyaxes", "zaxis")
"""The attributes that give a frame's orientation (at most one per element)."""

Matrix = NDArray[np.float64]


def describe(element: Element) -> str:
    """``<tag name="...">`` (or ``<tag>``) for messages."""
    name = element.get("name")
    return f'<{element.tag} name="{name}">' if name else f"<{element.tag}>"


def reals(text: str, count: int | tuple[int, ...], source: str, where: str) -> list[float]:
    """The whitespace-separated numbers of an attribute value; ``count`` says how many are accepted."""
    counts = (count,) if isinstance(count, int) else count
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        values = []
    if len(values) not in counts or not all(math.isfinite(v) for v in values):
        wanted = " or ".join(str(c) for c in counts)
        raise ModelFormatError(f"{source}: {where}={_quoted(text)}: expected {wanted} finite numbers")
    return values


def origin_attributes(pose: Matrix) -> dict[str, str]:
    """The ``xyz`` and ``rpy`` attributes of a URDF ``<origin>`` for a 4x4 pose [m, rad]."""
    return {"xyz": _numbers(pose[:3, 3]), "rpy": _numbers(matrix_to_rpy(pose[:3, :3]))}


def _numbers(values: Matrix) -> str:
    return " ".join(f"{float(v) + 0.0:.17g}" for v in values)


def _quoted(text: str, limit: int = 80) -> str:
    return repr(text if len(text) <= limit else text[: limit - 3] + "...")


def _read_xml(path: Path, source: str) -> Element:
    return parse_xml(read_model_text(path, "model file"), source)


def read_document(path: Path, package_dirs: tuple[str, ...] = ()) -> Element:
    """The ``<mujoco>`` root of ``path`` with its includes expanded.

    Raises:
        ModelFormatError: unreadable or malformed XML, a root other than ``<mujoco>``,
            an include that names no file found or a file included twice.

    """
    root = _read_xml(path, str(path))
    if root.tag != "mujoco":
        raise ModelFormatError(f"{path}: the root element of an MJCF file must be <mujoco>, found <{root.tag}>")
    _expand_includes(root, path, path.parent, package_dirs, {path.resolve()})
    return root


def _expand_includes(parent: Element, path: Path, main_dir: Path, package_dirs: tuple[str, ...], seen: set[Path]) -> None:
    children: list[Element] = []
    for child in list(parent):
        if child.tag != "include":
            _expand_includes(child, path, main_dir, package_dirs, seen)
            children.append(child)
            continue
        name = child.get("file")
        if not name:
            raise ModelFormatError(f"{path}: <include> needs a file attribute")
        found = _include_path(name, path.parent, main_dir, package_dirs)
        if found is None:
            searched = ", ".join(str(d) for d in dict.fromkeys([path.parent, main_dir, *map(Path, package_dirs)]))
            raise ModelFormatError(f'{path}: <include file="{name}">: no such file (searched {searched})')
        if found.resolve() in seen:
            raise ModelFormatError(f'{path}: <include file="{name}"> includes {found} a second time (MuJoCo includes a file at most once)')
        seen.add(found.resolve())
        included = _read_xml(found, f'{path}: <include file="{name}"> {found}')
        _expand_includes(included, found, main_dir, package_dirs, seen)
        children.extend(included)
    parent[:] = children


def _include_path(name: str, here: Path, main_dir: Path, package_dirs: tuple[str, ...]) -> Path | None:
    if "://" in name:
        return resolve_package_uri(name, package_dirs, here)
    candidate = Path(name)
    if candidate.is_absolute():
        return candidate if candidate.is_file() else None
    for folder in (here, main_dir, *map(Path, package_dirs)):
        if (folder / candidate).is_file():
            return folder / candidate
    return None


@dataclass(frozen=True)
class Compiler:
    """The ``<compiler>`` settings that change how a file's numbers read.

    Attributes:
        degree: angles (euler, axisangle, hinge ranges and refs) are in degrees
            (MuJoCo's default) rather than radians.
        eulerseq: the axes of the three euler rotations, lower case about the
            moving (intrinsic) axes, upper case about the fixed (extrinsic) ones.
        autolimits: a joint with a ``range`` is limited unless ``limited="false"``.
        source: the file, for messages.

    """

    degree: bool = True
    eulerseq: str = "xyz"
    autolimits: bool = True
    source: str = ""

    @classmethod
    def of(cls, root: Element, source: str) -> Compiler:
        """The settings of every ``<compiler>`` element, the last one winning per attribute."""
        settings: dict[str, str] = {}
        for element in root.findall("compiler"):
            settings.update(element.attrib)
        angle = settings.get("angle", "degree")
        if angle not in ("degree", "radian"):
            raise ModelFormatError(f'{source}: <compiler angle="{angle}">: expected "degree" or "radian"')
        if settings.get("coordinate", "local") != "local":
            raise ModelFormatError(f'{source}: <compiler coordinate="{settings["coordinate"]}">: only "local" coordinates are read')
        sequence = settings.get("eulerseq", "xyz")
        if len(sequence) != 3 or any(c not in "xyzXYZ" for c in sequence):
            raise ModelFormatError(f'{source}: <compiler eulerseq="{sequence}">: expected 3 letters from x, y, z, X, Y, Z')
        autolimits = settings.get("autolimits", "true")
        if autolimits not in ("true", "false"):
            raise ModelFormatError(f'{source}: <compiler autolimits="{autolimits}">: expected "true" or "false"')
        return cls(angle == "degree", sequence, autolimits == "true", source)

    def angle(self, value: float) -> float:
        """An angle of the file in radians."""
        return math.radians(value) if self.degree else value

    def frame(self, attributes: dict[str, str], where: str) -> Matrix:
        """The 4x4 pose of ``pos`` and the one orientation attribute among ``attributes``."""
        pose = np.eye(4)
        if "pos" in attributes:
            pose[:3, 3] = reals(attributes["pos"], 3, self.source, f"{where} pos")
        given = [key for key in ORIENTATIONS if key in attributes]
        if len(given) > 1:
            raise ModelFormatError(f"{self.source}: {where}: give at most one of {', '.join(ORIENTATIONS)}; found {', '.join(given)}")
        if given:
            pose[:3, :3] = self._rotation(given[0], attributes[given[0]], f"{where} {given[0]}")
        return pose

    def _rotation(self, key: str, text: str, where: str) -> Matrix:
        if key == "quat":
            w, x, y, z = reals(text, 4, self.source, where)
            return _quaternion_matrix(w, x, y, z, self.source, where)
        if key == "axisangle":
            x, y, z, a = reals(text, 4, self.source, where)
            half = self.angle(a) / 2.0
            ax, ay, az = _unit([x, y, z], self.source, where) * math.sin(half)
            return _quaternion_matrix(math.cos(half), ax, ay, az, self.source, where)
        if key == "euler":
            rotation = np.eye(3)
            for letter, value in zip(self.eulerseq, reals(text, 3, self.source, where), strict=True):
                turn = _axis_rotation("xyz".index(letter.lower()), self.angle(value))
                rotation = rotation @ turn if letter.islower() else turn @ rotation
            return rotation
        if key == "xyaxes":
            values = reals(text, 6, self.source, where)
            x_axis = _unit(values[:3], self.source, f"{where} (x axis)")
            y_axis = np.array(values[3:]) - x_axis * float(np.dot(x_axis, values[3:]))
            y_axis = _unit(y_axis, self.source, f"{where} (y axis made orthogonal to x)")
            return np.column_stack([x_axis, y_axis, np.cross(x_axis, y_axis)])
        return rotation_between([0.0, 0.0, 1.0], _unit(reals(text, 3, self.source, where), self.source, where))


def _unit(vector: list[float] | Matrix, source: str, where: str) -> Matrix:
    v = np.asarray(vector, dtype=np.float64)
    length = float(np.linalg.norm(v))
    if length < 1e-14:
        raise ModelFormatError(f"{source}: {where}: a zero vector has no direction")
    return v / length


def _quaternion_matrix(w: float, x: float, y: float, z: float, source: str, where: str) -> Matrix:
    """R of the quaternion (w, x, y, z), normalised first."""
    q = np.array([w, x, y, z])
    length = float(np.linalg.norm(q))
    if length < 1e-14:
        raise ModelFormatError(f"{source}: {where}: a zero quaternion is no rotation")
    w, x, y, z = q / length
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _axis_rotation(axis: int, angle: float) -> Matrix:
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = np.eye(3)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


@dataclass
class Defaults:
    """The default classes: class name -> element tag -> attribute values."""

    classes: dict[str, dict[str, dict[str, str]]] = field(default_factory=lambda: {"main": {}})
    source: str = ""

    @classmethod
    def of(cls, root: Element, source: str) -> Defaults:
        """Read every top-level ``<default>`` block (all of them are the class "main") and the classes nested in them."""
        defaults = cls(source=source)
        for block in root.findall("default"):
            name = block.get("class", "main")
            if name != "main":
                raise ModelFormatError(f'{source}: a top-level <default> is the class "main"; found class="{name}"')
            defaults._read(block, "main")
        return defaults

    def _read(self, block: Element, name: str) -> None:
        own = self.classes[name]
        for element in block:
            if element.tag != "default":
                values = own.setdefault(element.tag, {})
                if any(key in element.attrib for key in ORIENTATIONS):
                    for key in ORIENTATIONS:
                        values.pop(key, None)
                values.update(element.attrib)
        for nested in block.findall("default"):
            child = nested.get("class")
            if not child:
                raise ModelFormatError(f"{self.source}: a nested <default> needs a class attribute (inside class {name!r})")
            if child in self.classes:
                raise ModelFormatError(f"{self.source}: <default class={child!r}> is defined twice")
            self.classes[child] = {tag: dict(values) for tag, values in own.items()}
            self._read(nested, child)

    def active(self, element: Element, childclass: str) -> str:
        """The class that sets ``element``'s unspecified attributes: its own ``class``, else the enclosing ``childclass``."""
        name = element.get("class", childclass)
        self.require(name, f"{describe(element)} class")
        return name

    def require(self, name: str, where: str) -> None:
        """Raise unless ``name`` is a class."""
        if name not in self.classes:
            known = ", ".join(self.classes)
            raise ModelFormatError(f"{self.source}: {where}={name!r}: no such <default> class; classes: {known}")

    def attributes(self, element: Element, tag: str, childclass: str) -> dict[str, str]:
        """``element``'s attributes over those of its class; orientation is taken whole from one of the two."""
        inherited = dict(self.classes[self.active(element, childclass)].get(tag, {}))
        if any(key in element.attrib for key in ORIENTATIONS):
            for key in ORIENTATIONS:
                inherited.pop(key, None)
        inherited.update(element.attrib)
        return inherited
