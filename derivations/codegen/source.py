"""What the printers print: functions of expressions, and programs of checked steps.

A `Function` is one expression, a tuple of them or a matrix, of named arguments. A `Program`
is what a controller calls: input arrays, a sequence of steps (named quantities, requirements
that stop with a status, refinements taken where a condition holds, compensated evaluations)
and output arrays. The helpers here are shared by every target: common-subexpression
elimination, the operation count, and the liveness of a program's quantities.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

import sympy as sp

Output = sp.Expr | tuple[sp.Expr, ...] | sp.MatrixBase


@dataclass(frozen=True)
class Function:
    """A function to generate: `name(args) -> outputs`, documented by `doc`.

    `args_doc` holds one line per argument and `returns` the meaning of the result (the
    docstring's Args and Returns sections; omitted when empty). `where` defines named
    intermediate quantities, in order, that the outputs may use: they are printed as such,
    so that an expression stays a polynomial in a quantity instead of being expanded in the
    arguments.
    """

    name: str
    args: tuple[sp.Symbol, ...]
    outputs: Output
    doc: str
    arg_names: tuple[str, ...] = ()  # names in the generated signature (default: symbol names)
    args_doc: tuple[str, ...] = ()
    returns: str = ""
    where: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()


@dataclass(frozen=True)
class Parameter:
    """A named number shared by every target (a tolerance, a domain bound)."""

    symbol: sp.Symbol
    value: sp.Expr
    doc: str

    @property
    def name(self) -> str:
        return self.symbol.name


@dataclass(frozen=True)
class Status:
    """A return code of the programs: 0 for success, else what failed."""

    name: str
    code: int
    doc: str


@dataclass(frozen=True)
class Arg:
    """An input (or output) of a program: one symbol is a scalar, several an array of that length."""

    name: str
    symbols: tuple[sp.Symbol, ...]
    doc: str


@dataclass(frozen=True)
class Out:
    """An output array of a program: its entries (named `names` in Python) as expressions."""

    name: str
    values: tuple[sp.Expr, ...]
    names: tuple[str, ...]
    doc: str


@dataclass(frozen=True)
class Let:
    """Named quantities, in order (each may use the previous ones), printed with their names."""

    pairs: tuple[tuple[sp.Symbol, sp.Expr], ...]
    comment: str = ""


@dataclass(frozen=True)
class Require:
    """Stop with `status` unless `condition` holds (NaN fails every requirement)."""

    condition: sp.Basic
    status: Status
    comment: str


@dataclass(frozen=True)
class Compensated:
    """`symbol` = `value`, a polynomial with integer coefficients in exact doubles, evaluated in
    double-double arithmetic (error-free products and sums) and rounded once: correct to a few
    units in the last place of the result, whatever the cancellation among its terms."""

    symbol: sp.Symbol
    value: sp.Expr
    comment: str


@dataclass(frozen=True)
class Refine:
    """Where `condition` holds, recompute quantities already defined by the steps of `body`
    (a more accurate or more expensive form, needed at few points)."""

    condition: sp.Basic
    body: tuple[Let | Compensated, ...]
    comment: str
    guard: bool = False  # part of the checks (a rescaling of extreme input): left out of an unchecked kernel


Step = Let | Require | Compensated | Refine


@dataclass(frozen=True)
class Program:
    """A checked computation: a numpy function returning the outputs and a status per point, and a
    C function returning a status code (0 on success) that writes its outputs only on success.

    `fixed` gives arguments a value in the C target (its functions take fewer arguments); `batch`
    names a C form over n points, arrays of shape (n, k).
    """

    name: str
    c_name: str
    doc: str
    inputs: tuple[Arg, ...]
    outputs: tuple[Out, ...]
    steps: tuple[Step, ...]
    fixed: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()
    batch: str = ""
    batch_doc: str = ""
    kernel: str = ""  # numpy name of an unchecked form: no requirement, no status, no guard refinement

    def unchecked(self) -> Program:
        """The program without its checks: the requirements and the guard refinements left out."""
        steps = tuple(s for s in self.steps if not isinstance(s, Require) and not (isinstance(s, Refine) and s.guard))
        return Program(self.kernel, self.c_name, self.doc, self.inputs, self.outputs, steps, self.fixed)

    def specialised(self) -> Program:
        """The program with the `fixed` arguments replaced by their values (the C target's form)."""
        if not self.fixed:
            return self
        values = dict(self.fixed)

        def sub(e: sp.Basic) -> sp.Basic:
            return e.xreplace(values)

        def step(s: Step) -> Step:
            if isinstance(s, Let):
                return Let(tuple((k, sub(v)) for k, v in s.pairs), s.comment)
            if isinstance(s, Require):
                return Require(sub(s.condition), s.status, s.comment)
            if isinstance(s, Compensated):
                return Compensated(s.symbol, sub(s.value), s.comment)
            return Refine(sub(s.condition), tuple(step(b) for b in s.body), s.comment, s.guard)  # type: ignore[misc]

        inputs = tuple(a for a in self.inputs if not set(a.symbols) <= set(values))
        outputs = tuple(Out(o.name, tuple(sub(v) for v in o.values), o.names, o.doc) for o in self.outputs)
        return Program(self.name, self.c_name, self.doc, inputs, outputs, tuple(step(s) for s in self.steps), (), self.batch, self.batch_doc, self.kernel)

    def statuses(self) -> list[Status]:
        """The statuses the program can return, in the order of its requirements."""
        found: list[Status] = []
        for s in self.steps:
            if isinstance(s, Require) and s.status not in found:
                found.append(s.status)
        return found


@dataclass(frozen=True)
class Module:
    """One file of generated/: its functions and programs and, optionally, literal constants."""

    name: str
    source: str  # the derivation module it comes from
    doc: str
    functions: tuple[Function, ...] = ()
    constants: tuple[tuple[str, str, str], ...] = field(default=())  # (name, value, comment)
    backend: str = "numpy"  # or "mpmath", or "arb"
    parameters: tuple[Parameter, ...] = ()
    statuses: tuple[Status, ...] = ()
    programs: tuple[Program, ...] = ()
    imports: tuple[tuple[str, tuple[str, ...]], ...] = ()  # (module of generated/, names) imported relatively


# --- shared by the printers -------------------------------------------------------------------


def cse(exprs: Iterable[sp.Expr], prefix: str = "_x") -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """Common subexpressions of `exprs`, then every non-atomic base of an integer or half-integer power
    made a temporary too (so that a C target multiplies a name, never an expression, by itself)."""
    temps, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols(prefix), optimizations="basic", order="canonical")
    names = sp.numbered_symbols(prefix, start=len(temps))
    out: list[tuple[sp.Symbol, sp.Expr]] = []
    memo: dict[sp.Expr, sp.Symbol] = {value: sym for sym, value in temps}

    def named(base: sp.Expr) -> sp.Symbol:
        if base not in memo:
            memo[base] = next(names)
            out.append((memo[base], base))
        return memo[base]

    def promote(p: sp.Pow) -> sp.Expr:
        """b**n for |n| >= 4 as (b**2)**(n/2) (times b), b**2 a temporary; a non-atomic base made a temporary."""
        base, exponent = p.as_base_exp()
        if not _named_base(exponent):
            return p
        if not base.is_Atom:
            base = named(base)
        whole = int(exponent) if exponent.q == 1 else int(exponent - sp.sign(exponent) / 2)
        if abs(whole) == 3 and base**2 in memo:  # b**3 = (b**2) b with b**2 already a temporary
            return sp.Pow(memo[base**2] * base, sp.sign(exponent)) * sp.Pow(base, exponent - whole)
        if abs(whole) < 4:
            return sp.Pow(base, exponent)
        square = named(base**2)
        rest = exponent - 2 * (whole // 2 if whole > 0 else -(-whole // 2))
        return promote(sp.Pow(square, sp.Integer(whole // 2 if whole > 0 else -(-whole // 2)))) * sp.Pow(base, rest)

    def merge(m: sp.Mul) -> sp.Expr:
        """a**n b**-n -> (a/b)**n, the ratio a temporary: one power instead of two (and a division)."""
        by_power: dict[sp.Integer, list[sp.Expr]] = {}
        rest = []
        for f in sp.Mul.make_args(m):
            base, exponent = f.as_base_exp()
            if exponent.is_Integer and abs(exponent) >= 2:
                by_power.setdefault(abs(exponent), []).append(base ** sp.sign(exponent))
            else:
                rest.append(f)
        if all(len(v) < 2 for v in by_power.values()):
            return m
        for n, group in by_power.items():
            rest.append(sp.Pow(named(sp.Mul(*group)), n) if len(group) > 1 else group[0] ** n)
        return sp.Mul(*rest)

    def bases(e: sp.Expr) -> sp.Expr:
        return e.replace(lambda n: n.is_Pow, promote).replace(lambda n: n.is_Mul, merge)

    for sym, value in temps:
        value = bases(value)
        out.append((sym, value))
    reduced = [bases(e) for e in reduced]
    return _ordered(out), reduced


def _named_base(exponent: sp.Expr) -> bool:
    """Whether a power with this exponent is printed as products (its base then needs a name)."""
    if not exponent.is_Rational:
        return False
    if exponent.q == 1:
        return bool(abs(exponent) >= 2)
    return exponent.q == 2 and bool(abs(exponent) >= sp.Rational(3, 2))


def _ordered(temps: list[tuple[sp.Symbol, sp.Expr]]) -> list[tuple[sp.Symbol, sp.Expr]]:
    """Temporaries in an order where each is defined before it is used."""
    defined: set[sp.Symbol] = set()
    pending = list(temps)
    names = {s for s, _ in temps}
    ordered = []
    while pending:
        for i, (sym, value) in enumerate(pending):
            if (value.free_symbols & names) <= defined:
                ordered.append(pending.pop(i))
                defined.add(sym)
                break
        else:  # pragma: no cover - cse output is acyclic
            raise ValueError("cyclic temporaries")
    return ordered


def count_ops(temps: Iterable[tuple[sp.Symbol, sp.Expr]], exprs: Iterable[sp.Basic]) -> int:
    """Arithmetic operations of the printed code (sympy.count_ops of every temporary and output)."""
    return int(sum(sp.count_ops(v) for _, v in temps) + sum(sp.count_ops(e) for e in exprs))


def flat_outputs(outputs: Output) -> list[sp.Expr]:
    if isinstance(outputs, sp.MatrixBase):
        return list(outputs)
    if isinstance(outputs, tuple):
        return list(outputs)
    return [outputs]


def walk(steps: Iterable[Step]) -> Iterator[Step]:
    """Every step, the bodies of refinements included."""
    for s in steps:
        yield s
        if isinstance(s, Refine):
            yield from s.body


def live(program: Program) -> set[sp.Symbol]:
    """The named quantities a program's outputs, requirements or refinements need (the others are not printed)."""
    needed: set[sp.Symbol] = set()
    for o in program.outputs:
        for v in o.values:
            needed |= v.free_symbols
    for s in reversed(program.steps):
        if isinstance(s, Require):
            needed |= s.condition.free_symbols
        elif isinstance(s, Refine):
            targets = _targets(s.body)
            if targets & needed:
                needed |= s.condition.free_symbols
                for b in reversed(s.body):
                    needed |= _uses(b, needed)
        else:
            needed |= _uses(s, needed)
    return needed


def _targets(steps: Iterable[Step]) -> set[sp.Symbol]:
    found: set[sp.Symbol] = set()
    for s in steps:
        if isinstance(s, Let):
            found |= {k for k, _ in s.pairs}
        elif isinstance(s, Compensated):
            found.add(s.symbol)
    return found


def _uses(step: Step, needed: set[sp.Symbol]) -> set[sp.Symbol]:
    """Symbols a Let or Compensated step needs to produce its needed targets."""
    uses: set[sp.Symbol] = set()
    if isinstance(step, Let):
        wanted = set(needed)
        for k, v in reversed(step.pairs):
            if k in wanted:
                uses |= v.free_symbols
                wanted |= v.free_symbols
    elif isinstance(step, Compensated) and step.symbol in needed:
        uses |= step.value.free_symbols
    return uses


def live_pairs(step: Let, needed: set[sp.Symbol]) -> tuple[tuple[sp.Symbol, sp.Expr], ...]:
    """The pairs of a Let that something needs (directly or through a later pair of the same Let)."""
    wanted = set(needed)
    keep = []
    for k, v in reversed(step.pairs):
        if k in wanted:
            keep.append((k, v))
            wanted |= v.free_symbols
    return tuple(reversed(keep))


def groups(pairs: tuple[tuple[sp.Symbol, sp.Expr], ...]) -> list[list[tuple[sp.Symbol, sp.Expr]]]:
    """Consecutive pairs of a Let cut where a value uses a name of its own group: each group's common
    subexpressions can be eliminated jointly."""
    out: list[list[tuple[sp.Symbol, sp.Expr]]] = []
    names: set[sp.Symbol] = set()
    for k, v in pairs:
        if not out or v.free_symbols & names:
            out.append([])
            names = set()
        out[-1].append((k, v))
        names.add(k)
    return out


class ExponentScale(sp.Function):
    """2^-e where x = f 2^e with 1/2 <= |f| < 1 (C's frexp): x times it lies in [1/2, 1) and any
    double times it is exact, barring underflow."""

    nargs = 1


def live_body(refine: Refine, needed: set[sp.Symbol]) -> list[tuple[Let | Compensated, tuple[tuple[sp.Symbol, sp.Expr], ...]]]:
    """The steps of a refinement that produce what `needed` (after it) uses, each with its live pairs
    (a Compensated step has none: it is kept whole or dropped)."""
    wanted = set(needed)
    kept: list[tuple[Let | Compensated, tuple[tuple[sp.Symbol, sp.Expr], ...]]] = []
    for step in reversed(refine.body):
        if isinstance(step, Let):
            pairs = live_pairs(step, wanted)
            if pairs:
                kept.append((step, pairs))
                wanted |= {s for _, v in pairs for s in v.free_symbols}
        elif step.symbol in wanted:
            kept.append((step, ()))
            wanted |= step.value.free_symbols
    return list(reversed(kept))


def assigned(steps: Iterable[Step]) -> set[sp.Symbol]:
    """The names the (top-level) steps assign."""
    return _targets(s for s in steps if not isinstance(s, (Require, Refine)))


