r"""The report's ways of finding the roots of F(D) = 0: NACA Report 560 eqs. (11)-(12), (37)-(39), figs. 1-2.

The real roots from the curve of F on the real axis and the split estimates of (11); a found
root divided out; the complex roots from the map of F(x + iy) (fig. 1), the vector diagram
(fig. 2) and Newton's method justified by (12). The polished solver is :func:`heaviside.roots`.

Public API
----------
real_axis_curve, real_roots_on_axis
    F(D) on the real axis, and the real roots where it changes sign (eq. (11), (37)).
split_estimates
    The first guesses -a (large root) and -d/c (small root) of eq. (11).
synthetic_division
    Divide out a found root, reducing the degree: quotient and remainder.
polynomial_map, zero_contours
    The map of F(x + iy) of fig. 1, and its zero contours of Re F and Im F (they cross at roots).
vector_diagram, VectorDiagram
    Fig. 2: the terms of F at a trial D = R e^{i theta}, head to tail, and the gap to closure.
newton_path, NewtonPath
    Newton's method in the complex plane, justified by the Cauchy-Riemann relation (12).
"""

from __future__ import annotations

from dataclasses import dataclass

import contourpy
import numpy as np

from heaviside.checks import (
    PolyLike,
    as_poly,
    expected,
    finite_complex,
    finite_real,
    finite_real_array,
    positive_int,
    positive_real,
)

__all__ = [
    "NewtonPath",
    "VectorDiagram",
    "newton_path",
    "polynomial_map",
    "real_axis_curve",
    "real_roots_on_axis",
    "split_estimates",
    "synthetic_division",
    "vector_diagram",
    "zero_contours",
]


def real_axis_curve(F: PolyLike, x) -> np.ndarray:
    """F(D) for real D: the curve whose crossings of the D axis are the real roots (eq. (11), (37)).

    Parameters
    ----------
    F : sequence of real numbers
        Polynomial coefficients in D, highest power first.
    x : array_like of float
        Real values of D.

    Returns
    -------
    numpy.ndarray
        F(x), the shape of ``x``.

    Raises
    ------
    ValueError
        If `F` is not a valid real polynomial or `x` holds a NaN or infinity.
    """
    F = as_poly(F, "F")
    x = finite_real_array(x, "x")
    if np.iscomplexobj(F):
        raise expected("F", "real polynomial coefficients", F)
    return np.polyval(F, x)


def real_roots_on_axis(F: PolyLike, lower: float, upper: float, samples: int = 2001) -> np.ndarray:
    """The real roots of F(D) = 0 in [lower, upper], read off the real-axis curve (eq. (37)).

    F is sampled at ``samples`` equally spaced points; each change of sign brackets a root,
    which is then refined by bisection (all brackets at once) until the bracket is as narrow
    as floating point allows.

    Parameters
    ----------
    F : sequence of real numbers
        Polynomial coefficients in D, highest power first.
    lower, upper : float
        The interval of D searched, ``lower < upper``.
    samples : int
        Number of sample points (at least 2).

    Returns
    -------
    numpy.ndarray of float
        The roots found, ascending.

    Raises
    ------
    ValueError
        For a bad polynomial, ``lower >= upper``, a non-finite bound, or ``samples < 2``.

    Notes
    -----
    Like reading a plotted curve, this finds only roots where F changes sign: a double root
    (the curve touching the axis) or two roots closer than the sample spacing are missed.
    """
    lower = finite_real(lower, "lower")
    upper = finite_real(upper, "upper")
    if not lower < upper:
        raise expected("upper", f"a bound above lower = {lower!r}", upper)
    x = np.linspace(lower, upper, positive_int(samples, "samples", minimum=2))
    values = real_axis_curve(F, x)
    coefficients = as_poly(F, "F")
    brackets = np.flatnonzero(values[:-1] * values[1:] < 0)
    refined = _bisect(coefficients, x[brackets], x[brackets + 1])
    return np.sort(np.concatenate([x[values == 0], refined]))


def _bisect(coefficients: np.ndarray, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """Bisect every bracket ``[left, right]`` (F changes sign across each) down to adjacent floats."""
    sign_left = np.sign(np.polyval(coefficients, left))
    for _ in range(1100):  # enough halvings to reach adjacent floats from any finite bracket
        middle = 0.5 * (left + right)
        open_ = (middle > left) & (middle < right)
        if not open_.any():
            break
        sign_middle = np.sign(np.polyval(coefficients, middle))
        same = (sign_middle == sign_left) & open_
        left = np.where(same, middle, left)
        right = np.where(open_ & ~same, middle, right)
    exact = np.polyval(coefficients, left) == 0
    return np.where(exact, left, 0.5 * (left + right))


def split_estimates(F: PolyLike) -> tuple[float, float]:
    """The report's first guesses at the real roots, eq. (11): a large one and a small one.

    For ``F(D) = D^4 + a D^3 + b D^2 + c D + d``, a large root is near ``D^4 = -a D^3``,
    i.e. ``D = -a``, and a small one near ``c D + d = 0``, i.e. ``D = -d/c``. For any degree
    (leading coefficient ``a0``) the estimates are ``-a1/a0`` and ``-a_n/a_{n-1}``.

    Parameters
    ----------
    F : sequence of real numbers
        Polynomial coefficients in D, highest power first, degree at least 2.

    Returns
    -------
    (large, small) : tuple of float

    Raises
    ------
    ValueError
        If `F` is not a valid polynomial of degree >= 2, or its D coefficient (``c``) is 0,
        so that ``-d/c`` does not exist.
    """
    F = as_poly(F, "F")
    if F.size < 3:
        raise expected("F", "a polynomial of degree 2 or more", F)
    if F[-2] == 0:
        raise expected("F", "a non-zero coefficient c of D (the estimate is -d/c)", F)
    return float(-F[1].real / F[0].real), float(-F[-1].real / F[-2].real)


def synthetic_division(F: PolyLike, root) -> tuple[np.ndarray, complex]:
    """Divide F(D) by (D - root), the report's reduction of the degree by a found root.

    Horner's scheme: ``F(D) = (D - root) Q(D) + remainder``; the remainder is F(root),
    zero (to round-off) when ``root`` is a root.

    Parameters
    ----------
    F : sequence of numbers
        Polynomial coefficients in D, highest power first, degree at least 1.
    root : float or complex
        The value divided out.

    Returns
    -------
    (quotient, remainder) : numpy.ndarray, float or complex
        ``quotient`` has degree one less, highest power first; real when `F` and `root` are
        real.

    Raises
    ------
    ValueError
        If `F` is not a valid polynomial of degree >= 1, or `root` is not a finite number.
    """
    F = as_poly(F, "F")
    root = finite_complex(root, "root")
    if F.size < 2:
        raise expected("F", "a polynomial of degree 1 or more", F)
    if root.imag == 0 and not np.iscomplexobj(F):
        root = root.real
    partial = np.empty(F.size, dtype=np.result_type(F, root))
    partial[0] = F[0]
    for k in range(1, F.size):
        partial[k] = F[k] + root * partial[k - 1]
    return partial[:-1], partial[-1]


def polynomial_map(F: PolyLike, x, y) -> np.ndarray:
    """F(x + iy) on a grid: the map of the polynomial of fig. 1.

    Parameters
    ----------
    F : sequence of numbers
        Polynomial coefficients in D, highest power first.
    x, y : array_like of float, 1-D
        Grid lines of the real and imaginary parts of D.

    Returns
    -------
    numpy.ndarray of complex, shape (len(y), len(x))
        ``values[j, i] = F(x[i] + i y[j])`` (rows follow y, as matplotlib's contour expects).

    Raises
    ------
    ValueError
        For a bad polynomial, or x, y not 1-D arrays of finite numbers.
    """
    F = as_poly(F, "F")
    x = finite_real_array(x, "x")
    y = finite_real_array(y, "y")
    for name, line in (("x", x), ("y", y)):
        if line.ndim != 1:
            raise expected(name, "a 1-D array of grid lines", line)
    return np.polyval(F, x[np.newaxis, :] + 1j * y[:, np.newaxis])


def zero_contours(F: PolyLike, x, y) -> dict[str, list[np.ndarray]]:
    """The curves Re F(x+iy) = 0 and Im F(x+iy) = 0 of fig. 1; the roots are where they cross.

    Parameters
    ----------
    F, x, y
        As :func:`polynomial_map`.

    Returns
    -------
    dict with keys ``"real"`` and ``"imag"``
        Each a list of arrays of shape (k, 2): points (x, y) along one piece of the zero
        contour of Re F, resp. Im F (by ``contourpy``, marching squares).

    Raises
    ------
    ValueError
        As :func:`polynomial_map`.
    """
    values = polynomial_map(F, x, y)
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    contours = {}
    for key, part in (("real", values.real), ("imag", values.imag)):
        generator = contourpy.contour_generator(x, y, part, line_type=contourpy.LineType.Separate)
        contours[key] = [np.asarray(line) for line in generator.lines(0.0)]
    return contours


@dataclass(frozen=True)
class VectorDiagram:
    """The vectors of fig. 2 for one trial D = R e^{iθ}.

    Attributes
    ----------
    trial : complex
        The trial value of D.
    terms : numpy.ndarray of complex, shape (n+1,)
        ``a_k D^{n-k}``: the terms of F(D), highest power first.
    vertices : numpy.ndarray of complex, shape (n+2,)
        The polygon drawn head to tail from the origin: 0, then the partial sums.
    gap : complex
        F(D), the vector from the origin to the last vertex; zero when the polygon closes.
    """

    trial: complex
    terms: np.ndarray
    vertices: np.ndarray
    gap: complex


def vector_diagram(F: PolyLike, R: float, theta: float) -> VectorDiagram:
    """The report's graphical trial, fig. 2: F(D) at D = R e^{iθ} as a chain of term vectors.

    Each term ``a_k D^{n-k} = a_k R^{n-k} e^{i(n-k)θ}`` is a vector of length
    ``|a_k| R^{n-k}`` turned by ``(n-k)θ`` (plus π if ``a_k < 0``). Laid head to tail, they
    close (the gap F(D) vanishes) exactly when D is a root: θ turns the vectors against each
    other and R changes their relative lengths.

    Parameters
    ----------
    F : sequence of numbers
        Polynomial coefficients in D, highest power first.
    R : float
        Modulus of the trial root, > 0.
    theta : float
        Its angle, rad.

    Returns
    -------
    VectorDiagram

    Raises
    ------
    ValueError
        For a bad polynomial, ``R <= 0`` or a non-finite R or θ.
    """
    F = as_poly(F, "F")
    R = positive_real(R, "R", "a positive finite modulus")
    theta = finite_real(theta, "theta")
    trial = R * np.exp(1j * theta)
    powers = np.arange(F.size - 1, -1, -1)
    terms = F * trial**powers
    vertices = np.concatenate([[0j], np.cumsum(terms)])
    return VectorDiagram(complex(trial), terms, vertices, complex(vertices[-1]))


@dataclass(frozen=True)
class NewtonPath:
    """The iterates of :func:`newton_path`: ``points[0]`` is the start, ``points[-1]`` the last."""

    points: np.ndarray
    converged: bool


def newton_path(F: PolyLike, start, tol: float = 1e-12, max_steps: int = 50) -> NewtonPath:
    r"""Newton's method in the complex plane, the "process analogous to Newton's method" of (12).

    .. math:: \frac{\partial F}{\partial x} = -i \frac{\partial F}{\partial y}        \tag{12}

    Because F is analytic, its change along x and its change along y are the same complex
    number up to the factor -i (12): the map is conformal, its small parts are squares, and
    the derivative ``F'(D) = \partial F/\partial x`` predicts the change of F in every
    direction. So the step ``D -> D - F(D)/F'(D)`` of the real Newton method works for
    complex D.

    Parameters
    ----------
    F : sequence of numbers
        Polynomial coefficients in D, highest power first, degree >= 1.
    start : complex
        The first trial root (e.g. read from the map of fig. 1).
    tol : float
        Stop when a step is smaller than ``tol * max(1, |D|)``.
    max_steps : int
        At most this many steps.

    Returns
    -------
    NewtonPath
        The iterates, and whether the last step met ``tol``.

    Raises
    ------
    ValueError
        For a bad polynomial or start, ``tol <= 0``, ``max_steps < 1``, or if an iterate
        lands where F'(D) = 0 (a stationary point: the step is undefined).
    """
    F = as_poly(F, "F")
    z = finite_complex(start, "start")
    tol = positive_real(tol, "tol")
    if F.size < 2:
        raise expected("F", "a polynomial of degree 1 or more", F)
    derivative = np.polyder(F)
    points = [z]
    for _ in range(positive_int(max_steps, "max_steps")):
        slope = np.polyval(derivative, z)
        if slope == 0:
            raise expected("start", f"a start whose iterates avoid F'(D) = 0 (reached at D = {z:.6g})", start)
        step = np.polyval(F, z) / slope
        z = z - step
        points.append(complex(z))
        if abs(step) <= tol * max(1.0, abs(z)):
            return NewtonPath(np.array(points), True)
    return NewtonPath(np.array(points), False)
