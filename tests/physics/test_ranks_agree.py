"""The dam break at 1 and 2 ranks: the front agrees within 1% of the column
width at every output time, the particle counts agree, and so does the
last pressure matrix (rows exactly, nonzeros within 1%); both runs refill
a kept preconditioner's matrix in its arrays; on 2 ranks the partition
balances the matrix's nonzeros within the rebalance threshold."""
import os, sys
import numpy as np
from mpsrun import run, series, at_times, check

L = 0.146
res = {}
for n in (1, 2):
    out = os.path.abspath(f"phys_ranks_np{n}")
    res[n] = (run("input/dam_break_2d.yaml", out, n, "-spacing", 0.008, "-end_time", 0.3,
                  "-output_interval", 0.02), series(out))
ok = True
due = 0.02 * np.arange(1, 16)   # the output times: the steps differ between rank counts (within solver tolerance)
fronts = [at_times(ser, "front_x", due) for ser in (res[1][1], res[2][1])]
diff = np.abs(fronts[0] - fronts[1])
print(f"{len(due)} output times; max front difference {diff.max()/L*100:.3f}% of L")
ok &= check(min(res[n][1]["t"][-1] for n in (1, 2)) >= 0.3, "both runs reach the end")
ok &= check(diff.max() <= 0.01 * L, "front within 1% of the column width at every output time")
ok &= check(res[1][0]["particles_final"] == res[2][0]["particles_final"], "same particle count")
sm = [res[n][0] for n in (1, 2)]
print("pressure matrix rows", [x["ppe_rows"] for x in sm], "nonzeros", [x["ppe_nonzeros"] for x in sm],
      "refills", [x["ppe_refills"] for x in sm], "of", [x["steps"] for x in sm], "steps")
ok &= check(sm[0]["ppe_rows"] == sm[1]["ppe_rows"] > 0, "same pressure matrix rows")
ok &= check(sm[0]["ppe_nonzeros"] > 10 * sm[0]["ppe_rows"] and
            abs(sm[0]["ppe_nonzeros"] - sm[1]["ppe_nonzeros"]) <= 0.01 * sm[0]["ppe_nonzeros"],
            "pressure matrix nonzeros within 1%")
ok &= check(all(x["ppe_refills"] > 0 for x in sm), "the matrix refilled in its arrays at both rank counts")
imb = [x["parallel"]["ppe_nonzeros_imbalance"] for x in sm]
print("largest rank's pressure nonzeros over the mean", imb)
# the partition weighs each pressure row by its nonzeros in the last matrix (a free-surface row has
# one): with the kinds' model for weights (fluid 2, wall 1) the largest rank held 1.33 times the mean
# at the end here, with the rows' own lengths 1.15, within the scene's rebalance_threshold of 1.2
ok &= check(imb[0] == 1 and 1 < imb[1] <= 1.2,
            "the pressure matrix's nonzeros: one rank holds them all, on two the larger part within 1.2 of the mean")
sys.exit(0 if ok else 1)
