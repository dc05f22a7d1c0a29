"""Positive definiteness of a matrix function over a whole box: the tests the proofs of bounds rest on.

For A(x) = sign (f(x) - shift I) (f = M gives the bound M - mu^2 I > 0, i.e. every transmission
factor below 1/mu; f = M, sign -1, shift mu^-2 gives mu^-2 I - M > 0, every factor above mu):

* `weyl_definite`: Weyl's inequality lambda_min(A(x)) >= lambda_min(A(c)) - ||A(x) - A(c)||_F, the
  deviation bounded by the mean-value form in all variables (`matrices.mean_value_deviation`), and
  lambda_min(A(c)) > delta checked by Sylvester's criterion on the point matrix A(c) - delta I.
* `taylor_definite`: the second-order form: lambda_min(A(c) + sum G_k d_k) > ||E||_F at every vertex d of
  the box (lambda_min of an affine family is concave in d, so that is its minimum over the box), with the
  Taylor model of `matrices.taylor_model`. Much sharper on small boxes near a bound.

Both are three-valued: PROVED for every point of the box, REFUTED when A at the centre of the box is
certainly not positive definite (a witness inside the box), UNDECIDED otherwise.
"""

from __future__ import annotations

from typing import Any

from .balls import precision
from .boxes import Box
from .logic import Outcome
from .matrices import MatrixFunction, at_point, mean_value_deviation, taylor_model
from .spectra import exceeds, positive_definite, shifted
from .taylor import Undefined

PREC = 128


def _oriented(a: Any, shift: Any, sign: int) -> list[list[Any]]:
    return shifted(a, shift, 1 if sign > 0 else -1)


def _refuted_at_centre(f: MatrixFunction, box: Box, shift: Any, sign: int) -> bool:
    centre = at_point(f, box.centre())
    return centre is not None and positive_definite(_oriented(centre, shift, sign)) is Outcome.REFUTED


def weyl_definite(f: MatrixFunction, box: Box, shift: Any, sign: int = 1) -> Outcome:
    """sign (f(x) - shift I) > 0 on the box, by Weyl's inequality and the mean-value form (module docstring)."""
    with precision(PREC):
        centre = at_point(f, box.centre())
        if centre is None:
            return Outcome.UNDECIDED
        a = _oriented(centre, shift, sign)
        if positive_definite(a) is Outcome.REFUTED:
            return Outcome.REFUTED
        deviation = mean_value_deviation(f, box)
        if not deviation.is_finite():
            return Outcome.UNDECIDED
        return Outcome.PROVED if exceeds(a, deviation) is Outcome.PROVED else Outcome.UNDECIDED


def taylor_definite(f: MatrixFunction, box: Box, shift: Any, sign: int = 1) -> Outcome:
    """sign (f(x) - shift I) > 0 on the box, by the second-order Taylor-model bound at the vertices (module docstring)."""
    with precision(PREC):
        if _refuted_at_centre(f, box, shift, sign):
            return Outcome.REFUTED
        try:
            model = taylor_model(f, box)
        except Undefined:
            return Outcome.UNDECIDED
        error = model.error_norm()
        c = box.centre()
        for v in box.corners():
            a = _oriented(model.linear([p - q for p, q in zip(v, c)]), shift, sign)
            if exceeds(a, error) is not Outcome.PROVED:
                return Outcome.UNDECIDED
        return Outcome.PROVED
