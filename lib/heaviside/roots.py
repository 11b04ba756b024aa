"""Solution of operational equations: finding the roots of F(D)=0, NACA Report 560 eqs. (11)-(12), figs. 1-2.

Polynomials in D are coefficient sequences, highest power first (``[1, 2, 3]`` is
``D^2 + 2 D + 3``, see ``heaviside/__init__.py``); roots are returned sorted by real part,
then by imaginary part.

Functions
---------
roots
    All roots of F(D) = 0: companion-matrix eigenvalues polished by Newton's method.

The report's graphical root-finding methods (figs. 1-2) are added below by the roots-methods
developer.
"""

from __future__ import annotations

import numbers

import numpy as np
from scipy.linalg import lapack

__all__ = ["roots"]

_NEWTON_STEPS = 3
_EPS = float(np.finfo(float).eps)


def _as_real_coefficients(F, name: str = "F", allow_zero: bool = False) -> np.ndarray:
    """Validate polynomial coefficients (highest power first) and trim leading zeros.

    Returns a float array, or a complex array if any coefficient is complex. With
    ``allow_zero`` an all-zero sequence is accepted and returned as ``[0.0]``.
    """
    expected = "polynomial coefficients in D, highest power first, finite numbers"
    if isinstance(F, np.ndarray) and F.ndim == 1 and F.dtype.kind in "fiuc":
        arr = F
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
        gap = min((abs(zi - w) for j, w in enumerate(z) if j != i), default=float("inf"))
        p, dp = _horner2(c, zi)
        for _ in range(steps):
            if dp == 0 or p == 0:
                break
            step = p / dp
            if abs(step) > 1e-3 * gap or abs(step) <= _EPS * abs(zi):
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
