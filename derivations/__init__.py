"""Symbolic re-derivation of the Orthoglide paper from eq. (1); the only writer of generated/.

Modules, one per section of the paper:
  model        eq. (1) and the shared symbols
  printed      the paper's printed forms, transcribed once
  kinematics   Section 2: eqs. (2)-(4)
  jacobian     Section 3: eqs. (5)-(7), Table 1
  claims       the claim record and its verdict rules
  codegen      printing expressions as numpy functions
  generate     writes generated/ (python -m derivations), or checks it (--check)
"""
