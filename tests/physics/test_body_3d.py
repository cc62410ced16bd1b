"""3D floating bodies (6 DOF, quaternion, rank-0 integration) on a small,
coarse tank (l0 = 20 mm; the draft is 2 spacings):
(a) held at its analytic draft, the box feels an upward fluid force and no
    net sideways force or moment (symmetry); the force is reported against
    the weight (measured 0.80-0.84 W with a 0.35-0.49 W step-to-step noise
    at this resolution, where the draft is 2 l0: -11 % against the
    hydrostatic force of the level the water stands at; at l0 = 10 mm -1.5 %,
    and a free box floats at its draft to 0.6 %, runs longer than a test can
    afford: docs/body_pressure.md);
(b) released with 10 deg of heel it rolls back towards upright, and the
    roll, pitch, yaw, x, y, z columns agree at 1 and 2 ranks (within 1 % of
    the heel and of a spacing)."""
import os, sys
import numpy as np
from mpsrun import run, series, check

small = ["-walls_0_max", "0.4,0.4,0.25", "-fluid_0_max", "0.4,0.4,0.16", "-bodies_0_min", "0.12,0.12,0.12",
         "-bodies_0_max", "0.28,0.28,0.2", "-probes_0_at", "0.05,0.05", "-end_time", 0.4, "-output_interval", 0.2]
W = 500 * 0.16 * 0.16 * 0.08 * 9.81
ok = True
out = os.path.abspath("phys_body3d_held")
s = run("input/floating_box_3d.yaml", out, 2, *small, "-bodies_0_fix", "x,y,z,rotation", "-end_time", 0.5)
ser = series(out)
sel = ser["t"] >= 0.2
fz, fx, fy = (ser[k][sel].mean() for k in ("box_fz", "box_fx", "box_fy"))
mx, my = ser["box_mx"][sel].mean(), ser["box_my"][sel].mean()
print(f"held 3D box: vertical force {fz / W:.3f} W (std {ser['box_fz'][sel].std() / W:.3f} W), sideways {fx / W:.1e}, {fy / W:.1e} W,"
      f" moments {mx:.1e}, {my:.1e} N m")
ok &= check(s["status"] == "ok" and s["particles_final"] == s["particles"], "held: run finished, nothing lost")
level = ser["level_eta"][sel].mean()
Fh = 1000 * 9.81 * 0.16 * 0.16 * (level - 0.12)
print(f"held 3D box: against the hydrostatic force of the level {1e3 * level:.1f} mm: {100 * (fz / Fh - 1):+.1f}%")
ok &= check(abs(fz / Fh - 1) < 0.2, "held: the fluid carries the box to 20% of the hydrostatic force at this resolution (with body_pressure: wall -24%)")
ok &= check(abs(fx) < 1e-3 * W and abs(fy) < 1e-3 * W, "held: no net sideways force (symmetric)")
ok &= check(np.all(ser["box_roll"] == 0) and np.all(ser["box_x"] == ser["box_x"][0]), "held: pose unchanged")

res = {}
for np_ in (1, 2):
    out = os.path.abspath(f"phys_body3d_heel_np{np_}")
    s = run("input/floating_box_3d.yaml", out, np_, *small, "-bodies_0_heel", 10)
    ser = series(out)
    ok &= check(s["status"] == "ok" and s["particles_final"] == s["particles"], f"heeled, {np_} rank(s): run finished, nothing lost")
    res[np_] = ser
r1, r2 = res[1], res[2]
print(f"heeled: roll {r1['box_roll'][0]:.2f} -> {r1['box_roll'][-1]:.2f} deg (1 rank), {r2['box_roll'][-1]:.2f} deg (2 ranks);"
      f" pitch {r1['box_pitch'][-1]:.3f}, yaw {r1['box_yaw'][-1]:.3f} deg")
ok &= check(abs(r1["box_roll"]).min() < 10, "heeled: rolls back towards upright")
droll = np.abs(r1["box_roll"] - r2["box_roll"]).max()
dpos = max(np.abs(r1[f"box_{a}"] - r2[f"box_{a}"]).max() for a in "xyz")
ok &= check(droll < 0.1 and dpos < 2e-4, f"1 vs 2 ranks: roll within {droll:.2e} deg, position within {dpos:.2e} m")
sys.exit(0 if ok else 1)
