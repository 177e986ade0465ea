#!/usr/bin/python3
"""`wingbeat bench --scaling --ranks 1,2` on a tiny case (ctest label mpi).

    check_bench_ranks.py WINGBEAT "LAUNCHER" CASE WORKDIR

Runs the scaling benchmark with one thread, the ranks scan 1 and 2 through LAUNCHER (the coupled
case on `LAUNCHER -np R wingbeat --threads 1 bench --case CASE`), and checks scaling.csv:
  - one "ranks" row per rank count, with ranks = 1 and 2, 1 thread each, MLUPS > 0 and a share
    of the bulk kernel in (0, 2] (the bulk reference runs on every rank at once and is summed);
  - the 1-rank row has no halo; the 2-rank row reports the halo bytes per rank and step that the
    tiny grid's exchange must carry at least, the 9 crossing populations of one whole z plane
    (9 nx ny values in double), and an exchange time > 0;
  - the 2-rank point's JSON holds the phase times of both ranks.
Exit 0 on success, else 1 with the reason.
"""
import csv, json, os, shutil, subprocess, sys


def main():
    wingbeat, launcher, case, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    cmd = [wingbeat, "bench", "--scaling", "--max-threads", "1", "--sizes", "16", "--resolutions", "3", "--n", "16",
           "--steps", "2", "--case", case, "--case-steps", "12", "--ranks", "1,2", "--launcher", launcher, "--out", work]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(r.stdout)
    if r.returncode != 0:
        sys.exit(f"FAIL: bench --scaling exited {r.returncode}")
    rows = [x for x in csv.DictReader(open(os.path.join(work, "scaling.csv"))) if x["scan"] == "ranks"]
    if sorted(int(x["ranks"]) for x in rows) != [1, 2]:
        sys.exit(f"FAIL: ranks rows {[x['ranks'] for x in rows]}, expected 1 and 2")
    grid = json.load(open(os.path.join(work, "case_ranks_r2_t1_s0.json")))
    nx, ny = grid["grid"]["cells"][0], grid["grid"]["cells"][1]
    for x in rows:
        n, mlups, share = int(x["ranks"]), float(x["mlups"]), float(x["share_of_bulk"])
        halo, ms = float(x["halo_bytes_per_rank_step"]), float(x["halo_ms_per_step"])
        if int(x["threads"]) != 1 or not mlups > 0 or not 0 < share <= 2:
            sys.exit(f"FAIL: {n} ranks: threads {x['threads']}, MLUPS {mlups}, share of bulk {share}")
        if n == 1 and (halo != 0 or ms != 0):
            sys.exit(f"FAIL: 1 rank reports a halo ({halo} B, {ms} ms)")
        if n == 2 and (halo < 9 * nx * ny * 8 or not ms > 0):
            sys.exit(f"FAIL: 2 ranks: halo {halo} B per rank and step (at least {9 * nx * ny * 8}), {ms} ms")
    if len(grid.get("timing_per_rank", [])) != 2:
        sys.exit("FAIL: the 2-rank point has no phase times for both ranks")
    print(f"PASS: ranks rows {[(x['ranks'], x['mlups'], x['halo_bytes_per_rank_step']) for x in rows]}")


if __name__ == "__main__":
    main()
