"""The C target: the checked programs of the derivations, in one header and one source file.

`python -m derivations` prints it into generated/c/ (orthoglide.h, orthoglide.c and example.c);
`orthoglide codegen --target c --out DIR` copies those files for users who do not clone the
repository.
"""

from __future__ import annotations

from . import checks, jacobian, kinematics, transmission
from .codegen import CModule

DOC = """\
The Orthoglide's kinematics for controllers, in C99, printed from the same derivations as the numpy
code (eqs. (3)-(6) of Pashkevich, Wenger, Chablat, and the transmission factors of Section 4.3).

Depends on <math.h> only (link with -lm); no allocation, no global state: every function is
reentrant. Lengths are in any one unit. Every function returns ORTHOGLIDE_OK (0) or the status of
the first check that failed, with the tolerances of the Python runtime (orthoglide_sym), and
writes its outputs only on success. Build: cc -std=c99 -O2 -c orthoglide.c"""

EXAMPLE_DOC = """\
A minimal controller loop: the joint values along a trajectory of the tool point (eq. 3).

The tool point runs once around a circle of radius 0.3 L in the plane z = 0.1 L, sampled at
1 kHz for one second; every step prints t and rho. Build and run:
    cc -std=c99 -O2 example.c orthoglide.c -lm -o example && ./example"""

EXAMPLE = """\
int main(void) {
  const double L = 1.0;  // link length, in the unit of the trajectory
  const double pi = 3.14159265358979323846;
  const int steps = 1000;
  for (int k = 0; k <= steps; k++) {
    const double t = (double)k / steps;  // seconds
    const double p[3] = {0.3 * L * cos(2 * pi * t), 0.3 * L * sin(2 * pi * t), 0.1 * L};
    double rho[3];
    const int status = orthoglide_inverse_kinematics(p, L, rho);
    if (status != ORTHOGLIDE_OK) {
      fprintf(stderr, "step %d: %s\\n", k, orthoglide_status_message(status));
      return 1;
    }
    printf("%.3f %.17g %.17g %.17g\\n", t, rho[0], rho[1], rho[2]);
  }
  return 0;
}
"""


def module() -> CModule:
    return CModule(
        name="orthoglide",
        source="controller",
        doc=DOC,
        prefix="orthoglide",
        parameters=checks.PARAMETERS + jacobian.PARAMETERS + transmission.PARAMETERS,
        statuses=checks.STATUSES,
        programs=(
            kinematics.ik_program(),
            kinematics.dk_program(),
            jacobian.inverse_jacobian_program(),
            jacobian.jacobian_program(),
            transmission.kernel_program(),
        ),
        example=EXAMPLE,
        example_doc=EXAMPLE_DOC,
    )
