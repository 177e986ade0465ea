#!/usr/bin/python3
"""Runs a flapping case on one process and on N MPI ranks and compares them (ctest label mpi).

    compare_ranks.py WINGBEAT MPIEXEC "MPIFLAGS" N CASE WORKDIR [--restart]

Pass criteria (exit 0), else exit 1 with the reason:
  - both runs finish; summary.json of the ranked run says `ranks` = N and every rank ended
    with the same pitch angle (ranks_theta_spread_rad = 0);
  - every timeseries.csv column of the ranked run equals the single-process one to round-off:
    max |a - b| <= 1e-9 x (max |a| of the column) + 1e-300 (the ranks add the load sums in
    another order; double precision);
  - --restart: the ranked run's folder, its newest checkpoint of every rank damaged and its
    outputs removed, continued with --restart from the half-period checkpoints, reproduces the
    ranked run's timeseries.csv byte for byte.
"""
import csv, os, shutil, subprocess, sys, json

TOL = 1e-9


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {r.returncode}:\n{r.stdout}")
    return r.stdout


def columns(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    return {h: [float(r[i]) for r in body] for i, h in enumerate(head)}


def main():
    wingbeat, mpiexec, flags, n, case, work = sys.argv[1:7]
    restart = "--restart" in sys.argv[7:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    one, many = os.path.join(work, "one"), os.path.join(work, "many")
    mpi = [mpiexec, "-np", n] + flags.split()
    run([wingbeat, "--threads", "1", "run", case, "--quiet", "--out", one])
    print(run(mpi + [wingbeat, "--threads", "1", "run", case, "--out", many]))
    s = json.load(open(os.path.join(many, "summary.json")))
    if s.get("status") != "finished" or s.get("ranks") != int(n) or s.get("ranks_theta_spread_rad") != 0:
        sys.exit(f"FAIL: summary of {n} ranks: status {s.get('status')}, ranks {s.get('ranks')}, "
                 f"theta spread {s.get('ranks_theta_spread_rad')}")
    a, b = columns(os.path.join(one, "timeseries.csv")), columns(os.path.join(many, "timeseries.csv"))
    if list(a) != list(b) or len(a["t_s"]) != len(b["t_s"]):
        sys.exit("FAIL: the time series differ in shape")
    worst = 0.0
    for k in a:
        scale = max(abs(v) for v in a[k]) or 1.0
        err = max(abs(x - y) for x, y in zip(a[k], b[k])) / scale
        worst = max(worst, err)
        if err > TOL:
            sys.exit(f"FAIL: column {k}: max difference {err:.3e} of its scale > {TOL:g}")
    print(f"{n} ranks vs one process: {len(a)} columns x {len(a['t_s'])} rows, "
          f"largest difference {worst:.3e} of a column's scale (tolerance {TOL:g}); slabs {s['grid'].get('slab_planes')}")
    if restart:
        cont = os.path.join(work, "continued")
        shutil.copytree(many, cont)
        dirs = [cont] + [os.path.join(cont, "ranks", r) for r in sorted(os.listdir(os.path.join(cont, "ranks")))]
        for d in dirs:
            with open(os.path.join(d, "checkpoint.bin"), "r+b") as f:  # damage the newest: the prev one is used
                f.seek(100)
                f.write(b"\0" * 64)
        for name in ("timeseries.csv", "summary.json"):
            os.remove(os.path.join(cont, name))
        run(mpi + [wingbeat, "--threads", "1", "run", case, "--quiet", "--restart", cont])
        if open(os.path.join(cont, "timeseries.csv"), "rb").read() != open(os.path.join(many, "timeseries.csv"), "rb").read():
            sys.exit("FAIL: the continued run's timeseries.csv differs from the uninterrupted one")
        print(f"continued from the half-period checkpoints of {len(dirs)} ranks: timeseries.csv byte for byte equal")
    print("PASS")


if __name__ == "__main__":
    main()
