"""The notebooks' check against scipy (heaviside.teaching.reference)."""

import subprocess
import sys

import numpy as np
import pytest

from heaviside.teaching.reference import check_against_scipy, controllable_form, linear_system


def decay(t):
    return 1.0 - np.exp(-2.0 * t)     # x' = -2 x + 2, x(0) = 0


def test_an_exact_solution_agrees_and_the_verdict_is_stable(capsys):
    t = np.linspace(0.0, 3.0, 31)
    check = check_against_scipy(lambda _t, x: -2.0 * x + 2.0, [0.0], t, decay, what="1 - e^(-2t)",
                                unit="rad/s")
    assert check.agrees and check.max_error < 1e-9
    assert capsys.readouterr().out == f"{check.verdict}\n"
    assert check.verdict.startswith("1 - e^(-2t) and scipy's solve_ivp agree: largest difference below 1e-")
    assert check.verdict.endswith(" rad/s (tolerance 1e-08 rad/s)")
    np.testing.assert_allclose(check.numerical, decay(t), atol=1e-9)


def test_a_wrong_curve_is_said_to_disagree_with_its_error(capsys):
    t = np.linspace(0.0, 3.0, 31)
    wrong = 1.0 - np.exp(-2.1 * t)
    check = check_against_scipy(lambda _t, x: -2.0 * x + 2.0, [0.0], t, wrong, verbose=False)
    assert not check.agrees
    expected_error = np.max(np.abs(wrong - decay(t)))
    assert check.max_error == pytest.approx(expected_error, rel=1e-6)
    assert check.verdict == (f"the expansion and scipy's solve_ivp DISAGREE: largest difference "
                             f"{check.max_error:.3g} exceeds the tolerance 1e-08")
    assert capsys.readouterr().out == ""


def test_a_linear_system_compares_the_chosen_component():
    A = [[0.0, 1.0], [-4.0, 0.0]]                       # x'' = -4 x + 4: x = 1 - cos 2t
    t = np.linspace(0.0, 2.0, 21)
    check = check_against_scipy(linear_system(A, [0.0, 4.0]), [0.0, 0.0], t, 2 * np.sin(2 * t), component=1,
                                verbose=False)
    assert check.agrees
    forced = check_against_scipy(linear_system(A, lambda time: [0.0, 4.0 * np.cos(0 * time)]), [0.0, 0.0], t,
                                 1 - np.cos(2 * t), verbose=False)
    assert forced.agrees
    summed = check_against_scipy(linear_system(A, [0.0, 4.0]), [0.0, 0.0], t,
                                 1 - np.cos(2 * t) + 2 * np.sin(2 * t),
                                 output=lambda _t, states: states[0] + states[1], verbose=False)
    assert summed.agrees


def test_bad_times_and_mismatched_values_are_named():
    with pytest.raises(ValueError, match="t: expected at least two increasing times"):
        check_against_scipy(lambda _t, x: x, [0.0], [1.0, 0.5], [0.0, 0.0])
    with pytest.raises(ValueError, match=r"expected: expected 3 values, one per time; got shape \(2,\)"):
        check_against_scipy(lambda _t, x: x, [0.0], [0.0, 0.5, 1.0], [0.0, 0.0])
    with pytest.raises(ValueError, match="linear_system: A: expected a square matrix"):
        linear_system([[1.0, 2.0]], [0.0])


LINUX = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the check forks only on Linux")


@LINUX
def test_the_forked_integration_returns_scipys_values_bit_for_bit():
    from heaviside.teaching.reference import _in_forked_child, _solve

    A = np.array([[-0.5, 2.0], [-2.0, -0.5]])
    task = (linear_system(A, lambda s: np.array([np.sin(3 * s), 0.0])), np.array([1.0, 0.0]),
            np.linspace(0.0, 4.0, 41), {"method": "DOP853", "rtol": 1e-11, "atol": 1e-13})
    here, there = _solve(task), _in_forked_child(_solve, task)
    assert there["error"] is None and there["warnings"] == []
    np.testing.assert_array_equal(there["states"], here["states"])


@LINUX
def test_an_error_in_the_right_hand_side_comes_back_from_the_child_with_its_message():
    from heaviside.teaching.reference import _in_forked_child, _solve

    def broken(_t, _x):
        raise ZeroDivisionError("the gust ended at t = 0")

    outcome = _in_forked_child(_solve, (broken, np.zeros(1), np.array([0.0, 1.0]), {}))
    assert outcome["states"] is None
    assert outcome["error"] == "ZeroDivisionError: the gust ended at t = 0"


@LINUX
def test_a_warning_raised_in_the_child_is_raised_again_here():
    from heaviside.teaching.reference import _in_forked_child, _solve

    def warns(_t, x):
        import warnings

        warnings.warn("stiff here", RuntimeWarning, stacklevel=1)
        return -x

    outcome = _in_forked_child(_solve, (warns, np.ones(1), np.array([0.0, 0.1]), {}))
    assert ("stiff here", RuntimeWarning) in outcome["warnings"]


@LINUX
def test_a_lesson_kernel_never_loads_scipy_for_its_check():
    code = ("import sys, numpy as np\n"
            "from heaviside.teaching.reference import check_against_scipy\n"
            "t = np.linspace(0, 2, 21)\n"
            "check_against_scipy(lambda _t, x: -x, [1.0], t, np.exp(-t), verbose=False)\n"
            "print(sorted(m for m in sys.modules if m == 'scipy' or m.startswith('scipy.')))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert loaded.strip() == "[]"


def test_a_failed_integration_is_named():
    with pytest.raises(RuntimeError, match="solve_ivp failed: ZeroDivisionError"):
        check_against_scipy(lambda _t, _x: 1 / 0, [0.0], [0.0, 1.0], [0.0, 0.0], verbose=False)


@pytest.mark.parametrize("seed", range(20))
def test_the_controllable_form_is_the_one_scipy_gives(seed):
    from scipy import signal

    rng = np.random.default_rng(seed)
    order = int(rng.integers(1, 7))
    F, f = rng.normal(size=order + 1), rng.normal(size=int(rng.integers(0, order + 1)) + 1)
    for ours, scipys in zip(controllable_form(f, F), signal.tf2ss(f, F), strict=True):
        np.testing.assert_allclose(ours, scipys, rtol=1e-13, atol=1e-13)


def test_the_controllable_form_names_a_bad_numerator_or_denominator():
    with pytest.raises(ValueError, match=r"^f: expected a numerator of degree at most deg F = 1"):
        controllable_form([1.0, 0.0, 0.0], [1.0, 2.0])
    with pytest.raises(ValueError, match=r"^F: expected a polynomial of degree 1 or more"):
        controllable_form([1.0], [3.0])
