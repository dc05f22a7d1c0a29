"""Python targets: vectorised numpy, mpmath, or python-flint arb.

Each function is laid out as in SymForce's generated code: the docstring copied from the
derivation (with its equation number) and its Args and Returns sections, then `# Total ops`,
`# Intermediate terms (n)` holding the common subexpressions, then `# Output terms`.

numpy: 1/x for reciprocals; x**2 (numpy squares in place of a power) and products of it for
higher integer powers, x*numpy.sqrt(x) for half-integer ones, so that the arithmetic is the C
target's, operation for operation; a Piecewise as nested numpy.where (its last branch must be
unconditional: no silent NaN). Programs print as functions of 1-D arrays returning their
outputs and a status array (0 where the point passed every requirement).

The arb backend is for proofs: every number is printed exactly (a rational p/q becomes
flint.arb(p)/q, sqrt(2) becomes flint.arb(2).sqrt(), x^(p/2^k) k nested square roots), a float
in an expression is refused, and so is a Piecewise (a branch taken on a ball comparison would not
be rigorous). Integer powers are printed as products (python-flint's ** of a ball centred at 0 is
not finite). The functions it prints take arb balls, or arb power series (flint.arb_series, for
derivatives) where they use only the field operations, integer powers and square roots, or any
other number type with those operations; a matrix output is returned as a tuple of rows.
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import MpmathPrinter, PythonCodePrinter

from . import compensated, inplace
from .source import (
    Compensated,
    Function,
    Let,
    Module,
    Program,
    Refine,
    Require,
    assigned,
    count_ops,
    cse,
    flat_outputs,
    groups,
    live,
    live_body,
    live_pairs,
    walk,
)

TYPES = {
    "numpy": ("Real", "Real = float | numpy.ndarray\n\"\"\"A number or an array of numbers (arrays broadcast together).\"\"\"\n"),
    "mpmath": ("Real", "Real = float | mpmath.mpf\n\"\"\"A number, evaluated at mpmath's working precision.\"\"\"\n"),
    "arb": ("Ball", "Ball = flint.arb | flint.arb_series\n\"\"\"An arb ball, or an arb power series (for derivatives).\"\"\"\n"),
}
IMPORTS = {"numpy": "import numpy\n", "mpmath": "import mpmath\n", "arb": "import flint\n"}


def power_text(base: str, exponent: sp.Rational, square: str = "{0}**2", root: str = "numpy.sqrt({0})", atomic_square: bool = True) -> str | None:
    """An integer or half-integer power as squares, products and one square root; None for other exponents.

    `base` is already parenthesised for a product. x**2 -> square; x**3 -> square*x; x**4 -> (square)**2;
    x**(3/2) -> x*sqrt(x); negative exponents -> 1/(...). Shared with the C target, whose square is x*x
    (not atomic: parenthesised where a power may stand).
    """
    if not exponent.is_Rational or exponent.q not in (1, 2) or exponent == 0:
        return None
    n = abs(exponent)
    whole = int(n) if n.q == 1 else int(n - sp.Rational(1, 2))

    def chain(k: int) -> str:
        if k == 1:
            return base
        half = chain(k // 2)
        sq = square.format(half if k // 2 == 1 else f"({half})")
        return f"{sq}*{base}" if k % 2 else sq

    bare = base[1:-1] if base.startswith("(") and base.endswith(")") else base
    parts = ([chain(whole)] if whole else []) + ([root.format(bare)] if n.q == 2 else [])
    body = "*".join(parts)
    single = (whole == 1 or whole == 2 and atomic_square) if n.q == 1 else whole == 0  # a name, a square, a root: no product
    if exponent > 0:
        return body if single else f"({body})"  # a product: parenthesised wherever a power may stand
    return f"1/{body}" if single else f"(1/({body}))"


class _NumPy(NumPyPrinter):
    """`names` prints some symbols under other names (a refinement's subset copies), after the common subexpressions
    are found on the original symbols: so that the sums keep the order, and the doubles, of the C target's."""

    names: dict[sp.Symbol, str] = {}

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        return self.names.get(expr) or super()._print_Symbol(expr)

    def _print_Infinity(self, expr: sp.Expr) -> str:
        return "numpy.inf"

    def _print_NegativeInfinity(self, expr: sp.Expr) -> str:
        return "-numpy.inf"

    def _print_Float(self, expr: sp.Float) -> str:
        return repr(float(expr))  # the shortest text that reads back as the same double

    def _nested(self, function: str, args: tuple[sp.Expr, ...]) -> str:
        first, *rest = args
        return self._print(first) if not rest else f"{function}({self._print(first)}, {self._nested(function, tuple(rest))})"

    def _print_Max(self, expr: sp.Expr) -> str:  # the default needs functools; generated code imports numpy only
        return self._nested("numpy.maximum", expr.args)

    def _print_Min(self, expr: sp.Expr) -> str:
        return self._nested("numpy.minimum", expr.args)

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exponent = expr.as_base_exp()
        text = power_text(self.parenthesize(base, PRECEDENCE["Pow"]), exponent)
        return text if text is not None else super()._print_Pow(expr, rational)

    def _print_Piecewise(self, expr: sp.Piecewise) -> str:
        *branches, (last, condition) = expr.args
        if condition != sp.true:
            raise ValueError(f"a Piecewise needs an unconditional last branch (no silent NaN): {expr}")
        if len(branches) == 1 and branches[0][0] == 1 and last == 0:  # an indicator: booleans are 0 and 1 in arithmetic
            return f"1.0*{self._print(branches[0][1])}"
        text = self._print(last)
        for value, cond in reversed(branches):
            text = f"numpy.where({self._print(cond)}, {self._print(value)}, {text})"
        return text

    def _print_Relational(self, expr: sp.Expr) -> str:
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_ExponentScale(self, expr: sp.Expr) -> str:
        return f"numpy.ldexp(1.0, -numpy.frexp({self._print(expr.args[0])})[1])"

    def _print_And(self, expr: sp.Expr) -> str:
        return " & ".join(self._print(a) for a in expr.args)

    def _print_Or(self, expr: sp.Expr) -> str:
        return "(" + " | ".join(self._print(a) for a in expr.args) + ")"

    def _print_Not(self, expr: sp.Expr) -> str:
        return f"~({self._print(expr.args[0])})"


class _MpMath(MpmathPrinter):
    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exponent = expr.as_base_exp()
        if exponent == -1:
            return f"1/{self.parenthesize(base, PRECEDENCE['Pow'])}"
        return super()._print_Pow(expr, rational)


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


def _printer(backend: str) -> PythonCodePrinter:
    if backend == "mpmath":
        return _MpMath({"fully_qualified_modules": True})
    if backend == "arb":
        return _Arb({"fully_qualified_modules": True})
    return _NumPy({"fully_qualified_modules": True})


def _indent(text: str, prefix: str = "    ") -> str:
    return "\n".join(prefix + line if line else line for line in text.splitlines())


def docstring(doc: str, args: list[tuple[str, str]], returns: str) -> str:
    """The docstring: the derivation's text, then Args (one line per argument) and Returns, as SymForce prints them."""
    text = doc.strip()
    if args:
        text += "\n\nArgs:\n" + "\n".join(f"    {name}: {what}" for name, what in args)
    if returns:
        text += "\n\nReturns:\n" + _indent(returns.strip())
    return _indent('"""' + text + '\n"""')


def _signature(name: str, names: tuple[str, ...], kind: str, result: str) -> str:
    return f"def {name}({', '.join(f'{n}: {kind}' for n in names)}) -> {result}:"


def render_function(fn: Function, backend: str = "numpy") -> str:
    printer = _printer(backend)
    kind = TYPES[backend][0]
    names = fn.arg_names or tuple(s.name for s in fn.args)
    rename = {s: sp.Symbol(n, **s.assumptions0) for s, n in zip(fn.args, names) if s.name != n}
    outputs = fn.outputs
    is_matrix = isinstance(outputs, sp.MatrixBase)
    flat = [sp.sympify(e).xreplace(rename) for e in flat_outputs(outputs)]
    named_temps, named = cse((v.xreplace(rename) for _, v in fn.where), prefix="_w") if fn.where else ([], [])
    temps, reduced = cse(flat)
    if is_matrix and backend == "arb":
        result = "tuple[tuple[Ball, ...], ...]"
    elif is_matrix:
        result = "numpy.ndarray"
    elif isinstance(outputs, tuple):
        result = f"tuple[{', '.join([kind] * len(flat))}]"
    else:
        result = kind
    lines = [_signature(fn.name, names, kind, result), docstring(fn.doc, list(zip(names, fn.args_doc)), fn.returns), ""]
    lines.append(f"    # Total ops: {count_ops(named_temps + temps, [*named, *reduced])}")
    lines.append("")
    lines.append(f"    # Intermediate terms ({len(named_temps) + len(fn.where) + len(temps)})")
    for sym, expr in named_temps:
        lines.append(f"    {sym} = {printer.doprint(expr)}")
    for (sym, _), expr in zip(fn.where, named):
        lines.append(f"    {sym.xreplace(rename)} = {printer.doprint(expr)}")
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


# --- programs (numpy only) --------------------------------------------------------------------


COMPENSATED_HELPERS = '''
def _two_sum(a: Real, b: Real) -> tuple[Real, Real]:
    """(s, e) with s = fl(a + b) and s + e = a + b exactly (Knuth)."""
    s = a + b
    v = s - a
    return s, (a - (s - v)) + (b - v)


def _two_product(a: Real, b: Real) -> tuple[Real, Real]:
    """(p, e) with p = fl(a b) and p + e = a b exactly (Dekker, Veltkamp's split in 26-bit halves)."""
    p = a * b
    c = SPLITTER * a
    ah = c - (c - a)
    al = a - ah
    c = SPLITTER * b
    bh = c - (c - b)
    bl = b - bh
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _dd_add_d(x: tuple[Real, Real], b: Real) -> tuple[Real, Real]:
    """The double-double x plus the double b."""
    s, e = _two_sum(x[0], b)
    return _two_sum(s, e + x[1])


def _dd_add(x: tuple[Real, Real], y: tuple[Real, Real]) -> tuple[Real, Real]:
    """The sum of the double-doubles x and y."""
    s, e = _two_sum(x[0], y[0])
    t, f = _two_sum(x[1], y[1])
    s, e = _two_sum(s, e + t)
    return _two_sum(s, e + f)


def _dd_mul_d(x: tuple[Real, Real], b: Real) -> tuple[Real, Real]:
    """The double-double x times the double b."""
    p, e = _two_product(x[0], b)
    return _two_sum(p, e + x[1] * b)


def _dd_mul(x: tuple[Real, Real], y: tuple[Real, Real]) -> tuple[Real, Real]:
    """The product of the double-doubles x and y."""
    p, e = _two_product(x[0], y[0])
    return _two_sum(p, e + (x[0] * y[1] + x[1] * y[0]))


def _dd_scale(x: tuple[Real, Real], c: Real) -> tuple[Real, Real]:
    """The double-double x times c, a power of two (exact)."""
    return x[0] * c, x[1] * c
'''


class _Block:
    """Lines of a program's body, with the renaming of symbols to their subset copies inside a refinement."""

    def __init__(self, printer: PythonCodePrinter, indent: str) -> None:
        self.printer, self.indent, self.lines, self.ops = printer, indent, [], 0

    def let(self, pairs: tuple[tuple[sp.Symbol, sp.Expr], ...], comment: str, prefix: str) -> None:
        if comment:
            self.lines.append(f"{self.indent}# {comment}")
        for g, group in enumerate(groups(pairs)):
            temps, reduced = cse([v for _, v in group], prefix=f"{prefix}{g}_")
            self.ops += count_ops(temps, reduced)
            for t, v in temps:
                self.lines.append(f"{self.indent}{t} = {self.printer.doprint(v)}")
            for (sym, _), value in zip(group, reduced):
                self.lines.append(f"{self.indent}{self.printer.doprint(sym)} = {self.printer.doprint(value)}")

    def compensated(self, step: Compensated) -> None:
        self.lines.append(f"{self.indent}# {step.comment} (compensated)")
        ops, result = compensated.expand(step.value, f"_dd_{step.symbol.name}_")
        self.ops += len(ops)
        for op in ops:
            args = ", ".join(a if isinstance(a, str) else self.printer.doprint(a) for a in op.args)
            self.lines.append(f"{self.indent}{op.target} = _{op.helper}({args})")
        value = f"{result[1]}[0] + {result[1]}[1]" if result[0] == "dd" else self.printer.doprint(result[1])
        self.lines.append(f"{self.indent}{self.printer.doprint(step.symbol)} = {value}")


def render_program(program: Program, module: Module, checked: bool = True) -> str:
    """A program as a numpy function of 1-D arrays: its outputs, then the status of each point (`checked`), or its
    unchecked kernel (the outputs only)."""
    printer = _printer("numpy")
    if not checked:
        return _render_kernel(program)
    needed = live(program)
    inputs = [s for a in program.inputs for s in a.symbols]
    names = tuple(s.name for s in inputs)
    out_names = [n for o in program.outputs for n in o.names]
    args_doc = [(s.name, f"{a.doc}" + (f" ({a.name}[{k}])" if len(a.symbols) > 1 else "")) for a in program.inputs for k, s in enumerate(a.symbols)]
    codes = "; ".join(f"{s.code} {s.name.lower().replace('_', ' ')}" for s in program.statuses())
    returns = (
        f"({', '.join(out_names + ['status'])}): "
        + "; ".join(o.doc for o in program.outputs)
        + f".\nstatus (int8 array): 0 where the point passed every check, else the code of the first it failed ({codes});"
        + "\nthe outputs are meaningful only where status is 0."
    )
    result = f"tuple[{', '.join(['numpy.ndarray'] * (len(out_names) + 1))}]"
    doc = program.doc + "\n\nVectorised over 1-D arrays of one length (scalars broadcast); the C target's " + program.c_name + "."
    body = _Block(printer, "        ")
    body.lines.append(f"{body.indent}_status = numpy.zeros(numpy.broadcast({', '.join(names)}).shape, dtype=numpy.int8)")
    refined = sorted(set(inputs) & {t for s in walk(program.steps) if isinstance(s, Refine) for b in s.body for t in _step_targets(b)}, key=inputs.index)
    for s in refined:  # an input a refinement rewrites: a copy, the caller's array stays as it was
        body.lines.append(f"{body.indent}{s} = numpy.positive({s})")
    for k, step in enumerate(program.steps):
        if isinstance(step, Let):
            pairs = live_pairs(step, needed)
            if pairs:
                body.let(pairs, step.comment, f"_t{k}_")
        elif isinstance(step, Compensated):
            if step.symbol in needed:
                body.compensated(step)
        elif isinstance(step, Require):
            body.lines.append(f"{body.indent}# {step.comment}")
            body.lines.append(f"{body.indent}_failed = numpy.logical_not({printer.doprint(step.condition)})")
            body.lines.append(f"{body.indent}if _failed.any():")
            body.lines.append(f"{body.indent}    _status[_failed & (_status == 0)] = {step.status.name}")
            body.ops += sp.count_ops(step.condition)
        else:
            _refine(body, step, needed, set(inputs) | assigned(program.steps[:k]), k)
    outputs = [(n, v) for o in program.outputs for n, v in zip(o.names, o.values)]
    signature, text = _signature(program.name, names, "Real", result), docstring(doc, args_doc + [WORK_DOC], returns)
    ignore = "a point that fails a check may compute inf or NaN: its status says so"
    lines, returned = _in_place(program.name, signature, text, body, outputs, {"_status"}, ignore)
    lines.insert(-1, f"            {', '.join(f'numpy.broadcast_to({n}, _status.shape)' for n in returned)}, _status,")
    return "\n".join(lines) + "\n"


WORK_DOC = ("work", "scratch rows (ROWS, n) float64, reused from call to call (None: allocated here); the outputs are rows of it")


def _in_place(
    name: str, signature: str, doc: str, body: _Block, outputs: list[tuple[str, sp.Expr]], keep: set[str], ignore: str
) -> tuple[list[str], list[str]]:
    """A program's function, its array operations in place (`inplace`): `{NAME}_ROWS` (the rows of `work`), the
    signature with `work`, the docstring and the statements up to `return (` (the caller adds the returned values:
    the names of the outputs, returned second). The body's first line defines the shape of the call (`_shape` or
    `_status`); `keep` names what the function returns beyond the outputs, `ignore` why it ignores floating-point errors."""
    printer = body.printer
    temps, reduced = cse([v for _, v in outputs], prefix="_o")
    terms = ["", f"{body.indent}# Output terms"] + [f"{body.indent}{t} = {printer.doprint(v)}" for t, v in temps]
    used = {m for line in body.lines for m in _NAMES.findall(_code(line))}
    returned = []  # the name of each output: its own, or _{name}_out where a quantity of the body has it
    for (n, _), e in zip(outputs, reduced):
        if isinstance(e, sp.Symbol) and e.name in used:
            returned.append(e.name)
            continue
        returned.append(n if n not in used else f"_{n}_out")
        terms.append(f"{body.indent}{returned[-1]} = {printer.doprint(e)}")
    names = {a.split(":")[0].strip() for a in signature[signature.index("(") + 1 : signature.index(")")].split(",")}
    statements = free_dead(body.lines + terms, keep=set(returned) | keep | names)
    rewritten = inplace.rewrite(statements, names, body.indent)
    rows, shape = f"{name.upper()}_ROWS", "_status.shape" if "_status" in keep else "_shape"
    lines = [f"{rows} = {rewritten.rows}", f'"""Rows of the scratch array `work` of {name}."""', "", ""]
    lines += [signature.replace(") ->", ", work: numpy.ndarray | None = None) ->"), doc.replace("(ROWS, n)", f"({rows}, n)"), ""]
    lines += [f"    # Total ops: {body.ops + count_ops(temps, reduced)}", "", f'    with numpy.errstate(all="ignore"):  # {ignore}']
    lines += [rewritten.lines[0], f"{body.indent}if work is None:", f"{body.indent}    work = numpy.empty(({rows},) + {shape})"]
    if rewritten.rows:
        lines.append(f"{body.indent}{', '.join(f'{inplace.FLOAT}{k}' for k in range(rewritten.rows))}, = work[:{rows}]")
    if rewritten.flags:
        flags = ", ".join(f"{inplace.FLAG}{k}" for k in range(rewritten.flags))
        lines.append(f"{body.indent}{flags}, = numpy.empty(({rewritten.flags},) + {shape}, dtype=numpy.bool_)")
    return lines + rewritten.lines[1:] + [f"{body.indent}return (", f"{body.indent})"], returned


def free_dead(lines: list[str], keep: set[str], indent: str = "        ") -> list[str]:
    """`lines` with a `del` after each statement for the arrays it used last: their buffers go back to the
    allocator, whose next array reuses them while they are still in cache (the chunk's working set stays small).

    A statement is a line at `indent` and the deeper lines after it (an `if` block); names it assigns at its own
    level are its definitions; `keep` (the outputs', the arguments') and capitalised names (constants) stay."""
    statements: list[list[str]] = []
    for line in lines:
        if line.startswith(indent) and not line.startswith(indent + " ") and not line.strip().startswith("#"):
            statements.append([line])
        elif statements and line.startswith(indent + " "):
            statements[-1].append(line)
        else:
            statements.append([line])
    uses = [set(_NAMES.findall(" ".join(_code(x) for x in st))) for st in statements]
    defined = [{m.group(1)} if (m := _ASSIGNED.match(st[0])) else set() for st in statements]
    last = {name: i for i, names in enumerate(uses) for name in names}
    known: set[str] = set()
    out = []
    for i, st in enumerate(statements):
        out += st
        known |= defined[i]
        dead = sorted(n for n in known if last.get(n) == i and n not in keep and not n[:1].isupper())
        if dead:
            out.append(f"{indent}del {', '.join(dead)}")
            known -= set(dead)
    return out


_NAMES = re.compile(r"(?<![.\w])([A-Za-z_]\w*)")
_ASSIGNED = re.compile(r"^\s*([A-Za-z_]\w*) = ")


def _code(line: str) -> str:
    """The line without its comment."""
    return line.split("#", 1)[0]


def _step_targets(step: Let | Compensated) -> list[sp.Symbol]:
    return [p for p, _ in step.pairs] if isinstance(step, Let) else [step.symbol]


def _render_kernel(checked: Program) -> str:
    """The unchecked form of a program: no requirement, no guard refinement, the outputs only."""
    program = checked.unchecked()
    printer = _printer("numpy")
    needed = live(program)
    inputs = [s for a in program.inputs for s in a.symbols]
    names = tuple(s.name for s in inputs)
    out_names = [n for o in program.outputs for n in o.names]
    args_doc = [(s.name, f"{a.doc}" + (f" ({a.name}[{k}])" if len(a.symbols) > 1 else "")) for a in program.inputs for k, s in enumerate(a.symbols)]
    returns = f"({', '.join(out_names)}): " + "; ".join(o.doc for o in program.outputs) + " (inf or NaN where a check of the checked form fails)."
    doc = (
        f"{checked.name} without its checks, for callers that know their poses regular (a workspace scan): the same\n"
        f"doubles where the checks pass. Vectorised over 1-D arrays of one length."
    )
    body = _Block(printer, "        ")
    body.lines.append(f"{body.indent}_shape = numpy.broadcast({', '.join(names)}).shape")
    for k, step in enumerate(program.steps):
        if isinstance(step, Let):
            pairs = live_pairs(step, needed)
            if pairs:
                body.let(pairs, step.comment, f"_t{k}_")
        elif isinstance(step, Compensated):
            if step.symbol in needed:
                body.compensated(step)
        elif isinstance(step, Refine):
            _refine(body, step, needed, set(inputs) | assigned(program.steps[:k]), k)
    outputs = [(n, v) for o in program.outputs for n, v in zip(o.names, o.values)]
    result = f"tuple[{', '.join(['numpy.ndarray'] * len(out_names))}]"
    signature, text = _signature(program.name, names, "Real", result), docstring(doc, args_doc + [WORK_DOC], returns)
    lines, returned = _in_place(program.name, signature, text, body, outputs, set(), "inf or NaN at a singular pose, without warnings")
    lines.insert(-1, f"            {', '.join(returned)},")
    return "\n".join(lines) + "\n"


def _refine(body: _Block, step: Refine, needed: set[sp.Symbol], defined: set[sp.Symbol], k: int) -> None:
    """A refinement on the subset where its condition holds: gather, recompute, scatter back what is needed after it."""
    printer = body.printer
    kept = live_body(step, needed)
    if not kept:
        return
    back = [t for b, pairs in kept for t in ([p for p, _ in pairs] if isinstance(b, Let) else [b.symbol]) if t in defined and t in needed]
    local = {t for b, pairs in kept for t in ([p for p, _ in pairs] if isinstance(b, Let) else [b.symbol])}
    uses: set[sp.Symbol] = set()  # what the body reads (the condition is evaluated on the whole arrays)
    for b, pairs in kept:
        uses |= {s for _, v in pairs for s in v.free_symbols} if isinstance(b, Let) else set(b.value.free_symbols)
    body.lines.append(f"{body.indent}# {step.comment}")
    body.lines.append(f"{body.indent}_i = numpy.flatnonzero({printer.doprint(step.condition)})")
    body.lines.append(f"{body.indent}if _i.size:")
    rename = {s: f"_{s.name}_i" for s in sorted((uses & defined) | local, key=lambda s: s.name)}  # the others: module constants
    subset = _printer("numpy")
    subset.names = rename
    inner = _Block(subset, body.indent + "    ")
    for s, name in rename.items():
        if s in uses and s in defined:
            inner.lines.append(f"{inner.indent}{name} = {s}[_i]")
    for j, (b, pairs) in enumerate(kept):
        if isinstance(b, Let):
            inner.let(pairs, b.comment, f"_r{k}_{j}_")
        else:
            inner.compensated(b)
    for t in back:
        inner.lines.append(f"{inner.indent}{t}[_i] = {rename[t]}")
    body.lines += inner.lines
    body.ops += inner.ops


def header(source: str, sympy_version: str, comment: str = "#") -> str:
    return (
        f"{comment} This file was autogenerated by derivations (source: derivations/{source}.py, SymPy {sympy_version}).\n"
        f"{comment} Do NOT modify by hand. Regenerate with: python -m derivations\n"
    )


def render_module(module: Module) -> str:
    parts = [header(module.source, sp.__version__), "\"\"\"" + module.doc.strip() + "\n\"\"\"\n", IMPORTS[module.backend]]
    for source, names in module.imports:
        parts.append(f"\nfrom .{source} import {', '.join(names)}\n")
    parts.append("\n" + TYPES[module.backend][1])
    printer = _printer(module.backend)
    for p in module.parameters:
        parts.append(f"\n{p.name} = {printer.doprint(p.value)}\n\"\"\"{p.doc}\"\"\"\n")
    for s in module.statuses:
        parts.append(f"\n{s.name} = {s.code}\n\"\"\"{s.doc}\"\"\"\n")
    for name, value, comment in module.constants:
        parts.append(f"\n# {comment}\n{name} = {value}\n")
    if any(isinstance(s, Compensated) or isinstance(s, Refine) and any(isinstance(b, Compensated) for b in s.body) for p in module.programs for s in p.steps):
        parts.append(f"\nSPLITTER = {compensated.SPLITTER}\n\"\"\"2^27 + 1: Veltkamp's split of a double into two 26-bit halves.\"\"\"\n")
        parts.append("\n" + COMPENSATED_HELPERS)
    for fn in module.functions:
        parts.append("\n\n" + render_function(fn, module.backend))
    for program in module.programs:
        parts.append("\n\n" + render_program(program, module))
        if program.kernel:
            parts.append("\n\n" + render_program(program, module, checked=False))
    return "".join(parts)

