"""Section 5.1: the critical points Q (vertex), R (edge) and S (face) of the joint-bounded workspace.

For each kind the point is placed as in the paper (Q = (a,a,a), R = (a,a,0), S = (a,0,0)),
its joint values come from the inverse kinematics (3) with s = +1, its inverse Jacobian
from the general (5) at that pose (never from the printed matrices), and its singular
values from the characteristic polynomial of J^-1 J^-T. L = 1 throughout (the unit
manipulator of Section 4); r stands for the joint limit (rho_max for the "+" points,
rho_min for the "-" points).
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache

import sympy as sp

from . import jacobian, kinematics, printed
from .claims import Claim, check_equal, compare, text, verdict_from
from .codegen import Function, Module
from .model import RHO, L, P, chi, constraint_equations
from .typeset import Prose

SECTION = "5.1"
a = sp.Symbol("a", real=True)  # the Cartesian coordinate of the point
Y = sp.Symbol("y", real=True)  # a parameter of a onto the interval where a point exists
r, sigma = printed.r, printed.sigma
KINDS = ("Q", "R", "S")
PLACEMENT = {"Q": (a, a, a), "R": (a, a, 0), "S": (a, 0, 0)}
UNIT = {L: 1}
# Cartesian coordinate ranges used for numeric checks (inside the sphere, both signs of a)
A_DOMAIN = {"Q": (-sp.Rational(1, 2), sp.Rational(2, 5)), "R": (-sp.Rational(3, 5), sp.Rational(3, 10)), "S": (-sp.Rational(7, 10), sp.Rational(1, 5))}


@cache
def pose(kind: str) -> tuple[sp.Matrix, sp.Matrix]:
    """(p, rho) of the point as functions of its coordinate a, branch s = +1 of (3)."""
    p = sp.Matrix(PLACEMENT[kind])
    ik = kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(UNIT)
    return p, sp.simplify(ik.subs(dict(zip(P, p))))


@cache
def coordinate_of_limit(kind: str) -> sp.Expr:
    """a(r): the point's coordinate when its x joint sits at the limit r (eqs. 17, 19, and p = r - 1 of S).

    Row x of (1) with rho_x = r is quadratic in a; the root through the isotropic point (a = 0 at r = 1)
    is the one on the assembly mode m = -1.
    """
    p, _ = pose(kind)
    equation = constraint_equations(p, sp.Matrix([r, RHO[1], RHO[2]]), 1)[0]
    roots = sp.solve(equation, a)
    return next(e for e in roots if sp.simplify(e.subs(r, 1)) == 0)


@cache
def other_joint_of_limit(kind: str) -> sp.Expr:
    """The remaining joint value rho_1 (or rho_2) at the point, eqs. (20) and (24)."""
    _, rho = pose(kind)
    index = {"R": 2, "S": 1}[kind]
    return sp.simplify(rho[index].subs(a, coordinate_of_limit(kind)))


@cache
def inverse_jacobian_at(kind: str) -> sp.Matrix:
    """(5) evaluated at the point, as a function of a."""
    p, rho = pose(kind)
    return sp.simplify(jacobian.inverse_jacobian().subs(dict(zip(P, p))).subs(dict(zip(RHO, rho))))


@cache
def chi_of_coordinate(kind: str) -> sp.Expr:
    """The paper's chi at the point: the entry a/(a - rho_x) (Q, R) or a/(0 - rho_y) (S) of its J^-1."""
    return sp.simplify(inverse_jacobian_at(kind)[1, 0])


@cache
def coordinate_of_chi(kind: str) -> sp.Expr:
    """Inverse of chi(a): the root of chi(a)^2 = chi^2 with sign(a) = -sign(chi)."""
    c = chi_of_coordinate(kind)
    numerator, denominator = sp.fraction(sp.together(c))
    roots = sp.solve(sp.Eq(numerator**2, chi**2 * denominator**2), a)
    probe = sp.Rational(1, 5)
    return next(e for e in roots if sp.simplify(c.subs(a, e.subs(chi, probe)) - probe) == 0)


@cache
def inverse_jacobian_in_chi(kind: str) -> sp.Matrix:
    return sp.simplify(inverse_jacobian_at(kind).subs(a, coordinate_of_chi(kind)))


@cache
def charpoly(kind: str) -> sp.Expr:
    """Characteristic polynomial in sigma of J^-1 J^-T at the point, in chi, factorised."""
    M = inverse_jacobian_in_chi(kind)
    return sp.factor(sp.simplify((M * M.T).charpoly(sigma).as_expr()))


@cache
def singular_values_in_chi(kind: str) -> tuple[sp.Expr, ...]:
    """Singular values of J^-1 at the point (square roots of the roots of `charpoly`), in chi."""
    roots = sp.roots(sp.Poly(sp.numer(sp.together(charpoly(kind))), sigma))
    values = []
    for root, multiplicity in roots.items():
        values += [sp.sqrt(sp.factor(root))] * multiplicity
    return tuple(values)


@cache
def chi_of_limit(kind: str) -> sp.Expr:
    """chi at the point whose x joint is at the limit r."""
    return sp.simplify(chi_of_coordinate(kind).subs(a, coordinate_of_limit(kind)))


@cache
def joint_of_chi(kind: str) -> sp.Expr:
    """The x joint value (the one at the limit) of the point with parameter chi."""
    _, rho = pose(kind)
    return sp.simplify(rho[0].subs(a, coordinate_of_chi(kind)))


@cache
def limits(side: str) -> tuple[sp.Expr, sp.Expr]:
    """The joint limits r of the '-' points (rho_min in (0, 1)) or of the '+' points (rho_max in (1, rho(P2))),
    rho(P2) the flat singularity of the Q-axis (eq7-interval)."""
    return (sp.Integer(0), sp.Integer(1)) if side == "-" else (sp.Integer(1), jacobian.qaxis_regular_rho_max())


@cache
def side_interval(kind: str, side: str) -> sp.Interval:
    """The open chi interval swept by the point of `kind` as its limit r runs over `limits(side)`."""
    ends = []
    for k, end in enumerate(limits(side)):
        value = sp.simplify(chi_of_limit(kind).subs(r, end))
        ends.append(value if value.is_finite else sp.limit(chi_of_limit(kind), r, end, "+" if k == 0 else "-"))
    return sp.Interval.open(min(ends), max(ends))


def probe(interval: sp.Interval) -> sp.Rational:
    """A rational point inside the open interval (which may be unbounded above)."""
    lo, hi = interval.start, interval.end
    mid = lo + 1 if hi == sp.oo else (lo + hi) / 2
    return sp.nsimplify(sp.Rational(sp.N(mid, 15)))


def zeros_inside(expr: sp.Expr, interval: sp.Interval, var: sp.Symbol = chi) -> list[sp.Expr]:
    """The real zeros inside the open interval of the numerator of a rational function of `var` (exact root isolation)."""
    numerator = sp.numer(sp.together(expr))
    return [z for z in sp.real_roots(sp.Poly(numerator, var)) if interval.start < z < interval.end]


def _without_abs(expr: sp.Expr, interval: sp.Interval) -> sp.Expr:
    """expr with each |g(chi)| replaced by g or -g, g having one sign on the interval (no zero inside)."""

    def resolve(g: sp.Expr) -> sp.Expr:
        if zeros_inside(g, interval):
            raise ArithmeticError(f"{g} changes sign on {interval}")
        return g if g.subs(chi, probe(interval)) > 0 else -g

    return expr.replace(sp.Abs, resolve)


@cache
def ordering_discriminant(kind: str) -> sp.Expr:
    """Discriminant in sigma of the square-free characteristic polynomial: two distinct singular values meet only where it vanishes."""
    numerator = sp.numer(sp.together(charpoly(kind)))
    factors = [f for f, _ in sp.factor_list(numerator, sigma)[1] if sp.Poly(f, sigma).degree() > 0]
    return sp.factor(sp.discriminant(sp.Poly(sp.prod(factors), sigma), sigma))


@cache
def singular_values_on(kind: str, side: str) -> tuple[sp.Expr, ...]:
    """The distinct singular values at the '-' or '+' point of `kind`, in chi, ascending on `side_interval`.

    The order is the same on the whole interval: the discriminant `ordering_discriminant` has no zero
    inside it (checked here), so no two values cross; one rational probe then sorts them.
    """
    interval = side_interval(kind, side)
    if zeros_inside(ordering_discriminant(kind), interval):
        raise ArithmeticError(f"singular values at {kind}{side} cross on {interval}")
    values = list(dict.fromkeys(_without_abs(v, interval) for v in singular_values_in_chi(kind)))
    inside = probe(interval)
    return tuple(sorted(values, key=lambda v: sp.N(v.subs(chi, inside), 30)))


def smallest_singular_value(kind: str, side: str) -> sp.Expr:
    """1/mu_max at the point: its smallest singular value (in chi)."""
    return singular_values_on(kind, side)[0]


def largest_singular_value(kind: str, side: str) -> sp.Expr:
    """1/mu_min at the point: its largest singular value (in chi)."""
    return singular_values_on(kind, side)[-1]


# --------------------------------------------------------------------------------------------- claims


def claims() -> Iterator[Claim]:
    yield compare(
        "eq17",
        SECTION,
        "Vertex points Q+/Q-: p = (rho - sqrt(3 - 2rho^2))/3 at rho = rho_max/rho_min",
        printed.EQ17,
        coordinate_of_limit("Q"),
        derivation="row x of (1) at p = (a,a,a), rho_x = r, solved for a; root through a = 0 at r = 1 (mode m = -1)",
    )
    yield from _edge_claims()
    yield from _face_claims()


def _range_claim(id: str, eq: str, kind: str, printed_value: sp.Expr, printed_ranges: dict[str, str]) -> Iterator[Claim]:
    derived = other_joint_of_limit(kind)
    yield compare(
        id,
        SECTION,
        f"{kind} points: the remaining joint value, eq. ({eq})",
        printed_value,
        derived,
        derivation=f"inverse kinematics (3) at the {kind} point with a = a(r)",
        domain={r: (sp.Rational(1, 10), sp.Rational(6, 5))},
    )
    # where does it lie relative to 1 and to the limit r? 1 - rho_1^k and rho_1^k - r^k as polynomials in r
    power = 4 if kind == "R" else 2
    below_one = sp.factor(1 - derived**power)
    above_limit = sp.factor(sp.expand(derived**power - r**power))
    plus_ok = sp.solve_univariate_inequality(below_one < 0, r, relational=False)  # printed: rho_1 > 1 for r in (1, ...)
    minus_ok = sp.solve_univariate_inequality(above_limit > 0, r, relational=False)
    plus_holds = sp.Interval.open(1, sp.sqrt(sp.Rational(3, 2))).is_subset(plus_ok)
    minus_holds = sp.Interval.open(0, 1).is_subset(minus_ok) and sp.Interval.open(0, 1).is_subset(
        sp.solve_univariate_inequality(below_one > 0, r, relational=False)
    )
    low = sp.nsimplify(derived.subs(r, sp.sqrt(sp.Rational(3, 2))))
    yield verdict_from(
        f"{id}-ranges",
        SECTION,
        f"{kind} points: ranges of the remaining joint value",
        f"{kind}+: rho_1 in {printed_ranges[kind + '+']}; {kind}-: rho_2 in {printed_ranges[kind + '-']}",
        f"1 - rho_1^{power} = {text(below_one)} >= 0 for every r; rho^{power} - r^{power} = {text(above_limit)}",
        holds=plus_holds and minus_holds,
        method="symbolic",
        corrected=Prose(f"{kind}+: rho_1 in [", low, f", 1) for rho_max in (1, sqrt(3/2)]: always below 1, so below rho_max; "
                   f"{kind}-: rho_2 in (rho_min, 1)"),
        evidence=(
            f"1 - rho_1^{power} = {text(below_one)} is a square (>= 0): the remaining joint never exceeds 1, "
            f"so the printed {kind}+ range {printed_ranges[kind + '+']} is empty; at rho_max = sqrt(3/2) it is {text(low)}. "
            f"rho_2^{power} - rho_min^{power} = {text(above_limit)} > 0 on (0, 1) (sympy.solve_univariate_inequality)"
        ),
    )


def _gram_claims(id: str, eq: str, kind: str, printed_matrix: sp.Matrix, label: str) -> Iterator[Claim]:
    M = inverse_jacobian_in_chi(kind)
    labelled = sp.simplify(M.T * M)  # (J J^T)^-1 = J^-T J^-1
    other = sp.simplify(M * M.T)  # (J^T J)^-1 = J^-1 J^-T
    domain = {chi: (-sp.Rational(2, 5), sp.Rational(3, 5))}
    as_labelled = check_equal(printed_matrix, labelled, domain)
    as_other = check_equal(printed_matrix, other, domain)
    if as_labelled.equal:
        corrected, note = None, "equals J^-T J^-1 = (J J^T)^-1 as labelled"
    elif as_other.equal:
        corrected = Prose("(J J^T)^-1 = J^-T J^-1 = ", labelled, "; the printed matrix is J^-1 J^-T = (J^T J)^-1")
        note = "the printed matrix is J^-1 J^-T = (J^T J)^-1, not (J J^T)^-1 = J^-T J^-1 as labelled (same eigenvalues)"
    else:
        wrong = [f"entry {divmod(k, 3)}: printed {text(e)}" for k, e in enumerate(printed_matrix) if sp.simplify(e - labelled[k]) != 0]
        corrected = Prose("(J J^T)^-1 = J^-T J^-1 = ", labelled)
        note = "neither product; mismatching entries vs J^-T J^-1: " + "; ".join(wrong)
    yield verdict_from(
        id,
        SECTION,
        f"{kind} points: {label} from the derived J^-1, eq. ({eq})",
        printed_matrix,
        labelled,
        holds=as_labelled.equal,
        method="symbolic",
        corrected=corrected,
        evidence=f"J^-1 from (5) at the {kind} point with a = a(chi); {note}. Checks: {as_labelled.evidence}; vs J^-1 J^-T: {as_other.evidence}",
    )


def _spectrum_claims(id: str, eq: str, kind: str, printed_charpoly: sp.Expr, printed_values: tuple[sp.Expr, ...]) -> Iterator[Claim]:
    domain = {chi: (sp.Rational(1, 20), sp.Rational(3, 5)), sigma: (0, 3)}
    yield compare(
        f"{id}-charpoly",
        SECTION,
        f"{kind} points: characteristic equation of J^-1 J^-T",
        printed_charpoly,
        charpoly(kind),
        derivation=f"sympy charpoly of J^-1 J^-T at the {kind} point (J^-1 from (5)), factorised",
        domain=domain,
    )
    derived = charpoly(kind)
    residuals = [sp.simplify(derived.subs(sigma, v**2)) for v in printed_values]
    checks = [check_equal(e, sp.Integer(0), {chi: (-sp.Rational(2, 5), sp.Rational(3, 5))}) for e in residuals]
    yield verdict_from(
        id,
        SECTION,
        f"{kind} points: singular values, eq. ({eq})",
        sp.Matrix([printed_values]),
        sp.Matrix([singular_values_in_chi(kind)]),
        holds=all(c.equal for c in checks),
        method="symbolic" if all(c.method == "symbolic" for c in checks) else "numeric",
        evidence="each printed lambda^2 is a root of the derived characteristic polynomial: " + "; ".join(c.evidence for c in checks),
        corrected=Prose("singular values: ", sp.Tuple(*singular_values_in_chi(kind))),
    )


def _edge_claims() -> Iterator[Claim]:
    yield compare(
        "eq19",
        SECTION,
        "Edge points R+/R-: p = (rho - sqrt(2 - rho^2))/2",
        printed.EQ19,
        coordinate_of_limit("R"),
        derivation="row x of (1) at p = (a,a,0), rho_x = r, solved for a; root through a = 0 at r = 1",
    )
    yield compare(
        "eq18",
        SECTION,
        "Edge points R: inverse Jacobian in chi = -p/sqrt(1 - p^2)",
        printed.EQ18.subs(chi, -a / sp.sqrt(1 - a**2)),
        inverse_jacobian_at("R"),
        derivation="(5) at p = (a,a,0) with rho from (3), s = +1",
        domain={a: A_DOMAIN["R"]},
        onto=({a: Y / sp.sqrt(2 * (1 + Y**2))}, "a = y/sqrt(2(1 + y^2)), y real, onto |a| < 1/sqrt(2) where the R point exists"),
    )
    yield from _range_claim("eq20", "20", "R", printed.EQ20, printed.EQ20_RANGES)
    yield from _gram_claims("eq21", "21", "R", printed.EQ21, printed.EQ21_LABEL)
    yield from _spectrum_claims("eq22", "22", "R", printed.EQ22_CHARPOLY, printed.EQ22)


def _face_claims() -> Iterator[Claim]:
    yield compare(
        "eq23",
        SECTION,
        "Face points S: inverse Jacobian in chi = -p/sqrt(1 - p^2)",
        printed.EQ23.subs(chi, -a / sp.sqrt(1 - a**2)),
        inverse_jacobian_at("S"),
        derivation="(5) at p = (a,0,0) with rho from (3), s = +1",
        domain={a: A_DOMAIN["S"]},
    )
    yield compare(
        "eq23-coordinate",
        SECTION,
        "Face points S+/S-: p = rho - 1",
        printed.EQ23_P,
        coordinate_of_limit("S"),
        derivation="row x of (1) at p = (a,0,0), rho_x = r, solved for a; root through a = 0 at r = 1",
    )
    yield from _range_claim("eq24", "24", "S", printed.EQ24, printed.EQ24_RANGES)
    yield from _gram_claims("eq25", "25", "S", printed.EQ25, printed.EQ25_LABEL)
    yield from _spectrum_claims("eq26", "26", "S", printed.EQ26_CHARPOLY, printed.EQ26)


# --------------------------------------------------------------------------------------------- code


def module() -> Module:
    functions = []
    for kind in KINDS:
        values = singular_values_in_chi(kind)
        functions.append(
            Function(
                f"{kind.lower()}_point_singular_values",
                (r,),
                values,
                f"Singular values of J^-1 at the {kind} point whose x joint is at the limit r (L = 1), Section 5.1.\n\n"
                "Unsorted; the transmission factors are their reciprocals. r is rho_max for the\n"
                f"{kind}+ point and rho_min for the {kind}- point.",
                ("r",),
                ("the joint limit r, in units of L",),
                "the three singular values",
                where=((chi, chi_of_limit(kind)),),  # the values stay the paper's forms in chi
            )
        )
        functions.append(
            Function(
                f"{kind.lower()}_point_coordinate",
                (r,),
                coordinate_of_limit(kind),
                f"Cartesian coordinate a of the {kind} point {PLACEMENT[kind]} at the joint limit r (L = 1).",
                ("r",),
                ("the joint limit r, in units of L",),
                "a, in units of L",
            )
        )
    return Module(
        name="critical_points",
        source="critical_points",
        doc="The critical points Q, R, S of the joint-bounded workspace (Section 5.1, eqs. 17-26), unit manipulator.",
        functions=tuple(functions),
    )

