"""Benchmark: the expansion engine against scipy on Example I's roll rate, eqs. (40)-(41).

One run, the same work for every method: the rate of roll p(t) of NACA Report 560's Example I,
p = (f1 L0 + f2 N0)/F(D) applied to a unit step, from the printed polynomials (35a), at 10^5
time points on [0, 10] s. Each method's time (best of several repeats) and its max error
against an exact reference (the residues in 30-digit arithmetic, mpmath) are printed, with the
ratios, and the floor: bare numpy for one exp per real root and one exp, cos and sin per
conjugate pair. Also the time of building a degree-4 response alone (roots + coefficients),
which a slider move pays.

Run:  .venv/bin/python benchmarks/bench_expansion.py        (about a minute)

Not a test: nothing here asserts a time.
"""

from __future__ import annotations

import timeit

import mpmath as mp
import numpy as np
from scipy import integrate, signal

import heaviside as hv

N_POINTS = 100_000
T_END = 10.0


def best(fn, number=1, repeat=7):
    """Best time per call, seconds."""
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def exact_reference(num, F, t, dps=30):
    """p(t) from the residues of num/(s F) at 30 digits (roots by mpmath.polyroots)."""
    with mp.workdps(dps):
        Fm = [mp.mpf(float(c)) for c in F]
        nm = [mp.mpf(float(c)) for c in num]
        lam = mp.polyroots(Fm, maxsteps=200, extraprec=200)
        dF = [c * (len(Fm) - 1 - i) for i, c in enumerate(Fm[:-1])]
        coef = [mp.polyval(nm, L) / (L * mp.polyval(dF, L)) for L in lam]
        steady = mp.polyval(nm, 0) / mp.polyval(Fm, 0)
        # real forms, so each point costs real exps, cos and sin only
        out = np.empty(t.size)
        real = [(L.real, c.real) for L, c in zip(lam, coef, strict=True) if abs(mp.im(L)) < mp.mpf(10) ** -20]
        pairs = [(L, c) for L, c in zip(lam, coef, strict=True) if mp.im(L) > mp.mpf(10) ** -20]
        for k, tk in enumerate(t.tolist()):
            tk = mp.mpf(tk)
            s = steady
            for L, c in real:
                s += c * mp.exp(L * tk)
            for L, c in pairs:
                s += 2 * mp.re(c * mp.exp(L * tk))
            out[k] = float(s)
    return out


def main():
    pr = hv.load_airplane().printed["example_I"]
    F = np.array(pr["F"], dtype=float)
    num = np.polyadd(pr["L0"] * np.array(pr["f1"], float), pr["N0"] * np.array(pr["f2"], float))  # (41)
    t = np.linspace(0.0, T_END, N_POINTS)
    print(f"Example I roll rate, eqs. (40)-(41): p = ({np.round(num, 5).tolist()}) / F(D) * 1(t)")
    print(f"F = {F.tolist()},  {N_POINTS} points on [0, {T_END}] s\n")

    print("exact reference (30-digit residues) ...", flush=True)
    ref = exact_reference(num, F, t)
    scale = np.max(np.abs(ref))

    rows = {}

    # -- this engine: build once, evaluate ------------------------------------------
    r = hv.step(num.tolist(), F.tolist())
    r(t[:10])  # compile the real-arithmetic forms once
    rows["heaviside (evaluate)"] = (best(lambda: r(t)), r(t))
    rows["heaviside (build + evaluate)"] = (best(lambda: hv.step(num.tolist(), F.tolist())(t)), r(t))

    # -- a literal numpy transcription of eq. (6): complex outer product ---------------
    def literal():
        lam = np.roots(F)
        dF = np.polyder(F)
        c = np.polyval(num, lam) / (lam * np.polyval(dF, lam))
        return np.polyval(num, 0) / np.polyval(F, 0) + (np.exp(np.outer(t, lam)) @ c).real

    rows["eq. (6) literal numpy"] = (best(literal), literal())

    # -- scipy.signal.lsim ------------------------------------------------------------
    u = np.ones_like(t)
    lsim = lambda: signal.lsim((num, F), U=u, T=t)[1]  # noqa: E731
    rows["scipy.signal.lsim"] = (best(lsim, repeat=3), lsim())

    # -- scipy.integrate.solve_ivp, DOP853 --------------------------------------------
    A, B, C, Dm = signal.tf2ss(num, F)
    b = B[:, 0]

    def ivp():
        sol = integrate.solve_ivp(lambda _, x: A @ x + b, (0.0, T_END), np.zeros(A.shape[0]), method="DOP853",
                                  t_eval=t, rtol=1e-10, atol=1e-12)
        return C[0] @ sol.y + Dm[0, 0]

    rows["solve_ivp DOP853 rtol=1e-10"] = (best(ivp, repeat=3), ivp())

    # -- the floor: bare numpy exps and cos/sin for the four modes --------------------
    lam = hv.roots(F)
    real = lam[lam.imag == 0].real
    a, bb = lam[lam.imag > 0][0].real, lam[lam.imag > 0][0].imag

    def floor():
        for p in real:
            np.exp(p * t)
        np.exp(a * t)
        np.cos(bb * t)
        np.sin(bb * t)

    t_floor = best(floor)

    # -- report -------------------------------------------------------------------------
    t_engine = rows["heaviside (evaluate)"][0]
    print(f"{'method':32s} {'time':>10s} {'max error':>11s} {'rel. error':>11s} {'time / engine':>14s}")
    for name, (secs, x) in rows.items():
        err = np.max(np.abs(x - ref))
        print(f"{name:32s} {secs * 1e3:8.2f} ms {err:11.2e} {err / scale:11.2e} {secs / t_engine:14.1f}")
    print(f"{'floor: bare numpy exp/cos/sin':32s} {t_floor * 1e3:8.2f} ms {'':11s} {'':11s} "
          f"{t_floor / t_engine:14.2f}")
    print(f"\nengine / floor = {t_engine / t_floor:.2f}  (target <= 2)")
    print(f"lsim / engine = {rows['scipy.signal.lsim'][0] / t_engine:.0f}  (target >= 100)")
    print(f"solve_ivp / engine = {rows['solve_ivp DOP853 rtol=1e-10'][0] / t_engine:.0f}  (target >= 5)")

    # -- build alone: what a slider move pays -----------------------------------------
    f1, f2 = pr["f1"], pr["f2"]
    nl, Fl = num.tolist(), F.tolist()
    t_build = best(lambda: hv.step(nl, Fl), number=2000)
    t_build2 = best(lambda: hv.step(f1, Fl, pr["L0"]) + hv.step(f2, Fl, pr["N0"]), number=1000)
    t_roots = best(lambda: hv.roots(Fl), number=2000)
    t_sine = best(lambda: hv.sine(nl, Fl, 1.0), number=2000)
    print(f"\nbuild, degree 4, step(num, F):              {t_build * 1e6:6.1f} us  (target <= 100)")
    print(f"  of which roots(F):                         {t_roots * 1e6:6.1f} us")
    print(f"build, sine(num, F, 1.0):                   {t_sine * 1e6:6.1f} us")
    print(f"build, step(f1, F, L0) + step(f2, F, N0):   {t_build2 * 1e6:6.1f} us")
    print("\nsympy.inverse_laplace_transform of the same roll rate takes minutes; not run here.")


if __name__ == "__main__":
    main()
