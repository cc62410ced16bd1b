"""Dam break (Koshizuka & Oka 1996 geometry): surge front against Martin &
Moyce (1952) and the K&O experiment, T = t sqrt(2g/L), Z = x/L, no time shift,
compared until the simulated front reaches Z = 3.9 (the far wall is at Z = 4).
The bar is the original method: our RMS error must not exceed that of K&O's
own MPS computation (reference/ko1996_front_mps_pysph.csv) against the same
experiment over the same window. The residual column at the back wall
(probe column_eta) against Martin & Moyce's table, tau = t sqrt(g/L),
eta = h/(2L): no MPS curve to set a bar, so the column must follow the
experiment to a tenth of its initial height (RMS, no time shift)."""
import os, sys
import numpy as np
from mpsrun import run, series, reference, check

L, g = 0.146, 9.81
out = os.path.abspath("phys_dam_break")
s = run("input/dam_break_2d.yaml", out, 2, "-end_time", 0.3, "-output_interval", 0.05)
ser = series(out)
T = ser["t"] * np.sqrt(2 * g / L)
Z = ser["front_x"] / L
T_end = T[np.argmax(Z >= 3.9)] if (Z >= 3.9).any() else T[-1]
ok = check(s["status"] == "ok" and s["particles_lost"] == 0, "run finished, no particle lost")
ko_mps = reference("ko1996_front_mps_pysph.csv")
for name in ("mm1952_n2_2_front_table.csv", "ko1996_front_exp_pysph.csv"):
    ref = reference(name)
    sel = (ref["T"] <= T_end) & (ref["T"] > 0)
    err = np.interp(ref["T"][sel], T, Z) - ref["Z"][sel]
    rms = np.sqrt(np.mean(err ** 2))
    limit = np.sqrt(np.mean((np.interp(ref["T"][sel], ko_mps["T"], ko_mps["Z"]) - ref["Z"][sel]) ** 2))
    print(f"{name}: K&O 1996 MPS has RMS error {limit:.3f} L over the same window")
    print(f"{name}: {sel.sum()} points up to T = {T_end:.2f}; RMS error {rms:.3f} L,"
          f" max {np.abs(err).max():.3f} L, mean {err.mean():+.3f} L (positive: simulated front ahead)")
    ok &= check(rms < limit, f"front RMS error against {name} {rms:.3f} < {limit}")
ref = reference("mm1952_n2_2_residual_height_table.csv")
tau, eta = ser["t"] * np.sqrt(g / L), ser["column_eta"] / (2 * L)
sel = ref["tau"] <= tau[-1]
err = np.interp(ref["tau"][sel], tau, eta) - ref["eta"][sel]
rms = np.sqrt(np.mean(err ** 2))
print(f"residual column: {sel.sum()} points up to tau = {tau[-1]:.2f}; RMS error {rms:.3f}, max {err[np.argmax(np.abs(err))]:+.3f} "
      "(positive: simulated column higher)")
ok &= check(sel.sum() >= 8 and rms < 0.1, f"residual column RMS error {rms:.3f} < 0.1 of the initial height")
sys.exit(0 if ok else 1)
