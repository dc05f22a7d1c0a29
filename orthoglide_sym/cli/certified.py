"""What `indices --certify` and `design --certify` print: the certified enclosures, as JSON and as prose."""

from __future__ import annotations

from typing import Any

from ..certify.extremes import CertifiedExtreme


def interval_text(e: CertifiedExtreme) -> str:
    """'[lower, upper]' outward-rounded, or 'unbounded' with the reason."""
    i = e.interval()
    if i["upper"] is None:
        return "unbounded (a parallel singularity)" if e.witness is not None else f"[{i['lower']}, unbounded] (no upper bound proved)"
    return f"[{i['lower']}, {i['upper']}]"


def budget_note(e: CertifiedExtreme) -> str:
    return "" if e.complete else f" (box budget spent after {e.boxes} boxes: wider than asked, still proved)"


def certified_indices(rho_min: float, rho_max: float, L: float) -> tuple[dict[str, Any], list[str]]:
    """(the "certified" JSON entry, the text lines) for `indices --certify`."""
    from ..certify import certify_indices

    c = certify_indices(rho_min, rho_max, L)
    data: dict[str, Any] = c.as_dict()
    seconds = c.mu_min.seconds + c.mu_max.seconds
    lines = [
        f"certified (arb branch and bound over the exact joint box, {c.mu_min.boxes + c.mu_max.boxes} boxes, {seconds:.1f} s):",
        f"  mu_min in {interval_text(c.mu_min)}{budget_note(c.mu_min)}",
        f"  mu_max in {interval_text(c.mu_max)}{budget_note(c.mu_max)}",
    ]
    return data, lines


def _excess(space: Any, bounds: dict[str, Any]) -> str:
    """Each bound the set's enclosure reaches beyond: by at most how much, and by at least how much where the enclosure lies
    wholly beyond it (then the excess is proved, not only possible)."""
    from ..certify.balls import scientific_down, scientific_up

    words = []
    for k, v in space.exceeds_by.items():
        e = space.extremes[k]
        proved = bounds[k] - e.upper if k.endswith("_min") else e.lower - bounds[k]  # > 0: the whole enclosure is beyond the bound
        if v is None:
            words.append(f"{k} may exceed its bound by any amount")
        elif proved > 0:
            words.append(f"{k} exceeds its bound (proved) by {scientific_down(proved)} to {scientific_up(v)}")
        else:
            words.append(f"{k} may exceed its bound by at most {scientific_up(v)}")
    return ", ".join(words)


def _specified(extremes: dict[str, CertifiedExtreme]) -> str:
    """The specification's own index when it is not the transmission factor: its certified extreme."""
    words = {"manipulability_min": "smallest manipulability", "condition_max": "largest condition number"}
    return "".join(f", {words[k]} in {interval_text(e)}" for k, e in extremes.items() if k in words)


def _verdict(c: Any) -> str:
    """The cube's verdict in words: strict, within the rounding slack, or not proved (by how much)."""
    if c.strict:
        return "the bounds hold strictly on the whole cube"
    if c.holds:
        return f"the bounds hold on the whole cube up to binary64 rounding ({_excess(c.cube, c.bounds)})"
    return "the bounds are not proved on the whole cube: " + _excess(c.cube, c.bounds)


def certified_design(design: Any) -> tuple[list[dict[str, Any]], list[str]]:
    """(one "certificate" JSON entry per strategy, the text lines) for `design --certify`."""
    from ..certify.designs import STATEMENT, certify_design

    certificates = certify_design(design)
    lines = [f"certified: {STATEMENT}."]
    for c in certificates:
        cube, joint = c.cube.extremes, c.joint_space.extremes
        verdict = _verdict(c)
        lines.append(f"  #{c.strategy} cube:  mu in {interval_text(cube['mu_min'])} ... {interval_text(cube['mu_max'])}{_specified(cube)}; {verdict}")
        regular = c.joint_space.singularity
        state = "regular" if regular and regular.regular else "singular" if regular and regular.singular_point else "undecided"
        beyond = f"; beyond the bounds: {_excess(c.joint_space, c.bounds)}" if c.joint_space.exceeds_by else ""
        lines.append(f"     W_rho: mu in {interval_text(joint['mu_min'])} ... {interval_text(joint['mu_max'])}; {state}{beyond}")
        if c.limited is not None:
            limited = c.limited.extremes
            lines.append(f"     W_rho under the software limit: mu in {interval_text(limited['mu_min'])} ... {interval_text(limited['mu_max'])}")
    return [c.as_dict() for c in certificates], lines
