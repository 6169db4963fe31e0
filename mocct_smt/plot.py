"""Figures of instances and plans, in the manner of the paper's Figures 12 and 13.

:func:`plot_plan` draws the arena: objects as discs coloured by tag, goals as
stars, robots as triangles. With a plan it draws one panel per step, showing
the state before the step and what each unit does in it: a dashed line for the
transit to the anchor, the convex hull of a pair's skim set, and an arrow for
the transfer to the destination; docked robots are linked by a thick line.
Each panel's title gives the step cost. :func:`plot_file` is what
``mocct-smt plot`` calls.

Matplotlib runs on its non-interactive Agg backend, so plotting works on
machines without a display.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import FancyArrowPatch, Patch, Polygon  # noqa: E402

from .errors import UsageError  # noqa: E402
from .io import write_atomic  # noqa: E402
from .loader import load_instance  # noqa: E402
from .model import Instance, SiteKind, convex_hull  # noqa: E402
from .steps import State, Step, apply_step, initial_state, step_cost  # noqa: E402

__all__ = ["PANEL_INCHES", "DPI", "PlotInfo", "figure_size", "plot_file", "plot_plan", "site_positions"]

#: Side of one panel, in inches, and the resolution of saved figures.
PANEL_INCHES = 4.2
DPI = 100
#: Panels per row before wrapping.
MAX_COLUMNS = 3
#: Height, in inches, reserved under the panels for the legend.
LEGEND_INCHES = 0.9

# Colours of tags that are not colour names, and of the units of a step.
_TAG_CYCLE = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:olive", "tab:cyan")
_UNIT_CYCLE = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown")
# Tags that say nothing about an object's class in the paper's figures.
_SHAPE_TAGS = frozenset({"cylinder"})


@dataclass(frozen=True)
class PlotInfo:
    """What :func:`plot_file` drew.

    Attributes
    ----------
    path
        The figure file written.
    panels
        Number of panels (1 without a plan, else one per step).
    width_px, height_px
        Size of the image in pixels.
    cost
        The plan's cost as recomputed by the validator, or ``None``.
    """

    path: Path
    panels: int
    width_px: int
    height_px: int
    cost: float | None


def figure_size(panels: int) -> tuple[float, float]:
    """The figure size (inches) for ``panels`` panels: rows of up to three, plus a legend band."""
    cols = min(max(panels, 1), MAX_COLUMNS)
    rows = math.ceil(max(panels, 1) / MAX_COLUMNS)
    return cols * PANEL_INCHES, rows * PANEL_INCHES + LEGEND_INCHES


def site_positions(inst: Instance) -> tuple[np.ndarray, bool]:
    """Plot coordinates of every site, and whether they are the instance's own.

    Instances given by travel costs only have no coordinates; their sites are
    placed by classical multidimensional scaling of the distance matrix (so
    that drawn distances approximate travel costs), and the axes then carry
    no unit.
    """
    if inst.coords is not None:
        return np.asarray(inst.coords, dtype=float), True
    d = np.asarray(inst.dist, dtype=float)
    finite = d[np.isfinite(d)]
    # Sites joined by no path are drawn far apart rather than dropped.
    big = 2.0 * (float(finite.max()) if finite.size else 1.0) + 1.0
    d = np.where(np.isfinite(d), d, big)
    d = (d + d.T) / 2.0
    n = d.shape[0]
    j = np.eye(n) - np.ones((n, n)) / n
    b = -0.5 * j @ (d**2) @ j
    vals, vecs = np.linalg.eigh(b)
    order = np.argsort(vals)[::-1][:2]
    pts = vecs[:, order] * np.sqrt(np.maximum(vals[order], 0.0))
    if pts.shape[1] < 2:
        pts = np.hstack([pts, np.zeros((n, 2 - pts.shape[1]))])
    return pts, False


def _tag_colours(inst: Instance) -> dict[str, str]:
    """A colour for every class tag: the tag itself when it names a colour."""
    tags = sorted({_class_tag(o.tags) for o in inst.objects})
    out: dict[str, str] = {}
    k = 0
    for t in tags:
        if t in mcolors.CSS4_COLORS and t != "none":
            out[t] = t
        else:
            out[t] = _TAG_CYCLE[k % len(_TAG_CYCLE)]
            k += 1
    return out


def _class_tag(tags: frozenset[str]) -> str:
    """The tag an object is coloured by: a colour name first, else the first class tag."""
    named = sorted(t for t in tags if t in mcolors.CSS4_COLORS)
    if named:
        return named[0]
    rest = sorted(tags - _SHAPE_TAGS) or sorted(tags)
    return rest[0] if rest else "untagged"


def _ring(centre: np.ndarray, k: int, n: int, radius: float) -> np.ndarray:
    """Position of item ``k`` of ``n`` sharing one site: a small ring, so all stay visible."""
    if n == 1:
        return centre
    a = 2.0 * math.pi * k / n + math.pi / 2
    return centre + radius * np.array([math.cos(a), math.sin(a)])


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull vertices, in order (the same hull whose perimeter g(S) costs)."""
    return np.asarray(convex_hull([(float(x), float(y)) for x, y in points]))


def _draw_state(
    ax: Any,
    inst: Instance,
    pos: np.ndarray,
    state: State,
    colours: dict[str, str],
    scale: float,
    moving: frozenset[int],
) -> None:
    """Goals, objects (at their current sites) and robots of one state."""
    kinds = inst.site_kinds
    for g in inst.goal_sites:
        ax.scatter(*pos[g], marker="*", s=420, c="gold", edgecolors="black", linewidths=1.0, zorder=3)
        # right of the star: robots gather up-left of their site, objects' labels go below
        ax.annotate(inst.site_ids[g], pos[g], xytext=(11, -4), textcoords="offset points",
                    fontsize=9, fontweight="bold", zorder=6, va="center")
    # Object sites that are empty now are drawn as faint dots: the paper's graphs
    # keep every site X_i, and arrows may point at them.
    occupied = {s for s in state.obj_site}
    for s, kind in enumerate(kinds):
        if kind is SiteKind.OBJECT and s not in occupied:
            ax.scatter(*pos[s], marker="o", s=30, facecolors="none", edgecolors="0.7",
                       linewidths=0.8, zorder=2)
    by_site: dict[int, list[int]] = {}
    for o, s in enumerate(state.obj_site):
        by_site.setdefault(s, []).append(o)
    ring = 0.03 * scale
    for s, objs in by_site.items():
        # bundles at a goal ring wider, so the goal's star stays visible
        radius = 1.8 * ring if kinds[s] is SiteKind.GOAL else ring
        for k, o in enumerate(objs):
            p = _ring(pos[s], k, len(objs), radius)
            spec = inst.objects[o]
            ax.scatter(*p, s=150, c=colours[_class_tag(spec.tags)], edgecolors="black",
                       linewidths=1.6 if s in moving else 0.8, zorder=4)
            ax.annotate(spec.id, p, xytext=(0, -15), textcoords="offset points", ha="center",
                        fontsize=7.5, zorder=6)
    # Robots sit beside their site, so that they do not hide the bundle there.
    # Grouped by drawn position, not by site: robots may start on distinct sites
    # with equal coordinates.
    by_pos: dict[tuple[float, float], list[int]] = {}
    for r, s in enumerate(state.robot_pos):
        by_pos.setdefault((round(float(pos[s][0]), 6), round(float(pos[s][1]), 6)), []).append(r)
    rpt: dict[int, np.ndarray] = {}
    for xy, robots in by_pos.items():
        # partners side by side, so that their link is short and unambiguous
        robots.sort(key=lambda r: (min(r, state.partner[r]), r))
        base = np.asarray(xy) + np.array([-0.05 - 0.0175 * (len(robots) - 1), 0.05]) * scale
        for k, r in enumerate(robots):
            rpt[r] = base + np.array([0.035 * scale * k, 0.0])
    # The link is drawn over the two triangles: partners stand side by side,
    # and a link under them would be hidden.
    for r, q in enumerate(state.partner):
        if q > r:
            ends = np.array([rpt[r], rpt[q]])
            span = ends[1] - ends[0]
            ends = ends + np.array([-0.35, 0.35])[:, None] * span  # beyond both centres
            ax.plot(*ends.T, color="0.15", linewidth=3.0, solid_capstyle="round", zorder=5.5)
    for p in rpt.values():
        ax.scatter(*p, marker="^", s=110, c="lightsteelblue", edgecolors="navy", linewidths=1.0, zorder=5)
    for robots in by_pos.values():
        # one label per group: individual labels of robots side by side collide
        centre = np.mean([rpt[r] for r in robots], axis=0)
        ax.annotate(",".join(inst.robots[r].id for r in robots), centre, xytext=(0, 8),
                    textcoords="offset points", ha="center", fontsize=7, color="navy", zorder=6)


def _draw_step(ax: Any, inst: Instance, pos: np.ndarray, state: State, step: Step, scale: float) -> None:
    """What each unit of a step does: transit, skim hull, transfer arrow."""
    for u, op in enumerate(step):
        colour = _UNIT_CYCLE[u % len(_UNIT_CYCLE)]
        pair = len(op.robots) == 2
        for r in op.robots:
            start = pos[state.robot_pos[r]]
            if state.robot_pos[r] != op.anchor:
                ax.plot(*zip(start, pos[op.anchor], strict=True), linestyle=(0, (3, 3)),
                        color=colour, linewidth=1.0, alpha=0.8, zorder=2.5)
        if len(op.sources) > 1:
            hull = _hull(pos[list(op.sources)])
            if len(hull) >= 3:
                ax.add_patch(Polygon(hull, closed=True, facecolor=colour, alpha=0.15,
                                     edgecolor=colour, linewidth=1.5, zorder=1.5))
            else:
                ax.plot(*hull.T, color=colour, linewidth=11, alpha=0.25, solid_capstyle="round", zorder=1.5)
        ax.add_patch(FancyArrowPatch(
            tuple(pos[op.anchor]), tuple(pos[op.dest]), arrowstyle="-|>", mutation_scale=16,
            color=colour, linewidth=3.0 if pair else 1.8, shrinkA=6, shrinkB=10, zorder=3.5,
        ))
        names = "+".join(inst.robots[r].id for r in op.robots)
        mid = (pos[op.anchor] + pos[op.dest]) / 2.0
        ax.annotate(names, mid, xytext=(4, 4), textcoords="offset points", fontsize=7.5,
                    color=colour, fontweight="bold", zorder=6,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7})
    del scale


def plot_plan(
    inst: Instance,
    steps: Sequence[Step] | None = None,
    *,
    title: str | None = None,
) -> Figure:
    """Draw an instance, and a plan as one panel per step.

    Parameters
    ----------
    inst
        The instance.
    steps
        A valid plan in index form (e.g. ``SolveResult.steps`` or
        ``validate_plan(...).steps``), or ``None`` for the instance alone.
    title
        The figure title; default: the instance name (and plan cost).

    Returns
    -------
    matplotlib.figure.Figure
        A figure of :func:`figure_size` inches, one axes per panel.
    """
    steps = tuple(steps) if steps is not None else ()
    panels = max(len(steps), 1)
    pos, own = site_positions(inst)
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    scale = float(max(hi - lo)) or 1.0
    pad = 0.12 * scale
    colours = _tag_colours(inst)
    width, height = figure_size(panels)
    fig = plt.figure(figsize=(width, height), dpi=DPI)
    cols = min(panels, MAX_COLUMNS)
    rows = math.ceil(panels / MAX_COLUMNS)
    legend_frac = LEGEND_INCHES / height
    top_frac = 0.42 / height
    fig.subplots_adjust(left=0.07 / cols * 2, right=1 - 0.02, bottom=legend_frac + 0.06 / rows,
                        top=1 - top_frac - 0.05 / rows, wspace=0.25, hspace=0.35)
    state = initial_state(inst)
    total = 0.0
    for k in range(panels):
        ax = fig.add_subplot(rows, cols, k + 1)
        step = steps[k] if steps else None
        moving = frozenset(s for op in step for s in op.sources) if step else frozenset()
        _draw_state(ax, inst, pos, state, colours, scale, moving)
        if step is not None:
            _draw_step(ax, inst, pos, state, step, scale)
            c = step_cost(inst, state, step)
            total += c
            kinds = ", ".join(
                ("pair" if len(op.robots) == 2 else "solo") + ("+skim" if len(op.sources) > 1 else "")
                for op in step
            )
            ax.set_title(f"step {k + 1}: cost {c:.1f}\n({kinds})", fontsize=9.5)
            state = apply_step(state, step)
        else:
            ax.set_title("initial configuration", fontsize=9.5)
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("x (cm)" if own else "x (MDS of travel costs)", fontsize=8.5)
        ax.set_ylabel("y (cm)" if own else "y", fontsize=8.5)
        ax.tick_params(labelsize=7.5)
        ax.grid(True, linewidth=0.4, alpha=0.4)
    for ax in fig.axes:
        _fit_labels(fig, ax)
    head = title if title is not None else inst.name
    if steps:
        head += f": {len(steps)} step(s), cost {total:.1f} ({inst.combine.value} combine, {inst.mode.value})"
    fig.suptitle(head, fontsize=11.5)
    handles: list[Any] = [
        Line2D([], [], marker="o", linestyle="none", markersize=9, markerfacecolor=c,
               markeredgecolor="black", label=f"object ({t})")
        for t, c in sorted(colours.items())
    ]
    handles += [
        Line2D([], [], marker="*", linestyle="none", markersize=14, markerfacecolor="gold",
               markeredgecolor="black", label="goal"),
        Line2D([], [], marker="^", linestyle="none", markersize=9, markerfacecolor="lightsteelblue",
               markeredgecolor="navy", label="robot"),
        Line2D([], [], color="0.25", linewidth=3.2, label="docked pair"),
    ]
    if steps:
        handles += [
            Line2D([], [], color="tab:blue", linewidth=1.0, linestyle=(0, (3, 3)), label="transit to anchor"),
            Line2D([], [], color="tab:blue", linewidth=1.8, marker=">", label="solo transfer"),
            Line2D([], [], color="tab:blue", linewidth=3.0, marker=">", label="pair transfer"),
            Patch(facecolor="tab:blue", alpha=0.2, edgecolor="tab:blue", label="skim set (hull)"),
        ]
    ncol = min(len(handles), 4 if cols == 1 else 6)
    while True:
        legend = fig.legend(handles=handles, loc="lower center", ncol=ncol, fontsize=8, frameon=False,
                            bbox_to_anchor=(0.5, 0.005))
        box = legend.get_window_extent(fig.canvas.get_renderer())  # type: ignore[attr-defined]
        if ncol <= 2 or (box.x0 >= 4 and box.x1 <= fig.bbox.width - 4):
            break
        legend.remove()  # wider than the figure (long tag names): one column fewer
        ncol -= 1
    return fig


def _fit_labels(fig: Figure, ax: Any, margin_pt: float = 4.0) -> None:
    """Widen the axes' limits until every label lies inside them (a goal's name right of its star).

    A label's size is in points and the limits are in data units, so the
    limits are widened a few times: each widening shrinks the data's scale a
    little, and the labels' extent with it. The result is deterministic.
    """
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]
    for _ in range(4):
        ax.apply_aspect()
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        inv = ax.transData.inverted()
        # the margin in data units: points to pixels, pixels to data
        px = margin_pt * fig.dpi / 72.0
        (mx0, my0), (mx1, my1) = inv.transform([[0.0, 0.0], [px, px]])
        mx, my = abs(mx1 - mx0), abs(my1 - my0)
        nx0, nx1, ny0, ny1 = x0, x1, y0, y1
        for text in ax.texts:
            box = text.get_window_extent(renderer)
            (a, b), (c, d) = inv.transform([[box.x0, box.y0], [box.x1, box.y1]])
            nx0, nx1 = min(nx0, a - mx), max(nx1, c + mx)
            ny0, ny1 = min(ny0, b - my), max(ny1, d + my)
        if (nx0, nx1, ny0, ny1) == (x0, x1, y0, y1):
            return
        ax.set_xlim(nx0, nx1)
        ax.set_ylim(ny0, ny1)


def _save_atomic(fig: Figure, path: Path) -> None:
    """Save through a temporary file, so that a failure leaves no partial figure."""
    fmt = path.suffix.lstrip(".").lower() or "png"
    if fmt not in fig.canvas.get_supported_filetypes():
        raise UsageError(f"{path}: unknown figure format '.{fmt}' (use .png, .pdf or .svg)")
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=DPI)
    write_atomic(path, buf.getvalue())


def plot_file(
    instance: str | Path,
    plan: str | Path | None,
    output: str | Path,
    *,
    mode: str | None = None,
    combine: str | None = None,
    horizon: int | str | None = None,
) -> PlotInfo:
    """Draw an instance file, and optionally a plan file, into a figure file.

    The plan is checked by the validator first; an invalid plan is refused.

    Parameters
    ----------
    instance
        The instance file.
    plan
        A plan file (SPEC Section 5), or ``None``.
    output
        The figure file (``.png``; ``.pdf`` and ``.svg`` work too).
    mode, combine, horizon
        Overrides of the instance file, as for ``solve``.

    Returns
    -------
    PlotInfo

    Raises
    ------
    InstanceError, PlanError
        On a bad instance or an invalid plan.
    """
    from .errors import PlanError
    from .plan import load_plan
    from .validate import validate_plan

    inst = load_instance(instance, mode=mode, combine=combine, horizon=horizon)
    steps: tuple[Step, ...] | None = None
    cost: float | None = None
    title = None
    if plan is not None:
        pf = load_plan(plan)
        try:
            checked = validate_plan(inst, pf)
        except PlanError as exc:
            # as verify says it: which file, then the rule
            raise PlanError(f"{plan}: invalid plan: {exc.message}", exc.step) from None
        steps, cost = checked.steps, checked.cost
        if pf.engine:
            title = f"{inst.name} [{pf.engine}, {pf.status or 'plan'}]"
    fig = plot_plan(inst, steps, title=title)
    out = Path(output)
    try:
        _save_atomic(fig, out)
        w, h = fig.get_size_inches() * DPI
        panels = len(fig.axes)
    finally:
        plt.close(fig)
    return PlotInfo(out, panels, int(round(w)), int(round(h)), cost)
