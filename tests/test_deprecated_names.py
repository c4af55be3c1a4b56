"""The old names keep working for one release, each with a DeprecationWarning naming the new one."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

RENAMED_CLASSES = [
    ("parastiff.batch", "BatchResult", "StiffnessBatchResult"),
    ("parastiff.batch.results", "BatchResult", "StiffnessBatchResult"),
    ("parastiff.loads.pose", "LoadedAnalysis", "LoadedResult"),
    ("parastiff.modes.pose", "Modes", "ModesResult"),
    ("parastiff.modes.batch", "FrequencyBatch", "FrequencyBatchResult"),
]


@pytest.mark.parametrize("module, old, new", RENAMED_CLASSES, ids=[f"{m}.{o}" for m, o, _ in RENAMED_CLASSES])
def test_an_old_class_name_is_the_new_class_with_a_warning(module, old, new):
    namespace = importlib.import_module(module)
    with pytest.warns(DeprecationWarning, match=f"{old} is now {new}"):
        assert getattr(namespace, old) is getattr(namespace, new)
    with pytest.raises(AttributeError):
        namespace.NoSuchName  # noqa: B018 - an unknown name is still an AttributeError


def test_old_field_names_give_the_same_arrays_with_a_warning(paper_mech):
    cfg = paper_mech.home()
    result = cfg.analyze([10.0, 0.0, -100.0, 0.0, 1.0, 0.0])
    with pytest.warns(DeprecationWarning, match="StiffnessResult.limb_forces is now forces"):
        np.testing.assert_array_equal(result.limb_forces, result.forces)
    batch = paper_mech.analyze_many(paper_mech.home_pose.as_vector()[None], [0, 0, -1.0, 0, 0, 0], stiffness=True)
    with pytest.warns(DeprecationWarning, match="StiffnessBatchResult.stiffness is now stiffness_matrix"):
        np.testing.assert_array_equal(batch.stiffness, batch.stiffness_matrix)
    modal = cfg.modes().modal
    with pytest.warns(DeprecationWarning, match="ModalResult.stiffness is now stiffness_matrix"):
        np.testing.assert_array_equal(modal.stiffness, modal.stiffness_matrix)
    with pytest.warns(DeprecationWarning, match="ModalResult.mass is now mass_matrix"):
        np.testing.assert_array_equal(modal.mass, modal.mass_matrix)


def test_the_loaded_batch_asks_for_its_stiffness_argument(paper_mech):
    # analyze_many leaves K out unless asked (stiffness=False); the loaded batch will too: until then,
    # not giving the argument keeps K_T and says that the default changes.
    poses = paper_mech.home_pose.as_vector()[None]
    with pytest.warns(DeprecationWarning, match=r"stiffness=\.\.\.\) defaults to True in this release and to False"):
        kept = paper_mech.analyze_many_loaded(poses, [0.0, 0.0, -100.0, 0.0, 0.0, 0.0])
    assert kept.tangent_stiffness is not None
    assert paper_mech.analyze_many_loaded(poses, [0.0, 0.0, -100.0, 0.0, 0.0, 0.0], stiffness=False).tangent_stiffness is None


def test_the_new_names_are_exported():
    from parastiff.batch import StiffnessBatchResult
    from parastiff.loads.pose import LoadedResult
    from parastiff.modes.batch import FrequencyBatchResult
    from parastiff.modes.pose import ModesResult

    assert {c.__name__ for c in (StiffnessBatchResult, LoadedResult, ModesResult, FrequencyBatchResult)} == {
        "StiffnessBatchResult",
        "LoadedResult",
        "ModesResult",
        "FrequencyBatchResult",
    }


def _old_module_paths() -> list[tuple[str, str]]:
    import parastiff

    return sorted(parastiff.MOVED_MODULES.items())


@pytest.mark.parametrize("old, new", _old_module_paths(), ids=[old for old, _ in _old_module_paths()])
def test_an_old_module_path_imports_the_moved_module_with_a_warning(old, new):
    # A fresh interpreter: in this one the old path may already be in sys.modules from another test.
    import subprocess
    import sys

    script = (
        "import importlib, warnings\n"
        "warnings.simplefilter('error')\n"
        f"new = importlib.import_module({new!r})\n"
        "try:\n"
        f"    importlib.import_module({old!r})\n"
        "except DeprecationWarning as warning:\n"
        "    print(warning)\n"
        "warnings.simplefilter('ignore')\n"
        f"print(importlib.import_module({old!r}) is new)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    warning, same = done.stdout.strip().splitlines()
    import parastiff

    # The first warning is the outermost moved package's (parastiff.modelfile before parastiff.modelfile.spec).
    parts = old.split(".")
    first = next(".".join(parts[:k]) for k in range(2, len(parts) + 1) if ".".join(parts[:k]) in parastiff.MOVED_MODULES)
    assert warning == f"{first} is now {parastiff.MOVED_MODULES[first]}; the old name will be removed in the next release"
    assert same == "True"


def test_an_old_top_level_module_is_an_attribute_of_the_package_with_a_warning():
    import sys

    import parastiff
    import parastiff.stiffness.indices

    parastiff.__dict__.pop("indices", None)
    sys.modules.pop("parastiff.indices", None)  # imported by another test in this process, it would not warn again
    with pytest.warns(DeprecationWarning, match=r"parastiff\.indices is now parastiff\.stiffness\.indices"):
        assert parastiff.indices is parastiff.stiffness.indices


def test_batch_geometry_from_mechanism_is_the_mechanism_record_with_a_warning(paper_mech):
    from parastiff.batch import BatchGeometry

    with pytest.warns(DeprecationWarning, match=r"BatchGeometry.from_mechanism\(mech\) is now mech.batch_geometry"):
        assert BatchGeometry.from_mechanism(paper_mech) is paper_mech.batch_geometry


def test_load_mechanism_is_load_with_a_warning(tmp_path):
    import parastiff
    from parastiff.model.builtin import resolve_model

    urdf = resolve_model("paper_6sps")
    with pytest.warns(DeprecationWarning, match=r"parastiff.load_mechanism is now parastiff.load"):
        old = parastiff.load_mechanism(urdf, name="paper")
    new = parastiff.load(urdf, name="paper")
    assert old.name == new.name == "paper"
    np.testing.assert_array_equal(old.home().stiffness_matrix, new.home().stiffness_matrix)
