"""The code printers of derivations/codegen/: what each target prints, that the numpy and C targets of a program
agree to the last bit, and that the arb one is rigorous."""

import ctypes
import shutil
import subprocess

import flint
import mpmath
import numpy as np
import pytest
import sympy as sp

from derivations.codegen import Arg, CModule, Compensated, Function, Let, Module, Out, Parameter, Program, Refine, Require, Status, inplace, render_module
from derivations.codegen import c as ctarget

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


# --- the numpy printer ----------------------------------------------------------------------------


def _numpy_source(expressions, **fields):
    return render_module(Module("t", "test", "A test module.", functions=(Function("f", (x, y), expressions, "f(x, y).", **fields),)))


def _numpy_function(expressions, **fields):
    namespace: dict = {}
    exec(compile(_numpy_source(expressions, **fields), "<generated>", "exec"), namespace)
    return namespace["f"]


def test_numpy_prints_reciprocals_squares_and_roots_as_products():
    body = _numpy_source((1 / x, x**2 + 1, (x + y) ** 3, x ** sp.Rational(3, 2), 1 / sp.sqrt(y))).split("# Output terms")[1]
    assert "**(-" not in body and "**2.0" not in body and "**(3/2)" not in body and "**3" not in body
    assert "1/x" in body and "x**2" in body and "x*numpy.sqrt(x)" in body


def test_numpy_values_match_the_expressions():
    expressions = (1 / x, x**4 - 3 * y, (x + y) ** 3, x ** sp.Rational(5, 2), (x / y) ** 6 + x**6 / y**3, sp.Max(x, y))
    values = _numpy_function(expressions)(np.array([0.3, 2.5]), np.array([1.7, 0.4]))
    reference = sp.lambdify((x, y), list(expressions), modules="mpmath")
    for k, (a, b) in enumerate(zip([0.3, 2.5], [1.7, 0.4])):
        np.testing.assert_allclose([v[k] for v in values], [float(r) for r in reference(a, b)], rtol=4e-16)


def test_piecewise_prints_as_nested_where_and_needs_a_default():
    f = _numpy_function((sp.Piecewise((x, x > 1), (y, x > 0), (-x, True)),))
    np.testing.assert_array_equal(f(np.array([2.0, 0.5, -1.0]), np.array([7.0, 7.0, 7.0]))[0], [2.0, 7.0, 1.0])
    source = _numpy_source((sp.Piecewise((x, x > 1), (y, True)),))
    assert "numpy.where(" in source and "numpy.select" not in source
    with pytest.raises(ValueError, match="unconditional last branch"):
        _numpy_source((sp.Piecewise((x, x > 1), (y, x < 0)),))


def test_functions_carry_type_hints_args_returns_and_the_operation_count():
    source = _numpy_source((x + y, x * y), args_doc=("the first", "the second"), returns="(sum, product)")
    assert "def f(x: Real, y: Real) -> tuple[Real, Real]:" in source
    assert "    Args:\n        x: the first\n        y: the second\n\n    Returns:\n        (sum, product)\n" in source
    assert "# Total ops: 2" in source


def test_where_names_a_quantity_the_outputs_stay_polynomial_in():
    """A named quantity is printed as such: the outputs use it instead of an expansion in the arguments."""
    v = sp.Symbol("v")
    source = _numpy_source((v**6 + 2 * v**3,), where=((v, x / sp.sqrt(4 - y**2)),))
    assert "    v = " in source and "numpy.sqrt" not in source.split("# Output terms")[1]
    value = _numpy_function((v**6 + 2 * v**3,), where=((v, x / sp.sqrt(4 - y**2)),))(0.5, 1.0)
    np.testing.assert_allclose(value, (0.5 / 3**0.5) ** 6 + 2 * (0.5 / 3**0.5) ** 3)


# --- programs: numpy and C from one source --------------------------------------------------------

a, b, c_, d_ = sp.symbols("a b c d")
TOL = Parameter(sp.Symbol("TOL"), sp.Float(1e-3), "a tolerance")
NEAR = Status("NEAR_ZERO", 1, "the difference is within tolerance of zero")
PROGRAM = Program(
    name="checked_difference",
    c_name="t_difference",
    doc="a b - c d, checked and compensated where it cancels.",
    inputs=(Arg("x", (a, b, c_, d_), "four numbers"),),
    outputs=(Out("out", (sp.Symbol("diff"), sp.Symbol("diff") ** 2), ("diff", "square"), "the difference and its square"),),
    steps=(
        Let(((sp.Symbol("diff"), a * b - c_ * d_), (sp.Symbol("size"), sp.Abs(a * b) + sp.Abs(c_ * d_)))),
        Refine(sp.Abs(sp.Symbol("diff")) < sp.Symbol("size") / 4, (Compensated(sp.Symbol("diff"), a * b - c_ * d_, "a b - c d"),), "where it cancels"),
        Require(sp.Abs(sp.Symbol("diff")) > TOL.symbol, NEAR, "|a b - c d| > TOL"),
    ),
)


def _program_namespace():
    source = render_module(Module("t", "test", "Programs.", parameters=(TOL,), statuses=(NEAR,), programs=(PROGRAM,)))
    namespace: dict = {}
    exec(compile(source, "<generated>", "exec"), namespace)
    return namespace


def test_a_program_returns_its_status_and_compensates_where_its_terms_cancel():
    """0.1 * 0.3 - 0.03 * 1.0 in doubles: 2^-57-ish, exactly the rounded exact difference of the doubles (Fraction)."""
    from fractions import Fraction

    f = _program_namespace()["checked_difference"]
    inputs = np.array([[0.1, 0.3, 0.03, 1.0], [3.0, 2.0, 1.0, 5.9995], [2.0, 3.0, 1.0, 1.0]])
    diff, square, status = f(*inputs.T)
    exact = Fraction(0.1) * Fraction(0.3) - Fraction(0.03) * Fraction(1.0)
    assert diff[0] == float(exact) and float(0.1 * 0.3 - 0.03 * 1.0) != float(exact)
    np.testing.assert_array_equal(status, [1, 1, 0])  # |diff| <= TOL in the first two
    assert diff[2] == 5.0 and square[2] == 25.0


STRAIGHT = (
    "s = -a + b",
    "t = a - -b",
    "u = -a*b - c",
    "v = -a - b + c*d",
    "w = numpy.sqrt(abs(-a*b)) + numpy.maximum(0, -c)",
    "f = 1.0*(a < -b)",
    "g = (-(a - c))**2 - -d/b",
    "h = (a < b) & ~(c < d)",
)


def _same_doubles(x, y):
    """The same doubles, signed zeros told apart (NaN matches NaN)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    return bool(np.all((np.isnan(x) & np.isnan(y)) | ((x == y) & (np.signbit(x) == np.signbit(y)))))


def test_in_place_statements_compute_the_same_doubles_signed_zeros_included():
    """The ufunc calls into rows, negations carried into products and absorbed by sums, against the statements as
    printed, on signed zeros, exact cancellations, infinities and NaN."""
    rng = np.random.default_rng(5)
    special = np.array([0.0, -0.0, 1.0, -1.0, np.inf, -np.inf, np.nan, 2.5])
    a, b, c, d = (np.concatenate([rng.permutation(np.tile(special, 8)), rng.normal(size=64)]) for _ in range(4))
    b[:16] = -a[:16]  # -a - b and -a + -b cancel exactly
    rewritten = inplace.rewrite(["        " + line for line in STRAIGHT], {"a", "b", "c", "d"}, "        ")
    body = "\n".join(line[8:] for line in rewritten.lines)
    assert " + " not in body and " * " not in body and "out=" in body
    assert body.count("numpy.") - body.count("numpy.sqrt(") < 40  # negations absorbed: no call for most of them
    plain, rows = {"numpy": np, "a": a, "b": b, "c": c, "d": d}, {"numpy": np, "a": a, "b": b, "c": c, "d": d}
    with np.errstate(all="ignore"):
        exec("\n".join(STRAIGHT), plain)
        rows.update({f"_w{k}": row for k, row in enumerate(np.full((rewritten.rows, len(a)), 7.0))})
        rows.update({f"_b{k}": row for k, row in enumerate(np.ones((rewritten.flags, len(a)), dtype=bool))})
        exec(body, rows)
    for name in "stuvwfgh":
        assert _same_doubles(rows[name], plain[name]), name


def test_a_kernel_writes_its_outputs_into_the_rows_of_work():
    from orthoglide_sym.generated import transmission as gt

    p = np.array([[0.1, 0.2, 0.3], [0.3, -0.2, 0.1]])
    rho = np.array([1.0 + x for x in p[:, 0]]), np.array([1.0 + y for y in p[:, 1]]), np.array([1.0 + z for z in p[:, 2]])
    work = np.empty((gt.TRANSMISSION_FACTORS_KERNEL_ROWS, 2))
    given = gt.transmission_factors_kernel(*p.T, *rho, work=work)
    fresh = gt.transmission_factors_kernel(*p.T, *rho)
    assert all(np.shares_memory(v, work) for v in given) and not any(np.shares_memory(v, work) for v in fresh)
    assert all(np.array_equal(u, v) for u, v in zip(given, fresh))


@pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler (cc) on PATH")
def test_the_c_target_prints_the_same_doubles_and_statuses(tmp_path):
    module = CModule("t", "test", "A test target.", "t", (TOL,), (NEAR,), (PROGRAM,), "int main(void) { return 0; }", "An empty example.")
    for name, text in ctarget.render(module).items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    assert "// Total ops:" in (tmp_path / "t.c").read_text() and "#include <math.h>" in (tmp_path / "t.c").read_text()
    library = tmp_path / "libt.so"
    flags = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", "-shared", "-fPIC"]
    build = subprocess.run(["cc", *flags, str(tmp_path / "t.c"), "-o", str(library), "-lm"], capture_output=True, text=True)
    assert build.returncode == 0 and not build.stderr, build.stderr
    function = ctypes.CDLL(str(library)).t_difference
    function.argtypes, function.restype = [ctypes.c_void_p, ctypes.c_void_p], ctypes.c_int
    inputs = np.random.default_rng(1).uniform(-1, 1, (500, 4))
    inputs[:100, 2], inputs[:100, 3] = inputs[:100, 0], inputs[:100, 1] * (1 + 1e-12)  # cancellation: compensated
    diff, square, status = _program_namespace()["checked_difference"](*inputs.T)
    for i, row in enumerate(inputs):
        row, out = np.ascontiguousarray(row), np.zeros(2)
        assert function(row.ctypes.data, out.ctypes.data) == status[i]
        if status[i] == 0:
            assert out[0] == diff[i] and out[1] == square[i]
