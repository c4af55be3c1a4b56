"""The built-in models and templates, found in a source checkout or an installed wheel."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from ..errors import ModelFormatError, UnknownModelError

DEFAULT_MODEL = "paper_6sps"


@dataclass(frozen=True)
class BuiltinModel:
    """One entry of ``xacro/models.toml``: a name, a template and its xacro arguments."""

    name: str
    template: str
    description: str
    args: dict[str, str]


def data_root() -> Path:
    """The folder holding ``models/``, ``xacro/`` and ``viewer/``.

    A wheel ships them as ``parastiff/_data``; an editable install or a source
    checkout finds them at the repository root beside ``src/``.
    """
    package = Path(__file__).resolve().parents[1]  # parastiff/
    packaged = package / "_data"
    if (packaged / "models").is_dir():
        return packaged
    checkout = package.parents[1]
    if (checkout / "models").is_dir() and (checkout / "xacro").is_dir():
        return checkout
    raise UnknownModelError("the built-in models are missing from this installation (no parastiff/_data and no source checkout)")


def models_dir() -> Path:
    """Folder of the built URDF models."""
    return data_root() / "models"


def xacro_dir() -> Path:
    """Folder of the xacro templates and ``models.toml``."""
    return data_root() / "xacro"


def frontend_dir() -> Path:
    """Folder of the browser front end (``viewer/``: the inspector's HTML, CSS and JS), beside ``models/``."""
    folder = data_root() / "viewer"
    if not (folder / "inspector.html").is_file():
        raise UnknownModelError(f"the browser front end is missing from this installation (no {folder / 'inspector.html'})")
    return folder


@lru_cache(maxsize=1)
def builtin_models() -> tuple[BuiltinModel, ...]:
    """The built-in models listed in ``xacro/models.toml``."""
    path = xacro_dir() / "models.toml"
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ModelFormatError(f"{path}: cannot read the model list: {exc}") from exc
    return tuple(
        BuiltinModel(
            name=name,
            template=str(entry["template"]),
            description=str(entry.get("description", "")),
            args={k: str(v) for k, v in entry.get("args", {}).items()},
        )
        for name, entry in table.items()
    )


def builtin_names() -> tuple[str, ...]:
    """Names of the built-in models."""
    return tuple(m.name for m in builtin_models())


def resolve_model(name_or_path: str | Path) -> Path:
    """The URDF file of a built-in model name, or the given path if it is a file."""
    path = Path(name_or_path)
    try:
        if path.is_file():
            return path
    except OSError as exc:  # a name the file system refuses (too long...)
        raise UnknownModelError(f"cannot read model file {str(path)[:80]}... ({len(str(path))} characters): {exc.strerror}") from None
    name = str(name_or_path)
    if name in builtin_names():
        built = models_dir() / f"{name}.urdf"
        if built.is_file():
            return built
        raise UnknownModelError(f"built-in model {name} has not been built; run `parastiff build`")
    shown = repr(name) if len(name) <= 80 else f"{name[:80]!r}... ({len(name)} characters)"
    raise UnknownModelError(f"no model file and no built-in model named {shown}; built-in models: {', '.join(builtin_names())}")
