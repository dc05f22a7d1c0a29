"""The C99 target: a header and a source file of programs, plus an example, depending on <math.h> only.

Laid out as SymForce's C targets: each function documented with Args, Outputs and Returns, then
`// Total ops: N`, `// Input arrays`, the steps (each with the comment that cites its equation)
and `// Output terms`. A function returns 0 or the status of the first requirement that fails;
it writes its outputs only on success. The arithmetic is the numpy target's operation for
operation (same expressions, same order, squares as products, no contraction into fused
multiply-adds), so that both return the same doubles wherever they use the same library
functions (sqrt, correctly rounded in both).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.precedence import PRECEDENCE

from . import compensated
from .python import header, power_text
from .source import Compensated, Let, Parameter, Program, Refine, Require, Status, count_ops, cse, groups, live, live_body, live_pairs, walk


@dataclass(frozen=True)
class CModule:
    """The C target: `name`.h and `name`.c, and an example program."""

    name: str
    source: str  # the derivation module that assembles it
    doc: str
    prefix: str  # of every exported name, e.g. "orthoglide"
    parameters: tuple[Parameter, ...]
    statuses: tuple[Status, ...]
    programs: tuple[Program, ...]
    example: str  # the example's body (C), after the includes
    example_doc: str


class _C(C99CodePrinter):
    """`bitwise` prints the logical operators as & | ! on the 0/1 of comparisons: no branch (the vectorisable form)."""

    def __init__(self, names: dict[sp.Symbol, str], bitwise: bool = False) -> None:
        super().__init__({"strict": False})
        self.names, self.bitwise = names, bitwise

    def _print_And(self, expr: sp.Expr) -> str:
        return (" & " if self.bitwise else " && ").join(self._print(a) for a in expr.args)

    def _print_Or(self, expr: sp.Expr) -> str:
        return "(" + (" | " if self.bitwise else " || ").join(self._print(a) for a in expr.args) + ")"

    def _nested(self, op: str, args: tuple[sp.Expr, ...]) -> str:
        first, *rest = args
        if not rest:
            return self._print(first)
        a, b = self._print(first), self._nested(op, tuple(rest))
        return f"({a} {op} {b} ? {a} : {b})"  # not fmin/fmax: a library call, where the operands are never NaN

    def _print_Min(self, expr: sp.Expr) -> str:
        return self._nested("<", expr.args)

    def _print_Max(self, expr: sp.Expr) -> str:
        return self._nested(">", expr.args)

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        return self.names.get(expr, expr.name)

    def _print_Float(self, expr: sp.Float) -> str:
        return f"{float(expr)!r}"

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exponent = expr.as_base_exp()
        text = power_text(self.parenthesize(base, PRECEDENCE["Pow"]), exponent, square="{0}*{0}", root="sqrt({0})", atomic_square=False)
        if text is None:
            raise ValueError(f"the C target prints integer and half-integer powers only, got {expr}")
        return text.replace("1/", "1.0/", 1) if text.startswith(("1/", "(1/")) else text

    def _print_Piecewise(self, expr: sp.Piecewise) -> str:
        *branches, (last, condition) = expr.args
        if condition != sp.true:
            raise ValueError(f"a Piecewise needs an unconditional last branch: {expr}")
        text = self._print(last)
        for value, cond in reversed(branches):
            text = f"({self._print(cond)} ? {self._print(value)} : {text})"
        return text

    def _print_Relational(self, expr: sp.Expr) -> str:
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_ExponentScale(self, expr: sp.Expr) -> str:
        return f"exponent_scale({self._print(expr.args[0])})"

    def _print_Infinity(self, expr: sp.Expr) -> str:
        return "HUGE_VAL"


TYPE = """\
typedef struct {
  double hi, lo;
} dd;  // an unevaluated sum hi + lo (double-double)
"""

# name -> (definition, helpers it calls)
HELPERS = {
    "two_sum": (
        """\
static dd two_sum(const double a, const double b) {  // s = fl(a + b), s + e = a + b exactly (Knuth)
  const double s = a + b;
  const double v = s - a;
  const dd r = {s, (a - (s - v)) + (b - v)};
  return r;
}
""",
        (),
    ),
    "two_product": (
        """\
static dd two_product(const double a, const double b) {  // p = fl(a b), p + e = a b exactly (Dekker, Veltkamp's split)
  const double p = a * b;
  double c = SPLITTER * a;
  const double ah = c - (c - a);
  const double al = a - ah;
  c = SPLITTER * b;
  const double bh = c - (c - b);
  const double bl = b - bh;
  const dd r = {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
  return r;
}
""",
        (),
    ),
    "dd_add_d": (
        """\
static dd dd_add_d(const dd x, const double b) {  // the double-double x plus the double b
  const dd s = two_sum(x.hi, b);
  return two_sum(s.hi, s.lo + x.lo);
}
""",
        ("two_sum",),
    ),
    "dd_add": (
        """\
static dd dd_add(const dd x, const dd y) {  // the sum of the double-doubles x and y
  const dd s = two_sum(x.hi, y.hi);
  const dd t = two_sum(x.lo, y.lo);
  const dd u = two_sum(s.hi, s.lo + t.hi);
  return two_sum(u.hi, u.lo + t.lo);
}
""",
        ("two_sum",),
    ),
    "dd_mul_d": (
        """\
static dd dd_mul_d(const dd x, const double b) {  // the double-double x times the double b
  const dd p = two_product(x.hi, b);
  return two_sum(p.hi, p.lo + x.lo * b);
}
""",
        ("two_product", "two_sum"),
    ),
    "dd_mul": (
        """\
static dd dd_mul(const dd x, const dd y) {  // the product of the double-doubles x and y
  const dd p = two_product(x.hi, y.hi);
  return two_sum(p.hi, p.lo + (x.hi * y.lo + x.lo * y.hi));
}
""",
        ("two_product", "two_sum"),
    ),
    "dd_scale": (
        """\
static dd dd_scale(const dd x, const double c) {  // the double-double x times c, a power of two (exact)
  const dd r = {x.hi * c, x.lo * c};
  return r;
}
""",
        (),
    ),
}


def _helpers(module: CModule) -> list[str]:
    """The double-double helpers the module's programs call, callees first."""
    used: set[str] = set()
    for p in module.programs:
        for s in walk(p.specialised().steps):
            if isinstance(s, Compensated):
                used |= {op.helper for op in compensated.expand(s.value, "_")[0]}
    closure = set(used)
    for name in used:
        closure |= set(HELPERS[name][1])
    return [HELPERS[name][0] for name in HELPERS if name in closure]

SCALE_HELPER = """\
static double exponent_scale(const double x) {  // 2^-e for x = f 2^e, 1/2 <= |f| < 1: x times it is exact
  int e;
  (void)frexp(x, &e);
  return ldexp(1.0, -e);
}
"""


def _comment_block(text: str, indent: str = "") -> str:
    lines = text.strip().splitlines()
    return "\n".join([f"{indent}/**"] + [f"{indent} * {line}".rstrip() for line in lines] + [f"{indent} */"])


class _Body:
    def __init__(self, printer: _C, module: CModule, indent: str = "  ") -> None:
        self.printer, self.module, self.indent, self.lines, self.ops = printer, module, indent, [], 0
        self.declared: set[sp.Symbol] = set()

    def p(self, e: sp.Basic) -> str:
        return self.printer.doprint(e)

    def let(self, pairs: tuple[tuple[sp.Symbol, sp.Expr], ...], comment: str, prefix: str, const: bool = False) -> None:
        if comment:
            self.lines.append(f"{self.indent}// {comment}")
        for g, group in enumerate(groups(pairs)):
            temps, reduced = cse([v for _, v in group], prefix=f"{prefix}{g}_")
            self.ops += count_ops(temps, reduced)
            for t, v in temps:
                self.lines.append(f"{self.indent}const double {t} = {self.p(v)};")
            for (sym, _), value in zip(group, reduced):
                self.assign(sym, self.p(value), const)

    def assign(self, sym: sp.Symbol, value: str, const: bool = False) -> None:
        if sym in self.declared:
            self.lines.append(f"{self.indent}{sym.name} = {value};")
        else:
            self.lines.append(f"{self.indent}{'const double' if const else 'double'} {sym.name} = {value};")
            self.declared.add(sym)

    def compensated(self, step: Compensated) -> None:
        self.lines.append(f"{self.indent}// {step.comment} (compensated)")
        ops, result = compensated.expand(step.value, f"_dd_{step.symbol.name}_")
        self.ops += len(ops)
        for op in ops:
            args = ", ".join(a if isinstance(a, str) else self.p(sp.sympify(a)) for a in op.args)
            self.lines.append(f"{self.indent}const dd {op.target} = {op.helper}({args});")
        self.assign(step.symbol, f"{result[1]}.hi + {result[1]}.lo" if result[0] == "dd" else self.p(result[1]))


def _status_name(module: CModule, status: Status) -> str:
    return f"{module.prefix.upper()}_{status.name}"


def _parameters(module: CModule) -> dict[sp.Symbol, str]:
    return {p.symbol: f"{module.prefix.upper()}_{p.name}" for p in module.parameters}


def _signature(module: CModule, program: Program, name: str | None = None, static: bool = False) -> str:
    args = [f"const double {a.name}[{len(a.symbols)}]" if len(a.symbols) > 1 else f"double {a.name}" for a in program.inputs]
    args += [f"double {o.name}[{len(o.values)}]" for o in program.outputs]
    return f"{'static int ' if static else 'int '}{name or program.c_name}({', '.join(args)})"


def _batch_signature(program: Program) -> str:
    args = [f"const double *{a.name}" for a in program.inputs] + ["size_t n"] + [f"double *{o.name}" for o in program.outputs]
    return f"int {program.batch}({', '.join(args)})"


def _doc(module: CModule, program: Program) -> str:
    lines = [program.doc.strip(), "", "Args:"]
    lines += [f"    {a.name}: {a.doc}" for a in program.inputs]
    lines += ["", "Outputs:"] + [f"    {o.name}: {o.doc}" for o in program.outputs]
    checks = [f"{_status_name(module, s.status)} ({s.comment})" for s in program.steps if isinstance(s, Require)]
    lines += ["", f"Returns {module.prefix.upper()}_OK, or the status of the first failed check:"]
    lines += [f"    {c}" for c in checks]
    lines += ["The outputs are written only on success."]
    return "\n".join(lines)


def _batch_doc(module: CModule, program: Program) -> str:
    shapes = ", ".join(f"{a.name} ({len(a.symbols)} n)" for a in program.inputs) + ", " + ", ".join(f"{o.name} ({len(o.values)} n)" for o in program.outputs)
    return (
        f"{program.c_name} at n points, arrays of shape (n, k) row-major: {shapes}.\n"
        f"{program.batch_doc}\n\n"
        f"Returns {module.prefix.upper()}_OK, or the status of the first point that fails; the outputs of a point\n"
        "that fails are NaN, those of every other point are written."
    )


def render_function(module: CModule, program: Program) -> str:
    """The definition of one program (and of its batched form)."""
    program = program.specialised()
    printer = _C(_parameters(module))
    needed = live(program)
    body = _Body(printer, module)
    out = [f"// {program.doc.strip().splitlines()[0]}"]
    inner = program.c_name if not program.batch else program.c_name + "_point"
    out.append(_signature(module, program, inner, static=bool(program.batch)) + " {")
    lines = []
    lines.append("  // Input arrays")
    refined = {t for s in walk(program.steps) if isinstance(s, Refine) for b in s.body for t in ([k for k, _ in b.pairs] if isinstance(b, Let) else [b.symbol])}
    for a in program.inputs:
        for k, s in enumerate(a.symbols):
            if s in needed and len(a.symbols) > 1:
                lines.append(f"  {'double' if s in refined else 'const double'} {s.name} = {a.name}[{k}];")
                body.declared.add(s)
    for step_index, step in enumerate(program.steps):
        if isinstance(step, Let):
            pairs = live_pairs(step, needed)
            if pairs:
                body.lines.append("")
                body.let(pairs, step.comment, f"_t{step_index}_")
        elif isinstance(step, Compensated):
            if step.symbol in needed:
                body.lines.append("")
                body.compensated(step)
        elif isinstance(step, Require):
            body.lines.append("")
            body.lines.append(f"  // {step.comment}")
            body.lines.append(f"  if (!({printer.doprint(step.condition)})) {{")
            body.lines.append(f"    return {_status_name(module, step.status)};")
            body.lines.append("  }")
            body.ops += int(sp.count_ops(step.condition))
        else:
            kept = live_body(step, needed)
            if not kept:
                continue
            body.lines.append("")
            body.lines.append(f"  // {step.comment}")
            body.lines.append(f"  if ({printer.doprint(step.condition)}) {{")
            inner_body = _Body(printer, module, "    ")
            inner_body.declared = set(body.declared)  # names declared inside the block stay local to it
            for j, (b, pairs) in enumerate(kept):
                if isinstance(b, Let):
                    inner_body.let(pairs, b.comment, f"_r{step_index}_{j}_")
                else:
                    inner_body.compensated(b)
            body.lines += inner_body.lines
            body.ops += inner_body.ops
            body.lines.append("  }")
    temps, reduced = cse([v for o in program.outputs for v in o.values], prefix="_o")
    ops = body.ops + count_ops(temps, reduced)
    out.append(f"  // Total ops: {ops}")
    out.append("")
    out += lines
    out += body.lines
    out.append("")
    out.append("  // Output terms")
    for t, v in temps:
        out.append(f"  const double {t} = {printer.doprint(v)};")
    k = 0
    for o in program.outputs:
        for i in range(len(o.values)):
            out.append(f"  {o.name}[{i}] = {printer.doprint(reduced[k])};")
            k += 1
    out.append(f"  return {module.prefix.upper()}_OK;")
    out.append("}")
    if program.batch:
        args = ", ".join([a.name for a in program.inputs] + [o.name for o in program.outputs])
        out.append("")
        out.append(f"// {program.doc.strip().splitlines()[0]}")
        out.append(_signature(module, program) + " {")
        out.append(f"  return {inner}({args});")
        out.append("}")
        out.append("")
        out += _render_batch(module, program, inner, needed)
    return "\n".join(out) + "\n"


def _render_batch(module: CModule, program: Program, inner: str, needed: set[sp.Symbol]) -> list[str]:
    """The batched form: every point by the program without its branches (a loop compilers vectorise), the points
    that fail a check or need a refinement marked NaN; then those points again by the single-point function, which
    gives them the same doubles the single-point function gives (and their statuses)."""
    ok_name = module.prefix.upper() + "_OK"
    printer = _C(_parameters(module), bitwise=True)
    body = _Body(printer, module, "    ")
    lines = [f"// {program.c_name} at n points", _batch_signature(program) + " {"]
    lines.append("  // every point by the form without branches: the points that need a check's outcome or a refinement marked NaN")
    lines.append("  for (size_t i = 0; i < n; i++) {")
    for a in program.inputs:
        for k, s in enumerate(a.symbols):
            if s in needed:
                lines.append(f"    const double {s.name} = {a.name}[{len(a.symbols)} * i + {k}];")
    conditions = []
    for step_index, step in enumerate(program.steps):
        if isinstance(step, Let):
            pairs = live_pairs(step, needed)
            if pairs:
                body.let(pairs, step.comment, f"_t{step_index}_", const=True)
        elif isinstance(step, Compensated):
            if step.symbol in needed:
                body.compensated(step)
        elif isinstance(step, Require):
            conditions.append(f"({printer.doprint(step.condition)})")
        elif live_body(step, needed):
            conditions.append(f"!({printer.doprint(step.condition)})")
    lines += body.lines
    lines.append(f"    const double fast = ({' & '.join(conditions)}) ? 1.0 : 0.0;  // a double: vectorises with the doubles")
    temps, reduced = cse([v for o in program.outputs for v in o.values], prefix="_o")
    for t, v in temps:
        lines.append(f"    const double {t} = {printer.doprint(v)};")
    k = 0
    for o in program.outputs:
        for i in range(len(o.values)):
            lines.append(f"    {o.name}[{len(o.values)} * i + {i}] = fast != 0.0 ? {printer.doprint(reduced[k])} : (double)NAN;")
            k += 1
    lines.append("  }")
    first = program.outputs[0]
    lines.append("  // the marked points by the single-point function")
    lines.append(f"  int first = {ok_name};")
    lines.append("  for (size_t i = 0; i < n; i++) {")
    lines.append(f"    if (isnan({first.name}[{len(first.values)} * i])) {{")
    call = ", ".join([f"{a.name} + {len(a.symbols)} * i" for a in program.inputs] + [f"{o.name} + {len(o.values)} * i" for o in program.outputs])
    lines.append(f"      const int status = {inner}({call});")
    lines.append(f"      if (status != {ok_name}) {{")
    for o in program.outputs:
        for i in range(len(o.values)):
            lines.append(f"        {o.name}[{len(o.values)} * i + {i}] = (double)NAN;")
    lines.append(f"        if (first == {ok_name}) {{")
    lines.append("          first = status;")
    lines.append("        }")
    lines.append("      }")
    lines.append("    }")
    lines.append("  }")
    lines.append("  return first;")
    lines.append("}")
    return lines


def render_header(module: CModule) -> str:
    guard = f"{module.prefix.upper()}_H"
    parts = [header(module.source, sp.__version__, "//"), _comment_block(module.doc), "", f"#ifndef {guard}", f"#define {guard}", "", "#include <stddef.h>", ""]
    parts += ["#ifdef __cplusplus", 'extern "C" {', "#endif", ""]
    parts.append("// Status codes: 0 on success, else what failed")
    parts.append(f"#define {module.prefix.upper()}_OK 0  // success")
    for s in module.statuses:
        parts.append(f"#define {_status_name(module, s)} {s.code}  // {s.doc}")
    parts.append("")
    printer = _C({})
    for p in module.parameters:
        parts.append(f"// {p.doc}")
        parts.append(f"#define {module.prefix.upper()}_{p.name} {printer.doprint(p.value)}")
        parts.append("")
    for program in module.programs:
        program = program.specialised()
        parts.append(_comment_block(_doc(module, program)))
        parts.append(_signature(module, program) + ";")
        parts.append("")
        if program.batch:
            parts.append(_comment_block(_batch_doc(module, program)))
            parts.append(_batch_signature(program) + ";")
            parts.append("")
    parts.append('// A sentence describing a status code ("unknown status" for any other value).')
    parts.append(f"const char *{module.prefix}_status_message(int status);")
    parts += ["", "#ifdef __cplusplus", "}", "#endif", "", f"#endif  // {guard}", ""]
    return "\n".join(parts)


def render_source(module: CModule) -> str:
    summary = f"{module.doc.strip().splitlines()[0]}\nThe documentation of each function is in {module.name}.h."
    parts = [header(module.source, sp.__version__, "//"), _comment_block(summary), ""]
    parts += [f'#include "{module.name}.h"', "", "#include <math.h>", ""]
    uses_dd = any(isinstance(s, Compensated) for p in module.programs for s in walk(p.steps))
    uses_scale = any("ExponentScale" in sp.srepr(e) for p in module.programs for e in _all_expressions(p))
    if uses_dd:
        parts.append(f"static const double SPLITTER = {compensated.SPLITTER!r};  // 2^27 + 1: Veltkamp's split into 26-bit halves")
        parts.append("")
        parts.append(TYPE)
        parts += _helpers(module)
    if uses_scale:
        parts.append(SCALE_HELPER)
    for program in module.programs:
        parts.append(render_function(module, program))
    parts.append(f"const char *{module.prefix}_status_message(const int status) {{")
    parts.append("  switch (status) {")
    parts.append(f"    case {module.prefix.upper()}_OK:")
    parts.append('      return "success";')
    for s in module.statuses:
        parts.append(f"    case {_status_name(module, s)}:")
        parts.append(f'      return "{s.doc}";')
    parts.append("    default:")
    parts.append('      return "unknown status";')
    parts.append("  }")
    parts.append("}")
    return "\n".join(parts) + "\n"


def render_example(module: CModule) -> str:
    parts = [header(module.source, sp.__version__, "//"), _comment_block(module.example_doc), ""]
    parts += ["#include <math.h>", "#include <stdio.h>", "", f'#include "{module.name}.h"', ""]
    parts.append(module.example.strip("\n"))
    return "\n".join(parts) + "\n"


def render(module: CModule) -> dict[str, str]:
    """File name -> contents: the header, the source and the example."""
    return {f"{module.name}.h": render_header(module), f"{module.name}.c": render_source(module), "example.c": render_example(module)}



def _all_expressions(program: Program) -> list[sp.Basic]:
    out: list[sp.Basic] = [v for o in program.outputs for v in o.values]
    for s in walk(program.steps):
        if isinstance(s, Let):
            out += [v for _, v in s.pairs]
        elif isinstance(s, Compensated):
            out.append(s.value)
        else:
            out.append(s.condition)
    return out
