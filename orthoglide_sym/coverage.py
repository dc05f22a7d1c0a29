"""What of the paper the claim record must cover: every numbered equation (1)-(39), Tables 1-4, the
propositions, the Corollary and the numbers printed in Sections 5-6, each with the claims that check it.

A claim covers an item when its id is one of the item's ids or extends one with a suffix
(`eq4` is covered by `eq4-region`; `eq2` is not covered by `eq20`). Every item must be covered
(`missing` lists the ones that are not; the tests require it to be empty).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Item:
    """One checkable item of the paper: a label as the paper names it and the claim ids that check it."""

    label: str
    ids: tuple[str, ...]


def _equations() -> list[Item]:
    lettered = {28: "ab", 30: "ab", 36: "ab"}
    items = []
    for n in range(1, 40):
        for suffix in lettered.get(n, ("",)):
            items.append(Item(f"eq. ({n}{suffix})", (f"eq{n}{suffix}",)))
    return items


# The numbers printed in Sections 5-6 (and the figure captions there), each with the claim checking it.
NUMBERS = (
    Item("rho_SR = 0.1093, rho_RQ = 0.2240 (Section 5.2)", ("eq27-constants",)),
    Item("mu_min(rho_SR) = 0.3232, mu_min(rho_RQ) = 0.4210 (Section 5.2)", ("eq27-constants",)),
    Item("mu_min along phi_QQ from 1 to 2/3; end points (1, 1), (sqrt 0.5, sqrt 1.5)", ("eq28b",)),
    Item("mu_max along phi_RQ from 1 to infinity; end points (1, 1), (0, sqrt 1.5)", ("eq30b",)),
    Item("mu_min >= mu(rho_SR) ~ 0.32 for (32)", ("eq32",)),
    Item("mu* ~ 0.5387, rho_min(mu*) ~ 0.4892, rho_max(mu*) ~ 1.1700; mu* ~ 0.54 (Fig. 9)", ("mu-star",)),
    Item("strategy 1 singular for mu <= 1 - sqrt(sqrt 1.5 - 1) ~ 0.53 (Section 5.3)", ("sec5.3-threshold",)),
    Item("strategy 2 out of specification for mu < 0.54 (Section 5.3)", ("sec5.3-strategy2-0.54",)),
    Item("J-Space0: [0.4082, 1.1785], 0.7703, [0.50, 2.16]", ("sec6-J-Space0",)),
    Item("C-Space0: [-0.4082, 0.2357], 0.6440, [0.50, 2.00]", ("sec6-C-Space0",)),
    Item("J-Space1: [0.4082, 1.2357], 0.8275, [0.50, inf[", ("sec6-J-Space1",)),
    Item("software limit rho_x + rho_y + rho_z <= 3 rho(Q+): [0.50, 2.16]", ("sec6-software-limit",)),
    Item("C-Space2: [-0.4082, 0.1785], 0.5868, [0.50, 2.00]", ("sec6-C-Space2",)),
    Item("J-Space3: [0.4472, 1.1785], 0.7313, [0.52, 2.00]", ("sec6-J-Space3",)),
    Item("C-Space3: [-0.3884, 0.1785], 0.5669, [0.52, 1.87]", ("sec6-C-Space3",)),
    Item("scaling factors 1.553, 1.704, 1.764", ("sec6-scaling",)),
    Item("strategy 1 about 12% shorter than strategy 3", ("sec6-12-percent",)),
    Item("prototype: links 310.6, 340.9, 352.8 mm; rho in [126.8, 383.8] mm; 3 rho(Q*) = 1098.1 mm", ("sec6-prototype",)),
    Item("prototype: [0.50, 2.00] in the cube, [0.50, 2.16] outside", ("sec6-C-Space0", "sec6-software-limit")),
    Item("encoder offset 5 mm: [0.50, 2.42]; 10 mm: [0.50, 3.42]", ("sec6-encoder-offset",)),
)

PAPER_ITEMS: tuple[Item, ...] = (
    *_equations(),
    Item("Fig. 3: W0 is 97.2% of the sphere volume", ("fig3-volume",)),
    *(Item(f"Table {n}", (f"table{n}",)) for n in (1, 2, 3, 4)),
    Item("Proposition 1", ("prop1",)),
    Item("Proposition 2", ("prop2",)),
    Item("Corollary", ("corollary",)),
    *NUMBERS,
)

def covers(claim_id: str, item_id: str) -> bool:
    return claim_id == item_id or claim_id.startswith(item_id + "-")


def coverage(claims: list[dict[str, Any]]) -> list[tuple[Item, list[str]]]:
    """Each paper item with the ids of the claims covering it (empty: not in the record)."""
    ids = [c["id"] for c in claims]
    return [(item, [c for c in ids if any(covers(c, i) for i in item.ids)]) for item in PAPER_ITEMS]


def missing(claims: list[dict[str, Any]]) -> list[Item]:
    """Items without a claim."""
    return [item for item, found in coverage(claims) if not found]
