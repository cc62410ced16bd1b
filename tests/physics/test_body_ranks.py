"""A floating box that rolls and drifts across the boundary between ranks:
the roll, sway and heave series at 1 and 2 ranks agree at every output time,
and at 2 ranks the body's particles are owned by both ranks at some time with
none lost or duplicated."""
import os, sys
import numpy as np
from mpsrun import run, series, snapshots, check

# A tight solver tolerance: at rtol 1e-8 two 1-rank runs that differ only in
# the tolerance drift apart by degrees within a second (the coupled motion
# amplifies round-off), so the comparison is made where the solver is exact.
opts = ["-spacing", 0.01, "-end_time", 0.6, "-output_interval", 0.05, "-bodies_0_velocity", "0.4,0",
        "-ppe_ksp_rtol", 1e-10]
res = {}
for n in (1, 2):
    out = os.path.abspath(f"phys_body_np{n}")
    res[n] = (run("input/roll_decay_2d.yaml", out, n, *opts), series(out), out)
ok = True
dt = 0.05
rows = []
for n in (1, 2):
    ser = res[n][1]
    k = np.abs(ser["t"] / dt - np.round(ser["t"] / dt)) < 1e-6
    rows.append({int(round(t / dt)): (r, x, z) for t, r, x, z in zip(ser["t"][k], ser["box_roll"][k], ser["box_x"][k], ser["box_z"][k])})
common = sorted(set(rows[0]) & set(rows[1]))
droll = max(abs(rows[0][c][0] - rows[1][c][0]) for c in common)
dpos = max(max(abs(rows[0][c][1] - rows[1][c][1]), abs(rows[0][c][2] - rows[1][c][2])) for c in common)
print(f"{len(common)} output times: max roll difference {droll:.4f} deg, max position difference {dpos*1e3:.4f} mm")
ok &= check(len(common) >= 12, "both runs reach every output time")
ok &= check(droll < 0.01, "roll within 0.01 deg (0.1% of the initial heel) at every output time")
ok &= check(dpos < 1e-3 * 0.01, "sway and heave within 0.1% of a spacing")
x0 = rows[0][common[0]][1]
ok &= check(rows[0][common[-1]][1] - x0 > 0.03, f"the body drifted {rows[0][common[-1]][1] - x0:.3f} m")
# ownership at 2 ranks: the body's particles are those walls that moved
snaps = list(snapshots(res[2][2]))
ok &= check(all(len(np.unique(d["id"])) == len(d["id"]) == res[2][0]["particles"] for _, d in snaps),
            "every id exactly once in every snapshot")
first, last = snaps[0][1], snaps[-1][1]
x0 = dict(zip(first["id"], first["position"][:, 0]))
body = np.array([i for i, x, k in zip(last["id"], last["position"][:, 0], last["kind"]) if k != 0 and abs(x - x0[i]) > 1e-9])
body_ranks = [set(d["rank"][np.isin(d["id"], body)]) for _, d in snaps]
ok &= check(len(body) > 0 and all(np.isin(body, d["id"]).all() for _, d in snaps), f"{len(body)} body particles present in every snapshot")
ok &= check(any(len(r) == 2 for r in body_ranks), "body particles owned by both ranks at some time")
sys.exit(0 if ok else 1)
