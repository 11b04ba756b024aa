"""Solution of operational equations: finding the roots of F(D)=0, NACA Report 560 eqs. (11)-(12), figs. 1-2.

Polynomials in D are coefficient sequences, highest power first (``[1, 2, 3]`` is
``D^2 + 2 D + 3``, see ``heaviside/__init__.py``); roots are returned sorted by real part,
then by imaginary part.

Functions
---------
roots
    All roots of F(D) = 0: companion-matrix eigenvalues polished by Newton's method.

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

import numbers
from dataclasses import dataclass

import contourpy
import numpy as np
from scipy.linalg import lapack
from scipy.optimize import brentq

__all__ = [
    "NewtonPath",
    "VectorDiagram",
    "newton_path",
    "polynomial_map",
    "real_axis_curve",
    "real_roots_on_axis",
    "roots",
    "split_estimates",
    "synthetic_division",
    "vector_diagram",
    "zero_contours",
]

_NEWTON_STEPS = 3
_EPS = float(np.finfo(float).eps)
_INF = float("inf")


def _as_real_coefficients(F, name: str = "F", allow_zero: bool = False) -> np.ndarray:
    """Validate polynomial coefficients (highest power first) and trim leading zeros.

    Returns a float array, or a complex array if any coefficient is complex. With
    ``allow_zero`` an all-zero sequence is accepted and returned as ``[0.0]``.
    """
    expected = "polynomial coefficients in D, highest power first, finite numbers"
    if isinstance(F, np.ndarray) and F.ndim == 1 and F.dtype.kind in "fiuc":
        arr = F
    elif F and type(F) in (list, tuple) and all(type(c) in (float, int) for c in F):
        # the common case, checked in plain Python (numpy's overhead dominates for 5 numbers)
        if not all(-_INF < c < _INF for c in F):
            raise ValueError(f"{name}: expected {expected}; got NaN or infinite coefficients in {F!r}")
        k = next((i for i, c in enumerate(F) if c != 0), None)
        if k is None:
            if allow_zero:
                return np.zeros(1)
            raise ValueError(f"{name}: expected {expected} with a non-zero leading term; got all zeros {F!r}")
        return np.array(F[k:], dtype=float)
    else:
        if isinstance(F, (str, bytes)):
            raise ValueError(f"{name}: expected {expected}; got the string {F!r}")
        try:
            items = list(F)
        except TypeError:
            raise ValueError(f"{name}: expected a sequence of {expected}; got {F!r}") from None
        for c in items:
            if isinstance(c, (bool, np.bool_)) or not isinstance(c, (numbers.Number, np.number)):
                raise ValueError(
                    f"{name}: expected {expected}; got the non-numeric coefficient {c!r} in {F!r}"
                )
        arr = np.asarray(items)
    if arr.size == 0:
        raise ValueError(f"{name}: expected {expected}; got an empty sequence")
    arr = arr.astype(complex) if np.iscomplexobj(arr) else arr.astype(float)
    if not np.isfinite(arr).all():
        raise ValueError(f"{name}: expected {expected}; got NaN or infinite coefficients in {F!r}")
    nonzero = np.flatnonzero(arr)
    if nonzero.size == 0:
        if allow_zero:
            return np.zeros(1, dtype=arr.dtype)
        raise ValueError(f"{name}: expected {expected} with a non-zero leading term; got all zeros {F!r}")
    arr = arr[nonzero[0]:]
    if np.iscomplexobj(arr) and not arr.imag.any():
        arr = arr.real.copy()
    return arr


def _horner2(c: list, z: complex) -> tuple[complex, complex]:
    """F(z) and F'(z) by Horner's rule (coefficients highest power first)."""
    p, dp = c[0], 0.0
    for a in c[1:]:
        dp = dp * z + p
        p = p * z + a
    return p, dp


def _polish(F: np.ndarray, z: list, steps: int = _NEWTON_STEPS) -> list:
    """A few Newton steps on the original polynomial.

    A step is kept only if it reduces |F(z)| and is small (below 1e-3 of the distance to the
    nearest other root). Near-multiple roots thus keep their companion-matrix values, whose
    symmetric functions (sum, products) are accurate to round-off; Newton, which converges
    only linearly there, would move them unevenly and spoil those sums.
    """
    c = F.tolist()
    out = []
    for i, zi in enumerate(z):
        gap = None
        p, dp = _horner2(c, zi)
        for _ in range(steps):
            if dp == 0 or p == 0:
                break
            step = p / dp
            if abs(step) <= _EPS * abs(zi):
                break
            if gap is None:
                gap = min((abs(zi - w) for w in z[:i] + z[i + 1 :]), default=_INF)
            if abs(step) > 1e-3 * gap:
                break
            znew = zi - step
            pnew, dpnew = _horner2(c, znew)
            if abs(pnew) >= abs(p):
                break
            zi, p, dp = znew, pnew, dpnew
        out.append(zi)
    return out


def _sort_roots(z) -> np.ndarray:
    """Sort by real part, then imaginary part (the package convention).

    Real parts equal to 10 significant digits (relative to the largest root, or 1) count as
    equal, so that round-off does not decide the order of roots with the same real part.
    """
    S = max([abs(w) for w in z] + [1.0])
    return np.array(sorted(z, key=lambda w: (round(w.real / S, 10), w.imag)), dtype=complex)


def _symmetrise_conjugates(z: list) -> list:
    """For a real polynomial: make real roots exactly real and conjugate pairs exactly conjugate.

    Roots whose imaginary part is below round-off relative to their size are made real; the rest
    are paired (upper half-plane root with the nearest lower half-plane root) and replaced by
    ``a + ib`` and ``a - ib`` with the averages of the pair.
    """
    tol = 64 * np.finfo(float).eps
    real, upper, lower = [], [], []
    for w in z:
        if abs(w.imag) <= tol * max(abs(w), 1.0):
            real.append(complex(w.real, 0.0))
        elif w.imag > 0:
            upper.append(w)
        else:
            lower.append(w)
    if len(upper) != len(lower):  # not conjugate-paired numerically: leave as computed
        return z
    for u in upper:
        k = min(range(len(lower)), key=lambda j: abs(u - lower[j].conjugate()))
        w = lower.pop(k)
        a = 0.5 * (u.real + w.real)
        b = 0.5 * (u.imag - w.imag)
        real.extend([complex(a, b), complex(a, -b)])
    return real


def _roots_of(F: np.ndarray) -> np.ndarray:
    """Roots of validated, trimmed coefficients ``F`` (see :func:`roots`)."""
    n = F.size - 1
    if n == 0:
        return np.zeros(0, dtype=complex)
    nz = np.flatnonzero(F)
    zeros = n - int(nz[-1])  # trailing zero coefficients: exact roots at D = 0
    G = F[: nz[-1] + 1]
    k = G.size - 1
    if k == 0:
        z = []
    elif k == 1:
        z = [complex(-G[1] / G[0])]
    else:
        A = np.zeros((k, k), dtype=G.dtype)
        A[0, :] = -G[1:] / G[0]
        A[np.arange(1, k), np.arange(k - 1)] = 1.0
        if np.iscomplexobj(A):
            w, _, _, info = lapack.zgeev(A, compute_vl=0, compute_vr=0)
        else:
            wr, wi, _, _, info = lapack.dgeev(A, compute_vl=0, compute_vr=0)
            w = wr + 1j * wi
        if info != 0:  # LAPACK did not converge: let numpy raise its LinAlgError
            w = np.linalg.eigvals(A)
        z = _polish(G, w.tolist())
    z = [complex(w) for w in z] + [0j] * zeros
    if not np.iscomplexobj(F):
        z = _symmetrise_conjugates(z)
    return _sort_roots(z)


def roots(F) -> np.ndarray:
    """All roots of the operational equation F(D) = 0, eqs. (11)-(12).

    .. math:: F(\\lambda) = \\lambda^n + a\\lambda^{n-1} + \\dots = 0

    The roots are the eigenvalues of the companion matrix (as ``numpy.roots`` computes them;
    trailing zero coefficients give exact roots at 0), each polished by a few Newton steps on
    the original polynomial.

    Parameters
    ----------
    F : sequence of numbers
        Polynomial coefficients in D, highest power first (``[1, 2, 5]`` is ``D^2 + 2D + 5``).
        Leading zeros are trimmed.

    Returns
    -------
    numpy.ndarray of complex, shape (deg F,)
        The roots, sorted by real part, then by imaginary part. For real coefficients, real
        roots have an imaginary part of exactly 0 and complex roots come in exactly conjugate
        pairs.

    Raises
    ------
    ValueError
        If `F` is empty, all zeros, contains NaN or infinite values, or non-numeric entries.

    Notes
    -----
    As ``numpy.polynomial.polynomial.polyroots`` admits, multiple roots and roots far from the
    origin carry larger errors (an m-fold root is found to about eps**(1/m) only, though the
    sum and products of the cluster stay accurate). Newton steps are kept only where they
    reduce |F| and are small against the distance to the nearest other root, so they cannot
    make a root worse nor spoil a cluster. The report's
    graphical root-finding methods are added below by the roots-methods developer.

    Examples
    --------
    >>> roots([1, 2, 5])          # D^2 + 2D + 5 = (D + 1)^2 + 4
    array([-1.-2.j, -1.+2.j])
    """
    return _roots_of(_as_real_coefficients(F, "F"))


# --------------------------------------------------------------------------------------------
# The report's ways of finding the roots, eqs. (11)-(12), figs. 1-2
# --------------------------------------------------------------------------------------------

def _finite_real_array(values, name: str, where: str) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.size == 0 or not np.isfinite(array).all():
        raise ValueError(f"{where}: {name} must be a non-empty array of finite real numbers, got {values!r}")
    return array


def _finite_scalar(value, name: str, where: str, allow_complex: bool = False) -> complex:
    kinds = (numbers.Complex, np.number) if allow_complex else (numbers.Real, np.floating, np.integer)
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, kinds):
        kind = "number" if allow_complex else "real number"
        raise ValueError(f"{where}: {name} must be a finite {kind}, got {value!r}")
    if not np.isfinite(value):
        raise ValueError(f"{where}: {name} must be finite, got {value!r}")
    return complex(value) if allow_complex else float(value)


def real_axis_curve(F, x) -> np.ndarray:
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
    F = _as_real_coefficients(F, "F")
    x = _finite_real_array(x, "x", "real_axis_curve")
    if np.iscomplexobj(F):
        raise ValueError(f"real_axis_curve: F must have real coefficients, got {F!r}")
    return np.polyval(F, x)


def real_roots_on_axis(F, lower: float, upper: float, samples: int = 2001) -> np.ndarray:
    """The real roots of F(D) = 0 in [lower, upper], read off the real-axis curve (eq. (37)).

    F is sampled at ``samples`` equally spaced points; each change of sign brackets a root,
    which is then refined by Brent's method (``scipy.optimize.brentq``).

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
    lower = _finite_scalar(lower, "lower", "real_roots_on_axis")
    upper = _finite_scalar(upper, "upper", "real_roots_on_axis")
    if not lower < upper:
        raise ValueError(f"real_roots_on_axis: expected lower < upper, got lower={lower!r}, upper={upper!r}")
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 2:
        raise ValueError(f"real_roots_on_axis: samples must be an integer >= 2, got {samples!r}")
    x = np.linspace(lower, upper, int(samples))
    values = real_axis_curve(F, x)
    coefficients = _as_real_coefficients(F, "F")
    found = list(x[values == 0])
    for k in np.flatnonzero(values[:-1] * values[1:] < 0):
        found.append(brentq(lambda d: np.polyval(coefficients, d), x[k], x[k + 1], xtol=1e-14, rtol=1e-14))
    return np.sort(np.array(found, dtype=float))


def split_estimates(F) -> tuple[float, float]:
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
    F = _as_real_coefficients(F, "F")
    if F.size < 3:
        raise ValueError(f"split_estimates: F must be of degree 2 or more, got {F!r}")
    if F[-2] == 0:
        raise ValueError(f"split_estimates: the coefficient of D in F is 0, so -d/c is undefined; got {F!r}")
    return float(-F[1].real / F[0].real), float(-F[-1].real / F[-2].real)


def synthetic_division(F, root) -> tuple[np.ndarray, complex]:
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
    F = _as_real_coefficients(F, "F")
    root = _finite_scalar(root, "root", "synthetic_division", allow_complex=True)
    if F.size < 2:
        raise ValueError(f"synthetic_division: F must be of degree 1 or more, got {F!r}")
    if root.imag == 0 and not np.iscomplexobj(F):
        root = root.real
    partial = np.empty(F.size, dtype=np.result_type(F, root))
    partial[0] = F[0]
    for k in range(1, F.size):
        partial[k] = F[k] + root * partial[k - 1]
    return partial[:-1], partial[-1]


def polynomial_map(F, x, y) -> np.ndarray:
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
    F = _as_real_coefficients(F, "F")
    x = _finite_real_array(x, "x", "polynomial_map")
    y = _finite_real_array(y, "y", "polynomial_map")
    if x.ndim != 1 or y.ndim != 1:
        raise ValueError(f"polynomial_map: x and y must be 1-D grid lines, got shapes {x.shape}, {y.shape}")
    return np.polyval(F, x[np.newaxis, :] + 1j * y[:, np.newaxis])


def zero_contours(F, x, y) -> dict[str, list[np.ndarray]]:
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


def vector_diagram(F, R: float, theta: float) -> VectorDiagram:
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
    F = _as_real_coefficients(F, "F")
    R = _finite_scalar(R, "R", "vector_diagram")
    theta = _finite_scalar(theta, "theta", "vector_diagram")
    if R <= 0:
        raise ValueError(f"vector_diagram: R must be a positive modulus, got {R!r}")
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


def newton_path(F, start, tol: float = 1e-12, max_steps: int = 50) -> NewtonPath:
    """Newton's method in the complex plane, the "process analogous to Newton's method" of (12).

    .. math:: \\frac{\\partial F}{\\partial x} = -i \\frac{\\partial F}{\\partial y}        \\tag{12}

    Because F is analytic, its change along x and its change along y are the same complex
    number up to the factor -i (12): the map is conformal, its small parts are squares, and
    the derivative ``F'(D) = \\partial F/\\partial x`` predicts the change of F in every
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
    F = _as_real_coefficients(F, "F")
    z = _finite_scalar(start, "start", "newton_path", allow_complex=True)
    tol = _finite_scalar(tol, "tol", "newton_path")
    if F.size < 2:
        raise ValueError(f"newton_path: F must be of degree 1 or more, got {F!r}")
    if tol <= 0:
        raise ValueError(f"newton_path: tol must be positive, got {tol!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
        raise ValueError(f"newton_path: max_steps must be a positive integer, got {max_steps!r}")
    derivative = np.polyder(F)
    points = [z]
    for _ in range(int(max_steps)):
        slope = np.polyval(derivative, z)
        if slope == 0:
            raise ValueError(f"newton_path: F'(D) = 0 at D = {z:.6g}; choose another start")
        step = np.polyval(F, z) / slope
        z = z - step
        points.append(complex(z))
        if abs(step) <= tol * max(1.0, abs(z)):
            return NewtonPath(np.array(points), True)
    return NewtonPath(np.array(points), False)
