"""The certification engine against a peer: Codac's interval set inversion (SIVIA) on the same problems (not a test).

    python benchmarks/certify_vs_codac.py [--json] [--only 1|2|3] [--budget SECONDS] [--depth N]

Needs the extra `peer` (`pip install -e ".[peer]"`: Codac; SymPy and python-flint come with `test`). Without
Codac it says so on stderr and runs this project's side only.

The problems (L = 1):

1. Singularity-freeness of a joint box W_rho = [rho_min, rho_max]^3 of the prototype (Section 6, mu = 1/2):
   strategy 2's, which is regular, and strategy 1's without its software limit, which holds a singular point
   (rho_max > sqrt(3/2)). Ours: `certify.certify_singularity_free`. Codac: SIVIA of {rho : margin(rho) > 0},
   margin the assembly margin (B^2 - 4AC)/B^2 of eq. (4) (`derivations.kinematics.existence_margin`).
2. Proposition 1 at a point of mu (0.4, 0.54, 0.8): the transmission factors lie in [mu, 1/mu] on the cube with
   vertices Q-, Q+. Ours: `certify.certify_transmission("prop1", ...)` on [mu - h, mu + h], h = 2^-21 (it takes
   intervals of mu; it proves more than the point). Codac: SIVIA over t in [0, 1]^3, p = a + t (b - a) with
   [a, b]^3 the cube (`derivations.enclosures.strategy_cubes`), of the six inequalities our certificate proves:
   the leading principal minors of M - mu^2 I and mu^-2 I - M are positive, M = J^-1 J^-T at the point p
   (`derivations.enclosures.gram_structure`, `point_pose`). The bounds are attained at Q+ and Q-, so no strict
   test decides the boxes at those vertices: ours closes them by expansions from the vertex (the test `vertex1`,
   `vertex2` of its leaves), Codac's coverage is the volume fraction it proves.
3. The global mu_min over W_rho = [0.2397, 1.2]^3, where the minimiser of (27) switches between the R- point (an
   interior point of an edge of W_rho) and the Q- vertex (the printed rho_RQ = 0.2240 is off, claim eq27): an
   enclosure of width WIDTH. Ours: `certify.extremes.certified_extreme` (what `orthoglide indices --certify` runs
   for mu_min). Codac, on the level set: the upper end U is mu at a point (the sampled search's minimiser, rounded
   up), proved by a leading minor of U^-2 I - M < 0 there; the lower end U - WIDTH by SIVIA of {rho : every leading
   minor of (U - WIDTH)^-2 I - M(rho) is > 0}, M at the joint values (`derivations.enclosures.joint_pose`, mode
   m = -1 of eq. 4).

Every Codac function is printed from the derivations' SymPy expressions by `codac_expr` (a tree walk; exact
rationals as quotients of intervals, so every constant is enclosed), the leading minors too (SymPy's determinants
of the leading blocks of a symbolic matrix, printed over the entries). No formula is typed here.

Columns. boxes: boxes evaluated (ours: `processed`; Codac: the nodes of the paving of the deciding run).
certified, undecided: volume fractions of the problem's box proved in the set and left undecided (the rest is
proved outside it). Ours reports counts: it proves the whole box (fractions 1, 0) or stops at a counterexample
point (which classifies no volume; fractions 0, 1 when no box was proved before it); for problem 2 its undecided
fraction is at most 6 n 2^-depth (n leaves at the depth limit in the fundamental region t_x <= t_y <= t_z, each
2^-depth of the cell, and its six images under the axis permutations). seconds: wall time (the derivation and
translation of the expressions are not counted), the median of runs repeated for a second (at most 5).

Codac's row is the SIVIA run that first matches our coverage, eps = width / 2^k for k = 1, 2, ...: the run that
proves every box inside, or proves a box outside (a counterexample), or leaves no more undecided volume than ours.
The schedule stops when the next run would pass the budget or MAX_NODES; `spent` in the detail is the whole
schedule's time. ratio = our seconds / Codac's deciding run, for the same verdict and at least our coverage
(marked otherwise).
"""

from __future__ import annotations

import argparse
import ctypes
import ctypes.util
import json
import os
import statistics
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the derivations, from a source checkout

from orthoglide_sym import certify  # noqa: E402
from orthoglide_sym.certify.transmission import MAX_DEPTH, MAX_DEPTH_LIMIT  # noqa: E402
from orthoglide_sym.design import criterion, unit_limits  # noqa: E402


def _load_codac() -> tuple[Any, Callable[[int], int], int, int]:
    """(codac or None, fesetround, the rounding mode before the import, the mode Codac's import sets).

    Importing Codac switches the process's floating-point rounding to upward and leaves it so: its interval
    arithmetic relies on it (its enclosures are wrong to nearest), and every float computed after the import
    rounds upward (math.exp(1) changes in its last bit). The mode before the import is restored at once; Codac
    runs inside `codac_rounding()`.
    """
    libm = ctypes.CDLL(ctypes.util.find_library("m"))
    before = libm.fegetround()
    try:
        import codac as module
    except ImportError:
        return None, libm.fesetround, before, before
    mode = libm.fegetround()
    libm.fesetround(before)
    return module, libm.fesetround, before, mode


codac, _fesetround, _NEAREST, _CODAC_ROUNDING = _load_codac()


@contextmanager
def codac_rounding() -> Iterator[None]:
    """The rounding mode Codac's arithmetic needs, for the duration of the block (then the process's own again)."""
    _fesetround(_CODAC_ROUNDING)
    try:
        yield
    finally:
        _fesetround(_NEAREST)

MUS = (Fraction(2, 5), Fraction(27, 50), Fraction(4, 5))  # problem 2
MU_HALF_WIDTH = Fraction(1, 2**21)  # our side of problem 2 proves mu in [mu - h, mu + h]
SWITCH_BOX = (Fraction(2397, 10000), Fraction(6, 5))  # problem 3: at the switch of the minimiser of (27) from R- to Q-
WIDTH = Fraction(5, 10**9)  # problem 3: the width of both enclosures of mu_min (that of indices --certify)
BUDGET = 120.0  # seconds of SIVIA runs a problem may take on Codac's side
MAX_NODES = 4_000_000  # the largest paving a SIVIA run may build (about 2 GB)
EXACT = 2**53  # integers Codac takes exactly (binary64)


@dataclass
class Row:
    problem: str
    tool: str  # "orthoglide" or "codac"
    boxes: int
    certified_fraction: float | None  # None: not measured (module docstring)
    undecided_fraction: float | None
    seconds: float
    verdict: str  # "regular", "singular"; "holds", "partial" (holds on the certified fraction), "refuted"; "enclosed"; "undecided"
    detail: str


# --------------------------------------------------------------------------- the problems' data


def strategy_box(strategy: int) -> tuple[Fraction, Fraction]:
    """The prototype's joint limits (mu = 1/2, L = 1) for a strategy, at the exact values of the design's floats."""
    lo, hi, *_ = unit_limits(strategy, criterion(mu=0.5))
    return Fraction(lo), Fraction(hi)


PROBLEM_1 = {"1a W_rho regular (strategy 2)": 2, "1b W_rho singular (strategy 1, no soft limit)": 1}


def problem_2_name(mu: Fraction) -> str:
    return f"2 Prop. 1 on its cube, mu = {float(mu):g}"


PROBLEM_3 = f"3 mu_min over [{float(SWITCH_BOX[0])}, {float(SWITCH_BOX[1])}]^3"


# --------------------------------------------------------------------------- SymPy to Codac


def codac_expr(expr: Any, env: dict[Any, Any], memo: dict[Any, Any] | None = None) -> Any:
    """The Codac expression of a SymPy expression: symbols from `env`, integers exact, rationals as quotients of
    intervals (so every constant is enclosed), powers by sqr, pow, sqrt and 1/x. Anything else is refused.
    `memo` shares the translation of common subexpressions between calls."""
    memo = {} if memo is None else memo

    def integer(n: Any) -> Any:
        if abs(int(n)) >= EXACT:
            raise ValueError(f"codac_expr: {n} is not exact in binary64")
        return codac.Interval(int(n))

    def power(base: Any, n: int) -> Any:
        out = base if abs(n) == 1 else codac.sqr(base) if abs(n) == 2 else codac.pow(base, abs(n))
        return 1 / out if n < 0 else out

    def walk(e: Any) -> Any:
        if e in memo:
            return memo[e]
        if e.is_Symbol:
            out = env[e]
        elif e.is_Integer:
            out = integer(e)
        elif e.is_Rational:
            out = integer(e.p) / integer(e.q)
        elif e.is_Add or e.is_Mul:
            terms = [walk(a) for a in e.args]
            out = terms[0]
            for term in terms[1:]:
                out = out + term if e.is_Add else out * term
        elif e.is_Pow and e.exp.is_Integer:
            out = power(walk(e.base), int(e.exp))
        elif e.is_Pow and e.exp.is_Rational and e.exp.q == 2:
            out = power(codac.sqrt(walk(e.base)), int(e.exp.p))
        else:
            raise ValueError(f"codac_expr: no Codac form for {type(e).__name__}: {e}")
        memo[e] = out
        return out

    return walk(expr)


def leading_minors(entries: Callable[[int, int], Any]) -> list[Any]:
    """The leading principal minors of a symmetric 3 x 3 matrix given by its entries (i <= j), Codac expressions:
    SymPy's determinants of the leading blocks of a symbolic matrix, printed over the entries."""
    import sympy as sp

    a = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"a{min(i, j)}{max(i, j)}"))
    env = {a[i, j]: entries(i, j) for i in range(3) for j in range(i, 3)}
    return [codac_expr(a[:k, :k].det(), env) for k in (1, 2, 3)]


def positive(n: int) -> Any:
    """The target of SIVIA for n strict inequalities f_k > 0."""
    with codac_rounding():
        return codac.IntervalVector([[codac.next_float(0.0), codac.oo]] * n)


def margin_function() -> Any:
    """Problem 1: the assembly margin of eq. (4) at the joint values x, a Codac function."""
    from derivations import kinematics
    from derivations.model import RHO, L

    margin = kinematics.existence_margin().subs(L, 1)
    with codac_rounding():
        x = codac.VectorVar(3)
        return codac.AnalyticFunction([x], [codac_expr(margin, {RHO[i]: x[i] for i in range(3)})])


def transmission_function(mu: Fraction) -> Any:
    """Problem 2: the six leading minors of M - mu^2 I and mu^-2 I - M at p = a + t (b - a), t = x, a Codac function."""
    import sympy as sp

    from derivations import enclosures
    from derivations.model import RHO, P

    m = sp.Rational(mu.numerator, mu.denominator)
    a, b = (e.subs(enclosures.mu, m) for e in enclosures.strategy_cubes()["prop1_upper" if mu >= Fraction(1, 2) else "prop1_lower"])
    t = sp.symbols("t0:3", real=True)
    gram = enclosures.gram_structure()[0].subs(dict(zip(RHO, enclosures.point_pose()))).subs({P[i]: a + t[i] * (b - a) for i in range(3)})
    with codac_rounding():
        x = codac.VectorVar(3)
        env = {t[i]: x[i] for i in range(3)}
        memo: dict[Any, Any] = {}
        entry = lambda i, j: codac_expr(gram[i, j], env, memo)
        low, high = codac_expr(m**2, {}), codac_expr(m**-2, {})
        minors = leading_minors(lambda i, j: entry(i, j) - low if i == j else entry(i, j))
        minors += leading_minors(lambda i, j: high - entry(i, j) if i == j else -entry(i, j))
        return codac.AnalyticFunction([x], minors)


def level_function(level: Fraction) -> Any:
    """Problem 3: the leading minors of level^-2 I - M(rho), M = J^-1 J^-T at the joint values rho = x (eq. 4, m = -1),
    a Codac function: all three are > 0 exactly where the smallest transmission factor exceeds `level`.

    (The congruent form level^-2 W^2 - K, M = D_u K D_u, K polynomial in rho, was tried: at the same eps SIVIA leaves
    twice the undecided volume.)
    """
    from derivations import enclosures
    from derivations.model import RHO, P

    margin, p = enclosures.joint_pose()
    gram = enclosures.gram_structure()[0].subs(dict(zip(P, p)))
    with codac_rounding():
        x = codac.VectorVar(3)
        env: dict[Any, Any] = {RHO[i]: x[i] for i in range(3)}
        memo: dict[Any, Any] = {}
        env[enclosures.root_symbol] = codac.sqrt(codac_expr(margin, env, memo))
        entry = lambda i, j: codac_expr(gram[i, j], env, memo)
        inverse_square = codac.Interval(level.denominator**2) / codac.Interval(level.numerator**2)
        return codac.AnalyticFunction([x], leading_minors(lambda i, j: inverse_square - entry(i, j) if i == j else -entry(i, j)))


# --------------------------------------------------------------------------- Codac's side


def timed(work: Callable[[], Any]) -> tuple[Any, float]:
    """(result, seconds): the median wall time of runs repeated until a second has passed (at most 5 runs)."""
    times, out = [], None
    while len(times) < 5 and sum(times) < 1.0:
        start = time.perf_counter()
        out = work()
        times.append(time.perf_counter() - start)
    return out, statistics.median(times)


@dataclass
class Paving:
    """One SIVIA run: eps, nodes of the paving (boxes evaluated), volume fractions inside, undecided and outside, seconds."""

    eps: float
    nodes: int
    inner: float
    bound: float
    outer: float
    seconds: float
    paving: Any

    @property
    def proves_all(self) -> bool:
        return self.bound == 0 and self.outer == 0

    @property
    def refutes(self) -> bool:
        return self.outer > 0


def outward(box: list[tuple[Fraction, Fraction]]) -> Any:
    """The rational box as a Codac IntervalVector, end points rounded outward to binary64."""
    def down(v: Fraction) -> float:
        return codac.prev_float(float(v)) if float(v) > v else float(v)

    def up(v: Fraction) -> float:
        return codac.next_float(float(v)) if float(v) < v else float(v)

    return codac.IntervalVector([[down(lo), up(hi)] for lo, hi in box])


def leaves(paving: Any, kind: str) -> list[Any]:
    """The non-empty leaves of a kind ("inner", "bound", "outer_complem") of a PavingInOut."""
    return [b for b in paving.boxes(getattr(codac.PavingInOut, kind)) if not b.is_empty()]


def sivia(box: list[tuple[Fraction, Fraction]], f: Any, y: Any, eps: float) -> Paving:
    """codac.sivia on the box; the volume fractions are read from the paving's leaves (which partition the box)."""
    with codac_rounding():
        x0 = outward(box)
        paving, seconds = timed(lambda: codac.sivia(x0, f, y, eps))
        nodes = [0]
        paving.tree().visit(lambda node: nodes.__setitem__(0, nodes[0] + 1) or True)
        volume = {k: sum(b.volume() for b in leaves(paving, k)) for k in ("inner", "bound", "outer_complem")}
        total = x0.volume()
    return Paving(eps, nodes[0], volume["inner"] / total, volume["bound"] / total, volume["outer_complem"] / total, seconds, paving)


def sivia_decide(box: list[tuple[Fraction, Fraction]], f: Any, y: Any, undecided: float, budget: float) -> tuple[Paving, float]:
    """(run, seconds of the whole schedule): SIVIA at eps = width / 2^k, k = 1, 2, ..., until a run proves every box
    inside, proves a box outside, or leaves at most `undecided` of the volume undecided; or until the next run, its
    cost extrapolated from the last two, would pass the budget or MAX_NODES (then the last run is returned)."""
    width = float(max(hi - lo for lo, hi in box))
    previous, spent, k = None, 0.0, 0
    while True:
        k += 1
        run = sivia(box, f, y, width / 2**k)
        spent += run.seconds
        if run.proves_all or run.refutes or run.bound <= undecided:
            return run, spent
        growth = max(2.0, run.nodes / previous.nodes) if previous is not None else 8.0
        if spent + growth * run.seconds > budget or growth * run.nodes > MAX_NODES:
            return run, spent
        previous = run


def codac_row(problem: str, run: Paving, spent: float, proof: str, refutation: str, partial: str = "undecided") -> Row:
    verdict = proof if run.proves_all else refutation if run.refutes else partial
    detail = f"SIVIA eps = {run.eps:.3g}, outside {run.outer:.3g}, spent {spent:.3g} s"
    return Row(problem, "codac", run.nodes, run.inner, run.bound, run.seconds, verdict, detail)


def codac_problem_1(ours: list[Row], budget: float) -> list[Row]:
    f = margin_function()
    rows = []
    for problem, strategy in PROBLEM_1.items():
        run, spent = sivia_decide([strategy_box(strategy)] * 3, f, positive(1), _target(ours, problem), budget)
        rows.append(codac_row(problem, run, spent, "regular", "singular"))
    return rows


def codac_problem_2(ours: list[Row], budget: float) -> list[Row]:
    rows = []
    for mu in MUS:
        run, spent = sivia_decide([(Fraction(0), Fraction(1))] * 3, transmission_function(mu), positive(6), _target(ours, problem_2_name(mu)), budget)
        rows.append(codac_row(problem_2_name(mu), run, spent, "holds", "refuted", "partial"))
    return rows


def decimal_below(value: Fraction, digits: int = 12) -> Fraction:
    """value rounded down to `digits` decimals."""
    scale = 10**digits
    return Fraction(value.numerator * scale // value.denominator, scale)


def codac_problem_3(ours: list[Row], budget: float) -> list[Row]:
    search, searching = sampled_minimum()
    point = [Fraction(v) for v in search.where_min]
    upper = decimal_below(Fraction(search.mu_min)) + Fraction(1, 10**12)  # mu at the sampled minimiser, rounded up
    lower = decimal_below(upper - WIDTH)
    at_upper, at_lower = level_function(upper), level_function(lower)
    with codac_rounding():
        start = time.perf_counter()
        minors = at_upper.eval(codac.IntervalVector([[float(v), float(v)] for v in point]))  # the point's floats are exact
        upper_proved = any(minors[k].ub() < 0 for k in range(3))  # U^-2 I - M is not positive definite there: mu <= U
        seconds = searching + time.perf_counter() - start
    run, spent = sivia_decide([SWITCH_BOX] * 3, at_lower, positive(3), 0.0, budget)
    verdict = "enclosed" if run.proves_all and upper_proved else "refuted" if run.refutes else "undecided"
    detail = (f"[{float(lower):.12f}, {float(upper):.12f}]{'' if upper_proved else ' (upper end not proved)'}; "
              f"SIVIA eps = {run.eps:.3g}, spent {spent + seconds:.3g} s; sampled search {searching:.3g} s included")
    return [Row(PROBLEM_3, "codac", run.nodes + 1, run.inner, run.bound, run.seconds + seconds, verdict, detail)]


def _target(ours: list[Row], problem: str) -> float:
    """Our undecided volume fraction on the problem: Codac's run must leave no more (0 when not measured)."""
    row = next((r for r in ours if r.problem == problem), None)
    return row.undecided_fraction if row is not None and row.verdict == "partial" and row.undecided_fraction is not None else 0.0


# --------------------------------------------------------------------------- our side


def ours_problem_1() -> list[Row]:
    rows = []
    for problem, strategy in PROBLEM_1.items():
        lo, hi = strategy_box(strategy)
        report, seconds = timed(lambda problem=problem, lo=lo, hi=hi: certify.certify_singularity_free(problem, lo, hi))
        if report.regular:
            rows.append(Row(problem, "orthoglide", report.processed, 1.0, 0.0, seconds, "regular", f"{report.certified} boxes proved"))
        elif report.singular_point is not None:
            point = ", ".join(f"{float(Fraction(v)):.6f}" for v in report.singular_point)
            certified, undecided = (0.0, 1.0) if report.certified == 0 else (None, None)  # a point classifies no volume
            rows.append(Row(problem, "orthoglide", report.processed, certified, undecided, seconds, "singular", f"singular point ({point})"))
        else:
            rows.append(Row(problem, "orthoglide", report.processed, None, None, seconds, "undecided", f"{report.undecided} boxes undecided"))
    return rows


def ours_problem_2(depth: int = MAX_DEPTH) -> list[Row]:
    rows = []
    for mu in MUS:
        search, seconds = timed(lambda mu=mu: certify.certify_transmission("prop1", (mu - MU_HALF_WIDTH, mu + MU_HALF_WIDTH), max_depth=depth))
        left = len(search.undecided)
        undecided = min(1.0, 6 * left / 2**depth)  # at most (module docstring)
        verdict = "refuted" if search.refuted else "partial" if left else "holds"
        tests = ", ".join(f"{k} {n}" for k, n in search.tally().items())
        rows.append(Row(problem_2_name(mu), "orthoglide", search.processed, 1.0 - undecided, undecided, seconds, verdict,
                        f"{len(search.leaves)} leaves ({tests}), {left} undecided at depth {depth}"))
    return rows


def sampled_minimum() -> tuple[Any, float]:
    """(the sampled search of `orthoglide indices` on problem 3's box, its seconds): both tools start from its minimiser."""
    from orthoglide_sym import indices

    lo, hi = SWITCH_BOX
    return timed(lambda: indices.global_indices(float(lo), float(hi)))


def ours_problem_3() -> list[Row]:
    """What `orthoglide indices --certify` runs for mu_min: the certified extreme, the sampled minimiser as a hint."""
    from orthoglide_sym.certify.extremes import certified_extreme
    from orthoglide_sym.certify.indices import MAX_BOXES
    from orthoglide_sym.certify.indices import WIDTH as INDICES_WIDTH

    assert WIDTH == INDICES_WIDTH, "problem 3 is asked to the width of indices --certify"
    lo, hi = SWITCH_BOX
    search, searching = sampled_minimum()
    extreme, seconds = timed(lambda: certified_extreme("transmission", "min", "joint", lo, hi, None, WIDTH, MAX_BOXES, [search.where_min]))
    interval = extreme.interval()
    verdict = "enclosed" if extreme.complete else "undecided"
    fraction = (1.0, 0.0) if extreme.complete else (None, None)
    detail = f"[{interval['lower']}, {interval['upper']}], {extreme.reduced} boxes reduced to faces; sampled search {searching:.3g} s included"
    return [Row(PROBLEM_3, "orthoglide", extreme.boxes, *fraction, searching + seconds, verdict, detail)]


# --------------------------------------------------------------------------- the table


PROBLEMS: dict[str, tuple[Callable[[int], list[Row]], Callable[[list[Row], float], list[Row]]]] = {
    "1": (lambda depth: ours_problem_1(), codac_problem_1),  # the depth limit is problem 2's
    "2": (ours_problem_2, codac_problem_2),
    "3": (lambda depth: ours_problem_3(), codac_problem_3),
}


def ratio(ours: Row, peer: Row | None) -> str:
    """Our seconds / Codac's, marked where Codac did not reach the same verdict with at least our coverage."""
    if peer is None:
        return "-"
    value = f"{ours.seconds / peer.seconds:.3g}"
    if ours.verdict != peer.verdict:
        return f"{value} (codac {peer.verdict})"
    if (ours.undecided_fraction or 0.0) < (peer.undecided_fraction or 0.0) and peer.verdict == "partial":
        return f"{value} (codac covers less)"
    return value


def _fraction(value: float | None) -> str:
    return "-" if value is None else f"{value:.6g}"


def table(rows: list[Row]) -> str:
    header = f"{'problem':<48} {'tool':<10} {'boxes':>8} {'certified':>10} {'undecided':>10} {'seconds':>9} {'ours/codac':>24}  verdict: detail"
    lines = [header, "-" * len(header)]
    for row in rows:
        peer = next((r for r in rows if r.problem == row.problem and r.tool == "codac"), None)
        share = ratio(row, peer) if row.tool == "orthoglide" else ""
        lines.append(f"{row.problem:<48} {row.tool:<10} {row.boxes:>8} {_fraction(row.certified_fraction):>10} {_fraction(row.undecided_fraction):>10} "
                     f"{row.seconds:>9.3g} {share:>24}  {row.verdict}: {row.detail}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", action="store_true", help="print the rows as a JSON list")
    parser.add_argument("--only", choices=sorted(PROBLEMS), action="append", help="run only this problem (repeatable)")
    parser.add_argument("--budget", type=float, default=BUDGET, help=f"seconds of SIVIA runs per problem on Codac's side (default {BUDGET:g})")
    parser.add_argument("--depth", type=int, default=MAX_DEPTH, choices=range(1, MAX_DEPTH_LIMIT + 1), metavar="N",
                        help=f"problem 2: the depth limit of our branch and bound (default {MAX_DEPTH}); Codac is run to the coverage it reaches")
    args = parser.parse_args(argv)
    if codac is None:
        print("Codac is not installed (pip install -e \".[peer]\"): this project's side only, no comparison", file=sys.stderr)
    rows: list[Row] = []
    for key in args.only or sorted(PROBLEMS):
        ours, peer = PROBLEMS[key]
        mine = ours(args.depth)
        rows += mine
        if codac is not None:
            rows += peer(mine, args.budget)
    rows.sort(key=lambda r: (r.problem, r.tool != "orthoglide"))
    if args.json:
        print(json.dumps([asdict(r) for r in rows], indent=1))
    else:
        load = ", ".join(f"{v:.2f}" for v in os.getloadavg())
        version = "missing" if codac is None else f"{codac.version.__version__} ({codac.nb_threads()} thread)"
        print(f"load average {load}; {os.cpu_count()} CPUs; Codac {version}")
        print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
