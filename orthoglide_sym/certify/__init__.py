"""Proofs by rigorous enclosure: ball arithmetic with python-flint's `arb`, on code generated from the derivations.

Sampled checks find counterexamples and prove nothing; every number here is an `arb` ball (or a
Taylor model built of balls) certified to contain the true value, so a comparison that is True is a
proof. Every formula evaluated comes from generated/enclosures.py (derivations/enclosures.py); a test
scans this package for formulas typed by hand.

The engine (each module's docstring says what its primitives prove):
  boxes     exact rational boxes, and domains: a box, a linear cut, a permutation symmetry
  taylor    second-order Taylor models over a box (what the generated code computes when fed boxes)
  gradient  forward-mode first derivatives of the generated code (the vertex expansions)
  matrices  M = J^-1 J^-T and N = J^T J at points and over boxes, Cartesian or joint coordinates:
            point balls, derivative enclosures (mean-value form in all variables), Taylor models
  spectra   eigenvalue bounds of ball matrices: Sylvester, Rayleigh quotients, Weyl's inequality
  definite  positive definiteness of sign (A(x) - s I) over a whole box (Weyl, second order)
  logic     three-valued outcomes: proved, refuted, undecided
  optimise  branch and bound for the global extreme of lambda_max over a domain
The applications:
  extremes  certified global extremes of the transmission factors, manipulability and condition
            number over the joint box W_rho (optionally cut) or the Cartesian cube W_p
  indices   mu_min and mu_max over W_rho (`orthoglide indices --certify`)
  designs   the designs of Table 3 on their cubes and joint spaces (`orthoglide design --certify`)
  sections  the switch points of (27), the shortfall of its point formula, the branch conditions
  constants the named constants of Sections 5.2-5.3, by interval Newton
  transmission  Proposition 1 and the Corollary, by branch and bound over (mu, t): second-order Taylor
                models of two matrices congruent to M - mu^2 I and mu^-2 I - M, of their Schur complements
                in the symmetric basis, and expansions from the vertices where the bounds are attained
  largest_cube  Proposition 2, by branch and bound over (mu, corner of the cube), a lemma around C*
  leaves        certificates of leaves: exact rational boxes with the test that closed them, re-verified
                without searching (`check_record`, `orthoglide certify --check`)
  singularity   parallel and serial singularities of a joint box

L = 1 throughout. python-flint is an optional dependency (extra `certify`): the rest of the
runtime imports without it.
"""

from __future__ import annotations

from .balls import FlintMissingError
from .check import Checked, check_record
from .constants import Enclosure, enclose_constants
from .designs import StrategyCertificate, certify_design
from .extremes import CertifiedExtreme, extreme
from .indices import CertifiedIndices, certify_indices
from .largest_cube import certify_largest_cube
from .leaves import CertificateError, Search
from .singularity import SingularityReport, certify_singularity_free, prototype_singularity
from .transmission import DOMAIN, KINDS, certify_transmission

__all__ = [
    "enclose_constants",
    "extreme",
    "certify_indices",
    "certify_design",
    "certify_transmission",
    "certify_largest_cube",
    "certify_singularity_free",
    "prototype_singularity",
    "check_record",
    "Enclosure",
    "Search",
    "Checked",
    "CertifiedExtreme",
    "CertifiedIndices",
    "StrategyCertificate",
    "SingularityReport",
    "CertificateError",
    "FlintMissingError",
    "KINDS",
    "DOMAIN",
]
