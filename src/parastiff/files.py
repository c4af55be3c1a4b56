"""The one writer of output files: whole or not at all, regular files and new paths only.

Every file parastiff writes (URDF models, map .npz/.csv/.png, viewer HTML) goes
through :func:`write_text`, :func:`write_bytes` or, for outputs made of several
files, :func:`write_together`. The rules:

- Whole or not at all: the payload goes to a temporary file beside the target
  (same folder, so same file system), is flushed to disk (``fsync``), then moved
  onto the target with ``os.replace``; a reader sees the old file or the new one.
- Only a regular file or a new path is written. A directory, FIFO, device or
  socket at the target is refused, and so is a file its owner made read-only.
- A symbolic link at the target is written through: the file it points to is
  replaced and the link stays a link. A dangling link creates the file it names
  when that file's folder exists.
- An existing file keeps its permission bits; a new file gets the usual
  ``0o666 & ~umask`` (the kernel applies the umask; no process-wide state is read).
- Folders are not created: a missing folder, a read-only folder or any other
  operating-system error is an :class:`~parastiff.errors.OutputFileError` with a
  one-line message naming the path; :func:`make_folder` creates an output folder
  for the callers whose argument is a folder.
- The temporary file is removed on any error, KeyboardInterrupt included. Its name
  carries the writer's process id (``.NAME.PID.XXXXXXXX.tmp``); a temporary file of a
  process that no longer runs (one killed with SIGKILL) is removed the next time its
  target is written.
- Several files are committed together: SIGINT, SIGTERM and SIGHUP are held while their
  temporary files are moved onto their targets (a few milliseconds) and delivered after,
  so an interrupt leaves the whole old set or the whole new one. SIGKILL cannot be held;
  after one in that window, the files that are new are those whose temporary file is gone.

A replaced file is a new inode: hard links to the old file keep the old content,
and its owner becomes the writing user. Standard library only.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import secrets
import signal
import stat
import threading
import time
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

from .errors import OutputFileError

__all__ = ["make_folder", "write_bytes", "write_text", "write_together"]

PathLike = str | os.PathLike[str]
Payloads = Mapping[str, bytes | str] | Mapping[Path, bytes | str] | Mapping[PathLike, bytes | str]
"""Target path -> content; text is written UTF-8 encoded."""
NEW_FILE_MODE = 0o666
"""Mode asked for a new file; the kernel takes the umask off (0o644 under the usual 022)."""

_KINDS = {
    stat.S_IFREG: "a regular file",
    stat.S_IFLNK: "a symbolic link",
    stat.S_IFDIR: "a directory",
    stat.S_IFIFO: "a FIFO (named pipe)",
    stat.S_IFCHR: "a character device",
    stat.S_IFBLK: "a block device",
    stat.S_IFSOCK: "a socket",
}
_REASONS = {
    errno.ENOENT: "its folder does not exist",
    errno.ENOTDIR: "a part of its folder path is not a folder",
    errno.EACCES: "permission denied",
    errno.EPERM: "operation not permitted",
    errno.EROFS: "the file system is read-only",
    errno.ENOSPC: "no space left on the device",
    errno.EDQUOT: "disk quota exceeded",
    errno.ELOOP: "it is a symbolic link loop",
    errno.ENAMETOOLONG: "the name is too long",
    errno.EISDIR: "it is a directory, not a regular file",
}


def write_text(path: PathLike, text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` (encoded, newlines as given) to ``path`` whole or not at all; return ``Path(path)``.

    Raises:
        OutputFileError: see the module's rules.

    """
    return write_together({path: text.encode(encoding)})[0]


def write_bytes(path: PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` whole or not at all; return ``Path(path)``.

    Raises:
        OutputFileError: see the module's rules.

    """
    return write_together({path: data})[0]


def write_together(payloads: Payloads) -> list[Path]:
    """Write several files as one output (text is UTF-8 encoded); return their paths in order.

    1. Every target is checked and every payload written to its temporary file
       (fsynced). A failure here removes the temporary files: nothing changes.
    2. The temporary files are moved onto their targets one after another. Should
       a move fail, the temporary files left are removed and the error says which
       targets were replaced and which were not.

    Raises:
        OutputFileError: a target is refused or cannot be written; when the set
            ended mixed, ``replaced`` and ``not_replaced`` name the paths.

    """
    staged: list[_Staged] = []
    try:
        seen: dict[str, Path] = {}
        for path, payload in payloads.items():
            target = _resolve(Path(path))
            if target.real in seen:
                raise OutputFileError(
                    f"cannot write {_quote(target.given)}: it is the same file as {_quote(seen[target.real])}", path=str(path)
                )
            seen[target.real] = target.given
            staged.append(_stage(target, payload.encode("utf-8") if isinstance(payload, str) else payload))
        _commit(staged)
    except BaseException:
        for item in staged:
            _discard(item.temporary)
        raise
    return [item.target.given for item in staged]


def make_folder(path: PathLike) -> Path:
    """Create the output folder ``path`` and its parents if missing; return ``Path(path)``.

    Raises:
        OutputFileError: something other than a folder is in the way, or the folder cannot be made.

    """
    folder = Path(path)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        in_the_way = os.stat(folder) if os.path.exists(folder) else os.lstat(folder)  # lstat: a dangling link
        raise OutputFileError(f"cannot make the folder {_quote(folder)}: {_kind(in_the_way)} is in the way", path=str(folder)) from None
    except OSError as exc:
        raise OutputFileError(f"cannot make the folder {_quote(folder)}: {_reason(exc)}", path=str(folder)) from None
    return folder


@dataclass(frozen=True)
class _Target:
    given: Path
    real: str  # the path written: ``given`` with every symbolic link resolved
    mode: int | None  # permission bits of the existing file, None for a new path


@dataclass
class _Staged:
    target: _Target
    temporary: str | None


def _resolve(given: Path) -> _Target:
    """Follow links, then accept a regular file the user may write, or a new path in an existing folder."""
    real = os.path.realpath(given)
    try:
        info = os.stat(real)
    except FileNotFoundError:
        return _Target(given, real, None)  # a new path; its folder is checked when the temporary file is made
    except OSError as exc:
        raise _error(given, real, exc) from None
    if not stat.S_ISREG(info.st_mode):
        raise OutputFileError(f"cannot write {_quote(given)}: {_what(given, real, _kind(info))}, not a regular file", path=str(given))
    if not os.access(real, os.W_OK):
        raise OutputFileError(f"cannot write {_quote(given)}: {_what(given, real, 'a read-only file')}", path=str(given))
    return _Target(given, real, stat.S_IMODE(info.st_mode))


def _stage(target: _Target, data: bytes) -> _Staged:
    """Write ``data`` to a new temporary file beside ``target.real`` and flush it to disk."""
    staged = _Staged(target, None)
    folder, name = os.path.split(target.real)
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_NOFOLLOW", 0)
    try:
        _remove_stale(folder or ".", name)
        for _ in range(100):
            candidate = os.path.join(folder, f".{name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")
            try:
                fd = os.open(candidate, flags, NEW_FILE_MODE)
            except FileExistsError:
                continue
            staged.temporary = candidate
            break
        else:
            raise OSError(errno.EEXIST, "no free name for a temporary file")
        try:
            if target.mode is not None:
                os.fchmod(fd, target.mode)
            view = memoryview(data)
            while view:
                view = view[os.write(fd, view) :]
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError as exc:
        _discard(staged.temporary)
        raise _error(target.given, target.real, exc) from None
    except BaseException:
        _discard(staged.temporary)
        raise
    return staged


OLD_TEMPORARY_AGE = 3600.0
"""[s] age past which a temporary file of the previous release's form (no process id) is stale."""
HELD_SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))


def _remove_stale(folder: str, name: str) -> None:
    """Remove this target's temporary files left by processes that no longer run (best effort)."""
    pattern = re.compile(rf"^\.{re.escape(name)}\.(?:(\d+)\.)?[0-9a-f]{{8}}\.tmp$")
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return
    now = time.time()
    for entry in entries:
        match = pattern.match(entry.name)
        if match is None:
            continue
        with contextlib.suppress(OSError):
            if not entry.is_file(follow_symlinks=False):
                continue
            pid = match.group(1)
            stale = _gone(int(pid)) if pid is not None else now - entry.stat(follow_symlinks=False).st_mtime > OLD_TEMPORARY_AGE
            if stale:
                os.unlink(entry.path)


def _gone(pid: int) -> bool:
    """True when no process ``pid`` runs (a process of another user counts as running)."""
    if pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except OSError:
        return False
    return False


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """Hold SIGINT, SIGTERM and SIGHUP for the duration (main thread); each one that came is raised again on the way out.

    The Python-level handlers are swapped for one that notes the signal: Python runs
    handlers in the main thread whichever thread the system delivered the signal to, so
    the hold works in a process with other threads too.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []
    previous = {number: signal.signal(number, lambda signum, frame: pending.append(signum)) for number in HELD_SIGNALS}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, signal.SIG_DFL if handler is None else handler)
        for number in dict.fromkeys(pending):
            signal.raise_signal(number)


def _commit(staged: list[_Staged]) -> None:
    """Move every temporary file onto its target, in order, with the interrupting signals held; report a mixed set."""
    with _signals_held():
        _move_all(staged)
    for folder in dict.fromkeys(os.path.dirname(item.target.real) for item in staged):
        _sync_folder(folder)


def _move_all(staged: list[_Staged]) -> None:
    """The moves of :func:`_commit`."""
    for done, item in enumerate(staged):
        target = item.target
        try:
            _recheck(target)
            os.replace(str(item.temporary), target.real)
        except (OSError, OutputFileError) as exc:
            cause = exc if isinstance(exc, OutputFileError) else _error(target.given, target.real, exc)
            replaced = [s.target.given for s in staged[:done]]
            if not replaced:
                raise cause from None
            not_replaced = [s.target.given for s in staged[done:]]
            raise OutputFileError(
                f"{cause}; the output is now mixed: replaced {_names(replaced)}, not replaced {_names(not_replaced)}",
                path=str(target.given),
                replaced=[str(p) for p in replaced],
                not_replaced=[str(p) for p in not_replaced],
            ) from None
        item.temporary = None


def _recheck(target: _Target) -> None:
    """Refuse a target that turned into something other than a regular file since it was checked."""
    try:
        info = os.lstat(target.real)
    except FileNotFoundError:
        return
    if not stat.S_ISREG(info.st_mode):
        raise OutputFileError(f"cannot write {_quote(target.given)}: it became {_kind(info)} while being written", path=str(target.given))


def _sync_folder(folder: str) -> None:
    """Flush the folder entry of a replaced file to disk, where the system allows it."""
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass  # some file systems do not sync folders; the data itself is already on disk
    finally:
        os.close(fd)


def _discard(temporary: str | None) -> None:
    if temporary is not None:
        try:
            os.unlink(temporary)
        except FileNotFoundError:
            pass


def _kind(info: os.stat_result) -> str:
    return _KINDS.get(stat.S_IFMT(info.st_mode), "a file of an unusual kind")


def _what(given: Path, real: str, kind: str) -> str:
    """'it is a directory', or 'it links to /x/y, a directory' for a link."""
    if not os.path.islink(given):
        return f"it is {kind}"
    return f"it links to {_quote(real)}, {kind}"


def _reason(exc: OSError) -> str:
    return _REASONS.get(exc.errno or 0, exc.strerror or str(exc))


def _error(given: Path, real: str, exc: OSError) -> OutputFileError:
    reason = _reason(exc)
    if exc.errno in (errno.ENOENT, errno.ENOTDIR, errno.EACCES, errno.EPERM):
        folder = os.path.dirname(real)
        reason = f"{reason} ({_quote(folder)})"
    elif os.path.islink(given):
        reason = f"{reason} (it links to {_quote(real)})"
    return OutputFileError(f"cannot write {_quote(given)}: {reason}", path=str(given))


def _quote(path: PathLike) -> str:
    """The path in quotes, escaped so that the message stays one line."""
    return repr(os.fspath(path))


def _names(paths: Iterable[Path]) -> str:
    return ", ".join(_quote(p) for p in paths)
