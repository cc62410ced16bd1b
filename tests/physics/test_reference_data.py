"""The MARIN dam-break heights (tests/data/reference/marin2005_dam_break_heights.csv)
hold the stations the file says: its source's header names the columns in
another order than they hold, so the reordering is checked against the
physics. The flow leaves the column (x 1.992-3.22 m) towards the left wall,
so it reaches H3 (x = 1.488 m) first, then H2 (0.992 m), then H1 (0.496 m,
behind the obstacle); H4 (2.638 m) starts in the column at its 0.55 m and
falls. Samples every 10 ms, heights between 0 and the tank's 1 m. And the
study script's reading of a gauge: a dry gauge (NaN) is no water, and the
arrival is the first sample above 0.05 m."""
import os, sys
import numpy as np
from mpsrun import ROOT, reference, check

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import dam_break_obstacle as D  # noqa: E402

ref = reference("marin2005_dam_break_heights.csv")
t = ref["t"]
arr = {n: D.arrival(t, ref[n]) for n in ("H1", "H2", "H3")}
print("arrival above 0.05 m: " + ", ".join(f"{n} {a:.3f} s" for n, a in arr.items()))
ok = check(arr["H3"] < arr["H2"] < arr["H1"], "the flow reaches H3, then H2, then H1")
ok &= check(all(ref[n][0] < 0.002 for n in ("H1", "H2", "H3")), "H1-H3 dry at t = 0")
ok &= check(abs(ref["H4"][0] - 0.55) < 0.01 and ref["H4"][-1] < 0.3, f"H4 starts at the column's height ({ref['H4'][0]:.3f} m) and falls")
ok &= check(np.allclose(np.diff(t), 0.01, atol=2e-4) and t[-1] > 2.9, f"samples every 10 ms to {t[-1]:.2f} s")
ok &= check(all(((ref[n] >= 0) & (ref[n] < 1)).all() for n in D.STATIONS), "heights within the tank")
h = D.heights({"g": np.array([np.nan, 0.01, 0.2, np.nan])}, "g")
ok &= check(list(h) == [0, 0.01, 0.2, 0], "a dry gauge reads no water")
ok &= check(D.arrival(np.array([0.0, 0.1, 0.2, 0.3]), h) == 0.2, "arrival: the first sample above 0.05 m")
sys.exit(0 if ok else 1)
