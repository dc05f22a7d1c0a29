"""Symbolic re-derivation of the Orthoglide paper from eq. (1); the only writer of generated/.

Modules, one per section of the paper:
  model            eq. (1) and the shared symbols
  printed          the paper's printed forms, transcribed once
  kinematics       Section 2: eqs. (1)-(4)
  jacobian         Section 3: eqs. (5)-(7), Table 1, the singular surfaces
  dexterity        Section 4: eqs. (8)-(16)
  critical_points  Section 5.1: eqs. (17)-(26)
  global_indices   Section 5.2: eqs. (27)-(36), mu* and the named constants
  cube             Section 5.3: the joint range a cube spans (39), the largest cube in a joint box (Proposition 2)
  strategies       Sections 5.3-6: eqs. (37)-(39), Propositions 1-2, Corollary, Tables 3-4, the prototype
  transmission     the characteristic polynomial of J^-1 J^-T (fast kernels); Fig. 3, Table 2, encoder offsets
  certified        the ball-arithmetic certificates of derivations/certificates.json
Support:
  claims           the claim record and its verdict rules
  codegen          printing expressions as numpy functions
  numeric          numpy versions of the derived kinematics for numeric checks; the search over a whole box
  ranges           the extremes over a box that the claims rely on (today the search; certificates replace it there)
  evidence         `python -m derivations.evidence`: the stored numeric evidence (derivations/evidence.json)
  generate         writes generated/ (python -m derivations), or checks it (--check)
"""
