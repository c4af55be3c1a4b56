"""Design variants of a built-in model: xacro arguments in, :class:`BatchGeometry` out."""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from xml.parsers.expat import ExpatError

import defusedxml
import defusedxml.minidom

from ..batch import BatchGeometry
from ..errors import InvalidInputError, ModelFormatError, UnknownModelError
from ..importing import load_mechanism_from_string
from ..model.build import render_template
from ..model.builtin import builtin_models, xacro_dir

ALIASES = {"beta0": ("base_beta0", "platform_beta0")}
"""Design parameters that set several template arguments at once: ``beta0`` sets
the long-side centre angle of base and platform together [deg]."""


def design_grid(parameters: Mapping[str, Sequence[float | str]]) -> list[dict[str, str]]:
    """The cartesian product of parameter values, as xacro argument mappings.

    ``design_grid({"beta0": [80, 100], "diameter": [0.05, 0.06]})`` gives four
    designs. Names are the template's arguments (lengths in m, angles in deg,
    moduli in Pa), plus :data:`ALIASES`.
    """
    names = list(parameters)
    designs = []
    for values in itertools.product(*(parameters[n] for n in names)):
        design: dict[str, str] = {}
        for name, value in zip(names, values, strict=True):
            for target in ALIASES.get(name, (name,)):
                design[target] = str(value)
        designs.append(design)
    return designs


def design_geometry(design: Mapping[str, str], base_model: str = "paper_6sps") -> BatchGeometry:
    """Render ``base_model``'s template with its arguments updated by ``design`` and extract the geometry.

    Raises:
        UnknownModelError: ``base_model`` is not a built-in model.
        InvalidInputError: ``design`` names an argument the template does not declare.

    """
    models = {m.name: m for m in builtin_models()}
    if base_model not in models:
        raise UnknownModelError(f"unknown built-in model {base_model!r}; available: {', '.join(models)}")
    model = models[base_model]
    template = xacro_dir() / model.template
    declared = declared_arguments(template.read_text(encoding="utf-8"), str(template))
    unknown = sorted(set(design) - declared)
    if unknown:
        raise InvalidInputError(
            f"design parameters {', '.join(unknown)} are not arguments of {model.template}; arguments: {', '.join(sorted(declared))}"
        )
    text = render_template(template, {**model.args, **design}, robot_name=base_model)
    label = ",".join(f"{k}={v}" for k, v in sorted(design.items()))
    mech = load_mechanism_from_string(text, source=f"{base_model}[{label}]", name=f"{base_model}[{label}]")
    return mech.batch_geometry


def declared_arguments(text: str, source: str) -> set[str]:
    """Names of the ``<xacro:arg name=...>`` elements of a xacro template (not of the files it includes).

    The template is parsed with defusedxml (entity declarations and external
    entities refused); elements match by their qualified name ``xacro:arg``, as
    xacro itself matches them.

    Raises:
        ModelFormatError: ``text`` is not well-formed XML or holds a refused construct.

    """
    try:
        document = defusedxml.minidom.parseString(text, forbid_entities=True, forbid_external=True)
    except defusedxml.DefusedXmlException as exc:
        raise ModelFormatError(f"{source}: refused unsafe XML construct ({exc})") from exc
    except ExpatError as exc:
        raise ModelFormatError(f"{source}: malformed XML: {exc}") from exc
    return {element.getAttribute("name") for element in document.getElementsByTagName("xacro:arg") if element.hasAttribute("name")}
