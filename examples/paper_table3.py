"""The paper's Table 3 cases computed by parastiff, beside the paper's printed values.

Computes at import (``ROWS``); prints a Markdown table under ``__main__``:
``.venv/bin/python examples/paper_table3.py``. Units as in the paper's Table 3:
translations in mm, rotations in rad.
"""

from __future__ import annotations

import numpy as np

import parastiff
from parastiff.model.paper import TABLE2, TABLE3_FEA_MM, TABLE3_THEORY_MM

COMPONENTS = ("dx [mm]", "dy [mm]", "dz [mm]", "dthx [rad]", "dthy [rad]", "dthz [rad]")
TO_PAPER_UNITS = np.array([1e3, 1e3, 1e3, 1.0, 1.0, 1.0])  # m -> mm for translations

_mech = parastiff.load("paper_6sps")


def _row(case: parastiff.model.paper.PaperCase) -> dict[str, object]:
    result = _mech.at(case.pose).analyze(case.wrench)
    ours = result.deflection * TO_PAPER_UNITS
    theory = np.array(TABLE3_THEORY_MM[case.number])
    return {
        "pose": case.number,
        "parastiff": ours,
        "paper_theory": theory,
        "paper_fea": np.array(TABLE3_FEA_MM[case.number]),
        # ratio of vector norms of the translations (dominant components)
        "translation_ratio": float(np.linalg.norm(theory[:3]) / np.linalg.norm(ours[:3])),
        "vwi": result.vwi,
        "forces": [limb.force for limb in result.limbs],
    }


ROWS = [_row(case) for case in TABLE2]


def markdown() -> str:
    """The comparison as a Markdown table."""
    lines = ["| pose | source | " + " | ".join(COMPONENTS) + " |", "|---|---|" + "---|" * len(COMPONENTS)]
    for row in ROWS:
        for label, key in (("parastiff", "parastiff"), ("paper, theory", "paper_theory"), ("paper, ANSYS", "paper_fea")):
            values = " | ".join(f"{v:.4e}" for v in row[key])  # type: ignore[union-attr]
            lines.append(f"| {row['pose']} | {label} | {values} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown())
    print()
    for row in ROWS:
        print(
            f"pose {row['pose']}: |paper translation| / |parastiff translation| = {row['translation_ratio']:.3f}; VWI = {row['vwi']:.4e} 1/J"
        )
