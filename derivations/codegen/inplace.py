"""numpy programs in place: every array operation a ufunc call writing into a row of one scratch array.

Printed as expressions, a program allocates a new array for every operation (some 300 for the
transmission factors), and the allocator hands arrays of a chunk's size back to the system and maps
them again, page by page: a third of the time went there. `rewrite` turns the printed statements into
ufunc calls writing (`out=`) into rows of a scratch array `work` that a caller allocates once and passes
to every chunk. A row is taken for each named quantity and for each temporary of an expression and
given back where the quantity dies (the `del` lines of `python.free_dead`) or the expression is done;
the last row given back is the next one taken, so that the working set stays small and in cache.
Flags (comparisons) take rows of a small boolean array allocated per call.

The operations and their order are the printed ones (Python's order, which is C's): the same doubles.
Three rewritings are exact in IEEE arithmetic, signed zeros included, and each saves an operation: a
negation carried through a product or a quotient (-a*b is -(a*b)) and a square, a negation absorbed by a
sum (-a + b is b - a, a + -b is a - b, a - -b is a + b), and 1.0*(a < b) as the comparison written into a
float row. Statements with a block (an `if`, a refinement on a subset of the points) stay as printed.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass, field

BINARY = {ast.Add: "add", ast.Sub: "subtract", ast.Mult: "multiply", ast.Div: "divide", ast.BitAnd: "logical_and", ast.BitOr: "logical_or"}
COMPARE = {ast.Lt: "less", ast.LtE: "less_equal", ast.Gt: "greater", ast.GtE: "greater_equal", ast.Eq: "equal", ast.NotEq: "not_equal"}
CALLS = {
    "abs": "absolute",
    "numpy.sqrt": "sqrt",
    "numpy.maximum": "maximum",
    "numpy.minimum": "minimum",
    "numpy.logical_not": "logical_not",
    "numpy.positive": "positive",
}
FLOAT, FLAG = "_w", "_b"


@dataclass
class Pool:
    """Rows of one kind: the free ones (the last given back is the next taken) and how many were ever needed."""

    prefix: str
    free: list[str] = field(default_factory=list)
    size: int = 0

    def take(self) -> str:
        if self.free:
            return self.free.pop()
        self.size += 1
        return f"{self.prefix}{self.size - 1}"

    def give(self, row: str) -> None:
        self.free.append(row)


@dataclass(frozen=True)
class Rewritten:
    lines: list[str]
    rows: int  # float rows of `work`
    flags: int  # boolean rows


def rewrite(lines: list[str], arrays: set[str], indent: str) -> Rewritten:
    """The statements of `lines` (at `indent`, with their `del` lines) as ufunc calls into rows; `arrays` names the
    inputs (arrays or scalars: both broadcast)."""
    writer = _Writer(arrays, indent)
    for block in _statements(lines, indent):
        writer.statement(block)
    return Rewritten(writer.out, writer.pools[FLOAT].size, writer.pools[FLAG].size)


def _statements(lines: list[str], indent: str) -> list[list[str]]:
    """A statement is a line at `indent` with the deeper lines after it (an `if` and its block); a comment stands alone."""
    out: list[list[str]] = []
    for line in lines:
        if out and line.startswith(indent + " ") and not out[-1][0].strip().startswith("#"):
            out[-1].append(line)
        else:
            out.append([line])
    return out


def _kind(node: ast.AST) -> str:
    if isinstance(node, ast.Compare) or isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Invert):
        return FLAG
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.BitAnd, ast.BitOr)):
        return FLAG
    if isinstance(node, ast.Call) and ast.unparse(node.func) == "numpy.logical_not":
        return FLAG
    return FLOAT


def _is_indicator(node: ast.AST) -> bool:
    """1.0*(a < b): a flag as a float."""
    return (
        isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult) and isinstance(node.left, ast.Constant)
        and type(node.left.value) is float and node.left.value == 1.0 and isinstance(node.right, ast.Compare)
    )


class _Writer:
    def __init__(self, arrays: set[str], indent: str) -> None:
        self.arrays = set(arrays)  # names that hold arrays: the inputs, then every array assigned
        self.row: dict[str, str] = {}  # name -> the row it is bound to
        self.pools = {FLOAT: Pool(FLOAT), FLAG: Pool(FLAG)}
        self.unbound: dict[str, str] = {}  # the statement's name -> its row, until the first call writes it
        self.indent = indent
        self.out: list[str] = []

    def is_array(self, node: ast.AST) -> bool:
        return any(isinstance(n, ast.Name) and n.id in self.arrays for n in ast.walk(node))

    def computable(self, node: ast.AST) -> bool:
        """An array operation printed as ufunc calls (anything else is evaluated as printed: a name, a number, a call)."""
        if not self.is_array(node):
            return False
        if isinstance(node, ast.BinOp):
            return type(node.op) in BINARY or isinstance(node.op, ast.Pow) and isinstance(node.right, ast.Constant) and node.right.value == 2
        if isinstance(node, ast.UnaryOp):  # of an operation or an array's name (-f(x)[1] stays as printed)
            inner = node.operand
            return isinstance(node.op, (ast.USub, ast.Invert)) and (self.computable(inner) or isinstance(inner, ast.Name))
        if isinstance(node, ast.Compare):
            return len(node.ops) == 1 and type(node.ops[0]) in COMPARE
        if isinstance(node, ast.Call):
            return ast.unparse(node.func) in CALLS and not node.keywords and len(node.args) in (1, 2)
        return False

    def kind_of(self, target: str) -> str:
        row = self.unbound.get(target) or self.row.get(target) or target
        return row[:2]

    # --- calls ------------------------------------------------------------------------------

    def call(self, function: str, args: list[str], target: str) -> None:
        if target in self.unbound:
            self.out.append(f"{self.indent}{target} = numpy.{function}({', '.join(args)}, out={self.unbound.pop(target)})")
        else:
            self.out.append(f"{self.indent}numpy.{function}({', '.join(args)}, out={target})")

    def settle(self, text: str, negated: bool, target: str, temps: list[str]) -> str:
        """`text` with its pending negation applied: in place in a row of this expression, else into a new one."""
        if not negated:
            return text
        if text != target and text not in temps:  # a name or a number: not to be overwritten
            row = self.pools[FLOAT].take()
            temps.append(row)
            self.call("negative", [text], row)
            return row
        self.call("negative", [text], text)
        return text

    def temporary(self, node: ast.AST, temps: list[str]) -> tuple[str, bool]:
        """(text, negated) of an operand: as printed, or computed into a new temporary row (kept in `temps`)."""
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and self.computable(node):
            text, negated = self.temporary(node.operand, temps)
            return text, not negated
        if not self.computable(node):
            return self.text(node, temps), False
        row = self.pools[_kind(node)].take()
        temps.append(row)
        return row, self.into(node, row)

    def operand(self, node: ast.AST, target: str, temps: list[str]) -> tuple[str, bool]:
        """(text, negated) of an operand, computed into `target` itself when it is computable and of the target's kind."""
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and self.computable(node):
            text, negated = self.operand(node.operand, target, temps)
            return text, not negated
        if self.computable(node) and _kind(node) == self.kind_of(target):
            return target, self._into(node, target, temps)
        return self.temporary(node, temps)

    def text(self, node: ast.AST, temps: list[str]) -> str:
        """An operand as printed, the array expressions among a call's arguments computed first (their rows in `temps`)."""
        if isinstance(node, ast.Call) and self.is_array(node) and not self.computable(node):
            args = []
            for a in node.args:
                text, negated = self.temporary(a, temps)
                args.append(self.settle(text, negated, "", temps))
            keywords = [f"{k.arg}={ast.unparse(k.value)}" for k in node.keywords]
            return f"{ast.unparse(node.func)}({', '.join(args + keywords)})"
        return ast.unparse(node)

    def release(self, temps: list[str]) -> None:
        for row in reversed(temps):
            self.pools[row[:2]].give(row)

    def into(self, node: ast.AST, target: str) -> bool:
        """Compute `node` into `target` (a row, or the statement's name); True when it holds the value's negation."""
        temps: list[str] = []
        negated = self._into(node, target, temps)
        self.release(temps)
        return negated

    def _into(self, node: ast.AST, target: str, temps: list[str]) -> bool:
        if _is_indicator(node):
            compare: ast.Compare = node.right  # type: ignore[attr-defined]
            a, b = (self.settle(*self.temporary(n, temps), target, temps) for n in (compare.left, compare.comparators[0]))
            self.call(COMPARE[type(compare.ops[0])], [a, b], target)
            return False
        if isinstance(node, ast.UnaryOp):
            text, negated = self.operand(node.operand, target, temps)
            if isinstance(node.op, ast.Invert):
                self.call("logical_not", [self.settle(text, negated, target, temps)], target)
                return False
            if text != target:  # -a of a name: one negation
                self.call("negative" if not negated else "positive", [text], target)
                return False
            return not negated
        if isinstance(node, ast.Call) and len(node.args) == 1:
            function = CALLS[ast.unparse(node.func)]
            text, negated = self.operand(node.args[0], target, temps)
            self.call(function, [text if function == "absolute" else self.settle(text, negated, target, temps)], target)  # |-a| = |a|
            return False
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            text, _ = self.operand(node.left, target, temps)  # (-a)**2 = a**2
            self.call("square", [text], target)
            return False
        if isinstance(node, ast.BinOp):
            left, right, op = node.left, node.right, BINARY[type(node.op)]
        elif isinstance(node, ast.Compare):
            left, right, op = node.left, node.comparators[0], COMPARE[type(node.ops[0])]
        else:
            left, right, op = node.args[0], node.args[1], CALLS[ast.unparse(node.func)]  # type: ignore[attr-defined]
        if self.computable(right) and _kind(right) == self.kind_of(target) and not (self.computable(left) and _kind(left) == self.kind_of(target)):
            b, nb = self.operand(right, target, temps)  # the right one into the target, the left one as printed
            a, na = self.temporary(left, temps)
        else:
            a, na = self.operand(left, target, temps)
            b, nb = self.temporary(right, temps)
        if op in ("multiply", "divide"):
            self.call(op, [a, b], target)
            return na != nb
        if op in ("add", "subtract") and (na or nb):
            nb = nb != (op == "subtract")  # a - b = a + (-b)
            if na and nb:  # -a + -b: no exact rewriting (the sign of an exact zero), the negation applied
                self.call("subtract", [self.settle(a, True, target, temps), b], target)
            elif na or nb:
                self.call("subtract", [b, a] if na else [a, b], target)  # -a + b = b - a
            else:
                self.call("add", [a, b], target)  # a - -b = a + b
            return False
        self.call(op, [self.settle(a, na, target, temps), self.settle(b, nb, target, temps)], target)
        return False

    # --- statements -------------------------------------------------------------------------

    def statement(self, block: list[str]) -> None:
        head = block[0].strip()
        if head.startswith("#") or len(block) > 1 or not head:
            self.out += block
            return
        tree = ast.parse(head).body[0]
        if isinstance(tree, ast.Delete):
            for t in tree.targets:
                self.forget(t.id)  # type: ignore[attr-defined]
            return
        if not (isinstance(tree, ast.Assign) and len(tree.targets) == 1 and isinstance(tree.targets[0], ast.Name)):
            self.out.append(block[0])
            return
        name, value = tree.targets[0].id, tree.value
        if isinstance(value, ast.Name) and value.id in self.row:  # another name for a row: it lives while either does
            self.forget(name)
            self.row[name] = self.row[value.id]
            self.arrays.add(name)
            self.out.append(block[0])
        elif self.computable(value):
            if any(isinstance(n, ast.Name) and n.id == name for n in ast.walk(value)):  # name = f(name): a new row, then the name
                row = self.pools[_kind(value)].take()
                self.settle(row, self.into(value, row), row, [])
                self.forget(name)
                self.out.append(f"{self.indent}{name} = {row}")
            else:
                self.forget(name)
                row = self.pools[_kind(value)].take()
                self.unbound[name] = row
                self.row[name] = row
                self.settle(name, self.into(value, name), name, [])
            self.row[name] = row
            self.arrays.add(name)
        else:
            temps: list[str] = []
            text = self.text(value, temps)
            self.forget(name)
            self.out.append(f"{self.indent}{name} = {text}")
            self.release(temps)
            if self.is_array(value):
                self.arrays.add(name)

    def forget(self, name: str) -> None:
        """`name` is dead or bound anew: its row goes back unless another name holds it."""
        row = self.row.pop(name, None)
        if row is not None and row not in self.row.values():
            self.pools[row[:2]].give(row)
