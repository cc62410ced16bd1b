"""The dam break at 1 and 2 ranks: the front agrees within 1% of the column
width at every output time, and the particle counts agree."""
import os, sys
import numpy as np
from mpsrun import run, series, check

L = 0.146
res = {}
for n in (1, 2):
    out = os.path.abspath(f"phys_ranks_np{n}")
    res[n] = (run("input/dam_break_2d.yaml", out, n, "-spacing", 0.008, "-end_time", 0.3,
                  "-output_interval", 0.02), series(out))
ok = True
dt = 0.02
fronts = []
for n in (1, 2):
    ser = res[n][1]
    k = np.abs(ser["t"] / dt - np.round(ser["t"] / dt)) < 1e-6
    fronts.append(dict(zip(np.round(ser["t"][k] / dt).astype(int), ser["front_x"][k])))
common = sorted(set(fronts[0]) & set(fronts[1]))
diff = np.array([abs(fronts[0][c] - fronts[1][c]) for c in common])
print(f"{len(common)} output times; max front difference {diff.max()/L*100:.3f}% of L")
ok &= check(len(common) >= 15, "both runs reach every output time")
ok &= check(diff.max() <= 0.01 * L, "front within 1% of the column width at every output time")
ok &= check(res[1][0]["particles_final"] == res[2][0]["particles_final"], "same particle count")
sys.exit(0 if ok else 1)
