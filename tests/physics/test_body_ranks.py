"""A floating box that rolls and drifts across the boundary between ranks:
the roll, sway and heave series at 1 and 2 ranks agree within solver
tolerance at every output time, and at 2 ranks the body's particles are
owned by both ranks at some time with none lost or duplicated.

The coupled motion amplifies any perturbation (two 1-rank runs that differ
only in the solver tolerance, 1e-10 against 1e-12, drift apart by about
1e-4 deg and 1e-7 m in 0.6 s; with rtol 1e-8, by degrees within a second),
so the runs use rtol 1e-10 and the bound is 0.5% of the initial heel and 1%
of a spacing: a missing force contribution or a misplaced particle from one
rank shows far above it. A 3-rank run (oversubscribed) adds a second
partition and makes sure the body straddles a rank boundary."""
import os, sys
import numpy as np
from mpsrun import run, series, snapshots, check

# A tight solver tolerance: at rtol 1e-8 two 1-rank runs that differ only in
# the tolerance drift apart by degrees within a second (the coupled motion
# amplifies round-off), so the comparison is made where the solver is exact.
opts = ["-spacing", 0.01, "-end_time", 0.6, "-output_interval", 0.05, "-bodies_0_velocity", "0.4,0",
        "-ppe_ksp_rtol", 1e-10]
res = {}
for n in (1, 2, 3):
    out = os.path.abspath(f"phys_body_np{n}")
    res[n] = (run("input/roll_decay_2d.yaml", out, n, *opts), series(out), out)
ok = True
dt = 0.05
rows = []
for n in (1, 2, 3):
    ser = res[n][1]
    k = np.abs(ser["t"] / dt - np.round(ser["t"] / dt)) < 1e-6
    rows.append({int(round(t / dt)): (r, x, z) for t, r, x, z in zip(ser["t"][k], ser["box_roll"][k], ser["box_x"][k], ser["box_z"][k])})
common = sorted(set(rows[0]) & set(rows[1]) & set(rows[2]))


def differ(a, b):
    return (max(abs(a[c][0] - b[c][0]) for c in common),
            max(max(abs(a[c][1] - b[c][1]), abs(a[c][2] - b[c][2])) for c in common))


ok &= check(len(common) >= 12, "all runs reach every output time")
for n, other in ((2, rows[1]), (3, rows[2])):
    droll, dpos = differ(rows[0], other)
    print(f"1 vs {n} ranks over {len(common)} output times: roll {droll:.2e} deg, position {dpos:.2e} m")
    ok &= check(droll < 0.05 and dpos < 0.01 * 0.01, f"1 vs {n} ranks: roll within 0.5% of the heel, sway and heave within 1% of a spacing")
x0 = rows[0][common[0]][1]
ok &= check(rows[0][common[-1]][1] - x0 > 0.03, f"the body drifted {rows[0][common[-1]][1] - x0:.3f} m")
# ownership: the body's particles are those walls that moved
snaps = list(snapshots(res[2][2])) + list(snapshots(res[3][2]))
ok &= check(all(len(np.unique(d["id"])) == len(d["id"]) == res[2][0]["particles"] for _, d in snaps),
            "every id exactly once in every snapshot (2 and 3 ranks)")
first, last = snaps[0][1], snaps[-1][1]
x0 = dict(zip(first["id"], first["position"][:, 0]))
body = np.array([i for i, x, k in zip(last["id"], last["position"][:, 0], last["kind"]) if k != 0 and abs(x - x0[i]) > 1e-9])
body_ranks = [set(d["rank"][np.isin(d["id"], body)]) for _, d in snaps]
ok &= check(len(body) > 0 and all(np.isin(body, d["id"]).all() for _, d in snaps), f"{len(body)} body particles present in every snapshot")
ok &= check(any(len(r) >= 2 for r in body_ranks), "body particles owned by two ranks at once at some time")
sys.exit(0 if ok else 1)
