"""How results show themselves in a notebook: HTML tables of numbers with their units, and short plain reprs.

Every result's ``_repr_html_`` builds its tables here from its own arrays: numbers in SI, in
scientific notation with five significant digits (``1.2346e+08``), the unit in every row's or
column's header; names read from a model file are escaped. ``__repr__`` stays one line
(:func:`short_repr`), so that a printed result or a list of them stays readable.
"""

from __future__ import annotations

import html
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

TWIST = ("dx [m]", "dy [m]", "dz [m]", "dθx [rad]", "dθy [rad]", "dθz [rad]")
"""The columns of K and the components of D: the platform's small displacement about P, base axes."""

WRENCH = ("Fx [N]", "Fy [N]", "Fz [N]", "Mx [N m]", "My [N m]", "Mz [N m]")
"""The rows of K: the wrench at P, base axes."""

STYLE = "border-collapse:collapse;font-family:monospace;font-size:12px"
CELL = "border:1px solid #ccc;padding:2px 6px;text-align:right"
HEAD = "border:1px solid #ccc;padding:2px 6px;background:#f2f2f2;text-align:center"


def number(value: Any) -> str:
    """A number as the tables show it: five significant digits in scientific notation, 'nan' and 'inf' as such."""
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, str):
        return value
    x = float(value)
    return f"{x:.4e}" if np.isfinite(x) else str(x)


def text(value: object) -> str:
    """A name or a word, escaped for HTML."""
    return html.escape(str(value), quote=True)


def table(headers: Sequence[str], rows: Iterable[Sequence[Any]], caption: str | None = None, row_headers: bool = False) -> str:
    """An HTML table: ``headers`` (escaped), then each row's cells (numbers by :func:`number`, strings escaped)."""
    out = [f'<table style="{STYLE}">']
    if caption:
        out.append(f'<caption style="text-align:left;font-weight:bold">{text(caption)}</caption>')
    out.append("<tr>" + "".join(f'<th style="{HEAD}">{text(h)}</th>' for h in headers) + "</tr>")
    for row in rows:
        cells = []
        for k, cell in enumerate(row):
            if row_headers and k == 0:
                cells.append(f'<th style="{HEAD}">{text(cell)}</th>')
            else:
                cells.append(f'<td style="{CELL}">{text(number(cell))}</td>')
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "".join(out)


def matrix(values: Any, row_labels: Sequence[str], column_labels: Sequence[str], caption: str) -> str:
    """A matrix as a table with a header row and a header column."""
    array = np.asarray(values, dtype=np.float64)
    return table(["", *column_labels], ([label, *row] for label, row in zip(row_labels, array, strict=True)), caption, row_headers=True)


def block(title: str, *parts: str) -> str:
    """A titled block of tables (``title`` escaped, ``parts`` already HTML)."""
    return (
        f'<div><div style="font-weight:bold;margin:4px 0">{text(title)}</div>'
        + "".join(f'<div style="display:inline-block;vertical-align:top;margin:0 12px 8px 0">{p}</div>' for p in parts)
        + "</div>"
    )


def short_repr(kind: str, **fields: Any) -> str:
    """``Kind(a=1.2346e+08, b='x')``: one line, numbers as the tables show them."""
    shown = ", ".join(f"{k}={number(v) if not isinstance(v, str) else repr(v)}" for k, v in fields.items())
    return f"{kind}({shown})"
