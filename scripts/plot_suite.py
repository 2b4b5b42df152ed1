#!/usr/bin/env python3
"""Plots of a suite's results folder (docs/suites.md), as PNG and SVG in DIR/plots/:

  volume_vs_time      mapped volume vs time per planner, mean and min-max band over seeds
                      (the paper's Fig. 4, last graph), one panel per scenario x mode
  map_<scen>_<mode>   top-down view of the final occupied map, coloured by height, with the
                      flight path, one panel per planner (the median-duration seed, named)
  planning_cpu        planning CPU time per cycle (each episode's median), box plots, log axis
  outcomes            outcome counts per planner

Usage: plot_suite.py DIR. `peacock-bench suite report DIR --plots` calls it after writing
DIR/plots/data/ (each group's median-duration episode and its occupied cells)."""
import csv
import json
import re
import sys
from pathlib import Path

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

OUTCOME_COLOURS = {
    "goal_reached": "#2ca02c", "crashed": "#d62728", "time_limit": "#ff7f0e",
    "exploration_complete": "#1f77b4", "no_feasible_move": "#9467bd",
    "planner_failed": "#8c564b", "diverged": "#e377c2", "process_crashed": "#7f7f7f",
    "wall_limit": "#bcbd22", "process_failed": "#17becf",
}
PAPER_OURS = (140.24, 27712.125)  # Table 3 "Ours": duration s, mapped volume m^3


def read_episodes(root):
    episodes = []
    for folder in sorted((root / "episodes").iterdir()):
        if ".partial." in folder.name or ".stale." in folder.name or not folder.is_dir():
            continue
        try:
            meta = json.loads((folder / "suite_episode.json").read_text())
            record = json.loads((folder / "episode.json").read_text())
        except (OSError, ValueError):
            continue
        e = {"dir": folder, "meta": meta, "record": record, "has_metrics": "table3" in record}
        if e["has_metrics"]:
            e["timing"] = json.loads((folder / "timing.json").read_text())
            e["volume"] = np.loadtxt(folder / "volume.csv", delimiter=",", skiprows=1, ndmin=2)
        episodes.append(e)
    return episodes


def planner_name(meta):
    return meta["label"] + (" " + meta["variant"] if meta["variant"] else "")


def save(fig, root, name):
    out = root / "plots"
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / (name + ".png"), dpi=130, bbox_inches="tight")
    fig.savefig(out / (name + ".svg"), bbox_inches="tight")
    plt.close(fig)


MODE_ORDER = {"kinematic": 0, "dynamic": 1}


def ordered(values):
    """Distinct values in order of appearance, kinematic before dynamic where a mode is in them."""
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)

    def mode_rank(v):
        items = v if isinstance(v, tuple) else (v,)
        return min((MODE_ORDER.get(x, 2) for x in items), default=2)

    return sorted(seen, key=mode_rank) if any(isinstance(v, tuple) for v in seen) else seen


def plot_volume(root, episodes):
    panels = ordered((e["meta"]["scenario"], e["meta"]["mode"]) for e in episodes)
    fig, axes = plt.subplots(1, len(panels), figsize=(7 * len(panels), 5), squeeze=False)
    planners = ordered(planner_name(e["meta"]) for e in episodes)
    # tab10 up to ten planners; beyond, tab20, so no two curves share a colour (the paper suite
    # has eleven).
    palette, size = (plt.cm.tab10, 10) if len(planners) <= 10 else (plt.cm.tab20, 20)
    colours = {p: palette(i % size) for i, p in enumerate(planners)}
    for ax, (scenario, mode) in zip(axes[0], panels):
        for p in planners:
            runs = [e for e in episodes if e["has_metrics"] and planner_name(e["meta"]) == p
                    and e["meta"]["scenario"] == scenario and e["meta"]["mode"] == mode]
            runs = [e for e in runs if len(e["volume"])]
            if not runs:
                continue
            end = max(e["volume"][-1, 0] for e in runs)
            grid = np.linspace(0.0, end, 400)
            # An episode that ended keeps its final volume (np.interp holds the last value).
            curves = np.array([np.interp(grid, e["volume"][:, 0], e["volume"][:, 1]) for e in runs])
            ax.plot(grid, curves.mean(axis=0), color=colours[p], label=f"{p} (n={len(runs)})")
            ax.fill_between(grid, curves.min(axis=0), curves.max(axis=0), color=colours[p],
                            alpha=0.15, linewidth=0)
        if scenario.startswith("paper_maze") or scenario == "maze":
            ax.plot(*PAPER_OURS, marker="*", markersize=14, color="black", linestyle="none",
                    label="Ours, paper Table 3 (published)")
        ax.set_title(f"{scenario}, {mode} mode")
        ax.set_xlabel("episode time (s)")
        ax.set_ylabel("mapped volume in map bounds (m³)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    fig.suptitle("Mapped volume vs time: mean over seeds, band = min to max "
                 "(an ended episode keeps its final volume)", fontsize=10)
    save(fig, root, "volume_vs_time")


def height_map(cells):
    """Top-down raster of occupied leaves (x, y, z, size): per column the top of the highest
    occupied cell; columns whose only occupied cells are the ground layer are left blank."""
    res = cells[:, 3].min()
    lo = cells[:, :2].min(axis=0) - cells[:, 3].max() / 2
    hi = cells[:, :2].max(axis=0) + cells[:, 3].max() / 2
    shape = np.ceil((hi - lo) / res).astype(int) + 1
    top = np.full((shape[1], shape[0]), np.nan)
    ground = cells[:, 2].min() + res
    for x, y, z, size in cells:
        if z + size / 2 <= ground:
            continue
        i0, j0 = np.floor(([x, y] - size / 2 - lo) / res + 1e-6).astype(int)
        n = max(1, int(round(size / res)))
        block = top[j0:j0 + n, i0:i0 + n]
        np.fmax(block, z + size / 2, out=block)
    extent = (lo[0], lo[0] + shape[0] * res, lo[1], lo[1] + shape[1] * res)
    return top, extent


def map_bounds_xy(record):
    """(xmin, xmax, ymin, ymax) of the scenario's map_bounds, from the resolved scenario that
    episode.json records (its own emitter writes them on one line), or None."""
    text = record.get("scenario", {}).get("resolved_yaml", "")
    found = re.search(r"^map_bounds: \{min: \[([^\]]*)\], max: \[([^\]]*)\]\}", text, re.M)
    if not found:
        return None
    lo, hi = ([float(v) for v in group.split(",")] for group in found.groups())
    return lo[0], hi[0], lo[1], hi[1]


def plot_maps(root, episodes):
    index_file = root / "plots" / "data" / "median_episodes.csv"
    if not index_file.exists():
        return
    rows = list(csv.DictReader(index_file.open()))
    for scenario, mode in ordered((r["scenario"], r["mode"]) for r in rows):
        chosen = [r for r in rows if r["scenario"] == scenario and r["mode"] == mode]
        cols = min(2, len(chosen))
        nrows = (len(chosen) + cols - 1) // cols
        fig, axes = plt.subplots(nrows, cols, figsize=(6.5 * cols, 6 * nrows), squeeze=False)
        cells = [np.loadtxt(root / "plots" / "data" / r["map_file"], delimiter=",",
                            skiprows=1, ndmin=2) for r in chosen]
        zmax = max((c[:, 2].max() + c[:, 3].max() / 2 for c in cells if len(c)), default=1.0)
        for ax, r, c in zip(axes.flat, chosen, cells):
            if len(c):
                top, extent = height_map(c)
                image = ax.imshow(top, origin="lower", extent=extent, cmap="viridis", vmin=0.0,
                                  vmax=zmax, interpolation="nearest")
            trace = np.loadtxt(root / "episodes" / r["episode"] / "trace.csv", delimiter=",",
                               skiprows=1, ndmin=2)
            if len(trace):
                ax.plot(trace[:, 1], trace[:, 2], color="red", linewidth=1.2, label="flight path")
                ax.plot(trace[0, 1], trace[0, 2], "o", color="red", markersize=5, label="start")
            ax.set_aspect("equal")
            ax.set_title(f"{r['planner']} {r['variant']}\nseed {r['seed']} "
                         f"(median duration, {float(r['duration_s']):.1f} s)", fontsize=10)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.legend(fontsize=8, loc="upper right")
        # One extent for every panel, so the panels compare: the scenario's map bounds (the
        # same for both modes), else the union of the maps (a map that covers a corner only
        # gave squashed panels and a clipped colour-bar label).
        records = {str(e["dir"].name): e["record"] for e in episodes}
        spans = [map_bounds_xy(records.get(r["episode"], {})) for r in chosen]
        if not spans or None in spans:
            spans = [height_map(c)[1] for c in cells if len(c)]
        if spans:
            for ax in list(axes.flat)[:len(chosen)]:
                ax.set_xlim(min(e[0] for e in spans), max(e[1] for e in spans))
                ax.set_ylim(min(e[2] for e in spans), max(e[3] for e in spans))
        for ax in list(axes.flat)[len(chosen):]:
            ax.axis("off")
        if any(len(c) for c in cells):
            bar = fig.colorbar(image, ax=axes, shrink=0.6)
            bar.set_label("top of the highest occupied cell in the column, z (m)")
        fig.suptitle(f"Final occupied map, top-down, {scenario}, {mode} mode\n"
                     "(white: no occupied cell above the ground layer)", fontsize=11)
        save(fig, root, f"map_{scenario}_{mode}")


def plot_cpu(root, episodes):
    groups = ordered((planner_name(e["meta"]), e["meta"]["mode"]) for e in episodes)
    data, labels = [], []
    for p, mode in groups:
        values = [e["timing"]["planning_cpu_ms"]["p50"] for e in episodes if e["has_metrics"]
                  and planner_name(e["meta"]) == p and e["meta"]["mode"] == mode]
        values = [v for v in values if v and v > 0]
        if values:
            data.append(values)
            labels.append(f"{p}\n{mode}")
    if not data:
        return
    fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(data)), 5))
    ax.boxplot(data, labels=labels)
    ax.set_yscale("log")
    # Plain numbers (0.5, 2, 10) rather than 5x10^-1 on the log axis.
    ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_ylabel("planning CPU per cycle, episode median (ms, log scale)")
    ax.set_title("Planning CPU time per cycle (one value per episode: its median cycle)")
    ax.grid(True, axis="y", alpha=0.3, which="both")
    plt.setp(ax.get_xticklabels(), rotation=30, ha="right", fontsize=8)
    save(fig, root, "planning_cpu")


def plot_outcomes(root, episodes):
    groups = ordered((planner_name(e["meta"]), e["meta"]["mode"]) for e in episodes)
    statuses = [s for s in OUTCOME_COLOURS if any(e["record"]["status"] == s for e in episodes)]
    fig, ax = plt.subplots(figsize=(8, 0.5 * len(groups) + 1.5))
    left = np.zeros(len(groups))
    for s in statuses:
        counts = np.array([sum(1 for e in episodes if planner_name(e["meta"]) == p
                               and e["meta"]["mode"] == m and e["record"]["status"] == s)
                           for p, m in groups])
        ax.barh(range(len(groups)), counts, left=left, color=OUTCOME_COLOURS[s], label=s)
        left += counts
    ax.set_yticks(range(len(groups)), [f"{p}, {m}" for p, m in groups], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("episodes")
    ax.set_title("Outcomes per planner and mode")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.xaxis.get_major_locator().set_params(integer=True)
    save(fig, root, "outcomes")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_suite.py DIR")
    root = Path(sys.argv[1])
    episodes = read_episodes(root)
    if not episodes:
        sys.exit(f"plot_suite.py: no episodes under {root / 'episodes'}")
    plot_volume(root, episodes)
    plot_maps(root, episodes)
    plot_cpu(root, episodes)
    plot_outcomes(root, episodes)
    print(f"plots: {root / 'plots'}")


if __name__ == "__main__":
    main()
