"""Status codes of a pose in a batched analysis (one int8 per pose)."""

from __future__ import annotations

OK = 0
"""Reachable and regular: VWI, deflection and forces are given."""
UNREACHABLE = 1
"""A limb length is outside its stroke or off its fixed length, or the free coordinates did not solve."""
SINGULAR = 2
"""Reachable, but the scaled condition number of K is at or above the limit."""
UNDECIDED = 3
"""Internal: the numba kernel's bounds could not decide singularity; settled exactly afterwards."""
NONFINITE = 4
"""Internal: the numba kernel found a NaN or infinite pose coordinate; the call is rejected."""
UNSTABLE = 5
"""The loaded batch: reachable and regular, but the symmetric part of K_T is not positive definite (past a limit point)."""

NAMES = {OK: "ok", UNREACHABLE: "unreachable", SINGULAR: "singular", UNSTABLE: "unstable"}
