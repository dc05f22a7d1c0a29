"""The runtime computes no formula of the paper itself: every one is generated from derivations/.

The scan parses every module of orthoglide_sym (generated/ is not part of it) and flags
  * a call of sqrt or cbrt (a function, np.sqrt, math.sqrt, mpmath.sqrt, or an arb ball's .sqrt()),
    or of hypot, power, float_power;
  * a power `x ** k` with a numeric exponent k, unless both x and k are numeric literals with k an
    integer (10 ** 12, 2.0 ** -40 are scalings, not formulas; 2 ** -0.5 is a square root).
Those are the shapes of the paper's formulas: radicals of the coordinates (eqs. 3, 17, 39, ...) and
powers of them. A flagged site passes only when its function is in ALLOWED with the reason it is a
numeric method rather than a formula of the paper; an entry no longer needed fails too.
What the scan does not see: a formula with no radical and no power (a rational expression, or a
square written x * x or through a helper), and a formula hidden in a string.
"""

import ast
from pathlib import Path

RUNTIME = Path(__file__).resolve().parent.parent / "orthoglide_sym"
CALLS = {"sqrt", "cbrt", "hypot", "power", "float_power"}

ALLOWED = {
    ("workspace.py", "_directions"): "the quadrature's unit directions: sin of the polar angle from its cosine",
    ("workspace.py", "_ray_volumes"): "volume of the ball of radius r as a fraction of the unit ball, r^3",
    ("workspace.py", "volume"): "the quadrature grid: n x 2n directions for the requested number of samples",
    ("workspace.py", "_mean"): "the error bar: the standard error of a mean of replicates, s / sqrt(count)",
    ("plotting/figures.py", "_label_positions"): "distances in axes coordinates between the places of contour labels (their layout)",
    # the proofs (tests/test_certify_formulas.py scans certify/ more strictly, literals included)
    ("certify/extremes.py", "_transform"): "a transmission factor is 1/sqrt of an eigenvalue of M, the condition number sqrt of one of M (x) N",
    ("certify/intervals.py", "sqrt"): "the interval rule of sqrt: the square roots of the end points",
    ("certify/matrices.py", "root_of_margin"): "s = sqrt(assembly margin), the argument the generated joint functions take",
    ("certify/matrices.py", "clipped_joint"): "the range [0, sqrt(largest margin)] of s over a box",
    ("certify/spectra.py", "frobenius"): "the Frobenius norm, sqrt of a sum of squares",
    ("certify/taylor.py", "sqrt"): "the Taylor rule of sqrt: value, derivatives and remainder",
    ("certify/gradient.py", "sqrt"): "forward-mode differentiation: the chain rule d sqrt(v) = dv / (2 sqrt(v))",
    ("certify/transmission.py", "_basis"): "the orthonormal basis (1,1,1)/sqrt3, (1,-1,0)/sqrt2, (1,1,-2)/sqrt6 in which the Schur complements are taken",
    ("certify/transmission.py", "_semidefinite"): "Weyl's bound on a 2x2 ball matrix: the least eigenvalue of its midpoints less the norm of its radii",
}


def _number(node: ast.expr) -> bool:
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        node = node.operand
    return isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool)


def _integer(node: ast.expr) -> bool:
    if isinstance(node, ast.UnaryOp):
        node = node.operand
    return isinstance(node, ast.Constant) and isinstance(node.value, int)


def flagged(node: ast.AST) -> bool:
    """Is this node a radical or a power as described in the module docstring?"""
    if isinstance(node, ast.Call):
        f = node.func
        name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None
        return name in CALLS
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow) and _number(node.right):
        return not (_number(node.left) and _integer(node.right))
    return False


def sites(source: str) -> list[tuple[str, int, str]]:
    """(enclosing function, line, code) of every flagged node of a module's source."""
    found = []

    def visit(node: ast.AST, function: str) -> None:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            function = node.name if not function else function
        if flagged(node):
            found.append((function, node.lineno, ast.unparse(node)))
        for child in ast.iter_child_nodes(node):
            visit(child, function)

    visit(ast.parse(source), "")
    return found


def runtime_sites() -> dict[tuple[str, str], list[tuple[int, str]]]:
    out: dict[tuple[str, str], list[tuple[int, str]]] = {}
    for path in sorted(RUNTIME.rglob("*.py")):
        name = path.relative_to(RUNTIME).as_posix()
        for function, line, code in sites(path.read_text(encoding="utf-8")):
            out.setdefault((name, function), []).append((line, code))
    return out


def test_runtime_modules_compute_no_formula_of_the_paper():
    found = runtime_sites()
    unexplained = {k: v for k, v in found.items() if k not in ALLOWED}
    assert not unexplained, "formulas outside generated/ (generate them from derivations/): " + "; ".join(
        f"orthoglide_sym/{path}:{line} in {function or 'module'}: {code}" for (path, function), v in unexplained.items() for line, code in v
    )


def test_every_allowed_numeric_helper_is_still_needed():
    assert set(ALLOWED) <= set(runtime_sites()), set(ALLOWED) - set(runtime_sites())


def test_the_scan_flags_the_shapes_of_the_paper_formulas():
    source = (
        "import numpy as np\n"
        "def rho_min(p_min, p_max):\n"
        "    return p_min + np.sqrt(1.0 - 2.0 * max(p_min**2, p_max**2))\n"
        "def threshold():\n"
        "    return sqrt(1.5)\n"
        "def ball(r):\n"
        "    return (3 - 2 * r * r).sqrt()\n"
        "def unit():\n"
        "    return 2 ** -0.5\n"
        "def scaled(x):\n"
        "    return x * 10 ** 12 + 2.0 ** -40\n"
    )
    assert [(f, code) for f, _, code in sites(source)] == [
        ("rho_min", "np.sqrt(1.0 - 2.0 * max(p_min ** 2, p_max ** 2))"),
        ("rho_min", "p_min ** 2"),
        ("rho_min", "p_max ** 2"),
        ("threshold", "sqrt(1.5)"),
        ("ball", "(3 - 2 * r * r).sqrt()"),
        ("unit", "2 ** (-0.5)"),
    ]
