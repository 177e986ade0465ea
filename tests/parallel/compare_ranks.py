#!/usr/bin/python3
"""Runs a flapping case on one process and on N MPI ranks and compares them (ctest label mpi).

    compare_ranks.py WINGBEAT MPIEXEC "MPIFLAGS" N CASE WORKDIR [--restart] [--vtk-stride S]
                     [--cut-axis y|z]

--cut-axis A runs a copy of the case with lbm.cut_axis = A (nested grids: the slab axis).

Pass criteria (exit 0), else exit 1 with the reason:
  - both runs finish; summary.json of the ranked run says `ranks` = N and every rank ended
    with the same pitch angle (ranks_theta_spread_rad = 0); with --cut-axis, its grid was cut
    along that axis (grid.slab_axis);
  - every timeseries.csv column of the ranked run equals the single-process one to round-off:
    max |a - b| <= 1e-9 x (max |a| of the column) + 1e-300 (the ranks add the load sums in
    another order; double precision);
  - --vtk-stride S: both runs write flow snapshots every half period with output.vtk_stride S;
    the ranked run's .vthb has the same levels, one level-0 piece per rank, each piece its own
    .vti file, and on every level the pieces put together equal the single-process snapshot
    cell for cell: every field within 1e-6 of its largest magnitude (float output of
    populations equal to round-off), the blanking of covered cells (vtkGhostType) equal;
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


def with_lines(case, work, table, lines, name):
    """A copy of the case with `lines` added at the top of its [table]."""
    text = open(case).read()
    if f"\n[{table}]\n" not in text:
        sys.exit(f"FAIL: {case} has no [{table}] table to add {lines!r} to")
    text = text.replace(f"\n[{table}]\n", f"\n[{table}]\n{lines}")
    path = os.path.join(work, name)
    open(path, "w").write(text)
    return path


def with_snapshots(case, work, stride):
    """A copy of the case that writes flow snapshots every half period."""
    return with_lines(case, work, "output", f"vtk_every_periods = 0.5\nvtk_stride = {stride}\n", "case_vtk.toml")


def with_cut_axis(case, work, axis):
    """A copy of the case whose nested grids are cut along `axis`."""
    return with_lines(case, work, "lbm", f'cut_axis = "{axis}"\n', "case_axis.toml")


def levels(path):
    """Every level's pieces of a .vthb put together: [{field: array (nz, ny, nx, comps)}] per
    level (the blanking array vtkGhostType among the fields), and the pieces per level."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLUniformGridAMRReader()
    r.SetFileName(path)
    r.SetMaximumLevelsToReadByDefault(0)  # 0: every level
    r.Update()
    amr = r.GetOutput()
    out, counts = [], []
    for level in range(amr.GetNumberOfLevels()):
        grids = [amr.GetDataSet(level, b) for b in range(amr.GetNumberOfDataSets(level))]
        if not grids or any(g is None for g in grids):
            sys.exit(f"FAIL: {path}: a piece of level {level} named in the index could not be read")
        out.append(assemble(grids, np, vtk_to_numpy))
        counts.append(len(grids))
    return out, counts


def assemble(grids, np, vtk_to_numpy):
    """The pieces of one level placed by their origins into one array per field."""
    h = grids[0].GetSpacing()
    o = [min(g.GetOrigin()[a] for g in grids) for a in range(3)]
    pieces = []
    for g in grids:
        first = [round((g.GetOrigin()[a] - o[a]) / h[a]) for a in range(3)]
        dims = [d - 1 for d in g.GetDimensions()]
        cd = g.GetCellData()
        names = [k for k in ("velocity", "pressure", "vorticity", "Q", "vtkGhostType") if cd.GetArray(k) is not None]
        fields = {k: vtk_to_numpy(cd.GetArray(k)).astype(float).reshape(dims[2], dims[1], dims[0], -1) for k in names}
        pieces.append((first, dims, fields))
    lo = [min(p[0][a] for p in pieces) for a in range(3)]
    hi = [max(p[0][a] + p[1][a] for p in pieces) for a in range(3)]
    out = {k: np.full((hi[2] - lo[2], hi[1] - lo[1], hi[0] - lo[0], v.shape[-1]), np.nan)
           for k, v in pieces[0][2].items()}
    for first, dims, fields in pieces:
        z, y, x = (first[a] - lo[a] for a in (2, 1, 0))
        for k, v in fields.items():
            out[k][z:z + dims[2], y:y + dims[1], x:x + dims[0]] = v
    return out


def compare_snapshots(one, many, n):
    import numpy as np
    names = sorted(f for f in os.listdir(os.path.join(one, "vtk")) if f.endswith(".vthb"))
    if not names or names != sorted(f for f in os.listdir(os.path.join(many, "vtk")) if f.endswith(".vthb")):
        sys.exit(f"FAIL: snapshots differ: {names} vs {os.listdir(os.path.join(many, 'vtk'))}")
    worst = 0.0
    for name in names:
        a, _ = levels(os.path.join(one, "vtk", name))
        b, pieces = levels(os.path.join(many, "vtk", name))
        files = os.listdir(os.path.join(many, "vtk", name[:-5]))
        if len(a) != len(b) or pieces[0] != n or len(files) != sum(pieces):
            sys.exit(f"FAIL: {name}: {len(b)} levels with {pieces} pieces in the index, {len(files)} files; "
                     f"expected {len(a)} levels, {n} level-0 pieces")
        for level, (la, lb) in enumerate(zip(a, b)):
            for k in la:
                if k not in lb or la[k].shape != lb[k].shape or np.isnan(lb[k]).any():
                    sys.exit(f"FAIL: {name}: level {level} {k}: the pieces do not tile the snapshot")
                err = np.abs(la[k] - lb[k]).max() / (np.abs(la[k]).max() or 1.0)
                worst = max(worst, err)
                if err > 1e-6:
                    sys.exit(f"FAIL: {name}: level {level} {k}: max difference {err:.3e} of its scale > 1e-6")
    print(f"{len(names)} snapshots: {n} level-0 pieces each, {len(a)} levels, largest field difference "
          f"{worst:.3e} of its scale (tolerance 1e-6)")


def main():
    wingbeat, mpiexec, flags, n, case, work = sys.argv[1:7]
    extra = sys.argv[7:]
    restart = "--restart" in extra
    stride = int(extra[extra.index("--vtk-stride") + 1]) if "--vtk-stride" in extra else 0
    axis = extra[extra.index("--cut-axis") + 1] if "--cut-axis" in extra else None
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    if axis:
        case = with_cut_axis(case, work, axis)
    if stride:
        case = with_snapshots(case, work, stride)
    one, many = os.path.join(work, "one"), os.path.join(work, "many")
    mpi = [mpiexec, "-np", n] + flags.split()
    run([wingbeat, "--threads", "1", "run", case, "--quiet", "--out", one])
    print(run(mpi + [wingbeat, "--threads", "1", "run", case, "--out", many]))
    s = json.load(open(os.path.join(many, "summary.json")))
    if s.get("status") != "finished" or s.get("ranks") != int(n) or s.get("ranks_theta_spread_rad") != 0:
        sys.exit(f"FAIL: summary of {n} ranks: status {s.get('status')}, ranks {s.get('ranks')}, "
                 f"theta spread {s.get('ranks_theta_spread_rad')}")
    if axis and s["grid"].get("slab_axis") != axis:
        sys.exit(f"FAIL: the grid was cut along {s['grid'].get('slab_axis')}, not {axis}")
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
          f"largest difference {worst:.3e} of a column's scale (tolerance {TOL:g}); {s['grid'].get('slab_axis')} slabs "
          f"{s['grid'].get('slab_planes')}")
    if stride:
        compare_snapshots(one, many, int(n))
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
