#!/usr/bin/python3
"""Plots of one `wingbeat run` directory (MODEL.md quantities, plotted in engineering units).

Implements: the run plots. Reads DIR/timeseries.csv (columns name_unit, SI:
t_s, phi_rad, ..., P_hg_W) and, when present, DIR/summary.json (frequency_Hz, periods_averaged,
mean_lift_uN, backend) or DIR/case.toml (kinematics.frequency). Writes DIR/plots/:
  pitch.png   theta(t) and phi(t) [deg], phiDot [rad/s] on a twin axis
  lift.png    F_L(t) [uN] (lift, up positive) with its mean over the averaged periods, F_Z [E9]
  moment.png  M_ae,y(t) [uN m] (pitch moment, body y); M_drv [E7] and M_ae,Z [uN m]
  power.png   P_ae,Z, P_ae,y [E12], P_in [E13], P_hg [E14] and their sum P_sys [E11] [mW]
  cop.png     yHat_cp = y_cp/R, zHat_cp = z_cp/c_max [E8] [-]
Time is t/T (T = 1/f) when f is known, else ms; thin vertical lines mark the periods and the
averaging window is shaded. `--compare OTHER` overlays a second run (dashed) on the same axes
and writes compare_<name>.png instead. Columns missing from a file are left out of its plots.
Test: tests/output/test_Plots.cpp
Usage: plot_run.py DIR [--compare OTHERDIR] [--out PLOTDIR]
"""
import argparse
import json
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


class Run:
    """One run directory: columns by name, frequency, averaging window, label."""

    def __init__(self, d):
        self.dir = d
        path = os.path.join(d, "timeseries.csv")
        with open(path) as f:
            header = f.readline().strip().split(",")
        data = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
        if data.size == 0:
            raise SystemExit(f"plot_run.py: {path} has no data rows")
        if data.shape[1] != len(header):
            raise SystemExit(f"plot_run.py: {path}: {len(header)} header names but {data.shape[1]} columns")
        self.col = {name.strip(): data[:, k] for k, name in enumerate(header)}
        if "t_s" not in self.col:
            raise SystemExit(f"plot_run.py: {path} has no t_s column")
        self.summary = {}
        sp = os.path.join(d, "summary.json")
        if os.path.exists(sp):
            try:
                with open(sp) as f:
                    self.summary = json.load(f)
            except (OSError, ValueError):
                self.summary = {}
        self.frequency = self.summary.get("frequency_Hz") or self._case_frequency()
        self.window = None  # (t0, t1) in s
        pa = self.summary.get("periods_averaged")
        if self.frequency and isinstance(pa, list) and len(pa) == 2:
            period = 1.0 / self.frequency
            self.window = ((pa[0] - 1) * period, pa[1] * period)  # periods numbered from 1
            self.window_periods = (int(pa[0]), int(pa[1]))
        name = os.path.basename(os.path.normpath(d))
        backend = str(self.summary.get("backend") or "")
        self.label = backend.split(" (")[0] or name  # "quasi-steady blade element (200 strips, ...)" -> short
        self.name = str(self.summary.get("case") or name)

    def _case_frequency(self):
        cp = os.path.join(self.dir, "case.toml")
        if not os.path.exists(cp):
            return None
        try:
            import tomllib
        except ImportError:  # Python < 3.11
            return None
        try:
            with open(cp, "rb") as f:
                case = tomllib.load(f)
            v = case.get("kinematics", {}).get("frequency")
            return float(v) if v else None
        except (OSError, ValueError, TypeError):
            return None

    def has(self, *names):
        return all(n in self.col for n in names)

    def mean_over_window(self, name):
        """Trapezoidal time mean of a column over the averaging window (whole record if none)."""
        t, y = self.col["t_s"], self.col[name]
        m = np.isfinite(y)
        if self.window:
            m &= (t >= self.window[0] - 1e-12) & (t <= self.window[1] + 1e-12)
        if m.sum() < 2:
            return None
        tt, yy = t[m], y[m]
        return float(np.trapz(yy, tt) / (tt[-1] - tt[0]))


class TimeAxis:
    """t/T when every run knows its frequency, else milliseconds."""

    def __init__(self, runs):
        self.periods = all(r.frequency for r in runs)
        self.label = "t / T" if self.periods else "t [ms]"

    def x(self, run, t=None):
        t = run.col["t_s"] if t is None else np.asarray(t)
        return t * run.frequency if self.periods else t * 1e3

    def decorate(self, ax, run):
        t = run.col["t_s"]
        if run.frequency:
            period = 1.0 / run.frequency
            for k in range(int(np.floor(t[0] / period)), int(np.ceil(t[-1] / period)) + 1):
                ax.axvline(self.x(run, k * period), color="0.75", lw=0.6, zorder=0)
        if run.window:
            ax.axvspan(self.x(run, run.window[0]), self.x(run, run.window[1]), color="tab:orange", alpha=0.07, zorder=0)
        ax.axhline(0.0, color="0.5", lw=0.5, zorder=0)
        ax.grid(False)


STYLES = ["-", "--"]


def plot_lines(ax, runs, axis, items):
    """items: (column, scale, label, color); one solid line per item for run 0, dashed for run 1."""
    drawn = False
    for k, r in enumerate(runs):
        for col, scale, label, color in items:
            if not r.has(col):
                continue
            lab = label if k == 0 else None  # compare mode: line style tells the runs apart (title)
            ax.plot(axis.x(r), r.col[col] * scale, STYLES[k], color=color, lw=1.2, label=lab)
            drawn = True
    return drawn


def finish(fig, axes, runs, axis, path, title):
    for ax in axes:
        axis.decorate(ax, runs[0])
        h, _ = ax.get_legend_handles_labels()
        if h:
            ax.legend(fontsize=8, loc="best")
    axes[-1].set_xlabel(axis.label)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(path)


def title_of(runs, what):
    if len(runs) == 1:
        return f"{what} - {runs[0].name} [{runs[0].label}]"
    return f"{what}\nsolid: {runs[0].name} [{runs[0].label}]    dashed: {runs[1].name} [{runs[1].label}]"


def pitch_plot(runs, axis, path):
    deg = 180.0 / np.pi
    fig, ax = plt.subplots(figsize=(8, 4.2))
    plot_lines(ax, runs, axis, [("theta_rad", deg, r"$\theta$ (pitch)", "tab:blue"), ("phi_rad", deg, r"$\phi$ (flap)", "tab:green")])
    ax.set_ylabel("angle [deg]")
    if all(r.has("phiDot_rad_s") for r in runs):
        tw = ax.twinx()
        for k, r in enumerate(runs):
            tw.plot(axis.x(r), r.col["phiDot_rad_s"], STYLES[k], color="0.45", lw=0.8,
                    label=r"$\dot\phi$" if k == 0 else None)
        tw.set_ylabel(r"$\dot\phi$ [rad/s]", color="0.35")
        lim = max(np.nanmax(np.abs(r.col["phiDot_rad_s"])) for r in runs) * 1.1 or 1.0
        tw.set_ylim(-lim, lim)
        tw.legend(fontsize=8, loc="lower right")
    finish(fig, [ax], runs, axis, path, title_of(runs, "pitch and flap angles"))


def lift_plot(runs, axis, path):
    uN = 1e6
    fig, ax = plt.subplots(figsize=(8, 4.2))
    plot_lines(ax, runs, axis, [("F_L_N", uN, r"$F_L$ (lift, up +)", "tab:blue"), ("F_Z_N", uN, r"$F_Z$ (sensor)", "tab:red")])
    for k, r in enumerate(runs):
        if not r.has("F_L_N"):
            continue
        mean = r.summary.get("mean_lift_uN")
        mean = float(mean) if isinstance(mean, (int, float)) else None
        if mean is None:
            m = r.mean_over_window("F_L_N")
            mean = None if m is None else m * uN
        if mean is None:
            continue
        t0, t1 = r.window if r.window else (r.col["t_s"][0], r.col["t_s"][-1])
        where = f"periods {r.window_periods[0]}-{r.window_periods[1]}" if r.window else "whole record"
        lab = f"mean $F_L$ = {mean:.1f} µN ({where})"
        ax.plot([axis.x(r, t0), axis.x(r, t1)], [mean, mean], STYLES[k], color="k", lw=1.6, label=lab)
    ax.set_ylabel("force [µN]")
    finish(fig, [ax], runs, axis, path, title_of(runs, "lift and sensor force"))


def moment_plot(runs, axis, path):
    uNm = 1e6
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    plot_lines(a1, runs, axis, [("My_Nm", uNm, r"$M_{ae,y}$ (aerodynamic pitch moment, body y)", "tab:blue")])
    a1.set_ylabel("moment [µN·m]")
    plot_lines(a2, runs, axis, [("M_drv_Nm", uNm, r"$M_{drv}$ (driving torque)", "tab:red"),
                                ("M_aeZ_Nm", uNm, r"$M_{ae,Z}$ (aerodynamic, inertial Z)", "tab:purple")])
    a2.set_ylabel("torque [µN·m]")
    finish(fig, [a1, a2], runs, axis, path, title_of(runs, "moments about O"))


def power_plot(runs, axis, path):
    mW = 1e3
    fig, ax = plt.subplots(figsize=(8, 4.6))
    plot_lines(ax, runs, axis, [("P_aeZ_W", mW, r"$P_{ae,Z} = -M_{ae,Z}\,\dot\phi$", "tab:blue"),
                                ("P_aey_W", mW, r"$P_{ae,y} = -M_{ae,y}\,\dot\theta$", "tab:cyan"),
                                ("P_in_W", mW, r"$P_{in} = dK/dt$", "tab:green"),
                                ("P_hg_W", mW, r"$P_{hg} = dV/dt$", "tab:orange")])
    cols = ["P_aeZ_W", "P_aey_W", "P_in_W", "P_hg_W"]
    for k, r in enumerate(runs):
        present = [c for c in cols if r.has(c)]
        if present:
            total = sum(r.col[c] for c in present)
            ax.plot(axis.x(r), total * mW, STYLES[k], color="k", lw=1.6, label=r"$P_{sys}$ (sum)" if k == 0 else None)
    ax.set_ylabel("power [mW]")
    finish(fig, [ax], runs, axis, path, title_of(runs, "power terms [E11]-[E14]"))


def cop_plot(runs, axis, path):
    fig, ax = plt.subplots(figsize=(8, 4.2))
    plot_lines(ax, runs, axis, [("yHat_cp", 1.0, r"$\hat y_{cp} = y_{cp}/R$", "tab:blue"),
                                ("zHat_cp", 1.0, r"$\hat z_{cp} = z_{cp}/c_{max}$", "tab:red")])
    for k, r in enumerate(runs):  # cycle means of summary.json over the averaged periods
        t0, t1 = r.window if r.window else (r.col["t_s"][0], r.col["t_s"][-1])
        for key, color in (("cop_y_hat", "tab:blue"), ("cop_z_hat", "tab:red")):
            v = r.summary.get(key)
            if isinstance(v, (int, float)):
                ax.plot([axis.x(r, t0), axis.x(r, t1)], [v, v], ":", color=color, lw=1.6,
                        label=f"mean {v:.3f}")
    ax.set_ylabel("centre of pressure [-]")
    finish(fig, [ax], runs, axis, path, title_of(runs, "centre of pressure [E8]"))


def main(argv=None):
    p = argparse.ArgumentParser(description="plots of a wingbeat run directory")
    p.add_argument("dir", help="run directory (timeseries.csv, summary.json)")
    p.add_argument("--compare", help="second run directory, overlaid dashed")
    p.add_argument("--out", help="plot folder (default DIR/plots)")
    a = p.parse_args(argv)
    runs = [Run(a.dir)] + ([Run(a.compare)] if a.compare else [])
    if len(runs) == 2 and runs[0].label == runs[1].label:  # same backend: tell them apart by folder
        for r in runs:
            r.label = os.path.basename(os.path.normpath(r.dir))
    out = a.out or os.path.join(a.dir, "plots")
    os.makedirs(out, exist_ok=True)
    axis = TimeAxis(runs)
    prefix = "compare_" if a.compare else ""
    for name, fn in [("pitch", pitch_plot), ("lift", lift_plot), ("moment", moment_plot),
                     ("power", power_plot), ("cop", cop_plot)]:
        fn(runs, axis, os.path.join(out, f"{prefix}{name}.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
