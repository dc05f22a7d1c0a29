"""The checks every target makes, defined once: tolerances, domain bounds and status codes.

The programs of `kinematics`, `jacobian` and `transmission` state their requirements in these
names; the numpy target returns the status of each point, the C target returns it, and the
runtime turns a status into its exception (OrthoglideError subclasses). The tolerances apply to
quantities linear in the distance to the singular surface they measure: a radicand of eq. (3)
over L^2 (the squared cosine of a bar's angle to its axis) and det J^-1 of eq. (6).
"""

from __future__ import annotations

import sys
from collections.abc import Iterable

import sympy as sp

from .codegen import Module, Parameter, Program, Require, Status
from .codegen.source import walk

SINGULAR_TOLERANCE = Parameter(
    sp.Symbol("SINGULAR_TOLERANCE"),
    sp.Float(1e-12),
    "Relative size below which a pose counts as singular: a radicand of eq. (3) over L^2 (serial), |det J^-1| (parallel).",
)
SMALLEST_JOINT = Parameter(sp.Symbol("SMALLEST_JOINT"), sp.Float(1e-50), "Smallest joint value of eq. (4), relative to L.")
MAX_LENGTH = Parameter(sp.Symbol("MAX_LENGTH"), sp.Float(1e150), "Largest accepted length (L, a cube edge): squares and products of lengths stay finite.")
LARGEST = Parameter(sp.Symbol("LARGEST_DOUBLE"), sp.Float(sys.float_info.max), "The largest finite double: |x| <= it fails for inf and NaN.")
PARAMETERS = (SINGULAR_TOLERANCE, SMALLEST_JOINT, MAX_LENGTH, LARGEST)

INVALID_INPUT = Status("INVALID_INPUT", 1, "an argument is not finite or lies outside its domain")
OUTSIDE_WORKSPACE = Status("OUTSIDE_WORKSPACE", 2, "no kinematic solution: the point is outside the cylinders C_L, or the joint values outside R_L")
SERIAL_SINGULARITY = Status("SERIAL_SINGULARITY", 3, "a serial singularity: a bar within tolerance of orthogonal to its prismatic axis")
PARALLEL_SINGULARITY = Status("PARALLEL_SINGULARITY", 4, "a parallel singularity: |det J^-1| within tolerance of 0")
STATUSES = (INVALID_INPUT, OUTSIDE_WORKSPACE, SERIAL_SINGULARITY, PARALLEL_SINGULARITY)

TOL, SMALL, BIG, LARGE = (p.symbol for p in PARAMETERS)


def finite(*symbols: sp.Symbol) -> sp.Basic:
    """All of `symbols` finite (false for NaN and inf)."""
    return sp.And(*(sp.Abs(s) <= LARGE for s in symbols))


def imports(programs: Iterable[Program], *others: tuple[str, tuple[Parameter, ...]]) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """The names these programs use from generated/checks.py and from the `others` (module, parameters), as Module.imports."""
    used: set[str] = set()
    for program in programs:
        for step in walk(program.steps):
            if isinstance(step, Require):
                used.add(step.status.name)
            for e in _expressions(step):
                used |= {s.name for s in e.free_symbols}
        used |= {s.name for o in program.outputs for v in o.values for s in v.free_symbols}
    sources = (("checks", PARAMETERS + STATUSES), *others)
    found = tuple((name, tuple(sorted(used & {p.name for p in items}))) for name, items in sources)
    return tuple((name, names) for name, names in found if names)


def _expressions(step: object) -> list[sp.Basic]:
    if hasattr(step, "pairs"):
        return [v for _, v in step.pairs]  # type: ignore[attr-defined]
    if hasattr(step, "value"):
        return [step.value]  # type: ignore[attr-defined]
    return [step.condition]  # type: ignore[attr-defined]


def module() -> Module:
    return Module(
        name="checks",
        source="checks",
        doc="The tolerances, domain bounds and status codes shared by the checked programs and the C target.",
        parameters=PARAMETERS,
        statuses=STATUSES,
    )
