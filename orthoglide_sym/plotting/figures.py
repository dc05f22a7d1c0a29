"""The paper's figures drawn with matplotlib (the optional extra `figures`), from `data`.

Each `figN(ax=None, ...)` draws into the given Axes (`axes`, a pair, for Fig. 3) or into a new figure,
and returns the Figure. New figures come from pyplot, so that they show in Jupyter and with plt.show();
no backend is chosen here. `write_figures` draws them on figures of their own, outside pyplot (no
backend at all), and writes PNG and SVG, each file whole or not at all, the SVG byte for byte the same
on every run (a fixed hash salt, no date).
"""

from __future__ import annotations

import io
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from contextvars import ContextVar
from functools import cache
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from ..atomic import write_atomic
from ..constants import value
from . import data as fd

FORMATS = ("png", "svg")
SVG_SALT = "orthoglide-sym"  # matplotlib's svg.hashsalt: the ids of an SVG file, the same on every run
_PYPLOT: ContextVar[bool] = ContextVar("pyplot", default=True)

# --draft: coarser parameters for each figure (for tests too), every curve still smooth; the defaults are the functions' own
DRAFT: dict[str, dict[str, Any]] = {
    "fig3": {"n": 121}, "fig5": {"n": 120}, "fig6": {"n": 120}, "fig7": {"n": 120},
    "fig9a": {"fine": (81, 51), "searched": (5, 8)}, "fig9b": {"fine": (81, 51)}, "fig10": {"n": 20}, "fig11a": {"n": 120}, "fig11b": {"n": 120},
}

OFF_COLOUR = "#fde0dd"  # Fig. 9a: where the paper's point formula misses the exact mu_min
RHO_MIN, RHO_MAX, MU = r"$\rho_{\min}$", r"$\rho_{\max}$", r"$\mu$"
BORDER_LABELS = {"rho_SR": r"$\rho_{SR}$", "rho_RQ": r"$\rho_{RQ}$", "phi_QQ, eq. (28)": r"$\varphi_{QQ}$, eq. (28)",
                 "phi_RQ, eq. (30)": r"$\varphi_{RQ}$, eq. (30)"}
LINE_LABELS = {"W_rho, eq. (36)": r"over $W_\rho$, eq. (36)", "Q-axis only, eq. (16)": "on the Q-axis only, eq. (16)"}


def _new(ncols: int, figsize: tuple[float, float]) -> tuple[Figure, list[Axes]]:
    """A new figure with `ncols` axes side by side: from pyplot, or detached from it inside `write_figures`."""
    if _PYPLOT.get():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=figsize, layout="constrained")
    else:
        fig = Figure(figsize=figsize, layout="constrained")
    return fig, list(np.atleast_1d(fig.subplots(1, ncols)))


def _axes(ax: Axes | None, figsize: tuple[float, float]) -> Axes:
    return ax if ax is not None else _new(1, figsize)[1][0]


def _figure(ax: Axes) -> Figure:
    """The (root) figure of the axes, also when they sit in a subfigure."""
    fig = ax.figure
    return fig if isinstance(fig, Figure) else fig.figure


# ---------------------------------------------------------------------------- Fig. 3


def fig3(axes: Sequence[Axes] | None = None, *, n: int = 301) -> Figure:
    """Fig. 3: W0 on two planes through the Q-axis, bordered by the zero contour of its margin (`data.workspace_margin`)."""
    slices = fd.fig3_slices(n)
    chosen = list(axes) if axes is not None else _new(len(slices), (10, 5))[1]
    angle = np.linspace(0, 2 * np.pi, 400)
    for ax, s in zip(chosen, slices):
        ax.contourf(s.s, s.t, s.margin, levels=[0, np.inf], colors=["#9ecae1"])
        ax.contour(s.s, s.t, s.margin, levels=[0], colors=["#08519c"], linewidths=1.0)
        ax.plot(np.cos(angle), np.sin(angle), color="black", linewidth=0.8)
        for label, (x, y) in s.points.items():
            ax.plot(x, y, "ko", markersize=3)
            ax.annotate(f"$P_{label[1]}$" if label != "O" else "$O$", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=9)
        ax.set(aspect="equal", title=f"$W_0$ in the {s.name}", xlabel="$s$ (along $u$, units of $L$)", ylabel="$t$ (along $v$)")
    chosen[0].legend(handles=[Patch(color="#9ecae1", label="$W_0$"), Patch(facecolor="none", edgecolor="black", label="sphere $|p| = L$")],
                     loc="lower left", fontsize=8)
    fig = _figure(chosen[0])
    fig.suptitle("Fig. 3: the singularity-free workspace $W_0$ (flat singularity in the first octant)")
    return fig


# ---------------------------------------------------------------------------- Figs. 5-7


def _qaxis(ax: Axes | None, data: fd.QAxisCurves, labels: dict[str, str], title: str, ylabel: str, ylim: tuple[float, float]) -> Figure:
    ax = _axes(ax, (6.4, 4.2))
    for name, y in data.curves.items():
        ax.plot(data.rho, y, label=labels[name])
    for b in data.bounds:
        ax.axhline(b, color="grey", linestyle="--", linewidth=0.8)
    ax.axvspan(data.rho_min, data.rho_max, color="#e5f5e0", zorder=0)
    for name, r, side in ((r"\rho_{\min}", data.rho_min, "left"), (r"\rho_{\max}", data.rho_max, "right")):  # labels inside the range
        ax.axvline(r, color="black", linestyle=":", linewidth=0.8)
        ax.annotate(f"${name} = {r:.4f}$", (r, ylim[1]), xytext=(3 if side == "left" else -3, -4), textcoords="offset points",
                    rotation=90, va="top", ha=side, fontsize=8)
    ax.set(xlabel=r"$\rho$ on the Q-axis ($L = 1$)", ylabel=ylabel, title=title, ylim=ylim, xlim=(0, fd.SQRT_3_2))
    if len(data.curves) > 1:
        ax.legend(loc="lower right", fontsize=8)
    return _figure(ax)


def fig5(ax: Axes | None = None, *, delta: float = 0.5, n: int = 400) -> Figure:
    """Fig. 5: the manipulability w (8) along the Q-axis, the bound w >= delta and the joint limits of (10)."""
    return _qaxis(ax, fd.fig5_manipulability(delta, n), {"w": "$w$"}, f"Fig. 5: joint limits from $w \\geq {delta:g}$",
                  r"$w = |\det J^{-1}|$, eq. (8)", (0, 1.1))


def fig6(ax: Axes | None = None, *, delta: float = 2.0, n: int = 400) -> Figure:
    """Fig. 6: the condition number (13) along the Q-axis, the bound cond <= delta and the joint limits of (12)."""
    return _qaxis(ax, fd.fig6_condition(delta, n), {"cond": r"$\kappa$"}, f"Fig. 6: joint limits from $\\kappa \\leq {delta:g}$",
                  r"$\kappa = \mathrm{cond}(J^{-1})$, eq. (13)", (1, 4))


def fig7(ax: Axes | None = None, *, mu: float = 0.5, n: int = 400) -> Figure:
    """Fig. 7: the transmission factors (15) along the Q-axis, the bounds [mu, 1/mu] and the joint limits of (16)."""
    labels = {"along the Q-axis": r"$1/(1 + 2\chi)$, along the Q-axis", "across it": r"$1/(1 - \chi)$, across it"}
    return _qaxis(ax, fd.fig7_transmission(mu, n), labels, f"Fig. 7: joint limits from $\\mu \\in [{mu:g}, {1 / mu:g}]$",
                  "transmission factor", (0, 3))


# ---------------------------------------------------------------------------- Fig. 9


@cache
def _contours(fine: tuple[int, int], searched: tuple[int, int]) -> fd.ContourData:
    return fd.fig9_contours(fine, searched)


def _label_positions(ax: Axes, cs: Any, taken: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """One place a level for the contour labels, chosen greedily: on the level's lines, away from the axes' border and
    as far as can be from the labels placed before (`taken`, extended), in axes coordinates."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    places = []
    for level in cs.allsegs:
        points = np.concatenate([seg for seg in level if len(seg) > 1] or [np.empty((0, 2))])
        u = np.column_stack([(points[:, 0] - x0) / (x1 - x0), (points[:, 1] - y0) / (y1 - y0)])
        inside = np.all((u > 0.03) & (u < 0.97), axis=1)
        if not inside.any():
            continue
        u, points = u[inside], points[inside]
        others = np.array([((x - x0) / (x1 - x0), (y - y0) / (y1 - y0)) for x, y in taken]).reshape(-1, 2)
        room = np.min(np.hypot(*(u[:, None, :] - others[None, :, :]).transpose(2, 0, 1)), axis=1) if len(others) else np.ones(len(u))
        centre = -np.hypot(*(u - u.mean(axis=0)).T) * 1e-3  # among equals, the middle of the line
        k = int(np.argmax(np.minimum(room, 0.25) + centre))
        places.append((float(points[k, 0]), float(points[k, 1])))
        taken.append(places[-1])
    return places


def _contour(ax: Axes, x: Any, y: Any, z: Any, levels: list[float], taken: list[tuple[float, float]]) -> list[Any]:
    """Labelled contours (each label on a white patch, away from the labels `taken`); the labels."""
    cs = ax.contour(x, y, z, levels=levels, colors="black", linewidths=0.7)
    labels = ax.clabel(cs, fontsize=7, fmt="%g", manual=_label_positions(ax, cs, taken))
    for label in labels:
        label.set_bbox({"facecolor": "white", "edgecolor": "none", "pad": 0.6})
    return list(labels)


def _rectangle(ax: Axes, data: fd.ContourData, title: str, borders: tuple[str, ...]) -> None:
    """The joint-limit rectangle: region borders, the symmetric designs and mu*, the title and the axes."""
    for name in borders:
        ax.plot(*data.boundaries[name], linewidth=2, label=BORDER_LABELS[name])
    for (name, (_, lo, hi)), style in zip(fd.symmetric_lines(400).items(), ("--", ":")):
        ax.plot(lo, hi, color="purple", linestyle=style, label=f"symmetric bounds, {LINE_LABELS[name]}")
    star = (float(value("rho_min_at_mu_star")), float(value("rho_max_at_mu_star")))
    ax.plot(*star, "o", color="purple", label=f"$\\mu^* = {float(value('mu_star')):.4f}$")
    ax.set(xlim=(0, 1), ylim=(1, fd.SQRT_3_2), xlabel=RHO_MIN, ylabel=RHO_MAX, title=title)


def _legend(ax: Axes, extra: Sequence[Any] = ()) -> None:
    handles, _ = ax.get_legend_handles_labels()
    ax.legend(handles=[*handles, *extra], fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1), borderaxespad=0)


MU_MIN_LEVELS = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
MU_MAX_LEVELS = [1.2, 1.5, 2, 3, 5, 10]


def fig9a(ax: Axes | None = None, *, fine: tuple[int, int] = (161, 101), searched: tuple[int, int] = (10, 21)) -> Figure:
    """Fig. 9a: the exact mu_min over W_rho on the (rho_min, rho_max) rectangle; shaded where the point formula (27) is off.

    `fine`: rho_min x rho_max samples of the closed forms; `searched`: those below rho_RQ, each a search over W_rho.
    """
    data = _contours(tuple(fine), tuple(searched))
    ax = _axes(ax, (8.4, 5.2))
    extra = []
    if data.off.any():  # the searched grid has the column rho_RQ, where the point formula is exact
        ax.contourf(data.overestimate.rho_min, data.overestimate.rho_max, data.overestimate.z, levels=[0, np.inf], colors=[OFF_COLOUR])
        extra.append(Patch(color=OFF_COLOUR, label="the point formula (27)\nover-estimates (claim eq27)"))
    _rectangle(ax, data, r"Fig. 9a: $\mu_{\min}$ over $W_\rho$ (exact)", ("rho_SR", "rho_RQ", "phi_QQ, eq. (28)"))
    regions = (("S^-", 0.035, 1.015), ("R^-", 0.14, 1.015), ("Q^-", 0.5, 1.015), ("Q^+", 0.9, 1.19))
    taken = [(x, y) for _, x, y in regions]
    _contour(ax, data.rho_min, data.rho_max, data.mu_min, MU_MIN_LEVELS, taken)
    _contour(ax, data.searched.rho_min, data.searched.rho_max, data.searched.z, MU_MIN_LEVELS, taken)
    for label, x, y in regions:
        ax.text(x, y, f"${label}$", fontsize=10, weight="bold")
    _legend(ax, extra)
    return _figure(ax)


def fig9b(ax: Axes | None = None, *, fine: tuple[int, int] = (161, 101)) -> Figure:
    """Fig. 9b: mu_max over W_rho (the point formula (29), exact) on the (rho_min, rho_max) rectangle."""
    data = _contours(tuple(fine), (0, 0))
    ax = _axes(ax, (8.4, 5.2))
    _rectangle(ax, data, r"Fig. 9b: $\mu_{\max}$ over $W_\rho$ (exact, the point formula (29))", ("phi_RQ, eq. (30)",))
    regions = (("R^-", 0.2, 1.05), ("Q^+", 0.75, 1.2))
    _contour(ax, data.rho_min, data.rho_max, data.mu_max, MU_MAX_LEVELS, [(x, y) for _, x, y in regions])
    for label, x, y in regions:
        ax.text(x, y, f"${label}$", fontsize=10, weight="bold")
    _legend(ax)
    return _figure(ax)


# ---------------------------------------------------------------------------- Figs. 10, 11


def fig10(ax: Axes | None = None, *, bounds: Sequence[float] | None = None, n: int = 41) -> Figure:
    """Fig. 10: joint limits for mu_min >= mu and for mu_max <= 1/mu, at `bounds` (default: n values from 0.25 to 0.9)."""
    data = fd.fig10_one_sided(np.linspace(0.25, 0.9, n) if bounds is None else np.asarray(bounds, dtype=float))
    ax = _axes(ax, (6.4, 4.2))
    for (name, (lo, hi)), color in zip(((r"$\mu_{\min} \geq \mu$", data.lower), (r"$\mu_{\max} \leq 1/\mu$", data.upper)), ("C0", "C1")):
        ax.plot(data.bound, lo, "-", color=color, label=f"{RHO_MIN}, {name}")
        ax.plot(data.bound, hi, "--", color=color, label=f"{RHO_MAX}, {name}")
    ax.set(xlabel=MU, ylabel="joint limit ($L = 1$)", title=r"Fig. 10: joint limits for one-sided bounds (exact, over $W_\rho$)")
    ax.legend(fontsize=8)
    return _figure(ax)


def fig11a(ax: Axes | None = None, *, n: int = 300) -> Figure:
    """Fig. 11a: the symmetric designs [mu, 1/mu] on the (rho_min, rho_max) plane, over W_rho (36) and on the Q-axis only (16)."""
    ax = _axes(ax, (6.4, 5.2))
    for (name, (mu, lo, hi)), style, offset in zip(fd.symmetric_lines(n).items(), ("-", "--"), ((5, 3), (-12, -13))):
        line, = ax.plot(lo, hi, linestyle=style, label=LINE_LABELS[name])
        for m in (0.3, 0.4, 0.5, 0.7, 0.9):
            k = int(np.argmin(np.abs(mu - m)))
            ax.plot(lo[k], hi[k], ".", color=line.get_color())
            ax.annotate(f"${m}$", (lo[k], hi[k]), textcoords="offset points", xytext=offset, fontsize=7, color=line.get_color())
    ax.set(xlim=(0, 1), ylim=(1, fd.SQRT_3_2), xlabel=RHO_MIN, ylabel=RHO_MAX,
           title=r"Fig. 11a: symmetric bounds $[\mu, 1/\mu]$ (points labelled by $\mu$)")
    ax.legend(fontsize=8, loc="upper right")
    return _figure(ax)


def fig11b(ax: Axes | None = None, *, n: int = 300) -> Figure:
    """Fig. 11b: the joint limits of the symmetric designs against mu; mu* marked."""
    ax = _axes(ax, (6.4, 4.2))
    for (name, (mu, lo, hi)), style in zip(fd.symmetric_lines(n).items(), ("-", "--")):
        ax.plot(mu, lo, linestyle=style, color="C0", label=f"{RHO_MIN}, {LINE_LABELS[name]}")
        ax.plot(mu, hi, linestyle=style, color="C1", label=f"{RHO_MAX}, {LINE_LABELS[name]}")
    star = float(value("mu_star"))
    ax.axvline(star, color="grey", linewidth=0.8)
    ax.annotate(f"$\\mu^* = {star:.4f}$", (star, 0.05), xytext=(3, 0), textcoords="offset points", xycoords=("data", "axes fraction"), fontsize=8)
    ax.set(xlabel=MU, ylabel="joint limit ($L = 1$)", title=r"Fig. 11b: joint limits against $\mu$ (symmetric bounds)")
    ax.legend(fontsize=7, loc="center right")
    return _figure(ax)


FIGURES: dict[str, Callable[..., Figure]] = {
    "fig3": fig3, "fig5": fig5, "fig6": fig6, "fig7": fig7, "fig9a": fig9a, "fig9b": fig9b,
    "fig10": fig10, "fig11a": fig11a, "fig11b": fig11b,
}


@contextmanager
def detached() -> Iterator[None]:
    """New figures outside pyplot (no backend, no global state), for writing files."""
    token = _PYPLOT.set(False)
    try:
        yield
    finally:
        _PYPLOT.reset(token)


def render(fig: Figure, fmt: str) -> bytes:
    """The figure as PNG or SVG bytes; SVG reproducible (fixed hash salt, no date)."""
    buffer = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": SVG_SALT}):
        fig.savefig(buffer, format=fmt, dpi=130, metadata={"Date": None} if fmt == "svg" else None)
    return buffer.getvalue()


def write_figures(out: Path, only: str | None = None, draft: bool = False,
                  progress: Callable[[float, float, str], None] | None = None) -> list[Path]:
    """Draw every figure (or only `only`, a name of FIGURES) into the folder `out` as NAME.png and NAME.svg."""
    chosen = [name for name in FIGURES if only in (None, name)]
    written = []
    for k, name in enumerate(chosen):
        if progress:
            progress(k, len(chosen), name)
        with detached():
            fig = FIGURES[name](**(DRAFT[name] if draft else {}))
        for fmt in FORMATS:
            path = out / f"{name}.{fmt}"
            write_atomic(path, render(fig, fmt))
            written.append(path)
    if progress:
        progress(len(chosen), len(chosen), "done")
    return written
