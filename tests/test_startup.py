"""Start-up: what the command line and ``import parastiff`` import (modules, not times).

Each check runs in a fresh interpreter and reads ``sys.modules``: building the
parser must import neither numpy nor Pinocchio, a subcommand only the layers it
uses, and ``import parastiff`` the kinematics layer only on first use of a name.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import parastiff

SRC = Path(parastiff.__file__).resolve().parents[1]
HEAVY = ("numpy", "pinocchio")
OPTIONAL = ("matplotlib", "meshcat", "dask", "distributed", "numba", "openseespy", "xacro")
LAYERS = ("parastiff.viewer", "parastiff.fe", "parastiff.workspace", "parastiff.batch.kernels.compiled")
"""Optional layers (the batch path is core; its compiled numba kernels are not)."""


def loaded_after(code: str, watch: tuple[str, ...]) -> list[str]:
    """The modules of ``watch`` (or their submodules) in sys.modules after running ``code`` in a fresh interpreter."""
    probe = f"{code}\nimport json, sys\nprint(json.dumps(sorted({{m.split('.')[0] if m.split('.')[0] in {watch!r} else m for m in sys.modules if m.startswith({watch!r})}})))"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(SRC), os.environ.get("PYTHONPATH", "")])}
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120, check=True, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_building_the_parser_imports_neither_numpy_nor_pinocchio():
    code = (
        "import parastiff.cli.main\n"
        "from parastiff.cli.main import build_parser\n"
        "parser = build_parser()\n"
        "parser.format_help()\n"
        "for sub in next(a for a in parser._actions if a.dest == 'command').choices.values(): sub.format_help()"
    )
    assert loaded_after(code, HEAVY + OPTIONAL) == []


def test_models_command_imports_neither_numpy_nor_pinocchio():
    code = "import io, contextlib\nfrom parastiff.cli.main import main\nwith contextlib.redirect_stdout(io.StringIO()): main(['models'])"
    assert loaded_after(code, HEAVY + OPTIONAL) == []


def test_analyze_imports_no_optional_layer():
    code = "import io, contextlib\nfrom parastiff.cli.main import main\nwith contextlib.redirect_stdout(io.StringIO()): main(['analyze', '--json'])"
    assert loaded_after(code, OPTIONAL + LAYERS) == []


def test_import_parastiff_defers_the_kinematics_layer():
    assert loaded_after("import parastiff", HEAVY) == []
    assert loaded_after("from parastiff import Mechanism", HEAVY) == ["numpy", "pinocchio"]


def test_every_public_name_resolves():
    for name in parastiff.__all__:
        assert getattr(parastiff, name) is not None, name
    assert set(parastiff.__all__) <= set(dir(parastiff))
    from parastiff import Configuration, Mechanism, Pose, StiffnessResult  # noqa: F401
    from parastiff.kinematics import Mechanism as Defined

    assert parastiff.Mechanism is Defined and isinstance(parastiff.load(), Mechanism)


def test_subpackages_resolve_as_attributes_and_unknown_names_raise():
    assert loaded_after("import parastiff", ("parastiff.batch",)) == []
    loaded = loaded_after("import parastiff\nassert callable(parastiff.batch.analyze_many)", ("parastiff.batch",))
    assert "parastiff.batch" in loaded
    with pytest.raises(AttributeError, match="has no attribute 'no_such_name'"):
        parastiff.no_such_name  # noqa: B018
