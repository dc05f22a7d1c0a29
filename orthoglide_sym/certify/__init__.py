"""Proofs by rigorous enclosure: ball arithmetic with python-flint's `arb`.

Sampled checks find counterexamples and prove nothing; every number here is an `arb` ball
certified to contain the true value, so a comparison that is True is a proof.

* Constants (Sections 5.2-5.3): each is the root of the equation it solves, enclosed by the
  interval Newton operator N(X) = m - f(m)/f'(X) (f' enclosed over X by `arb_series`
  automatic differentiation): 0 not in f'(X) and N(X) inside X prove a unique root in X,
  and it lies in N(X). Derived constants are the defining formula evaluated on that ball.
* Proposition 1 and the Corollary (`transmission`): branch and bound over boxes of (mu, t) of the
  cube, closed by second-order Taylor models (`taylor`) of two matrices congruent to M - mu^2 I and
  mu^-2 I - M, of their Schur complements in the symmetric basis, and by expansions from the
  vertices where the bounds are attained.
* Proposition 2 (`largest_cube`): branch and bound over (mu, corner of the cube) with a lemma for
  the cubes around the origin.
* Each of the three is a certificate of leaves (`leaves`): exact rational boxes with the test that
  closed them, re-verified without searching by `check_record` (`orthoglide certify --check`).

L = 1 throughout. python-flint is an optional dependency (extra `certify`): the rest of the
runtime imports without it.
"""

from __future__ import annotations

from .balls import FlintMissingError
from .check import Checked, check_record
from .constants import Enclosure, enclose_constants
from .largest_cube import certify_largest_cube
from .leaves import CertificateError, Search
from .singularity import SingularityReport, certify_singularity_free, prototype_singularity
from .transmission import DOMAIN, KINDS, certify_transmission

__all__ = [
    "enclose_constants",
    "certify_transmission",
    "certify_largest_cube",
    "certify_singularity_free",
    "prototype_singularity",
    "check_record",
    "Enclosure",
    "Search",
    "Checked",
    "SingularityReport",
    "CertificateError",
    "FlintMissingError",
    "KINDS",
    "DOMAIN",
]
