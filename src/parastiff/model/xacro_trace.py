"""A xacro template rendered for many values of a few numeric arguments: xacro once, its arithmetic replayed.

xacro expands a template in ~0.15 s, most of it cloning macro bodies and parsing
expressions; a design search renders thousands of candidates that differ only in a few
numbers. :func:`trace_template` runs the real xacro once with each free argument
replaced by a traced number: a ``float`` with its own value (so every comparison,
branch and loop of the template goes as in a plain run) that records every operation
done on it (``+ - * / ** // %``, ``abs``, every ``math`` function the template's
expressions can call, ``float()``) and every comparison or truth test whose outcome
depends on it. Where xacro writes a traced number into the URDF its text is a token;
where it splices the argument's own text (``$(arg x)`` in an attribute) another token.

:meth:`TemplateReplay.render` then computes the recorded operations with the new
values, in the same order with the same functions on Python floats (so every number is
bit for bit the one xacro would compute), checks that every recorded comparison still
comes out the same, and writes each number as xacro does (``str`` of a float; an
argument's own text where xacro splices it). A replay whose comparisons come out
otherwise, or whose arithmetic raises (a domain error, a division by zero), returns None:
the caller runs xacro for that candidate (which then gives xacro's own result or error).

A template is not traced (:func:`trace_template` returns None, with the reason) when its
run converts a free argument in a way the trace cannot follow: ``int()``, ``round()``,
a hash, string formatting of the number, a number parsed back from text, or xacro
failing on the traced run. Text operations on a traced number's token cannot be seen;
:class:`TemplateReplay` is therefore checked against xacro on its first replays
(``verify``) and the tests compare replays with xacro's output over random arguments.
"""

from __future__ import annotations

import math
import operator
import re
from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import xacro

from ..errors import ModelFormatError
from .xacro_expand import _LOCK, expand_xacro_document

TOKEN = re.compile(r"pstrace(arg|val)(\d+)x")
"""A traced number in the traced run's text: ``pstracevalKx`` the K-th recorded value, ``pstraceargKx`` the K-th argument's own text."""


FAILED_RUN = "xacro failed on the traced run"


@dataclass
class _Tape:
    """What a traced run records: the operations in order, the comparisons, the tokens written."""

    operations: list[tuple[Callable[..., Any], tuple[Any, ...]]] = field(default_factory=list)
    """(function, operands): an operand is ``_Ref(k)`` (the k-th value) or a constant."""
    values: list[float] = field(default_factory=list)
    """The value of each operation at the traced run (the roots: the free arguments)."""
    guards: list[tuple[Callable[..., Any], tuple[Any, ...], Any]] = field(default_factory=list)
    """(comparison, operands, outcome) of every comparison or truth test on a traced value."""
    tainted: str | None = None
    """Why the run cannot be replayed (the first conversion the trace cannot follow), or None."""
    named: dict[str, Traced] = field(default_factory=dict)
    """Tokens whose text was taken (str), by token: the expression evaluator finds them by name."""


@dataclass(frozen=True)
class _Ref:
    index: int


_TAPE: _Tape | None = None


def _record(function: Callable[..., Any], operands: tuple[Any, ...]) -> Any:
    """``function(*operands)`` on the plain values, and, if a result is a float, a traced value recording it."""
    tape = _TAPE
    plain = tuple(float(o.value) if isinstance(o, Traced) else o for o in operands)
    result = function(*plain)
    if tape is None or not isinstance(result, float):
        if tape is not None and not isinstance(result, float) and tape.tainted is None:
            tape.tainted = f"{getattr(function, '__name__', function)} gives a {type(result).__name__}"
        return result
    refs = tuple(_Ref(o.index) if isinstance(o, Traced) else o for o in operands)
    tape.operations.append((function, refs))
    tape.values.append(result)
    return Traced(result, len(tape.values) - 1)


def _guard(function: Callable[..., Any], operands: tuple[Any, ...]) -> Any:
    plain = tuple(o.value if isinstance(o, Traced) else o for o in operands)
    outcome = function(*plain)
    if _TAPE is not None:
        refs = tuple(_Ref(o.index) if isinstance(o, Traced) else o for o in operands)
        _TAPE.guards.append((function, refs, outcome))
    return outcome


def _taint(what: str) -> None:
    if _TAPE is not None and _TAPE.tainted is None:
        _TAPE.tainted = what


class Traced(float):
    """A float that records what is done with it (module docstring); its value is the float itself."""

    index: int

    def __new__(cls, value: float, index: int) -> Traced:  # noqa: D102
        made = super().__new__(cls, value)
        made.index = index
        return made

    @property
    def value(self) -> float:
        """The plain float."""
        return float.__float__(self)

    def __str__(self) -> str:
        token = f"pstraceval{self.index}x"
        if _TAPE is not None:
            _TAPE.named[token] = self
        return token

    __repr__ = __str__

    def __float__(self) -> float:
        _taint("float() of a traced number outside the template's expressions")
        return float.__float__(self)

    def __int__(self) -> int:
        _taint("int() of a free argument")
        return float.__int__(self)

    def __round__(self, digits: Any = None) -> Any:
        _taint("round() of a free argument")
        return float.__round__(self, digits)

    def __trunc__(self) -> int:
        _taint("truncation of a free argument")
        return float.__trunc__(self)

    def __floor__(self) -> int:
        _taint("floor of a free argument")
        return math.floor(float.__float__(self))

    def __ceil__(self) -> int:
        _taint("ceil of a free argument")
        return math.ceil(float.__float__(self))

    def __format__(self, spec: str) -> str:
        _taint("string formatting of a free argument")
        return float.__format__(self, spec)

    def __hash__(self) -> int:
        _taint("a free argument used as a key")
        return float.__hash__(self)

    def __bool__(self) -> bool:
        return bool(_guard(operator.truth, (self,)))

    def __add__(self, other: Any) -> Any:
        return _binary(operator.add, self, other)

    def __radd__(self, other: Any) -> Any:
        return _binary(operator.add, other, self)

    def __sub__(self, other: Any) -> Any:
        return _binary(operator.sub, self, other)

    def __rsub__(self, other: Any) -> Any:
        return _binary(operator.sub, other, self)

    def __mul__(self, other: Any) -> Any:
        return _binary(operator.mul, self, other)

    def __rmul__(self, other: Any) -> Any:
        return _binary(operator.mul, other, self)

    def __truediv__(self, other: Any) -> Any:
        return _binary(operator.truediv, self, other)

    def __rtruediv__(self, other: Any) -> Any:
        return _binary(operator.truediv, other, self)

    def __floordiv__(self, other: Any) -> Any:
        return _binary(operator.floordiv, self, other)

    def __rfloordiv__(self, other: Any) -> Any:
        return _binary(operator.floordiv, other, self)

    def __mod__(self, other: Any) -> Any:
        return _binary(operator.mod, self, other)

    def __rmod__(self, other: Any) -> Any:
        return _binary(operator.mod, other, self)

    def __pow__(self, other: Any, modulo: Any = None) -> Any:
        if modulo is not None:
            _taint("pow() with a modulus")
        return _binary(operator.pow, self, other)

    def __rpow__(self, other: Any, modulo: Any = None) -> Any:
        return _binary(operator.pow, other, self)

    def __neg__(self) -> Any:
        return _record(operator.neg, (self,))

    def __pos__(self) -> Any:
        return _record(operator.pos, (self,))

    def __abs__(self) -> Any:
        return _record(abs, (self,))

    def __divmod__(self, other: Any) -> Any:
        return (self // other, self % other)

    def __eq__(self, other: object) -> bool:
        return bool(_guard(operator.eq, (self, other)))

    def __ne__(self, other: object) -> bool:
        return bool(_guard(operator.ne, (self, other)))

    def __lt__(self, other: Any) -> bool:
        return bool(_guard(operator.lt, (self, other)))

    def __le__(self, other: Any) -> bool:
        return bool(_guard(operator.le, (self, other)))

    def __gt__(self, other: Any) -> bool:
        return bool(_guard(operator.gt, (self, other)))

    def __ge__(self, other: Any) -> bool:
        return bool(_guard(operator.ge, (self, other)))

    def __getattribute__(self, name: str) -> Any:
        if name in ("is_integer", "as_integer_ratio", "hex", "conjugate", "real", "imag"):
            _taint(f".{name} of a free argument")
        return super().__getattribute__(name)


def _binary(function: Callable[[Any, Any], Any], left: Any, right: Any) -> Any:
    if not isinstance(left, int | float) or not isinstance(right, int | float):
        return NotImplemented
    return _record(function, (left, right))


def _traced_function(function: Callable[..., Any]) -> Callable[..., Any]:
    """``function`` recording its calls that take a traced value (the others as before)."""

    def call(*args: Any, **kwargs: Any) -> Any:
        if kwargs or not any(isinstance(a, Traced) for a in args):
            if any(isinstance(a, Traced) for a in kwargs.values()):
                _taint(f"{function.__name__}() with a keyword")
            return function(*args, **kwargs)
        return _record(function, args)

    call.__name__ = getattr(function, "__name__", "function")
    return call


def _as_float(value: Any = 0.0) -> Any:
    """``float()`` of the template's expressions: a traced value is already the float it would give."""
    return value if isinstance(value, Traced) else float(value)


@contextmanager
def _traced_xacro(tape: _Tape, roots: Mapping[str, Traced]) -> Iterator[None]:
    """The expression namespace and literal parser of xacro, traced, inside the block (under xacro's lock)."""
    global _TAPE
    symbols: dict[str, Any] = xacro._global_symbols  # type: ignore[attr-defined]  # xacro ships no type information
    table = xacro.Table  # type: ignore[attr-defined]
    math_space = symbols.get("math")
    python_space = symbols.get("python")
    saved_symbols = dict(symbols)
    saved_spaces = [(space, dict(space)) for space in (math_space, python_space) if isinstance(space, dict)]
    original_literal = table.__dict__["_eval_literal"]

    def literal(value: Any) -> Any:
        if isinstance(value, str):
            found = TOKEN.fullmatch(value.strip())
            if found is not None:
                kind, number = found.groups()
                token = f"pstrace{kind}{number}x"
                if kind == "arg" and token in roots:
                    return roots[token]
                if kind == "val" and token in tape.named:
                    return tape.named[token]
        return original_literal.__func__(value)

    wrapped = {name: _traced_function(f) for name, f in vars(math).items() if callable(f) and not name.startswith("_")}
    try:
        _TAPE = tape
        table._eval_literal = staticmethod(literal)
        for name, f in wrapped.items():
            if name in symbols:
                symbols[name] = f
            if isinstance(math_space, dict):
                math_space[name] = f
        if "float" in symbols:
            symbols["float"] = _as_float
        if isinstance(python_space, dict) and "float" in python_space:
            python_space["float"] = _as_float
        yield
    finally:
        _TAPE = None
        table._eval_literal = original_literal
        symbols.clear()
        symbols.update(saved_symbols)
        for space, saved in saved_spaces:
            space.clear()
            space.update(saved)


@dataclass
class TemplateReplay:
    """A template's traced run (:func:`trace_template`): render it for new values of its free arguments.

    Attributes:
        template: the template file.
        free: the free arguments, in the order of their roots.
        fixed: the other arguments (the text given to xacro).
        text: the traced run's URDF, with tokens where the free numbers go.
        verify: replays still to be checked against xacro (a mismatch disables the replay).
        disabled: why the replay is off (a replay differed from xacro's output), or None.

    """

    template: Path
    free: tuple[str, ...]
    fixed: tuple[tuple[str, str], ...]
    text: str
    operations: tuple[tuple[Callable[..., Any], tuple[Any, ...]], ...]
    guards: tuple[tuple[Callable[..., Any], tuple[Any, ...], Any], ...]
    verify: int = 2
    disabled: str | None = None
    _program: Callable[[list[float]], list[float] | None] | None = field(default=None, init=False, repr=False, compare=False)
    _pieces: tuple[tuple[str, ...], tuple[tuple[bool, int], ...]] | None = field(default=None, init=False, repr=False, compare=False)

    def __getstate__(self) -> dict[str, Any]:
        """The replay without its compiled program (remade on first use where it is unpickled)."""
        state = dict(self.__dict__)
        state["_program"] = None
        return state

    def values(self, arguments: Mapping[str, str]) -> list[float] | None:
        """Every recorded value at ``arguments`` (the free ones' text parsed as xacro does), or None where the replay does not hold.

        The recorded operations and comparisons run as one straight-line Python function made
        from the tape on first use (:func:`_straight_line`): the same functions on the same
        floats in the same order as the loop over the tape, without its dispatch.
        """
        computed: list[float] = []
        for name in self.free:
            root = _literal(arguments[name])
            if not isinstance(root, float):
                return None
            computed.append(root)
        if self._program is None:
            self._program = _straight_line(len(self.free), self.operations, self.guards)
        try:
            return self._program(computed)
        except (ArithmeticError, ValueError, TypeError):
            return None

    def render(self, arguments: Mapping[str, str], robot_name: str | None = None) -> str | None:
        """The URDF xacro writes for ``arguments``, or None where the replay does not hold (the caller runs xacro).

        ``arguments`` must give the same fixed arguments as the trace (else None).
        """
        if self.disabled is not None or tuple(sorted((k, v) for k, v in arguments.items() if k not in self.free)) != self.fixed:
            return None
        computed = self.values(arguments)
        if computed is None:
            return None
        texts = [arguments[name] for name in self.free]
        if self._pieces is None:  # the text cut at its tokens: literal, token, literal, ..., literal
            split = TOKEN.split(self.text)
            self._pieces = (tuple(split[0::3]), tuple((kind == "arg", int(k)) for kind, k in zip(split[1::3], split[2::3], strict=True)))
        literals, tokens = self._pieces
        out = [literals[0]]
        for (is_argument, k), literal in zip(tokens, literals[1:], strict=True):
            out.append(texts[k] if is_argument else str(computed[k]))
            out.append(literal)
        text = "".join(out)
        if robot_name is not None:
            text = re.sub(r'(<robot\b[^>]*?\bname=")[^"]*(")', lambda m: m.group(1) + robot_name + m.group(2), text, count=1)
        if self.verify > 0:
            self.verify -= 1
            from .build import render_template

            if render_template(self.template, dict(arguments), robot_name=robot_name) != text:
                self.disabled = "a replay differed from xacro's output"
                return None
        return text


def _straight_line(
    roots: int,
    operations: tuple[tuple[Callable[..., Any], tuple[Any, ...]], ...],
    guards: tuple[tuple[Callable[..., Any], tuple[Any, ...], Any], ...],
) -> Callable[[list[float]], list[float] | None]:
    """The tape as one function: ``roots`` values in, every recorded value out, or None where a comparison comes out otherwise.

    Value k is the local ``v<k>``; every function, constant and outcome is a name of the
    function's namespace (no constant is written as text).
    """
    namespace: dict[str, Any] = {}

    def operand(o: Any) -> str:
        if isinstance(o, _Ref):
            return f"v{o.index}"
        name = f"k{len(namespace)}"
        namespace[name] = o
        return name

    lines = ["def replay(computed):"]
    lines += [f"    v{k} = computed[{k}]" for k in range(roots)]
    for k, (function, refs) in enumerate(operations[roots:], start=roots):
        namespace[f"f{k}"] = function
        lines.append(f"    v{k} = f{k}({', '.join(operand(r) for r in refs)})")
    for j, (function, refs, outcome) in enumerate(guards):
        namespace[f"g{j}"], namespace[f"o{j}"] = function, outcome
        lines.append(f"    if g{j}({', '.join(operand(r) for r in refs)}) != o{j}:")
        lines.append("        return None")
    lines.append(f"    return [{', '.join(f'v{k}' for k in range(len(operations)))}]")
    exec(compile("\n".join(lines), "<xacro replay>", "exec"), namespace)  # noqa: S102 - code made from the tape's own indices and names
    return namespace["replay"]


def _literal(text: str) -> Any:
    """How xacro reads an argument's text as a property value (int, float, bool, or the text)."""
    return xacro.Table.__dict__["_eval_literal"].__func__(text)  # type: ignore[attr-defined]


def trace_template(
    template: Path, arguments: Mapping[str, str], free: Iterable[str], robot_name: str | None = None
) -> TemplateReplay | str:
    """The traced run of ``template`` at ``arguments`` with the arguments ``free`` traced, or why it cannot be replayed.

    Returns:
        a :class:`TemplateReplay`, or a one-line reason (a conversion the trace cannot follow,
        a free argument that is not a float, xacro failing on the traced run).

    """
    free = tuple(free)
    tape = _Tape()
    roots: dict[str, Traced] = {}
    mapped = {str(k): str(v) for k, v in arguments.items()}
    for k, name in enumerate(free):
        value = _literal(mapped[name])
        if not isinstance(value, float):
            return f"argument {name} = {mapped[name]!r} is not a float"
        tape.operations.append((float, (value,)))
        tape.values.append(value)
        roots[f"pstracearg{k}x"] = Traced(value, k)
        mapped[name] = f"pstracearg{k}x"
    with _LOCK:
        try:
            with _traced_xacro(tape, roots), _names_resolvable(tape):
                doc = expand_xacro_document(template, args=mapped)
        except ModelFormatError as exc:
            return f"{FAILED_RUN}: {str(exc).splitlines()[0][:200]}"
        except AttributeError as exc:  # another xacro's internals
            return f"this xacro cannot be traced ({exc})"
    if tape.tainted is not None:
        return tape.tainted
    if robot_name is not None:
        doc.documentElement.setAttribute("name", robot_name)
    text = str(doc.toprettyxml(indent="  "))
    fixed = tuple(sorted((k, str(v)) for k, v in arguments.items() if k not in free))
    return TemplateReplay(template, free, fixed, text, tuple(tape.operations), tuple(tape.guards))


@contextmanager
def _names_resolvable(tape: _Tape) -> Iterator[None]:
    """Let an expression that names a traced value's token (its text spliced in) find the value."""
    original = xacro.Table.__getitem__  # type: ignore[attr-defined]

    def getitem(self: Any, key: str) -> Any:
        if key.startswith("pstrace") and key in tape.named:
            return tape.named[key]
        return original(self, key)

    xacro.Table.__getitem__ = getitem  # type: ignore[attr-defined]
    try:
        yield
    finally:
        xacro.Table.__getitem__ = original  # type: ignore[attr-defined]
