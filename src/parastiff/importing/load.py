"""Loading any supported description: a parastiff URDF directly, anything else through normalisation.

A URDF with complete extension elements that is assembled at q = 0 loads as it
is. Anything else (a sidecar, a foreign URDF, loops open at q = 0, closure offsets
left out) is normalised first (:mod:`.normalize`); what was changed is reported in
one :class:`ModelRepairWarning`.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING
from xml.etree.ElementTree import Element

from ..errors import InvalidInputError, ModelFormatError, ModelRepairWarning, ParastiffError
from ..kinematics import Mechanism, load_normalized
from ..model import ClosureSpec, ModelExtension, checked_urdf_root, has_extension, parse_urdf_xml, read_extension, read_sidecar
from ..model.limits import read_model_text, require_regular_file, shown_path

if TYPE_CHECKING:
    from .normalize import NormalizedModel


def default_sidecar(path: Path) -> Path:
    """``<stem>.parastiff.toml`` beside ``path`` (the stem without .xacro, .urdf, .xml, .sdf, .mjcf)."""
    stem = path.name
    for suffix in (".xacro", ".urdf", ".xml", ".sdf", ".mjcf"):
        stem = stem.removesuffix(suffix)
    return path.with_name(stem + ".parastiff.toml")


def read_description(path: str | Path) -> str:
    """The text of a model file, decoded as UTF-8 (a one-line error when that fails or the file is too large)."""
    return read_model_text(Path(path), "model file")


@dataclass(frozen=True)
class ForeignDescription:
    """A description in a format that can state its own loops (SDF, MJCF), read into URDF terms.

    Attributes:
        robot: a URDF ``<robot>`` tree (links and joints, metres), the loops cut.
        closures: the loops the format states, as closures (a ball joint or a
            ``connect`` is spherical, a weld fixed).
        platform: the platform link when the format tells it (a free body), else None.
        notes: one line per choice made in reading it (joints moved, loops cut...).

    """

    robot: Element
    closures: tuple[ClosureSpec, ...] = ()
    platform: str | None = None
    notes: tuple[str, ...] = ()


FOREIGN_READERS: dict[str, str] = {".sdf": "sdf", ".mjcf": "mjcf", ".xml<mujoco>": "mjcf"}
"""File suffix -> module under parastiff.importing whose ``read(path, package_dirs)`` returns a ForeignDescription.

A suffix followed by ``<root>`` takes only the files of that suffix whose root element is ``<root>``
(``.xml`` is also a URDF's suffix)."""


def foreign_reader(path: Path) -> str | None:
    """The module that reads ``path``'s format, or None for URDF / xacro."""
    for key, module in FOREIGN_READERS.items():
        suffix, _, root = key.partition("<")
        if path.name.lower().endswith(suffix) and (not root or _root_tag(path) == root.rstrip(">")):
            return module
    return None


_ROOT_TAG = re.compile(r"\A(?:\s+|<\?.*?\?>|<!--.*?-->|<!DOCTYPE[^>]*>)*<([A-Za-z_][\w.:-]*)", re.S)


def _root_tag(path: Path) -> str | None:
    """The name of the root element of an XML file (None when it cannot be read)."""
    try:
        with path.open(encoding="utf-8-sig", errors="replace") as handle:
            head = handle.read(1 << 16)
    except OSError:
        return None
    match = _ROOT_TAG.match(head)
    return match.group(1) if match else None


def merge_extension(description: ForeignDescription, sidecar: ModelExtension | None, source: str) -> ModelExtension:
    """The extension of a foreign description: its own closures and platform, the sidecar's limbs (and anything it adds).

    Raises:
        ModelFormatError: no sidecar (the format has no limb material), or a closure
            defined twice.

    """
    if sidecar is None:
        raise ModelFormatError(
            f"{source}: the file states its loops but not its limbs' material and section: give a sidecar with [[limb]] tables"
        )
    names = [c.name for c in description.closures] + [c.name for c in sidecar.closures]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ModelFormatError(f"{source}: closures defined both in the file and in the sidecar: {', '.join(twice)}")
    platform = sidecar.platform
    if not platform.link and description.platform is not None:
        platform = replace(platform, link=description.platform)
    if not platform.link:
        raise ModelFormatError(f'{source}: the file names no platform body: give [platform] link = "..." in the sidecar')
    return replace(sidecar, closures=description.closures + sidecar.closures, platform=platform)


def is_xacro(path: Path) -> bool:
    """Whether ``path`` names a xacro file (``.xacro``, ``.urdf.xacro``)."""
    return path.name.endswith(".xacro")


def description_text(path: str | Path, package_dirs: Iterable[str | Path] = (), xacro_args: Mapping[str, str] | None = None) -> str:
    """The URDF text of ``path``: the file itself, or its xacro expansion (``$(find pkg)`` through ``package_dirs``, ``xacro_args`` as NAME:=VALUE).

    Raises:
        InvalidInputError: xacro arguments given for a file that is not xacro.

    """
    path = Path(path)
    if is_xacro(path):
        from ..model.xacro_expand import expand_xacro

        require_regular_file(path, "model file")
        return expand_xacro(path, package_dirs, xacro_args)
    if xacro_args:
        raise InvalidInputError(f"{path}: xacro arguments ({', '.join(sorted(xacro_args))[:80]}) given, but the file is not a .xacro file")
    return read_description(path)


def load_mechanism(
    path: str | Path,
    sidecar: str | Path | None = None,
    name: str | None = None,
    package_dirs: Iterable[str | Path] = (),
    xacro_args: Mapping[str, str] | None = None,
) -> Mechanism:
    """Load a URDF (or xacro) file into a :class:`Mechanism`.

    Args:
        path: the URDF file, or a ``.xacro`` file (expanded with xacro).
        sidecar: a TOML file with the extension's content, for a URDF without
            extension elements. By default ``<stem>.parastiff.toml`` beside the URDF
            is used when it exists.
        name: the mechanism's name (default: the file's stem).
        package_dirs: folders holding the packages ``$(find pkg)`` and ``package://``
            name (searched before ``ROS_PACKAGE_PATH`` and the folders above the file).
        xacro_args: a xacro file's arguments, name -> value (as NAME:=VALUE on xacro's command line).

    """
    path = Path(path)
    try:
        module = foreign_reader(path)
        if module is not None:
            if xacro_args:
                raise InvalidInputError(f"{path}: xacro arguments given, but the file is not a .xacro file")
            return load_foreign(path, module, sidecar, name or path.stem, package_dirs)
        text = description_text(path, package_dirs, xacro_args)
        if sidecar is None:
            default = default_sidecar(path)
            sidecar = default if is_readable_file(default) else None
        return load_mechanism_from_string(text, source=str(path), sidecar=sidecar, name=name or path.stem, looked_for=default_sidecar(path))
    except ParastiffError as exc:
        for long in (str(path), str(sidecar)):
            if len(long) > 120 and long in str(exc):
                exc.args = (str(exc).replace(long, shown_path(long)), *exc.args[1:])
        raise


_MALFORMED_DECLARATION = re.compile(r"\A\s*<\?\s+xml\b[^>]*\?>")
"""``<? xml ...?>`` (a space after ``<?``): refused by XML parsers, accepted by urdfdom."""


def repair_declaration(text: str) -> tuple[str, list[str]]:
    """Drop a malformed XML declaration that urdfdom accepts and XML parsers refuse."""
    match = _MALFORMED_DECLARATION.match(text)
    if match is None:
        return text, []
    return text[match.end() :], [f"dropped the malformed XML declaration {match.group(0).strip()[:40]!r}"]


def load_foreign(path: Path, module: str, sidecar: str | Path | None, name: str, package_dirs: Iterable[str | Path] = ()) -> Mechanism:
    """Load an SDF or MJCF file: read into URDF terms, merged with the sidecar, normalised."""
    normalized = normalized_foreign(path, module, sidecar, package_dirs)
    if normalized.notes:
        warnings.warn(f"{path}: " + "; ".join(normalized.notes), ModelRepairWarning, stacklevel=3)
    return load_normalized(normalized.text, normalized.extension, str(path), name)


def normalized_foreign(path: Path, module: str, sidecar: str | Path | None, package_dirs: Iterable[str | Path] = ()) -> NormalizedModel:
    """The normalised parastiff URDF of an SDF or MJCF file and its sidecar."""
    import importlib

    reader = importlib.import_module(f"{__package__}.{module}")
    description: ForeignDescription = reader.read(path, tuple(package_dirs))
    if sidecar is None and is_readable_file(default_sidecar(path)):
        sidecar = default_sidecar(path)
    extension = merge_extension(
        description, read_sidecar(Path(sidecar), platform_required=False) if sidecar is not None else None, str(path)
    )
    from .normalize import normalize  # only files that need it pay for importing it

    normalized = normalize(description.robot, extension, str(path))
    return replace(normalized, notes=description.notes + normalized.notes)


def extension_of(
    text: str, source: str, sidecar: str | Path | None, looked_for: Path | None = None, parsed: Element | None = None
) -> tuple[object, ModelExtension]:
    """The parsed ``<robot>`` element and the extension, from the file's elements or the sidecar.

    ``parsed``: ``text``'s root element when the caller has it (its numbers are still checked).
    """
    robot = parse_urdf_xml(text, source) if parsed is None else checked_urdf_root(parsed, source)
    if sidecar is not None:
        if has_extension(robot):
            raise ModelFormatError(f"{source}: has extension elements and a sidecar {sidecar} was given too; use one of them")
        return robot, read_sidecar(Path(sidecar))
    if has_extension(robot):
        return robot, read_extension(robot, source)
    where = f" (looked for {looked_for})" if looked_for is not None else ""
    raise ModelFormatError(
        f"{source}: no <loop_closure>/<limb>/<platform> elements and no sidecar{where}; "
        "write one (parastiff check prints a skeleton) or pass --sidecar; see docs/model-format.md"
    )


def normalized_description(text: str, source: str, sidecar: str | Path | None = None, looked_for: Path | None = None) -> NormalizedModel:
    """The normalised parastiff URDF of a description (see :mod:`.normalize`)."""
    text, repaired = repair_declaration(text)
    robot, extension = extension_of(text, source, sidecar, looked_for)
    from .normalize import normalize  # only files that need it pay for importing it

    normalized = normalize(robot, extension, source)  # type: ignore[arg-type]
    return replace(normalized, notes=tuple(repaired) + normalized.notes)


def load_mechanism_from_string(
    text: str,
    source: str = "<string>",
    sidecar: str | Path | None = None,
    name: str = "mechanism",
    looked_for: Path | None = None,
    *,
    parsed: Element | None = None,
) -> Mechanism:
    """Load URDF text (see :func:`load_mechanism`).

    ``parsed``: the root element of ``text`` already parsed, for text whose markup passed the
    hardened parse before (a template's replayed output, :mod:`parastiff.synthesis.candidates`);
    its numbers are checked as any file's.
    """
    text, repaired = repair_declaration(text)
    robot, extension = extension_of(text, source, sidecar, looked_for, None if repaired else parsed)
    if sidecar is None and not repaired and _complete(extension):
        try:
            return load_normalized(text, extension, source, name)
        except ParastiffError:
            pass  # not in normalised form (open loops, continuous joints, what urdfdom refuses...): normalise below
    from .normalize import normalize  # only files that need it pay for importing it

    normalized = normalize(robot, extension, source)  # type: ignore[arg-type]
    notes = repaired + list(normalized.notes)
    if notes:
        warnings.warn(f"{source}: " + "; ".join(notes), ModelRepairWarning, stacklevel=2)
    return load_normalized(normalized.text, normalized.extension, source, name)


__all__ = ["ModelRepairWarning", "default_sidecar", "description_text", "load_mechanism", "load_mechanism_from_string"]


def is_readable_file(path: Path) -> bool:
    """Whether ``path`` is a file; False for a name the file system refuses (too long...)."""
    try:
        return path.is_file()
    except OSError:
        return False


def _complete(extension: ModelExtension) -> bool:
    """Whether the extension gives every closure offset (so the file may load as it is)."""
    return all(c.point2 is not None and (c.type != "fixed" or (c.rpy1 is not None and c.rpy2 is not None)) for c in extension.closures)
