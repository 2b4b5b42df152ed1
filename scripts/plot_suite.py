#!/usr/bin/env python3
"""Plots of a suite's results folder (docs/suites.md), as PNG and SVG in DIR/plots/:

  volume_vs_time      mapped volume vs time per planner, mean and min-max band over seeds
                      (the paper's Fig. 4, last graph), one row per scenario, a column per mode
  coverage_vs_time    the same as a fraction of each world's observable volume
  map_<scen>_<mode>   top-down view of the final occupied map, coloured by height, with the
                      flight path, one panel per planner (the median-duration seed, named)
  planning_cpu        planning CPU time per cycle (each episode's median), box plots, log axis,
                      one panel per scenario
  outcomes            outcome counts per planner and mode, one panel per scenario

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


def observable(e):
    return e["record"]["extras"].get("observable_volume_m3") or 0.0


def plot_over_time(root, episodes, coverage):
    """Mapped volume (or coverage) against time: a row per scenario, a column per mode."""
    scenarios = ordered(e["meta"]["scenario"] for e in episodes)
    modes = ordered(e["meta"]["mode"] for e in episodes)
    modes = sorted(modes, key=lambda m: MODE_ORDER.get(m, 2))
    fig, axes = plt.subplots(len(scenarios), len(modes), figsize=(7 * len(modes),
                             4.6 * len(scenarios)), squeeze=False)
    planners = ordered(planner_name(e["meta"]) for e in episodes)
    # tab10 up to ten planners; beyond, tab20, so no two curves share a colour.
    palette, size = (plt.cm.tab10, 10) if len(planners) <= 10 else (plt.cm.tab20, 20)
    colours = {p: palette(i % size) for i, p in enumerate(planners)}
    for row, scenario in enumerate(scenarios):
        for col, mode in enumerate(modes):
            ax = axes[row][col]
            drawn = False
            for p in planners:
                runs = [e for e in episodes if e["has_metrics"] and planner_name(e["meta"]) == p
                        and e["meta"]["scenario"] == scenario and e["meta"]["mode"] == mode]
                runs = [e for e in runs if len(e["volume"]) and (not coverage or observable(e) > 0)]
                if not runs:
                    continue
                end = max(e["volume"][-1, 0] for e in runs)
                grid = np.linspace(0.0, end, 400)
                # An episode that ended keeps its final value (np.interp holds the last one).
                curves = np.array([np.interp(grid, e["volume"][:, 0], e["volume"][:, 1]) /
                                   (observable(e) if coverage else 1.0) for e in runs])
                ax.plot(grid, curves.mean(axis=0), color=colours[p], label=f"{p} (n={len(runs)})")
                ax.fill_between(grid, curves.min(axis=0), curves.max(axis=0), color=colours[p],
                                alpha=0.15, linewidth=0)
                drawn = True
            if not drawn:
                ax.axis("off")
                continue
            if not coverage and (scenario.startswith("paper_maze") or scenario == "maze"):
                ax.plot(*PAPER_OURS, marker="*", markersize=14, color="black", linestyle="none",
                        label="Ours, paper Table 3 (published)")
            if coverage:
                for level in (0.5, 0.9):
                    ax.axhline(level, color="grey", linewidth=0.6, linestyle=":")
                ax.set_ylim(0.0, 1.02)
            ax.set_title(f"{scenario}, {mode} mode")
            ax.set_xlabel("episode time (s)")
            ax.set_ylabel("coverage of the observable volume" if coverage
                          else "mapped volume in map bounds (m³)")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8, loc="lower right")
    what = "Coverage" if coverage else "Mapped volume"
    fig.suptitle(f"{what} vs time: mean over seeds, band = min to max "
                 "(an ended episode keeps its final value)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.45 / fig.get_figheight()))  # room for the title
    save(fig, root, "coverage_vs_time" if coverage else "volume_vs_time")


def height_map(cells, ceiling=np.inf):
    """Top-down raster of occupied leaves (x, y, z, size): per column the top of the highest
    occupied cell below the ceiling; columns whose only occupied cells are the ground layer (or
    the ceiling: a mapped roof would hide every room) are left blank."""
    res = cells[:, 3].min()
    lo = cells[:, :2].min(axis=0) - cells[:, 3].max() / 2
    hi = cells[:, :2].max(axis=0) + cells[:, 3].max() / 2
    shape = np.ceil((hi - lo) / res).astype(int) + 1
    top = np.full((shape[1], shape[0]), np.nan)
    ground = cells[:, 2].min() + res
    for x, y, z, size in cells:
        if z + size / 2 <= ground or z - size / 2 >= ceiling:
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


def flight_ceiling(record):
    """The highest z of the scenario's flight volume (the vehicle never flies above it, so a
    cell that starts there is a roof or ceiling), or +inf when not recorded."""
    text = record.get("scenario", {}).get("resolved_yaml", "")
    found = re.search(r"^flight_volume: (.*)$", text, re.M)
    if not found:
        return np.inf
    tops = [float(group.split(",")[2]) for group in re.findall(r"max: \[([^\]]*)\]", found.group(1))]
    return max(tops) if tops else np.inf


def plot_maps(root, episodes):
    index_file = root / "plots" / "data" / "median_episodes.csv"
    if not index_file.exists():
        return
    rows = list(csv.DictReader(index_file.open()))
    for scenario, mode in ordered((r["scenario"], r["mode"]) for r in rows):
        chosen = [r for r in rows if r["scenario"] == scenario and r["mode"] == mode]
        cols = min(2, len(chosen))
        nrows = (len(chosen) + cols - 1) // cols
        cells = [np.loadtxt(root / "plots" / "data" / r["map_file"], delimiter=",",
                            skiprows=1, ndmin=2) for r in chosen]
        records = {str(e["dir"].name): e["record"] for e in episodes}
        ceiling = min((flight_ceiling(records.get(r["episode"], {})) for r in chosen),
                      default=np.inf)
        # One extent for every panel, so the panels compare: the scenario's map bounds (the
        # same for both modes), else the union of the maps.
        spans = [map_bounds_xy(records.get(r["episode"], {})) for r in chosen]
        if not spans or None in spans:
            spans = [height_map(c, ceiling)[1] for c in cells if len(c)]
        box = ((min(e[0] for e in spans), max(e[1] for e in spans),
                min(e[2] for e in spans), max(e[3] for e in spans)) if spans else None)
        # Panels shaped like the world (a 90 x 23 m tunnel is not a square page).
        aspect = (box[3] - box[2]) / max(box[1] - box[0], 1e-9) if box else 1.0
        panel_w = 6.5 if aspect <= 1.5 else 6.5 / aspect * 1.5
        panel_h = 0.8 * min(max(panel_w * aspect, 2.2), 9.0) + 1.0  # the colour bar takes width
        fig, axes = plt.subplots(nrows, cols, figsize=(panel_w * cols + 1.5, panel_h * nrows + 0.8),
                                 squeeze=False)
        below = [c[c[:, 2] - c[:, 3] / 2 < ceiling] for c in cells if len(c)]
        zmax = max(((b[:, 2] + b[:, 3] / 2).max() for b in below if len(b)), default=1.0)
        handles = None
        image = None
        for ax, r, c in zip(axes.flat, chosen, cells):
            if len(c):
                top, extent = height_map(c, ceiling)
                image = ax.imshow(top, origin="lower", extent=extent, cmap="viridis", vmin=0.0,
                                  vmax=zmax, interpolation="nearest")
            trace = np.loadtxt(root / "episodes" / r["episode"] / "trace.csv", delimiter=",",
                               skiprows=1, ndmin=2)
            if len(trace):
                ax.plot(trace[:, 1], trace[:, 2], color="red", linewidth=1.2, label="flight path")
                ax.plot(trace[0, 1], trace[0, 2], "o", color="red", markersize=5,
                        markeredgecolor="white", label="start")
                handles = ax.get_legend_handles_labels()
            ax.set_aspect("equal")
            ax.set_title(f"{r['planner']} {r['variant']}\nseed {r['seed']} "
                         f"(median duration, {float(r['duration_s']):.1f} s)", fontsize=10)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            if box:
                ax.set_xlim(box[0], box[1])
                ax.set_ylim(box[2], box[3])
        # One legend for the figure, below the panels, so it covers no start marker.
        if handles:
            fig.legend(*handles, loc="lower center", ncol=2, fontsize=8, frameon=False)
        for ax in list(axes.flat)[len(chosen):]:
            ax.axis("off")
        if image is not None:
            bar = fig.colorbar(image, ax=axes, shrink=0.6)
            bar.set_label("top of the highest occupied cell in the column, z (m)")
        roof = ("" if not np.isfinite(ceiling) else
                f"; cells from the flight volume's top, z = {ceiling:g} m, up are left out")
        fig.suptitle(f"Final occupied map, top-down, {scenario}, {mode} mode\n"
                     f"(white: no occupied cell above the ground layer{roof})", fontsize=11)
        save(fig, root, f"map_{scenario}_{mode}")


def plot_cpu(root, episodes):
    scenarios = ordered(e["meta"]["scenario"] for e in episodes)
    panels = []
    for scenario in scenarios:
        here = [e for e in episodes if e["meta"]["scenario"] == scenario and e["has_metrics"]]
        data, labels = [], []
        for p, mode in ordered((planner_name(e["meta"]), e["meta"]["mode"]) for e in here):
            values = [e["timing"]["planning_cpu_ms"]["p50"] for e in here
                      if planner_name(e["meta"]) == p and e["meta"]["mode"] == mode]
            values = [v for v in values if v and v > 0]
            if values:
                data.append(values)
                labels.append(f"{p}\n{mode}")
        if data:
            panels.append((scenario, data, labels))
    if not panels:
        return
    width = max(6, 1.3 * max(len(d) for _, d, _ in panels))
    fig, axes = plt.subplots(len(panels), 1, figsize=(width, 5 * len(panels)), squeeze=False)
    for ax, (scenario, data, labels) in zip(axes[:, 0], panels):
        ax.boxplot(data, labels=labels)
        ax.set_yscale("log")
        # Plain numbers (0.5, 2, 10) rather than 5x10^-1 on the log axis.
        ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_ylabel("planning CPU per cycle,\nepisode median (ms, log scale)")
        ax.set_title(f"{scenario}: planning CPU time per cycle (one value per episode: its "
                     "median cycle)", fontsize=10)
        ax.grid(True, axis="y", alpha=0.3, which="both")
        plt.setp(ax.get_xticklabels(), rotation=30, ha="right", fontsize=8)
    fig.tight_layout()
    save(fig, root, "planning_cpu")


def plot_outcomes(root, episodes):
    scenarios = ordered(e["meta"]["scenario"] for e in episodes)
    statuses = [s for s in OUTCOME_COLOURS if any(e["record"]["status"] == s for e in episodes)]
    groups = {sc: ordered((planner_name(e["meta"]), e["meta"]["mode"]) for e in episodes
                          if e["meta"]["scenario"] == sc) for sc in scenarios}
    heights = [0.45 * len(groups[sc]) + 1.0 for sc in scenarios]
    fig, axes = plt.subplots(len(scenarios), 1, figsize=(8.5, sum(heights) + 0.5), squeeze=False,
                             gridspec_kw={"height_ratios": heights})
    for ax, scenario in zip(axes[:, 0], scenarios):
        rows = groups[scenario]
        left = np.zeros(len(rows))
        for s in statuses:
            counts = np.array([sum(1 for e in episodes if e["meta"]["scenario"] == scenario
                                   and planner_name(e["meta"]) == p and e["meta"]["mode"] == m
                                   and e["record"]["status"] == s) for p, m in rows])
            ax.barh(range(len(rows)), counts, left=left, color=OUTCOME_COLOURS[s], label=s)
            left += counts
        ax.set_yticks(range(len(rows)), [f"{p}, {m}" for p, m in rows], fontsize=8)
        ax.invert_yaxis()
        ax.set_title(f"{scenario}: outcomes per planner and mode", fontsize=10)
        ax.xaxis.get_major_locator().set_params(integer=True)
    axes[-1, 0].set_xlabel("episodes")
    axes[0, 0].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save(fig, root, "outcomes")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_suite.py DIR")
    root = Path(sys.argv[1])
    episodes = read_episodes(root)
    if not episodes:
        sys.exit(f"plot_suite.py: no episodes under {root / 'episodes'}")
    plot_over_time(root, episodes, coverage=False)
    plot_over_time(root, episodes, coverage=True)
    plot_maps(root, episodes)
    plot_cpu(root, episodes)
    plot_outcomes(root, episodes)
    print(f"plots: {root / 'plots'}")


if __name__ == "__main__":
    main()
