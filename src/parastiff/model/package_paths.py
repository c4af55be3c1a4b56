"""ROS-style packages found without ROS, and the file a ``package://``, ``file://`` or relative URI names.

Robot descriptions name their meshes and included files through packages:
``package://my_robot/meshes/leg.stl`` in a URDF, ``$(find my_robot)/urdf/leg.xacro``
in a xacro file. A :class:`PackageResolver` finds a package named ``pkg`` in these
folders, in this order:

1. each folder given (``package_dirs``, the ``--package-dir`` option),
2. each entry of the ``ROS_PACKAGE_PATH`` environment variable (colon separated),
3. the folder of the file being read and every folder above it.

In each folder ``d`` the package is ``d`` itself (its ``package.xml`` names ``pkg``,
or it has none and is called ``pkg``), else the folder ``d/pkg``, else a folder
below ``d`` whose ``package.xml`` has ``<name>pkg</name>`` (one level down for the
folders of rule 3, two levels for the others). Standard library only.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from urllib.parse import unquote, urlsplit

from ..errors import ModelFormatError

__all__ = ["PACKAGE_PATH_VARIABLE", "PackageResolver", "find_package", "resolve_package_uri"]

PACKAGE_PATH_VARIABLE = "ROS_PACKAGE_PATH"
"""The environment variable whose colon-separated folders are searched after ``package_dirs``."""

PathLike = str | os.PathLike[str]
_NAME = re.compile(rb"<name>\s*([^<\s]+)\s*</name>")
_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*://")


def _quoted(value: object, limit: int = 80) -> str:
    text = str(value)
    return repr(text if len(text) <= limit else text[: limit - 3] + "...")


def package_xml_name(folder: Path) -> str | None:
    """The ``<name>`` in ``folder/package.xml``, or None when there is no such file (or no name in it)."""
    try:
        with open(folder / "package.xml", "rb") as f:
            head = f.read(65536)
    except OSError:
        return None
    match = _NAME.search(head)
    return match.group(1).decode("utf-8", errors="replace") if match else None


class PackageResolver:
    """Finds packages and resolves URIs for one file being read (see the module docstring).

    Results are cached: a resolver reflects the folders as they were when it
    first looked; make a new one to look again.

    Args:
        package_dirs: folders to search first (rule 1); a leading ``~`` is expanded.
        base_dir: the folder of the file being read: relative paths are taken from
            it and the folders from it upwards are searched last (rule 3); None for
            the current folder, without rule 3.
        environ: the environment to read ``ROS_PACKAGE_PATH`` from (default
            ``os.environ``, read once, when the resolver is made).

    """

    def __init__(
        self, package_dirs: Iterable[PathLike] = (), base_dir: PathLike | None = None, environ: Mapping[str, str] | None = None
    ) -> None:
        self.package_dirs = tuple(Path(d).expanduser() for d in package_dirs)
        variable = (os.environ if environ is None else environ).get(PACKAGE_PATH_VARIABLE, "")
        self.environment_dirs = tuple(Path(d).expanduser() for d in variable.split(os.pathsep) if d)
        self.base_dir = None if base_dir is None else Path(os.path.abspath(base_dir))
        self._found: dict[str, Path | None] = {}
        self._indexes: dict[tuple[Path, int], dict[str, Path]] = {}

    def _searched(self) -> list[tuple[Path, int]]:
        """(folder, depth of the package.xml search) in search order."""
        dirs = [(d, 2) for d in self.package_dirs + self.environment_dirs]
        if self.base_dir is not None:
            dirs += [(d, 1) for d in (self.base_dir, *self.base_dir.parents)]
        return dirs

    def _index(self, folder: Path, depth: int) -> dict[str, Path]:
        """Package name -> folder, of every package.xml from one to ``depth`` levels below ``folder``."""
        key = (folder, depth)
        if key not in self._indexes:
            found: dict[str, Path] = {}
            level = [folder]
            for _ in range(depth):
                below = []
                for parent in level:
                    try:
                        children = sorted(e.path for e in os.scandir(parent) if e.is_dir() and not e.name.startswith("."))
                    except OSError:
                        continue
                    for child in map(Path, children):
                        name = package_xml_name(child)
                        if name is not None:
                            found.setdefault(name, child)
                        else:
                            below.append(child)
                level = below
            self._indexes[key] = found
        return self._indexes[key]

    def find(self, name: str) -> Path | None:
        """The folder of package ``name`` (absolute), or None when no searched folder holds it."""
        if name not in self._found:
            self._found[name] = self._look_for(name)
        return self._found[name]

    def _look_for(self, name: str) -> Path | None:
        if not name or "/" in name or name in (".", ".."):
            return None
        for folder, depth in self._searched():
            if not folder.is_dir():
                continue
            own = package_xml_name(folder)
            if own == name or (own is None and folder.name == name):
                return Path(os.path.abspath(folder))
            if (folder / name).is_dir():
                return Path(os.path.abspath(folder / name))
            hit = self._index(folder, depth).get(name)
            if hit is not None:
                return Path(os.path.abspath(hit))
        return None

    def describe_search(self) -> str:
        """The folders searched, as one line for a message."""
        parts = []
        if self.package_dirs:
            parts.append("--package-dir " + ", ".join(_quoted(d) for d in self.package_dirs))
        if self.environment_dirs:
            parts.append(f"{PACKAGE_PATH_VARIABLE} " + ", ".join(_quoted(d) for d in self.environment_dirs))
        if self.base_dir is not None:
            parts.append(f"the folders from {_quoted(self.base_dir)} up")
        return "; ".join(parts) or "no folder"

    def require(self, name: str, where: str) -> Path:
        """The folder of package ``name``, or a :class:`~parastiff.errors.ModelFormatError` naming it.

        Args:
            name: the package.
            where: the file (or element) that asks for it, for the message.

        """
        found = self.find(name)
        if found is None:
            raise ModelFormatError(
                f"{where}: package {_quoted(name)} not found (a folder {name}/, or one whose package.xml names it); "
                f"searched {self.describe_search()}; add the folder that holds it with --package-dir DIR "
                f"(package_dirs in Python) or {PACKAGE_PATH_VARIABLE}"
            )
        return found

    def resolve(self, uri: str) -> Path | None:
        """The existing file ``uri`` names (absolute path), or None.

        ``package://pkg/rel/path`` is ``rel/path`` inside package ``pkg``;
        ``file:///abs/path`` (percent escapes decoded) and plain absolute paths are
        taken as they are; ``file://rel/path`` and plain relative paths are taken
        from ``base_dir``. Any other scheme (``http://``...) gives None.
        """
        text = uri.strip()
        if text.startswith("package://"):
            name, _, rel = text[len("package://") :].partition("/")
            folder = self.find(name)
            if folder is None or not rel:
                return None
            path = folder / unquote(rel)
        elif text.startswith("file://"):
            parts = urlsplit(text)
            host = "" if parts.netloc in ("", "localhost") else parts.netloc
            path = Path(unquote(host + parts.path))
        elif _SCHEME.match(text) or not text:
            return None
        else:
            path = Path(text)
        if not path.is_absolute():
            path = (self.base_dir or Path.cwd()) / path
        return Path(os.path.abspath(path)) if path.is_file() else None


def find_package(name: str, package_dirs: Iterable[PathLike] = (), base_dir: PathLike | None = None) -> Path | None:
    """The folder of package ``name``, or None (see :class:`PackageResolver`)."""
    return PackageResolver(package_dirs, base_dir).find(name)


def resolve_package_uri(uri: str, package_dirs: Iterable[PathLike] = (), base_dir: PathLike | None = None) -> Path | None:
    """The existing file a ``package://``, ``file://`` or relative ``uri`` names, or None (see :meth:`PackageResolver.resolve`).

    Args:
        uri: the filename as the URDF writes it.
        package_dirs: folders searched first for packages (``--package-dir``).
        base_dir: the URDF's folder: relative paths are taken from it, and it and
            the folders above it are searched for packages last.

    """
    return PackageResolver(package_dirs, base_dir).resolve(uri)
