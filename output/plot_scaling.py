#!/usr/bin/env python3
"""Plots of `wingbeat bench --scaling` (src/bench/ScalingBench.hpp) from DIR/scaling.csv:
  scaling_threads.png  MLUPS against threads (bulk kernel and coupled case) with the parallel
                       efficiency E(T) = MLUPS(T) / (T MLUPS(1)) on a second axis;
  scaling_size.png     MLUPS against problem size: bulk n^3 cells, coupled case cells per chord;
  scaling_phases.png   stacked bars of the per-phase wall-time shares of the coupled points;
  scaling_ranks.png    (with a ranks scan) the coupled case on R ranks x T threads: MLUPS and
                       share of bulk, with the halo exchange's share of the step loop.
Usage: plot_scaling.py DIR"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PHASES = ["bulk", "faces", "sponge", "restrict", "explode", "links", "bounce_back", "refill", "loads",
          "pitch_ode", "output", "halo", "other"]


def read(d):
    with open(Path(d) / "scaling.csv") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r.setdefault("ranks", "1")  # a scaling.csv without the ranks column: every point on one process
        for k in ("threads", "size", "ranks"):
            r[k] = int(r[k])
        for k in r:
            if k not in ("kind", "scan", "threads", "size", "ranks"):
                r[k] = float(r[k])
    return rows


def threads_plot(rows, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    ax2 = ax.twinx()
    for kind, style in (("bulk", "o-"), ("case", "s-")):
        pts = sorted((r for r in rows if r["kind"] == kind and r["scan"] == "threads"), key=lambda r: r["threads"])
        if not pts:
            continue
        t = [r["threads"] for r in pts]
        label = "bulk kernel" if kind == "bulk" else "coupled case"
        ax.plot(t, [r["mlups"] for r in pts], style, label=label)
        ax2.plot(t, [r["parallel_efficiency"] for r in pts], style, alpha=0.4, label=label + " efficiency")
    ax.set_xlabel("threads")
    ax.set_ylabel("MLUPS")
    ax2.set_ylabel("parallel efficiency")
    ax2.set_ylim(0, 1.2)
    ax.legend(loc="upper left")
    ax.set_title("strong scaling")
    fig.tight_layout()
    fig.savefig(out / "scaling_threads.png", dpi=120)
    plt.close(fig)


def size_plot(rows, out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 4))
    bulk = sorted((r for r in rows if r["kind"] == "bulk" and r["scan"] == "size"), key=lambda r: r["size"])
    case = sorted((r for r in rows if r["kind"] == "case" and r["scan"] == "size"), key=lambda r: r["size"])
    if bulk:
        a.plot([r["size"] ** 3 / 1e6 for r in bulk], [r["mlups"] for r in bulk], "o-")
        for r in bulk:
            a.annotate(f"{r['size']}³", (r["size"] ** 3 / 1e6, r["mlups"]), fontsize=8)
        a.set_xscale("log")
    a.set_xlabel("cells (M)")
    a.set_ylabel("MLUPS")
    a.set_title(f"bulk kernel, {bulk[0]['threads'] if bulk else '?'} threads")
    if case:
        b.plot([r["size"] for r in case], [r["mlups"] for r in case], "s-", label="coupled")
        b.plot([r["size"] for r in case], [r["share_of_bulk"] * 100 for r in case], "^--", label="% of bulk")
        b.legend()
    b.set_xlabel("cells per mean chord")
    b.set_ylabel("MLUPS / % of bulk")
    b.set_title("coupled case")
    fig.tight_layout()
    fig.savefig(out / "scaling_size.png", dpi=120)
    plt.close(fig)


def phases_plot(rows, out):
    case = [r for r in rows if r["kind"] == "case"]
    if not case:
        return
    labels = [f"{r['scan']}\n{r['ranks']}x{r['threads']}" + (f"\nc/dx={r['size']}" if r["size"] else "") for r in case]
    fig, ax = plt.subplots(figsize=(max(6, 0.8 * len(case) + 2), 4.5))
    bottom = [0.0] * len(case)
    colours = plt.get_cmap("tab20").colors
    for i, p in enumerate(PHASES):
        tot = [sum(r[q + "_s"] for q in PHASES) or 1.0 for r in case]
        v = [100 * r[p + "_s"] / t for r, t in zip(case, tot)]
        ax.bar(range(len(case)), v, bottom=bottom, label=p, color=colours[i % len(colours)])
        bottom = [x + y for x, y in zip(bottom, v)]
    ax.set_xticks(range(len(case)))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("share of wall time (%)")
    ax.legend(fontsize=7, bbox_to_anchor=(1.01, 1), loc="upper left")
    ax.set_title("coupled case: time per phase")
    fig.tight_layout()
    fig.savefig(out / "scaling_phases.png", dpi=120)
    plt.close(fig)


def ranks_plot(rows, out):
    pts = [r for r in rows if r["kind"] == "case" and r["scan"] == "ranks"]
    if not pts:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    x = range(len(pts))
    ax.bar(x, [r["mlups"] for r in pts], color="tab:blue", label="coupled MLUPS")
    for i, r in enumerate(pts):
        total = sum(r[q + "_s"] for q in PHASES) or 1.0
        ax.annotate(f"{100 * r['share_of_bulk']:.0f} % of bulk\nhalo {100 * r['halo_s'] / total:.0f} %\n"
                    f"{r['halo_bytes_per_rank_step'] / 1e3:.0f} kB/rank/step", (i, r["mlups"]), ha="center",
                    va="bottom", fontsize=7)
    ax.set_xticks(list(x))
    ax.set_xticklabels([f"{r['ranks']} ranks x {r['threads']} threads" for r in pts], fontsize=8)
    ax.set_ylabel("MLUPS")
    ax.set_ylim(0, 1.35 * max(r["mlups"] for r in pts))
    ax.set_title("coupled case: ranks x threads (measured)")
    fig.tight_layout()
    fig.savefig(out / "scaling_ranks.png", dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = Path(sys.argv[1])
    rows = read(d)
    threads_plot(rows, d)
    size_plot(rows, d)
    phases_plot(rows, d)
    ranks_plot(rows, d)
    extra = ", scaling_ranks.png" if any(r["scan"] == "ranks" for r in rows) else ""
    print(f"wrote {d}/scaling_threads.png, scaling_size.png, scaling_phases.png{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
