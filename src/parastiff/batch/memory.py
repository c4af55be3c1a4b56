"""Memory a batched analysis needs, checked against what the machine and its cgroup leave free, before anything is allocated.

Needed bytes [B] for N poses of n limbs, chunk C (the poses of one kernel call):

    N (65 + 288 [K asked] + 8 n [forces asked] + 48 [input copied to float64] + 48 [coordinates solved])
      + min(N, C) 100 n                    [Newton temporaries, coordinates solved]
      + min(N, C, 32768) (600 + 400 n)     [numpy kernel temporaries]

(65 B: status 1, VWI 8, deflection 48, condition number 8; the temporaries measured
with tracemalloc on the built-in models, ~420 B and ~2400 B a pose for 6 limbs,
rounded up). Available bytes: min(MemAvailable of /proc/meminfo, the cgroup's
limit minus its usage) -- cgroup v2 ``/sys/fs/cgroup/memory.max`` and
``memory.current``, v1 ``/sys/fs/cgroup/memory/memory.limit_in_bytes`` and
``memory.usage_in_bytes``. These files are only read; a missing or unreadable one
leaves that bound out (no bound at all: no check). The cgroup's usage counts its
page cache, so the check errs on the side of refusing. Needs under 64 MiB are not
checked (the files cost more to read than such a call takes). A call may take at most
a share of what is available, :data:`DEFAULT_SHARE` (a half: the rest of the machine, and
what the caller does with the results, need memory too), or the share set in the
environment variable ``PARASTIFF_MEMORY_SHARE`` (a number in (0, 1]).
"""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import InvalidInputError, MemoryLimitError

MEMINFO = Path("/proc/meminfo")
CGROUP_V2 = (Path("/sys/fs/cgroup/memory.max"), Path("/sys/fs/cgroup/memory.current"))
CGROUP_V1 = (Path("/sys/fs/cgroup/memory/memory.limit_in_bytes"), Path("/sys/fs/cgroup/memory/memory.usage_in_bytes"))
UNLIMITED_V1 = 1 << 62
"""cgroup v1 writes "no limit" as a number near 2^63; anything above this is taken as none."""

DEFAULT_SHARE = 0.5
"""The share of the available memory one batched call may take, unless ``PARASTIFF_MEMORY_SHARE`` says otherwise."""
SHARE_VARIABLE = "PARASTIFF_MEMORY_SHARE"

CHECK_FROM = 1 << 26
"""Needs below this [B] (64 MiB) are not checked: reading the files costs ~25 us, more than a small call's work."""
OUTPUT_BYTES = 1 + 8 + 48 + 8
"""Per pose, always: status (int8), VWI, deflection (6), condition number [B]."""
STIFFNESS_BYTES = 6 * 6 * 8
"""Per pose, with ``stiffness=True`` [B]."""
POSE_BYTES = 6 * 8
"""Per pose, for a float64 copy of the input or the completed poses [B]."""
SOLVE_BYTES_PER_LIMB = 100
"""Newton temporaries per pose and limb of a chunk [B] (measured ~70)."""
NUMPY_BYTES = 600
NUMPY_BYTES_PER_LIMB = 400
"""numpy kernel temporaries per pose of its chunk: NUMPY_BYTES + NUMPY_BYTES_PER_LIMB n [B] (measured ~2400 for n = 6)."""


def _read_int(path: Path) -> int | None:
    try:
        text = path.read_text(encoding="ascii").strip()
    except (OSError, UnicodeDecodeError):
        return None
    return int(text) if text.isdigit() else None  # "max" (cgroup v2 without a limit) and anything unexpected: no bound


def _meminfo_available() -> int | None:
    try:
        lines = MEMINFO.read_text(encoding="ascii").splitlines()
    except (OSError, UnicodeDecodeError):
        return None
    for line in lines:
        key, _, rest = line.partition(":")
        if key == "MemAvailable":
            fields = rest.split()
            if fields and fields[0].isdigit():
                return int(fields[0]) * (1024 if fields[1:2] == ["kB"] else 1)
    return None


def _cgroup_free() -> int | None:
    for limit_path, usage_path in (CGROUP_V2, CGROUP_V1):
        limit = _read_int(limit_path)
        if limit is None or limit >= UNLIMITED_V1:
            continue
        usage = _read_int(usage_path) or 0
        return max(limit - usage, 0)
    return None


def available_bytes() -> int | None:
    """Bytes a new allocation can take: min(MemAvailable, cgroup limit - usage) [B], or None when neither is known."""
    bounds = [b for b in (_meminfo_available(), _cgroup_free()) if b is not None]
    return min(bounds) if bounds else None


def required_bytes(
    n_pose: int, n_limb: int, *, stiffness: bool, forces: bool, copied: bool, solved: bool, chunk_size: int, numpy_chunk: int | None
) -> int:
    """Bytes [B] a batched analysis of ``n_pose`` poses allocates at its peak (module docstring's formula).

    ``numpy_chunk``: poses per call of the numpy kernel, None for the numba backend
    (whose scratch is a few kB).
    """
    per_pose = OUTPUT_BYTES + STIFFNESS_BYTES * stiffness + 8 * n_limb * forces + POSE_BYTES * (copied + solved)
    chunk = min(n_pose, chunk_size)
    need = n_pose * per_pose + (chunk * SOLVE_BYTES_PER_LIMB * n_limb if solved else 0)
    if numpy_chunk is not None:
        need += min(chunk, numpy_chunk) * (NUMPY_BYTES + NUMPY_BYTES_PER_LIMB * n_limb)
    return need


def _size(n: float) -> str:
    for unit, scale in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= scale:
            return f"{n / scale:.1f} {unit}"
    return f"{int(n)} B"


def require_memory(need: int, what: str) -> None:
    """:class:`MemoryLimitError` when ``need`` [B] exceeds :func:`available_bytes`; the message gives both and what to do.

    Needs below ``CHECK_FROM`` pass unchecked.
    """
    if need < CHECK_FROM:
        return
    free = available_bytes()
    share = memory_share()
    if free is not None and need > share * free:
        raise MemoryLimitError(
            f"{what} needs {_size(need)} but {_size(free)} is available (MemAvailable, cgroup limit), of which a call may take "
            f"{100 * share:g} % ({SHARE_VARIABLE}); analyse fewer poses per call, or leave out stiffness=True / forces=True",
            required=need,
            available=free,
        )


def memory_share() -> float:
    """The share of the available memory a call may take: ``PARASTIFF_MEMORY_SHARE`` if set, else :data:`DEFAULT_SHARE`.

    Raises:
        InvalidInputError: the variable is not a number in (0, 1].

    """
    text = os.environ.get(SHARE_VARIABLE)
    if text is None or not text.strip():
        return DEFAULT_SHARE
    try:
        share = float(text)
    except ValueError:
        share = float("nan")
    if not 0.0 < share <= 1.0:
        raise InvalidInputError(f"{SHARE_VARIABLE}={text[:40]!r}: give the share of the available memory a call may take, in (0, 1]")
    return share
