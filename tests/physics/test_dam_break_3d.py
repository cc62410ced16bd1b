"""The small 3D dam break runs at 2 ranks: no particle lost, the front
advances, snapshots and the XDMF index are complete and readable."""
import os, sys
import numpy as np
from mpsrun import run, series, snapshots, check

out = os.path.abspath("phys_dam_break_3d")
s = run("input/dam_break_3d.yaml", out, 2, "-end_time", 0.1)
ser = series(out)
ok = check(s["status"] == "ok" and s["particles_lost"] == 0, "run finished, no particle lost")
ok &= check(ser["front_x"][-1] > ser["front_x"][0] + 0.02, f"front advanced {ser['front_x'][0]:.3f} -> {ser['front_x'][-1]:.3f} m")
snaps = list(snapshots(out))
ok &= check(len(snaps) == s["snapshots"] and all(len(d["id"]) == s["particles"] for _, d in snaps),
            f"{len(snaps)} snapshots with every particle")
ids = snaps[-1][1]["id"]
ok &= check(len(np.unique(ids)) == len(ids), "ids unique")
xmf = open(os.path.join(out, "particles.xmf")).read()
ok &= check(xmf.count("<Time ") == len(snaps), "XDMF names every snapshot")
ok &= check(np.isfinite(snaps[-1][1]["pressure"]).all(), "pressure finite")
sys.exit(0 if ok else 1)
