"""The one writer of output files (parastiff.files): every rule, all under tmp_path.

Targets that are not regular files are made here (a FIFO with os.mkfifo, a
directory, a Unix socket); nothing under /dev is touched.
"""

from __future__ import annotations

import ast
import errno
import os
import socket
import stat
import sys
from pathlib import Path

import pytest

import parastiff.files as files
from parastiff.cli import main
from parastiff.errors import OptionalDependencyError, OutputFileError
from parastiff.files import make_folder, write_bytes, write_text, write_together

from .conftest import require_module

IS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0
ROOT_REASON = "root writes into a chmod-0o500 folder or a 0o444 file anyway (permission bits do not bind it)"


def umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def names(folder: Path) -> list[str]:
    """Everything in ``folder``, hidden entries included (a temporary file would show here)."""
    return sorted(p.name for p in folder.iterdir())


def one_line(exc: BaseException) -> str:
    text = str(exc)
    assert "\n" not in text and text, text
    return text


# -- whole or not at all ------------------------------------------------------------------------


def test_writes_a_new_file_and_replaces_an_old_one_leaving_no_temporary(tmp_path):
    target = tmp_path / "out.txt"
    assert write_text(target, "first\n") == target
    assert target.read_text() == "first\n"
    assert write_bytes(str(target), b"\x00second") == target
    assert target.read_bytes() == b"\x00second"
    assert names(tmp_path) == ["out.txt"]


def test_a_failed_write_keeps_the_old_content_and_removes_the_temporary(tmp_path, monkeypatch):
    target = tmp_path / "out.csv"
    target.write_text("old")

    def full(fd, data):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(files.os, "write", full)
    with pytest.raises(OutputFileError) as info:
        write_text(target, "new")
    monkeypatch.undo()
    assert "no space left on the device" in one_line(info.value)
    assert info.value.path == str(target)
    assert target.read_text() == "old"
    assert names(tmp_path) == ["out.csv"]


def test_keyboard_interrupt_removes_the_temporary(tmp_path, monkeypatch):
    target = tmp_path / "out.npz"
    target.write_bytes(b"old")

    def interrupted(fd):
        raise KeyboardInterrupt

    monkeypatch.setattr(files.os, "fsync", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_bytes(target, b"new")
    monkeypatch.undo()
    assert target.read_bytes() == b"old"
    assert names(tmp_path) == ["out.npz"]


# -- modes ---------------------------------------------------------------------------------------


def test_a_new_file_gets_the_usual_mode(tmp_path):
    write_text(tmp_path / "a.txt", "x")
    assert mode(tmp_path / "a.txt") == 0o666 & ~umask()
    old = os.umask(0o027)
    try:
        write_bytes(tmp_path / "b.bin", b"x")
    finally:
        os.umask(old)
    assert mode(tmp_path / "b.bin") == 0o640


@pytest.mark.parametrize("kept", [0o640, 0o600, 0o755])
def test_an_existing_file_keeps_its_mode(tmp_path, kept):
    target = tmp_path / "out.csv"
    target.write_text("old")
    target.chmod(kept)
    write_text(target, "new")
    assert mode(target) == kept and target.read_text() == "new"


def test_map_files_all_get_the_usual_mode(paper_mech, tmp_path):
    # .npz and .png used to come out 0600 (mkstemp's mode) while .csv was 0644
    from parastiff.workspace import save_csv, save_map, save_npz, vwi_map

    m = vwi_map(paper_mech, "xy", (-0.05, 0.05, -0.05, 0.05), steps=3, fixed=[0, 0, 0.43, 0, 0, 0])
    usual = 0o666 & ~umask()
    assert mode(save_npz(m, tmp_path / "one.npz")) == usual
    assert mode(save_csv(m, tmp_path / "one.csv")) == usual
    for path in save_map(m, tmp_path / "set", png=False):
        assert mode(path) == usual
    require_module("matplotlib", "pip install parastiff[plot]")
    from parastiff.workspace import plot_map

    assert mode(plot_map(m, tmp_path / "one.png")) == usual


# -- only regular files and new paths --------------------------------------------------------


def _fifo(path: Path) -> None:
    os.mkfifo(path)


def _socket(path: Path) -> None:
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(str(path))
    server.close()  # the socket file stays


@pytest.mark.parametrize(
    ("make", "kind", "is_kind"),
    [
        (_fifo, "a FIFO (named pipe)", stat.S_ISFIFO),
        (Path.mkdir, "a directory", stat.S_ISDIR),
        (_socket, "a socket", stat.S_ISSOCK),
    ],
    ids=["fifo", "directory", "socket"],
)
def test_refuses_what_is_not_a_regular_file(tmp_path, make, kind, is_kind):
    target = tmp_path / "t"  # short: a Unix socket path is limited to about 100 bytes
    make(target)
    with pytest.raises(OutputFileError) as info:
        write_bytes(target, b"data")
    assert one_line(info.value) == f"cannot write {str(target)!r}: it is {kind}, not a regular file"
    assert info.value.path == str(target)
    assert is_kind(os.lstat(target).st_mode), "the target was changed"
    assert names(tmp_path) == ["t"]


def test_refuses_a_link_to_what_is_not_a_regular_file(tmp_path):
    os.mkfifo(tmp_path / "pipe")
    (tmp_path / "link").symlink_to("pipe")
    with pytest.raises(OutputFileError, match=r"'.*link': it links to '.*pipe', a FIFO \(named pipe\), not a regular file"):
        write_text(tmp_path / "link", "x")
    assert (tmp_path / "link").is_symlink() and stat.S_ISFIFO(os.stat(tmp_path / "pipe").st_mode)
    assert names(tmp_path) == ["link", "pipe"]


@pytest.mark.skipif(IS_ROOT, reason=ROOT_REASON)
def test_refuses_a_read_only_file(tmp_path):
    target = tmp_path / "kept.csv"
    target.write_text("old")
    target.chmod(0o444)
    with pytest.raises(OutputFileError, match="it is a read-only file"):
        write_text(target, "new")
    assert target.read_text() == "old"


# -- symbolic links: written through -----------------------------------------------------------


@pytest.mark.parametrize("relative", [True, False], ids=["relative", "absolute"])
def test_a_link_is_written_through(tmp_path, relative):
    real = tmp_path / "data" / "real.csv"
    real.parent.mkdir()
    real.write_text("old")
    real.chmod(0o640)
    link = tmp_path / "link.csv"
    link.symlink_to(Path("data/real.csv") if relative else real)
    assert write_text(link, "new") == link
    assert link.is_symlink() and os.readlink(link) == (str(Path("data/real.csv")) if relative else str(real))
    assert real.read_text() == "new" and mode(real) == 0o640
    assert names(tmp_path) == ["data", "link.csv"] and names(real.parent) == ["real.csv"]


def test_a_dangling_link_creates_the_file_it_names(tmp_path):
    # Decision: the link names a path in an existing folder, so writing through it
    # creates that file, as `echo > link` would; the link stays a link.
    link = tmp_path / "link.npz"
    link.symlink_to("made.npz")
    write_bytes(link, b"content")
    assert link.is_symlink() and (tmp_path / "made.npz").read_bytes() == b"content"
    assert mode(tmp_path / "made.npz") == 0o666 & ~umask()


def test_a_dangling_link_into_a_missing_folder_is_refused(tmp_path):
    link = tmp_path / "link.npz"
    link.symlink_to(tmp_path / "gone" / "made.npz")
    with pytest.raises(OutputFileError, match=r"'.*link\.npz': its folder does not exist \('.*gone'\)"):
        write_bytes(link, b"content")
    assert names(tmp_path) == ["link.npz"]


def test_a_link_loop_is_refused(tmp_path):
    (tmp_path / "a").symlink_to("b")
    (tmp_path / "b").symlink_to("a")
    with pytest.raises(OutputFileError, match="symbolic link loop") as info:
        write_text(tmp_path / "a", "x")
    one_line(info.value)
    assert names(tmp_path) == ["a", "b"]


# -- folders -----------------------------------------------------------------------------------


def test_a_missing_folder_is_refused_not_made(tmp_path):
    target = tmp_path / "no" / "such" / "out.csv"
    with pytest.raises(OutputFileError) as info:
        write_text(target, "x")
    assert one_line(info.value) == f"cannot write {str(target)!r}: its folder does not exist ({str(target.parent)!r})"
    assert names(tmp_path) == []


def test_a_file_used_as_a_folder_is_refused(tmp_path):
    # ENOTDIR: the same refusal a read-only location gives, reproducible as root
    (tmp_path / "plain").write_text("not a folder")
    target = tmp_path / "plain" / "out.csv"
    with pytest.raises(OutputFileError, match="a part of its folder path is not a folder") as info:
        write_text(target, "x")
    one_line(info.value)
    assert names(tmp_path) == ["plain"] and (tmp_path / "plain").read_text() == "not a folder"


@pytest.mark.skipif(IS_ROOT, reason=ROOT_REASON)
def test_a_read_only_folder_is_refused(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        with pytest.raises(OutputFileError, match="permission denied") as info:
            write_text(folder / "out.csv", "x")
        one_line(info.value)
        assert names(folder) == []
    finally:
        folder.chmod(0o700)


def test_a_permission_error_is_one_line_and_leaves_nothing(tmp_path, monkeypatch):
    # As root the kernel never says EACCES here, so the refusal is simulated where the
    # temporary file is created; the message and the clean-up are what is tested.
    real_open = os.open

    def denied(path, flags, mode=0o777, **kwargs):
        if str(path).endswith(".tmp"):
            raise PermissionError(errno.EACCES, "Permission denied", path)
        return real_open(path, flags, mode, **kwargs)

    monkeypatch.setattr(files.os, "open", denied)
    with pytest.raises(OutputFileError) as info:
        write_text(tmp_path / "out.csv", "x")
    monkeypatch.undo()
    assert one_line(info.value) == f"cannot write {str(tmp_path / 'out.csv')!r}: permission denied ({str(tmp_path)!r})"
    assert names(tmp_path) == []


def test_make_folder_makes_parents_and_refuses_a_file_in_the_way(tmp_path):
    assert make_folder(tmp_path / "a" / "b") == tmp_path / "a" / "b"
    assert (tmp_path / "a" / "b").is_dir()
    make_folder(tmp_path / "a" / "b")  # already there: fine
    os.mkfifo(tmp_path / "pipe")
    with pytest.raises(OutputFileError, match=r"cannot make the folder '.*pipe': a FIFO \(named pipe\) is in the way"):
        make_folder(tmp_path / "pipe")
    (tmp_path / "plain").write_text("x")
    with pytest.raises(OutputFileError, match=r"cannot make the folder '.*plain': a regular file is in the way"):
        make_folder(tmp_path / "plain")
    (tmp_path / "dangling").symlink_to("nowhere")
    with pytest.raises(OutputFileError, match=r"cannot make the folder '.*dangling': a symbolic link is in the way"):
        make_folder(tmp_path / "dangling")


# -- several files committed together -----------------------------------------------------------


def test_a_refusal_before_the_first_replace_changes_nothing(tmp_path):
    (tmp_path / "m.npz").write_bytes(b"old npz")
    os.mkfifo(tmp_path / "m.png")
    with pytest.raises(OutputFileError, match=r"'.*m\.png': it is a FIFO") as info:
        write_together({tmp_path / "m.npz": b"new npz", tmp_path / "m.csv": "new csv", tmp_path / "m.png": b"png"})
    assert info.value.replaced == () and "mixed" not in str(info.value)
    assert (tmp_path / "m.npz").read_bytes() == b"old npz"
    assert names(tmp_path) == ["m.npz", "m.png"]


def test_a_failed_write_before_the_first_replace_changes_nothing(tmp_path):
    (tmp_path / "m.npz").write_bytes(b"old npz")
    with pytest.raises(OutputFileError, match="its folder does not exist"):
        write_together({tmp_path / "m.npz": b"new npz", tmp_path / "m.csv": "csv", tmp_path / "gone" / "m.png": b"png"})
    assert (tmp_path / "m.npz").read_bytes() == b"old npz"
    assert names(tmp_path) == ["m.npz"]


def test_a_set_left_mixed_names_what_was_replaced(tmp_path, monkeypatch):
    paths = [tmp_path / "m.npz", tmp_path / "m.csv", tmp_path / "m.png"]
    paths[1].write_text("old csv")
    real_replace = os.replace
    calls = []

    def fail_second(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(errno.EIO, "Input/output error")
        real_replace(src, dst)

    monkeypatch.setattr(files.os, "replace", fail_second)
    with pytest.raises(OutputFileError) as info:
        write_together(dict(zip(paths, [b"npz", "new csv", b"png"], strict=True)))
    monkeypatch.undo()
    message = one_line(info.value)
    assert message == (
        f"cannot write {str(paths[1])!r}: Input/output error; the output is now mixed: "
        f"replaced {str(paths[0])!r}, not replaced {str(paths[1])!r}, {str(paths[2])!r}"
    )
    assert info.value.replaced == (str(paths[0]),) and info.value.not_replaced == (str(paths[1]), str(paths[2]))
    assert paths[0].read_bytes() == b"npz" and paths[1].read_text() == "old csv"
    assert names(tmp_path) == ["m.csv", "m.npz"]


def test_the_same_file_twice_is_refused(tmp_path):
    (tmp_path / "link.csv").symlink_to("m.csv")
    with pytest.raises(OutputFileError, match=r"'.*link\.csv': it is the same file as '.*m\.csv'"):
        write_together({tmp_path / "m.csv": "a", tmp_path / "link.csv": "b"})
    assert names(tmp_path) == ["link.csv"]


def test_a_map_whose_png_cannot_be_drawn_writes_nothing(paper_mech, tmp_path, monkeypatch):
    from parastiff.workspace import plot, save_map, vwi_map

    def no_matplotlib(*args, **kwargs):
        raise OptionalDependencyError("plotting a map needs matplotlib: pip install parastiff[plot]")

    m = vwi_map(paper_mech, "xy", (-0.05, 0.05, -0.05, 0.05), steps=3, fixed=[0, 0, 0.43, 0, 0, 0])
    monkeypatch.setattr(plot, "png_bytes", no_matplotlib)
    with pytest.raises(OptionalDependencyError):
        save_map(m, tmp_path / "m")
    assert names(tmp_path) == []


# -- the CLI -----------------------------------------------------------------------------------

MAP = ["map", "paper_6sps", "--z", "0.43", "--range", "0.05", "--steps", "3", "--no-png"]


def test_cli_map_refuses_a_fifo_with_one_line(tmp_path, capsys):
    os.mkfifo(tmp_path / "m.npz")
    code = main([*MAP, "--out", str(tmp_path / "m")])
    out, err = capsys.readouterr()
    assert code == 2
    assert err == f"parastiff: error: cannot write {str(tmp_path / 'm.npz')!r}: it is a FIFO (named pipe), not a regular file\n"
    assert "wrote" not in out
    assert names(tmp_path) == ["m.npz"] and stat.S_ISFIFO(os.lstat(tmp_path / "m.npz").st_mode)


def test_cli_map_into_a_missing_folder_is_one_line(tmp_path, capsys):
    code = main([*MAP, "--out", str(tmp_path / "gone" / "m")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "its folder does not exist" in err and "Traceback" not in err
    assert names(tmp_path) == []


# -- the module itself -------------------------------------------------------------------------


def test_files_module_uses_only_the_standard_library():
    tree = ast.parse(Path(files.__file__).read_text(encoding="utf-8"))
    imported = {alias.name.split(".")[0] for node in ast.walk(tree) if isinstance(node, ast.Import) for alias in node.names}
    imported |= {
        node.module.split(".")[0] for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module
    }
    assert imported <= set(sys.stdlib_module_names), imported - set(sys.stdlib_module_names)
    relative = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.level > 0}
    assert relative == {"errors"}


def test_a_temporary_file_of_a_process_that_is_gone_is_removed_on_the_next_write(tmp_path):
    import subprocess
    import sys

    target = tmp_path / "map.npz"
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True, check=True)
    gone = tmp_path / f".map.npz.{int(dead.stdout)}.0badcafe.tmp"  # left by a writer killed with SIGKILL
    alive = tmp_path / f".map.npz.{os.getppid()}.0badbeef.tmp"  # a writer still running: left alone
    other = tmp_path / f".other.npz.{int(dead.stdout)}.0badcafe.tmp"  # another target's: not this write's business
    old_form = tmp_path / ".map.npz.deadbeef.tmp"  # the previous release's form, without a process id
    for path in (gone, alive, other, old_form):
        path.write_bytes(b"partial")
    os.utime(old_form, (0, 0))  # far older than an hour
    write_bytes(target, b"new")
    assert target.read_bytes() == b"new"
    assert not gone.exists() and not old_form.exists()
    assert alive.exists() and other.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".map.npz.")] == [alive.name]


def test_an_interrupt_during_the_commit_of_a_set_comes_after_the_whole_set(tmp_path, monkeypatch):
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        pytest.skip("signals are held only in the main thread")
    paths = [tmp_path / f"out.{suffix}" for suffix in ("npz", "csv", "png")]
    for path in paths:
        path.write_text("old")
    real_replace = os.replace
    sent = []

    def replace_after_an_interrupt(source, target):  # SIGINT arrives between the first and the second move
        if len(sent) == 1:
            os.kill(os.getpid(), signal.SIGINT)
        sent.append(target)
        real_replace(source, target)

    monkeypatch.setattr(files.os, "replace", replace_after_an_interrupt)
    with pytest.raises(KeyboardInterrupt):
        files.write_together({path: "new" for path in paths})
    assert len(sent) == 3  # every move ran before the interrupt was delivered
    assert [path.read_text() for path in paths] == ["new", "new", "new"]
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
