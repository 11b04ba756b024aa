r"""Lesson 01's exercises, the Appendix's pure rolling (eqs. (58)-(69)); texts in lesson01.yaml."""

from __future__ import annotations

import math

from heaviside.airplane import load_airplane
from heaviside.appendix import pure_roll_rate
from heaviside.teaching.panels.operators import example_i_roll as _example_i_roll

#: The time (s) at which exercise 3 asks for the roll rate.
PROBE_TIME = 0.5


def facts() -> dict[str, float]:
    """The numbers the texts quote: the table's fastest speed, Example I's speed (ft/s), the probe time."""
    airplane = load_airplane()
    return {"fast_speed": max(airplane.tabulated_speeds), "example_speed": airplane.example_i["U0"],
            "probe_time": PROBE_TIME}


def _fast_roll() -> tuple[float, float]:
    """``(L_p, L0)`` at the fastest tabulated speed: its L_p, and Example I's C_l, C_n by (31)."""
    airplane = load_airplane()
    condition, fast = airplane.example_i, max(airplane.tabulated_speeds)
    L0, _ = airplane.control_accelerations(condition["C_l"], condition["C_n"], fast)
    return airplane.derivatives(fast).L_p, L0


def _steady(L_p: float, L0: float) -> float:
    return L0 / -L_p


def steady_roll_fast() -> dict[str, float]:
    """The steady roll rate L0/(−L_p) at the fastest speed; Example I's instead, and L0 × L_p."""
    L_p, L0 = _fast_roll()
    return {"answer": _steady(L_p, L0), "example_speed": _steady(*_example_i_roll()), "product": -L0 * L_p}


def time_to_90_percent() -> dict[str, float]:
    """ln 10/(−L_p) at the fastest speed; the time constant, ln(1/0.9)/(−L_p) and Example I's L_p."""
    L_p = _fast_roll()[0]
    return {"answer": math.log(10.0) / -L_p, "time_constant": 1.0 / -L_p,
            "ninety_percent_left": math.log(1 / 0.9) / -L_p,
            "example_speed": math.log(10.0) / -_example_i_roll()[0]}


def half_damping() -> dict[str, float]:
    """p at PROBE_TIME with Example I's L0 and L_p/2, eq. (66); with the full L_p; the new steady value."""
    L_p, L0 = _example_i_roll()
    return {"answer": float(pure_roll_rate([PROBE_TIME], L_p / 2, L0)[0]),
            "full_damping": float(pure_roll_rate([PROBE_TIME], L_p, L0)[0]),
            "steady": _steady(L_p / 2, L0)}
