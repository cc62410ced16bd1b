"""Prescribed wall motion at 2 ranks: every particle of a swaying tank is
displaced by X(t) = A ramp(t) sin(2 pi t / T), every particle of a flap is
rotated by theta(t) about its hinge, at every snapshot; the fluid stays in.
A piston driven by a CSV time series follows it exactly (linear between rows),
and a run past the series' end is warned."""
import os, sys
import numpy as np
from mpsrun import run, snapshots, check

out = os.path.abspath("phys_moving_walls")
s = run("tests/data/moving_walls.yaml", out, 2, "-output_interval", 0.05, "-end_time", 0.6)


def motion(t, amp, period, ramp):
    r = 1.0 if t >= ramp else 0.5 * (1 - np.cos(np.pi * t / ramp))
    return amp * r * np.sin(2 * np.pi * t / period)


snaps = list(snapshots(out))
t0, d0 = snaps[0]
order0 = np.argsort(d0["id"])
x0, k0 = d0["position"][order0], d0["kind"][order0]
# the flap: walls inside 0.04 < x < 0.08 at t = 0; the tank: the other walls
flap = (k0 != 0) & (x0[:, 0] > 0.04) & (x0[:, 0] < 0.08) & (x0[:, 1] > -1e-9)
tank = (k0 != 0) & ~flap
hinge = np.array([0.06, 0.0])
ok = check(s["status"] == "ok" and s["particles_lost"] == 0, "run finished, nothing lost")
err_tank = err_flap = 0.0
for t, d in snaps[1:]:
    x = d["position"][np.argsort(d["id"])]
    X = motion(t, 0.01, 0.8, 0.2)
    err_tank = max(err_tank, np.abs(x[tank, 0] - x0[tank, 0] - X).max(), np.abs(x[tank, 1] - x0[tank, 1]).max())
    th = np.radians(motion(t, 5.0, 0.5, 1.0))  # default ramp: two periods
    r = x0[flap, :2] - hinge
    rot = np.stack([np.cos(th) * r[:, 0] - np.sin(th) * r[:, 1], np.sin(th) * r[:, 0] + np.cos(th) * r[:, 1]], 1) + hinge
    err_flap = max(err_flap, np.abs(x[flap, :2] - rot).max())
print(f"{tank.sum()} tank and {flap.sum()} flap particles; max position error {err_tank:.2e} m (tank), {err_flap:.2e} m (flap)")
ok &= check(tank.sum() > 100 and flap.sum() > 10, "both groups found")
ok &= check(err_tank < 1e-9 and err_flap < 1e-9, "walls follow the prescribed motion exactly")

# a piston driven by a time series (tests/data/series_wall.csv), linear between rows
out = os.path.abspath("phys_series_wall")
s = run("tests/data/series_wall.yaml", out, 2)
T, Q = np.loadtxt(os.path.join(os.path.dirname(__file__), "..", "data", "series_wall.csv"), delimiter=",", skiprows=2, unpack=True)
snaps = list(snapshots(out))
t0, d0 = snaps[0]
order0 = np.argsort(d0["id"])
x0, k0 = d0["position"][order0], d0["kind"][order0]
piston = (k0 != 0) & (x0[:, 0] > 0.02) & (x0[:, 0] < 0.04) & (x0[:, 1] > 0)  # not the tank floor below
err = 0.0
for t, d in snaps[1:]:
    x = d["position"][np.argsort(d["id"])]
    err = max(err, np.abs(x[piston, 0] - x0[piston, 0] - np.interp(t, T, Q)).max(), np.abs(x[piston, 1] - x0[piston, 1]).max())
print(f"{piston.sum()} piston particles; max position error against the series {err:.2e} m")
ok &= check(s["status"] == "ok" and piston.sum() > 20, "series: run finished, piston found")
ok &= check(err < 1e-9, "series: the piston follows the time series exactly")
ok &= check("walls_1_series_file ends" not in s["_stderr"], "series: no warning while it covers the run")
s = run("tests/data/series_wall.yaml", out, 1, "-end_time", 0.52, "-output_interval", 1)
ok &= check("the series of walls_1_series_file ends at t = 0.5 s, before end_time = 0.52 s" in s["_stderr"], "series: a run past its end is warned")
sys.exit(0 if ok else 1)
