"""The candidates of a design: the template run by xacro at each set of arguments, once, and what the indices read.

The template stays the one source of the geometry: every candidate is the URDF xacro writes
for its arguments, loaded as any model is. xacro in the process takes ~0.15 s a candidate,
so the cache runs it once, traced (:mod:`parastiff.model.xacro_trace`), and replays the
template's arithmetic for every other candidate (~1 ms: the same numbers bit for bit, its
first replays checked against xacro's own output); a template the trace cannot follow, or a
candidate whose comparisons in the template come out otherwise than in the traced run, is
rendered by xacro. A replay has the traced run's markup with other numbers in it, so once
that markup has passed the hardened parse (:func:`parastiff.model.xml_extension.parse_xml`:
no entities, within the limits) a replayed text is parsed by ElementTree's C parser (its
numbers checked as any file's). Each distinct set of arguments is loaded once (an LRU cache keyed by the
arguments' text): an optimiser's line searches, a start revisited and the report's final
evaluation reuse it.

Each candidate is evaluated on its record with the strokes and joint ranges lifted
(:func:`relaxed_record`): a design's constraints take the legs' lengths and the joints'
angles as smooth functions instead of a pose that is suddenly unreachable; whether every
pose is reachable with the limits on is checked separately (:attr:`Candidate.unreachable`).
"""

from __future__ import annotations

import dataclasses
from collections import OrderedDict
from dataclasses import dataclass
from typing import TYPE_CHECKING
from xml.etree import ElementTree
from xml.etree.ElementTree import Element

import numpy as np
from numpy.typing import NDArray

from ..batch import BatchGeometry
from ..errors import ParastiffError
from ..importing import load_mechanism_from_string
from ..model.build import render_template
from ..model.xacro_trace import FAILED_RUN, TemplateReplay, trace_template
from ..model.xml_extension import parse_xml
from ..readonly import read_only
from ..workspace.designs import ALIASES

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism
    from .spec import DesignSpec

Array = NDArray[np.float64]

TRACE_ATTEMPTS = 3
"""Candidates on which the template's trace is tried (xacro may fail on a candidate's own arguments)."""

CACHE_SIZE = 512
"""Candidates kept (a mechanism and its URDF text are ~1 MB)."""


@dataclass(frozen=True)
class Candidate:
    """One design: its arguments, URDF, mechanism and records, or why it could not be built.

    Attributes:
        arguments: the template's arguments.
        urdf: the text xacro wrote (empty when the template failed).
        mechanism: the loaded model, or None.
        relaxed: its record with strokes and joint ranges lifted, or None.
        failure: why the candidate is not a mechanism (xacro or the loader's one line), or None.

    """

    arguments: dict[str, str]
    urdf: str
    mechanism: Mechanism | None
    relaxed: BatchGeometry | None
    failure: str | None = None

    def poses(self, offsets: Array) -> Array:
        """The workspace of this candidate: its home pose plus ``offsets`` (N x 6) [m, rad]."""
        assert self.mechanism is not None
        return np.asarray(self.mechanism.home_pose.as_vector())[None, :] + offsets


def relaxed_record(record: BatchGeometry) -> BatchGeometry:
    """``record`` with every stroke and joint range lifted (fixed lengths kept fixed)."""
    low = read_only(np.where(record.fixed_length, record.min_length, 0.0))  # a record is frozen, its arrays too
    high = read_only(np.where(record.fixed_length, record.max_length, np.inf))  # (the kernels' tables are cached by record)
    return dataclasses.replace(record, min_length=low, max_length=high, joint_ranges=None)


class CandidateCache:
    """Renders and loads the candidates of one spec, each distinct set of arguments once.

    Attributes:
        renders: candidates made so far (distinct sets of arguments).
        xacro_runs: how many of them xacro rendered (the others were replays).
        replay: the template's traced run, or why it is not replayed (a one-line reason);
            None before the first candidate.

    """

    def __init__(self, spec: DesignSpec, size: int = CACHE_SIZE, replay: bool = True) -> None:
        self.spec = spec
        self.size = size
        self.renders = 0
        self.xacro_runs = 0
        self.replay: TemplateReplay | str | None = None if replay else "replay off"
        self._traces = 0
        self._checked: bool | None = None
        self._cache: OrderedDict[tuple[tuple[str, str], ...], Candidate] = OrderedDict()

    def urdf(self, arguments: dict[str, str]) -> str:
        """The URDF of a candidate: the traced run's replay where it holds, else xacro's.

        Raises:
            BuildError: xacro failed on these arguments.

        """
        return self._render(arguments)[0]

    def _render(self, arguments: dict[str, str]) -> tuple[str, bool]:
        """:meth:`urdf`, and whether the text is a replay of markup the hardened parse passed."""
        name = self.spec.template.name.removesuffix(".urdf.xacro")
        if self.replay is None and self._traces < TRACE_ATTEMPTS:
            self._traces += 1
            free = sorted({t for v in self.spec.variables for t in ALIASES.get(v.name, (v.name,))})
            traced = trace_template(self.spec.template, arguments, free, robot_name=name)
            failed = isinstance(traced, str) and traced.startswith(FAILED_RUN)
            self.replay = None if failed and self._traces < TRACE_ATTEMPTS else traced
        if isinstance(self.replay, TemplateReplay):
            text = self.replay.render(arguments, robot_name=name)
            if text is not None:
                return text, self._markup_checked(self.replay)
        self.xacro_runs += 1
        return render_template(self.spec.template, arguments, robot_name=name), False

    def _markup_checked(self, replay: TemplateReplay) -> bool:
        """Whether the traced text (every replay's markup) passes the hardened parse; decided once."""
        if self._checked is None:
            try:
                parse_xml(replay.text, self.spec.template.name)
                self._checked = True
            except ParastiffError:
                self._checked = False
        return self._checked

    def candidate(self, values: dict[str, float]) -> Candidate:
        """The candidate whose variables are ``values`` (the template's units)."""
        arguments = self.spec.arguments(values)
        key = tuple(sorted(arguments.items()))
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        self.renders += 1
        try:
            urdf, checked = self._render(arguments)
            parsed = _fast_parse(urdf) if checked else None
            mech = load_mechanism_from_string(urdf, source=self.spec.template.name, name="candidate", parsed=parsed)
            made = Candidate(arguments, urdf, mech, relaxed_record(mech.batch_geometry))
        except ParastiffError as exc:
            made = Candidate(arguments, "", None, None, str(exc).splitlines()[0][:300])
        self._cache[key] = made
        if len(self._cache) > self.size:
            self._cache.popitem(last=False)
        return made


def _fast_parse(text: str) -> Element | None:
    """The root element of ``text`` by ElementTree's C parser, or None if it is not well-formed (the hardened parse then says why)."""
    try:
        return ElementTree.fromstring(text)
    except ElementTree.ParseError:
        return None
