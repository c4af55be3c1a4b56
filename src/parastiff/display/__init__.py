"""How results show themselves in a notebook (:mod:`.tables`: HTML tables of SI numbers with units, one-line reprs)."""

from .tables import TWIST, WRENCH, block, matrix, number, short_repr, table, text

__all__ = ["TWIST", "WRENCH", "block", "matrix", "number", "short_repr", "table", "text"]
