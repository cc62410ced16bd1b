"""Body-wall contact. (a) A box dropped onto a dry floor comes to rest on it:
the contact carries the weight (within 2% over the last 0.2 s), the gap
stays within the contact range, the box stops (to the pressure noise: about
0.13 mm of jitter and 4 mm/s RMS measured at l0 = 10 mm). (b) The launching scene's
hull slides down the dry 1:3 slipway (friction 0.1) with the analytic
acceleration g (sin a - mu cos a) along it (within 3%), the contact's
normal force equal to m g cos a (within 3%), at 1 and 2 ranks alike.
(c) Body on body: a box dropped onto another resting on the floor comes to
rest on it, the net contact and fluid force on each balancing its weight
(the base: the floor's push less the top box's) within 5%.
(d) 3D: a box dropped onto a dry floor comes to rest on it within the
contact range, upright and where it was dropped (measured: 0.9 mm gap at
l0 = 10 mm, still to 1e-8 m)."""
import os, sys
import numpy as np
from mpsrun import run, series, check

ok = True
out = os.path.abspath("phys_contact_drop")
s = run("tests/data/dry_drop.yaml", out, 2)
ser = series(out)
W = 500 * 0.2 * 0.05 * 9.81
sel = ser["t"] >= 0.6
carried = (ser["box_contact_fz"][sel] + ser["box_fz"][sel]).mean()
gap = ser["box_z"][sel].mean() - 0.025
zs, ts = ser["box_z"][sel], ser["t"][sel]
w = np.sqrt(np.mean((np.diff(zs) / np.diff(ts)) ** 2))
jitter = zs.max() - zs.min()
print(f"dry drop: weight {W:.2f} N/m, contact {ser['box_contact_fz'][sel].mean():.2f} + fluid {ser['box_fz'][sel].mean():.2f} N/m"
      f" (the two solids' wall particles meet in the PPE too); gap {1e3 * gap:.3f} mm; heave jitter {1e3 * jitter:.3f} mm,"
      f" RMS speed {1e3 * w:.2f} mm/s; roll {ser['box_roll'][-1]:.3f} deg")
ok &= check(s["status"] == "ok" and s["particles_lost"] == 0, "dry drop: run finished")
ok &= check(abs(carried / W - 1) < 0.02, f"dry drop: the weight is carried ({100 * (carried / W - 1):+.2f}%)")
ok &= check(-0.001 < gap < 0.001, f"dry drop: resting within the contact range ({1e3 * gap:+.3f} mm)")
ok &= check(jitter < 0.0005 and w < 0.005 and abs(ser["box_roll"][-1]) < 0.5, "dry drop: at rest (jitter below 0.05 l0, RMS speed below 5 mm/s), upright")

# body on body: the top box rests on the base, each contact carries what lies on it
out = os.path.abspath("phys_contact_stack")
s = run("tests/data/stack.yaml", out, 2)
ser = series(out)
sel = ser["t"] >= 0.6
Wt, Wb = 500 * 0.1 * 0.05 * 9.81, 500 * 0.2 * 0.05 * 9.81
top = (ser["top_contact_fz"][sel] + ser["top_fz"][sel]).mean()
base = (ser["base_contact_fz"][sel] + ser["base_fz"][sel]).mean()
sep = (ser["top_z"][sel] - ser["base_z"][sel]).mean() - 0.05
print(f"stack: the top box carried {top:.2f} of {Wt:.2f} N/m; the base, pushed up by the floor and down by the top box, {base:.2f} of {Wb:.2f} N/m;"
      f" gap between them {1e3 * sep:.3f} mm; top box x {ser['top_x'][-1]:.4f} m, roll {ser['top_roll'][-1]:.3f} deg")
ok &= check(s["status"] == "ok" and s["particles_lost"] == 0, "stack: run finished")
ok &= check(abs(top / Wt - 1) < 0.05 and abs(base / Wb - 1) < 0.05, "stack: both at rest, the forces on each balance its weight (5%)")
ok &= check(-0.001 < sep < 0.002, f"stack: the top box rests on the base ({1e3 * sep:+.3f} mm)")

alpha, mu = np.arctan(1 / 3), 0.1
a_ref = 9.81 * (np.sin(alpha) - mu * np.cos(alpha))
m = 500 * 0.3 * 0.08
runs = {}
for np_ in (1, 2):
    out = os.path.abspath(f"phys_contact_slide_np{np_}")
    s = run("input/launching_2d.yaml", out, np_, "-end_time", 0.3, "-output_interval", 0.3)
    ser = series(out)
    ok &= check(s["status"] == "ok", f"slide on {np_} rank(s): run finished")
    t = ser["t"]
    sel = (t > 0.05) & (t <= 0.3)  # dry: the hull reaches the water at about 0.4 s
    along = (ser["hull_x"] - ser["hull_x"][0]) / np.cos(alpha)
    a = 2 * np.polyfit(t[sel], along[sel], 2)[0]
    fn = np.hypot(ser["hull_contact_fx"][sel], ser["hull_contact_fz"][sel]).mean()
    fn_ref = m * 9.81 * np.sqrt(1 + mu ** 2) * np.cos(alpha)  # normal and friction together
    print(f"slide, {np_} rank(s): acceleration {a:.4f} m/s^2 against {a_ref:.4f} ({100 * (a / a_ref - 1):+.2f}%);"
          f" contact force {fn:.2f} against {fn_ref:.2f} N/m ({100 * (fn / fn_ref - 1):+.2f}%)")
    ok &= check(abs(a / a_ref - 1) < 0.03, f"slide, {np_} rank(s): acceleration within 3%")
    ok &= check(abs(fn / fn_ref - 1) < 0.03, f"slide, {np_} rank(s): contact force within 3%")
    runs[np_] = ser["hull_x"]
ok &= check(np.max(np.abs(runs[1] - runs[2])) < 1e-6, f"slide: 1 and 2 ranks agree ({np.max(np.abs(runs[1] - runs[2])):.2e} m)")
# 3D: the same drop with a box of 6 degrees of freedom
out = os.path.abspath("phys_contact_drop_3d")
s = run("tests/data/dry_drop_3d.yaml", out, 2)
ser = series(out)
sel = ser["t"] >= 0.2
gap = ser["box_z"][sel].mean() - 0.02
jitter = ser["box_z"][sel].max() - ser["box_z"][sel].min()
tilt = max(abs(ser["box_roll"]).max(), abs(ser["box_pitch"]).max())
moved = max(abs(ser["box_x"] - 0.1).max(), abs(ser["box_y"] - 0.12).max())
print(f"3D dry drop: gap {1e3 * gap:.3f} mm, heave jitter {1e3 * jitter:.2e} mm, tilt {tilt:.2e} deg, moved {moved:.1e} m")
ok &= check(s["status"] == "ok" and s["particles_lost"] == 0, "3D dry drop: run finished")
ok &= check(0 < gap < 0.001, f"3D dry drop: resting on the floor within the contact range ({1e3 * gap:+.3f} mm)")
ok &= check(jitter < 0.0005 and tilt < 0.5 and moved < 1e-4, "3D dry drop: at rest, upright, where it fell")
sys.exit(0 if ok else 1)
