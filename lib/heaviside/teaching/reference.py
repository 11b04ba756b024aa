r"""The notebooks' independent check: scipy's ``solve_ivp`` on the same equations as an expansion.

The report's answers come from Heaviside's expansion theorem (6)-(10); a lesson checks one by
integrating the same differential equations step by step with scipy, from the same rest state,
and comparing. :func:`check_against_scipy` does that once for every notebook and prints one
deterministic line: the verdict, the tolerance and the largest difference (rounded up to a power
of ten, so the line does not change with the last bits of round-off).

scipy (its integrate, linalg, optimize and special modules: about 55 MiB) is loaded only for the
integration, and, on Linux (where forking a process with threads is safe for what the child
does), in a short-lived child process: the child is a copy of the kernel (it sees the same
right-hand side, closures and all), imports scipy, integrates, sends back scipy's values and
exits. A lesson's kernel so never holds scipy, and a class's many kernels stay lean; the values
are scipy's own, bit for bit, and a warning scipy raises in the child is raised again in the
kernel. Where scipy is already loaded, or on another system, the integration runs in the process
itself.

Public API
----------
check_against_scipy
    Integrate :math:`\dot x = f(t, x)` with solve_ivp and compare one component with a curve.
linear_system
    The right-hand side :math:`A x + u(t)` of a linear system with a forcing vector or function.
controllable_form
    A state-space form (A, B, C, D) of ``x = f(D)/F(D) u``, the one ``scipy.signal.tf2ss`` gives.
integrate
    scipy's ``solve_ivp`` states at given times, computed in a forked child (see above).
ScipyCheck
    The comparison: scipy's values, the largest difference, the verdict.
"""

from __future__ import annotations

import math
import os
import pickle
import sys
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from heaviside.checks import PolyLike, as_poly, expected

__all__ = ["ScipyCheck", "check_against_scipy", "controllable_form", "integrate", "linear_system"]


@dataclass(frozen=True)
class ScipyCheck:
    """A curve compared with scipy's integration of the same equations.

    Attributes
    ----------
    what : str
        What was compared, e.g. ``"(66)"`` or ``"the expansion of (30)"``.
    t, numerical : numpy.ndarray
        The times and scipy's values of the compared quantity there.
    max_error : float
        The largest absolute difference between the curve and scipy's values.
    tolerance : float
        The largest difference accepted as agreement.
    unit : str
        Unit of the compared quantity, for the verdict.
    """

    what: str
    t: np.ndarray
    numerical: np.ndarray
    max_error: float
    tolerance: float
    unit: str = ""

    @property
    def agrees(self) -> bool:
        """True when the largest difference is within the tolerance."""
        return self.max_error <= self.tolerance

    @property
    def verdict(self) -> str:
        """One deterministic line: agreement (with the difference's order of magnitude) or not."""
        unit = f" {self.unit}" if self.unit else ""
        if self.agrees:
            return (f"{self.what} and scipy's solve_ivp agree: largest difference "
                    f"{_order_of_magnitude(self.max_error)}{unit} (tolerance {self.tolerance:.0e}{unit})")
        return (f"{self.what} and scipy's solve_ivp DISAGREE: largest difference {self.max_error:.3g}{unit} "
                f"exceeds the tolerance {self.tolerance:.0e}{unit}")

    def __str__(self) -> str:
        return self.verdict


def _order_of_magnitude(error: float) -> str:
    """``"below 1e-11"`` for 3.2e-12: the power of ten above, stable against round-off."""
    if error == 0:
        return "0"
    return f"below {10.0 ** math.ceil(math.log10(error)):.0e}"


def linear_system(A, forcing) -> Callable[[float, np.ndarray], np.ndarray]:
    r"""The right-hand side :math:`\dot x = A x + u(t)`, for a forcing vector u or a function u(t)."""
    A = np.asarray(A, dtype=float)
    if A.ndim != 2 or A.shape[0] != A.shape[1]:
        raise ValueError(f"linear_system: A: expected a square matrix; got shape {A.shape!r}")
    if callable(forcing):
        return lambda time, x: A @ x + np.asarray(forcing(time), dtype=float)
    constant = np.asarray(forcing, dtype=float)
    if constant.shape != (A.shape[0],):
        raise ValueError(f"linear_system: forcing: expected a vector of {A.shape[0]} values or a function; "
                         f"got {forcing!r}")
    return lambda _time, x: A @ x + constant


def controllable_form(f: PolyLike, F: PolyLike) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    r"""A state-space form of :math:`x = \frac{f(D)}{F(D)} u` (eq. (6)'s operator), for an integrator.

    The controllable canonical form: with :math:`F = a_0 D^n + a_1 D^{n-1} + \dots + a_n` and the
    numerator padded to n + 1 coefficients and divided by :math:`a_0`, the first row of A is
    :math:`-a_1/a_0, \dots, -a_n/a_0`, ones stand below the diagonal, :math:`B = e_1`,
    :math:`C = b_{1..n} - b_0 a_{1..n}/a_0` and :math:`D = b_0`: the matrices
    ``scipy.signal.tf2ss(f, F)`` returns, computed without loading scipy.

    Parameters
    ----------
    f, F : sequence of float
        Numerator and denominator, highest power first; deg f <= deg F, deg F >= 1.

    Returns
    -------
    (A, B, C, D) : numpy.ndarray, shapes (n, n), (n, 1), (1, n), (1, 1)

    Raises
    ------
    ValueError
        Bad coefficients, deg F < 1, or deg f > deg F.

    >>> A, B, C, D = controllable_form([1.0, 2.0], [1.0, 3.0, 2.0])
    >>> A.tolist(), B.ravel().tolist(), C.tolist(), D.tolist()
    ([[-3.0, -2.0], [1.0, 0.0]], [1.0, 0.0], [[1.0, 2.0]], [[0.0]])
    """
    F = as_poly(F, "F")
    f = as_poly(f, "f", allow_zero=True)
    order = F.size - 1
    if order < 1:
        raise expected("F", "a polynomial of degree 1 or more", F.tolist())
    if f.size > F.size:
        raise expected("f", f"a numerator of degree at most deg F = {order}", f.tolist())
    numerator = np.concatenate([np.zeros(F.size - f.size), f]) / F[0]
    denominator = F / F[0]
    A = np.vstack([-denominator[1:], np.eye(order - 1, order)])
    B = np.eye(order, 1)
    C = (numerator[1:] - numerator[0] * denominator[1:]).reshape(1, order)
    D = np.array([[numerator[0]]])
    return A, B, C, D


def check_against_scipy(rhs: Callable, x0, t, expected, *, component: int = 0, output: Callable | None = None,
                        tolerance: float = 1e-8,
                        what: str = "the expansion", unit: str = "", verbose: bool = True,
                        **solver_options) -> ScipyCheck:
    r"""Integrate :math:`\dot x = f(t, x)`, :math:`x(t_0) = x_0` with scipy and compare one component.

    The integration is DOP853 with ``rtol=1e-11``, ``atol=1e-13`` (far tighter than any
    tolerance a lesson asks for), on ``t[0] .. t[-1]``, evaluated at the times ``t``;
    ``solver_options`` are passed on to :func:`scipy.integrate.solve_ivp` (e.g. ``max_step``
    for an input that switches off).

    Parameters
    ----------
    rhs : callable(t, x) -> array
        The right-hand side, as for :func:`scipy.integrate.solve_ivp`.
    x0 : array_like
        The state at ``t[0]``.
    t : array_like
        Increasing times at which to compare, s.
    expected : callable(t) -> array, or array_like
        The curve under test (e.g. an expansion's :class:`heaviside.expansion.Response`), or its
        values at ``t``.
    component : int
        Which component of the state is compared.
    output : callable(t, states) -> array, optional
        Instead of one component, the compared quantity from the times and scipy's states (shape
        ``(len(x0), len(t))``), e.g. ``C @ states`` for a state-space output.
    tolerance : float
        The largest absolute difference accepted.
    what, unit : str
        Names the curve and the unit in the verdict.
    verbose : bool
        Print the verdict (a notebook cell's output).
    **solver_options
        Passed to solve_ivp, replacing the defaults above.

    Returns
    -------
    ScipyCheck

    Raises
    ------
    ValueError
        For times that are not increasing, or ``expected`` values that do not match them.
    RuntimeError
        When scipy's integration fails (its message is given).
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0):
        raise ValueError(f"check_against_scipy: t: expected at least two increasing times; got {t!r}")
    values = np.asarray(expected(t) if callable(expected) else expected)
    if values.shape != t.shape:
        raise ValueError(f"check_against_scipy: expected: expected {t.size} values, one per time; "
                         f"got shape {values.shape!r}")
    options = {"method": "DOP853", "rtol": 1e-11, "atol": 1e-13, **solver_options}
    states = integrate(rhs, np.asarray(x0, dtype=float), t, options)
    numerical = states[component] if output is None else np.asarray(output(t, states))
    max_error = float(np.max(np.abs(values - numerical)))
    result = ScipyCheck(what=what, t=t, numerical=numerical, max_error=max_error, tolerance=tolerance,
                        unit=unit)
    if verbose:
        print(result.verdict)
    return result


def integrate(rhs: Callable, x0: np.ndarray, t: np.ndarray, options: dict) -> np.ndarray:
    """scipy's ``solve_ivp(rhs, (t[0], t[-1]), x0, t_eval=t, **options).y``, scipy loaded in a forked child.

    Raises
    ------
    RuntimeError
        When the integration fails (scipy's message, or the error the right-hand side raised).
    """
    task = (rhs, x0, t, options)
    if "scipy.integrate" in sys.modules or not sys.platform.startswith("linux"):
        outcome = _solve(task)
    else:
        outcome = _in_forked_child(_solve, task)
    for message, category in outcome["warnings"]:
        warnings.warn(message, category, stacklevel=3)
    if outcome["error"] is not None:
        raise RuntimeError(f"check_against_scipy: solve_ivp failed: {outcome['error']}")
    return outcome["states"]


def _solve(task: tuple) -> dict:
    """Run solve_ivp on ``(rhs, x0, t, options)``; its states, or its failure, and the warnings it raised."""
    rhs, x0, t, options = task
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            from scipy.integrate import solve_ivp

            solution = solve_ivp(rhs, (t[0], t[-1]), x0, t_eval=t, **options)
            error = None if solution.success else solution.message
        except Exception as failure:  # the right-hand side's own error, reported by the parent
            solution, error = None, f"{type(failure).__name__}: {failure}"
    return {"states": None if error else solution.y, "error": error,
            "warnings": [(str(w.message), w.category) for w in caught]}


def _in_forked_child(function: Callable[[tuple], dict], task: tuple) -> dict:
    """``function(task)`` computed in a forked child process and returned to this one through a pipe."""
    for stream in (sys.stdout, sys.stderr):  # the child must not inherit (and print) unflushed text
        stream.flush()
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: compute, send, exit without running the parent's exit handlers
        os.close(read_end)
        try:
            payload = pickle.dumps(function(task))
        except BaseException as failure:
            payload = pickle.dumps({"states": None, "error": f"{type(failure).__name__}: {failure}",
                                    "warnings": []})
        with os.fdopen(write_end, "wb") as pipe:
            pipe.write(payload)
        os._exit(0)
    os.close(write_end)
    with os.fdopen(read_end, "rb") as pipe:
        payload = pipe.read()
    _, status = os.waitpid(pid, 0)
    if not payload:
        raise RuntimeError(f"check_against_scipy: the integrating child process ended without an answer "
                           f"(wait status {status})")
    return pickle.loads(payload)
