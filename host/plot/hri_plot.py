#!/usr/bin/python3
"""Figures of the hri CLI, drawn with matplotlib (docs/dependencies.md says why).

The CLI writes one JSON request to stdin: {"figures": [{"kind": K, "out": BASE, ...}, ...]};
each figure is written to BASE.png and BASE.svg. Kinds: timeline (hri sim --plot, experiment1),
speed_distance (experiment1), campaign (hri campaign), sweep (hri sweep heatmaps).
Exit code 0 on success, 2 on a bad request (with a message naming what was wrong).
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm, Normalize  # noqa: E402

plt.rcParams.update({
    "font.size": 10,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "svg.hashsalt": "hri-motion",  # reproducible SVG ids
    "savefig.dpi": 150,
})
BEHAVIOUR_COLOURS = {"B1": "tab:blue", "B2": "tab:orange", "B3": "tab:green", "B4": "tab:red"}


def save(fig, base):
    fig.savefig(base + ".png", bbox_inches="tight", metadata={"Software": None})
    fig.savefig(base + ".svg", bbox_inches="tight", metadata={"Date": None, "Creator": None})
    plt.close(fig)


def nan_list(values):
    return np.array([math.nan if v is None else v for v in values], dtype=float)


def shade(ax, t, mask, label):
    """Shade the spans of t where mask holds (one legend entry)."""
    start = None
    first = True
    for i, on in enumerate(mask):
        if on and start is None:
            start = t[i]
        if start is not None and (not on or i == len(mask) - 1):
            ax.axvspan(start, t[i], color="tab:orange", alpha=0.15, lw=0,
                       label=label if first else None)
            first = False
            start = None


def timeline(f):
    t = np.array(f["t"], dtype=float)
    speed = np.array(f["ee_speed"], dtype=float)
    clearance = nan_list(f["clearance"])
    avoiding = f["avoiding"]
    fig, (a, b) = plt.subplots(2, 1, figsize=(9.5, 5.2), sharex=True)
    shade(a, t, avoiding, "avoidance active")
    a.plot(t, speed, color="tab:blue", lw=1.4, label="end-effector speed")
    a.axhline(f["vmax"], color="tab:gray", ls=":", lw=1.2, label=r"$v_{max}$")
    a.set_ylabel("EE speed (m/s)")
    a.set_ylim(bottom=0)
    a.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    shade(b, t, avoiding, "avoidance active")
    b.plot(t, clearance, color="tab:green", lw=1.4, label="clearance arm-hand (libccd)")
    b.axhline(f["d_safe"], color="tab:red", ls="--", lw=1.2, label=r"$d_{safe}$")
    b.axhline(0, color="black", lw=0.8)
    b.set_ylabel("clearance (m)")
    b.set_xlabel("time (s)")
    finite = clearance[np.isfinite(clearance)]
    top = min(1.0, max(0.3, float(finite.max()) * 1.05)) if finite.size else 1.0
    b.set_ylim(min(-0.05, float(finite.min()) - 0.02) if finite.size else -0.05, top)
    b.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    b.set_xlim(t[0], t[-1])
    fig.suptitle(f["title"])
    save(fig, f["out"])


def speed_distance(f):
    """EE speed against hand distance while the hand approaches; one panel per series."""
    series = f["series"]
    cols = min(len(series), 2)
    rows = math.ceil(len(series) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.6 * rows), squeeze=False,
                             sharex=True, sharey=True)
    top = max([max(s["speed"], default=0.0) for s in series] + [0.1]) * 1.1
    for ax, s in zip(axes.flat, series):
        d = np.array(s["distance"], dtype=float)
        v = np.array(s["speed"], dtype=float)
        av = np.array(s["avoiding"], dtype=bool)
        colour = BEHAVIOUR_COLOURS.get(s["id"], "tab:blue")
        ax.scatter(d[~av], v[~av], s=7, color="tab:gray", alpha=0.6, label="following the task")
        ax.scatter(d[av], v[av], s=7, color=colour, label="avoidance active")
        ax.axvline(s["dmax"], color="black", ls=":", lw=1.2, label=r"$d_{max}$")
        ax.axhline(s["vmax"], color="tab:gray", ls="--", lw=1.0, label=r"$v_{max}$")
        ax.set_title(s["title"])
        ax.set_xlim(0, f.get("max_distance", 0.6))
        ax.set_ylim(0, top)
        ax.legend(loc="best", markerscale=2)
    for ax in axes[-1]:
        ax.set_xlabel("hand distance (m)")
    for ax in axes[:, 0]:
        ax.set_ylabel("EE speed (m/s)")
    for ax in list(axes.flat)[len(series):]:
        ax.set_visible(False)
    fig.suptitle(f["title"])
    fig.tight_layout()
    save(fig, f["out"])


def campaign(f):
    """Per behaviour: unsafe-run rate with its 95 % interval, and per-run minimum clearance."""
    groups = f["groups"]
    ids = [g["id"] for g in groups]
    x = np.arange(len(ids))
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    upper = np.array([g["unsafe_runs"]["upper95_one_sided"] for g in groups])
    rate = np.array([g["unsafe_runs"]["rate"] for g in groups])
    colours = [BEHAVIOUR_COLOURS.get(i, "tab:blue") for i in ids]
    a.bar(x, upper, color=colours, alpha=0.45, label="one-sided 95 % upper bound")
    for xi, g in zip(x, groups):
        lo, hi = g["unsafe_runs"]["ci95"]
        r = g["unsafe_runs"]["rate"]
        if r > 0:
            a.errorbar(xi, r, yerr=[[r - lo], [hi - r]], fmt="o", color="black", capsize=4)
        a.annotate(f'{g["unsafe_runs"]["count"]} / {g["runs"]}', (xi, upper[xi]),
                   textcoords="offset points", xytext=(0, 4), ha="center", fontsize=9)
    if (rate > 0).any():
        a.errorbar([], [], fmt="o", color="black", capsize=4, label="rate, 95 % CI (two-sided)")
    if f.get("target_bound"):
        a.axhline(f["target_bound"], color="tab:red", ls="--", label="target bound")
    a.set_yscale("log")
    a.set_ylim(top=float(upper.max()) * 4)  # room for the count labels
    a.set_xticks(x, ids)
    a.set_xlabel("behaviour")
    a.set_ylabel("unsafe runs per run")
    a.set_title("Unsafe runs (Clopper-Pearson)")
    a.legend(loc="lower left")
    data = [np.array(g["run_min_clearance_m"], dtype=float) for g in groups]
    parts = b.boxplot(data, positions=x, widths=0.5, showfliers=True, patch_artist=True,
                      flierprops={"markersize": 3})
    for patch, c in zip(parts["boxes"], colours):
        patch.set_facecolor(c)
        patch.set_alpha(0.45)
    b.axhline(0, color="black", lw=0.8)
    b.set_xticks(x, ids)
    b.set_xlabel("behaviour")
    b.set_ylabel("minimum clearance per run (m)")
    b.set_title("Closest approach (< 0: contact, arm at rest)")
    fig.suptitle(f["title"])
    fig.tight_layout()
    save(fig, f["out"])


def sweep(f):
    """One heatmap per metric over the (v_max, d_max) grid, value written in each cell."""
    vx = f["vmax"]
    dy = f["dmax"]
    metrics = f["metrics"]
    cols = 3
    rows = math.ceil(len(metrics) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.9 * rows), squeeze=False)
    for ax, m in zip(axes.flat, metrics):
        z = nan_list([v for row in m["values"] for v in row]).reshape(len(dy), len(vx))
        finite = z[np.isfinite(z)]
        norm = None
        if finite.size and finite.min() == finite.max():  # one value everywhere: low end colour
            v = float(finite.min())
            norm = Normalize(vmin=v, vmax=v + max(abs(v), 1.0))
        elif m.get("log") and finite.size and finite.min() > 0:
            norm = LogNorm(vmin=finite.min(), vmax=max(finite.max(), finite.min() * 1.01))
        img = ax.imshow(z, origin="lower", aspect="auto", cmap=m.get("cmap", "viridis"),
                        norm=norm, interpolation="nearest")
        cb = fig.colorbar(img, ax=ax)
        cb.set_label(m["unit"])
        for i in range(len(dy)):
            for j in range(len(vx)):
                if not np.isfinite(z[i, j]):
                    ax.text(j, i, "-", ha="center", va="center", fontsize=8)
                    continue
                r, g, b, _ = img.cmap(img.norm(z[i, j]))  # dark cell: white text
                ax.text(j, i, format(z[i, j], m["fmt"]), ha="center", va="center", fontsize=7.5,
                        color="white" if 0.299 * r + 0.587 * g + 0.114 * b < 0.5 else "black")
        ax.set_xticks(range(len(vx)), [f"{v:g}" for v in vx])
        ax.set_yticks(range(len(dy)), [f"{d:g}" for d in dy])
        ax.set_xlabel(r"$v_{max}$ (m/s)")
        ax.set_ylabel(r"$d_{max}$ (m)")
        ax.set_title(m["title"])
        ax.grid(False)
        for b in f.get("marks", []):  # the presets, where they fall on the grid
            if b["vmax"] in vx and b["dmax"] in dy:
                ax.add_patch(plt.Rectangle((vx.index(b["vmax"]) - 0.5, dy.index(b["dmax"]) - 0.5),
                                           1, 1, fill=False, ec="red", lw=1.5))
    for ax in list(axes.flat)[len(metrics):]:
        ax.set_visible(False)
    fig.suptitle(f["title"])
    fig.tight_layout()
    save(fig, f["out"])


KINDS = {"timeline": timeline, "speed_distance": speed_distance, "campaign": campaign,
         "sweep": sweep}


def main():
    try:
        request = json.load(sys.stdin)
        figures = request["figures"]
    except (ValueError, KeyError, TypeError) as e:
        print(f"hri_plot.py: error: bad request: {e}", file=sys.stderr)
        return 2
    for f in figures:
        kind = f.get("kind")
        if kind not in KINDS:
            print(f"hri_plot.py: error: unknown figure kind '{kind}'", file=sys.stderr)
            return 2
        try:
            KINDS[kind](f)
        except (KeyError, ValueError, TypeError, IndexError) as e:
            print(f"hri_plot.py: error: figure {f.get('out')}: {type(e).__name__}: {e}",
                  file=sys.stderr)
            return 2
        except OSError as e:
            print(f"hri_plot.py: error: {e}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
