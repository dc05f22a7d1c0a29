"""The claim record: one entry per checked statement of the paper, with a computed verdict.

A verdict is never typed in: it is the outcome of a check in this module
(`compare` for "printed form == derived form", `verdict_from` for statements
checked some other way), or `definition` for what the paper defines rather than
claims. The record is written to generated/claims.json.
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass

import mpmath
import sympy as sp

from .typeset import Statement, parts, text  # text: the plain form of a statement, used by every derivation module

CONFIRMED = "confirmed"
ERRATUM = "erratum"
DOMAIN_RESTRICTED = "domain-restricted"
NOT_REPRODUCED = "not-reproduced"
PENDING = "pending"
DEFINITION = "definition"  # the paper defines, nothing to check: never counted as confirmed
UNDECIDED = "undecided"  # a certificate proved part of the statement and left the rest neither proved nor refuted
VERDICTS = (CONFIRMED, ERRATUM, DOMAIN_RESTRICTED, NOT_REPRODUCED, PENDING, DEFINITION, UNDECIDED)
METHODS = ("symbolic", "numeric", "certified", "definition")

NUMERIC_DIGITS = 50
NUMERIC_TOLERANCE = mpmath.mpf(10) ** -40


@dataclass(frozen=True)
class Claim:
    """One checked statement of the paper (keys as in generated/claims.json)."""

    id: str
    section: str
    title: str
    paper: str
    derived: str
    method: str
    verdict: str
    evidence: str
    corrected: str | None = None
    domain: str | None = None
    # the statements typeset (`typeset.parts`): text and formulas (LaTeX, MathML) in reading order; None for prose
    paper_math: list[dict[str, str]] | None = None
    derived_math: list[dict[str, str]] | None = None
    corrected_math: list[dict[str, str]] | None = None

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"{self.id}: unknown verdict {self.verdict!r}")
        if self.method not in METHODS:
            raise ValueError(f"{self.id}: unknown method {self.method!r}")
        if self.verdict == ERRATUM and not self.corrected:
            raise ValueError(f"{self.id}: an erratum needs its corrected form")
        if self.verdict == DOMAIN_RESTRICTED and not self.domain:
            raise ValueError(f"{self.id}: a domain-restricted claim needs its domain")
        if self.verdict == UNDECIDED and not self.domain:
            raise ValueError(f"{self.id}: an undecided claim needs the domain where it is proved")
        if (self.verdict == DEFINITION) != (self.method == "definition"):
            raise ValueError(f"{self.id}: a definition has verdict and method 'definition', and only a definition has")

    def as_dict(self) -> dict[str, object]:
        return asdict(self)


@dataclass(frozen=True)
class Check:
    """Outcome of comparing two expressions: equal or not, and how that was shown."""

    equal: bool
    method: str
    evidence: str


def _sample(domain: Mapping[sp.Symbol, tuple[object, object]], names: list[sp.Symbol], rng: random.Random):
    point = {}
    for s in names:
        lo, hi = domain.get(s, (sp.Rational(1, 10), sp.Rational(9, 10)))
        lo, hi = sp.Rational(lo), sp.Rational(hi)
        point[s] = lo + (hi - lo) * sp.Rational(rng.randint(1, 997), 998)
    return point


def check_equal(
    paper: sp.Expr | sp.MatrixBase,
    derived: sp.Expr | sp.MatrixBase,
    domain: Mapping[sp.Symbol, tuple[object, object]] | None = None,
    points: int = 6,
    onto: tuple[Mapping[sp.Symbol, sp.Expr], str] | None = None,
) -> Check:
    """Is `paper` identically equal to `derived` on `domain`?

    First SymPy's simplify on the difference (an identity proof); then, if `onto` = (substitution,
    description) is given, simplify after that substitution, a parametrisation onto the domain where
    the square roots are real (an identity proof there); when neither closes, evaluation of the
    difference at `points` rational points of `domain` with 50 significant digits (a numeric check,
    tolerance 1e-40). A nonzero difference at some point is a counterexample and is reported in the
    evidence. Entries holding a Max, Min or Piecewise (branches that simplify cannot settle) go
    straight to the numeric check.
    """
    domain = domain or {}
    pm, dm = sp.Matrix([paper]) if not isinstance(paper, sp.MatrixBase) else paper, (
        sp.Matrix([derived]) if not isinstance(derived, sp.MatrixBase) else derived
    )
    if pm.shape != dm.shape:
        return Check(False, "symbolic", f"shapes differ: {pm.shape} vs {dm.shape}")

    def reduced(e: sp.Expr) -> sp.Expr:
        return e if e.has(sp.Max, sp.Min, sp.Piecewise) else sp.simplify(sp.radsimp(sp.simplify(e)))

    diff = (pm - dm).applyfunc(reduced)
    if all(e == 0 for e in diff):
        return Check(True, "symbolic", "identity: sympy.simplify(printed - derived) == 0")
    if onto is not None and all(sp.simplify(e.subs(onto[0])) == 0 for e in diff):
        return Check(True, "symbolic", f"identity on the domain: sympy.simplify(printed - derived) == 0 after {onto[1]}")
    names = sorted(set().union(*(e.free_symbols for e in diff)), key=lambda s: s.name)
    rng = random.Random(20040101)
    worst = mpmath.mpf(0)
    with mpmath.workdps(NUMERIC_DIGITS):
        for _ in range(points):
            pt = _sample(domain, names, rng)
            for i, e in enumerate(diff):
                value = sp.N(e.subs(pt), NUMERIC_DIGITS)
                if value.has(sp.nan, sp.zoo) or not value.is_number:
                    continue
                mag = abs(mpmath.mpmathify(sp.N(sp.Abs(value), NUMERIC_DIGITS)))
                if mag > NUMERIC_TOLERANCE:
                    where = ", ".join(f"{k}={v}" for k, v in pt.items())
                    entry = f" (entry {divmod(i, pm.cols)})" if pm.shape != (1, 1) else ""
                    return Check(
                        False,
                        "numeric",
                        f"counterexample: printed - derived = {mpmath.nstr(mag, 8)}{entry} at {where}",
                    )
                worst = max(worst, mag)
    return Check(
        True,
        "numeric",
        f"simplify did not close the difference; |printed - derived| <= {mpmath.nstr(worst, 3)} "
        f"at {points} rational points, {NUMERIC_DIGITS} digits",
    )


def compare(
    id: str,
    section: str,
    title: str,
    paper: sp.Expr | sp.MatrixBase,
    derived: sp.Expr | sp.MatrixBase,
    *,
    derivation: str,
    domain: Mapping[sp.Symbol, tuple[object, object]] | None = None,
    onto: tuple[Mapping[sp.Symbol, sp.Expr], str] | None = None,
) -> Claim:
    """Claim for a printed formula: confirmed when equal to our derivation, else an erratum.

    `derivation` says how `derived` was obtained from eq. (1); `onto` as in `check_equal`.
    """
    check = check_equal(paper, derived, domain, onto=onto)
    return Claim(
        id=id,
        section=section,
        title=title,
        paper=text(paper),
        derived=text(derived),
        method=check.method,
        verdict=CONFIRMED if check.equal else ERRATUM,
        evidence=f"{derivation}; {check.evidence}",
        corrected=None if check.equal else text(derived),
        paper_math=parts(paper),
        derived_math=parts(derived),
        corrected_math=None if check.equal else parts(derived),
    )


def verdict_from(
    id: str,
    section: str,
    title: str,
    paper: Statement,
    derived: Statement,
    *,
    holds: bool,
    method: str,
    evidence: str,
    holds_on: str | None = None,
    corrected: Statement | None = None,
    proved_on: str | None = None,
) -> Claim:
    """Claim for a statement checked by a computation done by the caller.

    `holds` is that computation's outcome for the statement as printed. When it does
    not hold but does on a smaller domain `holds_on`, the verdict is domain-restricted;
    when a certificate proved it on `proved_on` and left the rest undecided (neither
    proved nor refuted), undecided; when it does not hold and `corrected` gives the
    true statement, an erratum; otherwise not-reproduced.
    """
    if holds:
        verdict = CONFIRMED
    elif proved_on:
        verdict = UNDECIDED
    elif holds_on:
        verdict = DOMAIN_RESTRICTED
    elif corrected is not None and text(corrected):
        verdict = ERRATUM
    else:
        verdict = NOT_REPRODUCED
    return Claim(
        id=id,
        section=section,
        title=title,
        paper=text(paper),
        derived=text(derived),
        method=method,
        verdict=verdict,
        evidence=evidence,
        corrected=None if holds or corrected is None else text(corrected) or None,
        domain=None if holds else proved_on or holds_on,
        paper_math=parts(paper),
        derived_math=parts(derived),
        corrected_math=None if holds or corrected is None else parts(corrected),
    )


def definition(id: str, section: str, title: str, paper: Statement, meaning: Statement, *, evidence: str) -> Claim:
    """Claim for a statement the paper makes by definition: recorded as a definition, not as a confirmed result.

    `meaning` says what the definition amounts to in the derivations' terms; `evidence`, where it is used.
    """
    return Claim(
        id=id,
        section=section,
        title=title,
        paper=text(paper),
        derived=text(meaning),
        method="definition",
        verdict=DEFINITION,
        evidence=evidence,
        paper_math=parts(paper),
        derived_math=parts(meaning),
    )


def rounds_to(value: object, printed: str) -> bool:
    """Is `printed` (a decimal string) the rounding of `value` to its number of decimals? 'inf' matches infinity."""
    if printed == "inf":
        return value == mpmath.inf or value == float("inf")
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    with mpmath.workdps(40):
        return bool(abs(mpmath.mpf(str(value)) - mpmath.mpf(printed)) <= mpmath.mpf(10) ** -decimals / 2 * (1 + mpmath.mpf(10) ** -20))


def ids_unique(claims: Iterable[Claim]) -> list[Claim]:
    claims = list(claims)
    seen: set[str] = set()
    for c in claims:
        if c.id in seen:
            raise ValueError(f"duplicate claim id {c.id}")
        seen.add(c.id)
    return claims

