r"""Self-checks for the lessons' exercises: right or wrong, and a hint that names the mistake.

An :class:`Exercise` holds how its values are computed (its answer and the wrong values of its
typical mistakes, from the data file through the maths modules), the tolerance, and the mistakes
students typically make there: a transformation of the right answer (a sign error gives
:math:`-x`, a lost factor 2 gives :math:`x/2` or :math:`2x`, degrees for radians
:math:`180x/\pi`) or a specific wrong value (:class:`WrongValue`, e.g. another root's). The
lessons' exercises are built from their texts and computations by
:func:`heaviside.teaching.exercises.lesson_exercises`. :func:`check_answer` compares a student's
answer with the expected value and with each mistake's value and returns a :class:`Verdict`,
which displays as styled HTML in Jupyter and as one plain line elsewhere. The expected value is
never shown by a check; the instructor's guide reads it from :meth:`Exercise.expected_value`.

Public API
----------
Mistake, sign_error, factor_two, degrees_for_radians, wrong_value
    A typical mistake: how it transforms the right answer, and the hint naming it.
WrongValue
    A typical mistake giving one of the exercise's computed values.
Exercise
    An exercise: name, question, computed values, tolerance, unit, mistakes, hint.
Verdict
    The outcome of a check; ``bool(verdict)`` is True when right.
check_answer
    Check an answer against an :class:`Exercise`.
"""

from __future__ import annotations

import cmath
import html
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from enum import Enum

__all__ = [
    "Exercise",
    "Mistake",
    "Outcome",
    "Verdict",
    "WrongValue",
    "check_answer",
    "degrees_for_radians",
    "factor_two",
    "sign_error",
    "wrong_value",
]

NO_ANSWER = "put your value in place of the `...` in the answer cell above, then run it and this cell."


@dataclass(frozen=True)
class Mistake:
    """A typical mistake: ``value(expected)`` is what it turns the right answer into; ``hint`` names it.

    ``name`` is shown to the student ("a sign error"), ``hint`` says what to look at again.
    """

    name: str
    value: Callable[[complex], complex]
    hint: str

    def given(self, values: Mapping[str, complex]) -> Mistake:
        """The mistake itself: its value is a transformation of the answer alone."""
        return self


def sign_error(hint: str = "Check the sign: which way does this quantity point, or grow?") -> Mistake:
    """The answer with the wrong sign, :math:`-x`."""
    return Mistake("a sign error", lambda x: -x, hint)


def factor_two(hint: str = "A factor 2 is missing or doubled: a conjugate pair adds two equal halves, "
                          "and a period is 2π over the frequency.") -> tuple[Mistake, Mistake]:
    """Half and double the answer, :math:`x/2` and :math:`2x`."""
    return (Mistake("a missing factor 2", lambda x: x / 2, hint),
            Mistake("a doubled factor 2", lambda x: 2 * x, hint))


def degrees_for_radians(hint: str = "Angles here are in radians unless a unit says otherwise: "
                                    "one radian is 57.3 degrees.") -> tuple[Mistake, Mistake]:
    r"""The answer converted the wrong way: :math:`180x/\pi` and :math:`\pi x/180`."""
    return (Mistake("degrees where radians were asked for", lambda x: x * 180 / math.pi, hint),
            Mistake("radians where degrees were asked for", lambda x: x * math.pi / 180, hint))


def wrong_value(name: str, value: complex, hint: str) -> Mistake:
    """A specific wrong value, e.g. the same quantity computed for another root."""
    return Mistake(name, lambda _x: value, hint)


@dataclass(frozen=True)
class WrongValue:
    """A typical mistake whose wrong value is the entry ``key`` of the exercise's computed values."""

    name: str
    key: str
    hint: str

    def given(self, values: Mapping[str, complex]) -> Mistake:
        """The mistake with its value taken from ``values``, the exercise's values computed once."""
        return wrong_value(self.name, values[self.key], self.hint)


@dataclass(frozen=True)
class Exercise:
    """An exercise whose expected value is computed by the library, never typed.

    Parameters
    ----------
    name : str
        Identifier ``"LL.slug"`` (LL is the lesson's number), as :func:`~heaviside.teaching.exercises.check`
        takes it.
    question : str
        The question, as the lesson asks it (for the instructor's guide).
    compute : callable
        ``compute() -> Mapping[str, complex]``: the answer under ``"answer"`` and the wrong value
        of each :class:`WrongValue` under its key, from the data and the maths modules.
    rel_tol : float
        Relative tolerance of a right answer (stated to the student).
    unit : str
        Unit of the answer ("s", "rad/s", "" for a pure number).
    typical : sequence of Mistake or WrongValue
        Typical mistakes, recognised and named, in the order the check tries them.
    hint : str
        The hint for a wrong answer that matches no known mistake.
    solution : str
        How the answer is found (for the instructor's guide), in a sentence or a formula.
    """

    name: str
    question: str
    compute: Callable[[], Mapping[str, complex]]
    rel_tol: float = 0.02
    unit: str = ""
    typical: Sequence[Mistake | WrongValue] = field(default_factory=tuple)
    hint: str = ""
    solution: str = ""

    def __post_init__(self):
        if not (isinstance(self.rel_tol, (int, float)) and 0 < self.rel_tol < 1):
            raise ValueError(f"Exercise {self.name!r}: rel_tol: expected a number in (0, 1); "
                             f"got {self.rel_tol!r}")

    def expected_value(self) -> complex:
        """The right answer, computed now from the data (for the guide and the tests)."""
        return self.compute()["answer"]

    @property
    def mistakes(self) -> tuple[Mistake, ...]:
        """The typical mistakes, their wrong values computed now."""
        return self.mistakes_given(self.compute())

    def mistakes_given(self, values: Mapping[str, complex]) -> tuple[Mistake, ...]:
        """The typical mistakes with their wrong values taken from ``values`` (what ``compute`` gave)."""
        return tuple(mistake.given(values) for mistake in self.typical)

    def tolerance_text(self) -> str:
        """The tolerance in words, e.g. "within 2 %"."""
        return f"within {self.rel_tol * 100:g} %"


class Outcome(Enum):
    """What a check found."""

    RIGHT = "right"
    KNOWN_MISTAKE = "known mistake"
    WRONG = "wrong"
    NO_ANSWER = "no answer"
    NOT_A_NUMBER = "not a number"


_STYLE = {
    Outcome.RIGHT: ("✔", "Right", "#1b7f3b", "#e8f5ec"),
    Outcome.KNOWN_MISTAKE: ("✘", "Not yet", "#a33", "#fbeaea"),
    Outcome.WRONG: ("✘", "Not yet", "#a33", "#fbeaea"),
    Outcome.NO_ANSWER: ("…", "No answer yet", "#555", "#f2f2f2"),
    Outcome.NOT_A_NUMBER: ("?", "Not a number", "#8a5a00", "#fff4e0"),
}


@dataclass(frozen=True)
class Verdict:
    """The outcome of a check, with the message shown to the student.

    Displays as styled HTML in Jupyter (green for right, red for wrong, grey for no answer) and as
    one plain line of text elsewhere; ``bool(verdict)`` is True when right.
    """

    exercise: str
    outcome: Outcome
    message: str

    def __bool__(self) -> bool:
        return self.outcome is Outcome.RIGHT

    def _parts(self) -> tuple[str, str, str, str]:
        return _STYLE[self.outcome]

    def __repr__(self) -> str:
        symbol, word, _, _ = self._parts()
        return f"{symbol} {word} ({self.exercise}): {self.message}"

    def _repr_html_(self) -> str:
        symbol, word, colour, background = self._parts()
        style = f"border-left:4px solid {colour};background:{background};padding:4px 8px;margin:2px 0"
        return (f'<div class="hv-verdict hv-{self.outcome.name.lower()}" style="{style}">'
                f'<b style="color:{colour}">{symbol} {word}</b> '
                f'<span style="color:#555">({html.escape(self.exercise)})</span> '
                f'{html.escape(self.message)}</div>')


def _as_number(answer: object) -> complex | None:
    if isinstance(answer, bool) or not isinstance(answer, (int, float, complex)):
        try:
            import numpy as np  # numpy scalars are numbers too

            if isinstance(answer, np.generic) and np.issubdtype(type(answer), np.number):
                return complex(answer)
        except ImportError:  # pragma: no cover - numpy is a dependency
            pass
        return None
    value = complex(answer)
    return value if cmath.isfinite(value) else None


def _close(value: complex, target: complex, rel_tol: float) -> bool:
    return abs(value - target) <= rel_tol * max(abs(target), 1e-12)


def check_answer(exercise: Exercise, answer: object) -> Verdict:
    """Check a student's answer against an exercise.

    Parameters
    ----------
    exercise : Exercise
        The exercise; its values are computed now, once.
    answer : number or Ellipsis
        The student's value; ``...`` (or None) means not answered yet.

    Returns
    -------
    Verdict
        Right within the exercise's tolerance; else the first known mistake whose value the
        answer matches (named, with its hint); else wrong, with the exercise's hint.
    """
    if answer is Ellipsis or answer is None:
        return Verdict(exercise.name, Outcome.NO_ANSWER, NO_ANSWER)
    value = _as_number(answer)
    if value is None:
        return Verdict(exercise.name, Outcome.NOT_A_NUMBER,
                       f"got {answer!r}; enter a plain finite number, e.g. 0.5 or -3.2.")
    values = exercise.compute()
    expected = complex(values["answer"])
    unit = f" {exercise.unit}" if exercise.unit else ""
    if _close(value, expected, exercise.rel_tol):
        return Verdict(exercise.name, Outcome.RIGHT,
                       f"{_fmt(value)}{unit} is right ({exercise.tolerance_text()}).")
    for mistake in exercise.mistakes_given(values):
        if _close(value, complex(mistake.value(expected)), exercise.rel_tol):
            return Verdict(exercise.name, Outcome.KNOWN_MISTAKE,
                           f"{_fmt(value)}{unit} looks like {mistake.name}. {mistake.hint}")
    message = f"{_fmt(value)}{unit} is not {exercise.tolerance_text()} of the answer. {exercise.hint}"
    return Verdict(exercise.name, Outcome.WRONG, message.rstrip())


def _fmt(value: complex) -> str:
    if value.imag == 0:
        return f"{value.real:.4g}"
    return f"{value.real:.4g}{value.imag:+.4g}i"
