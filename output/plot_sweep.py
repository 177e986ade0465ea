#!/usr/bin/python3
"""Plots of a `wingbeat sweep` directory: the pitch amplitude and the mean lift against k_h.

Implements: the sweep plots (the parametric study of BENCHMARK_WING.md: k_h in
1-5 uN m/rad at 100 and 120 Hz, Eristalis-like vs honeybee-like planform). Reads SWEEPDIR/sweep.csv
(columns: the swept keys, then mean_lift_uN, theta_max_deg, theta_min_deg, mean_power_mW,
theta_phase_deg, cop_y_hat, cop_z_hat, cop_y_hat_loaded, cop_z_hat_loaded, status, dir) and
writes into SWEEPDIR
  theta_max_vs_kh.png   theta_max [deg] against k_h [uN m/rad]
  lift_vs_kh.png        cycle-mean lift F_L [uN] (right axis: in mg of weight, g = 9.81 m/s^2)
one line per combination of the other swept keys (e.g. frequency, planform). When hinge.k_h was
not swept the first numeric swept key is the abscissa (files named ..._vs_<key>.png). Failed
cases (status != finished) are left out and counted in the title.
Test: tests/output/test_Plots.cpp (run through `wingbeat sweep` in tests/src/test_Sweep.cpp).
Usage: plot_sweep.py SWEEPDIR
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RESULT_COLUMNS = ["mean_lift_uN", "theta_max_deg", "theta_min_deg", "mean_power_mW", "theta_phase_deg",
                  "cop_y_hat", "cop_z_hat", "cop_y_hat_loaded", "cop_z_hat_loaded", "status", "dir"]
G = 9.81  # m/s^2, for lift in mg of weight


def as_float(s):
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: plot_sweep.py SWEEPDIR", file=sys.stderr)
        return 2
    d = argv[0]
    path = os.path.join(d, "sweep.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"plot_sweep.py: {path} has no rows", file=sys.stderr)
        return 2
    keys = [k for k in rows[0].keys() if k not in RESULT_COLUMNS]
    if not keys:
        print(f"plot_sweep.py: {path} has no swept columns", file=sys.stderr)
        return 2
    numeric = [k for k in keys if all(as_float(r[k]) is not None for r in rows)]
    if "hinge.k_h" in keys:
        xkey = "hinge.k_h"
    elif numeric:
        xkey = numeric[0]
    else:
        xkey = keys[0]
    group_keys = [k for k in keys if k != xkey]
    xnum = xkey in numeric
    if xkey == "hinge.k_h":
        xscale, xlabel, xname = 1e6, r"hinge stiffness $k_h$ [µN·m/rad]", "kh"
    else:
        xscale, xlabel, xname = 1.0, xkey, xkey.split(".")[-1]

    ok = [r for r in rows if r.get("status") == "finished"]
    failed = len(rows) - len(ok)
    groups = {}
    for r in ok:
        groups.setdefault(tuple(r[k] for k in group_keys), []).append(r)

    units = {"kinematics.frequency": " Hz", "hinge.k_h": " N·m/rad"}

    def label(g):
        return ", ".join(f"{k.split('.')[-1]} = {v}{units.get(k, '')}" for k, v in zip(group_keys, g)) or "all cases"

    def figure(ycol, ylabel, fname, title, mg_axis=False):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        categories = []
        for g, rs in sorted(groups.items(), key=lambda kv: [(as_float(v) is None, as_float(v) or 0.0, v) for v in kv[0]]):
            pts = []
            for r in rs:
                y = as_float(r[ycol])
                if y is None:
                    continue
                if xnum:
                    pts.append((as_float(r[xkey]) * xscale, y))
                else:
                    if r[xkey] not in categories:
                        categories.append(r[xkey])
                    pts.append((categories.index(r[xkey]), y))
            pts.sort()
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=label(g))
        if not xnum:
            ax.set_xticks(range(len(categories)), categories)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if mg_axis:
            sec = ax.secondary_yaxis("right", functions=(lambda u: u * 1e-6 / G * 1e6, lambda m: m * 1e-6 * G * 1e6))
            sec.set_ylabel("lift [mg of weight]")
        h, _ = ax.get_legend_handles_labels()
        if h:
            ax.legend(fontsize=8)
        extra = f" ({failed} failed case{'s' if failed != 1 else ''} left out)" if failed else ""
        ax.set_title(f"{title} - {os.path.basename(os.path.abspath(d))}{extra}", fontsize=10)
        fig.tight_layout()
        out = os.path.join(d, fname)
        fig.savefig(out, dpi=120)
        plt.close(fig)
        print(out)

    figure("theta_max_deg", r"$\theta_{max}$ [deg]", f"theta_max_vs_{xname}.png", "pitch amplitude")
    figure("mean_lift_uN", r"cycle-mean lift $F_L$ [µN]", f"lift_vs_{xname}.png", "mean lift", mg_axis=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
