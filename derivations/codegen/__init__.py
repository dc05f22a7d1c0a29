"""Printing derived SymPy expressions as code: Python (numpy, mpmath, python-flint arb) and C99.

`source` defines what is printed: a `Function` (an expression, a tuple of them or a matrix, of
named arguments) and a `Program` (input arrays, checked steps, output arrays, for controllers);
`python` prints modules of both (programs in numpy only), `c` prints the C target from programs,
`compensated` expands a polynomial into error-free double-double operations for both targets.
"""

from .c import CModule
from .python import header, render_function, render_module
from .source import Arg, Compensated, ExponentScale, Function, Let, Module, Out, Parameter, Program, Refine, Require, Status

__all__ = [
    "Arg",
    "CModule",
    "Compensated",
    "ExponentScale",
    "Function",
    "Let",
    "Module",
    "Out",
    "Parameter",
    "Program",
    "Refine",
    "Require",
    "Status",
    "header",
    "render_function",
    "render_module",
]
