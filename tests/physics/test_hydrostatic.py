"""Hydrostatic tank: after settling, the time-averaged pressure of interior
particles matches rho g (H - y) within 3% RMS of rho g H, and the time mean of
a bottom probe is within 3%. Standard MPS pressure is noisy from step to step
(printed too), which is why the comparison uses averages over t in [1, 2] s,
of a snapshot at every step (while dt is the scene's dt_max). The whole
tank's pressure swings by about 11 % of hydrostatic, so the mean of every
tenth step (0.02 s, the snapshots until session 33) moved by up to 2 % of
rho g H between runs of the same physics: the RMS read 0.70 % (1 rank),
2.58 and 3.72 % (2 ranks, two partitions), and from every step 1.98, 1.96
and 1.82 %. The bottom probe's series has every step anyway (2950-2961 Pa
in those runs; sampled at the 0.02 s snapshots it would read 2907-3020 Pa)."""
import os, sys
import numpy as np
from mpsrun import run, series, snapshots, check

out = os.path.abspath("phys_hydrostatic")
s = run("input/hydrostatic_2d.yaml", out, 2, "-end_time", 2.0, "-output_interval", 0.002)  # the scene's dt_max
rho, g, H, l0 = 1000.0, 9.81, 0.3, 0.01
acc = {}
inst = []
for t, d in snapshots(out):
    if t < 1.0 - 1e-9:
        continue
    m = (d["kind"] == 0) & (d["position"][:, 1] < H - 3 * l0)
    e = d["pressure"][m] - rho * g * (H - d["position"][m, 1])
    inst.append(np.sqrt(np.mean(e ** 2)) / (rho * g * H))
    for i, p, y in zip(d["id"][m], d["pressure"][m], d["position"][m, 1]):
        a = acc.setdefault(int(i), [0.0, 0.0, 0])
        a[0] += p; a[1] += y; a[2] += 1
p = np.array([a[0] / a[2] for a in acc.values()])
y = np.array([a[1] / a[2] for a in acc.values()])
rms = np.sqrt(np.mean((p - rho * g * (H - y)) ** 2)) / (rho * g * H)
ser = series(out)
sel = ser["t"] >= 1.0
pb = ser["bottom_p"][sel].mean()
pb_ref = rho * g * (H - 0.005)
print(f"time-averaged RMS error {100*rms:.2f}% of rho g H over {len(p)} particles;"
      f" single-snapshot RMS {100*np.mean(inst):.1f}% (noise)")
print(f"bottom probe mean {pb:.1f} Pa against {pb_ref:.1f} Pa ({100*(pb/pb_ref-1):+.2f}%),"
      f" std {ser['bottom_p'][sel].std():.1f} Pa")
ok = check(s["status"] == "ok" and s["particles_lost"] == 0, "run finished, no particle lost")
ok &= check(rms < 0.03, f"interior pressure RMS {100*rms:.2f}% < 3%")
ok &= check(abs(pb / pb_ref - 1) < 0.03, f"bottom probe within 3% ({100*(pb/pb_ref-1):+.2f}%)")
sys.exit(0 if ok else 1)
