"""The small 3D dam break runs at 2 ranks: no particle lost, snapshots and
the XDMF index are complete and readable, and its surge front is that of the
2D scene with the 3D scene's walls (2 wall and 2 dummy layers, the wall
clamp) at the same spacing. The column is extruded across the tank and the
side walls have no friction, so the flow is two-dimensional: the 3D
operators (kernel sums over a sphere, walls on four sides) must give the 2D
front, Z = x/L against T = t sqrt(2g/L), to within the experiments' own
scatter (0.05 in Z) up to the time the 2D front reaches Z = 3.9 (the far
wall is at Z = 4). About 0.026 at 10 mm (docs/validation.md, section 3);
against the 2D scene's run at 8 mm instead, the same 3D run differs by 0.09.
"""
import os, sys
import numpy as np
from mpsrun import run, series, snapshots, check

L, g, L0, T_END, BOUND = 0.146, 9.81, 0.01, 0.28, 0.05
out = os.path.abspath("phys_dam_break_3d")
s = run("input/dam_break_3d.yaml", out, 2, "-spacing", L0, "-end_time", T_END)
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

out2 = os.path.abspath("phys_dam_break_3d_as_2d")
s2 = run("input/dam_break_2d.yaml", out2, 1, "-spacing", L0, "-end_time", T_END, "-output_interval", 0.05,
         "-wall_clamp", "on", "-walls_0_wall_layers", 2, "-walls_0_dummy_layers", 2)
ser2 = series(out2)
ok &= check(s2["status"] == "ok", "the 2D run finished")
scale = np.sqrt(2 * g / L)
T3, Z3, T2, Z2 = ser["t"] * scale, ser["front_x"] / L, ser2["t"] * scale, ser2["front_x"] / L
ok &= check((Z2 >= 3.9).any() and (Z3 >= 3.9).any(), "both fronts reach Z = 3.9")
sel = T2 <= T2[np.argmax(Z2 >= 3.9)]
d = np.interp(T2[sel], T3, Z3) - Z2[sel]
rms = float(np.sqrt(np.mean(d ** 2)))
print(f"3D front minus 2D at l0 = {L0:g} m over T <= {T2[sel][-1]:.2f}: RMS {rms:.3f}, "
      f"largest {d[np.argmax(np.abs(d))]:+.3f} (positive: 3D ahead)")
ok &= check(rms < BOUND, f"3D front within {BOUND} of the 2D one (RMS {rms:.3f})")
sys.exit(0 if ok else 1)
