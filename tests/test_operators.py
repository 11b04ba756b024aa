"""Tests for heaviside.operators: Cramer's rule (3)-(5), Example I (30)-(35), Example II (51)-(53),
and the Appendix (58)-(69). Expected values come from closed forms, sympy's own linear solver,
the characteristic polynomial of the state matrix, or scipy's solve_ivp."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import heaviside as hv
from heaviside import operators as op

AIRPLANE = hv.load_airplane()
G = 32.2


def closed_form_quartic(d, g=G):
    """(35) typed out by hand from the brief's derivation, independent of the Cramer code."""
    return np.array([
        1.0,
        -(d.L_p + d.N_r),
        d.L_p * d.N_r - d.L_r * d.N_p + d.U0 * d.N_v,
        d.U0 * d.L_v * d.N_p - d.U0 * d.L_p * d.N_v - g * d.L_v,
        g * (d.L_v * d.N_r - d.L_r * d.N_v),
    ])


@pytest.mark.parametrize("U0", [150, 88.5, 66], ids=["150 ft/s", "88.5 ft/s", "66 ft/s"])
def test_stability_quartic_matches_the_closed_form_of_35(U0):
    d = AIRPLANE.derivatives(U0)
    np.testing.assert_allclose(hv.stability_quartic(d), closed_form_quartic(d), rtol=1e-12)


@pytest.mark.parametrize("U0", [150, 88.5, 66], ids=["150 ft/s", "88.5 ft/s", "66 ft/s"])
def test_stability_quartic_is_the_characteristic_polynomial_of_the_state_matrix(U0):
    d = AIRPLANE.derivatives(U0)
    A, _ = hv.lateral_state_space(d)
    np.testing.assert_allclose(hv.stability_quartic(d), np.poly(A), rtol=1e-9, atol=1e-12)


def test_stability_quartic_at_88_5_agrees_with_35a_except_the_D_coefficient():
    F = hv.stability_quartic(AIRPLANE.derivatives(88.5))
    printed = np.array(AIRPLANE.printed["example_I"]["F"])
    agree = [0, 1, 2, 4]
    np.testing.assert_allclose(F[agree], printed[agree], atol=0.006)
    # The table gives c = 7.33; the report prints 10.33 (the misprint the notebook reports).
    assert F[3] == pytest.approx(7.327, abs=0.001)
    assert printed[3] - F[3] == pytest.approx(3.0, abs=0.01)


def test_roll_rate_numerators_reproduce_35a():
    f1, f2 = hv.roll_rate_numerators(AIRPLANE.derivatives(88.5))
    printed = AIRPLANE.printed["example_I"]
    np.testing.assert_allclose(f1, printed["f1"], atol=0.006)
    np.testing.assert_allclose(f2, printed["f2"], atol=0.006)


def test_roll_rate_numerators_follow_the_closed_form_of_35():
    d = AIRPLANE.derivatives(150)
    f1, f2 = hv.roll_rate_numerators(d)
    np.testing.assert_allclose(f1, [1, -d.N_r, d.U0 * d.N_v, 0], rtol=1e-12)
    np.testing.assert_allclose(f2, [d.L_r, -d.U0 * d.L_v, 0], rtol=1e-12)


def test_operational_solution_of_a_step_in_roll_agrees_with_solve_ivp():
    d = AIRPLANE.derivatives(88.5)
    L0, N0 = AIRPLANE.control_accelerations(0.04, -0.01, 88.5)
    F = hv.stability_quartic(d)
    f1, f2 = hv.roll_rate_numerators(d)
    p = hv.step(f1, F, amplitude=L0) + hv.step(f2, F, amplitude=N0)
    A, B = hv.lateral_state_space(d)
    u = np.array([L0, N0])
    times = np.linspace(0, 4, 41)
    reference = solve_ivp(lambda _t, x: A @ x + B @ u, (0, 4), np.zeros(4), t_eval=times,
                          rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(p(times), reference.y[1], atol=1e-8)


def test_lateral_equations_give_the_operational_form_32():
    equations = hv.lateral_equations()
    s = equations.symbols
    D = op.D
    expected = sp.Matrix([
        [D**2, -s["g"], D * s["U0"]],
        [-s["L_v"], D - s["L_p"], -s["L_r"]],
        [-s["N_v"], -s["N_p"], D - s["N_r"]],
    ])
    assert (equations.operational.matrix - expected).applyfunc(sp.expand) == sp.zeros(3, 3)
    assert equations.operational.forcing == sp.Matrix([[0, 0], [1, 0], [0, 1]])


def test_cramer_numerators_over_F_equal_sympy_linear_solve():
    system = hv.lateral_equations().operational
    solution = hv.cramer(system)
    by_sympy = system.matrix.LUsolve(system.forcing)
    for i in range(3):
        for k in range(2):
            assert sp.simplify(solution.numerators[i, k] / solution.F - by_sympy[i, k]) == 0


def test_numerator_matrix_replaces_the_variables_column_by_the_disturbances_33():
    equations = hv.lateral_equations()
    s = equations.symbols
    p = equations.operational.variables[1]
    replaced = hv.cramer(equations.operational).numerator_matrix(p)
    assert list(replaced[:, 1]) == [0, s["L0"], s["N0"]]
    assert replaced[:, 0] == equations.operational.matrix[:, 0]


def test_numerator_lookup_names_the_unknown_variable():
    solution = hv.cramer(hv.lateral_equations().operational)
    with pytest.raises(ValueError, match="variable 'w' is not one of the system's variables"):
        solution.numerator("w", "L_0")


def test_cramer_rejects_a_singular_operator_matrix():
    x, y, u = sp.symbols("x y u")
    singular = op.OperationalSystem(sp.Matrix([[op.D, op.D], [1, 1]]), sp.Matrix([[1], [0]]), (x, y), (u,))
    with pytest.raises(ValueError, match="identically zero"):
        hv.cramer(singular)


def test_operator_form_rejects_nonlinear_equations():
    time = sp.Symbol("t")
    x = sp.Function("x")
    u = sp.Symbol("u")
    with pytest.raises(ValueError, match="expected a linear homogeneous form"):
        op.operator_form([sp.Eq(sp.Derivative(x(time), time), x(time) ** 2 + u)], [x(time)], [u], time)


def test_operator_form_needs_one_equation_per_unknown():
    time = sp.Symbol("t")
    x, y = sp.Function("x"), sp.Function("y")
    with pytest.raises(ValueError, match="as many equations as unknown functions"):
        op.operator_form([sp.Eq(sp.Derivative(x(time), time), y(time))], [x(time), y(time)], [], time)


def test_operator_form_replaces_second_derivatives_by_D_squared():
    time = sp.Symbol("t")
    x, u = sp.Function("x"), sp.Symbol("u")
    equation = sp.Eq(sp.Derivative(x(time), (time, 2)) + 3 * x(time), u)
    system = op.operator_form([equation], [x(time)], [u], time)
    assert sp.expand(system.matrix[0, 0] - (op.D**2 + 3)) == 0
    assert system.forcing[0, 0] == 1


def test_sideslip_turn_operators_are_those_of_53():
    f1, f2, F = hv.sideslip_turn_operators(N_r=-0.712, U0_N_v=2.40)
    np.testing.assert_allclose(f1, [1, 0.712])
    np.testing.assert_allclose(f2, [-1])
    np.testing.assert_allclose(F, [1, 0.712, 2.40])


def test_sideslip_turn_roots_are_those_of_57():
    example = AIRPLANE.example_ii
    _, _, F = hv.sideslip_turn_operators(example.N_r, example.U0 * example.N_v)
    real = example.N_r / 2
    imag = math.sqrt(4 * example.U0 * example.N_v - example.N_r**2) / 2
    np.testing.assert_allclose(np.sort_complex(np.roots(F)), [complex(real, -imag), complex(real, imag)])
    printed = AIRPLANE.printed["example_II"]
    assert real == pytest.approx(printed["root_real"], abs=0.0005)
    assert imag == pytest.approx(printed["root_imag"], abs=0.005)


@pytest.mark.parametrize("bad", [math.nan, math.inf, "2.4", None], ids=["nan", "inf", "text", "None"])
def test_sideslip_turn_operators_reject_non_numbers(bad):
    with pytest.raises(ValueError, match="U0_N_v must be a finite number"):
        hv.sideslip_turn_operators(N_r=-0.712, U0_N_v=bad)


def test_missing_derivative_attribute_is_named():
    incomplete = SimpleNamespace(U0=88.5, L_v=-0.01, L_p=-3.23, L_r=1.88, N_v=0.02, N_p=-0.3)
    with pytest.raises(ValueError, match="N_r is missing"):
        hv.stability_quartic(incomplete)


def test_nan_derivative_is_rejected_with_its_name():
    bad = SimpleNamespace(U0=88.5, L_v=math.nan, L_p=-3.23, L_r=1.88, N_v=0.02, N_p=-0.3, N_r=-0.66)
    with pytest.raises(ValueError, match=r"derivatives\.L_v must be a finite number"):
        hv.roll_rate_numerators(bad)


def test_nonpositive_speed_and_gravity_are_rejected():
    d = AIRPLANE.derivatives(88.5)
    zero_speed = SimpleNamespace(**{name: getattr(d, name) for name in op._DERIVATIVE_NAMES} | {"U0": 0.0})
    with pytest.raises(ValueError, match="U0 must be a positive speed"):
        hv.lateral_state_space(zero_speed)
    with pytest.raises(ValueError, match="g must be a positive acceleration"):
        hv.stability_quartic(d, g=-32.2)


# --- The Appendix, (58)-(69) ------------------------------------------------------------------

def test_unit_function_is_zero_before_and_one_from_t_zero():
    np.testing.assert_array_equal(hv.unit_function([-1.0, -1e-12, 0.0, 2.0]), [0, 0, 1, 1])


def test_unit_function_rejects_nan():
    with pytest.raises(ValueError, match="must not contain NaN"):
        hv.unit_function([0.0, math.nan])


def test_inverse_D_integrates_the_unit_function_from_zero_62():
    assert op.apply_D(1, -1) == op.t
    assert sp.simplify(op.apply_D(1, -3) - op.t**3 / 6) == 0
    assert op.apply_D(op.t**3, 2) == 6 * op.t
    assert sp.simplify(op.apply_D(op.apply_D(sp.sin(op.t), -1), 1) - sp.sin(op.t)) == 0


def test_apply_D_needs_an_integer_power():
    with pytest.raises(ValueError, match="power must be an integer"):
        op.apply_D(1, 0.5)


def test_binomial_series_is_ascending_powers_of_L_p_61():
    L_p = sp.Symbol("L_p")
    series = op.pure_roll_binomial_series(4, L_p)
    assert sp.simplify(series - sum(L_p**k / op.D ** (k + 1) for k in range(4))) == 0


def test_series_on_the_unit_function_has_terms_L_p_k_t_k_plus_1_over_factorial_63():
    L_p = sp.Symbol("L_p")
    series = op.pure_roll_series(5, L_p)
    expected = sum(L_p**k * op.t ** (k + 1) / math.factorial(k + 1) for k in range(5))
    assert sp.expand(series - expected) == 0


def test_series_sums_to_the_closed_form_65():
    L_p = sp.Symbol("L_p", nonzero=True)
    total = op.pure_roll_series_sum(L_p)
    assert sp.simplify(total - (sp.exp(L_p * op.t) - 1) / L_p) == 0


def test_series_terms_must_be_a_positive_integer():
    with pytest.raises(ValueError, match="terms must be a positive integer"):
        op.pure_roll_series(0)


@pytest.mark.parametrize("L_p", [-3.23, -0.5, 0.4], ids=["damped", "lightly damped", "unstable"])
def test_pure_roll_rate_agrees_with_solve_ivp_of_58(L_p):
    L0 = 1.68
    times = np.linspace(0, 3, 31)
    reference = solve_ivp(lambda _t, p: L_p * p + L0, (0, 3), [0.0], t_eval=times, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(hv.pure_roll_rate(times, L_p, L0), reference.y[0], atol=1e-8)


def test_pure_roll_rate_without_damping_is_the_ramp_L0_t():
    np.testing.assert_allclose(hv.pure_roll_rate([0.0, 1.0, 2.5], 0.0, 2.0), [0.0, 2.0, 5.0])


def test_pure_roll_rate_is_zero_before_the_moment_is_applied():
    np.testing.assert_array_equal(hv.pure_roll_rate([-2.0, -0.1], -3.0, 1.0), [0.0, 0.0])


def test_pure_roll_rate_agrees_with_the_expansion_theorem_67_69():
    L_p, L0 = -3.23, 1.68
    times = np.linspace(0, 2, 9)
    by_theorem = hv.step([1], [1, -L_p], amplitude=L0)
    np.testing.assert_allclose(hv.pure_roll_rate(times, L_p, L0), by_theorem(times), atol=1e-12)


@pytest.mark.parametrize("name, args", [("L_p", (math.nan, 1.0)), ("L0", (-1.0, math.inf))])
def test_pure_roll_rate_rejects_non_finite_parameters(name, args):
    with pytest.raises(ValueError, match=f"{name} must be a finite number"):
        hv.pure_roll_rate([1.0], *args)


def test_cached_lateral_equations_cannot_be_altered_by_a_caller():
    system = hv.lateral_equations().operational
    with pytest.raises(TypeError):
        system.matrix[0, 0] = 0
    with pytest.raises(TypeError):
        hv.cramer(system).numerators[0, 0] = 0
