"""The time step lands on every output time in equal steps, never in a
sliver (the standard source scales like 1/dt^2, so a sliver spikes the
pressure): with dt_max = 1 ms and outputs every 2.1 ms, the steps before
each output are 1 ms then two of 0.55 ms, never 0.1 ms. With a
signal_speed the step is bounded by courant l0 / signal_speed."""
import os, sys
import numpy as np
from mpsrun import run, series, check

out = os.path.abspath("phys_time_step")
run("tests/data/tiny_tank.yaml", out, 1, "-dt_max", 1e-3, "-output_interval", 0.0021, "-end_time", 0.021)
ser = series(out)
dt = ser["dt"][1:]
k = np.abs(ser["t"] / 0.0021 - np.round(ser["t"] / 0.0021)) < 1e-9
print(f"{len(dt)} steps, dt from {dt.min():.3g} to {dt.max():.3g} s; {k.sum()} rows on output times")
ok = check(k.sum() == 11, "every output time is a step")
ok &= check(dt.min() >= 0.5e-3 * (1 - 1e-9), "no step shorter than dt_max / 2")

out2 = os.path.abspath("phys_time_step_signal")
run("tests/data/tiny_tank.yaml", out2, 1, "-spacing", 0.01, "-dt_max", 1e-3, "-signal_speed", 8, "-courant", 0.2, "-end_time", 0.01)
dt2 = series(out2)["dt"][1:]
l0 = 0.01
bound = 0.2 * l0 / 8
print(f"signal_speed 8 m/s, l0 {l0}: dt up to {dt2.max():.4g} s, bound {bound:.4g} s")
ok &= check(dt2.max() <= bound * (1 + 1e-9) and dt2.max() >= 0.9 * bound, "signal_speed bounds the step at courant l0 / signal_speed")
sys.exit(0 if ok else 1)
