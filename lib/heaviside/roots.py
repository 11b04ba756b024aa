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

__all__ = ["roots"]

_NEWTON_STEPS = 3


def _as_real_coefficients(F, name: str = "F", allow_zero: bool = False) -> np.ndarray:
    """Validate polynomial coefficients (highest power first) and trim leading zeros.

    Returns a float array, or a complex array if any coefficient is complex. With
    ``allow_zero`` an all-zero sequence is accepted and returned as ``[0.0]``.
    """
    expected = "polynomial coefficients in D, highest power first, finite numbers"
    if isinstance(F, (str, bytes)):
        raise ValueError(f"{name}: expected {expected}; got the string {F!r}")
    try:
        items = list(F)
    except TypeError:
        raise ValueError(f"{name}: expected a sequence of {expected}; got {F!r}") from None
    for c in items:
        if isinstance(c, (bool, np.bool_)) or not isinstance(c, (numbers.Number, np.number)):
            raise ValueError(f"{name}: expected {expected}; got the non-numeric coefficient {c!r} in {F!r}")
    if not items:
        raise ValueError(f"{name}: expected {expected}; got an empty sequence")
    arr = np.asarray(items)
    arr = arr.astype(complex) if np.iscomplexobj(arr) else arr.astype(float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: expected {expected}; got NaN or infinite coefficients in {F!r}")
    nonzero = np.flatnonzero(arr)
    if nonzero.size == 0:
        if allow_zero:
            return np.zeros(1, dtype=arr.dtype)
        raise ValueError(f"{name}: expected {expected} with a non-zero leading term; got all zeros {F!r}")
    arr = arr[nonzero[0]:]
    if np.iscomplexobj(arr) and not np.any(arr.imag):
        arr = arr.real.copy()
    return arr


def _polish(F: np.ndarray, z: np.ndarray, steps: int = _NEWTON_STEPS) -> np.ndarray:
    """A few Newton steps on the original polynomial.

    A step is kept only if it reduces |F(z)| and is small (below 1e-3 of the distance to the
    nearest other root). Near-multiple roots thus keep their companion-matrix values, whose
    symmetric functions (sum, products) are accurate to round-off; Newton, which converges
    only linearly there, would move them unevenly and spoil those sums.
    """
    dF = np.polyder(F)
    z = z.astype(complex)
    if z.size > 1:
        gap = np.abs(z[:, None] - z[None, :])
        np.fill_diagonal(gap, np.inf)
        gap = gap.min(axis=1)
    else:
        gap = np.full(z.shape, np.inf)
    for _ in range(steps):
        Fz = np.polyval(F, z)
        dFz = np.polyval(dF, z)
        ok = dFz != 0
        step = np.zeros_like(z)
        step[ok] = Fz[ok] / dFz[ok]
        znew = z - step
        better = (np.abs(np.polyval(F, znew)) < np.abs(Fz)) & (np.abs(step) <= 1e-3 * gap)
        if not better.any():
            break
        z = np.where(better, znew, z)
    return z


def _sort_roots(z: np.ndarray) -> np.ndarray:
    """Sort by real part, then imaginary part (the package convention)."""
    return z[np.lexsort((z.imag, z.real))]


def _symmetrise_conjugates(z: np.ndarray) -> np.ndarray:
    """For a real polynomial: make real roots exactly real and conjugate pairs exactly conjugate.

    Roots whose imaginary part is below round-off relative to their size are made real; the rest
    are paired (upper half-plane root with the nearest lower half-plane root) and replaced by
    ``a + ib`` and ``a - ib`` with the averages of the pair.
    """
    scale = np.maximum(np.abs(z), 1.0)
    is_real = np.abs(z.imag) <= 64 * np.finfo(float).eps * scale
    real = z[is_real].real
    upper = z[~is_real & (z.imag > 0)]
    lower = z[~is_real & (z.imag < 0)]
    if upper.size != lower.size:  # not conjugate-paired numerically: leave as computed
        return z
    pairs = []
    remaining = list(lower)
    for u in upper:
        k = int(np.argmin([abs(u - np.conj(w)) for w in remaining]))
        w = remaining.pop(k)
        a = 0.5 * (u.real + w.real)
        b = 0.5 * (u.imag - w.imag)
        pairs.extend([complex(a, b), complex(a, -b)])
    return np.concatenate([real.astype(complex), np.asarray(pairs, dtype=complex)])


def roots(F) -> np.ndarray:
    """All roots of the operational equation F(D) = 0, eqs. (11)-(12).

    .. math:: F(\\lambda) = \\lambda^n + a\\lambda^{n-1} + \\dots = 0

    The roots are the eigenvalues of the companion matrix (``numpy.roots``), each polished by
    a few Newton steps on the original polynomial.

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
    origin carry larger errors (a double root is found to about sqrt(eps) only); Newton steps
    are kept only where they reduce |F|, so they cannot make a root worse. The report's
    graphical root-finding methods are added below by the roots-methods developer.

    Examples
    --------
    >>> roots([1, 2, 5])          # D^2 + 2D + 5 = (D + 1)^2 + 4
    array([-1.-2.j, -1.+2.j])
    """
    F = _as_real_coefficients(F, "F")
    if F.size == 1:
        return np.zeros(0, dtype=complex)
    z = _polish(F, np.roots(F).astype(complex))
    if not np.iscomplexobj(F):
        z = _symmetrise_conjugates(z)
    return _sort_roots(z)
