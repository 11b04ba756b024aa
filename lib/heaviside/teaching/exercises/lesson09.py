r"""Lesson 09's exercises, your airplane (eqs. (2), (30)-(57) for any data file); texts in lesson09.yaml."""

from __future__ import annotations

import dataclasses

import numpy as np

from heaviside.airplane import AIRPLANE_TEMPLATE_PATH, load_airplane
from heaviside.any_airplane import roll_rate_operators, roots_the_reports_way, turn
from heaviside.modes import lateral_modes

# The turn of exercise 3: the Navion at its cruise condition, 30 deg of bank in 4 s.
TURN_AIRPLANE = "navion"
TURN_BANK_DEG = 30.0
TURN_TIME = 4.0


def facts() -> dict[str, float]:
    """The numbers the texts quote: the bank (deg) and the time (s) of exercise 3's turn."""
    return {"turn_bank_deg": TURN_BANK_DEG, "turn_time": TURN_TIME}


def _template_damping(side_force: bool) -> float:
    """The lateral oscillation's damping ratio of the template at its first flight condition."""
    plane = load_airplane(AIRPLANE_TEMPLATE_PATH)
    derivatives = plane.derivatives(plane.tabulated_speeds[0])
    if not side_force:
        derivatives = dataclasses.replace(derivatives, Y_v=0.0, Y_r=0.0)
    F = roll_rate_operators(derivatives, plane.g)[2]
    modes = lateral_modes(roots_the_reports_way(F).roots)
    return next(mode for mode in modes if mode.family == "oscillation").damping_ratio


def _largest_turn_sideslip(side_force: bool) -> float:
    """The sideslip (deg) of largest magnitude, with its sign, during exercise 3's turn."""
    plane = load_airplane(TURN_AIRPLANE)
    motion = turn(plane, plane.tabulated_speeds[0], TURN_BANK_DEG, TURN_TIME, side_force=side_force)
    t = np.linspace(0.0, TURN_TIME, 2001)
    beta = np.degrees(motion.sideslip_angle(t))
    return float(beta[np.argmax(np.abs(beta))])


def template_wing_loading() -> dict[str, float]:
    """The template's W/S; the mass per area, and S/W."""
    plane = load_airplane(AIRPLANE_TEMPLATE_PATH)
    loading = plane.gross_weight / plane.wing_area
    return {"answer": loading, "mass": loading / plane.g, "upside_down": 1 / loading}


def template_dutch_roll_damping() -> dict[str, float]:
    """The template's Dutch-roll damping ratio with side force; without it."""
    return {"answer": _template_damping(side_force=True),
            "no_side_force": _template_damping(side_force=False)}


def navion_fast_turn_sideslip() -> dict[str, float]:
    """The largest sideslip (deg) of exercise 3's turn with side force; without it."""
    return {"answer": _largest_turn_sideslip(side_force=True),
            "no_side_force": _largest_turn_sideslip(side_force=False)}
