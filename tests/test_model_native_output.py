"""What C/C++ code writes to file descriptors 1 and 2, captured by ``os.dup2`` (parastiff.model.native_output).

The checks that nothing reaches the terminal run in a child Python whose real
stdout and stderr the test reads: inside pytest, fds 1 and 2 are pytest's own
capture files, so only a separate process shows what would have been printed.
"""

from __future__ import annotations

import ctypes
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import parastiff
from parastiff.model.native_output import NativeOutput, captured_native_output, native_error_summary

BROKEN_INERTIA_URDF = """<robot name="broken">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1"/></inertial></link>
</robot>"""
"""An <inertia> without ixy..izz: urdfdom prints two errors on fd 2 and Pinocchio still builds a model."""


def run_child(code: str) -> subprocess.CompletedProcess[str]:
    """Run ``code`` in a fresh interpreter (the worktree's parastiff on its path); its stdout and stderr as text."""
    src = Path(parastiff.__file__).resolve().parents[1]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(src), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, env=env, timeout=120)


def test_os_and_libc_writes_are_captured():
    libc = ctypes.CDLL(None)
    with captured_native_output() as out:
        os.write(2, b"from os.write on fd 2\n")
        libc.write(2, b"from libc write on fd 2\n", 24)
        os.write(1, b"from os.write on fd 1\n")
    assert out.lines() == ["from os.write on fd 2", "from libc write on fd 2", "from os.write on fd 1"]
    assert not out.truncated and out.total == len(out.data)


def test_the_descriptors_are_restored_after_any_exit():
    before = [os.fstat(fd) for fd in (1, 2)]
    with pytest.raises(KeyboardInterrupt), captured_native_output() as out:
        os.write(2, b"before the interrupt\n")
        raise KeyboardInterrupt
    after = [os.fstat(fd) for fd in (1, 2)]
    assert [(s.st_dev, s.st_ino) for s in after] == [(s.st_dev, s.st_ino) for s in before]
    assert out.text == "before the interrupt\n"  # filled on the way out, too


def test_python_streams_replaced_by_pytest_keep_their_output(capsys):
    with captured_native_output() as out:
        print("through the replaced sys.stdout")
        os.write(1, b"through fd 1\n")
    assert out.text == "through fd 1\n"
    assert capsys.readouterr().out == "through the replaced sys.stdout\n"


def test_only_the_last_bytes_are_kept():
    with captured_native_output(limit=1000) as out:
        for k in range(100):
            os.write(2, f"{k:04d}".encode() * 250)  # 1000 bytes per line, no newline
    assert out.total == 100_000 and len(out.data) == 1000 and out.truncated
    assert out.text == "0099" * 250


def test_blocks_nest():
    with captured_native_output() as outer:
        os.write(2, b"outer\n")
        with captured_native_output() as inner:
            os.write(2, b"inner\n")
    assert inner.text == "inner\n" and outer.text == "outer\n"


def test_limit_must_be_positive():
    with pytest.raises(ValueError, match="limit must be a positive number of bytes, got 0"):
        with captured_native_output(limit=0):
            pass


def test_nothing_reaches_the_terminal_and_buffered_c_output_is_kept():
    # libc's printf to a pipe is block-buffered: without the fflush before the
    # restore it would come out on the real stdout after the block.
    child = run_child(
        r"""
        import ctypes, json, os
        from parastiff.model.native_output import captured_native_output
        libc = ctypes.CDLL(None)
        with captured_native_output() as out:
            libc.printf(b"buffered printf\n")
            libc.write(2, b"libc write to fd 2\n", 19)
        try:
            with captured_native_output() as interrupted:
                os.write(2, b"then interrupted\n")
                raise KeyboardInterrupt
        except KeyboardInterrupt:
            pass
        os.write(2, b"after the blocks\n")
        print(json.dumps([out.lines(), interrupted.lines()]))
        """
    )
    assert child.returncode == 0, child.stderr
    assert json.loads(child.stdout) == [["buffered printf", "libc write to fd 2"], ["then interrupted"]]
    assert child.stderr == "after the blocks\n"  # fd 2 restored, and nothing else leaked


def test_pinocchio_urdf_diagnostics_are_captured():
    pytest.importorskip("pinocchio")
    child = run_child(
        f"""
        import json
        import pinocchio as pin
        from parastiff.model.native_output import captured_native_output, native_error_summary
        with captured_native_output() as out:
            model = pin.buildModelFromXML({BROKEN_INERTIA_URDF!r})
        print(json.dumps([out.text, native_error_summary(out.text), model.nbodies]))
        """
    )
    assert child.returncode == 0, child.stderr
    text, summary, _ = json.loads(child.stdout)
    assert "inertia element missing ixy attribute" in text
    assert summary == "Inertial: inertia element missing ixy attribute; Could not parse inertial element for Link [base]"
    assert child.stderr == ""  # urdfdom wrote to fd 2 of the child; none of it got out


def test_the_same_call_uncaptured_prints_on_fd_2():
    # The control of the test above: urdfdom does print on fd 2 when nothing captures it.
    pytest.importorskip("pinocchio")
    child = run_child(f"import pinocchio as pin\npin.buildModelFromXML({BROKEN_INERTIA_URDF!r})\n")
    assert child.returncode == 0
    assert "inertia element missing ixy attribute" in child.stderr


def test_error_summary():
    coloured = "\x1b[31mError:   Could not find mesh\x1b[0m\n         at line 5 in link.cpp\nError: Could not find mesh\n"
    assert native_error_summary(coloured) == "Could not find mesh"  # colour codes gone, the repeat dropped
    assert native_error_summary("warning: a\nlast words\n\n") == "last words"  # no error line: the last one
    assert native_error_summary("") == ""
    long = native_error_summary("error: " + "x" * 500, limit=50)
    assert len(long) == 50 and long.endswith("...")
    assert native_error_summary("some errors found") == "some errors found"  # only an "Error:" prefix is cut


def test_lines_drop_colour_codes_and_blank_lines():
    out = NativeOutput(data=b"\x1b[1;33mWarning: x\x1b[0m  \n\n  \nplain\n\xff\n", total=31)
    assert out.lines() == ["Warning: x", "plain", "\ufffd"]
