"""Archimedes for a floating box (B = 0.2 m, D = 0.1 m, density 500, analytic
draft d = m/(rho B) = 0.05 m): (a) held at the analytic draft, the time-mean
vertical fluid force (seed eq. 10, pressure of the surface particles) against
the weight m g; (b) free in heave, the time-mean draft against d.

The issue's target is 1% for both. Measured (docs/bodies.md): the force error
is -4 to -6% at l0 = 0.01 m (draft 5 l0) and about +1% at l0 = 0.005 m; the
free draft is +2 to +3% at l0 = 0.01 m. The test runs at the resolutions a
test can afford and checks 2% (force, l0 = 0.005) and 5% (draft, l0 = 0.01),
so a regression shows; the 1% target is checked in scripts at finer l0.
(c) held at 5 degrees of heel, the time-mean fluid moment about G against the
restoring moment -m g GM sin(theta) (GM = 0.0417 m). Measured: +24% at
l0 = 0.01 m, +15% at l0 = 0.005 m (GM is a small difference of KB + BM and
KG, resolved by few particles); checked here: the sign and 30% at 0.01 m."""
import os, sys
import numpy as np
from mpsrun import run, series, check

W = 0.2 * 0.1 * 500 * 9.81
out = os.path.abspath("phys_box_fixed")
s = run("input/floating_box_2d.yaml", out, 2, "-spacing", 0.005, "-end_time", 1.0, "-output_interval", 0.5,
        "-bodies_0_fix", "x,z,roll")
ser = series(out)
sel = ser["t"] >= 0.4
fz = ser["box_fz"][sel].mean()
print(f"held box, l0 = 0.005: mean vertical force {fz:.2f} N against weight {W:.2f} N ({100*(fz/W-1):+.2f}%),"
      f" std {ser['box_fz'][sel].std():.1f} N")
ok = check(s["status"] == "ok" and s["particles_lost"] == 0, "held box: run finished")
ok &= check(abs(fz / W - 1) < 0.02, f"held box: force within 2% of the weight ({100*(fz/W-1):+.2f}%)")

out = os.path.abspath("phys_box_free")
s = run("input/floating_box_2d.yaml", out, 2, "-end_time", 3.0, "-output_interval", 0.5)
ser = series(out)
sel = ser["t"] >= 1.0
draft = 0.05 - (ser["box_z"][sel].mean() - 0.2)
print(f"free box, l0 = 0.01: mean draft {1e3*draft:.2f} mm against {50:.2f} mm ({100*(draft/0.05-1):+.2f}%);"
      f" heave std {1e3*ser['box_z'][sel].std():.2f} mm")
ok &= check(s["status"] == "ok" and s["particles_lost"] == 0, "free box: run finished")
ok &= check(abs(draft / 0.05 - 1) < 0.05, f"free box: draft within 5% ({100*(draft/0.05-1):+.2f}%)")
ok &= check(np.all(ser["box_x"] == ser["box_x"][0]) and np.all(ser["box_roll"] == 0), "held sway and roll stay put")

out = os.path.abspath("phys_box_heel")
s = run("input/floating_box_2d.yaml", out, 2, "-end_time", 1.0, "-output_interval", 0.5,
        "-bodies_0_fix", "x,z,roll", "-bodies_0_heel", 5)
ser = series(out)
sel = ser["t"] >= 0.4
GM = 0.025 + 0.2 ** 2 / (12 * 0.05) - 0.05
Mref = -10.0 * 9.81 * GM * np.sin(np.radians(5))
M = ser["box_m"][sel].mean()
print(f"held at 5 deg, l0 = 0.01: mean moment {M:.4f} N m against -m g GM sin(5 deg) = {Mref:.4f} N m ({100*(M/Mref-1):+.1f}%)")
ok &= check(M < 0 and abs(M / Mref - 1) < 0.3, "heeling moment restoring, within 30%")
sys.exit(0 if ok else 1)
