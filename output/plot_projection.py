#!/usr/bin/env python3
"""Plots the scaling PROJECTION of `wingbeat_mpi projection --csv FILE` (src/parallel/
ScalingProjection.hpp): parallel efficiency against ranks, one line per study and decomposition,
one panel per CSV. Every panel is titled as a projection with the assumptions of its CSV's
first line. Usage: plot_projection.py OUT.png A.csv [B.csv ...]"""
import csv
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        head = f.readline().lstrip("# ").strip()
        rows = [r for r in csv.DictReader(f) if r["feasible"] == "1"]
    return head, rows


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, files = argv[1], argv[2:]
    fig, axes = plt.subplots(1, len(files), figsize=(6.5 * len(files), 4.8), squeeze=False)
    for ax, path in zip(axes[0], files):
        head, rows = read(path)
        keys = sorted({(r["study"], r["decomposition"]) for r in rows})
        for study, dec in keys:
            pts = [(int(r["ranks"]), float(r["efficiency"])) for r in rows if r["study"] == study and r["decomposition"] == dec]
            ax.plot(*zip(*pts), "o-" if dec == "slab" else "s--", label=f"{study}, {dec}")
        ax.set_xscale("log", base=2)
        ax.set_ylim(0, 1.05)
        ax.set_xlabel("ranks (nodes or GPUs)")
        ax.set_ylabel("parallel efficiency")
        assumptions = head.replace("PROJECTION (model, not measured): ", "")
        ax.set_title("PROJECTION, not measured\n" + textwrap.fill(assumptions, 70), fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
