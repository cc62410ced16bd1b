"""Archimedes for a floating box (B = 0.2 m, D = 0.1 m, density 500, analytic
draft d = m/(rho B) = 0.05 m), with the scene's pressure numerics for water
at rest (gradient: corrected, surface_pressure: hydrostatic;
docs/pressure_bias.md):
(a) held at the analytic draft, the time-mean vertical fluid force (seed
eq. 10 with the surface pressure taken from the fluid, body_pressure:
fluid) against the weight m g; (b) free in heave, the time-mean draft below
the nominal level 0.2 m against d. Measured at 1 rank over these windows
(docs/pressure_bias.md): held -0.44 % at l0 = 5 mm (-3.0 % at 10 mm), draft
+0.44 % at 10 mm (+1.6 % at 5 mm); here at 2 ranks -0.52 % and -0.90 %
(2026-12-15); checked at those spacings: 2 %, the issue's 1 % plus the
run-to-run wander of a time mean of a noisy force (docs/bodies.md has
the 1 % target over longer windows at three spacings). Standard MPS
reads high at rest and its errors are not ordered in l0 (held -0.4 / +5.7 %,
draft -3.0 / -5.6 % at 10 / 5 mm), which the gauge 'level' (the highest
particle, raised 2-3 mm by the rough surface) used to hide; the test prints
the errors against that level too.
Run (a) is let go (bodies_0_release) only after its end: it stays held, and
the run warns that it does.
(c) held at 5 degrees of heel, the time-mean fluid moment about G against the
wall-sided restoring moment -m g sin(theta) (GM + BM tan^2(theta)/2)
(GM = 0.0417 m, a small difference of KB + BM and KG). Measured at 1 rank:
+1.5 % at l0 = 0.01 m (docs/pressure_bias.md), with a step-to-step noise of
about 1.4 times the moment; +22 to +28 % before the keel corners carried
both faces' area (tests/unit/test_geometry.c); checked here: 10 %."""
import os, sys
import numpy as np
from mpsrun import run, series, check

W = 0.2 * 0.1 * 500 * 9.81
out = os.path.abspath("phys_box_fixed")
s = run("input/floating_box_2d.yaml", out, 2, "-spacing", 0.005, "-end_time", 1.0, "-output_interval", 0.5,
        "-bodies_0_fix", "x,z,roll", "-bodies_0_release", 2.0)  # let go after the end: held throughout, and said so
ser = series(out)
sel = ser["t"] >= 0.4
fz, level = ser["box_fz"][sel].mean(), ser["level_eta"][sel].mean()
Fh = 1000 * 9.81 * 0.2 * (level - 0.15)
print(f"held box, l0 = 0.005: mean vertical force {fz:.2f} N against {Fh:.2f} N for the level {1e3*level:.2f} mm"
      f" ({100*(fz/Fh-1):+.2f}%; against the weight {W:.2f} N: {100*(fz/W-1):+.2f}%), std {ser['box_fz'][sel].std():.1f} N")
ok = check(s["status"] == "ok" and s["particles_lost"] == 0, "held box: run finished")
ok &= check("warning" in s["_stderr"] and "bodies_0_release = 2" in s["_stderr"]
            and "bodies_0_fix stay held for the whole run" in s["_stderr"],
            "held box: a release after the end is warned of")
ok &= check(np.all(ser["box_z"] == ser["box_z"][0]), "held box: held to the end")
ok &= check(abs(fz / W - 1) < 0.02, f"held box: force within 2% of the weight ({100*(fz/W-1):+.2f}%)")

out = os.path.abspath("phys_box_free")
s = run("input/floating_box_2d.yaml", out, 2, "-end_time", 3.0, "-output_interval", 0.5)
ser = series(out)
sel = ser["t"] >= 1.0
level = ser["level_eta"][sel].mean()
draft, draft0 = level - (ser["box_z"][sel].mean() - 0.05), 0.05 - (ser["box_z"][sel].mean() - 0.2)
print(f"free box, l0 = 0.01: mean draft {1e3*draft:.2f} mm below the level {1e3*level:.2f} mm against {50:.2f} mm"
      f" ({100*(draft/0.05-1):+.2f}%; below the nominal 200 mm: {100*(draft0/0.05-1):+.2f}%); heave std {1e3*ser['box_z'][sel].std():.2f} mm")
ok &= check(s["status"] == "ok" and s["particles_lost"] == 0, "free box: run finished")
ok &= check(abs(draft0 / 0.05 - 1) < 0.02, f"free box: draft below the nominal level within 2% ({100*(draft0/0.05-1):+.2f}%)")
ok &= check(np.all(ser["box_x"] == ser["box_x"][0]) and np.all(ser["box_roll"] == 0), "held sway and roll stay put")

out = os.path.abspath("phys_box_heel")
s = run("input/floating_box_2d.yaml", out, 2, "-end_time", 1.0, "-output_interval", 0.5,
        "-bodies_0_fix", "x,z,roll", "-bodies_0_heel", 5)
ser = series(out)
sel = ser["t"] >= 0.4
GM, BM, th = 0.025 + 0.2 ** 2 / (12 * 0.05) - 0.05, 0.2 ** 2 / (12 * 0.05), np.radians(5)
Mref = -10.0 * 9.81 * np.sin(th) * (GM + 0.5 * BM * np.tan(th) ** 2)
M = ser["box_m"][sel].mean()
print(f"held at 5 deg, l0 = 0.01: mean moment {M:.4f} N m against the wall-sided {Mref:.4f} N m ({100*(M/Mref-1):+.1f}%)")
ok &= check(M < 0 and abs(M / Mref - 1) < 0.1, "heeling moment restoring, within 10%")
sys.exit(0 if ok else 1)
