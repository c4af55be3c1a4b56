"""Every Python block and every command line of README.md and docs/guide.md (the README's tour of the API and the command line), run as they give it.

The fenced blocks are read from README.md and docs/guide.md at test time, so a README edit is tested
as it is: each ```python block is one case (run with ``exec`` in a fresh
namespace), each command line of a ```bash block, or of a plain ``` block that
holds parastiff command lines, is one case (``&&`` splits a line, a comment after
``#`` is dropped). A line that is neither a parastiff command nor in
:data:`EXCLUDED` fails :func:`test_every_block_and_line_is_run_or_excluded`, so
that no new line goes untested.

Substitution rule: a synopsis line's optional ``[...]`` parts are included (the
brackets dropped) and each placeholder of :data:`SUBSTITUTIONS` is replaced by a
concrete value; a placeholder with alternatives (``m|mm|um``) gives one case per
alternative (shorter lists cycle). A user's own files (``robot.urdf`` and its
``robot.parastiff.toml``) are copies of a shipped public URDF and its sidecar
(:data:`STAND_INS`, the file docs/importing.md walks through), put under the
README's names in the case's working directory.

Every command runs as a subprocess of this venv's ``parastiff`` in a fresh
``tmp_path`` with ``BROWSER=true`` (``--open`` runs ``true URL``, never a browser).
One-shot commands must exit 0 with a non-empty stdout, no traceback, and non-empty
files where an output option points. Servers (``inspect``, ``view`` without
``--static``) must print their URL, answer it with HTTP 200, stop on SIGINT with
their documented status and leave no process behind.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import psutil
import pytest

from .conftest import require_module
from .inspector_process import START_TIMEOUT, InspectorProcess

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
SOURCES = (README, ROOT / "docs" / "guide.md")
THIRD_PARTY = ROOT / "tests" / "data" / "third_party"
PARASTIFF = Path(sys.executable).parent / "parastiff"  # the README's .venv/bin/parastiff: the venv running the tests
PROGRAMS = ("parastiff", ".venv/bin/parastiff")
COMMAND_TIMEOUT = 300.0  # [s] the slowest line takes ~6 s alone here; a shared 2-core machine under a parallel test run

FENCE = re.compile(r"^```(\S*)[^\n]*\n(.*?)^```", re.M | re.S)
COMMAND_LANGS = {"bash", "sh", ""}  # a plain block counts only when it holds a parastiff command line
DATA_LANGS = {"toml", "json", "text", "xml"}  # file contents or printed output: nothing to run
EXCLUDED = {
    "bash scripts/setup.sh": "creates the venv these tests run in (as root, also installs Debian packages)",
    ".venv/bin/python -m pytest": "the test suite itself",
}
SUBSTITUTIONS = {  # placeholder -> value, or alternatives that give one case each
    "MODEL": "paper_6sps",
    "x,y,z,roll,pitch,yaw": "0,0,0.43,0,0,0",  # Table 2 pose 1
    "fx,fy,fz,mx,my,mz": "0,0,-1,0,0,0",
    "m|mm|um": ("m", "mm", "um"),
    "x,y,z|LINK": ("0,0,0.1", "leg1_rod"),  # a point of the platform frame [m], a link of paper_6sps
    "FILE": "robot.urdf",
    "OUT": "robot_out.urdf",
}
STAND_INS = {  # the README's file of a user -> the shipped file copied under that name
    "robot.urdf": THIRD_PARTY / "mlayek21_stewart" / "Stewart.urdf",
    "robot.parastiff.toml": THIRD_PARTY / "mlayek21_stewart" / "Stewart.parastiff.toml",
}
EXTRA_ARGS = {"build": ["--out", "models"]}  # `parastiff build --out`: regenerate into tmp_path, never the checkout's models/
OUTPUT_OPTIONS = ("-o", "--out", "--static")  # their value names a file, a stem of files (map, curve) or a folder (build)
SIGINT_STATUS = {"inspect": 0, "view": 130}  # inspect stops its event loop ("stopped: interrupted"); view: the CLI's KeyboardInterrupt
SLOW = {"validate", "map", "sweep", "curve"}  # OpenSees, or > 3 s here (map ~6 s, sweep ~5 s, curve ~3.5 s); servers are slow too


def blocks() -> list[tuple[str, str]]:
    """(language, text) of the fenced blocks of README.md, then docs/guide.md."""
    return [(m.group(1), m.group(2)) for source in SOURCES for m in FENCE.finditer(source.read_text(encoding="utf-8"))]


def command_lines() -> list[str]:
    """The command lines of the command blocks, comments dropped, ``a && b`` split."""
    lines = []
    for lang, text in blocks():
        if lang not in COMMAND_LANGS:
            continue
        found = [part.strip() for line in text.splitlines() for part in re.sub(r"(^|\s)#.*", "", line).split("&&") if part.strip()]
        if lang or any(line.split()[0] in PROGRAMS for line in found):
            lines.extend(found)
    return lines


def substituted(line: str) -> list[str]:
    """The concrete command lines of ``line``: optional parts included, placeholders replaced (one line per alternative)."""
    line = re.sub(r"\[([^\]]*)\]", r"\1", line)
    present = {key: value for key, value in SUBSTITUTIONS.items() if re.search(rf"(?<![\w,|]){re.escape(key)}(?![\w,|])", line)}
    count = max((len(v) for v in present.values() if isinstance(v, tuple)), default=1)
    concrete = []
    for k in range(count):
        text = line
        for key, value in present.items():
            choice = value[k % len(value)] if isinstance(value, tuple) else value
            text = re.sub(rf"(?<![\w,|]){re.escape(key)}(?![\w,|])", choice, text)
        concrete.append(text)
    return concrete


def slug(args: list[str]) -> str:
    """A short id: the words of the command, numeric values left out."""
    words = [a.lstrip("-") for a in args if not re.fullmatch(r"[\d.,:+\-e/pi]+|\w+=.*", a)]
    return re.sub(r"[^\w.]+", "-", "-".join(words))[:64]


def is_server(args: list[str]) -> bool:
    return args[0] == "inspect" or (args[0] == "view" and "--static" not in args)


def command_cases() -> list:
    cases, seen, kinds = [], set(), set()
    for line in command_lines():
        if line in EXCLUDED or line.split()[0] not in PROGRAMS:
            continue  # excluded, or an unknown line: test_every_block_and_line_is_run_or_excluded fails on it
        for text in substituted(line):
            args = shlex.split(text)[1:]
            ident, n = slug(args), 2
            while ident in seen:
                ident, n = f"{slug(args)}-{n}", n + 1
            seen.add(ident)
            # A server (a Meshcat server, the batch kernel's compilation, a stop), OpenSees or a long run is slow; so is
            # every line of a subcommand after its first, which keeps one process of each kind in the daily loop.
            slow = args[0] in SLOW or is_server(args) or args[0] in kinds
            kinds.add(args[0])
            cases.append(pytest.param(args, id=ident, marks=[pytest.mark.slow] if slow else []))
    return cases


def python_cases() -> list:
    return [pytest.param(text, id=f"python-{n}") for n, text in enumerate(t for lang, t in blocks() if lang == "python")]


def test_every_block_and_line_is_run_or_excluded():
    langs = {lang for lang, _ in blocks()}
    assert langs <= COMMAND_LANGS | DATA_LANGS | {"python"}, f"README blocks in a language this test does not run: {langs}"
    unknown = [line for line in command_lines() if line not in EXCLUDED and line.split()[0] not in PROGRAMS]
    assert not unknown, f"README command lines this test does not know how to run: {unknown}"
    assert set(EXCLUDED) <= set(command_lines()), "an exclusion no longer in README.md: drop it"
    assert command_cases() and python_cases()


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    for name, source in STAND_INS.items():
        shutil.copyfile(source, tmp_path / name)
    return tmp_path


def environment() -> dict[str, str]:
    return {**os.environ, "BROWSER": "true"}  # webbrowser runs `true URL`: no browser is opened


def written(workdir: Path, value: str) -> list[Path]:
    """The files an output option's ``value`` names: the file itself, ``value.*``, or the files under the folder ``value``."""
    target = workdir / value
    found = sorted(target.rglob("*")) if target.is_dir() else [target] if target.exists() else sorted(workdir.glob(value + ".*"))
    return [path for path in found if path.is_file()]


@pytest.mark.parametrize("args", command_cases())
def test_readme_command(args: list[str], workdir: Path):
    args = [*args, *EXTRA_ARGS.get(args[0], [])]
    if is_server(args):
        run_server(args, workdir)
        return
    before = set(workdir.rglob("*"))
    done = subprocess.run([str(PARASTIFF), *args], cwd=workdir, env=environment(), capture_output=True, text=True, timeout=COMMAND_TIMEOUT)
    assert done.returncode == 0, done.stderr  # 0 for every line shown: `check` exits 0 when the file loads
    assert done.stdout.strip(), "nothing printed"
    assert "Traceback" not in done.stderr, done.stderr
    for option, value in itertools.pairwise(args):
        if option in OUTPUT_OPTIONS:
            assert written(workdir, value), f"{option} {value}: nothing written"
    for path in set(workdir.rglob("*")) - before:
        assert path.is_dir() or path.stat().st_size > 0, f"{path.name} is empty"


class ReadmeServer(InspectorProcess):
    """A README server command as written, with :class:`InspectorProcess`'s line reading, stop and leftover check."""

    def __init__(self, args: list[str], workdir: Path) -> None:
        self.process = subprocess.Popen(
            [str(PARASTIFF), *args], cwd=workdir, env=environment(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True
        )
        deadline, self.printed, match = time.monotonic() + START_TIMEOUT, "", None
        while match is None and time.monotonic() < deadline:  # view prints its legend first, the URL last
            line = self._read_line(deadline - time.monotonic())
            if not line:
                break
            self.printed += line
            match = re.search(r"http://\S+", line)
        self.url = None if match is None else match.group(0)
        self.tree = [] if match is None else [psutil.Process(self.process.pid), *psutil.Process(self.process.pid).children(recursive=True)]


def run_server(args: list[str], workdir: Path) -> None:
    require_module("meshcat", "pip install parastiff[viewer]")
    server = ReadmeServer(args, workdir)
    try:
        assert server.url is not None, f"no URL within {START_TIMEOUT:g} s: {server.printed!r}"
        with urllib.request.urlopen(server.url, timeout=60) as reply:
            assert reply.status == 200
        # inspect --open would stop by itself 120 s after no page connected (BROWSER=true opens none): SIGINT comes first
        status = server.stop(signal.SIGINT)  # waits up to STOP_TIMEOUT (20 s, a loaded machine); a second or two here
        out, err = server.output()
        assert status == SIGINT_STATUS[args[0]], err
        assert args[0] != "inspect" or "stopped: interrupted" in out, out
        assert "Traceback" not in err, err
        assert server.leftovers() == [], "the server left processes running"
    finally:
        if server.process.poll() is None:
            os.killpg(server.process.pid, signal.SIGKILL)
            server.process.wait()
        for process in server.tree:  # the Meshcat server too, should it have outlived its parent
            with contextlib.suppress(psutil.NoSuchProcess):
                process.kill()


@pytest.mark.parametrize("code", python_cases())
def test_readme_python(code: str, tmp_path: Path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md (python block)", "exec"), {"__name__": "__readme__"})
