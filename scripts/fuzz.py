"""Fuzz parastiff's model-file reading: mutated URDFs and TOML sidecars, each loaded and analysed in its own process.

    python scripts/fuzz.py --cases 4000 --seed 1            # the full run
    python scripts/fuzz.py --cases 200 --seed 7 --keep DIR  # keep the failing cases in DIR
    python scripts/fuzz.py --http 400 --seed 1              # the inspector over HTTP (scripts/fuzz_http.py)

The corpus starts from the built-in models (``models/*.urdf``, with their extension
elements) and from a few of them split into a bare URDF and a TOML sidecar. Each
case applies one mutation kind (see :data:`KINDS`) and is run in a forked child
with a time limit and an address-space limit, which calls ``parastiff.load(path,
sidecar=...)``, analyses the home pose and runs ``analyze_many`` on a few poses.

Each case is classified:

- ``loaded``: the model loaded (the analyses may have raised a ParastiffError);
- ``clean``: a ParastiffError whose message is one line of at most 300 characters (the
  file name it starts with left out of the count: it is as long as the temporary directory's);
- ``long_message``: a ParastiffError with a longer (or multi-line) message;
- ``crash``: any other exception (its type and the head of its message are kept);
- ``hang``: the child ran out of time;
- ``signal``: the child died of a signal (or exited without reporting).

A sample of the cases also goes through the command line (``python -m parastiff
analyze FILE --sidecar ...``): an error must exit with status 2 and print exactly
one line on stderr (warnings aside), no traceback and nothing from C++.

Every file is written under a temporary directory (removed at the end unless
``--keep`` is given, where the failing cases are copied).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import re
import resource
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter, defaultdict
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

for _variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")  # no BLAS threads in the parent: its forked children could deadlock on them

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "models"

TIME_LIMIT = 20.0
"""Seconds a case may run before it counts as a hang."""

MEMORY_LIMIT = 2 * 1024**3
"""Address-space limit of a case's process [bytes] (RLIMIT_AS)."""

MESSAGE_LIMIT = 300
"""Longest error message [characters] that counts as clean."""

WRENCH = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0]
OFFSETS = [[0, 0, 0, 0, 0, 0], [0.005, 0, 0, 0, 0, 0], [0, -0.005, 0.01, 0, 0, 0], [0, 0, 0, 0.02, -0.01, 0.03]]
"""Poses of the batch run, as offsets [m, rad] from the home pose."""

SIDECAR_MODELS = ("hexapod_6ups", "stewart_6_3", "paper_6sps", "spherical_3ups_3us")
"""Models also split into a bare URDF and a TOML sidecar."""

BAD_VALUES = ("nan", "inf", "-inf", "-0", "0", "1e308", "-1e308", "1e300", "", "1" + "0" * 400, "1e-320", "abc", "0x10", "1e6")
"""What a numeric attribute or sidecar value is replaced by."""


# ---------------------------------------------------------------- the seeds


@dataclass
class Seed:
    """A valid model: URDF text and, for a split model, its sidecar text."""

    name: str
    urdf: str
    sidecar: str | None = None


def extension_free(text: str) -> str:
    """The URDF tree alone: every parastiff element removed."""
    return re.sub(r"<loop_closure.*?</loop_closure>|<limb .*?</limb>|<platform [^>]*/>|<joint_axes [^>]*/>", "", text, flags=re.S)


def sidecar_from(text: str) -> str:
    """A TOML sidecar with the closures, limbs and platform of a URDF's extension elements."""
    platform = re.search(r'<platform link="([^"]+)" xyz="([^"]+)"/>', text)
    assert platform is not None
    lines = ["[platform]", f'link = "{platform.group(1)}"', f"xyz = [{', '.join(platform.group(2).split())}]", ""]
    for name, kind, link1, xyz1, link2, xyz2 in re.findall(
        r'<loop_closure name="([^"]+)" type="([^"]+)">\s*<link1 link="([^"]+)" xyz="([^"]+)"/>\s*<link2 link="([^"]+)" xyz="([^"]+)"/>',
        text,
    ):
        lines += [
            "[[closure]]",
            f'name = "{name}"',
            f'type = "{kind}"',
            f'link1 = "{link1}"',
            f"xyz1 = [{', '.join(xyz1.split())}]",
            f'link2 = "{link2}"',
            f"xyz2 = [{', '.join(xyz2.split())}]",
            "",
        ]
    for attributes, body in re.findall(r"<limb ([^>]*)>(.*?)</limb>", text, flags=re.S):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', attributes))
        young = re.search(r'young="([^"]+)"', body)
        shear = re.search(r'shear="([^"]+)"', body)
        section = re.search(r'<section (diameter|area)="([^"]+)"', body)
        assert young is not None and section is not None
        lines += ["[[limb]]", f'name = "{attrs["name"]}"']
        lines.append(f'closure = "{attrs["closure"]}"' if "closure" in attrs else "carries_platform = true")
        lines.append(f"young = {float(young.group(1))!r}")
        if shear is not None:
            lines.append(f"shear = {float(shear.group(1))!r}")
        lines += [f"{section.group(1)} = {float(section.group(2))!r}", ""]
    return "\n".join(lines)


def seeds() -> list[Seed]:
    """The built-in models, and a few of them as URDF + sidecar."""
    out = []
    for path in sorted(MODELS.glob("*.urdf")):
        text = path.read_text(encoding="utf-8")
        out.append(Seed(path.stem, text))
        if path.stem in SIDECAR_MODELS:
            out.append(Seed(path.stem + "_sidecar", extension_free(text), sidecar_from(text)))
    return out


# ---------------------------------------------------------------- the mutations


@dataclass
class Case:
    """One fuzz case: the files to write and how it was made."""

    index: int
    kind: str
    seed: str
    urdf: bytes
    sidecar: bytes | None = None
    urdf_name: str = "model.urdf"
    note: str = ""


Mutation = Callable[[random.Random, Seed], tuple[bytes, bytes | None, str]]
"""(rng, seed) -> (URDF bytes, sidecar bytes or None, a note)."""

_NUMERIC_ATTRIBUTE = re.compile(
    r'\b(xyz|rpy|young|shear|diameter|area|tolerance|lower|upper|effort|velocity|value|mass|radius|length|ixx|iyy|izz)="([^"]*)"'
)
_SIDECAR_NUMBER = re.compile(r"^(\s*[\w]+\s*=\s*)(\[[^\]]*\]|[-+0-9.eE]+)\s*$", re.M)


def _encode(text: str) -> bytes:
    return text.encode("utf-8")


def _sidecar(seed: Seed) -> bytes | None:
    return None if seed.sidecar is None else _encode(seed.sidecar)


def _target(rng: random.Random, seed: Seed) -> str:
    """Which file to mutate: the sidecar (when there is one) half of the time."""
    return "sidecar" if seed.sidecar is not None and rng.random() < 0.5 else "urdf"


def _split(rng: random.Random, seed: Seed, mutate: Callable[[bytes], bytes]) -> tuple[bytes, bytes | None, str]:
    which = _target(rng, seed)
    urdf, sidecar = _encode(seed.urdf), _sidecar(seed)
    if which == "sidecar":
        assert sidecar is not None
        return urdf, mutate(sidecar), "sidecar"
    return mutate(urdf), sidecar, "urdf"


def byte_flip(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    def mutate(data: bytes) -> bytes:
        out = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            i = rng.randrange(len(out))
            out[i] ^= 1 << rng.randrange(8)
        return bytes(out)

    return _split(rng, seed, mutate)


def truncation(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    return _split(rng, seed, lambda data: data[: rng.randrange(len(data))])


def non_utf8(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    bad = rng.choice([b"\xff", b"\xc3\x28", b"\xe2\x82", b"\xed\xa0\x80", b"\xf8\x88\x80\x80\x80", b"\x80\x80\x80", b"\xfe\xff"])

    def mutate(data: bytes) -> bytes:
        i = rng.randrange(len(data))
        return data[:i] + bad + data[i:]

    return _split(rng, seed, mutate)


def attribute_value(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    matches = list(_NUMERIC_ATTRIBUTE.finditer(seed.urdf))
    match = rng.choice(matches)
    value = rng.choice(BAD_VALUES)
    parts = match.group(2).split()
    if match.group(1) in ("xyz", "rpy") and parts and rng.random() < 0.6:  # one component of a vector
        parts[rng.randrange(len(parts))] = value or "0"
        value = " ".join(parts)
    text = seed.urdf[: match.start(2)] + value + seed.urdf[match.end(2) :]
    return _encode(text), _sidecar(seed), f"{match.group(1)}={value[:40]!r}"


def joint_axis(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    axes = list(re.finditer(r'<axis xyz="([^"]*)"', seed.urdf))
    match = rng.choice(axes)
    value = rng.choice(["0 0 0", "1e308 0 0", "1e308 1e308 0", "nan 0 1", "0 inf 0", "1e-300 0 0", "1e-320 0 0", "-0 -0 -0", "1 0"])
    text = seed.urdf[: match.start(1)] + value + seed.urdf[match.end(1) :]
    return _encode(text), _sidecar(seed), f"axis={value!r}"


def sidecar_value(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    if seed.sidecar is None:
        return attribute_value(rng, seed)
    matches = list(_SIDECAR_NUMBER.finditer(seed.sidecar))
    match = rng.choice(matches)
    toml_values = ["nan", "inf", "-inf", "-0.0", "0", "1e308", "1e300", '""', "1" + "0" * 400, "1e-320", "true", "{}", "[]"]
    value = rng.choice(toml_values)
    if match.group(2).startswith("[") and rng.random() < 0.6:
        parts = [p.strip() for p in match.group(2).strip("[]").split(",")]
        parts[rng.randrange(len(parts))] = value
        value = "[" + ", ".join(parts) + "]"
    text = seed.sidecar[: match.start(2)] + value + seed.sidecar[match.end(2) :]
    return _encode(seed.urdf), _encode(text), f"{match.group(1).strip()} {value[:40]}"


def cycle(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    joints = list(re.finditer(r'<parent link="([^"]+)"/>\s*<child link="([^"]+)"/>', seed.urdf))
    match = rng.choice(joints)
    if rng.random() < 0.5:  # the child made its own parent
        text = seed.urdf[: match.start(1)] + match.group(2) + seed.urdf[match.end(1) :]
        note = f"{match.group(2)} its own parent"
    else:  # the root made the child of a link below it
        text = seed.urdf[: match.start(2)] + "base" + seed.urdf[match.end(2) :]
        note = f"base made the child of {match.group(1)}"
    return _encode(text), _sidecar(seed), note


def missing_link(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    links = list(re.finditer(r'<link name="([^"]+)"\s*/>|<link name="([^"]+)">.*?</link>', seed.urdf, flags=re.S))
    match = rng.choice(links)
    text = seed.urdf[: match.start()] + seed.urdf[match.end() :]
    return _encode(text), _sidecar(seed), f"link {match.group(1) or match.group(2)} deleted"


def _after_declaration(text: str) -> tuple[str, str]:
    """The XML declaration (and comment) and the rest."""
    i = text.index("<robot")
    return text[:i], text[i:]


def xml_threat(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    head, body = _after_declaration(seed.urdf)
    head = head.split("?>", 1)[0] + "?>\n" if "?>" in head else ""
    bomb = '<!DOCTYPE robot [<!ENTITY a "aaaaaaaaaa">' + "".join(
        f'<!ENTITY {c} "{("&" + p + ";") * 10}">' for p, c in zip("abcdefgh", "bcdefghi", strict=True)
    )
    threats = {
        "entity bomb": bomb + "]>",
        "external entity": '<!DOCTYPE robot [<!ENTITY ext SYSTEM "file:///etc/hostname">]>',
        "external DTD": '<!DOCTYPE robot SYSTEM "http://127.0.0.1:9/robot.dtd">',
        "parameter entity": '<!DOCTYPE robot [<!ENTITY % p SYSTEM "file:///etc/hostname"> %p;]>',
        "internal DTD": "<!DOCTYPE robot [<!ELEMENT robot ANY>]>",
        "quadratic blowup": '<!DOCTYPE robot [<!ENTITY a "' + "x" * 100000 + '">]>',
    }
    name = rng.choice(sorted(threats))
    reference = {"entity bomb": "&i;", "external entity": "&ext;", "quadratic blowup": "&a;" * 1000}.get(name, "")
    body = body.replace('<robot name="', f'<robot note="{reference}" name="', 1) if reference else body
    return _encode(head + threats[name] + "\n" + body), _sidecar(seed), name


def many_attributes(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    count = rng.choice([100_000, 20_000])
    attributes = " ".join(f'a{i}="{i}"' for i in range(count))
    tag = rng.choice(["<robot ", "<link ", "<joint "])
    i = seed.urdf.index(tag) + len(tag)
    return _encode(seed.urdf[:i] + attributes + " " + seed.urdf[i:]), _sidecar(seed), f"{count} attributes on {tag.strip()}>"


def deep_nesting(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    depth = rng.choice([100_000, 10_000, 2_000])
    i = seed.urdf.index("</robot>")
    nested = "<x>" * depth + "</x>" * depth
    return _encode(seed.urdf[:i] + nested + seed.urdf[i:]), _sidecar(seed), f"{depth} levels"


def huge_attribute(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    matches = list(_NUMERIC_ATTRIBUTE.finditer(seed.urdf))
    match = rng.choice(matches)
    value = rng.choice(["1" * 10_000_000, "1 " * 5_000_000, "x" * 10_000_000])
    text = seed.urdf[: match.start(2)] + value + seed.urdf[match.end(2) :]
    return _encode(text), _sidecar(seed), f"10 MB {match.group(1)}"


def huge_file(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    padding = "<!--" + " " * (65 * 1024 * 1024) + "-->"
    i = seed.urdf.index("</robot>")
    return _encode(seed.urdf[:i] + padding + seed.urdf[i:]), _sidecar(seed), "65 MiB comment"


def _sidecar_or_blank(seed: Seed) -> str:
    return seed.sidecar if seed.sidecar is not None else ""


def toml_deep(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    depth = rng.choice([100_000, 10_000, 1_000])
    opening, closing = rng.choice([("[", "]"), ("{a = ", "}")])
    key = rng.choice(["axis_tolerance", "deep"])
    text = f"{key} = {opening * depth}1{closing * depth}\n" + _sidecar_or_blank(seed)
    urdf = seed.urdf if seed.sidecar is not None else extension_free(seed.urdf)
    return _encode(urdf), _encode(text), f"{depth} levels of {opening.strip()}"


def toml_huge_string(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    size = rng.choice([10_000_000, 1_000_000])
    key = rng.choice(["unit", "[platform] link", "[[limb]] name", "unknown"])
    base = _sidecar_or_blank(seed)
    long = "x" * size
    if key == "unit":
        text = f'unit = "{long}"\n' + base
    elif key == "unknown":
        text = f'{long[:100000]} = "{long}"\n' + base
    elif key == "[platform] link":
        text = re.sub(r'(?m)^link = "[^"]*"', lambda _: f'link = "{long}"', base, count=1) or f'[platform]\nlink = "{long}"\n'
    else:
        text = re.sub(r'(?m)^name = "leg', lambda _: f'name = "{long}', base, count=1) or f'[[limb]]\nname = "{long}"\n'
    urdf = seed.urdf if seed.sidecar is not None else extension_free(seed.urdf)
    return _encode(urdf), _encode(text), f"{size} character string in {key}"


def long_file_name(rng: random.Random, seed: Seed) -> tuple[bytes, bytes | None, str]:
    return _encode(seed.urdf), _sidecar(seed), "long name"


KINDS: dict[str, tuple[Mutation, float]] = {
    "byte_flip": (byte_flip, 6),
    "truncation": (truncation, 5),
    "non_utf8": (non_utf8, 5),
    "attribute_value": (attribute_value, 8),
    "joint_axis": (joint_axis, 3),
    "sidecar_value": (sidecar_value, 6),
    "cycle": (cycle, 2),
    "missing_link": (missing_link, 2),
    "xml_threat": (xml_threat, 2),
    "many_attributes": (many_attributes, 0.5),
    "deep_nesting": (deep_nesting, 0.5),
    "huge_attribute": (huge_attribute, 0.5),
    "huge_file": (huge_file, 0.1),
    "toml_deep": (toml_deep, 0.7),
    "toml_huge_string": (toml_huge_string, 0.5),
    "long_file_name": (long_file_name, 0.3),
}
"""Mutation kind -> (function, relative weight)."""


def generate(count: int, seed: int) -> Iterator[Case]:
    """``count`` cases, the same for the same ``seed``; every kind at least once when count allows."""
    rng = random.Random(seed)
    bases = seeds()
    names = list(KINDS)
    weights = [KINDS[k][1] for k in names]
    for index in range(count):
        kind = names[index] if index < len(names) and count >= 4 * len(names) else rng.choices(names, weights)[0]
        base = rng.choice(bases)
        case_rng = random.Random(rng.getrandbits(64))
        urdf, sidecar, note = KINDS[kind][0](case_rng, base)
        name = "model.urdf"
        if kind == "long_file_name":
            name = "m" * case_rng.choice([246, 251, 300, 4000]) + ".urdf"
        yield Case(index, kind, base.name, urdf, sidecar, name, note)


# ---------------------------------------------------------------- running one case


@dataclass
class Outcome:
    """What became of one case."""

    case: Case
    result: str
    detail: str = ""
    seconds: float = 0.0
    files: list[Path] = field(default_factory=list)


def write_case(case: Case, folder: Path) -> tuple[Path, Path | None]:
    """Write the case's files into ``folder`` (its own), returning the URDF path (possibly unwritable) and the sidecar's."""
    folder.mkdir(parents=True, exist_ok=True)
    urdf = folder / case.urdf_name
    try:
        urdf.write_bytes(case.urdf)
    except OSError:
        pass  # a name the file system refuses: the loader must say so
    sidecar = None
    if case.sidecar is not None:
        sidecar = folder / "model.parastiff.toml.in"
        sidecar.write_bytes(case.sidecar)
    return urdf, sidecar


def _child(urdf: Path, sidecar: Path | None, write_fd: int) -> None:
    """Load and analyse in the forked child; write one JSON line to ``write_fd``."""
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    import warnings

    import numpy as np

    import parastiff

    warnings.simplefilter("ignore")
    report: dict[str, str]
    try:
        try:
            mech = parastiff.load(urdf, sidecar=sidecar)
        except parastiff.ParastiffError as exc:
            report = _error_report(exc, urdf.parent)
        else:
            report = {"result": "loaded", "detail": ""}
            for analysis in (
                lambda: mech.at(mech.home_pose).analyze(WRENCH),
                lambda: mech.analyze_many(mech.home_pose.as_vector() + np.asarray(OFFSETS, dtype=float), WRENCH),
            ):
                try:
                    analysis()
                except parastiff.ParastiffError as exc:  # the model loaded: a clean error of the analysis counts as loaded
                    error = _error_report(exc, urdf.parent)
                    if error["result"] != "clean":
                        report = error
    except BaseException as exc:  # noqa: BLE001 - a crash is what is being looked for
        report = {"result": "crash", "detail": f"{type(exc).__name__}: {str(exc)[:160]}"}
    os.write(write_fd, (json.dumps(report) + "\n").encode())


_FILE_NAME_HEAD = re.compile(r"^\S*?(\.urdf|\.toml\.in)( \(\d+ characters\))?: ")


def _error_report(exc: BaseException, folder: Path) -> dict[str, str]:
    """The class of an error: clean, or long_message when over :data:`MESSAGE_LIMIT` characters past the file name it starts with."""
    message = str(exc)
    if message.startswith(str(folder)[:20]):  # the file name's length is the temporary directory's, not the message's
        message = _FILE_NAME_HEAD.sub("", message, count=1)
    if "\n" in message or len(message) > MESSAGE_LIMIT:
        return {"result": "long_message", "detail": f"{type(exc).__name__} ({len(message)} characters): {message[:160]!r}"}
    return {"result": "clean", "detail": f"{type(exc).__name__}: {message[:160]}"}


class Running:
    """A forked child running one case."""

    def __init__(self, case: Case, folder: Path) -> None:
        self.case = case
        self.folder = folder
        urdf, sidecar = write_case(case, folder)
        read_fd, write_fd = os.pipe()
        self.start = time.monotonic()
        pid = os.fork()
        if pid == 0:  # the child
            os.close(read_fd)
            code = 0
            try:
                _child(urdf, sidecar, write_fd)
            except BaseException:  # noqa: BLE001
                code = 3
            os._exit(code)
        os.close(write_fd)
        self.pid = pid
        self.read_fd = read_fd
        self.buffer = b""

    def poll(self) -> Outcome | None:
        """The outcome once the child is done (or out of time), else None."""
        ready, _, _ = select.select([self.read_fd], [], [], 0)
        if ready:
            chunk = os.read(self.read_fd, 65536)
            self.buffer += chunk
            if chunk:
                return None
        elapsed = time.monotonic() - self.start
        done, status = os.waitpid(self.pid, os.WNOHANG)
        if done == 0:
            if elapsed > TIME_LIMIT:
                os.kill(self.pid, signal.SIGKILL)
                os.waitpid(self.pid, 0)
                os.close(self.read_fd)
                return Outcome(self.case, "hang", f"over {TIME_LIMIT:g} s", elapsed)
            return None
        while True:
            chunk = os.read(self.read_fd, 65536)
            if not chunk:
                break
            self.buffer += chunk
        os.close(self.read_fd)
        if os.WIFSIGNALED(status):
            return Outcome(self.case, "signal", f"signal {signal.Signals(os.WTERMSIG(status)).name}", elapsed)
        try:
            report = json.loads(self.buffer.decode())
        except ValueError:
            return Outcome(self.case, "signal", f"exit status {os.WEXITSTATUS(status)} without a report", elapsed)
        return Outcome(self.case, report["result"], report["detail"], elapsed)


def run_cases(cases: Iterator[Case], workdir: Path, jobs: int, progress: bool = False) -> list[Outcome]:
    """Run every case, ``jobs`` children at a time; each case's files in their own folder under ``workdir``."""
    import numpy  # noqa: F401 - imported once here, so that every forked child has them
    import pinocchio  # noqa: F401

    import parastiff
    import parastiff.batch  # noqa: F401
    import parastiff.importing  # noqa: F401
    import parastiff.kinematics  # noqa: F401

    parastiff.model.builtin.builtin_names()
    pending = iter(cases)
    running: list[Running] = []
    outcomes: list[Outcome] = []
    exhausted = False
    while running or not exhausted:
        while not exhausted and len(running) < jobs:
            case = next(pending, None)
            if case is None:
                exhausted = True
                break
            running.append(Running(case, workdir / f"case{case.index:05d}"))
        for child in list(running):
            outcome = child.poll()
            if outcome is not None:
                running.remove(child)
                outcomes.append(outcome)
                if outcome.result in ("loaded", "clean"):
                    shutil.rmtree(child.folder, ignore_errors=True)
                if progress and len(outcomes) % 100 == 0:
                    print(f"  {len(outcomes)} cases", file=sys.stderr, flush=True)
        if running:
            select.select([c.read_fd for c in running], [], [], 0.05)
    return sorted(outcomes, key=lambda o: o.case.index)


# ---------------------------------------------------------------- the command line


FAILURES = ("crash", "hang", "signal", "long_message")


def cli_check(case: Case, folder: Path, timeout: float = 60.0) -> str | None:
    """Run ``python -m parastiff analyze`` on the case; None when it behaved, else what was wrong."""
    urdf, sidecar = write_case(case, folder)
    command = [sys.executable, "-m", "parastiff", "analyze", str(urdf)]
    if sidecar is not None:
        command += ["--sidecar", str(sidecar)]
    import parastiff

    env = {**os.environ, "PYTHONPATH": str(Path(parastiff.__file__).resolve().parents[1])}  # the parastiff this script runs
    try:
        done = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=timeout, env=env, cwd=folder)
    except subprocess.TimeoutExpired:
        return f"no answer in {timeout:g} s"
    lines = [line for line in done.stderr.splitlines() if not line.startswith("parastiff: warning: ")]
    if "Traceback" in done.stderr:
        return "traceback: " + done.stderr.strip().splitlines()[-1][:160]
    if done.returncode == 0:
        return None if not lines else f"exit 0 with stderr {lines[0][:160]!r}"
    if done.returncode != 2:
        return f"exit status {done.returncode}: {done.stderr.strip()[:160]!r}"
    if len(lines) != 1:
        return f"{len(lines)} lines on stderr: {done.stderr[:160]!r}"
    # the line past "parastiff: error: " and the file name: the name's length is the temporary directory's, not the message's
    message = _FILE_NAME_HEAD.sub("", lines[0].removeprefix("parastiff: error: "), count=1)
    if not lines[0].startswith("parastiff: error: ") or len(message) > MESSAGE_LIMIT:
        return f"stderr line {lines[0][:160]!r} ({len(lines[0])} characters)"
    if done.stdout.strip():
        return f"an error, and stdout {done.stdout[:160]!r}"
    return None


def cli_sample(cases: list[Case], count: int, seed: int) -> list[Case]:
    """``count`` cases for the command line, from as many kinds as possible (the slow ones left out)."""
    rng = random.Random(seed + 1)
    by_kind: dict[str, list[Case]] = defaultdict(list)
    for case in cases:
        if case.kind not in ("huge_file",):
            by_kind[case.kind].append(case)
    picked: list[Case] = []
    while len(picked) < count and any(by_kind.values()):
        for kind in sorted(by_kind):
            if by_kind[kind] and len(picked) < count:
                picked.append(by_kind[kind].pop(rng.randrange(len(by_kind[kind]))))
    return picked


@dataclass
class Summary:
    """The counts of a run."""

    outcomes: list[Outcome]
    cli: list[tuple[Case, str | None]]

    @property
    def counts(self) -> Counter[str]:
        return Counter(o.result for o in self.outcomes)

    def failures(self) -> list[Outcome]:
        return [o for o in self.outcomes if o.result in FAILURES]

    def cli_failures(self) -> list[tuple[Case, str]]:
        return [(c, why) for c, why in self.cli if why is not None]

    def table(self) -> str:
        results = ["loaded", "clean", *FAILURES]
        kinds = sorted({o.case.kind for o in self.outcomes})
        per_kind = {k: Counter(o.result for o in self.outcomes if o.case.kind == k) for k in kinds}
        width = max(len(k) for k in kinds) if kinds else 4
        lines = [f"{'kind':<{width}}  " + "  ".join(f"{r:>12}" for r in results)]
        for k in kinds:
            lines.append(f"{k:<{width}}  " + "  ".join(f"{per_kind[k][r]:>12}" for r in results))
        total = self.counts
        lines.append(f"{'total':<{width}}  " + "  ".join(f"{total[r]:>12}" for r in results))
        cli_bad = len(self.cli_failures())
        lines.append(f"command line: {len(self.cli)} cases, {cli_bad} misbehaved")
        return "\n".join(lines)


def fuzz(count: int, seed: int, workdir: Path, jobs: int = 2, cli_cases: int = 0, progress: bool = False) -> Summary:
    """Generate and run ``count`` cases (and ``cli_cases`` of them through the command line) under ``workdir``."""
    cases = list(generate(count, seed))
    outcomes = run_cases(iter(cases), workdir / "cases", jobs, progress)
    cli = [(case, cli_check(case, workdir / "cli" / f"case{case.index:05d}")) for case in cli_sample(cases, cli_cases, seed)]
    for case, why in cli:
        if why is None:
            shutil.rmtree(workdir / "cli" / f"case{case.index:05d}", ignore_errors=True)
    for outcome in outcomes:
        outcome.files = sorted((workdir / "cases" / f"case{outcome.case.index:05d}").glob("*"))
    return Summary(outcomes, cli)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=400, help="number of cases (default 400; 4000 is the full run)")
    parser.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    parser.add_argument("--jobs", type=int, default=2, help="children run at a time (default 2)")
    parser.add_argument("--cli", type=int, default=None, help="cases also run through the command line (default cases/20)")
    parser.add_argument("--keep", type=Path, default=None, help="copy the failing cases into this folder")
    parser.add_argument("--kind", action="append", choices=sorted(KINDS), help="only these mutation kinds (repeatable)")
    parser.add_argument("--http", type=int, default=None, metavar="N", help="fuzz the inspector over HTTP with N requests instead")
    args = parser.parse_args(argv)
    if args.http is not None:
        from fuzz_http import run_http  # beside this script

        return run_http(args.http, args.seed)
    cli_cases = args.cli if args.cli is not None else max(1, args.cases // 20)
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="parastiff-fuzz-") as tmp:
        workdir = Path(tmp)
        if args.kind:
            KINDS.update({k: (v[0], v[1] if k in args.kind else 0.0) for k, v in KINDS.items()})
        summary = fuzz(args.cases, args.seed, workdir, args.jobs, cli_cases, progress=True)
        print(summary.table())
        for outcome in summary.failures():
            o = outcome
            print(f"{o.result}: case{o.case.index:05d} {o.case.kind} ({o.case.seed}; {o.case.note}) {o.detail}")
        for case, why in summary.cli_failures():
            print(f"command line: case{case.index:05d} {case.kind} ({case.seed}; {case.note}) {why}")
        if args.keep is not None:
            for outcome in summary.failures():
                folder = workdir / "cases" / f"case{outcome.case.index:05d}"
                if folder.exists():
                    shutil.copytree(folder, args.keep / folder.name, dirs_exist_ok=True)
            for case, _ in summary.cli_failures():
                folder = workdir / "cli" / f"case{case.index:05d}"
                if folder.exists():
                    shutil.copytree(folder, args.keep / ("cli_" + folder.name), dirs_exist_ok=True)
    print(f"{args.cases} cases, seed {args.seed}, {time.monotonic() - started:.0f} s")
    return 1 if summary.failures() or summary.cli_failures() else 0


if __name__ == "__main__":
    raise SystemExit(main())
