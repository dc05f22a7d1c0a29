"""Boxes and seconds of the certificates behind `orthoglide indices --certify` at three joint boxes and `orthoglide design
--certify` on the prototype (Section 6: a 200 mm cube, mu in [1/2, 2], all three strategies). Not a test.

Run: .venv/bin/python benchmarks/certify_extremes.py
Each line times one call of the function the command calls (certify_indices, certify_design: the command adds the fast
search and the printing, well under a second) and counts the boxes the branch and bound evaluated, over all extremes.
"""

import time

from orthoglide_sym import design
from orthoglide_sym.certify import certify_design, certify_indices

INDICES = [(0.6, 1.1), (0.2397, 1.2), (0.1, 1.0)]


def indices_row(rho_min: float, rho_max: float) -> str:
    start = time.perf_counter()
    c = certify_indices(rho_min, rho_max)
    seconds = time.perf_counter() - start
    extremes = (("mu_min", c.mu_min), ("mu_max", c.mu_max))
    widths = ", ".join(f"{name} {float(e.width):.1e}" if e.width is not None else f"{name} unbounded" for name, e in extremes)
    return (f"indices --rho-min {rho_min} --rho-max {rho_max} --certify: {seconds:.1f} s, {c.mu_min.boxes + c.mu_max.boxes} boxes "
            f"(mu_min {c.mu_min.boxes}, mu_max {c.mu_max.boxes}); widths {widths}; complete {c.complete}")


def design_row() -> str:
    d = design.design(200.0, mu=0.5)
    start = time.perf_counter()
    certificates = certify_design(d)
    seconds = time.perf_counter() - start
    spaces = [space for c in certificates for space in (c.cube, c.joint_space, c.limited) if space is not None]
    boxes = sum(e.boxes for space in spaces for e in space.extremes.values())
    verdicts = "; ".join(f"#{c.strategy} holds {c.holds}, strict {c.strict}, slack {c.as_dict()['slack']}" for c in certificates)
    return f"design --cube 200 --mu 0.5 --certify: {seconds:.1f} s, {boxes} boxes; {verdicts}"


if __name__ == "__main__":
    for rho_min, rho_max in INDICES:
        print(indices_row(rho_min, rho_max), flush=True)
    print(design_row(), flush=True)
