r"""Lesson 03's exercises, the roots of F(D) = 0 (eqs. (11)-(12), figs. 1-2); texts in lesson03.yaml."""

from __future__ import annotations

import numpy as np

from heaviside.airplane import load_airplane
from heaviside.examples import mode_root
from heaviside.lateral import stability_quartic
from heaviside.root_finding import split_estimates, synthetic_division
from heaviside.roots import roots
from heaviside.teaching.panels.root_finding import CLOSED_GAP


def facts() -> dict[str, float]:
    """The numbers the texts quote: the table's fastest speed (ft/s, the row notebook 02 tabulates),
    the printed rolling root λ1 of (37) and its negative, and the panel's closing gap."""
    airplane = load_airplane()
    rolling = airplane.printed["example_I"]["lambda_1"]
    return {"fast_speed": max(airplane.tabulated_speeds), "rolling_root": rolling, "negated_root": -rolling,
            "closed_gap": CLOSED_GAP}


def _quartic_at(speed: float) -> np.ndarray:
    """The stability quartic (35) from the derivative table at ``speed`` ft/s."""
    airplane = load_airplane()
    return stability_quartic(airplane.derivatives(speed), airplane.g)


def _printed_quartic() -> np.ndarray:
    """The report's printed (35a)."""
    return np.asarray(load_airplane().printed["example_I"]["F"], dtype=float)


def small_root_150() -> dict[str, float]:
    """The split estimate -d/c of the small root at the fastest tabulated speed; -a, and -c/d."""
    large, small = split_estimates(_quartic_at(max(load_airplane().tabulated_speeds)))[:2]
    return {"answer": small, "large_root": large, "upside_down": -1 / small}


def table_pair_modulus() -> dict[str, float]:
    """The modulus R of the oscillation's root of the table's quartic (its c is not the printed one);
    the printed quartic's, the imaginary part, R²."""
    table = mode_root(roots(_quartic_at(load_airplane().example_i["U0"])), "oscillation")
    printed = mode_root(roots(_printed_quartic()), "oscillation")
    return {"answer": abs(table), "printed": abs(printed), "imaginary": table.imag,
            "squared": abs(table) ** 2}


def remainder_printed_root() -> dict[str, float]:
    """F(λ1) of the printed (35a) at the printed λ1 of (37), synthetic division's remainder; F(−λ1)."""
    rolling = load_airplane().printed["example_I"]["lambda_1"]
    _, remainder = synthetic_division(_printed_quartic(), rolling)
    return {"answer": remainder, "negated_root": float(np.polyval(_printed_quartic(), -rolling))}
