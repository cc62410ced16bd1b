"""The step follows the flow only: output never shortens it (a step cut to
land on an output time spiked the standard source's pressure, which scales
like 1/dt^2). A dam break (its step set by the Courant bound as it speeds up) written every 12.3 ms and one written once give
the same series.csv to the last digit; each snapshot is the first step at
or past its output time, and the run ends at the first step at or past
end_time. With a signal_speed the step is bounded by courant l0 / signal_speed."""
import os, sys
import numpy as np
from mpsrun import run, series, snapshots, check

ok = True
END, EVERY = 0.2, 0.0123
dense, sparse = os.path.abspath("phys_time_step_dense"), os.path.abspath("phys_time_step_sparse")
for out, every in ((dense, EVERY), (sparse, END)):
    run("input/dam_break_2d.yaml", out, 2, "-spacing", 0.016, "-courant", 0.1, "-end_time", END, "-output_interval", every)
ser = series(dense)
t, dt = ser["t"], ser["dt"]
print(f"{len(t)} steps, dt from {dt[1:].min():.3g} to {dt[1:].max():.3g} s")
ok &= check(dt[1:].max() > 1.2 * dt[1:].min(), "the flow changes the step (so the test can see a cut)")
same = open(os.path.join(dense, "series.csv")).read() == open(os.path.join(sparse, "series.csv")).read()
ok &= check(same, "series.csv identical with output every 12.3 ms and once")
times = [ts for ts, _ in snapshots(dense)][1:]
due = EVERY * np.arange(1, len(times) + 1)
first = [np.searchsorted(t, d * (1 - 1e-9)) for d in due]
print("snapshots at", ", ".join(f"{x:.5f}" for x in times))
ok &= check(len(times) == int(END / EVERY) + 1, f"{len(times)} snapshots after t = 0: one per output time and the last step")
ok &= check(all(abs(t[i] - x) < 1e-9 for i, x in zip(first, times[:-1])), "each snapshot is the first step at or past its output time")
ok &= check(t[-1] >= END and t[-2] < END and abs(times[-1] - t[-1]) < 1e-9, f"the run ends at the first step past end_time ({t[-1]:.5f} s)")

out2 = os.path.abspath("phys_time_step_signal")
run("tests/data/tiny_tank.yaml", out2, 1, "-spacing", 0.01, "-dt_max", 1e-3, "-signal_speed", 8, "-courant", 0.2, "-end_time", 0.01)
dt2 = series(out2)["dt"][1:]
l0 = 0.01
bound = 0.2 * l0 / 8
print(f"signal_speed 8 m/s, l0 {l0}: dt up to {dt2.max():.4g} s, bound {bound:.4g} s")
ok &= check(dt2.max() <= bound * (1 + 1e-9) and dt2.max() >= 0.9 * bound, "signal_speed bounds the step at courant l0 / signal_speed")
sys.exit(0 if ok else 1)
