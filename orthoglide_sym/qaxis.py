"""The Q-axis technique of Section 4: joint limits from one dexterity bound along the bisector.

Exactly one criterion is given (`criteria`): a lower bound on the manipulability (10), an upper
bound on the condition number (12), or bounds on the velocity transmission factor (15),
symmetric [mu, 1/mu] or general [mu_min, mu_max]. The admissible chi form [chi1, chi2] (chi1 < 0 < chi2);
its ends are the points Q+ (chi1: rho_max, p_max) and Q- (chi2: rho_min, p_min), since
rho(chi) and p(chi) decrease (Section 3.2).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from .criteria import Criterion, criterion
from .errors import InputError
from .generated import dexterity as _gen
from .generated import jacobian as _gen_jacobian
from .validate import in_interval, length

__all__ = ["qaxis_limits", "qaxis_point", "QAxisLimits", "QAxisPoint"]


@dataclass(frozen=True)
class QAxisPoint:
    """A point p (1,1,1), rho (1,1,1) of the Q-axis with its dexterity indices."""

    chi: float
    rho: float
    p: float
    manipulability: float  # eq. (8)
    condition: float  # eq. (13)
    transmission_min: float  # smallest of |J^-1 e|^-1 over unit e, eq. (15)
    transmission_max: float  # largest


@dataclass(frozen=True)
class QAxisLimits:
    """Joint and Cartesian limits given by a dexterity criterion on the Q-axis (Section 4)."""

    criterion: str  # "manipulability", "condition" or "transmission"
    bounds: tuple[float, ...]  # (Delta,), (delta,) or (lambda_min, lambda_max)
    L: float
    q_plus: QAxisPoint  # chi1: rho_max, p_max
    q_minus: QAxisPoint  # chi2: rho_min, p_min

    @property
    def chi1(self) -> float:
        return self.q_plus.chi

    @property
    def chi2(self) -> float:
        return self.q_minus.chi

    @property
    def rho_min(self) -> float:
        return self.q_minus.rho

    @property
    def rho_max(self) -> float:
        return self.q_plus.rho

    @property
    def p_min(self) -> float:
        return self.q_minus.p

    @property
    def p_max(self) -> float:
        return self.q_plus.p

    def to_dict(self) -> dict[str, Any]:
        ends = {k: getattr(self, k) for k in ("chi1", "chi2", "rho_min", "rho_max", "p_min", "p_max")}
        return {"criterion": self.criterion, "bounds": list(self.bounds), "L": self.L, **ends,
                "q_plus": asdict(self.q_plus), "q_minus": asdict(self.q_minus)}


TOO_LOOSE = "too loose for double precision: Q+ or Q- rounds onto a singularity (chi = -1/2 or 1)"

_CHI_RANGE = {
    "manipulability": _gen.chi_range_from_manipulability,  # eq. (10), corrected chi2
    "condition": _gen.chi_range_from_condition,  # eq. (13)
    "transmission": _gen.chi_range_from_transmission,  # eq. (16), corrected
}


def qaxis_limits(
    *,
    mu: Any = None,
    mu_min: Any = None,
    mu_max: Any = None,
    manipulability: Any = None,
    condition: Any = None,
    transmission: Any = None,
    L: Any = 1.0,
) -> QAxisLimits:
    """Joint limits [rho_min, rho_max] and Cartesian limits [p_min, p_max] on the Q-axis (Section 4).

    Give exactly one criterion (`criteria.criterion`): `mu` (or `transmission`) in (0, 1) (the factors in
    [mu, 1/mu], eq. 15), `mu_min` in (0, 1) with `mu_max` > 1, `manipulability` = Delta in (0, 1)
    (w >= Delta, eq. 10), or `condition` = delta > 1 (cond <= delta, eq. 12). Raises InputError naming
    the offending argument.
    """
    L = length("L", L)
    spec = criterion(mu=mu, mu_min=mu_min, mu_max=mu_max, manipulability=manipulability, condition=condition, transmission=transmission)
    return limits_for(spec, L)


def limits_for(spec: Criterion, L: float = 1.0) -> QAxisLimits:
    """The Q-axis limits of a checked specification."""
    chi1, chi2 = (float(c) for c in _CHI_RANGE[spec.index](*spec.bounds))
    if not (-0.5 < chi1 and chi2 < 1):  # also NaN, from a subnormal bound
        raise InputError(f"{spec.names} {TOO_LOOSE}")
    return QAxisLimits(spec.index, spec.bounds, L, q_plus=qaxis_point(chi1, L), q_minus=qaxis_point(chi2, L))


def qaxis_point(chi: float, L: float = 1.0) -> QAxisPoint:
    """The Q-axis point of parameter chi in (-1/2, 1) with its indices (8), (13), (15)."""
    chi = in_interval("chi", chi, -0.5, 1)
    L = length("L", L)
    factors = [float(f) for f in _gen.qaxis_transmission_factors(chi)]
    return QAxisPoint(
        chi=chi,
        rho=float(_gen_jacobian.qaxis_rho_from_chi(chi, L)),
        p=float(_gen_jacobian.qaxis_p_from_chi(chi, L)),
        manipulability=float(_gen.qaxis_manipulability(chi)),
        condition=float(_gen.qaxis_condition_number(chi)),
        transmission_min=min(factors),
        transmission_max=max(factors),
    )
