"""The import table of docs/architecture.md, enforced on every module of the package.

The table is read from the document itself (between its ``import-table`` markers),
so the rule and its documentation cannot drift apart.
"""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "parastiff"
DOC = ROOT / "docs" / "architecture.md"


def import_table() -> dict[str, tuple[list[str], set[str], set[str]]]:
    """Layer name -> (module prefixes, layers it may import, third-party packages it may import)."""
    text = DOC.read_text(encoding="utf-8")
    block = text.split("<!-- import-table -->", 1)[1].split("<!-- /import-table -->", 1)[0]
    table = {}
    for line in block.strip().splitlines()[2:]:
        layer, modules, layers, packages = (cell.strip() for cell in line.strip().strip("|").split("|"))
        prefixes = re.findall(r"`([^`]+)`", modules)
        table[layer] = (
            prefixes,
            {x.strip() for x in layers.split(",") if x.strip()},
            {x.strip() for x in packages.split(",") if x.strip()},
        )
    return table


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def layer_of(module: str, table) -> str | None:
    """The layer whose module prefix matches ``module`` (parastiff.x.y) most closely."""
    best, length = None, -1
    for layer, (prefixes, _, _) in table.items():
        for prefix in prefixes:
            full = prefix if prefix == "parastiff" else f"parastiff.{prefix}"
            if (module == full or module.startswith(full + ".")) and len(full) > length:
                best, length = layer, len(full)
    return best


def _type_checking_nodes(tree: ast.AST) -> set[int]:
    """ids of the nodes under ``if TYPE_CHECKING:``."""
    skipped: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for child in node.body:
                skipped.update(id(n) for n in ast.walk(child))
    return skipped


def imports_of(path: Path) -> list[tuple[str, int]]:
    """Every module ``path`` imports at run time (absolute names), with its line."""
    module = module_name(path)
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    skipped = _type_checking_nodes(tree)
    found = []
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target == "__future__":
                continue
            found.append((target, node.lineno))
            for alias in node.names:  # `from . import status`: a submodule, when one goes by that name
                candidate = f"{target}.{alias.name}"
                relative = Path(*candidate.split(".")[1:])
                if (PACKAGE / relative).with_suffix(".py").is_file() or (PACKAGE / relative / "__init__.py").is_file():
                    found.append((candidate, node.lineno))
    return found


def violations() -> list[str]:
    table = import_table()
    problems = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = module_name(path)
        layer = layer_of(module, table)
        if layer is None:
            problems.append(f"{module}: in no layer of the import table")
            continue
        _, allowed_layers, allowed_packages = table[layer]
        for target, line in imports_of(path):
            top = target.split(".")[0]
            where = f"{path.relative_to(ROOT)}:{line}"
            if top == "parastiff":
                other = layer_of(target, table)
                if other is None:
                    problems.append(f"{where}: imports {target}, which is in no layer")
                elif other != layer and other not in allowed_layers:
                    problems.append(f"{where}: layer {layer} imports {target} (layer {other})")
            elif top not in sys.stdlib_module_names and top not in allowed_packages:
                problems.append(f"{where}: layer {layer} imports the third-party package {top}")
    return problems


def test_the_table_names_only_layers_it_defines():
    table = import_table()
    assert {"conventions", "stiffness", "kinematics", "batch", "cli"} <= set(table)
    for layer, (prefixes, allowed, _) in table.items():
        assert prefixes, layer
        assert allowed <= set(table), f"{layer} may import unknown layers {allowed - set(table)}"


def test_every_import_follows_the_table():
    assert violations() == []


def test_the_checker_catches_a_forbidden_import(tmp_path, monkeypatch):
    # A stiffness module importing pinocchio and the kinematics layer must be reported twice.
    fake = tmp_path / "src" / "parastiff"
    (fake / "stiffness").mkdir(parents=True)
    (fake / "__init__.py").write_text("")
    (fake / "stiffness" / "__init__.py").write_text("")
    (fake / "stiffness" / "bad.py").write_text("import pinocchio\nfrom ..kinematics import Mechanism\n")
    (fake / "kinematics").mkdir()
    (fake / "kinematics" / "__init__.py").write_text("")
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", fake)
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    found = violations()
    assert any("stiffness/bad.py:1: layer stiffness imports the third-party package pinocchio" in p for p in found)
    assert any("stiffness/bad.py:2: layer stiffness imports parastiff.kinematics (layer kinematics)" in p for p in found)


def top_level_unit(module: str) -> str:
    """The top-level package or loose module ``module`` belongs to (``parastiff`` for the package's own __init__)."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "parastiff"


def import_cycles(package: Path) -> list[list[str]]:
    """The cycles between top-level packages and loose modules (imports inside functions count; TYPE_CHECKING ones do not)."""
    graph: dict[str, set[str]] = {}
    for path in sorted(package.rglob("*.py")):
        source = top_level_unit(module_name(path))
        for target, _ in imports_of(path):
            if target.split(".")[0] == "parastiff" and top_level_unit(target) not in (source, "parastiff"):
                graph.setdefault(source, set()).add(top_level_unit(target))
    cycles, finished = [], set()

    def visit(node: str, trail: list[str]) -> None:
        if node in trail:
            cycles.append(trail[trail.index(node) :] + [node])
            return
        if node in finished:
            return
        for successor in sorted(graph.get(node, ())):
            visit(successor, trail + [node])
        finished.add(node)

    for start in sorted(graph):
        visit(start, [])
    return cycles


def test_no_import_cycle_between_top_level_packages_or_loose_modules():
    # The api (parastiff/__init__.py) is the exception by construction: every layer imports errors and
    # conventions through the package, and the package re-exports the layers' public names lazily.
    assert import_cycles(PACKAGE) == []


def test_the_cycle_check_catches_a_cycle_through_a_function_import(tmp_path, monkeypatch):
    fake = tmp_path / "src" / "parastiff"
    for name in ("inspector", "cli"):
        (fake / name).mkdir(parents=True)
        (fake / name / "__init__.py").write_text("")
    (fake / "__init__.py").write_text("")
    (fake / "inspector" / "server.py").write_text("def f():\n    from ..cli import main\n")
    (fake / "cli" / "main.py").write_text("from ..inspector import server\n")
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", fake)
    assert import_cycles(fake) == [["cli", "inspector", "cli"]]


def layer_rows() -> dict[str, str]:
    """Layer name -> its row of the "What each layer holds" table (the layer's first word(s), before any parenthesis)."""
    text = DOC.read_text(encoding="utf-8").split("What each layer holds:", 1)[1]
    rows = {}
    for line in text.strip().split("\n\n", 1)[0].splitlines()[2:]:
        layer, rest = line.strip().strip("|").split("|", 1)
        rows[layer.split("(")[0].strip()] = rest
    return rows


def unnamed_modules() -> list[str]:
    """Modules that the row of their layer does not name (as `name.py`, `folder/name.py` or a `folder/*.py` glob)."""
    table, rows = import_table(), layer_rows()
    missing = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path.name == "__init__.py" and path.parent != PACKAGE:
            continue
        module = module_name(path)
        layer = layer_of(module, table)
        row = rows.get(layer or "", "")
        relative = path.relative_to(PACKAGE).as_posix()
        names = re.findall(r"`([^`]+\.py)`", row)
        if not any(relative == n or relative.endswith("/" + n) or n == path.name or Path(relative).match(n) for n in names):
            missing.append(f"{relative} (layer {layer})")
    return missing


def test_the_document_names_every_module_in_the_row_of_its_layer():
    assert unnamed_modules() == []


def test_a_module_the_document_does_not_name_is_reported(tmp_path, monkeypatch):
    fake = tmp_path / "src" / "parastiff"
    (fake / "stiffness").mkdir(parents=True)
    (fake / "stiffness" / "__init__.py").write_text("")
    (fake / "stiffness" / "assembly.py").write_text("")  # named in the stiffness row
    (fake / "stiffness" / "unheard_of.py").write_text("")
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", fake)
    assert unnamed_modules() == ["stiffness/unheard_of.py (layer stiffness)"]


def test_the_batched_paths_read_the_record_not_the_mechanism():
    # batch/ takes the plain-array record (BatchGeometry); not even a type annotation names the kinematics.
    found = []
    for path in sorted((PACKAGE / "batch").rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and "kinematics" in (node.module or ""):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    assert found == []


def test_at_most_eight_loose_modules_at_the_package_top():
    loose = sorted(p.name for p in PACKAGE.glob("*.py") if p.name not in ("__init__.py", "__main__.py"))
    assert len(loose) <= 8, loose
