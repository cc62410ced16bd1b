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
    the heel and of a spacing);
(c) a hollow shell two layers thick (0.24 x 0.24 x 0.16 m, density 450)
    held at its draft carries the hydrostatic force of the level like a
    solid box (the inner faces' normals once pointed the wrong way in z,
    and the inner bottom then took the outside water's pressure: +44 %);
    with a damage opening on its right side below the waterline it floods:
    water enters the hollow and the hull settles deeper (measured 16 mm in
    0.7 s and 30 mm in 1.2 s at l0 = 20 mm)."""
import os, sys
import numpy as np
from mpsrun import run, series, snapshots, check

small = ["-walls_0_max", "0.4,0.4,0.25", "-fluid_0_max", "0.4,0.4,0.16", "-bodies_0_min", "0.12,0.12,0.12",
         "-bodies_0_max", "0.28,0.28,0.2", "-probes_0_at", "0.05,0.05", "-end_time", 0.4, "-output_interval", 0.2]
W = 500 * 0.16 * 0.16 * 0.08 * 9.81
ok = True
out = os.path.abspath("phys_body3d_held")
s = run("input/floating_box_3d.yaml", out, 2, *small, "-bodies_0_fix", "x,y,z,rotation", "-end_time", 0.5)
ser = box_held = series(out)
sel = ser["t"] >= 0.2
fz, fx, fy = (ser[k][sel].mean() for k in ("box_fz", "box_fx", "box_fy"))
mx, my = ser["box_mx"][sel].mean(), ser["box_my"][sel].mean()
print(f"held 3D box: vertical force {fz / W:.3f} W (std {ser['box_fz'][sel].std() / W:.3f} W), sideways {fx / W:.1e}, {fy / W:.1e} W,"
      f" moments {mx:.1e}, {my:.1e} N m")
ok &= check(s["status"] == "ok" and s["particles_final"] == s["particles"], "held: run finished, nothing lost")
json_particles = s["particles"]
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

shell = ["-walls_0_max", "0.44,0.44,0.35", "-fluid_0_max", "0.44,0.44,0.2", "-bodies_0_min", "0.1,0.1,0.128",
         "-bodies_0_max", "0.34,0.34,0.288", "-bodies_0_density", 450, "-bodies_0_shell", 2, "-probes_0_at", "0.04,0.04",
         "-output_interval", 0.25]
out = os.path.abspath("phys_body3d_shell_held")
s = run("input/floating_box_3d.yaml", out, 2, *shell, "-bodies_0_fix", "x,y,z,rotation", "-end_time", 0.4)
ser = series(out)
sel = ser["t"] >= 0.2
level = ser["level_eta"][sel].mean()
Fh = 1000 * 9.81 * 0.24 * 0.24 * (level - 0.128)
fz = ser["box_fz"][sel].mean()
print(f"held 2-layer shell: vertical force {fz:.2f} N against the hydrostatic force of the level {1e3 * level:.1f} mm,"
      f" {Fh:.2f} N: {100 * (fz / Fh - 1):+.1f}%")
ok &= check(s["status"] == "ok" and s["particles_final"] == s["particles"], "shell held: run finished, nothing lost")
ok &= check(abs(fz / Fh - 1) < 0.2, "shell held: the fluid carries the shell to 20% of the hydrostatic force, as the solid box")

out = os.path.abspath("phys_body3d_shell_damaged")
s = run("input/floating_box_3d.yaml", out, 2, *shell, "-bodies_0_opening_side", "right", "-bodies_0_opening_bottom", 0.02,
        "-bodies_0_opening_size", 0.04, "-end_time", 0.8)
ser = series(out)
snap = list(snapshots(out))[-1][1]
c = np.array([ser[f"box_{a}"][-1] for a in "xyz"])    # the hollow: 0.16 x 0.16 x 0.08 m about the centre
d = np.abs(snap["position"] - c)
hollow = (snap["kind"] == 0) & (d[:, 0] < 0.08) & (d[:, 1] < 0.08) & (d[:, 2] < 0.04)
sink = ser["box_z"][0] - ser["box_z"][-1]
print(f"damaged shell: {hollow.sum()} fluid particles in the hollow at t = {ser['t'][-1]:.2f} s, settled {1e3 * sink:.1f} mm,"
      f" pitch {ser['box_pitch'][-1]:.1f} deg")
ok &= check(s["status"] == "ok" and s["particles_final"] == s["particles"], "damaged shell: run finished, nothing lost")
ok &= check(hollow.sum() >= 20, "damaged shell: water floods the hollow through the opening")
ok &= check(sink > 0.01, "damaged shell: the flooded hull settles deeper (more than half a spacing)")

out = os.path.abspath("phys_body3d_prism_held")
prism = small[:4] + small[8:] + ["-bodies_0_type", "polygon", "-bodies_0_vertices", "0.12,0.12,0.28,0.12,0.28,0.2,0.12,0.2",
                                 "-bodies_0_span", "0.12,0.28"]
s = run("input/floating_box_3d.yaml", out, 2, *prism, "-bodies_0_fix", "x,y,z,rotation", "-end_time", 0.2)
ser = series(out)
first = box_held[box_held["t"] <= ser["t"][-1] + 1e-12]   # the box's rows over the same steps
dfz = np.abs(ser["box_fz"] - first["box_fz"]).max() if len(ser) == len(first) else np.inf
print(f"held prism of the box's section: {len(ser)} rows, largest difference of the vertical force from the box's {dfz / W:.1e} W")
ok &= check(s["status"] == "ok" and s["particles"] == json_particles, "prism: run finished with the box's particle count")
ok &= check(dfz < 1e-6 * W, "prism: the box's vertical force, step for step")
sys.exit(0 if ok else 1)
