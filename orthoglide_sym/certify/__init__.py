"""Proofs by rigorous enclosure: ball arithmetic with python-flint's `arb`.

Sampled checks find counterexamples and prove nothing; every number here is an `arb` ball
certified to contain the true value, so a comparison that is True is a proof.

* Constants (Sections 5.2-5.3): each is the root of the equation it solves, enclosed by the
  interval Newton operator N(X) = m - f(m)/f'(X) (f' enclosed over X by `arb_series`
  automatic differentiation): 0 not in f'(X) and N(X) inside X prove a unique root in X,
  and it lies in N(X). Derived constants are the defining formula evaluated on that ball.
* Proposition 1 and the Corollary: branch and bound over boxes of (mu, t), p = p_min(mu) +
  t (p_max(mu) - p_min(mu)), t in [0, 1]^3. A box is certified when M - mu^2 I and
  mu^-2 I - M, M = J^-1 J^-T, have positive leading principal minors (Sylvester) for every
  point of the box: the singular values of J^-1, hence the transmission factors (their
  reciprocals), lie in (mu, 1/mu). The bounds are attained at the vertices Q+ (and Q- for
  Prop. 1, Q- for the Corollary when mu >= mu*), so boxes touching those vertices cannot be
  decided strictly; at the smallest size they are tried with the bounds relaxed by a factor
  (1 - eps) and reported as such, never counted as proofs of the exact statement.
  The cube, the vertices and the factors are symmetric under permutations of the axes
  (M(P p) = P M(p) P^T), so only boxes meeting t_x <= t_y <= t_z are processed.

L = 1 throughout. python-flint is an optional dependency (extra `certify`): the rest of the
runtime imports without it.
"""

from __future__ import annotations

from .balls import FlintMissingError
from .constants import Enclosure, enclose_constants
from .singularity import SingularityReport, certify_singularity_free, prototype_singularity
from .transmission import KINDS, MAX_DEPTH, MU_RANGE, BoxReport, certify_transmission

__all__ = [
    "enclose_constants",
    "certify_transmission",
    "certify_singularity_free",
    "prototype_singularity",
    "Enclosure",
    "BoxReport",
    "SingularityReport",
    "FlintMissingError",
    "KINDS",
    "MAX_DEPTH",
    "MU_RANGE",
]
