"""The paper's figures drawn with matplotlib (the optional extra `figures`), from `figure_data`.

`write_figures(out)` writes each figure as PNG and SVG, each file whole or not at all. Only this
module imports matplotlib (Agg backend); the rest of the runtime runs without it.
"""

from __future__ import annotations

import io
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

from ..atomic import write_atomic  # noqa: E402
from ..constants import value  # noqa: E402
from . import data as fd  # noqa: E402

FORMATS = ("png", "svg")


@dataclass(frozen=True)
class Resolution:
    """Sample counts: the command's defaults, or `DRAFT` (coarse and fast, for tests and --draft)."""

    workspace: int = 201  # Fig. 3: points per side of each plane section
    qaxis: int = 400  # Figs. 5-7: samples of the Q-axis
    contour: tuple[int, int] = (41, 31)  # Fig. 9: rho_min x rho_max samples
    one_sided: int = 8  # Fig. 10: bound values


FINE = Resolution()
DRAFT = Resolution(workspace=41, qaxis=60, contour=(9, 6), one_sided=2)


def _qaxis_figure(data: fd.QAxisCurves, title: str, ylabel: str, ylim: tuple[float, float]) -> Any:
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, y in data.curves.items():
        ax.plot(data.rho, y, label=label)
    for b in data.bounds:
        ax.axhline(b, color="grey", linestyle="--", linewidth=0.8)
    for name, r in (("rho_min", data.rho_min), ("rho_max", data.rho_max)):
        ax.axvline(r, color="black", linestyle=":", linewidth=0.8)
        ax.annotate(f"{name} = {r:.4f}", (r, ylim[1]), rotation=90, va="top", ha="right", fontsize=8)
    ax.set(xlabel="rho (Q-axis, L = 1)", ylabel=ylabel, title=title, ylim=ylim, xlim=(0, fd.SQRT_3_2))
    if len(data.curves) > 1:
        ax.legend()
    return fig


def fig3(res: Resolution) -> Any:
    slices = fd.fig3_slices(res.workspace)
    fig, axes = plt.subplots(1, len(slices), figsize=(10, 5))
    angle = np.linspace(0, 2 * np.pi, 200)
    for ax, s in zip(axes, slices):
        ax.contourf(s.s, s.t, s.mask.astype(float), levels=[0.5, 1.5], colors=["#9ecae1"])
        ax.plot(np.cos(angle), np.sin(angle), color="black", linewidth=0.8, label="sphere S_L (bar singularity)")
        ax.contour(s.s, s.t, s.mask.astype(float), levels=[0.5], colors=["#08519c"], linewidths=0.8)
        for label, (x, y) in s.points.items():
            ax.plot(x, y, "ko", markersize=3)
            ax.annotate(label, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=8)
        ax.set(aspect="equal", title=f"W0 in the {s.name}", xlabel="s (along u)", ylabel="t (along v)")
    axes[0].legend(loc="lower left", fontsize=8)
    fig.suptitle("Fig. 3: the singularity-free workspace W0 (plane sections; flat singularity in the first octant)")
    return fig


def fig5(res: Resolution) -> Any:
    return _qaxis_figure(fd.fig5_manipulability(n=res.qaxis), "Fig. 5: joint limits from the manipulability, w >= 0.5", "w = |det J^-1|, eq. (8)", (0, 1.1))


def fig6(res: Resolution) -> Any:
    return _qaxis_figure(fd.fig6_condition(n=res.qaxis), "Fig. 6: joint limits from the condition number, cond <= 2", "cond(J^-1), eq. (13)", (1, 4))


def fig7(res: Resolution) -> Any:
    return _qaxis_figure(fd.fig7_transmission(n=res.qaxis), "Fig. 7: joint limits from the transmission factors, [0.5, 2]", "transmission factor", (0, 3))


@cache
def _contours(grid: tuple[int, int]) -> fd.ContourData:
    return fd.fig9_contours(*grid)


def _rectangle(ax: Any, data: fd.ContourData, z: Any, levels: Any, title: str, borders: tuple[str, ...]) -> None:
    cs = ax.contour(data.rho_min, data.rho_max, z, levels=levels, colors="black", linewidths=0.7)
    ax.clabel(cs, fontsize=7, fmt="%.2f")
    for name in borders:
        ax.plot(*data.boundaries[name], linewidth=2, label=name)
    for (name, (_, lo, hi)), style in zip(fd.symmetric_lines().items(), ("--", ":")):
        ax.plot(lo, hi, color="purple", linestyle=style, label=f"symmetric, {name}")
    star = (float(value("rho_min_at_mu_star")), float(value("rho_max_at_mu_star")))
    ax.plot(*star, "o", color="purple", label="mu* = 0.5387")
    ax.set(xlim=(0, 1), ylim=(1, fd.SQRT_3_2), xlabel="rho_min", ylabel="rho_max", title=title)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))


def fig9a(res: Resolution) -> Any:
    data = _contours(res.contour)
    fig, ax = plt.subplots(figsize=(7, 5.5))
    _rectangle(ax, data, data.mu_min, [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9], "Fig. 9a: mu_min over W_rho (exact)",
               ("rho_SR", "rho_RQ", "phi_QQ, eq. (28)"))
    if data.off.any():
        ax.contourf(data.rho_min, data.rho_max, data.off.astype(float), levels=[0.5, 1.5], colors="none", hatches=["///"])
        ax.text(0.01, 1.01, "hatched: the point formula (27) over-estimates mu_min (claim eq27)", fontsize=7)
    for label, x in (("S-", 0.05), ("R-", 0.16), ("Q-", 0.5), ("Q+", 0.9)):
        ax.text(x, 1.2 if label == "Q+" else 1.03, label, fontsize=10, weight="bold")
    return fig


def fig9b(res: Resolution) -> Any:
    data = _contours(res.contour)
    fig, ax = plt.subplots(figsize=(7, 5.5))
    _rectangle(ax, data, data.mu_max, [1.2, 1.5, 2, 3, 5, 10], "Fig. 9b: mu_max over W_rho (exact, the point formula (29))",
               ("phi_RQ, eq. (30)",))
    ax.text(0.2, 1.05, "R-", fontsize=10, weight="bold")
    ax.text(0.75, 1.2, "Q+", fontsize=10, weight="bold")
    return fig


def fig10(res: Resolution) -> Any:
    data = fd.fig10_one_sided(np.linspace(0.25, 0.9, res.one_sided))
    fig, ax = plt.subplots(figsize=(6, 4))
    for (name, (lo, hi)), color in zip((("mu_min >= mu", data.lower), ("mu_max <= 1/mu", data.upper)), ("C0", "C1")):
        ax.plot(data.bound, lo, "-o", color=color, label=f"rho_min, {name}")
        ax.plot(data.bound, hi, "--s", color=color, label=f"rho_max, {name}")
    ax.set(xlabel="mu", ylabel="joint limit", title="Fig. 10: joint limits for one-sided bounds (searched over W_rho)")
    ax.legend(fontsize=8)
    return fig


def fig11a(res: Resolution) -> Any:
    fig, ax = plt.subplots(figsize=(6, 5))
    for (name, (mu, lo, hi)), style, offset in zip(fd.symmetric_lines().items(), ("-", "--"), ((4, 4), (-14, -12))):
        line, = ax.plot(lo, hi, linestyle=style, label=name)
        for m in (0.3, 0.4, 0.5, 0.7, 0.9):
            k = int(np.argmin(np.abs(mu - m)))
            ax.plot(lo[k], hi[k], ".", color=line.get_color())
            ax.annotate(f"mu={m}", (lo[k], hi[k]), textcoords="offset points", xytext=offset, fontsize=7, color=line.get_color())
    ax.set(xlim=(0, 1), ylim=(1, fd.SQRT_3_2), xlabel="rho_min", ylabel="rho_max",
           title="Fig. 11a: symmetric bounds [mu, 1/mu] on the rho_min x rho_max plane")
    ax.legend(fontsize=8)
    return fig


def fig11b(res: Resolution) -> Any:
    fig, ax = plt.subplots(figsize=(6, 4))
    for (name, (mu, lo, hi)), style in zip(fd.symmetric_lines().items(), ("-", "--")):
        ax.plot(mu, lo, linestyle=style, color="C0", label=f"rho_min, {name}")
        ax.plot(mu, hi, linestyle=style, color="C1", label=f"rho_max, {name}")
    ax.axvline(float(value("mu_star")), color="grey", linewidth=0.8)
    ax.set(xlabel="mu", ylabel="joint limit", title="Fig. 11b: joint limits against mu (symmetric bounds)")
    ax.legend(fontsize=8)
    return fig


FIGURES: dict[str, Callable[[Resolution], Any]] = {
    "fig3": fig3, "fig5": fig5, "fig6": fig6, "fig7": fig7, "fig9a": fig9a, "fig9b": fig9b,
    "fig10": fig10, "fig11a": fig11a, "fig11b": fig11b,
}


def _save(fig: Any, path: Path, fmt: str) -> None:
    buffer = io.BytesIO()
    fig.savefig(buffer, format=fmt, dpi=120, bbox_inches="tight", metadata={"Date": None} if fmt == "svg" else None)
    write_atomic(path, buffer.getvalue())


def write_figures(out: Path, only: str | None = None, res: Resolution = FINE) -> list[Path]:
    """Draw every figure (or only `only`, a name of FIGURES) into the folder `out` as NAME.png and NAME.svg."""
    written = []
    for name, draw in FIGURES.items():
        if only not in (None, name):
            continue
        fig = draw(res)
        try:
            for fmt in FORMATS:
                path = out / f"{name}.{fmt}"
                _save(fig, path, fmt)
                written.append(path)
        finally:
            plt.close(fig)
    return written
