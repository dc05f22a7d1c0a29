"""Printing derived SymPy expressions as Python functions: vectorised numpy, mpmath, or python-flint arb.

Each function is laid out as in SymForce's generated code: the docstring copied from
the derivation (with its equation number), then `# Intermediate terms (n)` holding the
common subexpressions, then `# Output terms`.

The arb backend is for proofs: every number is printed exactly (a rational p/q becomes
flint.arb(p)/q, sqrt(2) becomes flint.arb(2).sqrt(), x^(p/2^k) k nested square roots), a float
in an expression is refused, and so is a Piecewise (a branch taken on a ball comparison would not
be rigorous). Integer powers are printed as products (python-flint's ** of a ball centred at 0 is
not finite). The functions it prints take arb balls, or arb power series (flint.arb_series, for
derivatives) where they use only the field operations, integer powers and square roots, or any
other number type with those operations; a matrix output is returned as a tuple of rows.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import MpmathPrinter, PythonCodePrinter

Output = sp.Expr | tuple[sp.Expr, ...] | sp.MatrixBase


@dataclass(frozen=True)
class Function:
    """A function to generate: `name(args) -> outputs`, documented by `doc`."""

    name: str
    args: tuple[sp.Symbol, ...]
    outputs: Output
    doc: str
    arg_names: tuple[str, ...] = ()  # names in the generated signature (default: symbol names)


@dataclass(frozen=True)
class Module:
    """One file of generated/: its functions and, optionally, literal constants."""

    name: str
    source: str  # the derivation module it comes from
    doc: str
    functions: tuple[Function, ...] = ()
    constants: tuple[tuple[str, str, str], ...] = field(default=())  # (name, value, comment)
    backend: str = "numpy"  # or "mpmath", or "arb"


class _NumPy(NumPyPrinter):
    def _print_Infinity(self, expr: sp.Expr) -> str:
        return "numpy.inf"

    def _print_NegativeInfinity(self, expr: sp.Expr) -> str:
        return "-numpy.inf"

    def _nested(self, function: str, args: tuple[sp.Expr, ...]) -> str:
        first, *rest = args
        return self._print(first) if not rest else f"{function}({self._print(first)}, {self._nested(function, tuple(rest))})"

    def _print_Max(self, expr: sp.Expr) -> str:  # the default needs functools; generated code imports numpy only
        return self._nested("numpy.maximum", expr.args)

    def _print_Min(self, expr: sp.Expr) -> str:
        return self._nested("numpy.minimum", expr.args)


class _Arb(PythonCodePrinter):
    """Exact constants and arb methods: a rigorous enclosure when the arguments are arb balls."""

    _methods = {"sin": "sin", "cos": "cos", "tan": "tan", "asin": "asin", "acos": "acos", "atan": "atan", "exp": "exp", "log": "log"}

    def _print_Integer(self, expr: sp.Integer) -> str:
        return str(expr.p)

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"flint.arb({expr.p})/{expr.q}"

    def _print_Float(self, expr: sp.Float) -> str:
        raise ValueError(f"the arb backend prints exact numbers only, got the float {expr}")

    def _print_Pi(self, expr: sp.Expr) -> str:
        return "flint.arb.pi()"

    def _print_Piecewise(self, expr: sp.Expr) -> str:
        raise ValueError("the arb backend does not print Piecewise: a branch on a ball comparison is not rigorous")

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exponent = expr.as_base_exp()
        b = f"flint.arb({self._print(base)})" if base.is_Number else self._print(base) if base.is_Atom else f"({self._print(base)})"
        if exponent.is_Rational and exponent.q & (exponent.q - 1) == 0:  # p/2^k: k nested square roots
            for _ in range(exponent.q.bit_length() - 1):
                b = f"{b}.sqrt()"
            body = _product(b, abs(exponent.p))
            return body if exponent > 0 else f"1/{body}"
        raise ValueError(f"the arb backend prints integer and half-integer (dyadic) powers only, got {expr}")

    def _print_Abs(self, expr: sp.Expr) -> str:
        return f"abs({self._print(expr.args[0])})"

    def _nested(self, method: str, args: tuple[sp.Expr, ...]) -> str:
        first, *rest = args
        return self._print(first) if not rest else f"({self._print(first)}).{method}({self._nested(method, tuple(rest))})"

    def _print_Max(self, expr: sp.Expr) -> str:
        return self._nested("max", expr.args)

    def _print_Min(self, expr: sp.Expr) -> str:
        return self._nested("min", expr.args)

    def _print_atan2(self, expr: sp.Expr) -> str:
        y, x = expr.args
        return f"flint.arb.atan2({self._print(y)}, {self._print(x)})"

    def _print_Function(self, expr: sp.Expr) -> str:
        name = type(expr).__name__
        if name in self._methods:
            return f"({self._print(expr.args[0])}).{self._methods[name]}()"
        raise ValueError(f"the arb backend has no method for {name}")

    for _name in _methods:
        locals()[f"_print_{_name}"] = _print_Function
    del _name


def _product(b: str, k: int) -> str:
    """b**k as a product: python-flint's ** of a ball centred at 0 is not finite, x*x is (and encloses x^2)."""
    return b if k == 1 else "(" + "*".join([b] * k) + ")"


def _printer(backend: str):
    if backend == "mpmath":
        return MpmathPrinter({"fully_qualified_modules": True})
    if backend == "arb":
        return _Arb({"fully_qualified_modules": True})
    return _NumPy({"fully_qualified_modules": True})


def _indent(text: str, prefix: str = "    ") -> str:
    return "\n".join(prefix + line if line else line for line in text.splitlines())


def render_function(fn: Function, backend: str = "numpy") -> str:
    printer = _printer(backend)
    names = fn.arg_names or tuple(s.name for s in fn.args)
    rename = {s: sp.Symbol(n, **s.assumptions0) for s, n in zip(fn.args, names) if s.name != n}
    outputs = fn.outputs
    is_matrix = isinstance(outputs, sp.MatrixBase)
    flat = list(outputs) if is_matrix else list(outputs) if isinstance(outputs, tuple) else [outputs]
    flat = [sp.sympify(e).xreplace(rename) for e in flat]
    temps, reduced = sp.cse(flat, symbols=sp.numbered_symbols("_x"), optimizations="basic", order="canonical")
    lines = [f"def {fn.name}({', '.join(names)}):", _indent('"""' + fn.doc.strip() + '\n"""')]
    lines.append(f"    # Intermediate terms ({len(temps)})")
    for sym, expr in temps:
        lines.append(f"    {sym} = {printer.doprint(expr)}")
    lines.append("")
    lines.append("    # Output terms")
    if is_matrix and backend == "arb":
        rows, cols = outputs.shape
        lines.append("    return (")
        for i in range(rows):
            lines.append("        (" + ", ".join(printer.doprint(e) for e in reduced[i * cols : (i + 1) * cols]) + ("," if cols == 1 else "") + "),")
        lines.append("    )")
    elif is_matrix:
        rows, cols = outputs.shape
        shape_of = ", ".join(names)
        lines.append(f"    _out = numpy.empty(numpy.broadcast({shape_of}).shape + ({rows}, {cols}))")
        for k, e in enumerate(reduced):
            i, j = divmod(k, cols)
            lines.append(f"    _out[..., {i}, {j}] = {printer.doprint(e)}")
        lines.append("    return _out")
    elif isinstance(outputs, tuple):
        lines.append("    return (")
        for e in reduced:
            lines.append(f"        {printer.doprint(e)},")
        lines.append("    )")
    else:
        lines.append(f"    return {printer.doprint(reduced[0])}")
    return "\n".join(lines) + "\n"


def header(source: str, sympy_version: str) -> str:
    return (
        f"# This file was autogenerated by derivations (source: derivations/{source}.py, SymPy {sympy_version}).\n"
        "# Do NOT modify by hand. Regenerate with: python -m derivations\n"
    )


def render_module(module: Module) -> str:
    imports = {"mpmath": "import mpmath\n", "arb": "import flint\n"}.get(module.backend, "import numpy\n")
    parts = [header(module.source, sp.__version__), '"""' + module.doc.strip() + '\n"""\n', imports]
    for name, value, comment in module.constants:
        parts.append(f"\n# {comment}\n{name} = {value}\n")
    for fn in module.functions:
        parts.append("\n\n" + render_function(fn, module.backend))
    return "".join(parts)
