"""The code printers of derivations/codegen.py: what each backend prints, and that the arb one is rigorous."""

import flint
import mpmath
import pytest
import sympy as sp

from derivations.codegen import Function, Module, render_module

x, y = sp.symbols("x y", real=True)
EXPRESSIONS = (
    x / 3 + sp.sqrt(2) * y,
    (x + 1) ** sp.Rational(3, 2) - 1 / y**2,
    -x / 2 + sp.pi,
    sp.Rational(5, 7),
    1 / (x * y) ** 3,
    x ** sp.Rational(-3, 2),
    sp.Max(x, y / 7) + sp.Min(x, y),
    sp.acos(x / 2) + sp.atan2(y, x) + sp.cos(y),
)


def _compiled(expressions, backend="arb"):
    source = render_module(Module("t", "test", "A test module.", functions=(Function("f", (x, y), expressions, "f(x, y)."),), backend=backend))
    namespace: dict = {}
    exec(compile(source, "<generated>", "exec"), namespace)
    return source, namespace["f"]


def test_arb_functions_enclose_the_exact_values_at_exact_inputs():
    """Each ball contains the 50-digit value of its expression at x = 3/10, y = 17/10 (given as exact balls)."""
    _, f = _compiled(EXPRESSIONS)
    balls = f(flint.arb(flint.fmpq(3, 10)), flint.arb(flint.fmpq(17, 10)))
    with mpmath.workdps(50):
        for ball, e in zip(balls, EXPRESSIONS):
            exact = sp.N(e.subs({x: sp.Rational(3, 10), y: sp.Rational(17, 10)}), 50)
            lower, upper = (mpmath.mpf(v.str(60, radius=False)) for v in (ball.lower(), ball.upper()))
            assert lower <= mpmath.mpf(str(exact)) <= upper, e
            assert ball.rad() < 1e-13 * abs(ball.mid()), e


def test_arb_prints_rationals_exactly_and_never_a_float_power():
    source, _ = _compiled(EXPRESSIONS)
    body = source.split("# Output terms")[1]
    assert "flint.arb(1)/3" in body and "flint.arb(2).sqrt()" in body and "flint.arb(5)/7" in body
    assert "**(" not in body and "0.5" not in body and "math." not in body


def test_arb_functions_take_power_series_for_derivatives():
    """With x a series x0 + h, the first coefficient of x/3 + sqrt(2) y is its partial derivative 1/3."""
    _, f = _compiled(EXPRESSIONS[:2])
    value, _ = f(flint.arb_series([flint.arb(flint.fmpq(3, 10)), 1], prec=2), flint.arb(2))
    assert value.coeffs()[1].contains(flint.arb(1) / 3) and value.coeffs()[1].rad() < 1e-15


@pytest.mark.parametrize(
    "expression, words",
    [(x + sp.Float(0.1), "float"), (sp.Piecewise((x, x > 0), (-x, True)), "Piecewise"), (x ** sp.Rational(1, 3), "half-integer")],
)
def test_arb_refuses_what_it_cannot_enclose(expression, words):
    with pytest.raises(ValueError, match=words):
        _compiled((expression,))
