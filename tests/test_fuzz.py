"""The model-file fuzzer (scripts/fuzz.py) on a fixed sample, and the limits it found needed, one by one."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import parastiff
from parastiff.model.limits import MAX_ATTRIBUTES, MAX_TOML_DEPTH, MAX_XML_DEPTH
from parastiff.validation import quoted

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "models"


@pytest.mark.slow  # the fuzz run: 200 cases, each in its own process
def test_two_hundred_mutated_models_give_no_crash_hang_signal_or_long_message(tmp_path):
    # each case in its own process (fork, 20 s, 2 GiB); a sample through the command line too
    env = {**os.environ, "TMPDIR": str(tmp_path), "PYTHONPATH": str(ROOT / "src")}
    done = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "fuzz.py"), "--cases", "200", "--seed", "11", "--cli", "8"],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    total = re.search(r"^total\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)$", done.stdout, re.M)
    assert total is not None, done.stdout + done.stderr
    loaded, clean, crash, hang, signal, long_message = map(int, total.groups())
    assert loaded + clean == 200 and (crash, hang, signal, long_message) == (0, 0, 0, 0), done.stdout
    assert "command line: 8 cases, 0 misbehaved" in done.stdout, done.stdout
    assert done.returncode == 0, done.stdout + done.stderr


def split_model(tmp_path: Path, name: str = "hexapod_6ups") -> tuple[Path, Path]:
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import fuzz
    finally:
        sys.path.pop(0)
    text = (MODELS / f"{name}.urdf").read_text(encoding="utf-8")
    urdf, sidecar = tmp_path / "tree.urdf", tmp_path / "tree.toml"
    urdf.write_text(fuzz.extension_free(text), encoding="utf-8")
    sidecar.write_text(fuzz.sidecar_from(text), encoding="utf-8")
    return urdf, sidecar


def test_the_split_model_loads_with_the_same_stiffness(tmp_path):
    urdf, sidecar = split_model(tmp_path)
    pose = [0, 0, 0.43, 0, 0, 0]
    k = parastiff.load(urdf, sidecar=sidecar).at(pose).stiffness_matrix
    k0 = parastiff.load("hexapod_6ups").at(pose).stiffness_matrix
    assert abs(k - k0).max() <= 1e-9 * abs(k0).max()  # the same model: rounding only


def test_a_sidecar_that_is_not_utf8_names_the_byte(tmp_path):
    urdf, sidecar = split_model(tmp_path)
    data = sidecar.read_bytes()
    sidecar.write_bytes(data[:20] + b"\xff" + data[20:])
    with pytest.raises(parastiff.ModelFormatError, match=r"sidecar is not UTF-8 text \(byte 20: "):
        parastiff.load(urdf, sidecar=sidecar)


def test_toml_nested_deeper_than_the_limit_is_refused_before_parsing(tmp_path):
    urdf, sidecar = split_model(tmp_path)
    sidecar.write_text("deep = " + "[" * 100_000 + "]" * 100_000 + "\n" + sidecar.read_text(), encoding="utf-8")
    with pytest.raises(parastiff.ModelFormatError, match=rf"line 1: arrays and inline tables nested deeper than {MAX_TOML_DEPTH} levels"):
        parastiff.load(urdf, sidecar=sidecar)


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("1" + "0" * 400, r"key 'young' is out of range, got 1(0){19}\.\.\. \(401 digits\)"),
        ("1e300", r"key 'young' must be between 1 and 1e\+15 \[Pa\], got 1e\+300"),
    ],
)
def test_huge_moduli_in_a_sidecar_are_refused_in_toml_words(tmp_path, value, message):
    urdf, sidecar = split_model(tmp_path)
    sidecar.write_text(sidecar.read_text().replace("young = 210000000000.0", f"young = {value}", 1), encoding="utf-8")
    with pytest.raises(parastiff.ModelFormatError, match=rf'\[\[limb\]\] name = "leg1": {message}'):
        parastiff.load(urdf, sidecar=sidecar)


def test_a_huge_string_is_quoted_up_to_eighty_characters(tmp_path):
    urdf, sidecar = split_model(tmp_path)
    sidecar.write_text(f'unit = "{"x" * 10_000_000}"\n' + sidecar.read_text(), encoding="utf-8")
    with pytest.raises(parastiff.ModelFormatError) as info:
        parastiff.load(urdf, sidecar=sidecar)
    assert f'unit = "{"x" * 80}..." (10000000 characters)' in str(info.value) and len(str(info.value)) < 300


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ('<axis xyz="1 0 0"/>', '<axis xyz="0 0 0"/>', r'<axis xyz="0 0 0">: a joint axis must have a non-zero direction'),
        ('<axis xyz="1 0 0"/>', '<axis xyz="1e308 0 0"/>', r'<axis xyz="1e308 0 0">: the numbers must be finite and at most 1e\+06'),
        ('<platform link="platform" xyz="0 0 0"/>', '<platform link="platform" xyz="1e300 0 0"/>', r"<platform>: attribute 'xyz'"),
        ('diameter="0.06"', 'diameter="1e308"', r"attribute 'diameter' must be between 1e-09 and 1e\+06"),
    ],
)
def test_numbers_out_of_range_in_a_urdf_are_refused_in_xml_words(old, new, message):
    text = (MODELS / "hexapod_6ups.urdf").read_text(encoding="utf-8")
    assert old in text
    with pytest.raises(parastiff.ModelFormatError, match=message):
        parastiff.load_mechanism_from_string(text.replace(old, new, 1))


def test_many_attributes_and_deep_nesting_are_refused_before_pinocchio_sees_them():
    text = (MODELS / "hexapod_6ups.urdf").read_text(encoding="utf-8")
    many = text.replace("<robot ", "<robot " + " ".join(f'a{i}="1"' for i in range(100_000)) + " ", 1)
    with pytest.raises(parastiff.ModelFormatError, match=rf"<robot> has 100001 attributes, more than {MAX_ATTRIBUTES}"):
        parastiff.load_mechanism_from_string(many)
    deep = text.replace("</robot>", "<x>" * 100_000 + "</x>" * 100_000 + "</robot>")
    with pytest.raises(parastiff.ModelFormatError, match=rf"elements nested deeper than {MAX_XML_DEPTH} levels"):
        parastiff.load_mechanism_from_string(deep)


def test_a_file_name_too_long_gives_one_short_line(tmp_path):
    with pytest.raises(parastiff.ParastiffError) as info:
        parastiff.load(tmp_path / ("m" * 300 + ".urdf"))
    assert "\n" not in str(info.value) and len(str(info.value)) < 300
    long_ok = tmp_path / ("m" * 246 + ".urdf")  # the file fits, its default sidecar's name does not
    long_ok.write_bytes((MODELS / "hexapod_6ups.urdf").read_bytes())
    assert parastiff.load(long_ok).mobility == 6


def test_quoted_cuts_and_keeps_one_line():
    assert quoted("a\nb") == '"a\\nb"'
    assert quoted("x" * 100, 10) == '"xxxxxxxxxx..." (100 characters)'
    assert quoted([1.0, float("nan"), True]) == "[1.0, nan, true]"
    assert quoted("leg1", 40, "'") == "'leg1'"


@pytest.mark.slow  # an inspector process and 300 hostile requests
def test_three_hundred_hostile_http_requests_get_answers_and_the_inspector_lives():
    # scripts/fuzz.py --http: malformed bodies, huge numbers, foreign Host/Origin, odd paths and methods,
    # oversized headers and bodies, slow clients; no 500, every error body one line of JSON, alive after.
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    done = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "fuzz.py"), "--http", "300", "--seed", "3"],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert "http: 300 requests, seed 3, 0 misbehaved, server alive" in done.stdout, done.stdout + done.stderr[-2000:]
    assert done.returncode == 0
