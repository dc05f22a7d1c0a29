"""No formula of the paper is typed by hand in orthoglide_sym/certify/: the proofs evaluate generated code only.

The scan reads every module of the package (ast) and fails on, outside the allowlisted numeric helpers below:
  * a call of sqrt, rsqrt, root, exp, log or a trigonometric function (as a method, `x.sqrt()`, or as a name or
    attribute, `math.sqrt(x)`): kinematics and singular values need them, and come from generated/enclosures.py;
  * the power operator `**`;
  * a numeric literal other than 0, 1 and 2 as an operand of arithmetic (+ - * / // % and unary -), and any float
    literal there: the coefficients of the paper's formulas. Named module-level constants (tolerances,
    budgets, precisions) are configuration, not formulas, and are not operands of inline arithmetic.
A formula hidden in plain +, -, *, / on coordinates with only 0, 1, 2 would pass; the generated module list below is
checked instead: every function the certify package calls on generated code exists in generated/enclosures.py.
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "orthoglide_sym" / "certify"
FUNCTIONS = {"sqrt", "rsqrt", "root", "exp", "log", "sin", "cos", "tan", "atan", "atan2", "asin", "acos", "log2", "log10", "pow", "hypot"}
# (module, function) -> why it may use them: numeric rules and definitions, not formulas of the paper
ALLOWED = {
    ("taylor", "Taylor.inverse"): "the Taylor rule of 1/x: derivatives 2/x^3 and the remainder bound 1/m^4",
    ("taylor", "Taylor.sqrt"): "the Taylor rule of sqrt(x): derivatives 1/(2 sqrt x), -1/(4 x sqrt x), remainder 1/(16 m^(5/2))",
    ("taylor", "Taylor.quad"): "the bound of the quadratic term, 1/2 d^T H d",
    ("taylor", "Taylor._compose"): "the Lagrange remainder of a composition, 1/2 phi'' (q + r)(2l + q + r)",
    ("spectra", "frobenius"): "the Frobenius norm, sqrt of a sum of squares",
    ("spectra", "_rayleigh"): "a Rayleigh quotient",
    ("balls", "decimal"): "decimal rounding, 10**places",
    ("balls", "_fraction"): "the exact value m 2^e of a dyadic end point",
    ("extremes", "_transform.f"): "a transmission factor is 1/sqrt of an eigenvalue of M (Section 4.3), the condition number sqrt of one of M (x) N",
    ("extremes", "_geometric_cuts"): "the initial grid: geometric cuts, about two per doubling",
    ("optimise", "_Search._smallest_over"): "a Rayleigh quotient",
    ("matrices", "clipped_joint"): "sqrt of the largest assembly margin over a box, the range of s = sqrt(margin)",
    ("matrices", "root_of_margin"): "s = sqrt(assembly margin), the argument the generated joint functions take",
    ("constants", "_newton"): "interval Newton on the generated equations",
    ("intervals", "Interval.sqrt"): "the interval rule of sqrt: monotone, the square roots of the end points",
    ("gradient", "Gradient.__pow__"): "the forward-mode rule of x^n: d(x^n) = n x^(n-1) dx",
    ("gradient", "Gradient.sqrt"): "the forward-mode rule of sqrt: d sqrt(v) = dv / (2 sqrt(v))",
    ("transmission", "_basis"): "the orthonormal basis (1,1,1)/sqrt3, (1,-1,0)/sqrt2, (1,1,-2)/sqrt6 in which the Schur complements are taken",
    ("transmission", "_semidefinite"): "the least eigenvalue of a symmetric 2x2 matrix, (a + d - sqrt((a - d)^2 + 4 b^2))/2, in Weyl's bound",
}


def _calls(node):
    if isinstance(node, ast.Call):
        f = node.func
        name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None
        if name in FUNCTIONS:
            yield f"call of {name}"


def _literal(node):
    return isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool)


def _arithmetic(node):
    if isinstance(node, ast.BinOp):
        if isinstance(node.op, ast.Pow):
            yield "the ** operator"
        for side in (node.left, node.right):
            if _literal(side) and (isinstance(side.value, float) or side.value not in (0, 1, 2)):
                yield f"the literal {side.value!r} in arithmetic"
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and _literal(node.operand) and node.operand.value not in (0, 1, 2):
        yield f"the literal -{node.operand.value!r}"


def _scopes(tree):
    """(qualified function name, node) for every function, and ("", module) for module-level code."""
    out = []

    def walk(node, prefix):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                out.append((prefix + child.name, child))
                walk(child, prefix + child.name + ".")
            elif isinstance(child, ast.ClassDef):
                walk(child, prefix + child.name + ".")

    walk(tree, "")
    return out


def _findings(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    module = path.stem
    found = []
    for name, scope in _scopes(tree):
        if (module, name) in ALLOWED:
            continue
        inner = {id(n) for _, s in _scopes(scope) for n in ast.walk(s)} if scope is not tree else set()
        for node in ast.walk(scope):
            if id(node) in inner:
                continue  # nested functions are scanned as their own scope
            for what in (*_calls(node), *_arithmetic(node)):
                found.append(f"{module}.{name} line {node.lineno}: {what}")
    return found


@pytest.mark.parametrize("path", sorted(PACKAGE.glob("*.py")), ids=lambda p: p.name)
def test_no_hand_typed_formula_in_certify(path):
    assert _findings(path) == []


def test_the_scan_catches_a_hand_typed_formula(tmp_path):
    """The scan is not vacuous: eq. (36a) typed by hand, or an x**2, is caught."""
    bad = tmp_path / "bad.py"
    bad.write_text("def q_plus_bound(m):\n    return (3 - m) / (2 * m * m - 4 * m + 6).sqrt()\n\ndef square(x):\n    return x**2\n")
    found = _findings(bad)
    assert any("literal 3" in f for f in found) and any("sqrt" in f for f in found) and any("**" in f for f in found)


def test_allowlist_names_existing_functions():
    for (module, name), _ in ALLOWED.items():
        tree = ast.parse((PACKAGE / f"{module}.py").read_text(encoding="utf-8"))
        assert name in {n for n, _ in _scopes(tree)}, (module, name)


def test_generated_functions_used_by_certify_exist():
    """Every name the package looks up on the generated module (g.<name> or getattr(g, "<name>")) is generated."""
    from orthoglide_sym.generated import enclosures

    used = set()
    for path in PACKAGE.glob("*.py"):
        source = path.read_text(encoding="utf-8")
        for node in ast.walk(ast.parse(source)):
            call = node.value if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Call) else None
            if call is not None and getattr(call.func, "attr", getattr(call.func, "id", "")) == "generated":
                used.add(node.attr)
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "g":
                used.add(node.attr)
    assert used and used <= set(dir(enclosures)), used - set(dir(enclosures))
